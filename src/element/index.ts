// The element and the Grimace API. Importing registers nothing: the light entry (entry.ts) and
// the one-file bundle (bundle.ts) call defineGrimaceFace().
export { Grimace } from './grimace.js';
export type {
  GrimaceOptions,
  ScaleMode,
  CaptureFormat,
  CaptureOptions,
  GrimaceEventType,
  GrimaceEventMap,
  LoadCompleteDetail,
  EmotionSetDetail,
  CaptureCompleteDetail,
  BlinkDetail,
  LifeOptions,
  PagePoint,
  RendererKind,
  SpeakOptions,
  PlayVisemesOptions,
  TimelineInput,
  SpeechDetail,
  SpeechSource,
  VisemeDetail,
} from './grimace.js';
export { GrimaceFaceElement, SKIN_TONES } from './element.js';
export { defineGrimaceFace } from './define.js';
export type { GrimaceFaceElementEventMap, Skin, SkinTone } from './element.js';
export {
  parseEmotions,
  formatEmotions,
  describeEmotions,
  parseFadeTime,
  parseMood,
  EmotionsSyntaxError,
} from './emotions-attr.js';
export { easeOut } from './fade.js';
