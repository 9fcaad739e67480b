// The element's members made from its attribute table: an accessor per attribute, the methods it
// forwards to its Grimace, the attributes it observes and the properties a page may set before
// the element is defined.
import type { EmotionSet } from '../core/types.js';
import { ATTRIBUTE_NAMES, ATTRIBUTES } from './attributes.js';
import type { Attribute, AttributeHost } from './element-types.js';
import { formatEmotions } from './emotions-attr.js';
import type { Grimace } from './grimace.js';

/** Grimace's methods the element has as they are: each calls the element's Grimace. */
export const FORWARDED = [
  'setExaggeration',
  'lookAt',
  'setLife',
  'speak',
  'stopSpeaking',
  'playVisemes',
  'lipSyncAudio',
  'getExaggeration',
  'getEmotion',
  'getGeometry',
  'refreshTheme',
  'draw',
  'restart',
  'capture',
  'getScale',
  'setMaxBounds',
  'getMaxBounds',
  'setPosition',
  'getPosition',
] as const satisfies readonly (keyof Grimace)[];

/** The properties a page may have set before the upgrade: the Face, then the attributes' (emotions last). */
const UPGRADED: readonly string[] = [
  'face',
  ...Object.entries(ATTRIBUTES as Record<string, Attribute>).map(([name, a]) => a.property ?? name),
];

/**
 * Defines the members on `cls`, an element class: `host` gives an element's parts, `grimace` its Grimace (made if
 * need be).
 */
export function defineMembers<E extends HTMLElement>(
  cls: { prototype: E; observedAttributes?: readonly string[] },
  host: (el: E) => AttributeHost,
  made: (el: E) => Grimace | undefined,
  grimace: (el: E) => Grimace,
): void {
  // aria-label too: when the author's label is removed, the live one comes back at once.
  cls.observedAttributes = [...ATTRIBUTE_NAMES, 'aria-label'];
  // Members as a class's are: configurable, not enumerable.
  const define = (name: string, member: PropertyDescriptor): void =>
    void Object.defineProperty(cls.prototype, name, { configurable: true, ...member });
  for (const [name, a] of Object.entries(ATTRIBUTES as Record<string, Attribute>)) {
    define(a.property ?? name, {
      get(this: E) {
        if (a.get) return a.get(host(this), made(this));
        return a.reflect === 'boolean' ? this.hasAttribute(name) : (this.getAttribute(name) ?? '');
      },
      set(this: E, v: unknown) {
        if (a.reflect === 'boolean') this.toggleAttribute(name, !!v);
        else if (a.reflect === 'optional' && (v === null || v === '')) this.removeAttribute(name);
        else
          this.setAttribute(
            name,
            a.reflect === 'set' && typeof v === 'object' && v !== null ? formatEmotions(v as EmotionSet) : String(v),
          );
      },
    });
  }
  for (const m of FORWARDED) {
    define(m, {
      writable: true,
      value(this: E, ...args: unknown[]) {
        return (grimace(this)[m] as (...args: unknown[]) => unknown)(...args);
      },
    });
  }
}

/**
 * Hands the properties a page set on `el` before <grimace-face> was defined to their setters: they are own properties
 * of the element then, which would hide the setters for good.
 */
export function upgradeProperties(el: Record<string, unknown>): void {
  for (const name of UPGRADED) {
    if (Object.hasOwn(el, name)) {
      const value = el[name];
      delete el[name];
      el[name] = value;
    }
  }
}
