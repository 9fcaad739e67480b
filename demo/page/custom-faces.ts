// Faces of the user's own: Facedata files opened or dropped, read in order as one face. On any
// problem the errors say where, and the face that was showing stays.
import { type Face, FacedataError, parseFacedata } from '../../src/index.js';
import { $ } from './dom.js';
import type { Errors } from './errors.js';
import type { CustomFace } from './model.js';

/** Wires the file picker and the drop area; `use` shows a face that was read. */
export function wireCustomFaces(errors: Errors, use: (face: CustomFace) => void): void {
  async function openFiles(files: readonly File[]): Promise<void> {
    if (!files.length) return;
    const names = files.map((f) => f.name);
    let face: Face;
    try {
      const sources = await Promise.all(files.map(async (f) => ({ xml: await f.text(), url: f.name })));
      face = parseFacedata(sources);
    } catch (e) {
      const problems = e instanceof FacedataError ? e.errors : [];
      const n = problems.length;
      errors.show(
        `${names.join(', ')} could not be loaded${n ? ` (${n} problem${n > 1 ? 's' : ''})` : ''}; the face stays as it was.`,
        problems,
        e,
      );
      return;
    }
    errors.clear();
    use({ face, names });
  }

  const fileInput = $<HTMLInputElement>('#files');
  fileInput.addEventListener('change', () => {
    void openFiles([...(fileInput.files ?? [])]).finally(() => (fileInput.value = ''));
  });

  const drop = $('#drop');
  for (const type of ['dragenter', 'dragover'] as const) {
    drop.addEventListener(type, (e) => {
      e.preventDefault();
      drop.classList.add('over');
    });
  }
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    void openFiles([...(e.dataTransfer?.files ?? [])]);
  });
}
