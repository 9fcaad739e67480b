// A <canvas> drawn at its CSS size: its pixels follow its box at the display's pixel ratio,
// for the canvas view of one face and for a crowd.
type Ctx = CanvasRenderingContext2D;

/** The display's device pixels per CSS pixel, where `element` is. */
export function displayRatio(element: Element): number {
  return (element.ownerDocument.defaultView?.devicePixelRatio ?? 1) || 1;
}

/**
 * Gives the canvas as many pixels as its CSS box has at `ratio`, clears them and resets the
 * transform. Returns the context and the box in CSS pixels, or null when there is nothing to draw on.
 */
export function clearToBox(
  canvas: HTMLCanvasElement,
  ratio: number,
): { ctx: Ctx; width: number; height: number } | null {
  const box = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.round(box.width * ratio)),
    h = Math.max(1, Math.round(box.height * ratio));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, width: w / ratio, height: h / ratio };
}
