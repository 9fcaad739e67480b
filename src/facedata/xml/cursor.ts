// One source being scanned: the text, the position, and the ways a scan reports a problem and
// stops. The element scanner (xml.ts) and the markup around elements (markup.ts) share it.

import { clip, type ProblemList } from '../errors.js';
import type { SourceLocation } from '../types.js';
import { isXmlSpace } from '../values.js';
import { nameEnd } from './chars.js';

const NOT_WELL_FORMED = 'is not well-formed XML: ';

/** Thrown inside the scanner after a problem that ends the file's reading. */
export class Stop {}

export class Cursor {
  /** The offset of the next character to read; it only moves forward. */
  pos = 0;
  readonly locate: (offset: number) => SourceLocation;

  constructor(
    readonly text: string,
    file: string,
    private readonly problems: ProblemList,
  ) {
    this.locate = locator(text, file);
  }

  // ---- problems ------------------------------------------------------------------------------

  report(offset: number, element: string, message: string): void {
    this.problems.add({ ...this.locate(offset), element: clip(element), message });
  }

  /** Reports malformed XML at `offset` and stops reading the file. */
  fail(offset: number, message: string, prefix = NOT_WELL_FORMED): never {
    this.report(offset, '', prefix + message);
    throw new Stop();
  }

  /** The file ended inside something that opened at `start`. */
  endsInside(what: string, start: number): never {
    return this.fail(this.text.length, `the file ends inside ${what} opened at ${this.at(start)}`);
  }

  at(offset: number): string {
    const { line, column } = this.locate(offset);
    return `${line}:${column}`;
  }

  // ---- reading ------------------------------------------------------------------------------

  /** Skips XML white space; true when there was some. */
  skipSpace(): boolean {
    const start = this.pos;
    while (this.pos < this.text.length && isXmlSpace(this.text.charCodeAt(this.pos))) this.pos++;
    return this.pos > start;
  }

  /** The XML Name starting at `offset`, or undefined when none starts there. */
  nameAt(offset: number): string | undefined {
    const end = nameEnd(this.text, offset);
    return end === offset ? undefined : this.text.slice(offset, end);
  }
}

/** Offsets to 1-based line and column. A line ends at LF, CR LF or CR, as XML has it. */
function locator(text: string, file: string): (offset: number) => SourceLocation {
  const lineStarts = [0];
  if (text.includes('\r')) {
    for (let i = 0; i < text.length; i++) {
      const c = text.charCodeAt(i);
      if (c === 0xa || (c === 0xd && text.charCodeAt(i + 1) !== 0xa)) lineStarts.push(i + 1);
    }
  } else {
    for (let i = text.indexOf('\n'); i !== -1; i = text.indexOf('\n', i + 1)) lineStarts.push(i + 1);
  }
  return (offset) => {
    let lo = 0;
    let hi = lineStarts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if ((lineStarts[mid] ?? 0) <= offset) lo = mid;
      else hi = mid - 1;
    }
    return { file, line: lo + 1, column: offset - (lineStarts[lo] ?? 0) + 1 };
  };
}
