// The inspector's section for an influence: its priority, side and mapping, the plot of the
// mapping (with a polynomial's terms), and removing it.
import type { FaceDefinition, MappingDef } from '../../../src/index.js';
import type { Selection } from '../selection.js';
import { channelDefs, channelName, getIn, removeInfluence, setIn, type ChannelRef } from '../edits.js';
import { type Field, type Path, mappingFields, numberField } from '../fields.js';
import { mappingPlot } from '../plot.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

/** An influence of a channel on a muscle. */
export function influenceSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'influence' }>,
  { state, edit }: SectionContext,
): Section[] {
  const list = channelDefs(def, sel.channel)[sel.index]!.influences;
  const ii = list.findIndex((i) => i.muscle === sel.muscle && i.side === sel.side);
  if (ii < 0) return [];
  const p: Path = [sel.channel, sel.index, 'influences', ii];
  const c: ChannelRef = { kind: sel.channel, index: sel.index };
  const inf = list[ii]!;
  const sideField: Field = {
    label: 'side',
    type: 'select',
    options: [
      ['', 'both'],
      ['left', 'left (the face’s own)'],
      ['right', 'right'],
    ],
    get: (d) => (getIn(d, [...p, 'side']) as string | undefined) ?? '',
    set: (d, v) => {
      const next = setIn(d, [...p, 'side'], v === '' ? undefined : v);
      queueMicrotask(() => state.select({ ...sel, side: v === '' ? undefined : String(v) } as Selection));
      return next;
    },
  };
  return [
    {
      title: `${channelName(def, c)} → ${sel.muscle}${sel.side ? ` (${sel.side})` : ''}`,
      fields: [
        numberField('priority', [...p, 'priority'], 1),
        sideField,
        ...mappingFields([...p, 'mapping'], inf.mapping),
      ],
      extra: () => {
        const cur = getIn(state.definition, [...p, 'mapping']) as MappingDef | undefined;
        if (!cur) return undefined;
        const terms =
          cur.type === 'polynomial'
            ? h(
                'div',
                { class: 'row' },
                h(
                  'button',
                  {
                    type: 'button',
                    onclick: () =>
                      edit('add term', (d) => {
                        const m = getIn(d, [...p, 'mapping']) as Extract<MappingDef, { type: 'polynomial' }>;
                        return setIn(
                          d,
                          [...p, 'mapping', 'terms'],
                          [...m.terms, { exponent: (m.terms[m.terms.length - 1]?.exponent ?? 0) + 1, value: 0 }],
                        );
                      }),
                  },
                  'Add term',
                ),
                cur.terms.length > 1
                  ? h(
                      'button',
                      {
                        type: 'button',
                        onclick: () =>
                          edit('remove term', (d) => {
                            const m = getIn(d, [...p, 'mapping']) as Extract<MappingDef, { type: 'polynomial' }>;
                            return setIn(d, [...p, 'mapping', 'terms'], m.terms.slice(0, -1));
                          }),
                      },
                      'Remove last term',
                    )
                  : undefined,
              )
            : undefined;
        return h(
          'div',
          {},
          h(
            'div',
            { class: 'plot-box', 'data-plot': 'influence' },
            mappingPlot(cur, { width: 240, height: 100, axes: true }),
          ),
          terms ?? '',
          h(
            'div',
            { class: 'row' },
            h(
              'button',
              {
                type: 'button',
                class: 'danger',
                onclick: () => {
                  const d = state.definition;
                  const k = channelDefs(d, sel.channel)[sel.index]!.influences.findIndex(
                    (i) => i.muscle === sel.muscle && i.side === sel.side,
                  );
                  edit(`remove influence ${channelName(d, c)} → ${sel.muscle}`, (x) => removeInfluence(x, c, k));
                },
              },
              'Remove influence',
            ),
            h(
              'button',
              {
                type: 'button',
                class: 'link',
                onclick: () => state.select({ kind: 'channel', channel: sel.channel, index: sel.index }),
              },
              `all of ${channelName(def, c)}`,
            ),
          ),
        );
      },
    },
  ];
}
