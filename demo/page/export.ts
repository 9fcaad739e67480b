// The export card's downloads: the face as SVG or PNG, named after its expression.
import type { GrimaceFaceElement } from '../../src/index.js';
import { slug } from '../state.js';
import { $ } from './dom.js';
import type { Errors } from './errors.js';
import type { DemoModel } from './model.js';

function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Wires the Download SVG and Download PNG buttons to the big face's capture. */
export function wireExport(model: DemoModel, faceEl: GrimaceFaceElement, errors: Errors): void {
  async function exportAs(format: 'svg' | 'png'): Promise<void> {
    try {
      download(await faceEl.capture(format), `grimace-${slug(model.values, model.keys)}.${format}`);
    } catch (e) {
      errors.show('Export failed', [], e);
    }
  }
  $('#download-svg').addEventListener('click', () => void exportAs('svg'));
  $('#download-png').addEventListener('click', () => void exportAs('png'));
}
