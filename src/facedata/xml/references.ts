// Attribute values as XML reads them: the five predefined entities and character references,
// and nothing else (no entity is ever expanded).

import { clip } from '../errors.js';
import { isDigit, isHexDigit, nameEnd } from './chars.js';

const PREDEFINED: Readonly<Record<string, string>> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/**
 * An attribute value as XML reads it: the five predefined entities and character references
 * decoded, and a literal tab, line feed or carriage return (CR LF counts as one) read as a
 * space. Anything else after "&" is an error; nothing is expanded. One pass over the value.
 */
export function decodeReferences(raw: string): string | { error: string } {
  let out = '';
  let last = 0;
  for (let i = 0; i < raw.length; i++) {
    const c = raw.charCodeAt(i);
    if (c === 0x3c) return { error: `"<" is not allowed in an attribute value (write &lt;)` };
    if (c === 0x9 || c === 0xa || c === 0xd) {
      out += raw.slice(last, i) + ' ';
      if (c === 0xd && raw.charCodeAt(i + 1) === 0xa) i++;
      last = i + 1;
      continue;
    }
    if (c !== 0x26 /* & */) continue;
    let end: number;
    let decoded: string | undefined;
    if (raw.charCodeAt(i + 1) === 0x23 /* # */) {
      const hex = raw.charCodeAt(i + 2) === 0x78; /* x */
      const digits = i + (hex ? 3 : 2);
      end = digits;
      while (end < raw.length && (hex ? isHexDigit(raw.charCodeAt(end)) : isDigit(raw.charCodeAt(end)))) end++;
      if (end === digits || raw.charCodeAt(end) !== 0x3b /* ; */)
        return { error: 'has an "&" that starts no reference (write &amp;)' };
      const name = raw.slice(i + 1, end);
      const code = parseInt(raw.slice(digits, end), hex ? 16 : 10); // Infinity for thousands of digits
      if (!isXmlCodePoint(code)) return { error: `&${clip(name)}; is not a character XML allows` };
      decoded = String.fromCodePoint(code);
    } else {
      end = nameEnd(raw, i + 1);
      if (end === i + 1 || raw.charCodeAt(end) !== 0x3b)
        return { error: 'has an "&" that starts no reference (write &amp;)' };
      const name = raw.slice(i + 1, end);
      decoded = Object.hasOwn(PREDEFINED, name) ? PREDEFINED[name] : undefined;
      if (decoded === undefined) {
        return {
          error: `uses the entity &${clip(name)};, which grimace-face does not expand (only &amp; &lt; &gt; &quot; &apos; and character references)`,
        };
      }
    }
    out += raw.slice(last, i) + decoded;
    last = end + 1;
    i = end;
  }
  return last === 0 ? raw : out + raw.slice(last);
}

function isXmlCodePoint(c: number): boolean {
  return (
    c === 0x9 ||
    c === 0xa ||
    c === 0xd ||
    (c >= 0x20 && c <= 0xd7ff) ||
    (c >= 0xe000 && c <= 0xfffd) ||
    (c >= 0x10000 && c <= 0x10ffff)
  );
}
