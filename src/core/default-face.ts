// The built-in face, compiled once on first use. Its definition is generated at build time
// from facedata/ (scripts/default-face.mjs) in a compact form — no source locations, no
// muscle or segment labels, short node keys — so showing it needs neither the network nor
// the XML parser, and the bundle stays small. expandDefinition gives it back its full type.
import { compileFace } from './compile.js';
import type { Face } from './types.js';
import type { FaceDefinition, SourceLocation } from '../facedata/types.js';
import compact from '../generated/default-face.js';

type Compact<T> = T extends readonly (infer U)[] ? readonly Compact<U>[]
  : T extends object ? { readonly [K in keyof T as K extends 'loc' ? never : K]: Compact<T[K]> }
  : T;

/** A FaceDefinition without its `loc` fields: what scripts/default-face.mjs writes. */
export type CompactDefinition = Compact<FaceDefinition>;

/** Where the built-in face's parts come from, for any message that names a location. */
const BUILT_IN: SourceLocation = Object.freeze({ file: 'built-in face', line: 0, column: 0 });

/** The compact definition with a location on every part that has one. */
export function expandDefinition(c: CompactDefinition): FaceDefinition {
  const loc = BUILT_IN;
  return {
    muscleGroups: c.muscleGroups.map((g) => ({ ...g, loc, muscles: g.muscles.map((m) => ({ ...m, loc })) })),
    features: c.features.map((f) => ({
      ...f,
      loc,
      segments: f.segments.map((s) => ({ ...s, loc })),
      fills: f.fills.map((fill) => ({ ...fill, loc })),
    })),
    emotions: c.emotions.map((e) => ({ ...e, loc, influences: e.influences.map((i) => ({ ...i, loc })) })),
    overlays: c.overlays.map((o) => ({ ...o, loc })),
    underlays: c.underlays.map((u) => ({ ...u, loc })),
    files: c.files,
  };
}

let face: Face | undefined;

export function getDefaultFace(): Face {
  return (face ??= compileFace(expandDefinition(compact)));
}
