// The inspector's section for a channel (an emotion, an action or a viseme): its id and label,
// and its influences, with a way to add one.
import type { FaceDefinition } from '../../../src/index.js';
import { channelNameProblem } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { addInfluence, channelDefs, channelName, type ChannelRef } from '../edits.js';
import { type Field, type Path, readonlyField, textField } from '../fields.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

/** What else of the face is called `name` (an emotion other than emotion `self`, an action, an expression), for a message. */
function channelOwner(def: FaceDefinition, name: string, self: number): string | undefined {
  const e = def.emotions.findIndex((x, i) => i !== self && x.label === name);
  if (e >= 0) return `the emotion "${name}"`;
  if (def.actions.some((a) => a.id === name)) return `the action "${name}"`;
  if (def.visemes?.some((v) => v.id === name)) return `the viseme "${name}"`;
  if (def.expressions.some((x) => x.id === name)) return `the expression "${name}"`;
  return undefined;
}

const CHANNEL_TITLES = { emotions: 'Emotion', actions: 'Action', visemes: 'Viseme' } as const;

/** A channel and its influences. */
export function channelSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'channel' }>,
  { state, edit }: SectionContext,
): Section[] {
  const c: ChannelRef = { kind: sel.channel, index: sel.index };
  const p: Path = [sel.channel, sel.index];
  const fields: Field[] =
    sel.channel === 'emotions'
      ? [
          readonlyField('id', () => def.emotions[sel.index]!.id),
          textField('label', [...p, 'label'], {
            check: (d, name) => channelNameProblem(name, (n) => channelOwner(d, n, sel.index)),
          }),
        ]
      : [
          readonlyField('id', () => channelDefs(def, sel.channel)[sel.index]!.id),
          textField('label', [...p, 'label'], { optional: true }),
        ];
  return [
    {
      title: `${CHANNEL_TITLES[sel.channel]} ${channelName(def, c)}`,
      fields,
      extra: () => {
        const d = state.definition;
        const list = channelDefs(d, sel.channel)[sel.index]!.influences.map((inf) =>
          h(
            'li',
            {},
            h(
              'button',
              {
                type: 'button',
                class: 'link',
                onclick: () =>
                  state.select({
                    kind: 'influence',
                    channel: sel.channel,
                    index: sel.index,
                    muscle: inf.muscle,
                    ...(inf.side && { side: inf.side }),
                  }),
              },
              `${inf.muscle}${inf.side ? ` (${inf.side})` : ''}`,
            ),
            ` priority ${inf.priority}`,
          ),
        );
        const muscles = d.muscleGroups.flatMap((g) =>
          g.muscles.map((m) => h('option', { value: `${g.id}/${m.id}` }, `${g.id}/${m.id}`)),
        );
        const pick = h('select', { 'aria-label': 'muscle to add an influence on' }, ...muscles);
        const add = h(
          'button',
          {
            type: 'button',
            onclick: () => {
              const [g, m] = pick.value.split('/') as [string, string];
              edit(`add influence ${channelName(d, c)} → ${m}`, (x) => addInfluence(x, c, g, m));
            },
          },
          'Add influence',
        );
        return h('div', {}, h('ul', { class: 'uses' }, ...list), h('div', { class: 'row' }, pick, add));
      },
    },
  ];
}
