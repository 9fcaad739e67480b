/**
 * The light entry, dist/grimace-face.element.js: `<grimace-face>` and the Grimace API with the
 * built-in face, the core and the live renderer — what a page needs to show faces. The
 * Facedata reader (with its XML parser) and the capture code are separate files, loaded on the
 * first loadFacedata() or capture(). The full module (dist/grimace-face.js) has everything in
 * one file, including the synchronous parseFacedata and the string renderer.
 *
 * @module grimace-face/element
 */
import { compileFace } from '../core/compile.js';
import type { Face } from '../core/types.js';
import type { LoadOptions } from '../facedata/load.js';
import { defineGrimaceFace } from './define.js';

export type * from '../core/types.js';
export type * from '../facedata/types.js';
export {
  compileFace,
  createFrame,
  emotionValues,
  computeTensions,
  applyTensions,
  evaluateFrame,
  evaluate,
  toGeometry,
  moodToEmotions,
  MOOD_ANGLES,
} from '../core/index.js';
export { getDefaultFace } from '../faces/default-face.js';
export { BUILT_IN_FACES, getBuiltInFace, type BuiltInFaceName } from '../faces/built-in-faces.js';
export { createFace, randomFace } from '../faces/create-face.js';
export type { Identity } from '../identity/apply.js';
export * from './index.js';

/** Fetches Facedata files (resolved against urlPrefix) and parses them as one face; loads the reader first. */
export async function loadFacedata(urls: readonly string[], options: LoadOptions = {}): Promise<Face> {
  // The arguments' checks come with the reader: a page that never loads Facedata never needs them.
  const { checkLoadArguments, fetchFacedata } = await import('./facedata-reader.js');
  checkLoadArguments('loadFacedata(urls, options)', urls, options);
  return compileFace(await fetchFacedata(urls, options));
}

defineGrimaceFace();
