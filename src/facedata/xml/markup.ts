// The markup around and between elements: comments, processing instructions, the XML
// declaration, the DOCTYPE (checked in outline, then ignored) and unknown "<!" constructs.
// Each reads forward from the cursor's position, at the construct's "<".

import { clip, quote } from '../errors.js';
import { isXmlSpace } from '../values.js';
import { charAt, isEncodingName, isPubidChar, isVersion } from './chars.js';
import type { Cursor } from './cursor.js';

/** `<!-- … -->`: "--" may not stand inside. */
export function comment(c: Cursor): void {
  const start = c.pos;
  const dashes = c.text.indexOf('--', start + 4);
  if (dashes === -1) c.endsInside('a comment', start);
  if (c.text.charCodeAt(dashes + 2) !== 0x3e) {
    if (dashes + 2 >= c.text.length) c.endsInside('a comment', start);
    c.fail(dashes, `"--" is not allowed inside a comment (the comment opened at ${c.at(start)})`);
  }
  c.pos = dashes + 3;
}

/** `<?target …?>`; `<?xml …?>` is the XML declaration, allowed only at the very start. */
export function processingInstruction(c: Cursor): void {
  const text = c.text;
  const start = c.pos;
  const target = c.nameAt(start + 2);
  if (target === undefined) {
    if (start + 2 >= text.length) c.endsInside('a processing instruction', start);
    c.fail(start, '"<?" must be followed by the name of a processing instruction');
  }
  if (target.toLowerCase() === 'xml') {
    c.fail(
      start,
      target === 'xml'
        ? 'an XML declaration (<?xml …?>) is allowed only at the very start of the file'
        : `<?${target} is not allowed: the name xml is reserved (an XML declaration is <?xml …?>, at the very start of the file)`,
    );
  }
  const after = start + 2 + target.length;
  if (!text.startsWith('?>', after) && !isXmlSpace(text.charCodeAt(after))) {
    if (after >= text.length) c.endsInside(`the processing instruction <?${clip(target)}`, start);
    c.fail(after, `the name of the processing instruction <?${clip(target)} must be followed by a space or "?>"`);
  }
  const end = text.indexOf('?>', after);
  if (end === -1) c.endsInside(`the processing instruction <?${clip(target)}`, start);
  c.pos = end + 2;
}

/** `<?xml version="1.0" encoding="…" standalone="…"?>` at the start: the version is required, the order fixed. */
export function xmlDeclaration(c: Cursor): void {
  const text = c.text;
  const start = c.pos;
  c.pos = start + 5;
  const expected = ['version', 'encoding', 'standalone'];
  let next = 0;
  for (;;) {
    const spaced = c.skipSpace();
    if (text.startsWith('?>', c.pos)) {
      if (next === 0) c.fail(start, 'the XML declaration needs a version: <?xml version="1.0"?>');
      c.pos += 2;
      return;
    }
    if (c.pos >= text.length) c.endsInside('the XML declaration', start);
    const at = c.pos;
    const name = c.nameAt(at);
    const index = name === undefined ? -1 : expected.indexOf(name);
    if (name === undefined || !spaced || index < next || (next === 0 && index !== 0)) {
      c.fail(
        at,
        'the XML declaration is <?xml version="1.0" encoding="…" standalone="yes|no"?>, encoding and standalone optional, in this order',
      );
    }
    next = index + 1;
    c.pos = at + name.length;
    c.skipSpace();
    if (c.pos >= text.length) c.endsInside('the XML declaration', start);
    if (text.charCodeAt(c.pos) !== 0x3d)
      c.fail(c.pos, `${name} in the XML declaration needs "=" and a value in quotes`);
    c.pos++;
    c.skipSpace();
    const q = text[c.pos];
    const close = q === '"' || q === "'" ? text.indexOf(q, c.pos + 1) : -1;
    if (close === -1 && (q === '"' || q === "'" || c.pos >= text.length)) c.endsInside('the XML declaration', start);
    if (close === -1) c.fail(c.pos, `${name} in the XML declaration needs a value in quotes`);
    const value = text.slice(c.pos + 1, close);
    const ok =
      name === 'version'
        ? isVersion(value)
        : name === 'encoding'
          ? isEncodingName(value)
          : value === 'yes' || value === 'no';
    if (!ok) c.fail(c.pos, `${quote(value)} is not a valid ${name} in the XML declaration`);
    c.pos = close + 1;
  }
}

/** `<!DOCTYPE name (SYSTEM "…" | PUBLIC "…" "…")? ([ internal subset ])? >`; no <!ENTITY> in it. */
export function doctype(c: Cursor): void {
  const text = c.text;
  const start = c.pos;
  c.pos = start + 9;
  const check = (ok: boolean, at: number, message: string): void => {
    if (c.pos >= text.length) c.endsInside('the DOCTYPE', start);
    if (!ok) c.fail(at, message);
  };
  check(c.skipSpace(), c.pos, 'a space must follow <!DOCTYPE');
  const name = c.nameAt(c.pos);
  check(name !== undefined, c.pos, "<!DOCTYPE must be followed by the root element's name");
  c.pos += name!.length;
  const spaced = c.skipSpace();
  const keyword = ['SYSTEM', 'PUBLIC'].find((k) => text.startsWith(k, c.pos));
  if (keyword) {
    check(spaced, c.pos, `a space must come before ${keyword}`);
    c.pos += keyword.length;
    if (keyword === 'PUBLIC') {
      check(c.skipSpace(), c.pos, 'a space must follow PUBLIC');
      literal(c, start, true);
    }
    check(c.skipSpace(), c.pos, `${keyword} needs a quoted system identifier after a space`);
    literal(c, start, false);
    c.skipSpace();
  }
  if (text[c.pos] === '[') {
    c.pos++;
    internalSubset(c, start);
    c.skipSpace();
  }
  check(text[c.pos] === '>', c.pos, `${charAt(text, c.pos)} is not allowed here in the DOCTYPE`);
  c.pos++;
}

/** A quoted system (or public) identifier in a DOCTYPE or declaration. */
function literal(c: Cursor, doctype: number, pubid: boolean): void {
  const text = c.text;
  const q = text[c.pos];
  if (c.pos >= text.length) c.endsInside('the DOCTYPE', doctype);
  if (q !== '"' && q !== "'") c.fail(c.pos, `a ${pubid ? 'public' : 'system'} identifier must be in quotes`);
  const close = text.indexOf(q, c.pos + 1);
  if (close === -1) c.endsInside('a quoted identifier', c.pos);
  if (pubid) {
    for (let i = c.pos + 1; i < close; i++) {
      if (!isPubidChar(text.charCodeAt(i))) c.fail(i, `${charAt(text, i)} is not allowed in a public identifier`);
    }
  }
  c.pos = close + 1;
}

/** The declarations between [ and ]; the DOCTYPE is otherwise ignored, so only their outline is checked. */
function internalSubset(c: Cursor, doctype: number): void {
  const text = c.text;
  for (;;) {
    c.skipSpace();
    const at = c.pos;
    if (at >= text.length) c.endsInside('the DOCTYPE', doctype);
    if (text[at] === ']') {
      c.pos++;
      return;
    }
    if (text.startsWith('<!--', at)) comment(c);
    else if (text.startsWith('<?', at)) processingInstruction(c);
    else if (text.startsWith('<!ENTITY', at)) {
      c.fail(
        at,
        '<!ENTITY> declarations are not allowed: grimace-face expands no entities beyond &amp; &lt; &gt; &quot; &apos;',
        '',
      );
    } else if (text[at] === '%') {
      c.fail(at, 'parameter entity references (%name;) are not allowed: grimace-face expands no entities');
    } else {
      const keyword = ['<!ELEMENT', '<!ATTLIST', '<!NOTATION'].find((k) => text.startsWith(k, at));
      c.pos = at + (keyword?.length ?? 0);
      if (!keyword || !c.skipSpace()) {
        if (c.pos >= text.length) c.endsInside('the DOCTYPE', doctype);
        c.fail(
          at,
          `${quote(text.slice(at, at + 10))} is not allowed in a DOCTYPE: it holds <!ELEMENT>, <!ATTLIST> and <!NOTATION> declarations, comments and processing instructions`,
        );
      }
      if (c.nameAt(c.pos) === undefined) c.fail(c.pos, `${keyword} must be followed by a name`);
      // To the ">", over quoted literals (an ATTLIST default may hold ">").
      for (;;) {
        const ch = text[c.pos];
        if (ch === undefined) c.endsInside(`the ${keyword}> declaration`, at);
        if (ch === '>') break;
        if (ch === '<') c.fail(c.pos, `"<" is not allowed inside the ${keyword}> declaration opened at ${c.at(at)}`);
        if (ch === '"' || ch === "'") {
          const close = text.indexOf(ch, c.pos + 1);
          if (close === -1) c.endsInside('a quoted value', c.pos);
          c.pos = close;
        }
        c.pos++;
      }
      c.pos++;
    }
  }
}

/** `<!` that starts no comment, CDATA section or DOCTYPE: XML has nothing else (`<![x …]]>`, `<!x/>`). */
export function unknownDeclaration(c: Cursor): never {
  const at = c.pos;
  const rest = c.text.slice(at, at + 9);
  if (rest.length < 9 && ['<!--', '<![CDATA[', '<!DOCTYPE'].some((k) => k.startsWith(rest))) {
    c.endsInside(quote(rest), at);
  }
  let end = at + 2;
  while (end < c.text.length && end < at + 12 && !isXmlSpace(c.text.charCodeAt(end)) && c.text[end] !== '>') end++;
  return c.fail(
    at,
    `${quote(c.text.slice(at, end))} is not XML: "<!" starts only a comment (<!--), a CDATA section (<![CDATA[) or the DOCTYPE (<!DOCTYPE)`,
  );
}
