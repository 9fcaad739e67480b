// The built-in face, compiled once on first use. Its definition is generated at build time
// from facedata/ (scripts/build.mjs), so showing it needs neither the network nor the XML parser.
import { compileFace } from './compile.js';
import type { Face } from './types.js';
import definition from '../generated/default-face.js';

let face: Face | undefined;

export function getDefaultFace(): Face {
  return (face ??= compileFace(definition));
}
