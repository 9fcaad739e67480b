// The built-in face, compiled once on first use from its compact form, which the build
// generates from facedata/ (scripts/default-face.mjs writes src/faces/generated/).
import { fail } from '../core/check.js';
import { expandDefinition } from '../core/compact-format.js';
import { compileFace } from '../core/compile.js';
import type { Face } from '../core/types.js';
import compact from './generated/default-face.js';

let face: Face | undefined;

/** The built-in face, compiled on first use. Takes no arguments (it is one face): any given is a TypeError. */
export function getDefaultFace(): Face {
  // eslint-disable-next-line prefer-rest-params
  if (arguments.length > 0)
    fail(
      'getDefaultFace()',
      'the argument list',
      'empty (there is one built-in face; parseFacedata or loadFacedata read others)',
      arguments.length,
      `${arguments.length} argument${arguments.length > 1 ? 's' : ''}`,
    );
  return (face ??= compileFace(expandDefinition(compact)));
}
