// The one role that draws a face on a page: Grimace, the element and the crowds talk to a
// FaceView, and each medium (live SVG, canvas) implements it once.
import type { Frame } from '../core/types.js';
import type { Bounds } from './scene.js';

export interface FaceView {
  /** The element that shows the face in the page: an <svg> or a <canvas>. */
  readonly element: SVGSVGElement | HTMLCanvasElement;
  /** The face's bounds, in face units. */
  readonly bounds: Bounds;
  /**
   * Draws the frame. `fading`: a fade is running, so a frame is unlikely to repeat (a view may skip its frame cache).
   */
  update(frame: Frame, fading?: boolean): void;
  /** Shows or hides the debug drawing, where the medium has one. */
  setDebug(on: boolean): void;
  /**
   * The element is in the page (again), as a custom element's connectedCallback says: a view that
   * stopped watching it while it was out watches again, so a face that does not change is still drawn for its size.
   */
  connected(): void;
  /** Reads the page's --grimace-* colours again and redraws if they changed. */
  refreshTheme(): void;
  /** Removes what the view drew and its listeners. */
  destroy(): void;
}
