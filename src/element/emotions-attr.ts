// The `emotions="…"` attribute grammar, in one place: parsing, formatting, and the text of
// the aria-label. Pure functions, no DOM.
//
//   emotions  = [ entry *( separator entry ) ]      ; empty (or only separators) = neutral
//   separator = 1*( whitespace / "," / ";" )
//   entry     = name ( ":" / "=" ) value             ; spaces around ":" or "=" are allowed
//   value     = number / number "%"                  ; 0 … 1, or 0% … 100%
//
// Examples: "joy:0.75 surprise:0.5", "joy=75%, surprise=50%", "anger: .3; disgust: 20%".
// Names are the face's emotion labels; whether the face knows a name is checked by the face.
import type { EmotionSet } from '../core/types.js';

/** A malformed `emotions` attribute; `token` is the part that is wrong. */
export class EmotionsSyntaxError extends SyntaxError {
  override readonly name = 'EmotionsSyntaxError';
  constructor(readonly token: string, what: string) {
    super(`emotions: ${JSON.stringify(clip(token))} — ${what}`);
  }
}

const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;
const NAME = /^[^\s,;:=%]+$/;

/** Parses the attribute into an emotion set (names in the order given). Throws EmotionsSyntaxError. */
export function parseEmotions(text: string): Record<string, number> {
  const set: Record<string, number> = Object.create(null);
  const entries = String(text).replace(/\s*([:=])\s*/g, '$1').split(/[\s,;]+/).filter((t) => t !== '');
  for (const token of entries) {
    const sep = token.search(/[:=]/);
    if (sep < 0) {
      throw new EmotionsSyntaxError(token, `an entry is a name and a value, like "${NAME.test(token) ? token : 'joy'}:0.75"`);
    }
    const name = token.slice(0, sep);
    const raw = token.slice(sep + 1);
    if (name === '') throw new EmotionsSyntaxError(token, 'the emotion name is missing before the ":" (like "joy:0.75")');
    if (!NAME.test(name)) throw new EmotionsSyntaxError(token, `${JSON.stringify(clip(name))} is not an emotion name`);
    if (name === '__proto__') throw new EmotionsSyntaxError(token, `${JSON.stringify(name)} is not an emotion name`);
    if (raw === '') throw new EmotionsSyntaxError(token, `the value is missing (like "${name}:0.75" or "${name}:75%")`);
    const percent = raw.endsWith('%');
    const num = percent ? raw.slice(0, -1) : raw;
    if (!NUMBER.test(num)) {
      throw new EmotionsSyntaxError(token, 'the value must be a number like 0.75 or a percentage like 75%');
    }
    const value = percent ? Number(num) / 100 : Number(num);
    if (!(value >= 0 && value <= 1)) {
      throw new EmotionsSyntaxError(token, percent ? 'a percentage must be between 0% and 100%' : 'the value must be between 0 and 1 (or 0% and 100%)');
    }
    if (Object.prototype.hasOwnProperty.call(set, name)) throw new EmotionsSyntaxError(token, `"${name}" is given twice`);
    set[name] = value;
  }
  // A plain object from here on (callers may spread or JSON it).
  return { ...set };
}

/** The set as attribute text, active emotions only ("joy:0.75 surprise:0.5"; "" = neutral). Round-trips through parseEmotions. */
export function formatEmotions(set: EmotionSet): string {
  return Object.keys(set)
    .filter((k) => set[k]! > 0)
    .map((k) => `${k}:${String(Math.min(1, set[k]!))}`)
    .join(' ');
}

/** The aria-label text: "joy 75%, surprise 50%", or "neutral" when nothing is active. */
export function describeEmotions(set: EmotionSet): string {
  const parts = Object.keys(set)
    .filter((k) => set[k]! > 0)
    .map((k) => `${k} ${Math.max(1, Math.round(Math.min(1, set[k]!) * 100))}%`);
  return parts.length ? parts.join(', ') : 'neutral';
}

/**
 * A fade time: a number of seconds ("0.5"), or a CSS time ("0.5s", "300ms"). Returns seconds,
 * or throws a TypeError saying what was wrong.
 */
export function parseFadeTime(text: string): number {
  const t = String(text).trim();
  const m = /^(.*?)(ms|s)?$/i.exec(t)!;
  const num = m[1]!;
  const seconds = NUMBER.test(num) ? Number(num) / (m[2]?.toLowerCase() === 'ms' ? 1000 : 1) : NaN;
  if (!(seconds >= 0) || !Number.isFinite(seconds)) {
    throw new TypeError(`fade: ${JSON.stringify(clip(t))} — the fade time must be a number of seconds ≥ 0, like 0.5 (or a CSS time like 0.5s or 500ms)`);
  }
  return seconds;
}

function clip(s: string): string {
  return s.length > 60 ? s.slice(0, 60) + '…' : s;
}
