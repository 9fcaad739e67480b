// XML's character classes, as the scanner needs them: names, public ids, the XML declaration's
// values, and the characters XML allows. Loops over char codes; one character class (linear).

import { quote } from '../errors.js';
import { isXmlSpace } from '../values.js';

/** Where the XML Name starting at `i` ends (`i` when no name starts there). */
export function nameEnd(text: string, i: number): number {
  let end = i;
  for (;;) {
    const c = text.charCodeAt(end);
    if (c >= 0xd800 && c <= 0xdb7f) {
      // U+10000 … U+EFFFF, as a surrogate pair.
      const low = text.charCodeAt(end + 1);
      if (low >= 0xdc00 && low <= 0xdfff) {
        end += 2;
        continue;
      }
      return end;
    }
    if (end === i ? isNameStart(c) : isNameChar(c)) end++;
    else return end;
  }
}

// XML 1.0 (fifth edition) NameStartChar and NameChar, in the Basic Multilingual Plane.
function isNameStart(c: number): boolean {
  if (c < 0x80) return (c >= 0x61 && c <= 0x7a) || (c >= 0x41 && c <= 0x5a) || c === 0x5f || c === 0x3a;
  return (
    (c >= 0xc0 && c <= 0xd6) ||
    (c >= 0xd8 && c <= 0xf6) ||
    (c >= 0xf8 && c <= 0x2ff) ||
    (c >= 0x370 && c <= 0x37d) ||
    (c >= 0x37f && c <= 0x1fff) ||
    c === 0x200c ||
    c === 0x200d ||
    (c >= 0x2070 && c <= 0x218f) ||
    (c >= 0x2c00 && c <= 0x2fef) ||
    (c >= 0x3001 && c <= 0xd7ff) ||
    (c >= 0xf900 && c <= 0xfdcf) ||
    (c >= 0xfdf0 && c <= 0xfffd)
  );
}

function isNameChar(c: number): boolean {
  if (c < 0x80) return isNameStart(c) || (c >= 0x30 && c <= 0x39) || c === 0x2d || c === 0x2e;
  return isNameStart(c) || c === 0xb7 || (c >= 0x300 && c <= 0x36f) || c === 0x203f || c === 0x2040;
}

/** PubidChar: space, CR, LF, ASCII letters and digits, and -'()+,./:=?;!*#@$_% */
export function isPubidChar(c: number): boolean {
  return (
    c === 0x20 ||
    c === 0xd ||
    c === 0xa ||
    (c >= 0x61 && c <= 0x7a) ||
    (c >= 0x41 && c <= 0x5a) ||
    (c >= 0x30 && c <= 0x39) ||
    "-'()+,./:=?;!*#@$_%".includes(String.fromCharCode(c))
  );
}

export function isVersion(value: string): boolean {
  if (!value.startsWith('1.') || value.length < 3) return false;
  for (let i = 2; i < value.length; i++) if (!isDigit(value.charCodeAt(i))) return false;
  return true;
}

/** EncName: [A-Za-z] ([A-Za-z0-9._] | '-')* */
export function isEncodingName(value: string): boolean {
  const letter = (c: number): boolean => (c >= 0x61 && c <= 0x7a) || (c >= 0x41 && c <= 0x5a);
  if (!letter(value.charCodeAt(0))) return false;
  for (let i = 1; i < value.length; i++) {
    const c = value.charCodeAt(i);
    if (!(letter(c) || isDigit(c) || c === 0x2e || c === 0x5f || c === 0x2d)) return false;
  }
  return true;
}

export function isDigit(c: number): boolean {
  return c >= 0x30 && c <= 0x39;
}

export function isHexDigit(c: number): boolean {
  return isDigit(c) || (c >= 0x61 && c <= 0x66) || (c >= 0x41 && c <= 0x46);
}

/**
 * A character XML 1.0 cannot carry: outside Char ::= #x9 | #xA | #xD | [#x20-#xD7FF] |
 * [#xE000-#xFFFD] | [#x10000-#x10FFFF]. With the u flag a lone surrogate is a code point of its
 * own, outside these ranges, so it is found too. Safe: one character class, no quantifier: linear.
 */
export const NOT_XML_CHAR = /[^\t\n\r\x20-\uD7FF\uE000-\uFFFD\u{10000}-\u{10FFFF}]/u;

export function firstNonXmlChar(text: string): number {
  return text.search(NOT_XML_CHAR);
}

/** The character at `i`, quoted, with its code point when it is not visible ASCII: `" " (U+00A0)`. */
export function charAt(text: string, i: number): string {
  const code = text.codePointAt(i) ?? 0;
  const ch = String.fromCodePoint(code);
  return code > 0x20 && code < 0x7f
    ? quote(ch)
    : `${quote(ch)} (U+${code.toString(16).toUpperCase().padStart(4, '0')})`;
}

/** Text without the XML white space at its end (for showing it). */
export function trimEnd(text: string): string {
  let end = text.length;
  while (end > 0 && isXmlSpace(text.charCodeAt(end - 1))) end--;
  return text.slice(0, end);
}
