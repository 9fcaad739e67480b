// The identity generator (src/identity) with the default face's morphs and styles
// (identity-faces.ts), loaded on first use by create-face.ts: the light entry's build makes this
// a file of its own (scripts/build-config.mjs `lazy`).
import type { FaceDefinition } from '../facedata/types.js';
import { personDefinition, seedDefinition as seeded, type Identity } from '../identity/index.js';
import { identityDefinition } from './identity-faces.js';

/** The default face's definition as the person `identity` describes (createFace). */
export const faceDefinition = (identity: Identity | string): FaceDefinition =>
  personDefinition(identityDefinition(), identity);

/** The default face's definition as the person of a seed (randomFace). */
export const seedDefinition = (seed: string): FaceDefinition => seeded(identityDefinition(), seed);
