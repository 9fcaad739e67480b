// The focused canvas's keys: n / Shift+n select the next / previous node (m: muscle point),
// the arrows move it by 1 (Shift: 10), Escape clears the selection.
import type { Vec2 } from '../../src/index.js';
import { findMuscle, nodePosition } from '../../src/tools.js';
import type { EditorState } from './state.js';
import type { Report } from './inspector.js';
import { moveHandle, nextOfKind, sameHandle, selectionOf, type Handle } from './handles.js';

const ARROWS: Record<string, Vec2> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

export function wireCanvasKeys(
  svg: SVGSVGElement,
  handles: () => readonly Handle[],
  state: EditorState,
  report: Report,
): void {
  svg.addEventListener('keydown', (e) => {
    const current = handles().find((h) => sameHandle(h, state.selection));
    if (e.key === 'n' || e.key === 'N' || e.key === 'm' || e.key === 'M') {
      // n: the feature nodes in turn, m: the muscle points
      e.preventDefault();
      const next = nextOfKind(handles(), current, e.key.toLowerCase() === 'm' ? 'musclePoint' : 'node', e.shiftKey);
      if (next) state.select(selectionOf(next));
      return;
    }
    if (e.key === 'Escape') {
      state.select(undefined);
      return;
    }
    const d = ARROWS[e.key];
    if (!d || !current) return;
    e.preventDefault();
    const k = e.shiftKey ? 10 : 1;
    // from the definition, not the handle: the last key's edit may not be drawn yet
    const at =
      current.kind === 'node'
        ? nodePosition(state.definition, current.key)
        : findMuscle(state.definition, current.key)?.muscle.spline.points[current.point];
    if (!at) return;
    moveHandle(state, report, current, (current.mirror ? -at.x : at.x) + d[0] * k, at.y + d[1] * k);
    state.seal();
  });
}
