// XML to a small element tree with source locations, safely.
//
// fast-xml-parser does the parsing; around it we add what Facedata needs and the library
// does not do: limits checked before parsing (so hostile input is rejected before it costs
// memory), no entity expansion beyond the five predefined ones and character references,
// line and column for every element, and problems instead of exceptions.

import { XMLParser, XMLValidator } from 'fast-xml-parser';
import type { FacedataProblem } from './errors.js';
import type { SourceLocation } from './types.js';

/** Limits on one source. A realistic face is a few hundred elements and about 100 KB. */
export const LIMITS = {
  /** Characters per source (about 5 MB of ASCII). */
  sourceLength: 5_000_000,
  /** Element nesting; Facedata needs 6 (facedata/feature/segment/alphamapping/mapping/values). */
  depth: 32,
  /** Characters per attribute value. */
  attributeLength: 10_000,
  /** Elements per source. */
  elements: 50_000,
  /** Attributes per element; Facedata needs at most 8 (a <values> of a brush). */
  attributes: 100,
  /** Largest magnitude of a number: faces are hundreds of units across; beyond this, splines at
   *  extreme tensions overflow to Infinity. */
  magnitude: 1_000_000,
} as const;

export interface XmlElement {
  readonly name: string;
  /** Attribute values with references decoded. Only attributes that decoded cleanly are here. */
  readonly attrs: ReadonlyMap<string, string>;
  readonly children: readonly XmlElement[];
  readonly loc: SourceLocation;
}

export interface XmlResult {
  /** The <facedata> element, or undefined when the source could not be read. */
  readonly root?: XmlElement;
  readonly problems: FacedataProblem[];
}

// The library types this as the Symbol wrapper; it is a plain symbol.
const META = XMLParser.getMetaDataSymbol() as unknown as symbol;

const PARSER_OPTIONS = {
  preserveOrder: true,
  ignoreAttributes: false,
  attributeNamePrefix: '',
  parseAttributeValue: false,
  parseTagValue: false,
  // We decode references ourselves, so that an unknown entity is a located problem and
  // nothing declared in a DOCTYPE is ever expanded.
  processEntities: false,
  htmlEntities: false,
  captureMetaData: true,
  trimValues: true,
  maxNestedTags: LIMITS.depth + 1,
  // The library refuses these names with an unlocated exception; escaping them lets the
  // reader report them as unknown elements or attributes, in place. Other names that are
  // Object.prototype members (toString, …) are harmless as own properties: keep them as written.
  transformTagName: escapeName,
  transformAttributeName: escapeName,
  onDangerousProperty: (name: string) => name,
};

const RESERVED = new Set(['__proto__', 'constructor', 'prototype']);
// '~' cannot start an XML name, so an escaped name never meets a real one.
function escapeName(name: string): string {
  return RESERVED.has(name) ? `~${name}` : name;
}
function unescapeName(name: string): string {
  return name.startsWith('~') ? name.slice(1) : name;
}

export function parseXml(text: string, file: string): XmlResult {
  const problems: FacedataProblem[] = [];
  const report = (loc: SourceLocation, element: string, message: string): void => {
    problems.push({ ...loc, element, message });
  };

  if (text.length > LIMITS.sourceLength) {
    report({ file, line: 0, column: 0 }, '', `is ${text.length} characters long; the limit is ${LIMITS.sourceLength}`);
    return { problems };
  }
  if (text.trim() === '') {
    report({ file, line: 0, column: 0 }, '', 'is empty; a Facedata file has a <facedata> element');
    return { problems };
  }
  const locate = locator(text, file);

  const limit = prescan(text);
  if (limit) {
    report(locate(limit.offset), '', limit.message);
    return { problems };
  }

  const valid = XMLValidator.validate(text);
  if (valid !== true) {
    const { line, col, msg } = valid.err;
    report({ file, line: line || 1, column: col || 1 }, '', `is not well-formed XML: ${msg}`);
    return { problems };
  }

  let nodes: unknown[];
  try {
    nodes = new XMLParser(PARSER_OPTIONS).parse(text) as unknown[];
  } catch (e) {
    report({ file, line: 1, column: 1 }, '', `could not be parsed: ${e instanceof Error ? e.message : String(e)}`);
    return { problems };
  }

  const start: SourceLocation = { file, line: 1, column: 1 };
  let root: XmlElement | undefined;
  const build = (node: RawNode, name: string, parentLoc: SourceLocation): XmlElement => {
    const offset = (node as unknown as Record<symbol, { startIndex?: number } | undefined>)[META]?.startIndex;
    const loc = offset === undefined ? parentLoc : locate(offset);
    const attrs = new Map<string, string>();
    for (const [escaped, raw] of Object.entries(node[':@'] ?? {})) {
      const attr = unescapeName(escaped);
      if (raw.length > LIMITS.attributeLength) {
        report(loc, name, `attribute ${attr} is ${raw.length} characters long; the limit is ${LIMITS.attributeLength}`);
        continue;
      }
      const value = decodeReferences(raw);
      if (typeof value === 'string') attrs.set(attr, value);
      else report(loc, name, `attribute ${attr}: ${value.error}`);
    }
    const children: XmlElement[] = [];
    for (const child of node[name] as RawNode[]) {
      const childName = nameOf(child);
      if (childName === '#text') reportText(child, loc, name);
      else if (childName !== undefined && !childName.startsWith('?')) children.push(build(child, childName, loc));
    }
    return { name: unescapeName(name), attrs, children, loc };
  };
  const reportText = (node: RawNode, loc: SourceLocation, name: string): void => {
    const content = String(node['#text'] ?? '').trim();
    if (content === '') return;
    const shown = content.length > 20 ? `${content.slice(0, 20)}…` : content;
    report(loc, name, `contains text "${shown}"; Facedata elements hold only elements`);
  };

  for (const node of nodes as RawNode[]) {
    const name = nameOf(node);
    if (name === undefined || name.startsWith('?')) continue;
    if (name === '#text') {
      reportText(node, start, '');
      continue;
    }
    const element = build(node, name, start);
    if (root) report(element.loc, name, 'is a second root element; a file has one <facedata>');
    else if (name !== 'facedata') report(element.loc, name, 'is the root element; a Facedata file has <facedata> as its root');
    else root = element;
  }
  if (!root && problems.length === 0) report(start, '', 'has no <facedata> element');
  return root ? { root, problems } : { problems };
}

interface RawNode {
  [key: string]: unknown;
  ':@'?: Record<string, string>;
}

// With preserveOrder, a node is { tagName: children, ':@': attributes }.
function nameOf(node: RawNode): string | undefined {
  return Object.keys(node).find((key) => key !== ':@');
}

/** Offsets to 1-based line and column. */
function locator(text: string, file: string): (offset: number) => SourceLocation {
  const lineStarts = [0];
  for (let i = text.indexOf('\n'); i !== -1; i = text.indexOf('\n', i + 1)) lineStarts.push(i + 1);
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

const PREDEFINED: Readonly<Record<string, string>> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/** Decodes the five predefined entities and character references; anything else is an error. */
function decodeReferences(raw: string): string | { error: string } {
  if (raw.includes('<')) return { error: `"<" is not allowed in an attribute value (write &lt;)` };
  let out = '';
  let last = 0;
  for (let amp = raw.indexOf('&'); amp !== -1; amp = raw.indexOf('&', last)) {
    const semi = raw.indexOf(';', amp);
    const name = semi === -1 ? '' : raw.slice(amp + 1, semi);
    if (!/^(?:[A-Za-z_][\w.-]*|#\d+|#x[0-9a-fA-F]+)$/.test(name)) {
      return { error: 'has an "&" that starts no reference (write &amp;)' };
    }
    let decoded = Object.hasOwn(PREDEFINED, name) ? PREDEFINED[name] : undefined;
    if (name.startsWith('#')) {
      const code = name[1] === 'x' ? parseInt(name.slice(2), 16) : parseInt(name.slice(1), 10);
      if (!isXmlChar(code)) return { error: `&${name}; is not a character XML allows` };
      decoded = String.fromCodePoint(code);
    }
    if (decoded === undefined) {
      return { error: `uses the entity &${name};, which grimace-face does not expand (only &amp; &lt; &gt; &quot; &apos; and character references)` };
    }
    out += raw.slice(last, amp) + decoded;
    last = semi + 1;
  }
  return out + raw.slice(last);
}

function isXmlChar(c: number): boolean {
  return c === 0x9 || c === 0xa || c === 0xd || (c >= 0x20 && c <= 0xd7ff) ||
    (c >= 0xe000 && c <= 0xfffd) || (c >= 0x10000 && c <= 0x10ffff);
}

/**
 * A cheap scan over the tags before the real parse: nesting depth, element count and entity
 * declarations (billion laughs, external entities). It stops at anything it does not
 * understand and leaves that to the validator, which reports malformed XML precisely.
 */
function prescan(text: string): { offset: number; message: string } | undefined {
  const tag = /<(\/?)[^\s/>!?]+(?:[^>"']|"[^"]*"|'[^']*')*>/y;
  let depth = 0;
  let elements = 0;
  let i = text.indexOf('<');
  while (i !== -1) {
    let next: number;
    if (text.startsWith('<!--', i)) next = after(text, '-->', i + 4);
    else if (text.startsWith('<![CDATA[', i)) next = after(text, ']]>', i + 9);
    else if (text.startsWith('<?', i)) next = after(text, '?>', i + 2);
    else if (text.startsWith('<!DOCTYPE', i)) {
      const doctype = scanDoctype(text, i);
      if (doctype.entityAt !== undefined) {
        return {
          offset: doctype.entityAt,
          message: '<!ENTITY> declarations are not allowed: grimace-face expands no entities beyond &amp; &lt; &gt; &quot; &apos;',
        };
      }
      next = doctype.end;
    } else {
      tag.lastIndex = i;
      const m = tag.exec(text);
      if (!m) return undefined;
      next = tag.lastIndex;
      if (m[1]) depth--;
      else {
        if (++elements > LIMITS.elements) return { offset: i, message: `is element number ${elements}; the limit is ${LIMITS.elements} elements per file` };
        const attributes = countValues(m[0]);
        if (attributes > LIMITS.attributes) return { offset: i, message: `has ${attributes} attributes; the limit is ${LIMITS.attributes} per element` };
        if (!m[0].endsWith('/>') && ++depth > LIMITS.depth) return { offset: i, message: `is nested ${depth} deep; the limit is ${LIMITS.depth}` };
      }
    }
    if (next === -1) return undefined;
    i = text.indexOf('<', next);
  }
  return undefined;
}

/** The quoted values in a start tag: one per attribute. */
function countValues(tag: string): number {
  let n = 0;
  for (let i = 0; i < tag.length; i++) {
    const c = tag[i];
    if (c !== '"' && c !== "'") continue;
    const close = tag.indexOf(c, i + 1);
    if (close === -1) break;
    n++;
    i = close;
  }
  return n;
}

function after(text: string, end: string, from: number): number {
  const at = text.indexOf(end, from);
  return at === -1 ? -1 : at + end.length;
}

/** Finds the end of a DOCTYPE, and any <!ENTITY in its internal subset. */
function scanDoctype(text: string, start: number): { end: number; entityAt?: number } {
  let inSubset = false;
  for (let i = start + 9; i < text.length; i++) {
    const c = text[i];
    if (inSubset && text.startsWith('<!--', i)) {
      const end = after(text, '-->', i + 4);
      if (end === -1) return { end };
      i = end - 1;
    } else if (c === '"' || c === "'") {
      const close = text.indexOf(c, i + 1);
      if (close === -1) return { end: -1 };
      i = close;
    } else if (inSubset) {
      if (text.startsWith('<!ENTITY', i)) return { end: -1, entityAt: i };
      if (c === ']') inSubset = false;
    } else if (c === '[') inSubset = true;
    else if (c === '>') return { end: i + 1 };
  }
  return { end: -1 };
}
