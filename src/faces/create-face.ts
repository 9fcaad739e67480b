// Faces of people: the built-in face as an identity (a seed, a name, a parameter string) — thin
// wrappers that import the generator (src/identity, its own file in the light build) on first
// use, so a page that never asks for one never loads it.
import { compileFace } from '../core/compile.js';
import type { Face } from '../core/types.js';
import type { Identity } from '../identity/apply.js';

/**
 * The built-in face as the person `identity` describes: an Identity ({ values, styles, colors }),
 * or a string — "seed:ada", a named identity ("ada"; see BUILT_IN_FACES), the readable spelling
 * ("jaw:-0.2 hair:bun skin:#8d5524") or the short code ("~1…"). Rejects with a SyntaxError
 * naming the wrong token, or a TypeError naming an unknown parameter or style.
 */
export function createFace(identity: Identity | string): Promise<Face> {
  return import('./identity.js').then((m) => compileFace(m.faceDefinition(identity)));
}

/**
 * The built-in face as the person of a seed (any string: a user name, an e-mail address); the same face on every
 * platform.
 */
export function randomFace(seed: string): Promise<Face> {
  return import('./identity.js').then((m) => compileFace(m.seedDefinition(seed)));
}
