/**
 * grimace-face: the package's main entry. Everything here works in Node (no DOM) and importing
 * it registers nothing, so a bundle that uses only the core carries only the core. Pages call
 * defineGrimaceFace() or import grimace-face/element, which registers `<grimace-face>`.
 *
 * @module grimace-face
 */
import { checkLoadArguments } from './core/check.js';
import { compileFace } from './core/compile.js';
import type { Face } from './core/types.js';
import { readFacedata, type FacedataSource } from './facedata/read.js';
import type { LoadOptions } from './facedata/load.js';
import { fetchFacedata } from './element/facedata-reader.js';

export type * from './core/types.js';
export type * from './facedata/types.js';
export { FacedataError } from './facedata/errors.js';
export type { FacedataProblem } from './facedata/errors.js';
export { readFacedata } from './facedata/read.js';
export { writeFacedata, type WriteOptions, type FacedataFile } from './facedata/write.js';
export type { FacedataSource } from './facedata/read.js';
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
} from './core/index.js';
export { getDefaultFace } from './faces/default-face.js';
export { BUILT_IN_FACES, DRAWN_FACES, getBuiltInFace, type BuiltInFaceName } from './faces/built-in-faces.js';
// Identities: the built-in face as other people (createFace and randomFace load the generator on first use;
// docs/api.md).
export { createFace, randomFace } from './faces/create-face.js';
export {
  parseIdentity,
  formatIdentity,
  identityFromSeed,
  IdentitySyntaxError,
  IDENTITY_PARAMETERS,
  IDENTITY_CHOICES,
  IDENTITY_COLORS,
  NAMED_IDENTITIES,
} from './identity/index.js';
export type {
  Identity,
  FormatIdentityOptions,
  IdentityParameter,
  IdentityChoice,
  IdentityColor,
  IdentityGroup,
} from './identity/index.js';
export {
  renderSVG,
  renderSVGFrame,
  faceBounds,
  createCanvasRenderer,
  FrameCache,
  sharedFrameCache,
} from './render/index.js';
export type {
  RenderOptions,
  Bounds,
  CanvasBox,
  CanvasRenderer,
  CanvasRendererOptions,
  FrameCacheStats,
} from './render/index.js';

/** Parses Facedata sources (XML strings or { xml, url }), in order, into one compiled face. */
export function parseFacedata(sources: readonly FacedataSource[]): Face {
  return compileFace(readFacedata(sources));
}

/**
 * Fetches Facedata files (resolved against urlPrefix) and parses them as one face. Wrong arguments reject with a
 * TypeError.
 */
export async function loadFacedata(urls: readonly string[], options: LoadOptions = {}): Promise<Face> {
  checkLoadArguments('loadFacedata(urls, options)', urls, options);
  return compileFace(await fetchFacedata(urls, options));
}

// Many faces on one canvas.
// Idle life as numbers (DOM-free, for renderers and crowds of one's own): docs/life.md.
export { createLife, hashSeed, BLINK, GAZE, BREATHE } from './life/life.js';
export type { Life, LifeSample, LifeSettings } from './life/life.js';
// Speech as numbers (DOM-free, for renderers and crowds of one's own): docs/speech.md.
export { VISEMES } from './facedata/visemes.js';
export { readTimeline } from './speech/timeline.js';
export type { Timeline, VisemeCue } from './speech/timeline.js';
export { createMouth } from './speech/mouth.js';
export { planSpeech } from './speech/english.js';
export type { SpeechPlan } from './speech/english.js';
export { createAudioMouth } from './speech/audio.js';
export { createCrowd } from './crowd/crowd.js';
export type {
  Crowd,
  CrowdFace,
  CrowdFaceOptions,
  CrowdOptions,
  CrowdSpeechOptions,
  CrowdStats,
} from './crowd/crowd.js';
export { createWorkerCrowd } from './crowd/crowd-workers.js';
export type { WorkerCrowd, WorkerCrowdOptions, WorkerCrowdStats } from './crowd/crowd-workers.js';

// The Grimace API and the <grimace-face> element class.
export {
  Grimace,
  GrimaceFaceElement,
  SKIN_TONES,
  defineGrimaceFace,
  parseEmotions,
  formatEmotions,
  describeEmotions,
  parseFadeTime,
  parseMood,
  EmotionsSyntaxError,
  easeOut,
} from './element/index.js';
export type {
  GrimaceOptions,
  ScaleMode,
  CaptureFormat,
  CaptureOptions,
  GrimaceEventType,
  GrimaceEventMap,
  GrimaceFaceElementEventMap,
  LoadCompleteDetail,
  EmotionSetDetail,
  CaptureCompleteDetail,
  BlinkDetail,
  LifeOptions,
  PagePoint,
  Skin,
  SkinTone,
  RendererKind,
  SpeakOptions,
  PlayVisemesOptions,
  TimelineInput,
  SpeechDetail,
  SpeechSource,
  VisemeDetail,
} from './element/index.js';
