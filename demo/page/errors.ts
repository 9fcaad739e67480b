// The custom face card's error box: what could not be loaded, and why, where Facedata says.
import type { FacedataProblem } from '../../src/index.js';
import { $ } from './dom.js';

export interface Errors {
  /** Shows a title and the located problems, or the error's message when there are none. */
  show(title: string, problems: readonly FacedataProblem[], error?: unknown): void;
  clear(): void;
}

export function createErrors(): Errors {
  const box = $('#errors');
  return {
    show(title, problems, error) {
      const heading = document.createElement('p');
      heading.textContent = title;
      const list = document.createElement('ul');
      const items = problems.length
        ? problems.map((p) => {
            const li = document.createElement('li');
            const where = document.createElement('code');
            where.textContent = p.line > 0 ? `${p.file}, line ${p.line}:${p.column}` : p.file;
            li.append(where, ` ${p.element ? `<${p.element}> ` : ''}${p.message}`);
            return li;
          })
        : [
            Object.assign(document.createElement('li'), {
              textContent: error instanceof Error ? error.message : String(error),
            }),
          ];
      list.append(...items);
      box.replaceChildren(heading, list);
      box.hidden = false;
    },
    clear() {
      box.hidden = true;
      box.replaceChildren();
    },
  };
}
