// The person the identity panel shows: the face with the identity, drawn with the preview's
// expression, at most once a frame and only when either changed.
import { compileFace, renderSVG } from '../../src/index.js';
import type { EditorState } from './state.js';
import { h, perFrame } from './dom.js';
import { personDefinition } from './identity.js';

export interface PersonView {
  readonly element: HTMLElement;
  draw(): void;
}

export function createPersonView(state: EditorState, showError: (message: string) => void): PersonView {
  const element = h('div', { class: 'id-face', role: 'img', 'aria-label': 'The person' });
  let lastDrawn = '';
  const draw = perFrame(() => {
    const key = JSON.stringify([state.identity, state.preview]);
    if (key === lastDrawn && element.dataset.face === String(state.history.depth.past)) return;
    lastDrawn = key;
    try {
      const person = compileFace(personDefinition(state.definition, state.identity));
      element.innerHTML = renderSVG(person, state.preview, { width: 220, idPrefix: 'identity-face-' });
      element.dataset.face = String(state.history.depth.past);
      // what it shows, for a test (or a tool) to wait for: the identity and the expression drawn
      element.dataset.drawn = key;
    } catch (e) {
      showError(`This person cannot be drawn: ${e instanceof Error ? e.message : String(e)}`);
    }
  });
  return { element, draw };
}
