// The canvas's handles as data: one over every feature node (a shared node, the same
// PointDef.node key in several segments, has one, listing every use) and, with the debug drawing,
// every muscle spline point; a mirrored feature's node has one on each half. Also which handle a
// selection is, the handles that lie under a point, and the edit that moves one. No DOM.
import type { FaceDefinition, Geometry, Vec2 } from '../../src/index.js';
import { musclePointAddress, nodeAddress, nodenumOf, setMusclePoint, setNodePosition } from '../../src/tools.js';
import type { EditorState, Selection } from './state.js';
import type { Report } from './inspector.js';

export interface Handle {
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

export const round1 = (v: number): number => Math.round(v * 10) / 10;

/** How near the pointer (face units) a handle's centre is for the handle to lie under it: its radius. */
export const HIT = 3.5;

/** The handles of a face drawn as `g`: muscle points first (with `debug`), so node handles lie on top of them. */
export function collectHandles(def: FaceDefinition, g: Geometry, debug: boolean): Handle[] {
  return [...(debug ? musclePointHandles(def) : []), ...nodeHandles(def, g)];
}

function musclePointHandles(def: FaceDefinition): Handle[] {
  const out: Handle[] = [];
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
  return out;
}

function nodeHandles(def: FaceDefinition, g: Geometry): Handle[] {
  const out: Handle[] = [];
  const seen = new Set<string>();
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

/** Whether the selection is the handle's node or muscle point (either half). */
export function isSelected(h: Handle, sel: Selection | undefined): boolean {
  if (!sel) return false;
  if (h.kind === 'node') return sel.kind === 'node' && sel.key === h.key;
  return sel.kind === 'musclePoint' && sel.muscle === h.key && sel.point === h.point;
}

/** Whether the selection is this very handle: its node and its half. */
export const sameHandle = (h: Handle, sel: Selection | undefined): boolean =>
  isSelected(h, sel) && (h.kind !== 'node' || (sel?.kind === 'node' && !!sel.mirror === h.mirror));

export const selectionOf = (h: Handle): Selection =>
  h.kind === 'node'
    ? { kind: 'node', key: h.key, address: h.address, mirror: h.mirror }
    : { kind: 'musclePoint', muscle: h.key, point: h.point };

/** Every handle under the point, `top` (the one drawn on top, which was hit) first. */
export function handlesUnder(handles: readonly Handle[], top: Handle, at: Vec2): Handle[] {
  return [top, ...handles.filter((x) => x !== top && Math.hypot(x.x - at[0], x.y - at[1]) <= HIT).reverse()];
}

/** The next handle of a kind after the selected one (before it with `back`), round the ring. */
export function nextOfKind(
  handles: readonly Handle[],
  current: Handle | undefined,
  kind: Handle['kind'],
  back: boolean,
): Handle | undefined {
  const ring = handles.filter((x) => x.kind === kind);
  if (!ring.length) return undefined;
  const at = current ? ring.indexOf(current) : -1;
  const step = back ? -1 : 1;
  const from = at < 0 ? (step > 0 ? -1 : ring.length) : at;
  return ring[(from + step + ring.length) % ring.length];
}

/** Moves a handle's node to (x, y) in its half's coordinates; a refused edit is reported. */
export function moveHandle(
  state: EditorState,
  report: Report,
  h: Handle,
  x: number,
  y: number,
  mergeKey?: string,
): void {
  const rx = h.mirror ? -x : x;
  const r =
    h.kind === 'node'
      ? state.edit(`move ${h.address}`, (d) => setNodePosition(d, h.key, round1(rx), round1(y)), mergeKey)
      : state.edit(`move ${h.address}`, (d) => setMusclePoint(d, h.key, h.point, round1(rx), round1(y)), mergeKey);
  if (!r.ok) report(r.error!, r.where && { label: 'Select it', run: () => state.select(r.where) });
}
