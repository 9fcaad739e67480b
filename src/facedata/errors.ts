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

/** `features.xml:42:5: <addmuscle> names muscle "m99" …`: the form editors and terminals link to. */
export function formatProblem(p: FacedataProblem): string {
  const where = p.line > 0 ? `${p.file}:${p.line}:${p.column}` : p.file;
  const what = p.element ? `<${p.element}> ${p.message}` : p.message;
  return `${where}: ${what}`;
}

/** Thrown for bad Facedata (or a failed fetch); `errors` lists every problem, in file order. */
export class FacedataError extends Error {
  override readonly name = 'FacedataError';
  readonly errors: readonly FacedataProblem[];

  constructor(errors: readonly FacedataProblem[]) {
    const first = errors[0];
    const head = first ? formatProblem(first) : 'invalid Facedata';
    super(errors.length > 1 ? `${head} (and ${errors.length - 1} more)` : head);
    this.errors = errors;
  }
}
