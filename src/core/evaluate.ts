// Evaluation: emotion set → muscle tensions → node positions, opacities, fill offsets.
// computeTensions + applyTensions write into a Frame and allocate nothing, so a live face can
// run them every animation frame; `evaluate` wraps them and returns plain JSON.
import type { EmotionSet, Face, Frame, Geometry, Vec2 } from './types.js';
import { type CompiledFace, clamp01, deriveJoiner } from './compile.js';
import { evaluateMapping } from './mapping.js';
import { splineAt } from './spline.js';

export function createFrame(face: Face): Frame {
  return {
    tensions: new Float64Array(face.muscles.length),
    nodes: new Float64Array(face.nodeCount * 2),
    opacities: new Float64Array(face.segments.length),
    fillOffsets: new Float64Array(face.fills.length * 2),
  };
}

/**
 * The emotion set as one value per face emotion, clamped to [0, 1]. Throws a TypeError for
 * anything that is not an object of known names with finite numbers, listing the known names.
 */
export function emotionValues(face: Face, set: EmotionSet, out = new Float64Array(face.emotions.length)): Float64Array {
  if (set === null || typeof set !== 'object' || Array.isArray(set)) {
    throw new TypeError(`An emotion set is an object like { joy: 0.75 }; got ${describe(set)}. This face knows: ${face.emotions.join(', ')}`);
  }
  out.fill(0);
  for (const name of Object.keys(set)) {
    const i = face.emotionIndex.get(name);
    if (i === undefined) throw new TypeError(`Unknown emotion "${name}". This face knows: ${face.emotions.join(', ')}`);
    const v = set[name];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new TypeError(`Emotion "${name}" needs a finite number in [0, 1]; got ${describe(v)}. This face knows: ${face.emotions.join(', ')}`);
    }
    out[i] = clamp01(v);
  }
  return out;
}

/** Muscle tensions: initTension plus the priority-weighted blend of the active influences. */
export function computeTensions(face: Face, values: Float64Array, out: Float64Array): Float64Array {
  const muscles = face.muscles;
  for (let m = 0; m < muscles.length; m++) {
    const muscle = muscles[m]!;
    let num = 0, den = 0;
    for (const inf of muscle.influences) {
      const v = values[inf.emotion]!;
      if (v > 0) {
        const w = v * inf.priority;
        num += w * evaluateMapping(inf.mapping, v);
        den += w;
      }
    }
    out[m] = muscle.initTension + (den > 0 ? num / den : 0);
  }
  return out;
}

const scratch = new Float64Array(2);

/** From frame.tensions, fills in node positions, segment opacities and fill offsets. */
export function applyTensions(face: Face, frame: Frame): Frame {
  const f = face as CompiledFace;
  const { tensions, nodes, opacities, fillOffsets } = frame;
  // Each muscle's displacement from its rest point, once per muscle.
  const disp = displacement(f, tensions);
  const { start, muscle, weight } = f.nodeMuscles;
  const init = f.initialNodes;
  for (let n = 0; n < f.nodeCount; n++) {
    let x = init[2 * n]!, y = init[2 * n + 1]!;
    for (let k = start[n]!; k < start[n + 1]!; k++) {
      const mi = muscle[k]!, w = weight[k]!;
      x += w * disp[2 * mi]!;
      y += w * disp[2 * mi + 1]!;
    }
    nodes[2 * n] = x;
    nodes[2 * n + 1] = y;
  }
  for (const j of f.joiners) deriveJoiner(nodes, j);
  const segs = f.segments;
  for (let s = 0; s < segs.length; s++) {
    const seg = segs[s]!;
    opacities[s] = seg.alphaMuscle < 0 ? seg.baseOpacity : clamp01(evaluateMapping(seg.def.alphaMapping!.mapping, tensions[seg.alphaMuscle]!));
  }
  const fills = f.fills;
  for (let i = 0; i < fills.length; i++) {
    const fl = fills[i]!;
    fillOffsets[2 * i] = fl.muscle < 0 ? 0 : fl.weight * disp[2 * fl.muscle]!;
    fillOffsets[2 * i + 1] = fl.muscle < 0 ? 0 : fl.weight * disp[2 * fl.muscle + 1]!;
  }
  return frame;
}

const dispCache = new WeakMap<Face, Float64Array>();
function displacement(face: Face, tensions: Float64Array): Float64Array {
  let d = dispCache.get(face);
  if (!d) dispCache.set(face, (d = new Float64Array(face.muscles.length * 2)));
  const muscles = face.muscles;
  for (let i = 0; i < muscles.length; i++) {
    const m = muscles[i]!;
    splineAt(m.type, m.points, 0, tensions[i]!, scratch, 0);
    d[2 * i] = scratch[0]! - m.rest[0]!;
    d[2 * i + 1] = scratch[1]! - m.rest[1]!;
  }
  return d;
}

/** Evaluates an emotion set into a frame (a new one unless given). */
export function evaluateFrame(face: Face, set: EmotionSet, frame: Frame = createFrame(face)): Frame {
  computeTensions(face, emotionValues(face, set), frame.tensions);
  return applyTensions(face, frame);
}

/** The muscle's point at a tension. */
function musclePoint(face: Face, muscle: number, tension: number): Vec2 {
  const m = face.muscles[muscle]!;
  splineAt(m.type, m.points, 0, tension, scratch, 0);
  return [scratch[0]!, scratch[1]!];
}

/** A frame as plain JSON geometry. */
export function toGeometry(face: Face, frame: Frame): Geometry {
  const { tensions, nodes, opacities, fillOffsets } = frame;
  const muscles: Geometry['muscles'] = {};
  for (let i = 0; i < face.muscles.length; i++) {
    muscles[face.muscles[i]!.id] = { tension: tensions[i]!, point: musclePoint(face, i, tensions[i]!) };
  }
  const segments: Geometry['segments'] = {};
  for (let i = 0; i < face.segments.length; i++) {
    const s = face.segments[i]!;
    const points: Vec2[] = new Array(s.nodes.length);
    for (let k = 0; k < s.nodes.length; k++) points[k] = [nodes[2 * s.nodes[k]!]!, nodes[2 * s.nodes[k]! + 1]!];
    segments[s.id] = { points, opacity: opacities[i]! };
  }
  const fills: Geometry['fills'] = new Array(face.fills.length);
  for (let i = 0; i < face.fills.length; i++) fills[i] = { offset: [fillOffsets[2 * i]!, fillOffsets[2 * i + 1]!] };
  return { muscles, segments, fills };
}

/** The face for an emotion set, as plain JSON. Does not change the face. */
export function evaluate(face: Face, set: EmotionSet): Geometry {
  return toGeometry(face, evaluateFrame(face, set));
}

function describe(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? v.slice(0, 40) + '…' : v);
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  return typeof v === 'number' ? String(v) : typeof v;
}
