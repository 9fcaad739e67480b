// The geometry rules a face keeps in every pose, as the built-in face does: lids and lips never
// cross or fold over, the brows stay above the lids, the irises stay in the eyes, the lower lip
// keeps its red, no moving point leaves the head, mirrored halves meet on the midline without
// a corner, and nothing jumps between nearby intensities. One implementation, used by the tests
// of the built-in face (tests/unit/default-face*.test.ts) and by the face editor
// (demo/editor/checks.ts), which runs them on the face being edited and points at the channel
// and intensity that breaks one.
//
// The rules name segments by id (RuleSegments); a face without some of them simply has fewer
// rules. Everything here works on evaluate()'s plain Geometry, both halves of it.
import type { EmotionSet, EvaluateOptions, Face, Geometry, Vec2 } from './types.js';
import type { DrawCommand } from '../facedata/types.js';
import { evaluate } from './evaluate.js';
import { gazeSet, hasGaze } from './gaze.js';

// ------------------------------------------------------------------------------ curve measures

/** A point of a cubic Bézier given by its four points. */
export function cubic(p: readonly Vec2[], t: number): Vec2 {
  const u = 1 - t;
  const [a, b, c, d] = p as [Vec2, Vec2, Vec2, Vec2];
  return [
    u * u * u * a[0] + 3 * u * u * t * b[0] + 3 * u * t * t * c[0] + t * t * t * d[0],
    u * u * u * a[1] + 3 * u * u * t * b[1] + 3 * u * t * t * c[1] + t * t * t * d[1],
  ];
}

/** n + 1 points along a cubic Bézier. */
export const sample = (p: readonly Vec2[], n = 48): Vec2[] => Array.from({ length: n + 1 }, (_, i) => cubic(p, i / n));

/** y of a sampled curve (x monotonic) at x, by linear interpolation; undefined outside it. */
export function yAt(curve: readonly Vec2[], x: number): number | undefined {
  for (let i = 0; i + 1 < curve.length; i++) {
    const [x0, y0] = curve[i]!;
    const [x1, y1] = curve[i + 1]!;
    if ((x0 - x) * (x1 - x) <= 0 && x0 !== x1) return y0 + ((x - x0) / (x1 - x0)) * (y1 - y0);
  }
  return undefined;
}

/** Whether a sampled curve runs one way in x (does not fold over). */
export const monotonicX = (curve: readonly Vec2[]): boolean => {
  const sign = Math.sign(curve[curve.length - 1]![0] - curve[0]![0]);
  return curve.every((p, i) => i === 0 || Math.sign(p[0] - curve[i - 1]![0]) !== -sign);
};

/** The largest gap (lower − upper) between two curves: how far the eye or mouth is open. */
export function maxGap(upper: readonly Vec2[], lower: readonly Vec2[]): number {
  let gap = -Infinity;
  for (const [x, y] of upper) {
    const yl = yAt(lower, x);
    if (yl !== undefined) gap = Math.max(gap, yl - y);
  }
  return gap;
}

/**
 * The smallest gap (lower − upper) between two curves that share their end points, over the
 * inner 90 % of their span; negative when they cross.
 */
export function minGap(upper: readonly Vec2[], lower: readonly Vec2[]): number {
  const xs = upper.map((p) => p[0]);
  const lo = Math.min(...xs),
    hi = Math.max(...xs),
    margin = 0.05 * (hi - lo);
  let gap = Infinity;
  for (let i = 0; i <= 40; i++) {
    const x = lo + margin + ((hi - lo - 2 * margin) * i) / 40;
    const yu = yAt(upper, x),
      yl = yAt(lower, x);
    if (yu !== undefined && yl !== undefined) gap = Math.min(gap, yl - yu);
  }
  return gap;
}

/** Whether a point lies inside a closed polygon (even-odd). */
export function insidePolygon(polygon: readonly Vec2[], [x, y]: Vec2): boolean {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i]!,
      [xj, yj] = polygon[j]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The head outline of a mirrored face (both halves) as a polygon, from its neutral segments. */
export function headPolygon(
  points: (id: string) => readonly Vec2[],
  ids: readonly string[] = ['head_crown', 'head_cheek', 'head_jaw'],
): Vec2[] {
  const half = ids.flatMap((id) => sample(points(id), 24));
  return [
    ...half,
    ...half
      .slice()
      .reverse()
      .map(([x, y]): Vec2 => [-x, y]),
  ];
}

// ------------------------------------------------------------------------------------- halves

/** The face's own sides: the defined half of a mirrored face is its right (x < 0). */
export type Half = 'right' | 'left';
const reflect = (p: readonly Vec2[]): Vec2[] => p.map(([x, y]): Vec2 => [-x, y]);

/** A segment's half, in drawn coordinates: `right` the half as defined, `left` its mirror. */
export function half(g: Geometry, id: string, side: Half): { points: Vec2[]; opacity: number } {
  const s = g.segments[id];
  if (!s) throw new Error(`no segment ${id}`);
  if (side === 'right') return { points: s.points, opacity: s.opacity };
  return s.mirror
    ? { points: s.mirror.points, opacity: s.mirror.opacity }
    : { points: reflect(s.points), opacity: s.opacity };
}

/** A half as if it were the defined one (x < 0), so that one set of rules checks both. */
export const asDefined = (g: Geometry, id: string, side: Half): Vec2[] =>
  side === 'right' ? half(g, id, side).points : reflect(half(g, id, side).points);

// -------------------------------------------------------------------------------------- rules

/** The segments the rules look at, by id. */
export interface RuleSegments {
  /** The upper and the lower lid (cubics sharing their corners). */
  readonly lids: readonly [string, string];
  /** The brow, which stays above the upper lid. */
  readonly brow: string;
  /** The upper and the lower lip's inner edges (cubics sharing the corner). */
  readonly lips: readonly [string, string];
  /** The lower lip's outer edge, which stays below its inner edge. */
  readonly lowerLipEdge: string;
  /** The head outline's segments, in order (one half). */
  readonly head: readonly string[];
}

/** The built-in face's segments. */
export const BUILT_IN_SEGMENTS: RuleSegments = {
  lids: ['lid_upper', 'lid_lower'],
  brow: 'brow_line',
  lips: ['lip_upper', 'lip_lower'],
  lowerLipEdge: 'lip_lower_edge',
  head: ['head_crown', 'head_cheek', 'head_jaw'],
};

/** A jump: a node moving this far (face units) or an opacity changing this much between two steps. */
export interface JumpLimits {
  readonly move: number;
  readonly opacity: number;
}
const JUMP_LIMITS: JumpLimits = { move: 6, opacity: 0.25 };

// -------------------------------------------------------------------------------------- irises

/** An eye's iris: a circle a fill of the eye's feature draws, and that fill's index in face.fills. */
export interface Iris {
  readonly fill: number;
  /** Its centre as drawn at rest (the pupil's centre), and its radius. */
  readonly x: number;
  readonly y: number;
  readonly radius: number;
}

/**
 * Each half's iris, `right` (x < 0, as defined) and `left`: in the fills of the lids' feature,
 * the largest circle whose centre lies inside that half's eye at rest. Missing for a half whose
 * eye has no circle in it (a face drawn another way has no iris rule).
 */
export function findIrises(
  face: Face,
  neutral: Geometry,
  lids: readonly [string, string],
): Partial<Record<Half, Iris>> {
  const seg = face.segments.find((s) => s.id === lids[0]);
  const out: Partial<Record<Half, Iris>> = {};
  if (!seg) return out;
  for (const side of ['right', 'left'] as const) {
    const outline = [...sample(half(neutral, lids[0], side).points), ...sample(half(neutral, lids[1], side).points)];
    for (const fill of face.features[seg.feature]!.fills) {
      for (const c of face.fills[fill]!.commands) {
        if (!isCircle(c) || !insidePolygon(outline, [c.x, c.y])) continue;
        if (!out[side] || c.radius > out[side].radius) out[side] = { fill, x: c.x, y: c.y, radius: c.radius };
      }
    }
  }
  return out;
}
const isCircle = (c: DrawCommand): c is Extract<DrawCommand, { op: 'drawCircle' }> => c.op === 'drawCircle';

/** An eye's lids, each sampled from the outer corner to the inner one (x monotonic). */
export interface EyeLids {
  readonly upper: readonly Vec2[];
  readonly lower: readonly Vec2[];
}

/**
 * Where an eye's pupil (its iris's centre, moved by the fill) leaves the eye, or undefined while
 * it is inside. A closing or squinting lid may cover the pupil, as real lids do, so a closed
 * eye has no inside of its own; "inside" is: between the eye corners, at least an iris radius
 * from each (the iris reaches past neither corner), and between the lids of the eye as it is
 * (`now`) or as it rests (`rest`), whichever are open wider there. So gaze never takes the
 * pupil out of the eye's opening at rest or out of a wider-open eye, whatever the lids do.
 * Lids and pupil in the defined half's coordinates (asDefined).
 */
export function pupilOutside(now: EyeLids, rest: EyeLids, pupil: Vec2, radius: number): string | undefined {
  const xs = now.upper.map((p) => p[0]);
  const lo = Math.min(...xs),
    hi = Math.max(...xs),
    [x, y] = pupil;
  if (x < lo + radius || x > hi - radius) return 'beyond the eye corner';
  let top = Infinity,
    bottom = -Infinity;
  for (const eye of [now, rest]) {
    const yu = yAt(eye.upper, x),
      yl = yAt(eye.lower, x);
    if (yu !== undefined && yl !== undefined && yl > yu) {
      top = Math.min(top, yu);
      bottom = Math.max(bottom, yl);
    }
  }
  if (y < top) return 'above the upper lid';
  if (y > bottom) return 'below the lower lid';
  return undefined;
}

/** The rules of one face, measured against its neutral pose. */
export interface RuleChecker {
  /** Every rule the geometry breaks, on both halves, as messages (empty when all hold). */
  broken(g: Geometry): string[];
  /** Where the set, raised from 0 to its values in `steps` steps, jumps: messages naming the step. */
  jumps(set: EmotionSet, options?: EvaluateOptions & { steps?: number; limits?: Partial<JumpLimits> }): string[];
  readonly neutral: Geometry;
}

/** The rules for a face; those whose segments (or their cubic shape) the face lacks are left out. */
export function ruleChecker(face: Face, segments: RuleSegments = BUILT_IN_SEGMENTS): RuleChecker {
  const neutral = evaluate(face, {});
  const byId = new Map(face.segments.map((s) => [s.id, s]));
  const isCubic = (id: string): boolean => byId.get(id)?.type === 'cubicbezier';
  const mirrored = (id: string): boolean => face.features[byId.get(id)!.feature]!.mirrored;
  const isStatic = (id: string): boolean => face.definition.features[byId.get(id)!.feature]?.static === true;
  const ids = face.segments.map((s) => s.id);
  const lids = segments.lids.every(isCubic);
  const brow = lids && isCubic(segments.brow);
  const lips = segments.lips.every(isCubic);
  const edge = lips && byId.has(segments.lowerLipEdge);
  const head =
    segments.head.length > 0 && segments.head.every(isCubic)
      ? headPolygon((id) => neutral.segments[id]!.points, segments.head)
      : undefined;
  const moving = ids.filter((id) => !isStatic(id) && !segments.head.includes(id));
  const irises = lids ? findIrises(face, neutral, segments.lids) : {};
  const eyeAt = (g: Geometry, side: Half): EyeLids => ({
    upper: sample(asDefined(g, segments.lids[0], side)),
    lower: sample(asDefined(g, segments.lids[1], side)).reverse(),
  });
  const restingEyes = {
    right: lids ? eyeAt(neutral, 'right') : undefined,
    left: lids ? eyeAt(neutral, 'left') : undefined,
  };
  /** Mirrored segments that end on the midline: [id, end node, its neighbouring control point]. */
  const midlineEnds: [string, number, number][] = face.segments.flatMap((s): [string, number, number][] => {
    if (!mirrored(s.id) || s.type === 'line' || isStatic(s.id)) return [];
    const p = neutral.segments[s.id]!.points,
      last = p.length - 1,
      joiner = s.type === 'joiner';
    const out: [string, number, number][] = [];
    if (p[0]![0] === 0) out.push([s.id, 0, joiner ? 2 : 1]);
    if (p[last]![0] === 0) out.push([s.id, last, joiner ? 3 : last - 1]);
    return out;
  });

  function broken(g: Geometry): string[] {
    const out: string[] = [];
    for (const side of ['right', 'left'] as const) {
      if (lids) {
        const upper = sample(asDefined(g, segments.lids[0], side)),
          lower = sample(asDefined(g, segments.lids[1], side)).reverse();
        if (!monotonicX(upper) || !monotonicX(lower)) out.push(`${side}: a lid folds over`);
        const gap = minGap(upper, lower);
        if (gap < -0.01) out.push(`${side}: lids cross (${gap.toFixed(2)})`);
        if (brow && !(minGap(sample(asDefined(g, segments.brow, side)).reverse(), upper) > 4))
          out.push(`${side}: brow on the lid`);
        // the pupil stays in the eye: the fill's offset is on screen, the lids here as defined
        const iris = irises[side];
        if (iris) {
          const [ox, oy] = g.fills[iris.fill]!.offset,
            sx = side === 'right' ? 1 : -1;
          const pupil: Vec2 = [sx * (iris.x + ox), iris.y + oy];
          const where = pupilOutside({ upper, lower }, restingEyes[side]!, pupil, iris.radius);
          if (where) out.push(`${side}: the pupil at ${fmt([iris.x + ox, iris.y + oy])} is ${where}`);
        }
      }
      if (lips) {
        const lipU = sample(asDefined(g, segments.lips[0], side)),
          lipL = sample(asDefined(g, segments.lips[1], side)).reverse();
        if (!monotonicX(lipU) || !monotonicX(lipL)) out.push(`${side}: a lip folds over`);
        const gap = minGap(lipU, lipL);
        if (gap < -0.5) out.push(`${side}: lips cross (${gap.toFixed(2)})`);
        if (edge) {
          // the lower lip keeps some red: its outer edge stays below its inner edge
          const inner = sample(asDefined(g, segments.lips[1], side));
          for (const p of asDefined(g, segments.lowerLipEdge, side)) {
            const y = yAt(inner, p[0]);
            if (y !== undefined && p[1] < y + 3)
              out.push(`${side}: the lower lip's outer edge at ${fmt(p)} meets its inner edge`);
          }
        }
      }
      if (head) {
        for (const id of moving) {
          for (const p of half(g, id, side).points)
            if (!insidePolygon(head, p)) out.push(`${side}: ${id} leaves the head at ${fmt(p)}`);
        }
      }
    }
    // the halves meet on the midline: the end stays on x = 0, both halves share it, and it lies
    // between the two neighbouring control points (no tent, no notch)
    for (const [id, end, next] of midlineEnds) {
      const r = half(g, id, 'right').points,
        l = half(g, id, 'left').points;
      if (Math.abs(r[end]![0]) > 1e-9 || Math.abs(l[end]![0]) > 1e-9) out.push(`${id} leaves the midline`);
      if (Math.abs(r[end]![1] - l[end]![1]) > 1e-9) out.push(`${id}: the halves do not meet`);
      const m = r[end]!,
        a = r[next]!,
        b = l[next]!;
      const ua: Vec2 = [a[0] - m[0], a[1] - m[1]],
        ub: Vec2 = [b[0] - m[0], b[1] - m[1]];
      const la = Math.hypot(...ua),
        lb = Math.hypot(...ub);
      if (la > 1e-6 && lb > 1e-6 && Math.abs(ua[0] * ub[1] - ua[1] * ub[0]) / (la * lb) > 0.01)
        out.push(`${id} meets its mirror at a corner`);
    }
    return out;
  }

  function jumps(
    set: EmotionSet,
    options: EvaluateOptions & { steps?: number; limits?: Partial<JumpLimits> } = {},
  ): string[] {
    const { steps = 40, limits = {}, ...evaluateOptions } = options;
    const { move, opacity } = { ...JUMP_LIMITS, ...limits };
    const out: string[] = [];
    let prev = evaluate(face, {}, evaluateOptions);
    for (let i = 1; i <= steps; i++) {
      const g = evaluate(
        face,
        Object.fromEntries(Object.entries(set).map(([k, v]) => [k, (v * i) / steps])),
        evaluateOptions,
      );
      for (const id of ids) {
        for (const side of ['right', 'left'] as const) {
          const p = half(g, id, side),
            q = half(prev, id, side);
          p.points.forEach((pt, k) => {
            if (Math.hypot(pt[0] - q.points[k]![0], pt[1] - q.points[k]![1]) >= move)
              out.push(`${i}/${steps}: ${id} node ${k} (${side})`);
          });
          if (Math.abs(p.opacity - q.opacity) >= opacity) out.push(`${i}/${steps}: ${id} opacity (${side})`);
        }
      }
      prev = g;
    }
    return out;
  }

  return { broken, jumps, neutral };
}

const fmt = (p: Vec2): string => `${Math.round(p[0] * 100) / 100},${Math.round(p[1] * 100) / 100}`;

// ------------------------------------------------------------------------------ a whole face

/** One broken rule: the channel (or set) and intensity it breaks at, and what breaks. */
export interface RuleViolation {
  /** The emotion set that breaks the rule. */
  readonly set: EmotionSet;
  /**
   * The channel swept (an emotion label or action id), the pair as "a + b", or a channel at 1
   * looking somewhere as "joy + gaze 1, -0.5" (", exaggeration 2" when only that breaks it;
   * "neutral + gaze …" for gaze alone).
   */
  readonly channel: string;
  /** Its intensity (for a pair, each at this intensity). */
  readonly intensity: number;
  readonly rule: 'shape' | 'jump';
  readonly message: string;
}

/** What checkGeometryRules sweeps. */
export interface FaceCheckOptions {
  /** Channels to sweep (default: every emotion and action of the face). */
  readonly channels?: readonly string[];
  /** Also every pair of these emotions at 0.75 and 1 (default: the face's emotions). */
  readonly pairs?: readonly string[];
  /** Intensities the shape rules are checked at (default 0.1, 0.25, 0.5, 0.75, 0.9, 1). */
  readonly levels?: readonly number[];
  /** Steps of the jump sweep from 0 to 1 (default 40; 0 sweeps nothing). */
  readonly steps?: number;
  /**
   * Exaggerations each channel's levels are checked at (default [1]; the gaze and viseme
   * checks take 1 and 2 always): [1, 2] also checks every channel at its furthest.
   */
  readonly exaggerations?: readonly number[];
  readonly segments?: RuleSegments;
  /** At most this many violations per channel (default 1: the first, the lowest intensity). */
  readonly perChannel?: number;
  /**
   * For a face with gaze (AU61–AU64): each channel at 1 is also checked looking in every
   * direction of this grid (x and y each over these values, −1…1), plain and at exaggeration 2
   * (default −1, 0, 1: the nine directions; [] checks no gaze).
   */
  readonly gaze?: readonly number[];
  /**
   * Visemes, each at 1 over every emotion and named expression of the face at 0.5 and 1 (and
   * over none), at exaggeration 1 and 2: speech over any expression (default: the face's
   * visemes among `channels`; [] checks none).
   */
  readonly visemes?: readonly string[];
}

/**
 * Checks every rule over a face's channels: each alone at several intensities (and the jump
 * sweep from 0 to 1), and pairs of emotions. Returns the violations found, each naming the
 * channel and the intensity, lowest intensity first within a channel.
 */
export function checkGeometryRules(face: Face, options: FaceCheckOptions = {}): RuleViolation[] {
  const checker = ruleChecker(face, options.segments);
  const channels = options.channels ?? face.channels;
  const pairs = options.pairs ?? face.emotions;
  const levels = options.levels ?? [0.1, 0.25, 0.5, 0.75, 0.9, 1];
  const perChannel = options.perChannel ?? 1;
  const out: RuleViolation[] = [];
  const steps = options.steps ?? 40;
  const exaggerations = options.exaggerations ?? [1];
  for (const channel of channels) {
    const found: RuleViolation[] = [];
    levels: for (const exaggeration of exaggerations) {
      const named = exaggeration === 1 ? channel : `${channel}, exaggeration ${exaggeration}`;
      for (const v of levels) {
        const set = { [channel]: v };
        for (const message of checker.broken(evaluate(face, set, { exaggeration })))
          found.push({ set, channel: named, intensity: v, rule: 'shape', message });
        if (found.length >= perChannel) break levels;
      }
    }
    for (const message of steps > 0 ? checker.jumps({ [channel]: 1 }, { steps }) : []) {
      const i = Number(message.slice(0, message.indexOf('/')));
      found.push({
        set: { [channel]: i / steps },
        channel,
        intensity: i / steps,
        rule: 'jump',
        message: `jumps at ${message}`,
      });
      break;
    }
    found.sort((a, b) => a.intensity - b.intensity);
    out.push(...found.slice(0, perChannel));
  }
  if (hasGaze(face)) out.push(...gazeViolations(face, checker, channels, options.gaze ?? [-1, 0, 1]));
  out.push(...visemeViolations(face, checker, options.visemes ?? channels.filter((c) => face.visemes.includes(c))));
  for (let i = 0; i < pairs.length; i++) {
    for (let j = i + 1; j < pairs.length; j++) {
      const a = pairs[i]!,
        b = pairs[j]!;
      for (const v of [0.75, 1]) {
        const set = { [a]: v, [b]: v };
        const messages = checker.broken(evaluate(face, set));
        if (messages.length) {
          out.push({ set, channel: `${a} + ${b}`, intensity: v, rule: 'shape', message: messages[0]! });
          break;
        }
      }
    }
  }
  return out;
}

/**
 * The rules over visemes × expressions × exaggeration: each viseme at 1 with nothing, with each
 * emotion and each named expression at 0.5 and 1, at exaggeration 1 and 2; the first violation per viseme.
 */
function visemeViolations(face: Face, checker: RuleChecker, visemes: readonly string[]): RuleViolation[] {
  const out: RuleViolation[] = [];
  const moods = ['', ...face.emotions, ...face.expressions];
  for (const viseme of visemes) {
    search: for (const mood of moods) {
      for (const v of mood ? [0.5, 1] : [0]) {
        const set = { ...(mood && { [mood]: v }), [viseme]: 1 };
        for (const exaggeration of [1, 2]) {
          const messages = checker.broken(evaluate(face, set, { exaggeration }));
          if (messages.length) {
            const k = exaggeration === 1 ? '' : ', exaggeration 2';
            out.push({
              set,
              channel: `${mood ? `${mood} ${v} + ` : ''}${viseme}${k}`,
              intensity: 1,
              rule: 'shape',
              message: messages[0]!,
            });
            break search;
          }
        }
      }
    }
  }
  return out;
}

/**
 * The rules over gaze × channels × exaggeration: every channel at 1 (and none), looking in each
 * direction of the grid, at exaggeration 1 and 2; the first violation per channel.
 */
function gazeViolations(
  face: Face,
  checker: RuleChecker,
  channels: readonly string[],
  grid: readonly number[],
): RuleViolation[] {
  const out: RuleViolation[] = [];
  for (const channel of ['', ...channels]) {
    search: for (const x of grid) {
      for (const y of grid) {
        const set = { ...(channel && { [channel]: 1 }), ...gazeSet(x, y) };
        for (const exaggeration of [1, 2]) {
          const messages = checker.broken(evaluate(face, set, { exaggeration }));
          if (messages.length) {
            const k = exaggeration === 1 ? '' : ', exaggeration 2';
            out.push({
              set,
              channel: `${channel || 'neutral'} + gaze ${x}, ${y}${k}`,
              intensity: 1,
              rule: 'shape',
              message: messages[0]!,
            });
            break search;
          }
        }
      }
    }
  }
  return out;
}
