// Dragging a handle with the pointer, one undo step per drag. Handles that lie on one another
// (the lips' nodes at a closed mouth) are each reachable: a click on the selected one, without
// dragging, selects the next one under the pointer, and a note names them all.
import type { Vec2 } from '../../src/index.js';
import type { EditorState } from './state.js';
import type { Report } from './inspector.js';
import { handlesUnder, moveHandle, sameHandle, selectionOf, type Handle } from './handles.js';

/** What the drag reads from the canvas: the handles drawn now, and which one an element is. */
export interface DragHost {
  readonly svg: SVGSVGElement;
  readonly handleLayer: SVGGElement;
  handles(): readonly Handle[];
  handleOf(el: Element): Handle | undefined;
}

/** Screen → face coordinates; the matrix is taken once per drag (reading it forces a layout). */
function toFace(e: PointerEvent, m: DOMMatrix): Vec2 {
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m);
  return [p.x, p.y];
}

export function wireDrag(host: DragHost, state: EditorState, report: Report, note: (message: string) => void): void {
  const { svg, handleLayer } = host;
  let gesture = 0;
  handleLayer.addEventListener('pointerdown', (e) => {
    const target = (e.target as Element).closest('.handle');
    if (!target) return;
    const top = host.handleOf(target);
    if (!top) return;
    e.preventDefault();
    svg.focus({ preventScroll: true });
    const matrix = svg.getScreenCTM()?.inverse() ?? new DOMMatrix();
    const start = toFace(e, matrix);
    // every handle under the pointer, the one drawn on top first; the selected one, if it is
    // among them, is the one dragged (so a click picks, and the next press drags what it picked)
    const stack = handlesUnder(host.handles(), top, start);
    const selected = stack.find((x) => sameHandle(x, state.selection));
    const h = selected ?? top;
    state.select(selectionOf(h));
    if (stack.length > 1 && !selected)
      note(
        `${stack.length} handles lie here: ${stack.map((x) => x.label).join(', ')}. Click again to select the next one.`,
      );
    // the shown position minus the rest position: where the muscles have it now
    const rest: Vec2 = [h.mirror ? -h.restX : h.restX, h.restY];
    const key = `drag ${++gesture}`;
    let moved = false;
    try {
      (target as Element).setPointerCapture(e.pointerId);
    } catch {
      /* a synthetic pointer (the benchmark's) has nothing to capture */
    }
    const move = (ev: PointerEvent): void => {
      const p = toFace(ev, matrix);
      if (!moved && Math.hypot(p[0] - start[0], p[1] - start[1]) < 0.5) return; // a click's jitter is not a drag
      moved = true;
      moveHandle(state, report, h, rest[0] + p[0] - start[0], rest[1] + p[1] - start[1], key);
    };
    const up = (ev: Event): void => {
      target.removeEventListener('pointermove', move as EventListener);
      target.removeEventListener('pointerup', up);
      target.removeEventListener('pointercancel', up);
      state.seal();
      // a click on the selected handle, where others lie too: the next of them
      if (!moved && selected && stack.length > 1 && ev.type === 'pointerup') {
        const next = stack[(stack.indexOf(selected) + 1) % stack.length]!;
        state.select(selectionOf(next));
        note(
          `Selected ${next.label} (${stack.indexOf(next) + 1} of the ${stack.length} handles here: ${stack.map((x) => x.label).join(', ')}). Click again for the next one.`,
        );
      }
    };
    target.addEventListener('pointermove', move as EventListener);
    target.addEventListener('pointerup', up);
    target.addEventListener('pointercancel', up);
  });
}
