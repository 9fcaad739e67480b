// Registering <grimace-face> (or a subclass under another name).
import { GrimaceFaceElement } from './element.js';

/** Registers the element (done on import where customElements exists). */
export function defineGrimaceFace(name = 'grimace-face'): void {
  // A valid custom element name: lowercase, starting with a letter, with a hyphen (one class each side: linear).
  if (typeof name !== 'string' || !/^[a-z][a-z0-9._]*-[a-z0-9._-]*$/.test(name)) {
    throw new TypeError(
      `defineGrimaceFace(name): name must be a custom element name, lowercase with a hyphen, like "my-face"; got ${typeof name === 'string' ? JSON.stringify(name) : typeof name}`,
    );
  }
  if (!('customElements' in globalThis) || customElements.get(name)) return;
  customElements.define(name, name === 'grimace-face' ? GrimaceFaceElement : class extends GrimaceFaceElement {});
}
