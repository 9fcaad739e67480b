// Evaluation: emotion set → channel values per side → muscle tensions per side → node
// positions (both halves of mirrored features), opacities, fill offsets. computeTensions and
// applyTensions write into a Frame and allocate nothing, so a live face can run them every
// animation frame; `evaluate` wraps them and returns plain JSON. Each exported function checks
// its arguments (check.ts) and then runs an unchecked one, which the others share.
import {
  type EmotionSet,
  type EvaluateOptions,
  type Face,
  type Frame,
  type Geometry,
  type MuscleGeometry,
  type SegmentGeometry,
  type Vec2,
  LEFT,
  MIDLINE,
} from './types.js';
import { type CompiledFace, clamp01, deriveJoiner } from './compile.js';
import {
  FRAME_ARRAYS,
  checkArray,
  checkExaggeration,
  checkFace,
  checkFrame,
  checkOptions,
  describe,
  registerFrame,
} from './check.js';
import { isPlainObject, isSideKey } from '../facedata/emotion-syntax.js';
import { evaluateMapping } from './mapping.js';
import { splineAt } from './spline.js';

/** A frame for the face: typed arrays of its sizes, to evaluate into again and again. */
export function createFrame(face: Face): Frame {
  checkFace('createFrame(face)', face);
  return newFrame(face);
}

/** createFrame for a face already checked. */
export function newFrame(face: Face): Frame {
  const frame = {} as { -readonly [K in keyof Frame]: Frame[K] };
  for (const [k, size] of FRAME_ARRAYS) frame[k] = new Float64Array(size(face));
  frame.symmetric = true;
  registerFrame(frame, face);
  return frame;
}

/** What the face knows, for messages. */
function known(face: Face): string {
  const parts = [`emotions ${face.emotions.join(', ') || '(none)'}`];
  for (const k of ['actions', 'visemes', 'expressions'] as const)
    if (face[k].length) parts.push(`${k} ${face[k].join(', ')}`);
  return `This face knows: ${parts.join('; ')} (any emotion, action or viseme also as NAME.left / NAME.right)`;
}

/** Whether `name` is a key the face takes in an emotion set: a channel, a channel's side, or an expression. */
export function isKnownName(face: Face, name: string): boolean {
  if (face.channelIndex.has(name) || face.expressionValues.has(name)) return true;
  const dot = name.lastIndexOf('.');
  const side = name.slice(dot + 1);
  return dot > 0 && (side === 'left' || side === 'right') && face.channelIndex.has(name.slice(0, dot));
}

/**
 * An emotion set that emotionValues accepted, as given but normalised: values clamped to
 * [0, 1], entries at 0 left out unless they are side keys (which switch a side off). What
 * getEmotion() returns.
 */
export function normalizeSet(set: EmotionSet): Record<string, number> {
  const out: Record<string, number> = {};
  for (const name of Object.keys(set)) {
    const v = clamp01(set[name]!);
    if (v > 0 || isSideKey(name)) out[name] = v;
  }
  return out;
}

/**
 * The emotion set as one value per channel and side, clamped to [0, 1]: [0, C) the face's
 * left side, [C, 2C) its right (C = face.channels.length). Expressions apply first (several
 * share a channel by the larger value), then plain names (both sides), then side keys. Throws
 * a TypeError for anything that is not a plain object of known names with finite numbers.
 */
export function emotionValues(face: Face, set: EmotionSet, out?: Float64Array): Float64Array {
  const fn = 'emotionValues(face, emotionSet, out)';
  checkFace(fn, face);
  if (out === undefined) out = new Float64Array(face.channels.length * 2);
  else checkArray(fn, 'out', out, face.channels.length * 2, 'two per channel of the face');
  // The emotion set's messages carry no function name here: the element shows them as they are.
  return readSet(face, set, out, '');
}

/** emotionValues, unchecked but for the set; `fn` (when not '') starts each message. */
export function readSet(face: Face, set: EmotionSet, out: Float64Array, fn: string): Float64Array {
  const p = fn === '' ? '' : `${fn}: `;
  if (Array.isArray(set) || !isPlainObject(set)) {
    throw new TypeError(
      `${p}An emotion set is a plain object like { joy: 0.75 }; got ${describe(set)}. ${known(face)}`,
    );
  }
  const c = face.channels.length,
    index = face.channelIndex;
  const keys = Object.keys(set);
  // Check everything before the first write, so a bad entry changes nothing.
  for (let k = 0; k < keys.length; k++) {
    const name = keys[k]!;
    checkValue(face, name, set[name], p);
    if (!isKnownName(face, name)) {
      const dot = name.lastIndexOf('.');
      const what =
        dot > 0 && face.expressionValues.has(name.slice(0, dot))
          ? `Unknown name "${name}": an expression has no sides`
          : `Unknown emotion "${name}"`;
      throw new TypeError(`${p}${what}. ${known(face)}`);
    }
  }
  out.fill(0);
  for (const name of keys) {
    const e = face.expressionValues.get(name);
    if (!e) continue;
    const v = clamp01(set[name]!);
    for (let i = 0; i < e.length; i++) if (e[i]! * v > out[i]!) out[i] = e[i]! * v;
  }
  for (let k = 0; k < keys.length; k++) {
    const i = index.get(keys[k]!);
    if (i !== undefined) out[i] = out[c + i] = clamp01(set[keys[k]!]!);
  }
  for (const name of keys) {
    if (index.has(name) || face.expressionValues.has(name)) continue;
    const dot = name.lastIndexOf('.');
    out[(name.slice(dot + 1) === 'left' ? 0 : c) + index.get(name.slice(0, dot))!] = clamp01(set[name]!);
  }
  return out;
}

function checkValue(face: Face, name: string, v: unknown, p: string): void {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new TypeError(`${p}"${name}" needs a finite number in [0, 1]; got ${describe(v)}. ${known(face)}`);
}

/**
 * Muscle tensions per side (out: [0, M) left, [M, 2M) right): initTension plus the
 * priority-weighted blend of the active influences of that side (a muscle on the midline takes
 * the mean of both; a face's visemes count as one influence, their mappings summed). With
 * `exaggeration` k ≠ 1 the expression is made k times as strong: each value v becomes k·v, as
 * far as 1 (the face as drawn at that intensity); past 1, the tensions' offsets from rest are
 * scaled on by the largest k·v (less when a second channel is strong, see below), each muscle no
 * further than the channels that pull it take it over their whole range.
 */
export function computeTensions(face: Face, values: Float64Array, out: Float64Array, exaggeration = 1): Float64Array {
  const fn = 'computeTensions(face, values, out, exaggeration)';
  checkFace(fn, face);
  checkArray(fn, 'values', values, face.channels.length * 2, 'emotionValues(face, emotionSet)');
  checkArray(fn, 'out', out, face.muscles.length * 2, 'two per muscle of the face, like frame.tensions');
  checkExaggeration(fn, exaggeration, 'exaggeration');
  return tensionsOf(face, values, out, exaggeration);
}

/** computeTensions, unchecked (for callers that checked the face, the arrays and the exaggeration once). */
export function tensionsOf(face: Face, values: Float64Array, out: Float64Array, exaggeration: number): Float64Array {
  if (exaggeration === 1) return blendTensions(face, values, out);
  let scaled = scaledCache.get(face);
  if (!scaled) scaledCache.set(face, (scaled = new Float64Array(values.length)));
  // How far past full intensity: the largest k·v, less the stronger a second channel is, and
  // not at all once it reaches half (a blend of strong channels is already the face's
  // strongest, and pushing it on folds the lips).
  let first = 0,
    second = 0;
  const c = face.channels.length;
  for (let i = 0; i < values.length; i++) {
    const u = exaggeration * values[i]!;
    scaled[i] = u < 1 ? u : 1;
  }
  for (let i = 0; i < c; i++) {
    const u = exaggeration * Math.max(values[i]!, values[c + i]!);
    if (u > first) {
      second = first;
      first = u;
    } else if (u > second) second = u;
  }
  const beyond = first > 1 && second < 0.5 ? 1 + (first - 1) * (1 - 2 * second) : 1;
  blendTensions(face, scaled, out);
  if (beyond > 1) {
    const muscles = face.muscles,
      m = muscles.length;
    for (let side = 0; side < 2; side++) {
      for (let i = 0; i < m; i++) {
        const muscle = muscles[i]!,
          t = out[side * m + i]!,
          rest = muscle.initTension;
        // Past full intensity a muscle goes no further than any of its channels takes it.
        const lo = t < muscle.range[0] ? t : muscle.range[0],
          hi = t > muscle.range[1] ? t : muscle.range[1];
        const e = rest + beyond * (t - rest);
        out[side * m + i] = e < lo ? lo : e > hi ? hi : e;
      }
    }
  }
  return out;
}
const scaledCache = new WeakMap<Face, Float64Array>();

function blendTensions(face: Face, values: Float64Array, out: Float64Array): Float64Array {
  const muscles = face.muscles;
  const m = muscles.length,
    c = face.channels.length,
    speech = c - face.visemes.length;
  let same = true;
  for (let i = 0; i < c; i++)
    if (values[i] !== values[c + i]) {
      same = false;
      break;
    }
  for (let side = 0; side < 2; side++) {
    const vo = side * c,
      mask = side === LEFT ? 1 : 2;
    for (let i = 0; i < m; i++) {
      const muscle = muscles[i]!;
      // Both sides alike: the right side's tension is the left's (unless a one-sided influence pulls it).
      if (side === 1 && same && !muscle.oneSided) {
        out[m + i] = out[i]!;
        continue;
      }
      // Visemes act on a muscle as one influence, their mappings summed (a mouth between two
      // shapes is between them, not half of each), at most one viseme's worth.
      let num = 0,
        den = 0,
        vw = 0,
        vy = 0,
        vv = 0;
      for (const inf of muscle.influences) {
        if ((inf.sides & mask) === 0) continue;
        const v = values[vo + inf.channel]!;
        if (v > 0) {
          const w = v * inf.priority,
            y = evaluateMapping(inf.mapping, v);
          if (inf.channel < speech) {
            num += w * y;
            den += w;
          } else {
            vw += w;
            vy += y;
            vv += v;
          }
        }
      }
      if (vv > 1) {
        vw /= vv;
        vy /= vv;
      }
      num += vw * vy;
      den += vw;
      out[side * m + i] = muscle.initTension + (den > 0 ? num / den : 0);
    }
  }
  // A muscle on the midline (a jaw) is one muscle for both sides: it takes their mean.
  for (let i = 0; i < m; i++) {
    if (muscles[i]!.side === MIDLINE && out[i] !== out[m + i]) out[i] = out[m + i] = 0.5 * (out[i]! + out[m + i]!);
  }
  return out;
}

const scratch = new Float64Array(2);

/** From frame.tensions, fills in both halves' node positions, opacities and fill offsets. */
export function applyTensions(face: Face, frame: Frame): Frame {
  const fn = 'applyTensions(face, frame)';
  checkFace(fn, face);
  checkFrame(fn, face, frame);
  return applyFrame(face, frame);
}

/** applyTensions, unchecked: what a live face runs every animation frame. */
export function applyFrame(face: Face, frame: Frame): Frame {
  const f = face as CompiledFace;
  const { tensions, nodes, mirrorNodes, opacities, mirrorOpacities, fillOffsets } = frame;
  const m = f.muscles.length;
  let symmetric = true;
  for (let i = 0; i < m; i++)
    if (tensions[i] !== tensions[m + i]) {
      symmetric = false;
      break;
    }
  frame.symmetric = symmetric;
  // Each muscle's displacement from its rest point, once per muscle and side: [left…, right…].
  const disp = displacement(f, tensions, symmetric);
  const r = symmetric ? 0 : 2 * m; // where the right side's displacements start
  moveNodes(f, disp, r, false, nodes);
  for (const j of f.joiners) deriveJoiner(nodes, j);
  // The mirror halves: the same nodes under the other side's tensions, then reflected.
  const list = f.mirrorNodeList;
  if (symmetric) {
    for (let k = 0; k < list.length; k++) {
      const n = list[k]!;
      mirrorNodes[2 * n] = -nodes[2 * n]!;
      mirrorNodes[2 * n + 1] = nodes[2 * n + 1]!;
    }
  } else {
    moveNodes(f, disp, r, true, mirrorNodes);
    for (const j of f.mirrorJoiners) deriveJoiner(mirrorNodes, j);
    for (let k = 0; k < list.length; k++) mirrorNodes[2 * list[k]!] = -mirrorNodes[2 * list[k]!]!;
  }
  const segs = f.segments;
  for (let s = 0; s < segs.length; s++) {
    const seg = segs[s]!;
    if (seg.alphaMuscle < 0) {
      opacities[s] = mirrorOpacities[s] = seg.baseOpacity;
      continue;
    }
    const a = seg.alphaMuscle;
    const own = seg.side === MIDLINE ? 0.5 * (tensions[a]! + tensions[m + a]!) : tensions[seg.side * m + a]!;
    opacities[s] = clamp01(evaluateMapping(seg.alphaMapping!, own));
    mirrorOpacities[s] =
      symmetric || seg.side === MIDLINE
        ? opacities[s]!
        : clamp01(evaluateMapping(seg.alphaMapping!, tensions[(1 - seg.side) * m + a]!));
  }
  // A fill is drawn once for both halves: it moves by the mean of the two sides, never
  // reflected, so in a mirrored feature both copies (both irises) move the same way on screen.
  // Its muscles' displacements add up.
  const fills = f.fills;
  for (let i = 0; i < fills.length; i++) {
    const { muscles: fm, weights } = fills[i]!;
    let x = 0,
      y = 0;
    for (let j = 0; j < fm.length; j++) {
      const k = 2 * fm[j]!,
        w = 0.5 * weights[j]!;
      x += w * (disp[k]! + disp[r + k]!);
      y += w * (disp[k + 1]! + disp[r + k + 1]!);
    }
    fillOffsets[2 * i] = x;
    fillOffsets[2 * i + 1] = y;
  }
  return frame;
}

/**
 * Node positions from the displacements: each node under the tensions of the side it rests
 * on (`flip`: of the other side, for mirror halves); a midline node by the mean of both.
 */
function moveNodes(f: CompiledFace, disp: Float64Array, r: number, flip: boolean, out: Float64Array): void {
  const { start, muscle, weight } = f.nodeMuscles;
  const init = f.initialNodes,
    sides = f.nodeSides,
    count = f.nodeCount;
  if (r === 0) {
    // Both sides alike: one displacement per muscle for every node.
    for (let n = 0; n < count; n++) {
      let x = init[2 * n]!,
        y = init[2 * n + 1]!;
      for (let k = start[n]!, end = start[n + 1]!; k < end; k++) {
        const d = 2 * muscle[k]!,
          w = weight[k]!;
        x += w * disp[d]!;
        y += w * disp[d + 1]!;
      }
      out[2 * n] = x;
      out[2 * n + 1] = y;
    }
    return;
  }
  // One side at a time: each node under its own side's displacements (mirror halves: the
  // other side's, and only the nodes of mirrored features).
  const list = flip ? f.mirrorNodeList : null;
  for (let j = 0, end = list ? list.length : count; j < end; j++) {
    const n = list ? list[j]! : j;
    let x = init[2 * n]!,
      y = init[2 * n + 1]!;
    const side = sides[n]!;
    if (side !== MIDLINE) {
      const o = (side === LEFT) !== flip ? 0 : r;
      for (let k = start[n]!, e = start[n + 1]!; k < e; k++) {
        const d = o + 2 * muscle[k]!,
          w = weight[k]!;
        x += w * disp[d]!;
        y += w * disp[d + 1]!;
      }
    } else {
      for (let k = start[n]!, e = start[n + 1]!; k < e; k++) {
        const d = 2 * muscle[k]!,
          w = 0.5 * weight[k]!;
        x += w * (disp[d]! + disp[r + d]!);
        y += w * (disp[d + 1]! + disp[r + d + 1]!);
      }
    }
    out[2 * n] = x;
    out[2 * n + 1] = y;
  }
}

const dispCache = new WeakMap<Face, Float64Array>();
function displacement(face: Face, tensions: Float64Array, symmetric: boolean): Float64Array {
  let d = dispCache.get(face);
  const m = face.muscles.length;
  if (!d) dispCache.set(face, (d = new Float64Array(m * 4)));
  const muscles = face.muscles;
  for (let side = 0; side < (symmetric ? 1 : 2); side++) {
    for (let i = 0; i < m; i++) {
      const mu = muscles[i]!;
      splineAt(mu.type, mu.points, 0, tensions[side * m + i]!, scratch, 0);
      d[side * 2 * m + 2 * i] = scratch[0]! - mu.rest[0]!;
      d[side * 2 * m + 2 * i + 1] = scratch[1]! - mu.rest[1]!;
    }
  }
  return d;
}

const valuesCache = new WeakMap<Face, Float64Array<ArrayBuffer>>();

/**
 * A face's buffer of channel values, for unchecked callers that read a set and use it at once (evaluateInto,
 * FaceState).
 */
export function valuesBuffer(face: Face): Float64Array {
  let values = valuesCache.get(face);
  if (!values) valuesCache.set(face, (values = new Float64Array(face.channels.length * 2)));
  return values;
}

/** Evaluates an emotion set into a frame (a new one unless given). */
export function evaluateFrame(face: Face, set: EmotionSet, frame?: Frame, options?: EvaluateOptions): Frame {
  const fn = 'evaluateFrame(face, emotionSet, frame, options)';
  checkFace(fn, face);
  if (frame !== undefined) checkFrame(fn, face, frame);
  return evaluateInto(face, set, frame ?? newFrame(face), checkEvaluateOptions(fn, options), fn);
}

/** The evaluate options, checked (`fn` names the caller); returns the exaggeration. */
export function checkEvaluateOptions(fn: string, options: EvaluateOptions | undefined): number {
  checkOptions(fn, options);
  const k = options?.exaggeration;
  if (k === undefined) return 1;
  checkExaggeration(fn, k);
  return k;
}

/** evaluateFrame for a checked face, frame and exaggeration; the set is checked, its messages start with `fn`. */
export function evaluateInto(face: Face, set: EmotionSet, frame: Frame, exaggeration: number, fn: string): Frame {
  tensionsOf(face, readSet(face, set, valuesBuffer(face), fn), frame.tensions, exaggeration);
  return applyFrame(face, frame);
}

/** The muscle's point at a tension. */
function musclePoint(face: Face, muscle: number, tension: number, sx = 1): Vec2 {
  const m = face.muscles[muscle]!;
  splineAt(m.type, m.points, 0, tension, scratch, 0);
  return [sx * scratch[0]!, scratch[1]!];
}

function points(nodes: Float64Array, list: Int32Array): Vec2[] {
  const out: Vec2[] = new Array(list.length);
  for (let k = 0; k < list.length; k++) out[k] = [nodes[2 * list[k]!]!, nodes[2 * list[k]! + 1]!];
  return out;
}

/** The tension of muscle i on the side it is drawn on (on the midline: the mean of both sides). */
export function drawnTension(face: Face, frame: Frame, i: number): number {
  const m = face.muscles.length,
    side = face.muscles[i]!.side;
  const l = frame.tensions[i]!,
    r = frame.tensions[m + i]!;
  return side === MIDLINE ? 0.5 * (l + r) : side === LEFT ? l : r;
}

/** A frame as plain JSON geometry (mirror halves and sides only where the sides differ). */
export function toGeometry(face: Face, frame: Frame): Geometry {
  const fn = 'toGeometry(face, frame)';
  checkFace(fn, face);
  checkFrame(fn, face, frame);
  return geometry(face, frame);
}

function geometry(face: Face, frame: Frame): Geometry {
  const { tensions, nodes, mirrorNodes, opacities, mirrorOpacities, fillOffsets } = frame;
  const m = face.muscles.length;
  const muscles: Geometry['muscles'] = {};
  for (let i = 0; i < m; i++) {
    const mu = face.muscles[i]!;
    const l = tensions[i]!,
      r = tensions[m + i]!;
    const tension = drawnTension(face, frame, i);
    const g: { -readonly [K in keyof MuscleGeometry]: MuscleGeometry[K] } = {
      tension,
      point: musclePoint(face, i, tension),
    };
    if (l !== r && mu.side !== MIDLINE) {
      const other = mu.side === LEFT ? r : l;
      g.mirror = { tension: other, point: musclePoint(face, i, other, -1) };
    }
    muscles[mu.id] = g;
  }
  const segments: Geometry['segments'] = {};
  for (let i = 0; i < face.segments.length; i++) {
    const s = face.segments[i]!;
    const g: { -readonly [K in keyof SegmentGeometry]: SegmentGeometry[K] } = {
      points: points(nodes, s.nodes),
      opacity: opacities[i]!,
    };
    if (!frame.symmetric && face.features[s.feature]!.mirrored) {
      const mirror = { points: points(mirrorNodes, s.nodes), opacity: mirrorOpacities[i]! };
      const same =
        mirror.opacity === g.opacity &&
        mirror.points.every(([x, y], k) => x === -g.points[k]![0] && y === g.points[k]![1]);
      if (!same) g.mirror = mirror;
    }
    segments[s.id] = g;
  }
  const fills: Geometry['fills'] = new Array(face.fills.length);
  for (let i = 0; i < face.fills.length; i++) fills[i] = { offset: [fillOffsets[2 * i]!, fillOffsets[2 * i + 1]!] };
  return { muscles, segments, fills };
}

/** The face for an emotion set, as plain JSON. Does not change the face. */
export function evaluate(face: Face, set: EmotionSet, options?: EvaluateOptions): Geometry {
  const fn = 'evaluate(face, emotionSet, options)';
  checkFace(fn, face);
  return geometry(face, evaluateInto(face, set, newFrame(face), checkEvaluateOptions(fn, options), fn));
}
