// The inspector's section for a named expression: its id, label and emotion set.
import { type FaceDefinition, parseEmotions } from '../../../src/index.js';
import type { Selection } from '../selection.js';
import { formatSet, getIn, setIn } from '../edits.js';
import { type Field, type Path, readonlyField, textField } from '../fields.js';
import type { Section, SectionContext } from './section.js';

/** A named expression; its set is typed as the `emotions` attribute is. */
export function expressionSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'expression' }>,
  _: SectionContext,
): Section[] {
  const p: Path = ['expressions', sel.index];
  const setField: Field = {
    label: 'set',
    type: 'text',
    get: (d) => formatSet(getIn(d, [...p, 'set']) as FaceDefinition['expressions'][number]['set']),
    set: (d, v) => {
      const parsed = parseEmotions(String(v));
      const set = Object.entries(parsed).map(([k, value]) => {
        const m = /^(.*)\.(left|right)$/.exec(k);
        return m ? { channel: m[1]!, side: m[2] as 'left' | 'right', value } : { channel: k, value };
      });
      return setIn(d, [...p, 'set'], set);
    },
  };
  return [
    {
      title: `Expression ${def.expressions[sel.index]!.id}`,
      fields: [
        readonlyField('id', () => def.expressions[sel.index]!.id),
        textField('label', [...p, 'label'], { optional: true }),
        setField,
      ],
    },
  ];
}
