// A stimulus's person: `identity` in the study file names a person of the built-in face by a
// seed ("seed:ada"), by name (a named identity, "ada"), or by parameters (the readable spelling
// "face_width:0.3 hair:bun", or a short code). Each is read into the short code
// (formatIdentity), exact to the quantisation step: the code is what the page shows and what
// the export records, so a spelling that means the same person is recorded the same way.
import { formatIdentity, IDENTITY_CHOICES, IDENTITY_COLORS, IDENTITY_PARAMETERS, parseIdentity } from 'grimace-face';
import type { FaceSource } from './types.js';

/**
 * The short code of the person `text` names (the library's parseIdentity reads every spelling).
 * Throws an Error in the file's words when it names no one, or names a parameter, style kind or
 * colour the built-in face does not have (which the short code could not record).
 */
export function identityCode(text: string): string {
  const identity = parseIdentity(text.trim());
  const unknown = [
    ...Object.keys(identity.values ?? {}).filter((k) => !IDENTITY_PARAMETERS.some((p) => p.id === k)),
    ...Object.keys(identity.styles ?? {}).filter((k) => !IDENTITY_CHOICES.some((c) => c.kind === k)),
    ...Object.keys(identity.colors ?? {}).filter((k) => !IDENTITY_COLORS.some((c) => c.slot === k)),
  ];
  if (unknown.length)
    throw new Error(
      `the built-in face has no ${unknown.map((k) => JSON.stringify(k)).join(', ')} (its parameters: ${IDENTITY_PARAMETERS.map((p) => p.id).join(', ')})`,
    );
  return formatIdentity(identity);
}

/** How the export and the results name a face: a built-in face's name, the Facedata files, or "default" for a person of the built-in face (the person is in its own column). */
export function faceName(face: FaceSource): string {
  return 'builtin' in face ? face.builtin : 'facedata' in face ? face.facedata.join(' ') : 'default';
}

/** The person's short code, or '' for a face without one. */
export function identityOf(face: FaceSource): string {
  return 'identity' in face ? face.identity : '';
}
