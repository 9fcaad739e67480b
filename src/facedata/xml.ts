// XML to a small element tree with source locations, safely, in one linear pass.
//
// One scanner reads the whole file: it checks that the file is well-formed XML (refusing what
// an XML parser must refuse, at the place it finds it), checks the limits as it meets each
// tag, and builds the element tree as it goes. There is no second parser, so nothing the scan
// did not check can reach the tree, and no input can go round the limits. Entities are never
// expanded beyond the five predefined ones and character references, and nothing is fetched.
//
// Every step consumes input: the scanner moves forward only, by character loops and indexOf,
// and never looks back, so the time is linear in the file's length. There is no regular
// expression in it but one character class (the character check, xml/chars.ts), which is linear.
//
// Here: the document, its elements and their tags. Beside it, in xml/: cursor.ts (the position
// and the problems), attributes.ts (a start tag's attributes), markup.ts (comments, processing
// instructions, the XML declaration, the DOCTYPE), chars.ts (character classes), references.ts
// (entity and character references in values) and limits.ts.

import { clip, ProblemList, quote } from './errors.js';
import type { SourceLocation } from './types.js';
import { isXmlSpace } from './values.js';
import { attributes } from './xml/attributes.js';
import { charAt, firstNonXmlChar, trimEnd } from './xml/chars.js';
import { Cursor, Stop } from './xml/cursor.js';
import { LIMITS } from './xml/limits.js';
import { comment, doctype, processingInstruction, unknownDeclaration, xmlDeclaration } from './xml/markup.js';

export { LIMITS } from './xml/limits.js';
export { decodeReferences } from './xml/references.js';
export { NOT_XML_CHAR } from './xml/chars.js';

export interface XmlElement {
  readonly name: string;
  /** Attribute values with references decoded. Only attributes that decoded cleanly are here. */
  readonly attrs: ReadonlyMap<string, string>;
  readonly children: readonly XmlElement[];
  readonly loc: SourceLocation;
}

// Shared by every element without attributes or children (most of a face): a large file then
// allocates one object and one location per element.
const NO_ATTRS: ReadonlyMap<string, string> = new Map();
const NO_CHILDREN: readonly XmlElement[] = Object.freeze([]);

/**
 * Reads one source. Returns the <facedata> element, or undefined when the file could not be
 * read (the reasons are in `problems`). Problems that leave the file readable (an unknown
 * entity in a value, text in an element, a second root) are reported and reading goes on;
 * malformed XML and the limits end it at the first one, as in any XML parser.
 */
export function parseXml(
  text: string,
  file: string,
  problems: ProblemList = new ProblemList(),
): XmlElement | undefined {
  if (text.length > LIMITS.sourceLength) {
    problems.add({
      file,
      line: 0,
      column: 0,
      element: '',
      message: `is ${text.length} characters long; the limit is ${LIMITS.sourceLength}`,
    });
    return undefined;
  }
  let blank = true;
  for (let i = 0; i < text.length && blank; i++) blank = isXmlSpace(text.charCodeAt(i));
  if (blank) {
    problems.add({
      file,
      line: 0,
      column: 0,
      element: '',
      message: 'is empty; a Facedata file has a <facedata> element',
    });
    return undefined;
  }
  const scanner = new Scanner(text, file, problems);
  try {
    return scanner.document();
  } catch (e) {
    if (e instanceof Stop) return undefined;
    throw e;
  }
}

/** An element whose start tag is read and whose end tag is not yet. */
interface Open {
  readonly name: string;
  readonly attrs: ReadonlyMap<string, string>;
  readonly children: XmlElement[];
  readonly loc: SourceLocation;
  readonly offset: number;
}

class Scanner extends Cursor {
  private elements = 0;
  private readonly stack: Open[] = [];

  // ---- the document ---------------------------------------------------------------------------

  document(): XmlElement | undefined {
    const text = this.text;
    if (text.charCodeAt(0) === 0xfeff) this.pos = 1; // a byte order mark
    const bad = firstNonXmlChar(text);
    if (bad !== -1) {
      this.fail(bad, `contains the character ${charAt(text, bad)}, which XML does not allow`);
    }
    if (
      text.startsWith('<?xml', this.pos) &&
      (isXmlSpace(text.charCodeAt(this.pos + 5)) || text.startsWith('?>', this.pos + 5))
    ) {
      xmlDeclaration(this);
    }

    let root: XmlElement | undefined;
    let seenRoot = false;
    let seenDoctype = false;
    for (;;) {
      this.skipSpace();
      const at = this.pos;
      if (at >= text.length) break;
      if (text.charCodeAt(at) !== 0x3c /* < */) {
        const end = text.indexOf('<', at);
        const content = text.slice(at, end === -1 ? text.length : end);
        this.fail(
          at,
          `text ${quote(trimEnd(content), 20)} ${seenRoot ? 'after' : 'before'} the root element; only comments, processing instructions and white space may stand outside it`,
        );
      }
      if (text.startsWith('<!--', at)) comment(this);
      else if (text.startsWith('<?', at)) processingInstruction(this);
      else if (text.startsWith('<!DOCTYPE', at)) {
        if (seenRoot) this.fail(at, 'a DOCTYPE is allowed only before the root element');
        if (seenDoctype) this.fail(at, 'a file has one DOCTYPE; this is a second');
        seenDoctype = true;
        doctype(this);
      } else if (text.startsWith('<![CDATA[', at)) this.fail(at, 'a CDATA section is allowed only inside an element');
      else if (text.startsWith('<!', at)) unknownDeclaration(this);
      else if (text.startsWith('</', at))
        this.fail(at, `the end tag </${clip(this.nameAt(at + 2) ?? '')}> closes no element`);
      else {
        const element = this.element();
        if (seenRoot) this.report(at, element.name, 'is a second root element; a file has one <facedata>');
        else if (element.name !== 'facedata')
          this.report(at, element.name, 'is the root element; a Facedata file has <facedata> as its root');
        else root = element;
        seenRoot = true;
      }
    }
    if (!seenRoot) this.fail(0, 'has no <facedata> element', '');
    return root;
  }

  /** An element and everything in it; `pos` is at its "<". Iterative: the stack is the nesting. */
  private element(): XmlElement {
    const text = this.text;
    const stack = this.stack;
    let done: XmlElement | undefined = this.startTag();
    while (stack.length > 0) {
      const parent = stack[stack.length - 1]!;
      const lt = text.indexOf('<', this.pos);
      if (lt !== this.pos) this.content(parent, lt === -1 ? text.length : lt);
      if (lt === -1) {
        this.fail(
          text.length,
          `the file ends here, but <${clip(parent.name)}> opened at ${this.at(parent.offset)} is never closed`,
        );
      }
      if (text.startsWith('</', lt)) {
        this.endTag(parent);
        stack.pop();
        done = {
          name: parent.name,
          attrs: parent.attrs,
          children: parent.children.length > 0 ? parent.children : NO_CHILDREN,
          loc: parent.loc,
        };
        const outer = stack[stack.length - 1];
        if (outer) outer.children.push(done);
      } else if (text.startsWith('<!--', lt)) comment(this);
      else if (text.startsWith('<?', lt)) processingInstruction(this);
      else if (text.startsWith('<![CDATA[', lt)) this.cdata(parent);
      else if (text.startsWith('<!DOCTYPE', lt)) this.fail(lt, 'a DOCTYPE is allowed only before the root element');
      else if (text.startsWith('<!', lt)) unknownDeclaration(this);
      else {
        const child = this.startTag();
        if (child) parent.children.push(child);
      }
    }
    return done!;
  }

  /** Character data from `pos` to `end` inside `parent`: only white space is allowed. */
  private content(parent: Open, end: number): void {
    const text = this.text;
    let i = this.pos;
    while (i < end && isXmlSpace(text.charCodeAt(i))) i++;
    if (i < end) this.reportText(parent, text.slice(i, Math.min(end, i + 64)));
    this.pos = end;
  }

  private reportText(parent: Open, content: string): void {
    this.report(
      parent.offset,
      parent.name,
      `contains text ${quote(trimEnd(content), 20)}; Facedata elements hold only elements`,
    );
  }

  /**
   * A start tag at `pos`. Returns the element when it is empty (`<a/>`); otherwise pushes it
   * onto the stack and returns undefined. Checks the limits: element count, depth, attributes.
   */
  private startTag(): XmlElement | undefined {
    const text = this.text;
    const start = this.pos;
    const name = this.nameAt(start + 1);
    if (name === undefined) {
      const open = this.stack[this.stack.length - 1];
      if (start + 1 >= text.length) {
        this.fail(
          text.length,
          `the file ends after "<"${open ? `, and <${clip(open.name)}> opened at ${this.at(open.offset)} is never closed` : ''}`,
        );
      }
      this.fail(
        start,
        `"<" must start a tag, a comment or a declaration; here it is followed by ${charAt(text, start + 1)} (write &lt; for a "<" in text)`,
      );
    }
    if (++this.elements > LIMITS.elements) {
      this.fail(start, `is element number ${this.elements}; the limit is ${LIMITS.elements} elements per file`, '');
    }
    const depth = this.stack.length + 1;
    if (depth > LIMITS.depth) this.fail(start, `is nested ${depth} deep; the limit is ${LIMITS.depth}`, '');

    this.pos = start + 1 + name.length;
    const attrs = attributes(this, name, start) ?? NO_ATTRS;
    const loc = this.locate(start);
    if (text.charCodeAt(this.pos) === 0x2f /* / */) {
      this.pos += 2;
      return { name, attrs, children: NO_CHILDREN, loc };
    }
    this.pos++;
    this.stack.push({ name, attrs, children: [], loc, offset: start });
    return undefined;
  }

  /** An end tag at `pos`, which must close `open`. */
  private endTag(open: Open): void {
    const text = this.text;
    const start = this.pos;
    const name = this.nameAt(start + 2);
    if (name === undefined) {
      if (start + 2 >= text.length) this.endsInside(`the end tag of <${clip(open.name)}>`, start);
      this.fail(
        start,
        `"</" must be followed by the name of the element it closes, <${clip(open.name)}> opened at ${this.at(open.offset)}`,
      );
    }
    this.pos = start + 2 + name.length;
    this.skipSpace();
    if (this.pos >= text.length) this.endsInside(`the </${clip(name)}> tag`, start);
    if (text.charCodeAt(this.pos) !== 0x3e)
      this.fail(this.pos, `${charAt(text, this.pos)} is not allowed in the </${clip(name)}> tag`);
    if (name !== open.name) {
      const { line, column } = this.locate(open.offset);
      this.fail(
        start,
        `Expected closing tag '${clip(open.name)}' (opened in line ${line}, col ${column}) instead of closing tag '${clip(name)}'.`,
      );
    }
    this.pos++;
  }

  private cdata(parent: Open): void {
    const start = this.pos;
    const end = this.text.indexOf(']]>', start + 9);
    if (end === -1) this.endsInside('a CDATA section', start);
    let i = start + 9;
    while (i < end && isXmlSpace(this.text.charCodeAt(i))) i++;
    if (i < end) this.reportText(parent, this.text.slice(i, Math.min(end, i + 64)));
    this.pos = end + 3;
  }
}
