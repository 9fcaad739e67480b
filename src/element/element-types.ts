// The element's types: the entries of its attribute table, and its events.
import type { GrimaceFaceAttributeProperties } from './attribute-properties.js';
import type { GrimaceEventMap } from './grimace-types.js';

/** An attribute of the element `E`: its property, how that reflects it, and how it applies to the face. */
export interface Attribute<E> {
  /** The property mirroring it (default: the attribute's name). */
  readonly property?: keyof GrimaceFaceAttributeProperties;
  /**
   * How the property writes it: its text; removed for null or '' (optional); present or not (boolean); an emotion set
   * formatted (set).
   */
  readonly reflect: 'text' | 'optional' | 'boolean' | 'set';
  /** What the property reads (default: the attribute's text, '' when absent). */
  readonly get?: (el: E) => unknown;
  /** Applies the value to the face, with the fade in use: a bad value throws, and is reported as the attribute's. */
  readonly apply: (el: E, value: string | null, fade: number) => void;
  /** The same value set again applies again (the API may have moved the face since). */
  readonly again?: boolean;
}

/** The element's events: the platform's, with Grimace's (`error` among them: a CustomEvent, the Error in `detail`). */
export type GrimaceFaceElementEventMap = Omit<HTMLElementEventMap, keyof GrimaceEventMap> & GrimaceEventMap;
