// The attributes of a start tag: names, "=", quoted values, decoded. A repeated, overlong or
// undecodable attribute is reported and left out; malformed syntax ends the file's reading.

import { clip } from '../errors.js';
import { trimXmlSpace } from '../values.js';
import { charAt } from './chars.js';
import type { Cursor } from './cursor.js';
import { LIMITS } from './limits.js';
import { decodeReferences } from './references.js';

/**
 * Reads the attributes of the <name> tag that opened at `start`, from the cursor (just after
 * the name) up to the tag's ">" or "/>", where it leaves the cursor. Returns them, or undefined
 * when there are none to keep.
 */
export function attributes(c: Cursor, name: string, start: number): Map<string, string> | undefined {
  const text = c.text;
  let attrs: Map<string, string> | undefined;
  /** Every attribute name met (including those reported and left out), to find a repeat. */
  let seen: Set<string> | undefined;
  let count = 0;
  for (;;) {
    const spaced = c.skipSpace();
    const at = c.pos;
    if (at >= text.length) c.endsInside(`the <${clip(name)}> tag`, start);
    const ch = text.charCodeAt(at);
    if (ch === 0x3e /* > */ || (ch === 0x2f /* / */ && text.charCodeAt(at + 1) === 0x3e)) {
      if (count > LIMITS.attributes)
        c.fail(start, `has ${count} attributes; the limit is ${LIMITS.attributes} per element`, '');
      return attrs;
    }
    if (ch === 0x2f) {
      if (at + 1 >= text.length) c.endsInside(`the <${clip(name)}> tag`, start);
      c.fail(at, `"/" in the <${clip(name)}> tag must be followed by ">"`);
    }
    const attr = c.nameAt(at);
    if (attr === undefined) {
      c.fail(
        at,
        ch === 0x3c
          ? `the <${clip(name)}> tag opened at ${c.at(start)} is not closed: a "<" comes before its ">"`
          : `${charAt(text, at)} is not allowed here in the <${clip(name)}> tag`,
      );
    }
    if (!spaced)
      c.fail(at, `attribute ${clip(attr)} of <${clip(name)}> must be separated from what comes before it by a space`);
    c.pos = at + attr.length;
    c.skipSpace();
    if (text.charCodeAt(c.pos) !== 0x3d /* = */) {
      if (c.pos >= text.length) c.endsInside(`the <${clip(name)}> tag`, start);
      c.fail(c.pos, `attribute ${clip(attr)} of <${clip(name)}> needs "=" and a value in quotes`);
    }
    c.pos++;
    c.skipSpace();
    const q = text[c.pos];
    if (q !== '"' && q !== "'") {
      if (c.pos >= text.length) c.endsInside(`the <${clip(name)}> tag`, start);
      c.fail(c.pos, `the value of attribute ${clip(attr)} of <${clip(name)}> must be in quotes`);
    }
    const open = c.pos;
    const close = text.indexOf(q, open + 1);
    if (close === -1) c.endsInside(`the value of attribute ${clip(attr)} of <${clip(name)}>,`, open);
    c.pos = close + 1;
    // Past the limit, attributes are only counted, for the message.
    if (++count > LIMITS.attributes) continue;
    seen ??= new Set();
    if (seen.has(attr)) {
      c.report(start, name, `has the attribute ${clip(attr)} twice`);
      continue;
    }
    seen.add(attr);
    const length = close - open - 1;
    if (length > LIMITS.attributeLength) {
      c.report(
        start,
        name,
        `attribute ${clip(attr)} is ${length} characters long; the limit is ${LIMITS.attributeLength}`,
      );
      continue;
    }
    // Trimmed, as this reader always has (ids, urls, numbers): of XML white space only, so
    // a value padded with U+00A0 keeps it (and is no number).
    const value = decodeReferences(trimXmlSpace(text.slice(open + 1, close)));
    if (typeof value === 'string') (attrs ??= new Map()).set(attr, value);
    else c.report(start, name, `attribute ${clip(attr)}: ${value.error}`);
  }
}
