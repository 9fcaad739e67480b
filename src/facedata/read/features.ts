// <feature>: its segments (a spline, a colour, a brush, an alpha mapping, the muscles that move
// its nodes) and its fills (drawing commands, moved as a whole by their muscles).

import { own, VALUES_SPEC } from '../schema.js';
import type {
  AlphaMappingDef,
  BrushDef,
  Color,
  DrawCommand,
  FeatureDef,
  FillDef,
  FillMuscleDef,
  NodeMuscleDef,
  SegmentDef,
  SplineType,
} from '../types.js';
import { DRAW_COMMANDS, POINT_COUNT } from '../types.js';
import { parseNumber, trimXmlSpace } from '../values.js';
import type { XmlElement } from '../xml.js';
import { show } from './attrs.js';
import type { ReadContext } from './context.js';
import { readMapping } from './mappings.js';
import { muscleRef } from './refs.js';
import { readSpline } from './splines.js';

export function readFeature(r: ReadContext, el: XmlElement): FeatureDef {
  const children = r.check(el);
  const a = r.attrs(el);
  return {
    stroked: a.bool('stroked'),
    filled: a.bool('filled'),
    mirrored: a.bool('mirrored'),
    static: a.bool('static'),
    zindex: a.num('zindex'),
    segments: children.filter((c) => c.name === 'segment').map((c) => readSegment(r, c)),
    fills: children.filter((c) => c.name === 'fill').map((c) => readFill(r, c)),
    loc: el.loc,
  };
}

function readSegment(r: ReadContext, el: XmlElement): SegmentDef {
  const children = r.check(el);
  const child = (name: string): XmlElement | undefined => children.find((c) => c.name === name);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  r.defineId(el, a.str('id'));
  const color = a.color('color');
  const width = a.num('width');
  const spline = readSpline(r, child('spline'), id || r.anonymousOwner());
  const strokestyle = child('strokestyle');
  const brush = strokestyle && readBrush(r, strokestyle, color, width);
  const alphamapping = child('alphamapping');
  const alphaMapping = alphamapping && readAlphaMapping(r, alphamapping);
  // Declaring the same muscle on the same node again replaces the earlier weight; Map keeps
  // the first one's position.
  const muscles = new Map<string, NodeMuscleDef>();
  for (const add of children.filter((c) => c.name === 'addmuscle')) {
    const m = readSegmentMuscle(r, add, spline.type);
    muscles.set(`${m.group}\0${m.muscle}\0${m.node ?? '*'}`, m);
  }
  const label = a.str('label');
  return {
    id,
    ...(label !== undefined && { label }),
    color,
    width,
    alpha: a.num('alpha', 1),
    spline,
    ...(brush && { brush }),
    ...(alphaMapping && { alphaMapping }),
    muscles: [...muscles.values()],
    loc: el.loc,
  };
}

function readBrush(r: ReadContext, el: XmlElement, segmentColor: Color, segmentWidth: number): BrushDef | undefined {
  const [values] = r.check(el);
  const type = r.attrs(el).str('type');
  if (type !== undefined && type !== 'brush')
    r.report(el, `has type ${show(type)}; the only strokestyle type is brush`);
  if (!values || type !== 'brush') return undefined;
  r.check(values, VALUES_SPEC.brush);
  const v = r.attrs(values);
  const maxWidth = v.num('maxwidth', segmentWidth);
  return {
    startWidth: v.num('startwidth', maxWidth),
    maxWidth,
    endWidth: v.num('endwidth', maxWidth),
    color: v.color('color', segmentColor),
    alpha: v.num('alpha', 1),
  };
}

function readAlphaMapping(r: ReadContext, el: XmlElement): AlphaMappingDef | undefined {
  const [mappingEl] = r.check(el);
  const a = r.attrs(el),
    ref = muscleRef(r, el, a, 'sourcemuscle');
  const mapping = mappingEl && readMapping(r, mappingEl);
  return mapping && { ...ref, mapping, ...(a.bool('keepsmall') && { keepSmall: true }) };
}

function readSegmentMuscle(r: ReadContext, el: XmlElement, type: SplineType): NodeMuscleDef {
  r.check(el);
  const a = r.attrs(el);
  const ref = muscleRef(r, el, a);
  const nodenum = a.str('nodenum');
  if (nodenum === undefined) return { ...ref, weight: a.num('weight') };
  const node = parseNumber(trimXmlSpace(nodenum));
  const count = type === 'joiner' ? 6 : POINT_COUNT[type];
  if (node === undefined || !Number.isInteger(node)) {
    r.report(el, `attribute nodenum=${show(nodenum)} is not a node number (a whole number from 0)`);
  } else if (node < 0 || node >= count) {
    r.report(el, `has nodenum ${node}, but a ${type} has ${count} nodes (0–${count - 1})`);
  } else if (type === 'joiner' && (node === 2 || node === 3)) {
    r.report(
      el,
      `has nodenum ${node}: nodes 2 and 3 of a joiner are R1 and R2, derived from its other nodes, so no muscle can move them`,
    );
  }
  return { ...ref, node: node ?? 0, weight: a.num('weight') };
}

function readFill(r: ReadContext, el: XmlElement): FillDef {
  const children = r.check(el);
  const draw = children.find((c) => c.name === 'draw');
  // Several muscles (an extension: gaze moves an iris two ways) add up; the same muscle again
  // replaces the earlier weight, as in a segment.
  const muscles = new Map<string, FillMuscleDef>();
  for (const add of children.filter((c) => c.name === 'addmuscle')) {
    r.check(add);
    const a = r.attrs(add);
    if (a.has('nodenum')) r.report(add, 'has a nodenum, but a fill moves as a whole: its <addmuscle> takes none');
    const m = { ...muscleRef(r, add, a), weight: a.num('weight') };
    muscles.set(`${m.group}\0${m.muscle}`, m);
  }
  const id = r.attrs(el).str('id');
  r.defineId(el, id); // extension: a morph's <move fill> names it
  return {
    ...(id !== undefined && { id }),
    commands: draw ? r.check(draw).map((c) => readDrawCommand(r, c)) : [],
    muscles: [...muscles.values()],
    loc: el.loc,
  };
}

function readDrawCommand(r: ReadContext, el: XmlElement): DrawCommand {
  r.check(el);
  const a = r.attrs(el);
  const command: Record<string, unknown> = { op: el.name };
  for (const name of own(DRAW_COMMANDS, el.name) ?? []) {
    command[name] = name === 'color' ? a.color(name) : a.num(name);
  }
  return command as unknown as DrawCommand;
}
