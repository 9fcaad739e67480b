// Capture: the face as it is now as a standalone SVG file or a PNG. Loaded on the first
// Grimace.capture() call (a dynamic import), so pages that never capture do not download it.
import type { Face, Frame } from '../core/types.js';
import { renderFrameDocument } from '../render/svg-string.js';
import { isImageDataUrl } from '../render/url.js';
import { faceBoundsOf } from '../render/scene.js';
import { cssTheme } from './css-theme.js';
import { untilAborted } from './until-aborted.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

export interface CaptureRequest {
  readonly face: Face;
  readonly frame: Frame;
  /** The element the face is drawn in: its computed style gives the theme colours the page's CSS sets. */
  readonly svg: Element;
  readonly debug: boolean;
  /** capture()'s arguments as given, checked here. */
  readonly format: unknown;
  readonly options: unknown;
  /** The face's box as it is shown, in CSS pixels: the size when the options give none. */
  readonly shown: { readonly width: number; readonly height: number };
  /**
   * Aborting it (Grimace's timeout, destroy, the element leaving the page) cancels the fetches and rejects with its
   * reason.
   */
  readonly signal: AbortSignal;
  /**
   * What the capture is waiting for now ("the overlay image <url>"), kept up to date here, for the timeout's message.
   */
  readonly waiting: Set<string>;
}

/** The largest side of a capture, in CSS pixels and in PNG pixels (canvases fail past about this). */
const MAX_CAPTURE_SIZE = 8192;

interface Sized {
  readonly width: number;
  readonly height: number;
  readonly pixelRatio: number;
}

export async function captureFile(r: CaptureRequest): Promise<Blob> {
  const { format } = r;
  if (format !== 'svg' && format !== 'png')
    throw new TypeError(`capture: the format must be "svg" or "png"; got ${JSON.stringify(String(format))}`);
  const size = captureSize(r.options, r.shown);
  const text = await standaloneSVG(r, size);
  r.signal.throwIfAborted();
  return format === 'svg' ? new Blob([text], { type: 'image/svg+xml' }) : rasterise(text, size, r);
}

/** The capture's size: the options, checked, over the face's box as shown. */
function captureSize(options: unknown, shown: CaptureRequest['shown']): Sized {
  if (typeof options !== 'object' || options === null)
    throw new TypeError('capture(format, options): options must be an object');
  const given = options as { width?: unknown; height?: unknown; pixelRatio?: unknown };
  const size = (name: 'width' | 'height'): number | undefined => {
    const v = given[name];
    if (v === undefined) return undefined;
    if (typeof v !== 'number' || !(v >= 1 && v <= MAX_CAPTURE_SIZE))
      throw new TypeError(
        `capture: ${name} must be a number of CSS pixels from 1 to ${MAX_CAPTURE_SIZE}; got ${String(v)}`,
      );
    return v;
  };
  const pixelRatio = given.pixelRatio ?? 1;
  if (typeof pixelRatio !== 'number' || !(pixelRatio > 0 && pixelRatio <= 8))
    throw new TypeError(`capture: pixelRatio must be a number above 0 and at most 8; got ${String(pixelRatio)}`);
  let width = size('width');
  let height = size('height');
  if (width === undefined && height === undefined) [width, height] = [shown.width, shown.height];
  else if (height === undefined) height = (width! * shown.height) / shown.width;
  else if (width === undefined) width = (height * shown.width) / shown.height;
  width = Math.max(1, Math.round(width!));
  height = Math.max(1, Math.round(height!));
  if (Math.round(width * pixelRatio) > MAX_CAPTURE_SIZE || Math.round(height * pixelRatio) > MAX_CAPTURE_SIZE) {
    throw new TypeError(
      `capture: ${width} × ${height} at pixelRatio ${pixelRatio} is more than ${MAX_CAPTURE_SIZE} pixels on a side`,
    );
  }
  return { width, height, pixelRatio };
}

/** Runs `work` with `what` in the request's `waiting` set. */
async function waitingFor<T>({ waiting }: CaptureRequest, what: string, work: () => Promise<T>): Promise<T> {
  waiting.add(what);
  try {
    return await work();
  } finally {
    waiting.delete(what);
  }
}

/** The frame as a standalone SVG document: theme colours resolved, overlays inlined, sized. */
async function standaloneSVG(r: CaptureRequest, { width, height, pixelRatio }: Sized): Promise<string> {
  const { face, frame, svg, debug } = r;
  const theme = cssTheme(svg, face);
  // Drawn for its size, as the page draws a face that small (plan-size.ts).
  const b = faceBoundsOf(face),
    pixelWidth = Math.min(width / b.width, height / b.height) * b.width * pixelRatio;
  const text = renderFrameDocument(face, frame, { theme, debug, width, height, pixelWidth });
  // Our own serialised SVG, not input: [^>]* stops at each tag's end.
  if (!/<image\b[^>]*\bhref="(?!data:)/.test(text)) return text;
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  await Promise.all(Array.from(doc.getElementsByTagNameNS(SVG_NS, 'image'), (img) => inlineImage(img, r)));
  return new XMLSerializer().serializeToString(doc);
}

const XLINK_NS = 'http://www.w3.org/1999/xlink';

/**
 * Replaces an <image>'s URL with a data: URL, so the file stands alone (an <img>-drawn SVG loads
 * nothing). An image that fails (HTTP error, not an image) is left out, said on the console; an
 * abort of the request's signal (the timeout among them) rejects the capture instead.
 */
async function inlineImage(img: Element, r: CaptureRequest): Promise<void> {
  const { signal } = r;
  const href = img.getAttribute('href') ?? img.getAttributeNS(XLINK_NS, 'href');
  if (!href || href.startsWith('data:')) return;
  const fallback = img.getAttribute('data-fallback');
  img.removeAttribute('data-fallback');
  const failures: string[] = [];
  for (const url of fallback ? [href, fallback] : [href]) {
    const absolute = new URL(url, document.baseURI).href;
    try {
      const data = await waitingFor(r, `the overlay image ${absolute}`, async () => {
        // The signal cancels the request and the reading of its body.
        const response = await untilAborted(fetch(absolute, { signal }), signal);
        if (!response.ok) throw new Error(`HTTP ${response.status}`);
        return blobToDataURL(await untilAborted(response.blob(), signal), signal);
      });
      if (!isImageDataUrl(data)) throw new Error('not an image');
      img.setAttribute('href', data);
      img.removeAttributeNS(XLINK_NS, 'href');
      return;
    } catch (e) {
      if (signal.aborted) throw signal.reason;
      failures.push(`${url}: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  // It would not show in the file either: better absent than a broken link, and said so.
  console.warn(`grimace-face capture: overlay image left out (${failures.join('; ')})`);
  img.remove();
}

function blobToDataURL(blob: Blob, signal: AbortSignal): Promise<string> {
  const reader = new FileReader();
  const read = new Promise<string>((resolve, reject) => {
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(blob);
  });
  const stop = (): void => reader.abort();
  signal.addEventListener('abort', stop, { once: true });
  return untilAborted(read, signal).finally(() => signal.removeEventListener('abort', stop));
}

async function rasterise(svgText: string, size: Sized, r: CaptureRequest): Promise<Blob> {
  const { signal } = r;
  const width = Math.round(size.width * size.pixelRatio);
  const height = Math.round(size.height * size.pixelRatio);
  const url = URL.createObjectURL(new Blob([svgText], { type: 'image/svg+xml' }));
  const img = new Image(width, height);
  try {
    img.src = url;
    await waitingFor(r, 'the image to decode', () => untilAborted(img.decode(), signal));
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('capture: no 2D canvas context');
    ctx.drawImage(img, 0, 0, width, height);
    const encoded = new Promise<Blob>((resolve, reject) =>
      canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('capture: the PNG could not be encoded'))), 'image/png'),
    );
    return await waitingFor(r, 'the PNG to be encoded', () => untilAborted(encoded, signal));
  } finally {
    if (signal.aborted) img.removeAttribute('src'); // stop decoding what nobody waits for
    URL.revokeObjectURL(url);
  }
}
