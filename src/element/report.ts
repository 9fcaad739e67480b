// The element's report of a bad attribute value.
import { clip } from '../facedata/emotion-syntax.js';
import { asError } from './errors.js';

/**
 * Reports a bad value of `host`'s attribute `name`: a console.warn and one `error` event, once
 * per value (`reported` holds the values said already), so applying it again (the `emotions`
 * attribute re-applied to a face that has loaded) does not report it again.
 */
export function reportAttribute<N extends string>(
  host: Element,
  reported: Map<N, string | null>,
  name: N,
  error: unknown,
): void {
  const value = host.getAttribute(name);
  if (reported.get(name) === value) return; // said already (an attribute's value is never undefined)
  reported.set(name, value);
  const given = asError(error);
  // Every report names its attribute, as the attribute parsers' messages do (the event's Error too).
  const detail = given.message.startsWith(`${name}:`)
    ? given
    : new TypeError(`${name}: ${JSON.stringify(clip(value ?? ''))} — ${given.message}`, { cause: given });
  console.warn(`<grimace-face>: ${detail.message}`);
  // Like an element's own error event in the platform, it does not bubble to window's error trackers.
  host.dispatchEvent(new CustomEvent('error', { detail }));
}
