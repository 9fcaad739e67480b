// TEMPORARY stand-in for id-format's applyIdentity (ID.md section 1): the signature only, so
// id-api builds before the merge. It applies nothing; the merge replaces this file.
import type { FaceDefinition } from '../facedata/types.js';

/** A person of a face's identity space: morph values, chosen styles and colours. */
export interface Identity {
  /** Morph values by morph id; missing = 0. Values are clamped to the morph's [min, max]. */
  readonly values?: Readonly<Record<string, number>>;
  /** The chosen style per kind (`{ hair: 'bun', beard: 'none' }`); missing kind = its default; 'none' = nothing. */
  readonly styles?: Readonly<Record<string, string>>;
  /** Fallback colours of theme slots by name, 24-bit RGB; CSS still overrides them. */
  readonly colors?: Readonly<Record<string, number>>;
}

/** The definition as the identity's person (the stand-in returns it as it is). */
export function applyIdentity(def: FaceDefinition, identity: Identity): FaceDefinition {
  void identity;
  return def;
}
