// The toolbar's state from the editor's: undo and redo with what they would do, the debug box,
// the face's title, the unsaved mark, the page's data-* marks the tests wait for, and a line
// saying what is selected (the canvas is one control to a screen reader).
import { findMuscle, nodePosition } from '../../src/tools.js';
import type { EditorState } from './state.js';
import { $ } from './dom.js';

export interface Toolbar {
  render(): void;
  /** Whether the work was restored after a reload (its undo history is gone): said on the undo button. */
  restored: boolean;
}

export function createToolbar(state: EditorState, restored: boolean): Toolbar {
  const undoButton = $<HTMLButtonElement>('#undo'),
    redoButton = $<HTMLButtonElement>('#redo');
  const debugBox = $<HTMLInputElement>('#debug');
  const title = $('#face-title');
  const selectionStatus = $('#selection-status');
  const unsaved = $('#unsaved');
  undoButton.addEventListener('click', () => state.undo());
  redoButton.addEventListener('click', () => state.redo());
  debugBox.addEventListener('change', () => state.setDebug(debugBox.checked));

  const toolbar: Toolbar = {
    restored,
    render(): void {
      undoButton.disabled = !state.history.canUndo;
      redoButton.disabled = !state.history.canRedo;
      undoButton.title = state.history.undoLabel
        ? `Undo: ${state.history.undoLabel} (Ctrl+Z)`
        : toolbar.restored
          ? 'Nothing to undo: the work was restored after a reload, and the undo history starts afresh then'
          : 'Nothing to undo';
      redoButton.title = state.history.redoLabel
        ? `Redo: ${state.history.redoLabel} (Ctrl+Shift+Z)`
        : 'Nothing to redo';
      debugBox.checked = state.debug;
      title.textContent = state.names.join(', ');
      unsaved.hidden = !state.dirty;
      document.documentElement.dataset.dirty = String(state.dirty);
      document.documentElement.dataset.revision = String(state.history.depth.past);
      const text = selectionText(state);
      if (selectionStatus.textContent !== text) selectionStatus.textContent = text;
    },
  };
  return toolbar;
}

/** What is selected, and where a node is, in words. */
export function selectionText(state: EditorState): string {
  const sel = state.selection;
  if (sel?.kind === 'node') {
    const p = nodePosition(state.definition, sel.key);
    return `${sel.address}${sel.mirror ? ' (mirror half)' : ''} at ${p ? `${sel.mirror ? -p.x : p.x}, ${p.y}` : '?'}`;
  }
  if (sel?.kind === 'musclePoint') {
    const p = findMuscle(state.definition, sel.muscle)?.muscle.spline.points[sel.point];
    return `muscle ${sel.muscle} point ${sel.point}${p ? ` at ${p.x}, ${p.y}` : ''}`;
  }
  return '';
}
