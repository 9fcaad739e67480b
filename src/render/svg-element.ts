// The SVG renderers' element tree: elements with static attributes, some of which carry a
// `dyn`, the per-frame part (`d`, `opacity`, `transform`) computed from a Frame. The string
// renderer serialises the tree; the live renderer creates the elements once and writes only
// changed dynamic values. The tree is built from the drawing plan (svg-scene.ts) and, for inline
// overlays, from checked overlay markup (overlay-inline.ts).
import { type Attr, mergeStyles } from './color.js';
import type { OverlaySource } from './url.js';

export type Dyn =
  /**
   * A stroked or brush segment (in a mirrored feature, with the mirror half while both share an opacity): `d` and
   * `opacity`; not drawn at opacity 0.
   */
  | { readonly kind: 'segment'; readonly segment: number; readonly brush: boolean; readonly mirrored: boolean }
  /** A mirrored segment's mirror half, drawn on its own only while its opacity differs from its half's. */
  | { readonly kind: 'mirror'; readonly segment: number; readonly brush: boolean }
  /** A filled feature's closed outline (the clip path): `d`. */
  | { readonly kind: 'outline'; readonly feature: number; readonly mirrored: boolean }
  /** A fill's offset: `transform`. */
  | { readonly kind: 'fill'; readonly fill: number }
  /** A muscle's current point (debug): `transform`. */
  | { readonly kind: 'tension'; readonly muscle: number }
  /** Dots at every feature node (debug): `d`. */
  | { readonly kind: 'nodes'; readonly radius: number };

export interface SceneElement {
  readonly tag: string;
  /** Static attributes; values are plain strings (escaped when serialised). */
  readonly attrs: readonly Attr[];
  readonly children: readonly SceneElement[];
  readonly dyn?: Dyn;
  /** Drawn only with the debug option (muscle groups with visible="true" are always drawn). */
  readonly debugOnly?: boolean;
  /** For overlay images: where to load from (the live renderer retries `fallback`). */
  readonly source?: OverlaySource;
  /** Hidden in most frames (a mirror half of its own): the live renderer creates it when first drawn. */
  readonly lazy?: boolean;
}

/** A scene element; its `style` attributes joined into one. */
export const el = (
  tag: string,
  attrs: Attr[],
  children: SceneElement[] = [],
  extra: Partial<SceneElement> = {},
): SceneElement => ({ tag, attrs: mergeStyles(attrs), children, ...extra });

/** What a Dyn gives for one frame. Fields not applicable to the Dyn's kind are null. */
export interface DynValues {
  /** False: the element is not drawn (a segment at opacity 0); d is then not computed. */
  visible: boolean;
  d: string | null;
  /** null also when the segment is fully opaque (no attribute is written then). */
  opacity: string | null;
  transform: string | null;
}

export function createDynValues(): DynValues {
  return { visible: true, d: null, opacity: null, transform: null };
}
