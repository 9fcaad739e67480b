// The live label: role="img" and an aria-label describing the expression, on the picture or on
// the target given (the element's host). An aria-label the page wrote itself stays.
import type { EmotionSet } from '../core/types.js';
import { describeEmotions } from './emotions-attr.js';

/**
 * Labels `target` with `set` unless its aria-label is the page's own (not `written`, the one written last); returns the
 * one written last now.
 */
export function writeLabel(target: Element | null, written: string | null, set: EmotionSet): string | null {
  if (!target) return written;
  if (!target.hasAttribute('role')) target.setAttribute('role', 'img');
  const current = target.getAttribute('aria-label');
  if (current !== null && current !== written) return written;
  const label = describeEmotions(set);
  target.setAttribute('aria-label', label);
  return label;
}
