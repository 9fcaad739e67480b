// The inspector's sections for a segment: its spline type, colour and theme, width and opacity;
// its brush widths; its alpha mapping with the plot; the muscles moving its nodes.
import type { FaceDefinition } from '../../../src/index.js';
import { findMuscle } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { changeSplineType, getIn, setIn } from '../edits.js';
import { type Field, type Path, colorFields, mappingFields, numberField, readonlyField, textField } from '../fields.js';
import { mappingPlot } from '../plot.js';
import { h } from '../dom.js';
import type { Section, SectionContext } from './section.js';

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

/** A segment: the segment, its brush (when it has one), its opacity and its muscles. */
export function segmentSections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'segment' }>,
  { state, edit }: SectionContext,
): Section[] {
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
