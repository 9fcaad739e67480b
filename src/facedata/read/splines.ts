// Splines and their points, for muscles and segments alike. A point either is new (x, y, and
// an id others may name) or names an earlier point (ref): that is one node, moved as one.

import type { PointDef, SplineDef, SplineType } from '../types.js';
import { POINT_COUNT } from '../types.js';
import type { XmlElement } from '../xml.js';
import { show } from './attrs.js';
import type { ReadContext } from './context.js';

export function readSpline(r: ReadContext, el: XmlElement | undefined, owner: string): SplineDef {
  if (!el) return { type: 'line', points: [] };
  const pointEls = r.check(el);
  const a = r.attrs(el);
  const id = a.str('id');
  r.defineId(el, id);
  const typeName = a.str('type');
  const known = typeName !== undefined && Object.hasOwn(POINT_COUNT, typeName);
  if (typeName !== undefined && !known) {
    r.report(el, `has type ${show(typeName)}; the spline types are ${Object.keys(POINT_COUNT).join(', ')}`);
  }
  const type = (known ? typeName : 'line') as SplineType;
  const points = pointEls.map((p, i) => readPoint(r, p, `~${owner}.${i}`));
  if (known && points.length !== POINT_COUNT[type]) {
    r.report(el, `has ${points.length} point${points.length === 1 ? '' : 's'}; a ${type} has ${POINT_COUNT[type]}`);
  }
  return { ...(id !== undefined && { id }), type, points };
}

function readPoint(r: ReadContext, el: XmlElement, key: string): PointDef {
  r.check(el);
  const a = r.attrs(el);
  const id = a.str('id');
  const ref = a.str('ref');
  if (ref !== undefined) {
    if (a.has('x') || a.has('y'))
      r.report(el, 'has both ref and x/y; a point either is new (x, y) or names an earlier one (ref)');
    if (id !== undefined)
      r.report(el, 'has both id and ref; a ref point is the point it names and has no id of its own');
    const target = r.points.get(ref);
    if (!target) r.pendingPoints.push({ el, ref });
    return { x: target?.x ?? 0, y: target?.y ?? 0, node: ref };
  }
  if (!a.has('x') || !a.has('y')) r.report(el, 'needs x and y, or ref');
  const point: PointDef = { x: a.num('x'), y: a.num('y'), node: id ?? key };
  if (r.defineId(el, id) && id !== undefined) r.points.set(id, point);
  return point;
}
