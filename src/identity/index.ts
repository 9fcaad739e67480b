// Faces from identities: the generator's module, which the main entry's createFace and
// randomFace (src/faces/create-face.ts) import on first use; they compile what it makes with
// the compiler they already have. Pure and DOM-free.
import type { FaceDefinition } from '../facedata/types.js';
import { applyIdentity, type Identity } from './apply.js';
import { parseIdentity } from './code.js';
import { lineForSkin } from './parameters.js';
import { identityFromSeed } from './seed.js';

export { applyIdentity, type Identity } from './apply.js';
export { parseIdentity, formatIdentity, IdentitySyntaxError, type FormatIdentityOptions } from './code.js';
export { identityFromSeed } from './seed.js';
export { NAMED_IDENTITIES } from './named.js';
export { IDENTITY_PARAMETERS, IDENTITY_CHOICES, IDENTITY_COLORS, type IdentityParameter, type IdentityChoice, type IdentityColor, type IdentityGroup } from './parameters.js';

/**
 * The identity a createFace argument names: an Identity as given, or a string — `seed:TEXT`,
 * a named identity, the readable or the short spelling (parseIdentity reads all of them).
 */
export function resolveIdentity(identity: Identity | string): Identity {
  if (typeof identity === 'string') return parseIdentity(identity);
  if (typeof identity !== 'object' || identity === null || Array.isArray(identity)) {
    throw new TypeError(`createFace(identity): identity must be an identity object ({ values, styles, colors }) or a string such as "seed:ada" (got ${identity === null ? 'null' : Array.isArray(identity) ? 'an array' : typeof identity})`);
  }
  return identity;
}

/** `base` (a face with the identity space's morphs and styles) as the identity's person. */
export function identityDefinition(base: FaceDefinition, identity: Identity | string): FaceDefinition {
  const given = resolveIdentity(identity);
  const colors = given.colors ?? {};
  // A dark skin needs darker ink for the drawing to read, unless the identity gives its own.
  const line = colors['skin'] !== undefined && colors['line'] === undefined ? lineForSkin(colors['skin']) : undefined;
  return applyIdentity(base, line === undefined ? given : { ...given, colors: { ...colors, line } });
}

/** `base` as the person of a seed (identityFromSeed). */
export function seedDefinition(base: FaceDefinition, seed: string): FaceDefinition {
  if (typeof seed !== 'string') throw new TypeError(`randomFace(seed): seed must be a string, such as a user name (got ${seed === null ? 'null' : typeof seed})`);
  return identityDefinition(base, identityFromSeed(seed));
}
