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
//
// A face's whole sweep over its channels is rule-sweep.ts; the curve measures, curve-measures.ts.
import type { EmotionSet, EvaluateOptions, Face, Geometry, Vec2 } from './types.js';
import type { DrawCommand } from '../facedata/types.js';
import { cubic, headPolygon, insidePolygon, minGap, monotonicX, sample, yAt } from './curve-measures.js';
import { evaluate } from './evaluate.js';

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
