// The element's attribute texts: the emotion set grammar (facedata/emotion-syntax.ts, shared
// with Facedata's expressions), the aria-label, and fade times. Pure functions, no DOM.
import type { EmotionSet } from '../core/types.js';
import { NUMBER, checkSet, clip } from '../facedata/emotion-syntax.js';
import { FADE_TIME_RULE, isFadeTime } from './fade.js';

export { EmotionsSyntaxError, parseEmotions, formatEmotions } from '../facedata/emotion-syntax.js';

/** The aria-label text: "joy 75%, surprise 50%", or "neutral" when nothing is active. */
export function describeEmotions(set: EmotionSet): string {
  checkSet('describeEmotions(set)', set);
  const parts = Object.keys(set)
    .filter((k) => set[k]! > 0)
    .map((k) => `${k} ${Math.max(1, Math.round(Math.min(1, set[k]!) * 100))}%`);
  return parts.length ? parts.join(', ') : 'neutral';
}

/**
 * A fade time: a number of seconds ("0.5", or 0.5), or a CSS time ("0.5s", "300ms"). Returns seconds,
 * or throws a TypeError saying what was wrong. The range is fade.ts's isFadeTime, the rule
 * setEmotion's fadeTime follows too: 0 to MAX_FADE_SECONDS (60).
 */
export function parseFadeTime(text: string): number {
  const t = String(text).trim();
  // Linear: each step of the lazy .*? tries a fixed-length suffix and the anchor.
  const m = /^(.*?)(ms|s)?$/i.exec(t)!;
  const num = m[1]!;
  const seconds = NUMBER.test(num) ? Number(num) / (m[2]?.toLowerCase() === 'ms' ? 1000 : 1) : NaN;
  if (!isFadeTime(seconds)) {
    throw new TypeError(
      `fade: ${JSON.stringify(clip(t))} — ${FADE_TIME_RULE}, like 0.5 (or a CSS time like 0.5s or 500ms)`,
    );
  }
  return seconds;
}

/**
 * The `mood` attribute: "valence arousal" (two numbers, spaces or a comma between; moodToEmotions clamps them to −1…1,
 * as for setMood).
 */
export function parseMood(text: string): [number, number] {
  const parts = String(text)
    .trim()
    .split(/[\s,]+/); // one character class, nothing to backtrack: linear
  const nums = parts.map((p) => (NUMBER.test(p) ? Number(p) : NaN));
  if (parts.length !== 2 || !nums.every(Number.isFinite)) {
    throw new TypeError(
      `mood: ${JSON.stringify(clip(String(text)))} — a mood is two numbers from -1 to 1, valence then arousal, like "0.6 -0.2"`,
    );
  }
  return [nums[0]!, nums[1]!];
}

/** The `exaggeration` attribute: a number (0…2 is checked by the face, like the API's). */
export function parseExaggeration(text: string): number {
  const t = String(text).trim();
  const k = Number(t);
  // One message for a malformed value and one out of range, as the other attributes have.
  if (!NUMBER.test(t) || !(k >= 0 && k <= 2))
    throw new TypeError(
      `exaggeration: ${JSON.stringify(clip(t))} — the exaggeration must be a number from 0 to 2, like 1.5`,
    );
  return k;
}
