// Saving: the face as one file or as its original files, with every overlay image; a person
// from the identity panel, as a face of its own; and the page snippet, copied.
import type { FaceDefinition } from '../../src/index.js';
import type { EditorState } from './state.js';
import { downloadAll, facedataFiles, snippet, withImageFiles } from './io.js';
import type { Messages } from './messages.js';
import { $ } from './dom.js';

/** Saves the face (or, given one, another definition: a person, which leaves the face being edited unsaved as it was). */
export type Save = (split: 'one' | 'original', face?: FaceDefinition, name?: string) => Promise<void>;

export function createSave(state: EditorState, saved: () => void, report: Messages['report']): Save {
  const snippetEl = $('#snippet');
  return async (split, face, name) => {
    try {
      const { definition, images, problems } = await withImageFiles(face ?? state.definition);
      const files = facedataFiles(definition, split, name);
      await downloadAll([...files, ...images]);
      snippetEl.textContent = snippet(files);
      if (!face) {
        state.markSaved();
        saved();
      }
      const said = `Saved ${[...files, ...images].map((f) => f.name).join(', ')}.`;
      if (problems.length) report(`${said} ${problems.join(' ')}`);
      else report(said, [], 'note');
    } catch (e) {
      report(`The face could not be written: ${e instanceof Error ? e.message : String(e)}`);
    }
  };
}

/** The toolbar's save buttons and the snippet's copy button. */
export function wireSaving(state: EditorState, save: Save, report: Messages['report']): void {
  const snippetEl = $('#snippet');
  $('#save-one').addEventListener('click', () => void save('one'));
  $('#save-split').addEventListener('click', () => void save('original'));
  $('#copy-snippet').addEventListener('click', async () => {
    const text = snippet(facedataFiles(state.definition, 'original'));
    snippetEl.textContent = text;
    try {
      await navigator.clipboard.writeText(text);
      report('The snippet is on the clipboard.', [], 'note');
    } catch {
      getSelection()?.selectAllChildren(snippetEl);
      report('Copy the selected snippet (Ctrl+C).', [], 'note');
    }
  });
}
