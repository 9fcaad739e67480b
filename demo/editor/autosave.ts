// The work goes to the browser's storage once the edits pause, and when the page is left; a
// page left with unsaved changes asks first.
import type { EditorState } from './state.js';
import { store } from './io.js';

export interface Autosave {
  /** Stores the work now. */
  keep(): void;
  /** Stores the work once the edits pause. */
  schedule(): void;
}

export function createAutosave(state: EditorState, report: (problem: string) => void): Autosave {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const keep = (): void => {
    clearTimeout(timer);
    timer = undefined;
    const problem = store({ definition: state.definition, names: [...state.names], dirty: state.dirty });
    if (problem) report(problem);
    document.documentElement.dataset.stored = String(state.history.depth.past);
  };
  const schedule = (): void => {
    clearTimeout(timer);
    timer = setTimeout(keep, 250);
  };
  addEventListener('beforeunload', (e) => {
    if (timer !== undefined) keep();
    if (!state.dirty) return;
    e.preventDefault();
    e.returnValue = '';
  });
  addEventListener('pagehide', () => {
    if (timer !== undefined) keep();
  });
  return { keep, schedule };
}
