// The editor's messages: one line at a time under the toolbar (an error of an edit, of opening
// a face, a note), and the work kept in the browser that could not be restored.
import { download, forgetUnrestored, type Unrestored } from './io.js';
import { $, h } from './dom.js';

export interface Problem {
  readonly file: string;
  readonly line: number;
  readonly column: number;
  readonly message: string;
}
export interface Action {
  readonly label: string;
  readonly run: () => void;
}

export interface Messages {
  /** Shows a message, with the located problems it lists and a button to what it is about. */
  report(message: string, problems?: readonly Problem[], kind?: 'error' | 'note', action?: Action): void;
  /** An edit's message: an error pointing at what it is about. */
  reportEdit(message: string, action?: Action): void;
  clear(): void;
}

export function createMessages(root: HTMLElement): Messages {
  function report(
    message: string,
    problems: readonly Problem[] = [],
    kind: 'error' | 'note' = 'error',
    action?: Action,
  ): void {
    // the same message again (a field left with the value it refused): kept, so that a click on
    // its button, which left the field, still lands
    const shown = root.querySelector<HTMLElement>('.message');
    if (shown?.dataset.text === message && !problems.length) return;
    root.replaceChildren(
      h(
        'div',
        { class: `message ${kind}`, role: kind === 'error' ? 'alert' : 'status', 'data-text': message },
        h('p', {}, message),
        problems.length
          ? h('ul', {}, ...problems.map((p) => h('li', {}, `${p.file}:${p.line}:${p.column}: ${p.message}`)))
          : '',
        action
          ? h('button', { type: 'button', class: 'link', 'data-action': 'go', onclick: action.run }, action.label)
          : '',
        h('button', { type: 'button', class: 'link', onclick: () => root.replaceChildren() }, 'Dismiss'),
      ),
    );
  }
  return {
    report,
    reportEdit: (message, action) => report(message, [], 'error', action),
    clear: () => root.replaceChildren(),
  };
}

/**
 * Work kept in the browser that could not be restored: said, kept (set aside, so no edit stores
 * over it) and offered for download, until the person forgets it.
 */
export function showUnrestored(list: readonly Unrestored[]): void {
  const box = $('#unrestored');
  box.hidden = list.length === 0;
  box.replaceChildren(...list.map((u) => unrestoredMessage(u, () => showUnrestored(list.filter((x) => x !== u)))));
}

function unrestoredMessage(u: Unrestored, forgotten: () => void): HTMLElement {
  return h(
    'div',
    { class: 'message error', role: 'alert', 'data-key': u.key },
    h(
      'p',
      {},
      `The work kept in this browser on ${new Date(u.at).toLocaleString()} could not be restored: ${u.reason ?? "it does not read as the editor's work"}. ` +
        `It is kept as it was (${u.text.length} characters), and the editor opened another face: download it to keep it or to mend it by hand.`,
    ),
    h(
      'button',
      {
        type: 'button',
        class: 'link',
        'data-action': 'download',
        onclick: () =>
          download({
            name: `grimace-face-editor-work-${u.at.replace(/[:.]/g, '-')}.json`,
            blob: new Blob([u.text], { type: 'application/json' }),
          }),
      },
      'Download it',
    ),
    h(
      'button',
      {
        type: 'button',
        class: 'link',
        'data-action': 'forget',
        onclick: () => {
          forgetUnrestored([u.key]);
          forgotten();
        },
      },
      'Forget it',
    ),
  );
}
