// The writer's second step: each part of a definition as its element, in the DTD's attribute
// order, with the defaults the reader would fill in written out.
import type {
  ActionDef,
  AlphaMappingDef,
  BrushDef,
  DrawCommand,
  EmotionDef,
  ExpressionDef,
  FaceDefinition,
  FeatureDef,
  FillDef,
  InfluenceDef,
  MappingDef,
  MorphDef,
  MorphMoveDef,
  MuscleDef,
  MuscleGroupDef,
  NodeMuscleDef,
  OverlayDef,
  SegmentDef,
  SourceLocation,
  SplineDef,
  StyleDef,
  UnderlayGroupDef,
  VisemeDef,
} from '../types.js';
import { DRAW_COMMANDS } from '../types.js';
import type { NodeWriter } from './node-ids.js';
import { merge, place, type OutputFile, type Placed } from './order.js';
import { numberText } from './print.js';
import { element, FN, type AttrValue, type XmlNode } from './tree.js';

/** What goes into <facedata>: an element's kind and how to build it. */
interface TopLevel {
  readonly kind: string;
  readonly build: (nodes: NodeWriter) => XmlNode;
}

/** Every top-level element placed, in output order: file by file, by position within a file. */
export function placeTopLevel(d: FaceDefinition, files: readonly OutputFile[]): Placed<TopLevel>[] {
  const index = new Map<string, number>();
  files.forEach((f, i) => index.has(f.source) || index.set(f.source, i));
  const fileOf = (loc: SourceLocation | undefined): number | undefined => (loc?.file ? index.get(loc.file) : undefined);
  const list = <T extends { readonly loc?: SourceLocation }>(
    items: readonly T[],
    kind: string,
    build: (item: T, nodes: NodeWriter) => XmlNode,
  ) =>
    place(items, fileOf, files.length - 1).map((p) => ({
      ...p,
      item: { kind, build: (nodes: NodeWriter) => build(p.item, nodes) },
    }));
  return merge([
    list(d.muscleGroups, 'musclegroup', muscleGroupNode),
    list(d.features, 'feature', featureNode),
    list(d.emotions, 'emotion', (e) => emotionNode(e)),
    list(d.actions, 'action', (a) => actionNode(a)),
    list(d.visemes ?? [], 'viseme', (v) => visemeNode(v)),
    list(d.expressions, 'expression', (e) => expressionNode(e)),
    list(d.overlays, 'overlay', (o) => overlayNode(o)),
    list(d.underlays, 'underlaygroup', (g) => underlayGroupNode(g)),
    list(d.morphs ?? [], 'morph', (m) => morphNode(m)),
    list(d.styles ?? [], 'style', styleNode),
  ]);
}

/** The placed elements as built nodes; underlay groups next to each other share one <underlays>. */
export function underlayRuns(
  placed: readonly Placed<TopLevel>[],
): { file: number; build: (nodes: NodeWriter) => XmlNode }[] {
  const runs: { file: number; build: (nodes: NodeWriter) => XmlNode; groups?: TopLevel[] }[] = [];
  for (const { item, file } of placed) {
    const last = runs[runs.length - 1];
    if (item.kind !== 'underlaygroup') runs.push({ file, build: item.build });
    else if (last?.groups && last.file === file) last.groups.push(item);
    else {
      const groups = [item];
      runs.push({
        file,
        groups,
        build: (nodes) =>
          element(
            'underlays',
            {},
            groups.map((g) => g.build(nodes)),
          ),
      });
    }
  }
  return runs;
}

function muscleGroupNode(g: MuscleGroupDef, nodes: NodeWriter): XmlNode {
  const attrs = { id: g.id, color: g.color, width: g.width, alpha: g.alpha, visible: g.visible, zindex: g.zindex };
  return element(
    'musclegroup',
    attrs,
    g.muscles.map((m) => muscleNode(m, nodes)),
  );
}

function muscleNode(m: MuscleDef, nodes: NodeWriter): XmlNode {
  return element('muscle', { id: m.id, label: m.label, inittension: m.initTension }, [
    splineNode(m.spline, nodes, false),
  ]);
}

function splineNode(s: SplineDef, nodes: NodeWriter, isNode: boolean): XmlNode {
  return element(
    'spline',
    { id: s.id, type: s.type },
    s.points.map((p) => nodes.point(p, isNode)),
  );
}

function featureNode(f: FeatureDef, nodes: NodeWriter): XmlNode {
  const attrs = { stroked: f.stroked, filled: f.filled, mirrored: f.mirrored, static: f.static, zindex: f.zindex };
  // Segments and fills are two lists in the definition; in the file they interleave as they did.
  const children = merge<() => XmlNode>([
    place(f.segments, () => 0, 0).map((p) => ({ ...p, item: () => segmentNode(p.item, nodes) })),
    place(f.fills, () => 0, 0).map((p) => ({ ...p, item: () => fillNode(p.item) })),
  ]);
  return element(
    'feature',
    attrs,
    children.map((c) => c.item()),
  );
}

function segmentNode(s: SegmentDef, nodes: NodeWriter): XmlNode {
  return element('segment', { id: s.id, label: s.label, color: s.color, width: s.width, alpha: s.alpha }, [
    splineNode(s.spline, nodes, true),
    ...(s.brush ? [brushNode(s.brush)] : []),
    ...(s.alphaMapping ? [alphaMappingNode(s.alphaMapping)] : []),
    ...s.muscles.map(nodeMuscleNode),
  ]);
}

function brushNode(b: BrushDef): XmlNode {
  const values = element('values', {
    startwidth: b.startWidth,
    maxwidth: b.maxWidth,
    endwidth: b.endWidth,
    color: b.color,
    alpha: b.alpha,
  });
  return element('strokestyle', { type: 'brush' }, [values], true);
}

function alphaMappingNode(a: AlphaMappingDef): XmlNode {
  return element('alphamapping', { group: a.group, sourcemuscle: a.muscle, keepsmall: a.keepSmall || undefined }, [
    mappingNode(a.mapping),
  ]);
}

function nodeMuscleNode(m: NodeMuscleDef): XmlNode {
  return element('addmuscle', { group: m.group, muscle: m.muscle, nodenum: m.node, weight: m.weight });
}

function fillNode(f: FillDef): XmlNode {
  const muscles = f.muscles.map((m) => element('addmuscle', { group: m.group, muscle: m.muscle, weight: m.weight }));
  return element('fill', { id: f.id }, [element('draw', {}, f.commands.map(drawNode)), ...muscles]);
}

function drawNode(c: DrawCommand): XmlNode {
  // Object.hasOwn: an op named "constructor" must not find Object's.
  if (!Object.hasOwn(DRAW_COMMANDS, c.op))
    throw new TypeError(
      `${FN}: ${JSON.stringify(c.op)} is not a drawing command (${Object.keys(DRAW_COMMANDS).join(', ')})`,
    );
  const values = c as unknown as Readonly<Record<string, AttrValue>>;
  return element(c.op, Object.fromEntries(DRAW_COMMANDS[c.op]!.map((n) => [n, values[n]])));
}

function emotionNode(e: EmotionDef): XmlNode {
  return element('emotion', { id: e.id, label: e.label }, e.influences.map(influenceNode));
}

function actionNode(a: ActionDef): XmlNode {
  return element('action', { id: a.id, label: a.label }, a.influences.map(influenceNode));
}

function visemeNode(v: VisemeDef): XmlNode {
  return element('viseme', { id: v.id, label: v.label }, v.influences.map(influenceNode));
}

function influenceNode(i: InfluenceDef): XmlNode {
  return element('addinfluence', { group: i.group, muscle: i.muscle, priority: i.priority, side: i.side }, [
    mappingNode(i.mapping),
  ]);
}

function mappingNode(m: MappingDef): XmlNode {
  const [values, params] = mappingParts(m);
  return element('mapping', { type: m.type }, [element('values', values), ...params], true);
}

function mappingParts(m: MappingDef): [XmlNode['attrs'], XmlNode[]] {
  if (m.type === 'sine') return [{ x0: m.x0, x1: m.x1, y0: m.y0, y1: m.y1 }, []];
  if (m.type === 'gauss') return [{ mean: m.mean, variance: m.variance, value: m.value }, []];
  if (m.type === 'polynomial')
    return [{ x0: m.x0 }, m.terms.map((t) => element('param', { exponent: t.exponent, value: t.value }))];
  throw new TypeError(
    `${FN}: ${JSON.stringify((m as { type: unknown }).type)} is not a mapping type (sine, gauss, polynomial)`,
  );
}

/** The set in the emotions grammar: "AU1.left:0.4 AU17:0.3". */
function expressionNode(e: ExpressionDef): XmlNode {
  const set = e.set
    .map((v) => `${v.channel}${v.side ? `.${v.side}` : ''}:${numberText(v.value, `<expression id="${e.id}"> set`)}`)
    .join(' ');
  return element('expression', { id: e.id, label: e.label, set });
}

function overlayNode(o: OverlayDef): XmlNode {
  return element('overlay', {
    id: o.id,
    url: o.url,
    x: o.x,
    y: o.y,
    scale: o.scale,
    alpha: o.alpha,
    width: o.width,
    height: o.height,
    tint: o.tint,
  });
}

function morphNode(m: MorphDef): XmlNode {
  return element('morph', { id: m.id, label: m.label, min: m.min, max: m.max }, m.moves.map(moveNode));
}

function moveNode(m: MorphMoveDef): XmlNode {
  switch (m.kind) {
    case 'node':
      return element('move', { segment: m.segment, node: m.node, dx: m.dx, dy: m.dy });
    case 'muscle':
      return element('move', { muscle: m.muscle, point: m.point, dx: m.dx, dy: m.dy });
    case 'fill':
      return element('move', { fill: m.fill, dx: m.dx, dy: m.dy, grow: m.grow });
    case 'overlay':
      return element('move', { overlay: m.overlay, dx: m.dx, dy: m.dy, dwidth: m.dwidth, dheight: m.dheight });
    case 'tension':
      return element('tension', { muscle: m.muscle, value: m.value });
  }
  throw new TypeError(
    `${FN}: ${JSON.stringify((m as { kind: unknown }).kind)} is not a kind of morph move (node, muscle, fill, overlay, tension)`,
  );
}

function styleNode(s: StyleDef, nodes: NodeWriter): XmlNode {
  // Features and overlays are two lists in the definition; in the file they interleave as they did.
  const children = merge<() => XmlNode>([
    place(s.features, () => 0, 0).map((p) => ({ ...p, item: () => featureNode(p.item, nodes) })),
    place(s.overlays, () => 0, 0).map((p) => ({ ...p, item: () => overlayNode(p.item) })),
  ]);
  return element(
    'style',
    { kind: s.kind, id: s.id, label: s.label, default: s.isDefault || undefined },
    children.map((c) => c.item()),
  );
}

function underlayGroupNode(g: UnderlayGroupDef): XmlNode {
  const images = g.images.map((i) =>
    element('image', { id: i.id, url: i.url, dx: i.dx, dy: i.dy, alpha: i.alpha, scale: i.scale }),
  );
  return element('underlaygroup', { id: g.id, base_url: g.baseUrl }, images);
}
