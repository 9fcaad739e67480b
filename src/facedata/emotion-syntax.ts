// The text form of an emotion set, in one place: the `emotions="…"` attribute and Facedata's
// `<expression set="…">` use it. Pure functions, linear in the text's length.
//
//   set       = [ entry *( separator entry ) ]      ; empty (or only separators) = neutral
//   separator = 1*( whitespace / "," / ";" )
//   entry     = name ( ":" / "=" ) value             ; spaces around ":" or "=" are allowed
//   name      = channel [ ".left" / ".right" ]       ; or an expression's name
//   value     = number / number "%"                  ; 0 … 1, or 0% … 100%
//
// Examples: "joy:0.75 surprise:0.5", "joy=75%, AU12.left=50%", "anger: .3; disgust: 20%".
// Whether a face knows a name is checked by the face.

/**
 * An emotion set: names → intensity in [0, 1] (values are clamped). A name is a channel (an
 * emotion label such as `joy`, an action id such as `AU12`), a channel on one side of the face
 * (`AU12.left`, `AU12.right`: that side's value, overriding the plain name), or a named
 * expression (`doubt`: each of its channels at the expression's values times this one).
 */
export type EmotionSet = Readonly<Record<string, number>>;

/** A malformed emotion set text; `token` is the part that is wrong. */
export class EmotionsSyntaxError extends SyntaxError {
  override readonly name = 'EmotionsSyntaxError';
  constructor(
    readonly token: string,
    what: string,
  ) {
    super(`emotions: ${JSON.stringify(clip(token))} — ${what}`);
  }
}

// Linear, all three: anchored, the alternatives start differently (a digit or a dot), and no
// quantified group can match the same characters as its neighbour.
export const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;
const NAME = /^[^\s,;:=%]+$/;
const SPACE = /\s/;

/**
 * The entries of the text: whitespace next to ":" or "=" joins, other runs of separators split.
 * One pass that keeps the last character kept (reading it back from a growing string would
 * flatten that string every time: quadratic); the split's class has no quantified overlap: linear.
 */
function tokens(text: string): string[] {
  const parts: string[] = [];
  let last = '',
    start = 0;
  for (let i = 0; i < text.length;) {
    if (!SPACE.test(text[i]!)) {
      last = text[i++]!;
      continue;
    }
    parts.push(text.slice(start, i));
    let j = i + 1;
    while (j < text.length && SPACE.test(text[j]!)) j++;
    const after = text[j];
    if (last !== ':' && last !== '=' && after !== ':' && after !== '=') parts.push(' ');
    i = start = j;
  }
  parts.push(text.slice(start));
  return parts
    .join('')
    .split(/[\s,;]+/)
    .filter((t) => t !== '');
}

/** Parses the text into an emotion set (names in the order given). Throws EmotionsSyntaxError. */
export function parseEmotions(text: string): Record<string, number> {
  const set: Record<string, number> = Object.create(null);
  for (const token of tokens(String(text))) {
    const sep = token.search(/[:=]/);
    if (sep < 0) {
      throw new EmotionsSyntaxError(
        token,
        `an entry is a name and a value, like "${NAME.test(token) ? token : 'joy'}:0.75"`,
      );
    }
    const name = token.slice(0, sep);
    const raw = token.slice(sep + 1);
    if (name === '')
      throw new EmotionsSyntaxError(token, 'the emotion name is missing before the ":" (like "joy:0.75")');
    if (!NAME.test(name) || name === '__proto__')
      throw new EmotionsSyntaxError(token, `${JSON.stringify(clip(name))} is not an emotion name`);
    if (raw === '') throw new EmotionsSyntaxError(token, `the value is missing (like "${name}:0.75" or "${name}:75%")`);
    const percent = raw.endsWith('%');
    const num = percent ? raw.slice(0, -1) : raw;
    if (!NUMBER.test(num)) {
      throw new EmotionsSyntaxError(token, 'the value must be a number like 0.75 or a percentage like 75%');
    }
    const value = percent ? Number(num) / 100 : Number(num);
    if (!(value >= 0 && value <= 1)) {
      throw new EmotionsSyntaxError(
        token,
        percent ? 'a percentage must be between 0% and 100%' : 'the value must be between 0 and 1 (or 0% and 100%)',
      );
    }
    if (Object.prototype.hasOwnProperty.call(set, name))
      throw new EmotionsSyntaxError(token, `${JSON.stringify(clip(name))} is given twice`);
    set[name] = value;
  }
  // A plain object from here on (callers may spread or JSON it).
  return { ...set };
}

/** A side key ("AU12.left"): it overrides its channel's plain value on that side, so 0 matters. */
export function isSideKey(name: string): boolean {
  return name.endsWith('.left') || name.endsWith('.right');
}

/**
 * The set as text ("joy:0.75 AU12.left:0.5"; "" = neutral): entries above 0, and side keys at
 * 0 (they switch a side off). Round-trips through parseEmotions.
 */
export function formatEmotions(set: EmotionSet): string {
  checkSet('formatEmotions(set)', set);
  return Object.keys(set)
    .filter((k) => set[k]! > 0 || (set[k] === 0 && isSideKey(k)))
    .map((k) => `${k}:${String(Math.min(1, set[k]!))}`)
    .join(' ');
}

export function clip(s: string): string {
  return s.length > 60 ? s.slice(0, 60) + '…' : s;
}

/** True for a plain object: an object literal's kind, or one made with Object.create(null). */
export function isPlainObject(v: unknown): v is object {
  const proto = typeof v === 'object' && v !== null ? Object.getPrototypeOf(v) : undefined;
  return proto === Object.prototype || proto === null;
}

/** A set argument of the text functions: a plain object, or a TypeError naming `fn`. */
export function checkSet(fn: string, set: unknown): void {
  if (!isPlainObject(set)) {
    throw new TypeError(
      `${fn}: set must be an emotion set, a plain object like { joy: 0.75 }; got ${set === null ? 'null' : Array.isArray(set) ? 'an array' : typeof set}`,
    );
  }
}
