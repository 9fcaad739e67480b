// The rules for the names a face gives things, in one place: the reader refuses what breaks
// them (with a location), the writer refuses to write it, and the face editor refuses it at the
// field, so that nothing the editor accepts fails to save or to open again.
import { isSideKey } from './emotion-syntax.js';

// XML Name characters as grimace-face allows them in ids (no colon: ids are not namespaced).
// Safe: anchored at both ends, one class under one quantifier: linear.
export const ID = /^[\p{L}_][\p{L}\p{N}_.-]*$/u;
/** Not an id or label: assigned as an object key it sets the prototype, so the entry would vanish. */
export const RESERVED = '__proto__';
/** A colour's theme name (`skin` in `skin:0xF1C27D`): it becomes the CSS custom property `--grimace-skin`. */
export const THEME_NAME = /^[a-z][a-z0-9-]*$/;

/** A style's kind (`hair`, `beard`): a lower-case name. */
export const STYLE_KIND = /^[a-z][a-z0-9_]*$/;

/**
 * Why `name` cannot name a channel (an emotion's label, an action's or expression's id), in a
 * person's words, or undefined when it can. `owner(name)`: what else of the face already has
 * that name (such as `the emotion "joy"`), or undefined.
 */
export function channelNameProblem(
  name: string,
  owner: (name: string) => string | undefined = () => undefined,
): string | undefined {
  if (name === '') return 'a name is needed';
  if (name === RESERVED) return `"${RESERVED}" is reserved`;
  if (isSideKey(name)) return 'a name may not end in .left or .right, which name the sides';
  const other = owner(name);
  return other === undefined
    ? undefined
    : `${other} already has this name (emotions, actions and expressions each need a name of their own)`;
}
