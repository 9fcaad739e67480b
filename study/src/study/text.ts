// The one rule for text that participants send (answers' comments, demographics): it is stored
// exactly as sent, or refused with a 400 that names the field. Refused: a NUL character
// (PostgreSQL cannot store it in text) and a lone UTF-16 surrogate (not a character: it could
// only be stored changed, as U+FFFD, and then a resend of the same answer would differ).
// Everything else, markup and other control characters included, is stored as it is.

const LONE_SURROGATE = /[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/;

/** A message naming `field` when `text` breaks the rule, else undefined. */
export function textProblem(field: string, text: string): string | undefined {
  if (text.includes('\u0000'))
    return `${field} contains a NUL character, which cannot be stored; remove it and send again`;
  if (LONE_SURROGATE.test(text))
    return `${field} contains a broken character (a lone UTF-16 surrogate), which cannot be stored exactly; remove it and send again`;
  return undefined;
}
