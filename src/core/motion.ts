// What can move in a face: a node moves when a muscle pulls it, or when it is a joiner's
// derived control point next to a node that moves; a feature is still when none of its
// nodes, segment opacities or fills can change. Renderers draw still features once and reuse
// the picture (the canvas renderer's layers).
import type { CompiledFace } from './compile.js';
import type { Face } from './types.js';

const cache = new WeakMap<Face, readonly boolean[]>();

/** Per feature (face.features order): true when nothing in it ever moves or fades. */
export function stillFeatures(face: Face): readonly boolean[] {
  let still = cache.get(face);
  if (!still) cache.set(face, (still = computeStill(face as CompiledFace)));
  return still;
}

function computeStill(face: CompiledFace): boolean[] {
  const moving = new Uint8Array(face.nodeCount);
  const { start } = face.nodeMuscles;
  for (let n = 0; n < face.nodeCount; n++) if (start[n + 1]! > start[n]!) moving[n] = 1;
  for (const j of [...face.joiners, ...face.mirrorJoiners]) {
    if (moving[j.a] || moving[j.r0] || moving[j.r3] || moving[j.b]) moving[j.r1] = moving[j.r2] = 1;
  }
  return face.features.map(
    (f) =>
      f.segments.every((s) => {
        const seg = face.segments[s]!;
        return seg.alphaMuscle < 0 && Array.from(seg.nodes).every((n) => !moving[n]);
      }) && f.fills.every((k) => face.fills[k]!.muscles.length === 0),
  );
}
