// A face drawn on a <canvas> (renderer: 'canvas'), for Grimace: the canvas renderer fitted to
// the canvas's CSS box at the display's pixel ratio, redrawn when that box or ratio changes,
// its colours read from the page's CSS (--grimace-*) when refreshTheme() is called. Loaded on
// first use, so pages that only use SVG faces never download the canvas renderer.
import type { Face, Frame } from '../core/types.js';
import { createCanvasRenderer } from '../render/canvas.js';
import type { FaceView } from '../render/view.js';
import { clearToBox, displayRatio } from './canvas-box.js';
import { cssTheme } from './css-theme.js';

export interface CanvasView extends FaceView {
  readonly element: HTMLCanvasElement;
}

/** The face on a new <canvas> of its own (not yet in the page). */
export function createCanvasView(doc: Document, face: Face, warn: (message: string) => void): CanvasView {
  const canvas = doc.createElement('canvas');
  let frame: Frame | null = null;
  let themed = false;
  const renderer = createCanvasRenderer(face, { onChange: () => draw(), onWarning: warn });
  const ratio = (): number => displayRatio(canvas);

  /** `fading`: a frame of a fade, a new picture each time, so the frame cache is not asked. */
  function draw(fading = false): void {
    if (!frame) return;
    const pr = ratio();
    const box = canvas.getBoundingClientRect();
    const target = clearToBox(canvas, pr);
    if (!target || box.width === 0 || box.height === 0) return;
    renderer.draw(target.ctx, frame, { x: 0, y: 0, width: target.width, height: target.height }, pr, fading);
  }

  function refreshTheme(): void {
    if (!canvas.isConnected) return;
    themed = true;
    if (renderer.setTheme(cssTheme(canvas, face))) draw();
  }

  // A new size (the element resized, the page zoomed) or a new pixel ratio (moved to another display).
  const resize =
    typeof ResizeObserver === 'function'
      ? new ResizeObserver(() => {
          refreshTheme();
          draw();
        })
      : null;
  resize?.observe(canvas);
  let ratioQuery: MediaQueryList | null = null;
  const onRatio = (): void => {
    watchRatio();
    draw();
  };
  function watchRatio(): void {
    ratioQuery?.removeEventListener('change', onRatio);
    ratioQuery = doc.defaultView?.matchMedia?.(`(resolution: ${ratio()}dppx)`) ?? null;
    ratioQuery?.addEventListener('change', onRatio);
  }
  watchRatio();

  return {
    element: canvas,
    get bounds() {
      return renderer.bounds;
    },
    update(next, fading) {
      frame = next;
      if (!themed) refreshTheme();
      draw(fading);
    },
    // Its size watch stays on while the canvas is out of the page: nothing to start again.
    connected() {},
    refreshTheme,
    // The debug drawing is the SVG view's only.
    setDebug() {},
    destroy() {
      resize?.disconnect();
      ratioQuery?.removeEventListener('change', onRatio);
      renderer.destroy();
      frame = null;
    },
  };
}
