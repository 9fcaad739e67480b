// The face drawn large (with the debug drawing when on), and a handle over every feature node
// and every muscle spline point. A handle is an SVG element with `data-node` naming its segment
// and node number ("lid_upper:3"; a muscle point: "muscle:jaw:1"); a shared node (the same
// PointDef.node key in several segments) has one handle, which lists every use in `data-uses`.
// Mirrored features get a handle on each half; moving the mirror one moves the node mirrored.
// Handles that lie on one another (the lips' nodes at a closed mouth) are each reachable: a
// click on the selected one, without dragging, selects the next one under the pointer, and a
// note names them all. Drag with the pointer (one undo step per drag), or focus the canvas and use the keys:
// n / Shift+n select the next / previous node (m: muscle point), the arrows move it by 1
// (Shift: 10).
import { evaluate, faceBounds, type Geometry, renderSVG, type Vec2 } from '../../src/index.js';
import {
  findMuscle,
  musclePointAddress,
  nodeAddress,
  nodenumOf,
  nodePosition,
  setMusclePoint,
  setNodePosition,
} from '../../src/tools.js';
import type { EditorState, Selection } from './state.js';
import { s } from './dom.js';
import { patchSvg } from './patch.js';
import type { Report } from './inspector.js';

interface Handle {
  /** data-node, plus "~" for a mirror half's handle. */
  readonly id: string;
  readonly address: string;
  readonly kind: 'node' | 'musclePoint';
  /** Node key, or the muscle id. */
  readonly key: string;
  readonly point: number;
  readonly uses: string;
  readonly mirror: boolean;
  readonly label: string;
  /** On a segment not drawn in this pose (a wrinkle at opacity 0): drawn faint. */
  faint: boolean;
  x: number;
  y: number;
  /** The position edits start from: the definition's (rest) position. */
  restX: number;
  restY: number;
}

export interface Canvas {
  render(): void;
  /** Fits the view to the face (after opening another face). */
  fit(): void;
  readonly svg: SVGSVGElement;
}

const round1 = (v: number): number => Math.round(v * 10) / 10;

/** How near the pointer (face units) a handle's centre is for the handle to lie under it: its radius. */
const HIT = 3.5;

export function createCanvas(
  root: HTMLElement,
  state: EditorState,
  report: Report,
  note: (message: string) => void = () => {},
): Canvas {
  const svg = s('svg', {
    class: 'canvas',
    tabindex: 0,
    role: 'application',
    'aria-label':
      'Face canvas. n and Shift+n select the next and previous node, m the muscle points, the arrow keys move it by 1 unit (Shift: 10), Escape clears the selection.',
  });
  const faceLayer = s('g', { class: 'face-layer' });
  const handleLayer = s('g', { class: 'handle-layer' });
  svg.append(faceLayer, handleLayer);
  root.append(svg);

  let handles: Handle[] = [];
  let byId = new Map<string, SVGElement>();
  let signature = '';
  let gesture = 0;
  let lastDefinition: unknown, lastPreview: unknown, lastDebug: boolean | undefined;

  function fit(): void {
    const b = faceBounds(state.face);
    const m = 12;
    svg.setAttribute('viewBox', `${b.x - m} ${b.y - m} ${b.width + 2 * m} ${b.height + 2 * m}`);
  }

  function collect(g: Geometry): Handle[] {
    const def = state.definition;
    const out: Handle[] = [];
    const seen = new Set<string>();
    // muscle points first, so node handles lie on top of them
    if (state.debug) {
      for (const group of def.muscleGroups) {
        for (const m of group.muscles) {
          m.spline.points.forEach((p, pi) => {
            const address = musclePointAddress(m.id, pi);
            out.push({
              id: `m:${address}`,
              address,
              kind: 'musclePoint',
              key: m.id,
              point: pi,
              uses: address,
              mirror: false,
              label: `muscle ${m.id} point ${pi}`,
              faint: false,
              x: p.x,
              y: p.y,
              restX: p.x,
              restY: p.y,
            });
          });
        }
      }
    }
    def.features.forEach((f) =>
      f.segments.forEach((seg) => {
        const geo = g.segments[seg.id];
        seg.spline.points.forEach((p, pi) => {
          for (const mirror of f.mirrored && Math.abs(p.x) > 1e-9 ? [false, true] : [false]) {
            const id = `${p.node}${mirror ? '~' : ''}`;
            const n = nodenumOf(seg.spline.type, pi);
            const address = nodeAddress(seg.id, n);
            if (seen.has(id)) {
              const h = out.find((x) => x.id === `n:${id}`);
              if (h) {
                (h as { uses: string }).uses += ` ${address}`;
                if (((mirror ? (geo?.mirror?.opacity ?? geo?.opacity) : geo?.opacity) ?? 1) > 0) h.faint = false;
              }
              continue;
            }
            seen.add(id);
            const at: Vec2 = mirror
              ? (geo?.mirror?.points[n] ?? [-(geo?.points[n]?.[0] ?? p.x), geo?.points[n]?.[1] ?? p.y])
              : (geo?.points[n] ?? [p.x, p.y]);
            out.push({
              id: `n:${id}`,
              address,
              kind: 'node',
              key: p.node,
              point: pi,
              uses: address,
              mirror,
              label: `${seg.id} node ${n}${mirror ? ' (mirror half)' : ''}`,
              faint: (mirror ? (geo?.mirror?.opacity ?? geo?.opacity) : geo?.opacity) === 0,
              x: at[0],
              y: at[1],
              restX: p.x,
              restY: p.y,
            });
          }
        });
      }),
    );
    return out;
  }

  function isSelected(h: Handle, sel: Selection | undefined): boolean {
    if (!sel) return false;
    if (h.kind === 'node') return sel.kind === 'node' && sel.key === h.key;
    return sel.kind === 'musclePoint' && sel.muscle === h.key && sel.point === h.point;
  }

  function render(): void {
    const def = state.definition;
    if (def === lastDefinition && state.preview === lastPreview && state.debug === lastDebug) {
      paintSelection();
      return;
    }
    lastDefinition = def;
    lastPreview = state.preview;
    lastDebug = state.debug;
    if (!svg.hasAttribute('viewBox')) fit();
    const text = renderSVG(state.face, state.preview, { debug: state.debug, idPrefix: 'cv' });
    // the drawing's children, without its own <svg> element (the canvas keeps one view box)
    patchSvg(faceLayer, text.slice(text.indexOf('>') + 1, text.lastIndexOf('</svg>')));
    handles = collect(evaluate(state.face, state.preview));
    const sig = handles.map((h) => h.id + h.uses).join(' ');
    if (sig !== signature) {
      signature = sig;
      byId = new Map();
      handleLayer.replaceChildren(
        ...handles.map((h) => {
          const el = h.kind === 'node' ? s('circle', { r: 3.2 }) : s('rect', { width: 5, height: 5, x: -2.5, y: -2.5 });
          el.setAttribute('class', `handle ${h.kind === 'node' ? 'node' : 'muscle-point'}${h.mirror ? ' mirror' : ''}`);
          el.setAttribute('data-node', h.address);
          el.setAttribute('data-uses', h.uses);
          if (h.mirror) el.setAttribute('data-half', 'mirror');
          el.setAttribute('aria-label', h.label);
          el.append(
            s('title', {}, document.createTextNode(`${h.label}${h.uses.includes(' ') ? ` (shared: ${h.uses})` : ''}`)),
          );
          byId.set(h.id, el);
          return el;
        }),
      );
    }
    for (const h of handles) {
      const el = byId.get(h.id)!;
      el.classList.toggle('faint', h.faint);
      // only what moved: an attribute written is a repaint, even with the same value
      const set = (name: string, value: string): void => {
        if (el.getAttribute(name) !== value) el.setAttribute(name, value);
      };
      if (h.kind === 'node') {
        set('cx', String(round1(h.x)));
        set('cy', String(round1(h.y)));
      } else set('transform', `translate(${round1(h.x)} ${round1(h.y)})`);
    }
    paintSelection();
  }

  function paintSelection(): void {
    const sel = state.selection;
    for (const h of handles) byId.get(h.id)?.classList.toggle('selected', isSelected(h, sel));
  }

  /** Moves a handle's node to (x, y) in its half's coordinates. */
  function moveTo(h: Handle, x: number, y: number, mergeKey?: string): void {
    const rx = h.mirror ? -x : x;
    const r =
      h.kind === 'node'
        ? state.edit(`move ${h.address}`, (d) => setNodePosition(d, h.key, round1(rx), round1(y)), mergeKey)
        : state.edit(`move ${h.address}`, (d) => setMusclePoint(d, h.key, h.point, round1(rx), round1(y)), mergeKey);
    if (!r.ok) report(r.error!, r.where && { label: 'Select it', run: () => state.select(r.where) });
  }

  const selectionOf = (h: Handle): Selection =>
    h.kind === 'node'
      ? { kind: 'node', key: h.key, address: h.address, mirror: h.mirror }
      : { kind: 'musclePoint', muscle: h.key, point: h.point };

  /** Screen → face coordinates; the matrix is taken once per drag (reading it forces a layout). */
  function toFace(e: PointerEvent, m: DOMMatrix): Vec2 {
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m);
    return [p.x, p.y];
  }

  const sameHandle = (h: Handle, sel: Selection | undefined): boolean =>
    isSelected(h, sel) && (h.kind !== 'node' || (sel?.kind === 'node' && !!sel.mirror === h.mirror));

  handleLayer.addEventListener('pointerdown', (e) => {
    const target = (e.target as Element).closest('.handle');
    if (!target) return;
    const top = handles.find((x) => byId.get(x.id) === target);
    if (!top) return;
    e.preventDefault();
    svg.focus({ preventScroll: true });
    const matrix = svg.getScreenCTM()?.inverse() ?? new DOMMatrix();
    const start = toFace(e, matrix);
    // every handle under the pointer, the one drawn on top first; the selected one, if it is
    // among them, is the one dragged (so a click picks, and the next press drags what it picked)
    const stack = [
      top,
      ...handles.filter((x) => x !== top && Math.hypot(x.x - start[0], x.y - start[1]) <= HIT).reverse(),
    ];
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
      moveTo(h, rest[0] + p[0] - start[0], rest[1] + p[1] - start[1], key);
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

  svg.addEventListener('keydown', (e) => {
    const sel = state.selection;
    const current = handles.findIndex((h) => sameHandle(h, sel));
    if (e.key === 'n' || e.key === 'N' || e.key === 'm' || e.key === 'M') {
      // n: the feature nodes in turn, m: the muscle points
      e.preventDefault();
      const kind = e.key.toLowerCase() === 'm' ? 'musclePoint' : 'node';
      const ring = handles.filter((x) => x.kind === kind);
      if (!ring.length) return;
      const at = current >= 0 ? ring.indexOf(handles[current]!) : -1;
      const step = e.shiftKey ? -1 : 1;
      const from = at < 0 ? (step > 0 ? -1 : ring.length) : at;
      state.select(selectionOf(ring[(from + step + ring.length) % ring.length]!));
      return;
    }
    if (e.key === 'Escape') {
      state.select(undefined);
      return;
    }
    const dir: Record<string, Vec2> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    const d = dir[e.key];
    if (!d || current < 0) return;
    e.preventDefault();
    const h = handles[current]!;
    const k = e.shiftKey ? 10 : 1;
    // from the definition, not the handle: the last key's edit may not be drawn yet
    const at =
      h.kind === 'node'
        ? nodePosition(state.definition, h.key)
        : findMuscle(state.definition, h.key)?.muscle.spline.points[h.point];
    if (!at) return;
    moveTo(h, (h.mirror ? -at.x : at.x) + d[0] * k, at.y + d[1] * k);
    state.seal();
  });

  return { render, fit, svg };
}
