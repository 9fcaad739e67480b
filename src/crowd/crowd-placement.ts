// Where a worker crowd's bands go (createWorkerCrowd): its faces cut into bands top to bottom,
// each band's canvas the bounds of its faces on whole device pixels, and each face's box within
// its band. Numbers in, numbers out: no DOM.
import type { CanvasBox } from '../render/canvas.js';

/** One band's place: its faces (top to bottom), its canvas's corner and size in device pixels. */
export interface BandPlace<M> {
  readonly own: readonly M[];
  readonly px0: number;
  readonly py0: number;
  readonly width: number;
  readonly height: number;
}

/**
 * Where `n` bands go at pixel ratio `r`: the faces sorted by position, cut by bandCuts, each band the bounds of its
 * boxes on whole device pixels (so its pixels are the page's).
 */
export function bandPlacement<M extends { readonly box: CanvasBox }>(
  faces: readonly M[],
  n: number,
  r: number,
): BandPlace<M>[] {
  const sorted = [...faces].sort((a, b) => a.box.y - b.box.y || a.box.x - b.box.x);
  const cuts = bandCuts(
    sorted.map((m) => m.box.y),
    n,
  );
  return Array.from({ length: n }, (_, k) => {
    const own = sorted.slice(cuts[k], cuts[k + 1]);
    let x0 = Infinity,
      y0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity;
    for (const m of own) {
      x0 = Math.min(x0, m.box.x);
      y0 = Math.min(y0, m.box.y);
      x1 = Math.max(x1, m.box.x + m.box.width);
      y1 = Math.max(y1, m.box.y + m.box.height);
    }
    if (own.length === 0) x0 = y0 = x1 = y1 = 0;
    const px0 = Math.floor(x0 * r),
      py0 = Math.floor(y0 * r);
    return { own, px0, py0, width: Math.max(1, Math.ceil(x1 * r) - px0), height: Math.max(1, Math.ceil(y1 * r) - py0) };
  });
}

/**
 * Where `ys` (sorted) is cut into `n` bands of about equal counts: at the nearest change of y
 * within half a band of the even cut, so that a grid's rows are not split between two canvases.
 */
export function bandCuts(ys: readonly number[], n: number): number[] {
  const cuts = [0];
  const per = ys.length / n;
  for (let k = 1; k < n; k++) {
    const even = Math.round(k * per);
    let cut = even;
    for (let d = 0; d <= per / 2; d++) {
      if (even - d > cuts[k - 1]! && ys[even - d] !== ys[even - d - 1]) {
        cut = even - d;
        break;
      }
      if (even + d < ys.length && even + d > cuts[k - 1]! && ys[even + d] !== ys[even + d - 1]) {
        cut = even + d;
        break;
      }
    }
    cuts.push(Math.max(cuts[k - 1]!, Math.min(ys.length, cut)));
  }
  cuts.push(ys.length);
  return cuts;
}

/** A band's canvas in the crowd's CSS pixels, from its place at ratio `r`. */
export function bandRect(place: BandPlace<unknown>, r: number): CanvasBox {
  return { x: place.px0 / r, y: place.py0 / r, width: place.width / r, height: place.height / r };
}

/** A face's box in its band's CSS pixels (from the band's corner), from its box in the crowd's. */
export function boxInBand(box: CanvasBox, place: BandPlace<unknown>, r: number): CanvasBox {
  return { x: box.x - place.px0 / r, y: box.y - place.py0 / r, width: box.width, height: box.height };
}

/** Each worker's frame cache budget: bitmaps cannot be shared between workers, so the crowd's bytes are split. */
export const workerCacheBytes = (maxBytes: number | false, workers: number): number | false =>
  maxBytes === false ? false : Math.floor(maxBytes / workers);
