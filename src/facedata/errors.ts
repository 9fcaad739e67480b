// Errors from reading Facedata: every problem found in one pass, each with its place.

/** One thing wrong with the input. `line` and `column` are 1-based; line 0 means "the whole file". */
export interface FacedataProblem {
  /** The source's URL, or `#n` (its 1-based position in the list) when it has none. */
  readonly file: string;
  readonly line: number;
  readonly column: number;
  /** The element's name (`addmuscle`), or '' for problems not tied to an element. */
  readonly element: string;
  /** What is wrong, without the location: `names muscle "m99" in group "feature", which is not defined`. */
  readonly message: string;
}

/** Problems kept per read: a hostile file can hold millions, and the first ones are what an author fixes. */
export const MAX_PROBLEMS = 100;

/** Problems as they are found: the first MAX_PROBLEMS are kept, the rest only counted. */
export class ProblemList {
  readonly kept: FacedataProblem[] = [];
  total = 0;

  add(problem: FacedataProblem): void {
    if (this.total++ < MAX_PROBLEMS) this.kept.push(problem);
  }
}

/** Input shown in a message, cut at `max` characters (never inside a surrogate pair). */
export function clip(text: string, max = 40): string {
  if (text.length <= max) return text;
  const last = text.charCodeAt(max - 1);
  const end = last >= 0xd800 && last <= 0xdbff ? max - 1 : max;
  return `${text.slice(0, end)}…`;
}

/**
 * Input quoted in a message: clipped, and escaped so that quotes, control characters and
 * characters that look like a space or nothing show (" 1" with a no-break space is "\u00a01").
 */
export function quote(text: string, max = 40): string {
  return JSON.stringify(clip(text, max)).replace(
    INVISIBLE,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
}
// C1 controls, no-break and other Unicode spaces, soft hyphen, zero-width and direction marks,
// line and paragraph separators, the byte order mark. One character class: linear.
const INVISIBLE = /[\u0080-\u00a0\u00ad\u1680\u180e\u2000-\u200f\u2028-\u202f\u205f-\u206f\u3000\ufeff]/g;

/** `features.xml:42:5: <addmuscle> names muscle "m99" …`: the form editors and terminals link to. */
export function formatProblem(p: FacedataProblem): string {
  const where = p.line > 0 ? `${p.file}:${p.line}:${p.column}` : p.file;
  const what = p.element ? `<${clip(p.element)}> ${p.message}` : p.message;
  return `${where}: ${what}`;
}

/**
 * Thrown for bad Facedata (or a failed fetch); `errors` lists the problems, in file order: all
 * of them, or the first MAX_PROBLEMS found when there were more (`total` counts them all).
 */
export class FacedataError extends Error {
  override readonly name = 'FacedataError';
  readonly errors: readonly FacedataProblem[];
  /** How many problems were found; more than `errors.length` when the list was cut short. */
  readonly total: number;

  constructor(errors: readonly FacedataProblem[], total = errors.length) {
    const first = errors[0];
    const head = first ? formatProblem(first) : 'invalid Facedata';
    super(total > 1 ? `${head} (and ${total - 1} more)` : head);
    this.errors = errors;
    this.total = Math.max(total, errors.length);
  }
}
