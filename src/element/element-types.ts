// The element's types: the entries of its attribute table, what they work on, and its events.
import type { GrimaceFaceAttributeName, GrimaceFaceAttributeProperties } from './attribute-properties.js';
import type { EmotionsController } from './emotions-controller.js';
import type { FaceSource } from './face-source.js';
import type { Grimace } from './grimace.js';
import type { GrimaceEventMap } from './grimace-types.js';
import type { Skin } from './skin.js';

/** One element's parts, as its attribute table sees them. */
export interface AttributeHost {
  /** The element: the attributes an entry reads besides its own, and the shadow root. */
  readonly el: HTMLElement;
  readonly source: FaceSource;
  readonly emotions: EmotionsController;
  /** The `fade` attribute's last good value, in seconds. */
  fade: number;
  /** The `skin` attribute's last good value. */
  skin: Skin | null;
  /** Watches the element's style for a canvas face, which reads its colours from CSS. */
  theme?: MutationObserver | null;
  /** Reports a bad value of an attribute (once per value). */
  readonly report: (name: GrimaceFaceAttributeName, e: unknown) => void;
}

/** An attribute of the element: its property, how that reflects it, and how it applies to the face. */
export interface Attribute {
  /** The property mirroring it (default: the attribute's name). */
  readonly property?: keyof GrimaceFaceAttributeProperties;
  /**
   * How the property writes it: its text; removed for null or '' (optional); present or not (boolean); an emotion set
   * formatted (set).
   */
  readonly reflect: 'text' | 'optional' | 'boolean' | 'set';
  /** What the property reads (default: the attribute's text, '' when absent; for a boolean, whether it is present). */
  readonly get?: (h: AttributeHost, grimace: Grimace | undefined) => unknown;
  /**
   * Applies the value to the element's Grimace, with the fade in use: a bad value throws, and is reported as the
   * attribute's.
   */
  readonly apply: (h: AttributeHost, value: string | null, fade: number, grimace: Grimace) => void;
  /** The same value set again applies again (the API may have moved the face since). */
  readonly again?: boolean;
}

/** The element's events: the platform's, with Grimace's (`error` among them: a CustomEvent, the Error in `detail`). */
export type GrimaceFaceElementEventMap = Omit<HTMLElementEventMap, keyof GrimaceEventMap> & GrimaceEventMap;
