// The inspector's sections for a feature: its flags and zindex, its segments, and each fill's
// drawing commands and the muscles that move it.
import type { FaceDefinition } from '../../../src/index.js';
import { DRAW_COMMANDS } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { type Field, type Path, checkField, colorFields, numberField, readonlyField } from '../fields.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

/** A feature and its fills. */
export function featureSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'feature' }>,
  { state }: SectionContext,
): Section[] {
  const p: Path = ['features', sel.feature];
  const f = def.features[sel.feature]!;
  const fills: Section[] = f.fills.map((fill, i) => {
    const fp: Path = [...p, 'fills', i];
    const fields: Field[] = [];
    // every drawing command with its attributes, in the order Facedata gives them
    fill.commands.forEach((c, ci) => {
      for (const attr of DRAW_COMMANDS[c.op] ?? []) {
        const path = [...fp, 'commands', ci, attr];
        const label = `${ci + 1}. ${c.op} ${attr}`;
        if (attr === 'color') fields.push(...colorFields(label, path));
        else fields.push(numberField(label, path, attr === 'alpha' ? 0.05 : 1));
      }
    });
    // the muscles that move the fill (their displacements add up), each with its weight
    fill.muscles.forEach((m, mi) => {
      const n = fill.muscles.length > 1 ? ` ${mi + 1}` : '';
      fields.push(
        readonlyField(`moved by${n}`, () => `${m.group}/${m.muscle}`),
        numberField(`weight${n}`, [...fp, 'muscles', mi, 'weight'], 0.05),
      );
    });
    return { title: `Fill ${i + 1} (${fill.commands.length} drawing commands)`, fields };
  });
  return [
    {
      title: `Feature ${sel.feature + 1}`,
      fields: [
        checkField('stroked', [...p, 'stroked']),
        checkField('filled', [...p, 'filled']),
        checkField('mirrored', [...p, 'mirrored']),
        checkField('static', [...p, 'static']),
        numberField('zindex', [...p, 'zindex']),
      ],
      extra: () =>
        h(
          'ul',
          { class: 'uses' },
          ...state.definition.features[sel.feature]!.segments.map((s) =>
            h(
              'li',
              {},
              h(
                'button',
                { type: 'button', class: 'link', onclick: () => state.select({ kind: 'segment', id: s.id }) },
                s.id,
              ),
            ),
          ),
        ),
    },
    ...fills,
  ];
}
