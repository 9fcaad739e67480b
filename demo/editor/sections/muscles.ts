// The inspector's sections for the muscles: a muscle group's drawing style, and a muscle's
// label, rest tension, spline points and the channels that pull it.
import type { FaceDefinition } from '../../../src/index.js';
import { findMuscle } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { type Path, checkField, colorFields, numberField, readonlyField, textField } from '../fields.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

/** A muscle group's colour, width, opacity, visibility and zindex. */
export function groupSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'group' }>,
  _: SectionContext,
): Section[] {
  const gi = def.muscleGroups.findIndex((g) => g.id === sel.group);
  const p: Path = ['muscleGroups', gi];
  return [
    {
      title: `Muscle group ${sel.group}`,
      fields: [
        ...colorFields('colour', [...p, 'color']),
        numberField('width', [...p, 'width'], 0.5),
        numberField('alpha', [...p, 'alpha'], 0.05),
        checkField('visible', [...p, 'visible']),
        numberField('zindex', [...p, 'zindex']),
      ],
    },
  ];
}

/** A muscle, and the channels that pull it. */
export function muscleSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'muscle' }>,
  { state }: SectionContext,
): Section[] {
  const found = findMuscle(def, sel.muscle);
  if (!found) return [];
  const p: Path = ['muscleGroups', found.group, 'muscles', found.index];
  return [
    {
      title: `Muscle ${sel.muscle}`,
      fields: [
        readonlyField('group', () => found.muscle.group),
        textField('label', [...p, 'label'], { optional: true }),
        numberField('rest tension', [...p, 'initTension'], 0.05),
        readonlyField('spline', () => found.muscle.spline.type),
        ...found.muscle.spline.points.flatMap((_, i) => [
          numberField(`point ${i} x`, [...p, 'spline', 'points', i, 'x']),
          numberField(`point ${i} y`, [...p, 'spline', 'points', i, 'y']),
        ]),
      ],
      extra: () => {
        const d = state.definition;
        const users = [
          ...d.emotions.map((e) => [e.label, e.influences] as const),
          ...[...d.actions, ...(d.visemes ?? [])].map((a) => [a.id, a.influences] as const),
        ].filter(([, infl]) => infl.some((x) => x.muscle === sel.muscle));
        return h(
          'p',
          { class: 'note' },
          users.length ? `Pulled by ${users.map(([n]) => n).join(', ')}.` : 'No channel pulls it.',
        );
      },
    },
  ];
}
