// Checks as you edit: after every change (once the edits pause), the face's geometry rules run
// in a worker (checks-worker.ts) on the edited face, and the list shows each broken rule with
// the channel and intensity that breaks it; a click shows that set on the canvas.
import type { RuleViolation } from '../../src/tools.js';
import type { EditorState } from './state.js';
import { h, num } from './dom.js';

/** `gaze`: the face has gaze, so the checks also looked in the nine directions. */
interface Answer {
  id: number;
  violations?: RuleViolation[];
  error?: string;
  ms?: number;
  gaze?: boolean;
}

export function createChecks(root: HTMLElement, state: EditorState, workerUrl: string): { render(): void } {
  let worker: Worker | undefined;
  let id = 0;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let lastDefinition: unknown;
  const status = h('p', { class: 'status', role: 'status' }, 'Checking…');
  const list = h('ul', { class: 'violations' });
  root.replaceChildren(status, list);

  function show(a: Answer): void {
    if (a.id !== id) return; // an answer to an older request
    if (a.error) {
      status.textContent = `The checks could not run: ${a.error}`;
      list.replaceChildren();
      return;
    }
    const v = a.violations ?? [];
    root.dataset.count = String(v.length);
    status.textContent =
      v.length === 0
        ? `Every rule holds (every channel from 0 to 1, every pair of emotions${a.gaze ? ', every channel looking nine ways' : ''}; ${Math.round(a.ms ?? 0)} ms).`
        : `${v.length} rule${v.length === 1 ? '' : 's'} broken:`;
    list.replaceChildren(
      ...v.map((x) =>
        h(
          'li',
          {},
          h(
            'button',
            {
              type: 'button',
              class: 'link',
              'data-channel': x.channel,
              'data-intensity': x.intensity,
              onclick: () => state.setPreview({ ...x.set }),
            },
            `${x.channel} at ${num(x.intensity)}`,
          ),
          `: ${x.message}`,
        ),
      ),
    );
  }

  function run(): void {
    const req = { id: ++id, definition: state.definition };
    root.dataset.state = 'running';
    status.textContent = 'Checking…';
    try {
      worker ??= new Worker(workerUrl, { type: 'module' });
      worker.onmessage = (e: MessageEvent<Answer>) => {
        root.dataset.state = 'done';
        show(e.data);
      };
      worker.onerror = (e) => {
        root.dataset.state = 'done';
        status.textContent = `The checks could not run: ${e.message}`;
      };
      worker.postMessage(req);
    } catch (e) {
      status.textContent = `The checks could not run: ${e instanceof Error ? e.message : String(e)}`;
    }
  }

  function render(): void {
    if (state.definition === lastDefinition) return;
    lastDefinition = state.definition;
    clearTimeout(timer);
    root.dataset.state = 'pending';
    timer = setTimeout(run, 350);
  }

  return { render };
}
