// Where a face's picture sits in its container: a plain value, and pure functions from it to
// the picture's CSS and to the scale the face is drawn at. No DOM (unit-tested in Node).
import type { Bounds } from '../render/scene.js';
import { oneOf } from './errors.js';

/**
 * How a face is placed in its container: `showAll` fits it and follows the container's size; `noScale` draws it at a
 * fixed scale (`setScale`).
 */
export type ScaleMode = 'noScale' | 'showAll';

export interface Placement {
  /** 'showAll': the face fits into the container and follows its size; 'noScale': drawn at `scale`. */
  readonly mode: ScaleMode;
  /** CSS px per face unit, in 'noScale' mode. */
  readonly scale: number;
  /** In 'showAll' mode the face fits into at most this box, in CSS px (Infinity: no limit). */
  readonly maxWidth: number;
  readonly maxHeight: number;
  /** How far the face is moved from where its mode puts it, in CSS px. */
  readonly x: number;
  readonly y: number;
}

/** A face placed by its mode alone: at scale 1, no largest box, not moved. */
export function placed(mode: ScaleMode): Placement {
  return { mode, scale: 1, maxWidth: Infinity, maxHeight: Infinity, x: 0, y: 0 };
}

type Size = Pick<Bounds, 'width' | 'height'>;
export type PlacementStyle = Pick<
  CSSStyleDeclaration,
  'display' | 'position' | 'left' | 'top' | 'width' | 'height' | 'maxWidth' | 'maxHeight'
>;

const px = (v: number): string => `${v}px`;
const limit = (v: number): string => (Number.isFinite(v) ? px(v) : '');

/** The CSS of the picture (an <svg> or <canvas>) for a face of these bounds (in face units). */
export function placementStyle(p: Placement, bounds: Size): PlacementStyle {
  // 'showAll': CSS does the fitting, so the face follows the container's size with no script.
  const fit = p.mode === 'showAll';
  return {
    display: 'block',
    position: 'relative',
    left: px(p.x),
    top: px(p.y),
    width: fit ? '100%' : px(bounds.width * p.scale),
    height: fit ? '100%' : px(bounds.height * p.scale),
    maxWidth: fit ? limit(p.maxWidth) : '',
    maxHeight: fit ? limit(p.maxHeight) : '',
  };
}

/**
 * The scale the face is drawn at (CSS px per face unit): `scale` in 'noScale' mode, else how
 * `bounds` fit into the picture's box as `measure` gives it (1 when there is none yet).
 */
export function shownScale(p: Placement, bounds: Size, measure: () => Size): number {
  if (p.mode === 'noScale') return p.scale;
  const { width: w, height: h } = measure();
  const { width, height } = bounds;
  if (!w || !h || !width || !height) return w && width ? w / width : h && height ? h / height : 1;
  return Math.min(w / width, h / height);
}

/** The `scale-mode` attribute's value: either mode, in any case, with or without a hyphen; absent: 'showAll'. */
export function parseScaleMode(value: string | null): ScaleMode {
  const v = value?.trim().toLowerCase().replace(/-/g, '');
  return v === undefined || v === 'showall'
    ? 'showAll'
    : v === 'noscale'
      ? 'noScale'
      : checkScaleMode(value, 'scale-mode');
}

/** A scale mode given to the API (`who`: the method or option), checked. */
export const checkScaleMode = (v: unknown, who: string): ScaleMode => oneOf(who, 'scale mode', v, 'showAll', 'noScale');

/** `bounds` (in face units) at `scale`, in CSS px. */
export function scaledBounds(b: Bounds, scale: number): Bounds {
  return { x: b.x * scale, y: b.y * scale, width: b.width * scale, height: b.height * scale };
}
