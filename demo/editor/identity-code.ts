// The identity panel's short string: shown for the identity, copied, and read back when one is
// pasted (or "seed:…"); what names no one leaves the person as it was, and says why.
import { parseIdentity } from '../../src/index.js';
import type { EditorState } from './state.js';
import { h } from './dom.js';
import { identityText, randomIdentity, type Identity } from './identity.js';

export interface CodeField {
  readonly input: HTMLInputElement;
  readonly error: HTMLElement;
  /** A row for the panel's layout: the string, Copy and Use. */
  row(): HTMLElement;
  showError(message: string | undefined): void;
  /** Another identity was set: what was typed is given up, and its error with it. */
  reset(): void;
  /** Shows the identity's string, unless the person is typing or an error stands. */
  show(identity: Identity): void;
}

export function createCodeField(
  state: EditorState,
  choose: (identity: Identity, seed?: string) => void,
  note: (message: string) => void,
): CodeField {
  const input = h('input', {
    type: 'text',
    id: 'identity-code',
    class: 'id-code',
    spellcheck: 'false',
    autocomplete: 'off',
    'aria-describedby': 'identity-code-help identity-error',
  });
  const error = h('p', { id: 'identity-error', class: 'id-error', role: 'alert', hidden: true });
  /** The field holds what the person is typing: renders leave it alone until it is read. */
  let typing = false;

  function showError(message: string | undefined): void {
    error.textContent = message ?? '';
    error.hidden = message === undefined;
    input.setAttribute('aria-invalid', String(message !== undefined));
  }

  function read(): void {
    typing = false;
    const text = input.value.trim();
    if (!text) return choose({});
    showError(undefined);
    try {
      const identity = /^seed:/i.test(text) ? randomIdentity(state.definition, text.slice(5)) : parseIdentity(text);
      choose(identity, /^seed:/i.test(text) ? text.slice(5) : '');
    } catch (e) {
      showError(`${e instanceof Error ? e.message : String(e)} The person stays as it was.`);
    }
  }
  input.addEventListener('input', () => {
    typing = true;
  });
  input.addEventListener('change', () => {
    if (typing) read();
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      read();
    }
  });

  async function copy(): Promise<void> {
    try {
      await navigator.clipboard.writeText(input.value);
      note('The short string is on the clipboard.');
    } catch {
      input.select();
      note('Copy the selected string (Ctrl+C).');
    }
  }

  return {
    input,
    error,
    row(): HTMLElement {
      return h(
        'div',
        { class: 'id-code-row' },
        input,
        h('button', { type: 'button', id: 'identity-copy', onclick: () => void copy() }, 'Copy'),
        h('button', { type: 'button', id: 'identity-apply', onclick: () => read() }, 'Use'),
      );
    },
    showError,
    reset(): void {
      typing = false;
      showError(undefined);
    },
    show(identity: Identity): void {
      const text = identityText(identity);
      if (!typing && error.hidden) input.value = text;
      input.dataset.identity = text;
    },
  };
}
