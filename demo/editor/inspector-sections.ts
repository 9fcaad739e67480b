// What the inspector shows for each kind of selection: sections of fields (fields.ts) and of
// other content (lists, buttons, the plot of a mapping). Coordinates of nodes and muscle
// points, a segment's spline type, colour and theme, width, brush widths, opacity and alpha
// mapping, the muscles moving it; a feature's flags, zindex and fills; muscle groups and
// muscles; channels with their influences; an influence's priority, side and mapping.
import { type FaceDefinition, type MappingDef, parseEmotions } from '../../src/index.js';
import {
  channelNameProblem,
  DRAW_COMMANDS,
  findMuscle,
  LIMITS,
  nodePosition,
  nodeUses,
  setMusclePoint,
  setNodePosition,
} from '../../src/tools.js';
import type { EditorState, Selection } from './state.js';
import {
  addInfluence,
  changeSplineType,
  channelDefs,
  channelName,
  formatSet,
  getIn,
  overlayPaths,
  removeInfluence,
  setIn,
  type ChannelRef,
} from './edits.js';
import {
  type Field,
  type Path,
  FieldError,
  checkField,
  colorFields,
  mappingFields,
  numberField,
  readonlyField,
  textField,
  toNumber,
} from './fields.js';
import { mappingPlot } from './plot.js';
import { h } from './dom.js';
import { overlayFileName, readImage } from './io.js';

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

export interface Section {
  readonly title: string;
  readonly fields: readonly Field[];
  /** Content besides the fields (buttons, lists, the plot), made again on every render. */
  readonly extra?: () => HTMLElement | undefined;
}

export interface SectionContext {
  readonly state: EditorState;
  /** Makes an edit, reporting why when it is refused. */
  readonly edit: (label: string, change: (d: FaceDefinition) => FaceDefinition, mergeKey?: string) => void;
}

const SPLINES = [
  ['line', 'line'],
  ['quadraticbezier', 'quadratic Bézier'],
  ['cubicbezier', 'cubic Bézier'],
  ['joiner', 'joiner'],
] as const;

/** The path of a segment by id: [features, fi, segments, si]. */
function segmentPath(def: FaceDefinition, id: string): Path | undefined {
  for (let fi = 0; fi < def.features.length; fi++) {
    const si = def.features[fi]!.segments.findIndex((s) => s.id === id);
    if (si >= 0) return ['features', fi, 'segments', si];
  }
  return undefined;
}

export function sections(def: FaceDefinition, sel: Selection, { state, edit }: SectionContext): Section[] {
  switch (sel.kind) {
    case 'node': {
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
    case 'musclePoint': {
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
    case 'feature': {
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
    case 'segment': {
      const p = segmentPath(def, sel.id);
      if (!p) return [];
      const seg = getIn(def, p) as FaceDefinition['features'][number]['segments'][number];
      const out: Section[] = [];
      const spline: Field = {
        label: 'spline',
        type: 'select',
        options: SPLINES,
        get: (d) => (getIn(d, p) as typeof seg).spline.type,
        set: (d, v) => setIn(d, p, changeSplineType(d, getIn(d, p) as typeof seg, v as typeof seg.spline.type)),
      };
      const brushToggle: Field = {
        label: 'brush stroke',
        type: 'checkbox',
        get: (d) => !!(getIn(d, p) as typeof seg).brush,
        set: (d, v) => {
          const cur = getIn(d, p) as typeof seg;
          return setIn(
            d,
            [...p, 'brush'],
            v
              ? {
                  startWidth: cur.width,
                  maxWidth: cur.width * 2,
                  endWidth: cur.width,
                  color: cur.color,
                  alpha: cur.alpha,
                }
              : undefined,
          );
        },
      };
      out.push({
        title: `Segment ${sel.id}`,
        fields: [
          readonlyField('id', () => sel.id),
          textField('label', [...p, 'label'], { optional: true }),
          spline,
          ...colorFields('colour', [...p, 'color']),
          numberField('width', [...p, 'width'], 0.5),
          numberField('alpha', [...p, 'alpha'], 0.05),
          brushToggle,
        ],
      });
      if (seg.brush) {
        out.push({
          title: 'Brush',
          fields: [
            numberField('start width', [...p, 'brush', 'startWidth'], 0.5),
            numberField('max width', [...p, 'brush', 'maxWidth'], 0.5),
            numberField('end width', [...p, 'brush', 'endWidth'], 0.5),
            ...colorFields('brush colour', [...p, 'brush', 'color']),
            numberField('brush alpha', [...p, 'brush', 'alpha'], 0.05),
          ],
        });
      }
      const muscles = def.muscleGroups.flatMap((g) => g.muscles.map((m) => [m.id, `${g.id}/${m.id}`] as const));
      const alphaToggle: Field = {
        label: 'alpha mapping',
        type: 'checkbox',
        get: (d) => !!(getIn(d, p) as typeof seg).alphaMapping,
        set: (d, v) => {
          const m = d.muscleGroups.find((g) => g.muscles.length)!;
          return setIn(
            d,
            [...p, 'alphaMapping'],
            v
              ? { group: m.id, muscle: m.muscles[0]!.id, mapping: { type: 'sine', x0: 0.05, x1: 0.7, y0: 0, y1: 0.8 } }
              : undefined,
          );
        },
      };
      const alphaFields: Field[] = [alphaToggle];
      if (seg.alphaMapping) {
        alphaFields.push(
          {
            label: 'source muscle',
            type: 'select',
            options: muscles,
            get: (d) => (getIn(d, p) as typeof seg).alphaMapping!.muscle,
            set: (d, v) =>
              setIn(d, [...p, 'alphaMapping'], {
                ...(getIn(d, p) as typeof seg).alphaMapping!,
                muscle: String(v),
                group: findMuscle(d, String(v))!.muscle.group,
              }),
          },
          ...mappingFields([...p, 'alphaMapping', 'mapping'], seg.alphaMapping.mapping),
        );
      }
      out.push({
        title: 'Opacity',
        fields: alphaFields,
        extra: () => {
          const a = (getIn(state.definition, p) as typeof seg | undefined)?.alphaMapping;
          return a
            ? h('div', { class: 'plot-box' }, mappingPlot(a.mapping, { width: 220, height: 90, axes: true }))
            : undefined;
        },
      });
      out.push({
        title: 'Muscles moving its nodes',
        fields: seg.muscles.flatMap((m, i) => [
          readonlyField(
            `${i + 1}: muscle`,
            () => `${m.muscle}${m.node === undefined ? ', every node' : `, node ${m.node}`}`,
          ),
          numberField(`${i + 1}: weight`, [...p, 'muscles', i, 'weight'], 0.05),
        ]),
        extra: () => {
          const sel2 = h(
            'select',
            { 'aria-label': 'muscle to add' },
            ...muscles.map(([id, name]) => h('option', { value: id }, name)),
          );
          const node = h('input', {
            type: 'number',
            min: 0,
            step: 1,
            value: 0,
            'aria-label': 'node number',
            class: 'short',
          });
          const add = h(
            'button',
            {
              type: 'button',
              onclick: () =>
                edit(`add muscle to ${sel.id}`, (d) => {
                  const cur = getIn(d, p) as typeof seg;
                  const mid = sel2.value,
                    group = findMuscle(d, mid)!.muscle.group;
                  return setIn(
                    d,
                    [...p, 'muscles'],
                    [...cur.muscles, { group, muscle: mid, node: node.valueAsNumber || 0, weight: 1 }],
                  );
                }),
            },
            'Add',
          );
          const remove = (i: number) =>
            h(
              'button',
              {
                type: 'button',
                onclick: () =>
                  edit(`remove muscle from ${sel.id}`, (d) =>
                    setIn(
                      d,
                      [...p, 'muscles'],
                      (getIn(d, p) as typeof seg).muscles.filter((_, k) => k !== i),
                    ),
                  ),
              },
              `Remove ${i + 1}`,
            );
          return h(
            'div',
            { class: 'row wrap' },
            sel2,
            node,
            add,
            ...(getIn(state.definition, p) as typeof seg).muscles.map((_, i) => remove(i)),
          );
        },
      });
      return out;
    }
    case 'group': {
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
    case 'muscle': {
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
    case 'channel': {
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
    case 'influence': {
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
    case 'expression': {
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
    case 'overlay': {
      // An image over the face (the hair): where it goes, its size and tint, and its picture,
      // which "Replace image…" swaps for a file from disk (kept in the face as a data: URL
      // until it is saved: saving writes it as a file of its own next to the Facedata).
      const { overlay: o, path: p } = overlayPaths(def)[sel.index]!;
      const shown = (d: FaceDefinition): string => {
        const now = overlayPaths(d)[sel.index]?.overlay,
          u = now?.url ?? '';
        return u.startsWith('data:')
          ? `${u.slice(5, u.search(/[;,]/))} from a file (saved as ${overlayFileName(now!)})`
          : u;
      };
      return [
        {
          title: `Overlay ${o.id}`,
          fields: [
            readonlyField('image', shown),
            numberField('x', [...p, 'x']),
            numberField('y', [...p, 'y']),
            numberField('scale', [...p, 'scale'], 0.05),
            numberField('alpha', [...p, 'alpha'], 0.05),
            optionalNumber('width', [...p, 'width']),
            optionalNumber('height', [...p, 'height']),
            ...(o.tint ? colorFields('tint', [...p, 'tint']) : []),
          ],
          extra: () => {
            const input = h('input', {
              type: 'file',
              id: `overlay-file-${sel.index}`,
              accept: '.svg,.png,image/svg+xml,image/png',
              class: 'visually-hidden',
            });
            input.addEventListener('change', () => {
              const file = input.files?.[0];
              input.value = '';
              if (!file) return;
              void readImage(file, ['image/svg+xml', 'image/png']).then(
                (url) => edit(`replace ${o.id} image`, (d) => setIn(d, [...p, 'url'], url)),
                (e: unknown) =>
                  edit(`replace ${o.id} image`, () => {
                    throw e instanceof Error ? e : new Error(String(e));
                  }),
              );
            });
            return h(
              'div',
              { class: 'row' },
              h('label', { class: 'button', for: `overlay-file-${sel.index}` }, 'Replace image…'),
              input,
            );
          },
        },
      ];
    }
  }
}

/** A number that may be left out (empty): an overlay's width and height (its natural size without them). */
function optionalNumber(label: string, path: Path): Field {
  return {
    label,
    type: 'number',
    step: 1,
    get: (d) => (getIn(d, path) as number | undefined) ?? '',
    set: (d, v) => {
      const text = String(v).trim();
      if (text === '') return setIn(d, path, undefined);
      const n = Number(text);
      if (!(n > 0) || n > LIMITS.magnitude)
        throw new FieldError(
          `"${text}" is not a size: type a number above 0 (face units), or leave it empty for the image's own size`,
        );
      return setIn(d, path, n);
    },
  };
}
