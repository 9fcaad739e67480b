// Identities (extensions): <morph>s, continuous parameters whose moves displace nodes, muscle
// points, fills and overlays, and <style>s, discrete choices of features and overlays. A move
// may name a target defined later or in a style, so its target is checked once every file is read.

import { STYLE_KIND } from '../names.js';
import type { MorphDef, MorphMoveDef, SegmentDef, StyleDef } from '../types.js';
import { POINT_COUNT } from '../types.js';
import { parseNumber, trimXmlSpace } from '../values.js';
import type { XmlElement } from '../xml.js';
import { show, type Attrs } from './attrs.js';
import { where, type ReadContext } from './context.js';
import { readFeature } from './features.js';
import { readOverlay } from './overlays.js';

/** The attributes that name a move's target, and what else a move of each takes. */
const MOVE_ATTRS = {
  segment: ['segment', 'node', 'dx', 'dy'],
  muscle: ['muscle', 'point', 'dx', 'dy'],
  fill: ['fill', 'dx', 'dy', 'grow'],
  overlay: ['overlay', 'dx', 'dy', 'dwidth', 'dheight'],
} as const;
type Target = keyof typeof MOVE_ATTRS;
const TARGETS = Object.keys(MOVE_ATTRS) as Target[];

export function readMorph(r: ReadContext, el: XmlElement): MorphDef {
  const children = r.check(el);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  r.defineId(el, a.str('id'));
  const min = a.num('min', -1),
    max = a.num('max', 1);
  if (min >= max) r.report(el, `has min ${min} and max ${max}; min must be less than max`);
  else if (min > 0 || max < 0)
    r.report(el, `has the range ${min} to ${max}, which leaves out 0 (the face as drawn); the range must hold 0`);
  const moves: MorphMoveDef[] = [];
  for (const child of children) {
    const move = child.name === 'tension' ? readTension(r, child) : readMove(r, child);
    if (move) moves.push(move);
  }
  const label = a.str('label');
  return { id, ...(label !== undefined && { label }), min, max, moves, loc: el.loc };
}

function readTension(r: ReadContext, el: XmlElement): MorphMoveDef {
  r.check(el);
  const a = r.attrs(el);
  const muscle = a.str('muscle') ?? '';
  const move = { kind: 'tension', muscle, value: a.num('value') } as const;
  if (a.has('muscle')) r.pendingMoves.push({ el, move });
  return move;
}

function readMove(r: ReadContext, el: XmlElement): MorphMoveDef | undefined {
  r.check(el);
  const a = r.attrs(el);
  const named = TARGETS.filter((t) => a.has(t));
  if (named.length !== 1) {
    r.report(
      el,
      named.length === 0
        ? 'needs a target: segment (with node), muscle, fill or overlay'
        : `names ${named.join(' and ')}; a move names one target (segment, muscle, fill or overlay)`,
    );
    return undefined;
  }
  const target = named[0]!;
  const takes: readonly string[] = MOVE_ATTRS[target];
  for (const name of el.attrs.keys()) {
    if (!takes.includes(name) && !TARGETS.includes(name as Target))
      r.report(el, `has ${name}, which a move of a ${target} does not take (it takes ${takes.slice(1).join(', ')})`);
  }
  const name = a.str(target)!;
  const dx = a.num('dx'),
    dy = a.num('dy');
  let move: MorphMoveDef;
  if (target === 'segment') {
    if (!a.has('node'))
      r.report(el, 'names a segment but no node: give its node number (node="0"), as nodenum in <addmuscle>');
    move = { kind: 'node', segment: name, node: wholeNumber(r, el, a, 'node') ?? 0, dx, dy };
  } else if (target === 'muscle') {
    const point = wholeNumber(r, el, a, 'point');
    move = { kind: 'muscle', muscle: name, ...(point !== undefined && { point }), dx, dy };
  } else if (target === 'fill') {
    move = { kind: 'fill', fill: name, dx, dy, grow: a.num('grow') };
  } else {
    move = { kind: 'overlay', overlay: name, dx, dy, dwidth: a.num('dwidth'), dheight: a.num('dheight') };
  }
  r.pendingMoves.push({ el, move });
  return move;
}

/** A node or point number (a whole number from 0), or undefined when absent or bad (reported). */
function wholeNumber(r: ReadContext, el: XmlElement, a: Attrs, name: string): number | undefined {
  const text = a.str(name);
  if (text === undefined) return undefined;
  const n = parseNumber(trimXmlSpace(text));
  if (n === undefined || !Number.isInteger(n) || n < 0) {
    r.report(el, `attribute ${name}=${show(text)} is not a ${name} number (a whole number from 0)`);
    return undefined;
  }
  return n;
}

export function readStyle(r: ReadContext, el: XmlElement): StyleDef {
  const children = r.check(el);
  const a = r.attrs(el);
  const kind = a.str('kind') ?? '';
  if (a.has('kind') && !STYLE_KIND.test(kind))
    r.report(
      el,
      `has kind ${show(kind)}, which is not a kind name (lower-case letters, digits and _, starting with a letter)`,
    );
  const id = a.str('id') ?? '';
  if (id === 'none') r.report(el, 'has id "none", which means no style of its kind; give the style another id');
  else r.defineId(el, a.str('id'));
  const isDefault = a.bool('default');
  if (isDefault && a.has('kind')) {
    const earlier = r.defaultStyles.get(kind);
    if (earlier)
      r.report(
        el,
        `is a second default for the kind ${show(kind)}: the <style> at ${where(earlier.loc)} is its default already; a kind has at most one`,
      );
    else r.defaultStyles.set(kind, el);
  }
  const label = a.str('label');
  return {
    kind,
    id,
    ...(label !== undefined && { label }),
    isDefault,
    features: children.filter((c) => c.name === 'feature').map((c) => readFeature(r, c)),
    overlays: children.filter((c) => c.name === 'overlay').map((c) => readOverlay(r, c)),
    loc: el.loc,
  };
}

/** Reports each move whose target is not defined (in any file or style), or has no such node or point. */
export function checkMoves(r: ReadContext): void {
  const segments = new Map<string, SegmentDef>();
  const features = [...r.features, ...r.styles.flatMap((s) => s.features)];
  for (const f of features) for (const s of f.segments) if (!segments.has(s.id)) segments.set(s.id, s);
  const muscles = new Map(r.muscleGroups.flatMap((g) => g.muscles.map((m) => [m.id, m] as const)));
  const overlays = new Map([...r.overlays, ...r.styles.flatMap((s) => s.overlays)].map((o) => [o.id, o] as const));
  const missing = (el: XmlElement, kind: string, name: string): void => {
    const other = r.otherKind(name, kind);
    r.report(
      el,
      `names ${kind} ${show(name)}, which ${other ? `is a <${other.name}>, not a <${kind}>` : 'is not defined'}`,
    );
  };
  for (const { el, move } of r.pendingMoves) {
    if (move.kind === 'node') {
      const s = segments.get(move.segment);
      if (!s) {
        missing(el, 'segment', move.segment);
        continue;
      }
      const type = s.spline.type;
      const count = type === 'joiner' ? 6 : POINT_COUNT[type];
      if (move.node >= count)
        r.report(
          el,
          `has node ${move.node}, but segment ${show(move.segment)} is a ${type} with ${count} nodes (0–${count - 1})`,
        );
      else if (type === 'joiner' && (move.node === 2 || move.node === 3))
        r.report(
          el,
          `has node ${move.node}: nodes 2 and 3 of a joiner are R1 and R2, derived from its other nodes, so they cannot be moved`,
        );
    } else if (move.kind === 'muscle' || move.kind === 'tension') {
      const m = muscles.get(move.muscle);
      if (!m) missing(el, 'muscle', move.muscle);
      else if (move.kind === 'muscle' && move.point !== undefined && move.point >= m.spline.points.length) {
        r.report(
          el,
          `has point ${move.point}, but muscle ${show(move.muscle)} has ${m.spline.points.length} points (0–${m.spline.points.length - 1})`,
        );
      }
    } else if (move.kind === 'fill') {
      if (!r.ids.get('fill')?.has(move.fill)) missing(el, 'fill', move.fill);
    } else {
      const o = overlays.get(move.overlay);
      if (!o) missing(el, 'overlay', move.overlay);
      else if ((move.dwidth !== 0 && o.width === undefined) || (move.dheight !== 0 && o.height === undefined)) {
        r.report(
          el,
          `changes the size of overlay ${show(move.overlay)}, which gives no width and height (it is drawn at its image's own size); give the overlay width and height`,
        );
      }
    }
  }
}
