// The built-in default face with everything identities need: its morph targets and every style
// (src/faces/default-face.ts carries only the default styles, to keep the light entry small).
// It holds the whole face's data again: import it only from code that loads on first use.
import { expandDefinition, expandMorphs } from '../core/compact-format.js';
import type { FaceDefinition } from '../facedata/types.js';
import full from './generated/default-face-full.js';

let definition: FaceDefinition | undefined;

/** The default face's definition with its morphs and all its styles, for applyIdentity; decoded once. */
export function identityDefinition(): FaceDefinition {
  if (!definition) {
    const morphs = expandMorphs(full);
    definition = { ...expandDefinition(full), ...(morphs && { morphs }) };
  }
  return definition;
}
