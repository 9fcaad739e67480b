// References between elements that may point forward or into another file (a segment naming
// a muscle defined later): recorded as they are read, checked once every file is read.

import type { XmlElement } from '../xml.js';
import { show, type Attrs } from './attrs.js';
import { where, type ReadContext } from './context.js';

/** A group + muscle reference (checked once every file is read); `attr` names the muscle attribute. */
export function muscleRef(
  r: ReadContext,
  el: XmlElement,
  a: Attrs,
  attr = 'muscle',
): { group: string; muscle: string } {
  const group = a.str('group');
  const muscle = a.str(attr);
  if (group !== undefined && muscle !== undefined) r.pendingMuscles.push({ el, group, muscle });
  return { group: group ?? '', muscle: muscle ?? '' };
}

/** Reports each recorded reference that names nothing, the wrong kind, or a point defined later. */
export function checkPendingRefs(r: ReadContext): void {
  for (const { el, ref } of r.pendingPoints) {
    const target = r.ids.get('point')?.get(ref);
    const other = r.otherKind(ref, 'point');
    if (!target && other) r.report(el, `has ref ${show(ref)}, which names a <${other.name}>, not a <point>`);
    else if (!target) r.report(el, `has ref ${show(ref)}, which names no point`);
    else
      r.report(
        el,
        `has ref ${show(ref)}, but that point is defined later, at ${where(target.loc)}; a ref must come after the point it names`,
      );
  }
  for (const { el, group, muscle } of r.pendingMuscles) {
    const actual = r.muscleGroup.get(muscle);
    if (!r.ids.get('musclegroup')?.has(group)) {
      const other = r.otherKind(group, 'musclegroup');
      r.report(
        el,
        other
          ? `names group ${show(group)}, which is a <${other.name}>, not a <musclegroup>`
          : `names group ${show(group)}, which is not defined`,
      );
    } else if (actual === group) continue;
    else if (actual !== undefined)
      r.report(el, `names muscle ${show(muscle)} in group ${show(group)}, but that muscle is in group ${show(actual)}`);
    else r.report(el, `names muscle ${show(muscle)} in group ${show(group)}, which is not defined`);
  }
}
