// Undo and redo from the keys anywhere on the page but in a text field (which has its own).
import type { EditorState } from './state.js';

export function wireUndoKeys(state: EditorState): void {
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const t = e.target as HTMLElement;
    if (
      (t instanceof HTMLInputElement && (t.type === 'text' || t.type === 'number')) ||
      t instanceof HTMLTextAreaElement
    )
      return;
    const k = e.key.toLowerCase();
    if (k === 'z' && !e.shiftKey) {
      e.preventDefault();
      state.undo();
    } else if ((k === 'z' && e.shiftKey) || k === 'y') {
      e.preventDefault();
      state.redo();
    }
  });
}
