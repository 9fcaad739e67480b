// FaceDefinition to Facedata XML: the reader's inverse. What readFacedata(writeFacedata(d))
// gives back equals d (source locations aside) and compiles to the same face.
//
// Three steps, each a small pure function: place every element in a file and an order (from
// the locations the reader recorded), build an element tree in that order (a shared node
// gets its id where it first appears and a ref after), and print the tree.

import { LIMITS, NOT_XML_CHAR } from './xml.js';
import { ID, RESERVED, THEME_NAME } from './names.js';
import type {
  ActionDef,
  AlphaMappingDef,
  BrushDef,
  Color,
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
  PointDef,
  SegmentDef,
  SourceLocation,
  SplineDef,
  StyleDef,
  UnderlayGroupDef,
  VisemeDef,
} from './types.js';
import { DRAW_COMMANDS } from './types.js';

/** Options of `writeFacedata`. */
export interface WriteOptions {
  /**
   * `'one'` (the default): the whole face in one file. `'original'`: one file per file the face
   * was read from (`definition.files`, in order), each element in the file its `loc.file` names.
   */
  readonly split?: 'one' | 'original';
  /** The file's name when the face is written as one file (default `'facedata.xml'`). */
  readonly name?: string;
}

/** One written file: a name to save it under and its XML text. */
export interface FacedataFile {
  readonly name: string;
  readonly xml: string;
}

/**
 * Writes a face definition (readFacedata's result, or `face.definition`) as Facedata files.
 *
 * The output is valid against dtd/facedata.dtd (but for ids two kinds of element share: the
 * reader allows that, while XML IDs are one namespace per file), indented by two spaces and
 * stable (the same definition gives the same bytes). Numbers are the shortest decimals that read back as the
 * value rounded to 15 significant digits: every number a file can give (up to 15 digits) reads
 * back exactly, and arithmetic noise (0.1 + 0.2) is dropped. Attributes the reader would fill
 * in with a default are written out; labels, `side`, `nodenum` and the overlay extensions only
 * when the definition has them.
 *
 * With `split: 'original'`, an element goes to the file its location names. One without a
 * location in one of `definition.files` goes to the file of the element before it in its list
 * (the next one's, when none is before it; the last file, when no element of the list has a
 * location), and no element goes to an earlier file than the one before it, so the files read
 * in order give every list in its order. When no element at all has a location in one of the
 * files (the built-in face's `getDefaultFace().definition`, or one built in code), there is
 * nothing to split by and the face is written as one file. Names are the last part of each
 * file's URL (`facedata-N.xml` for a source given as a string).
 *
 * Throws a TypeError when a number is not finite or beyond the reader's ±1e6, a colour is not
 * one, a text holds a character XML cannot carry, or a shared node has two positions.
 */
/** The shape writeFacedata reads; what readFacedata returns has it. A Face is named as the easy mistake it is. */
function checkDefinitionArgument(definition: unknown): asserts definition is FaceDefinition {
  const d = definition as Partial<Record<string, unknown>> | null;
  if (typeof d !== 'object' || d === null)
    throw new TypeError(
      `${FN}: definition must be a FaceDefinition (from readFacedata, or a face's face.definition); got ${d === null ? 'null' : typeof d}`,
    );
  if ('definition' in d && typeof d.definition === 'object')
    throw new TypeError(`${FN}: definition must be a FaceDefinition; got a compiled Face: pass face.definition`);
  for (const key of [
    'files',
    'muscleGroups',
    'features',
    'emotions',
    'actions',
    'expressions',
    'overlays',
    'underlays',
  ]) {
    if (!Array.isArray(d[key]))
      throw new TypeError(`${FN}: definition must be a FaceDefinition (from readFacedata); its ${key} is not a list`);
  }
  for (const key of ['visemes', 'morphs', 'styles']) {
    if (d[key] !== undefined && !Array.isArray(d[key]))
      throw new TypeError(`${FN}: definition must be a FaceDefinition (from readFacedata); its ${key} is not a list`);
  }
}

/**
 * The reader's inverse: a `FaceDefinition` as Facedata files `[{ name, xml }]`, valid against the DTD and stable (the
 * same definition gives the same bytes); reading them back gives the same face. Throws a `TypeError` for what Facedata
 * cannot hold.
 */
export function writeFacedata(definition: FaceDefinition, options: WriteOptions = {}): FacedataFile[] {
  checkDefinitionArgument(definition);
  if (typeof options !== 'object' || options === null)
    throw new TypeError(
      `${FN}: options must be an object like { split: 'original' }; got ${options === null ? 'null' : typeof options}`,
    );
  const { split = 'one', name = 'facedata.xml' } = options;
  if (split !== 'one' && split !== 'original')
    throw new TypeError(`${FN}: options.split must be 'one' or 'original'; got ${String(split)}`);
  if (typeof name !== 'string' || name === '') throw new TypeError(`${FN}: options.name must be a non-empty string`);
  const files = fileList(definition);
  const placed = placeTopLevel(definition, files);
  const nodes = new NodeWriter(nodeNames(definition));
  const roots = files.map(() => [] as XmlNode[]);
  // Built in output order: the node writer gives a shared node its id where it first appears.
  for (const run of underlayRuns(placed)) roots[run.file]!.push(run.build(nodes));
  // Without a single location in one of its files there is nothing to split by.
  const located = topLevelLocations(definition).some((loc) => loc?.file && definition.files.includes(loc.file));
  if (split === 'one' || !located) return [{ name, xml: print(roots.flat()) }];
  return roots.map((children, i) => ({ name: files[i]!.name, xml: print(children) }));
}

const FN = 'writeFacedata(definition, options)';

// ---- files and order ------------------------------------------------------------------------

interface OutputFile {
  readonly source: string;
  readonly name: string;
}

/** The definition's files; at least one. */
function fileList(definition: FaceDefinition): OutputFile[] {
  const sources = definition.files.length > 0 ? definition.files : [''];
  const taken = new Set<string>();
  return sources.map((source, i) => ({ source, name: unique(fileName(source, i), taken) }));
}

function topLevelLocations(d: FaceDefinition): (SourceLocation | undefined)[] {
  return [
    d.muscleGroups,
    d.features,
    d.emotions,
    d.actions,
    d.visemes ?? [],
    d.expressions,
    d.overlays,
    d.underlays,
    d.morphs ?? [],
    d.styles ?? [],
  ]
    .flat()
    .map((e) => e.loc);
}

/** The last part of a URL's path ("faces/joy.xml?v=2" → "joy.xml"); a string source (`#2`) has none. */
function fileName(source: string, index: number): string {
  const path = source.split(/[?#]/, 1)[0] ?? '';
  const last = path.slice(path.lastIndexOf('/') + 1);
  if (last === '') return `facedata-${index + 1}.xml`;
  try {
    return decodeURIComponent(last);
  } catch {
    return last; // a lone "%": the name as it is
  }
}

/** Two sources may end in the same name (a/face.xml, b/face.xml): the second becomes face-2.xml. */
function unique(name: string, taken: Set<string>): string {
  const dot = name.lastIndexOf('.');
  const [stem, ext] = dot > 0 ? [name.slice(0, dot), name.slice(dot)] : [name, ''];
  let candidate = name;
  for (let k = 2; taken.has(candidate); k++) candidate = `${stem}-${k}${ext}`;
  taken.add(candidate);
  return candidate;
}

/** An element's place: its file (an index into the output files) and its line and column there. */
interface Placed<T> {
  readonly item: T;
  readonly file: number;
  readonly at: readonly [number, number];
}

/** What goes into <facedata>: an element's kind and how to build it. */
interface TopLevel {
  readonly kind: string;
  readonly build: (nodes: NodeWriter) => XmlNode;
}

/** Every top-level element placed, in output order: file by file, by position within a file. */
function placeTopLevel(d: FaceDefinition, files: readonly OutputFile[]): Placed<TopLevel>[] {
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

/**
 * Places one list's elements (see writeFacedata for the rules), keeping the list's order: the
 * file never decreases along the list, and an element without a position of its own in its
 * file takes the position of its neighbour there.
 */
function place<T extends { readonly loc?: SourceLocation }>(
  items: readonly T[],
  fileOf: (loc: SourceLocation | undefined) => number | undefined,
  fallback: number,
): Placed<T>[] {
  const own = items.map((item) => fileOf(item.loc));
  const first = own.find((f) => f !== undefined) ?? fallback;
  const files: number[] = [];
  const at: (readonly [number, number] | undefined)[] = [];
  items.forEach((item, i) => {
    const before = i > 0 ? files[i - 1]! : first;
    const file = Math.max(own[i] ?? before, before);
    files.push(file);
    at.push(
      own[i] === file ? [item.loc!.line, item.loc!.column] : i > 0 && files[i - 1] === file ? at[i - 1] : undefined,
    );
  });
  // Elements at the start of a file with no position: just before the next one (or at the end).
  for (let i = items.length - 1; i >= 0; i--) {
    at[i] ??= i + 1 < items.length && files[i + 1] === files[i] ? at[i + 1] : [Infinity, 0];
  }
  return items.map((item, i) => ({ item, file: files[i]!, at: at[i]! }));
}

/** Merges lists that are each in order into one: the earliest head first, ties to the earlier list. */
function merge<T>(lists: readonly (readonly Placed<T>[])[]): Placed<T>[] {
  const heads = lists.map(() => 0);
  const out: Placed<T>[] = [];
  for (;;) {
    let best = -1;
    lists.forEach((list, k) => {
      const head = list[heads[k]!];
      if (head && (best < 0 || before(head, lists[best]![heads[best]!]!))) best = k;
    });
    if (best < 0) return out;
    out.push(lists[best]![heads[best]!++]!);
  }
}

function before(a: Placed<unknown>, b: Placed<unknown>): boolean {
  if (a.file !== b.file) return a.file < b.file;
  return a.at[0] < b.at[0] || (a.at[0] === b.at[0] && a.at[1] < b.at[1]);
}

/** The placed elements as built nodes; underlay groups next to each other share one <underlays>. */
function underlayRuns(placed: readonly Placed<TopLevel>[]): { file: number; build: (nodes: NodeWriter) => XmlNode }[] {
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

// ---- nodes: ids, refs and anonymous points ---------------------------------------------------

// The reader's id syntax (names.ts): a node key that is one was written as an id.
const isId = (key: string): boolean => ID.test(key) && key !== RESERVED;

/**
 * The id to write for each node that needs one: its own key when that is an id, and for an
 * anonymous key that several segment points share (a hand-built definition, or the built-in
 * face's, has those; the reader's never) a new one named after its first point ("lip.3").
 * Muscle points are not nodes, so only segments count.
 */
function nodeNames(d: FaceDefinition): Map<string, string> {
  const names = new Map<string, string>();
  for (const p of allSplines(d).flatMap((s) => s.points)) if (isId(p.node)) names.set(p.node, p.node);
  const uses = new Map<string, { count: number; first: string }>();
  for (const s of allFeatures(d).flatMap((f) => f.segments)) {
    s.spline.points.forEach((p, i) => {
      const use = uses.get(p.node);
      if (use) use.count++;
      else uses.set(p.node, { count: 1, first: `${s.id}.${i}` });
    });
  }
  const ids = allIds(d);
  for (const [key, { count, first }] of uses) {
    if (count < 2 || names.has(key)) continue;
    const base = isId(first) ? first : 'node';
    let id = base;
    for (let k = 2; ids.has(id) || !isId(id); k++) id = `${base}_${k}`;
    ids.add(id);
    names.set(key, id);
  }
  return names;
}

/** Every id the file may hold (a generated node id must be none of them: XML IDs are one namespace). */
function allIds(d: FaceDefinition): Set<string> {
  return new Set([
    ...d.muscleGroups.flatMap((g) => [g.id, ...g.muscles.map((m) => m.id)]),
    ...allFeatures(d).flatMap((f) => [
      ...f.segments.map((s) => s.id),
      ...f.fills.flatMap((fl) => (fl.id === undefined ? [] : [fl.id])),
    ]),
    ...[
      ...d.emotions,
      ...d.actions,
      ...(d.visemes ?? []),
      ...d.expressions,
      ...d.overlays,
      ...(d.morphs ?? []),
      ...(d.styles ?? []),
    ].map((e) => e.id),
    ...(d.styles ?? []).flatMap((s) => s.overlays.map((o) => o.id)),
    ...allSplines(d).flatMap((s) => [...(s.id === undefined ? [] : [s.id]), ...s.points.map((p) => p.node)]),
  ]);
}

function allSplines(d: FaceDefinition): SplineDef[] {
  return [
    ...d.muscleGroups.flatMap((g) => g.muscles.map((m) => m.spline)),
    ...allFeatures(d).flatMap((f) => f.segments.map((s) => s.spline)),
  ];
}

/** The features outside styles and in them. */
function allFeatures(d: FaceDefinition): FeatureDef[] {
  return [...d.features, ...(d.styles ?? []).flatMap((s) => s.features)];
}

/** Writes points in output order: a named node's first point carries id, x and y, the rest a ref. */
class NodeWriter {
  private readonly written = new Map<string, PointDef>();
  constructor(private readonly names: ReadonlyMap<string, string>) {}

  point(p: PointDef, isNode: boolean): XmlNode {
    const id = isNode || isId(p.node) ? this.names.get(p.node) : undefined;
    if (id === undefined) return element('point', { x: p.x, y: p.y });
    const first = this.written.get(p.node);
    if (!first) {
      this.written.set(p.node, p);
      return element('point', { id, x: p.x, y: p.y });
    }
    if (!sameNumber(first.x, p.x) || !sameNumber(first.y, p.y)) {
      throw new TypeError(
        `${FN}: node ${JSON.stringify(p.node)} is at (${first.x}, ${first.y}) and at (${p.x}, ${p.y}); the points of one node share one position`,
      );
    }
    return element('point', { ref: id });
  }
}

const sameNumber = (a: number, b: number): boolean => a === b || (Number.isNaN(a) && Number.isNaN(b));

// ---- the element tree ------------------------------------------------------------------------

type AttrValue = string | number | boolean | Color;

interface XmlNode {
  readonly name: string;
  /** In the DTD's order; undefined values are left out. */
  readonly attrs: Readonly<Record<string, AttrValue | undefined>>;
  readonly children: readonly XmlNode[];
  /** Printed on one line with its children (a mapping reads best so). */
  readonly inline: boolean;
}

function element(name: string, attrs: XmlNode['attrs'], children: readonly XmlNode[] = [], inline = false): XmlNode {
  return { name, attrs, children, inline };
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
    .map((v) => `${v.channel}${v.side ? `.${v.side}` : ''}:${formatNumber(v.value, `<expression id="${e.id}"> set`)}`)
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

// ---- printing ---------------------------------------------------------------------------------

const INDENT = '  ';

function print(children: readonly XmlNode[]): string {
  const lines = ['<?xml version="1.0" encoding="UTF-8"?>'];
  printNode(element('facedata', {}, children), '', '', lines);
  return lines.join('\n') + '\n';
}

/** Appends the node's lines; `path` names its ancestors for error messages. */
function printNode(node: XmlNode, indent: string, path: string, lines: string[]): void {
  const where = `${path}<${node.name}${typeof node.attrs.id === 'string' ? ` id="${node.attrs.id}"` : ''}>`;
  const open = `${indent}<${node.name}${attributes(node, where)}`;
  if (node.children.length === 0) lines.push(`${open}/>`);
  else if (node.inline) lines.push(`${open}>${node.children.map((c) => inlineNode(c, where)).join('')}</${node.name}>`);
  else {
    lines.push(`${open}>`);
    for (const child of node.children) printNode(child, indent + INDENT, where, lines);
    lines.push(`${indent}</${node.name}>`);
  }
}

function inlineNode(node: XmlNode, path: string): string {
  const where = `${path}<${node.name}>`;
  const open = `<${node.name}${attributes(node, where)}`;
  return node.children.length === 0
    ? `${open}/>`
    : `${open}>${node.children.map((c) => inlineNode(c, where)).join('')}</${node.name}>`;
}

function attributes(node: XmlNode, where: string): string {
  let text = '';
  for (const [name, value] of Object.entries(node.attrs)) {
    if (value !== undefined) text += ` ${name}="${attributeText(value, `${where} ${name}`)}"`;
  }
  return text;
}

function attributeText(value: AttrValue, where: string): string {
  if (typeof value === 'number') return formatNumber(value, where);
  if (typeof value === 'boolean') return String(value);
  if (typeof value === 'string') return escapeAttribute(value, where);
  return formatColor(value, where);
}

/**
 * The shortest decimal that reads back as the value rounded to 15 significant digits: a
 * decimal of up to 15 digits survives the trip through a double exactly, so what a file said
 * comes back as it was, and the noise of arithmetic beyond that goes. No "e+" (not an NMTOKEN).
 */
export function formatNumber(value: number, where = 'a number'): string {
  if (typeof value !== 'number' || !Number.isFinite(value) || Math.abs(value) > LIMITS.magnitude) {
    throw new TypeError(`${FN}: ${where} is ${String(value)}; a number must be finite and within ±${LIMITS.magnitude}`);
  }
  if (Object.is(value, -0)) return '-0';
  return String(Number(value.toPrecision(15))).replace('e+', 'e');
}

/** 0xRRGGBB, or theme:0xRRGGBB for a themable colour. */
function formatColor(color: Color, where: string): string {
  const { rgb, theme } = color;
  if (!Number.isInteger(rgb) || rgb < 0 || rgb > 0xffffff)
    throw new TypeError(`${FN}: ${where} has rgb ${String(rgb)}; a colour is an integer from 0 to 0xFFFFFF`);
  if (theme !== undefined && !THEME_NAME.test(theme))
    throw new TypeError(
      `${FN}: ${where} has theme ${JSON.stringify(theme)}; a theme name is lower case letters, digits and hyphens`,
    );
  const hex = `0x${rgb.toString(16).toUpperCase().padStart(6, '0')}`;
  return theme === undefined ? hex : `${theme}:${hex}`;
}

const ESCAPES: Readonly<Record<string, string>> = {
  '&': '&amp;',
  '<': '&lt;',
  '>': '&gt;',
  '"': '&quot;',
  '\t': '&#9;',
  '\n': '&#10;',
  '\r': '&#13;',
};

/**
 * The value as a double-quoted attribute; tab, LF and CR as references, which XML keeps (literal ones it reads as
 * spaces).
 */
function escapeAttribute(value: string, where: string): string {
  const bad = value.search(NOT_XML_CHAR);
  if (bad >= 0) {
    const code = value.codePointAt(bad)!.toString(16).toUpperCase().padStart(4, '0');
    throw new TypeError(`${FN}: ${where} holds the character U+${code}, which XML cannot carry`);
  }
  return value.replace(/[&<>"\t\n\r]/g, (c) => ESCAPES[c]!);
}
