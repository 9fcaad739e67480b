// The inspector's sections for a point: a node (its coordinates, and the segments that share it)
// and a muscle's spline point.
import type { FaceDefinition } from '../../../src/index.js';
import { findMuscle, nodePosition, nodeUses, setMusclePoint, setNodePosition } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { getIn } from '../edits.js';
import { type Field, type Path, readonlyField, toNumber } from '../fields.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

/** A node: x and y, its key, and the segments that use it with the muscles that move it there. */
export function nodeSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'node' }>,
  { state }: SectionContext,
): Section[] {
  const uses = nodeUses(def).get(sel.key) ?? [];
  const pos = (d: FaceDefinition) => nodePosition(d, sel.key) ?? { x: 0, y: 0 };
  const coord = (axis: 'x' | 'y'): Field => ({
    label: axis,
    type: 'number',
    step: 1,
    get: (d) => String(Math.round(pos(d)[axis] * 1e4) / 1e4),
    set: (d, v) => {
      const p = pos(d),
        n = toNumber(v);
      return setNodePosition(d, sel.key, axis === 'x' ? n : p.x, axis === 'y' ? n : p.y);
    },
  });
  return [
    {
      title: `Node ${sel.address}`,
      fields: [coord('x'), coord('y'), readonlyField('key', () => sel.key)],
      extra: () => {
        const d = state.definition;
        const list = (nodeUses(d).get(sel.key) ?? []).map((u) => {
          const seg = d.features[u.feature]!.segments[u.segment]!;
          const muscles = seg.muscles
            .filter((m) => m.node === undefined || m.node === u.nodenum)
            .map((m) => `${m.muscle} × ${m.weight}`);
          return h(
            'li',
            {},
            h(
              'button',
              { type: 'button', class: 'link', onclick: () => state.select({ kind: 'segment', id: u.segmentId }) },
              `${u.segmentId}:${u.nodenum}`,
            ),
            `${u.mirrored ? ' (mirrored)' : ''}${u.static ? ' (static)' : ''}${muscles.length ? ` — ${muscles.join(', ')}` : ''}`,
          );
        });
        return h(
          'div',
          {},
          h(
            'p',
            { class: 'note' },
            uses.length > 1
              ? `Shared by ${uses.length} segments: it moves once for all of them.`
              : 'Used by one segment.',
          ),
          h('ul', { class: 'uses' }, ...list),
        );
      },
    },
  ];
}

/** A muscle's spline point: x and y, and a way to its muscle. */
export function musclePointSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'musclePoint' }>,
  { state }: SectionContext,
): Section[] {
  const found = findMuscle(def, sel.muscle);
  if (!found) return [];
  const base: Path = ['muscleGroups', found.group, 'muscles', found.index, 'spline', 'points', sel.point];
  const coord = (axis: 'x' | 'y'): Field => ({
    label: axis,
    type: 'number',
    step: 1,
    get: (d) => String(getIn(d, [...base, axis])),
    set: (d, v) => {
      const n = toNumber(v);
      const p = getIn(d, base) as { x: number; y: number };
      return setMusclePoint(d, sel.muscle, sel.point, axis === 'x' ? n : p.x, axis === 'y' ? n : p.y);
    },
  });
  return [
    {
      title: `Muscle ${sel.muscle}, point ${sel.point}`,
      fields: [coord('x'), coord('y')],
      extra: () =>
        h(
          'button',
          { type: 'button', class: 'link', onclick: () => state.select({ kind: 'muscle', muscle: sel.muscle }) },
          `the muscle ${sel.muscle}`,
        ),
    },
  ];
}
