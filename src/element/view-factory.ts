// The one place Grimace makes its view (FaceView): the live SVG renderer, or the canvas view
// once its module has loaded (renderer: 'canvas').
import type { Face, Frame } from '../core/types.js';
import type { FaceView } from '../render/view.js';
import type { GrimaceOptions } from './grimace-types.js';
import { createSvgView, type SvgViewOptions } from './render-adapter.js';

export type CanvasViews = typeof import('./canvas-part.js');
let canvasViews: Promise<CanvasViews> | undefined;
let loaded: CanvasViews | undefined;

/** The canvas view's module, loaded on first use. */
export function loadCanvasViews(): Promise<CanvasViews> {
  return (canvasViews ??= import('./canvas-part.js').then((m) => (loaded = m)));
}

/** The canvas view's module once it has loaded. */
export function canvasViewsLoaded(): CanvasViews | undefined {
  return loaded;
}

/**
 * A view of `face` showing `frame`, not yet in the page, with the Grimace's `svgAttributes`: on a canvas when the
 * canvas view's module is given, else a live SVG. Throws (and lets go of the view) for a face that cannot be drawn.
 */
export function drawnView(
  doc: Document,
  { face, frame }: { readonly face: Face; readonly frame: Frame },
  canvas: CanvasViews | null,
  svg: SvgViewOptions,
  given: GrimaceOptions,
): FaceView {
  const view = canvas
    ? canvas.createCanvasView(doc, face, (m) => console.warn(`grimace-face: ${m}`))
    : createSvgView(doc, face, svg);
  const el = view.element;
  for (const [k, v] of Object.entries(given.svgAttributes ?? {})) el.setAttribute(k, v);
  // Labelled elsewhere (the element's host): the picture is not a second, unnamed image.
  if (given.labelTarget !== undefined) el.setAttribute('aria-hidden', 'true');
  try {
    view.update(frame);
  } catch (e) {
    view.destroy();
    throw e;
  }
  return view;
}
