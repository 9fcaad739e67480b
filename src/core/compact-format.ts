// The compact form of a built-in face: its tables and types, shared by the encoder
// (scripts/default-face.mjs, at build time) and the decoder (expandDefinition, below), and
// derived from the reader's own tables of the format, so the three cannot drift. The form is
// positional (arrays instead of objects with keys, no source locations, no muscle or segment
// labels, muscles by index, implicit node keys), so showing a built-in face needs neither the
// network nor the XML parser, and the bundle stays small.
import { DRAW_COMMANDS, POINT_COUNT, type SplineType } from '../facedata/types.js';
import type {
  ActionDef,
  ChannelValueDef,
  Color,
  DrawCommand,
  EmotionDef,
  InfluenceDef,
  FaceDefinition,
  FeatureDef,
  FillDef,
  FillMuscleDef,
  MappingDef,
  MuscleGroupDef,
  NodeMuscleDef,
  MorphDef,
  MorphMoveDef,
  OverlayDef,
  PointDef,
  SegmentDef,
  SourceLocation,
  SplineDef,
  UnderlayGroupDef,
} from '../facedata/types.js';

export const SPLINE_TYPES = Object.keys(POINT_COUNT) as readonly SplineType[];

/** Each drawing command's op and fields, in their compact order. */
export const DRAW_OPS: readonly (readonly string[])[] = Object.entries(DRAW_COMMANDS).map(([op, fields]) => [
  op,
  ...fields,
]);

/** The side of an influence or an expression entry: both, the face's left, its right. */
export const SIDE_CODES = [undefined, 'left', 'right'] as const;

/** rgb, or [rgb, theme] for a themable colour. */
type CColor = number | readonly [number, string];
/**
 * [0, x0, x1, y0, y1] sine, [1, mean, variance, value] gauss; a polynomial: [2, value, …] when x0 is 0 and its
 * exponents are 1, 2, … in order (as in every built-in face), else [3, x0, exponent, value, …].
 */
type CMapping = readonly number[];
/**
 * [type (index in SPLINE_TYPES), [x0, y0, x1, y1, …], shared?]: each point starts a new node
 * (numbered in order over the whole face) unless `shared` — [point, node, point, node, …] —
 * puts it on a node numbered before.
 */
type CSpline = readonly [number, readonly number[], (readonly number[])?];
/** [id, initTension, spline] */
type CMuscle = readonly [string, number, CSpline];
/** [id, color, width, alpha, visible (0/1), zindex, muscles] */
type CGroup = readonly [string, CColor, number, number, number, number, readonly CMuscle[]];
/** [startWidth, maxWidth, endWidth, alpha, color (left out: the segment's)?] */
type CBrush = readonly [number, number, number, number, CColor?];
/**
 * [id, color, width, alpha, spline, [muscle, node (−1: all), weight, …], brush (0: none)?,
 * [muscle, mapping, true (keepsmall)?] (alpha mapping)?]. Muscles are indices in the face's muscle list.
 */
type CSegment = readonly [
  string,
  CColor,
  number,
  number,
  CSpline,
  readonly number[],
  (CBrush | 0)?,
  (readonly [number, CMapping, true?])?,
];
/** [[op (index in DRAW_OPS), its fields…, op, …], [muscle, weight, muscle, weight, …]?, id?] */
type CFill = readonly [readonly (number | CColor)[], (readonly number[])?, string?];
/** [flags (1 stroked, 2 filled, 4 mirrored, 8 static), zindex, segments, fills] */
type CFeature = readonly [number, number, readonly CSegment[], readonly CFill[]];
/** [muscle, priority, mapping, side (0 both, 1 left, 2 right), …] */
type CInfluences = readonly (number | CMapping)[];
/** [id, label, influences] */
type CEmotion = readonly [string, string, CInfluences];
/** [id, label (0: none), influences] */
type CAction = readonly [string, string | 0, CInfluences];
/** [id, influences]: no label (documentation in the XML, like a muscle's). */
type CViseme = readonly [string, CInfluences];
/** [id, label (0: none), [channel, side (0 both, 1 left, 2 right), value, …]] */
type CExpression = readonly [string, string | 0, readonly (string | number)[]];

/**
 * [id, min, max, moves]: no label. Moves one after another, each its kind (index in MOVE_KINDS) and
 * fields: node: segment, node, dx, dy; muscle: muscle, point (−1: all), dx, dy; fill: fill, dx,
 * dy, grow; overlay: overlay, dx, dy, dwidth, dheight; tension: muscle, value.
 */
type CMorph = readonly [string, number, number, readonly (string | number)[]];
/** [kind, id, default (0/1), features, overlays]: no label. */
type CStyle = readonly [string, string, number, readonly CFeature[], readonly Omit<OverlayDef, 'loc' | 'baseUrl'>[]];

/** The kinds of morph move, in their compact order. */
export const MOVE_KINDS = ['node', 'muscle', 'fill', 'overlay', 'tension'] as const;

/**
 * What scripts/default-face.mjs writes: [groups, features, emotions, overlays, underlays, files, actions, expressions,
 * visemes?, morphs?, styles?].
 */
export type CompactDefinition = readonly [
  readonly CGroup[],
  readonly CFeature[],
  readonly CEmotion[],
  readonly Omit<OverlayDef, 'loc' | 'baseUrl'>[],
  readonly Omit<UnderlayGroupDef, 'loc'>[],
  readonly string[],
  readonly CAction[],
  readonly CExpression[],
  (readonly CViseme[])?,
  (readonly CMorph[])?,
  (readonly CStyle[])?,
];

/** Where the built-in face's parts come from, for any message that names a location. */
const BUILT_IN: SourceLocation = Object.freeze({ file: 'built-in face', line: 0, column: 0 });

/**
 * The compact definition as a FaceDefinition, with a location on every part that has one; its morphs are left to
 * expandMorphs (a face shown without an identity needs none).
 */
export function expandDefinition([
  groups,
  features,
  emotions,
  overlays,
  underlays,
  files,
  actions,
  expressions,
  visemes = [],
  ,
  styles,
]: CompactDefinition): FaceDefinition {
  const loc = BUILT_IN;
  const color = (c: CColor): Color => (typeof c === 'number' ? { rgb: c } : { rgb: c[0], theme: c[1] });
  const mapping = (m: CMapping): MappingDef => {
    if (m[0] === 0) return { type: 'sine', x0: m[1]!, x1: m[2]!, y0: m[3]!, y1: m[4]! };
    if (m[0] === 1) return { type: 'gauss', mean: m[1]!, variance: m[2]!, value: m[3]! };
    // 2: x0 0 and a value for each exponent from 1 up; 3: x0, then exponent, value pairs
    const pairs = m[0] === 3,
      terms = [];
    for (let i = pairs ? 2 : 1; i < m.length; i += pairs ? 2 : 1)
      terms.push({ exponent: pairs ? m[i]! : i, value: m[pairs ? i + 1 : i]! });
    return { type: 'polynomial', x0: pairs ? m[1]! : 0, terms };
  };
  let nodes = 0;
  const spline = ([type, xy, shared = []]: CSpline): SplineDef => {
    const points: PointDef[] = [];
    for (let i = 0; i < xy.length / 2; i++) {
      const at = shared.findIndex((p, k) => k % 2 === 0 && p === i);
      points.push({ x: xy[2 * i]!, y: xy[2 * i + 1]!, node: String(at < 0 ? nodes++ : shared[at + 1]) });
    }
    return { type: SPLINE_TYPES[type]!, points };
  };

  const muscleGroups: MuscleGroupDef[] = groups.map(([id, c, width, alpha, visible, zindex, muscles]) => ({
    id,
    color: color(c),
    width,
    alpha,
    visible: visible === 1,
    zindex,
    loc,
    muscles: muscles.map(([mid, initTension, s]) => ({ id: mid, group: id, initTension, spline: spline(s), loc })),
  }));
  const muscleList = muscleGroups.flatMap((g) => g.muscles);
  const muscle = (i: number): { group: string; muscle: string } => ({
    group: muscleList[i]!.group,
    muscle: muscleList[i]!.id,
  });

  const segment = ([id, c, width, alpha, s, nm, brush, alphaMapping]: CSegment): SegmentDef => {
    const muscles: NodeMuscleDef[] = [];
    for (let i = 0; i < nm.length; i += 3) {
      muscles.push(
        nm[i + 1]! < 0
          ? { ...muscle(nm[i]!), weight: nm[i + 2]! }
          : { ...muscle(nm[i]!), node: nm[i + 1]!, weight: nm[i + 2]! },
      );
    }
    const def: { -readonly [K in keyof SegmentDef]: SegmentDef[K] } = {
      id,
      color: color(c),
      width,
      alpha,
      spline: spline(s),
      muscles,
      loc,
    };
    if (brush)
      def.brush = {
        startWidth: brush[0],
        maxWidth: brush[1],
        endWidth: brush[2],
        color: color(brush[4] ?? c),
        alpha: brush[3],
      };
    if (alphaMapping)
      def.alphaMapping = { ...muscle(alphaMapping[0]), mapping: mapping(alphaMapping[1]), keepSmall: alphaMapping[2] };
    return def;
  };
  const fill = ([flat, m, id]: CFill): FillDef => {
    const commands: DrawCommand[] = [];
    for (let i = 0; i < flat.length;) {
      const [op, ...fields] = DRAW_OPS[flat[i++] as number]!;
      const c: Record<string, unknown> = { op };
      for (const k of fields) c[k] = k === 'color' ? color(flat[i++]!) : flat[i++];
      commands.push(c as unknown as DrawCommand);
    }
    const muscles: FillMuscleDef[] = [];
    for (let i = 0; m && i < m.length; i += 2) muscles.push({ ...muscle(m[i]!), weight: m[i + 1]! });
    return { ...(id && { id }), commands, muscles, loc };
  };
  const feature = ([flags, zindex, segments, fills]: CFeature): FeatureDef => ({
    stroked: (flags & 1) > 0,
    filled: (flags & 2) > 0,
    mirrored: (flags & 4) > 0,
    static: (flags & 8) > 0,
    zindex,
    segments: segments.map(segment),
    fills: fills.map(fill),
    loc,
  });
  const featureDefs = features.map(feature);
  const influences = (flat: CInfluences): InfluenceDef[] => {
    const out: InfluenceDef[] = [];
    for (let i = 0; i < flat.length; i += 4) {
      const side = SIDE_CODES[flat[i + 3] as number];
      out.push({
        ...muscle(flat[i] as number),
        priority: flat[i + 1] as number,
        mapping: mapping(flat[i + 2] as CMapping),
        ...(side && { side }),
        loc,
      });
    }
    return out;
  };
  const label = (l: string | 0): { label?: string } => (l === 0 ? {} : { label: l });
  // An emotion, an action or a viseme: its label (an emotion's is its name; 0: none) and influences.
  const channel = ([id, l, flat]: CAction): ActionDef => ({ id, ...label(l), influences: influences(flat), loc });

  return {
    muscleGroups,
    features: featureDefs,
    emotions: emotions.map(channel) as EmotionDef[],
    actions: actions.map(channel),
    visemes: visemes.map(([id, flat]) => channel([id, 0, flat])),
    expressions: expressions.map(([id, l, flat]) => {
      const set: ChannelValueDef[] = [];
      for (let i = 0; i < flat.length; i += 3) {
        const side = SIDE_CODES[flat[i + 1] as number];
        set.push({ channel: flat[i] as string, ...(side && { side }), value: flat[i + 2] as number });
      }
      return { id, ...label(l), set, loc };
    }),
    overlays: overlays.map((o) => ({ ...o, loc })),
    underlays: underlays.map((u) => ({ ...u, loc })),
    // Styles last: their nodes are numbered after the features'.
    ...(styles?.[0] && {
      styles: styles.map(([kind, id, isDefault, f, o]) => ({
        kind,
        id,
        isDefault: isDefault === 1,
        features: f.map(feature),
        overlays: o.map((x) => ({ ...x, loc })),
        loc,
      })),
    }),
    files,
  };
}

/** Move fields after the kind, by kind (MOVE_KINDS); `muscle` is an index in the face's muscle list. */
const MOVE_FIELDS = [
  ['segment', 'node', 'dx', 'dy'],
  ['muscle', 'point', 'dx', 'dy'],
  ['fill', 'dx', 'dy', 'grow'],
  ['overlay', 'dx', 'dy', 'dwidth', 'dheight'],
  ['muscle', 'value'],
];

/**
 * The compact definition's morphs (none: undefined), apart from expandDefinition so that the light entry, which shows
 * faces without identities, does not carry their decoder.
 */
export function expandMorphs(compact: CompactDefinition): MorphDef[] | undefined {
  const muscles = compact[0].flatMap((g) => g[6].map((m) => m[0]));
  return (
    compact[9]?.[0] &&
    compact[9].map(([id, min, max, flat]) => {
      const moves: MorphMoveDef[] = [];
      for (let i = 0; i < flat.length;) {
        const k = flat[i++] as number,
          move: Record<string, unknown> = { kind: MOVE_KINDS[k] };
        for (const f of MOVE_FIELDS[k]!) move[f] = f === 'muscle' ? muscles[flat[i++] as number] : flat[i++];
        if (move.point === -1) delete move.point;
        moves.push(move as unknown as MorphMoveDef);
      }
      return { id, min, max, moves, loc: BUILT_IN };
    })
  );
}
