// Faces from identities: the generator's module, which the main entry's createFace and
// randomFace (src/faces/create-face.ts) import on first use; they compile what it makes with
// the compiler they already have. Pure and DOM-free.
import type { FaceDefinition } from '../facedata/types.js';
import { applyIdentity, type Identity } from './apply.js';
import { parseIdentity } from './code.js';
import { IDENTITY_CHOICES, IDENTITY_PARAMETERS, lineForSkin } from './parameters.js';
import { identityFromSeed } from './seed.js';

export { applyIdentity, type Identity } from './apply.js';
export { parseIdentity, formatIdentity, IdentitySyntaxError, type FormatIdentityOptions } from './code.js';
export { identityFromSeed } from './seed.js';
export { NAMED_IDENTITIES } from './named.js';
export {
  IDENTITY_PARAMETERS,
  IDENTITY_CHOICES,
  IDENTITY_COLORS,
  type IdentityParameter,
  type IdentityChoice,
  type IdentityColor,
  type IdentityGroup,
} from './parameters.js';

/**
 * The identity a createFace argument names: an Identity as given, or a string — `seed:TEXT`,
 * a named identity, the readable or the short spelling (parseIdentity reads all of them).
 */
export function resolveIdentity(identity: Identity | string): Identity {
  if (typeof identity === 'string') return parseIdentity(identity);
  if (typeof identity !== 'object' || identity === null || Array.isArray(identity)) {
    throw new TypeError(
      `createFace(identity): identity must be an identity object ({ values, styles, colors }) or a string such as "seed:ada" (got ${identity === null ? 'null' : Array.isArray(identity) ? 'an array' : typeof identity})`,
    );
  }
  return identity;
}

const DECLARED_VALUES = new Set(IDENTITY_PARAMETERS.map((p) => p.id));
const DECLARED_KINDS = new Set(IDENTITY_CHOICES.map((c) => c.kind));

/**
 * The identity on the face `base` has: a parameter or style of the declared space
 * (IDENTITY_PARAMETERS, IDENTITY_CHOICES) that the face's data lacks is left out, so seeds and
 * named identities still make a face of a face that carries only part of the space; any other
 * name goes on to applyIdentity, which throws a TypeError naming it.
 */
function onFace(base: FaceDefinition, identity: Identity): Identity {
  const morphs = new Set((base.morphs ?? []).map((m) => m.id));
  const styles = new Set((base.styles ?? []).map((s) => `${s.kind}:${s.id}`));
  const kinds = new Set((base.styles ?? []).map((s) => s.kind));
  // only plain records are narrowed: anything else goes to applyIdentity as given, for its message
  const keep = <T>(
    part: Readonly<Record<string, T>> | undefined,
    has: (k: string, v: T) => boolean,
  ): Readonly<Record<string, T>> | undefined =>
    part === null || typeof part !== 'object' || Array.isArray(part)
      ? part
      : Object.fromEntries(Object.entries(part).filter(([k, v]) => has(k, v)));
  return {
    ...identity,
    values: keep(identity.values, (k) => !DECLARED_VALUES.has(k) || morphs.has(k)),
    styles: keep(
      identity.styles,
      (k, v) => !DECLARED_KINDS.has(k) || (kinds.has(k) && (v === 'none' || styles.has(`${k}:${v}`))),
    ),
  };
}

/** `base` (a face with the identity space's morphs and styles) as the identity's person. */
export function personDefinition(base: FaceDefinition, identity: Identity | string): FaceDefinition {
  const given = onFace(base, resolveIdentity(identity));
  const colors = given.colors ?? {};
  // A dark skin needs darker ink for the drawing to read, unless the identity gives its own.
  const line = colors['skin'] !== undefined && colors['line'] === undefined ? lineForSkin(colors['skin']) : undefined;
  return applyIdentity(base, line === undefined ? given : { ...given, colors: { ...colors, line } });
}

/** `base` as the person of a seed (identityFromSeed). */
export function seedDefinition(base: FaceDefinition, seed: string): FaceDefinition {
  if (typeof seed !== 'string')
    throw new TypeError(
      `randomFace(seed): seed must be a string, such as a user name (got ${seed === null ? 'null' : typeof seed})`,
    );
  return personDefinition(base, identityFromSeed(seed));
}
