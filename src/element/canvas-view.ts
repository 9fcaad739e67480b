// A face drawn on a <canvas> (renderer: 'canvas'), for Grimace: the canvas renderer fitted to
// the canvas's CSS box at the display's pixel ratio, redrawn when that box or ratio changes,
// its colours read from the page's CSS (--grimace-*) when refreshTheme() is called. Loaded on
// first use, so pages that only use SVG faces never download the canvas renderer.
import type { Face, Frame } from '../core/types.js';
import { createCanvasRenderer } from '../render/canvas.js';
import type { Bounds } from '../render/scene.js';
import { cssTheme } from './css-theme.js';

export interface CanvasView {
  readonly element: HTMLCanvasElement;
  readonly bounds: Bounds;
  update(frame: Frame): void;
  /** Reads the page's --grimace-* colours again and redraws if they changed. */
  refreshTheme(): void;
  destroy(): void;
}

export function createCanvasView(doc: Document, face: Face, warn: (message: string) => void): CanvasView {
  const canvas = doc.createElement('canvas');
  let frame: Frame | null = null;
  let themeKey = '';
  const renderer = createCanvasRenderer(face, { onChange: () => draw(), onWarning: warn });
  const ratio = (): number => (doc.defaultView?.devicePixelRatio ?? 1) || 1;

  function draw(): void {
    if (!frame) return;
    const box = canvas.getBoundingClientRect();
    const pr = ratio();
    const w = Math.max(1, Math.round(box.width * pr)), h = Math.max(1, Math.round(box.height * pr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    const ctx = canvas.getContext('2d');
    if (!ctx || box.width === 0 || box.height === 0) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    renderer.draw(ctx, frame, { x: 0, y: 0, width: w / pr, height: h / pr }, pr);
  }

  function refreshTheme(): void {
    if (!canvas.isConnected) return;
    const theme = cssTheme(canvas, face);
    const key = JSON.stringify(theme);
    if (key === themeKey) return;
    themeKey = key;
    renderer.setTheme(theme);
    draw();
  }

  // A new size (the element resized, the page zoomed) or a new pixel ratio (moved to another display).
  const resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => { refreshTheme(); draw(); }) : null;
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
    update(next) {
      frame = next;
      if (!themeKey) refreshTheme();
      draw();
    },
    refreshTheme,
    destroy() {
      resize?.disconnect();
      ratioQuery?.removeEventListener('change', onRatio);
      renderer.destroy();
      frame = null;
    },
  };
}
