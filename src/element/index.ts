// The element and the Grimace API. Importing registers <grimace-face> where customElements exists.
export { Grimace } from './grimace.js';
export type { GrimaceOptions, ScaleMode, CaptureFormat, GrimaceEventType, LoadCompleteDetail, EmotionSetDetail, CaptureCompleteDetail } from './grimace.js';
export { GrimaceFaceElement, SKIN_TONES, defineGrimaceFace } from './element.js';
export { parseEmotions, formatEmotions, describeEmotions, parseFadeTime, parseMood, EmotionsSyntaxError } from './emotions-attr.js';
export { easeOut } from './fade.js';
import { defineGrimaceFace } from './element.js';

defineGrimaceFace();
