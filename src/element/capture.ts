// Capture: the face as it is now as a standalone SVG file or a PNG. Loaded on the first
// Grimace.capture() call (a dynamic import), so pages that never capture do not download it.
import type { Face, Frame } from '../core/types.js';
import { renderSVGFrame } from '../render/svg-string.js';
import { themeColors } from '../render/color.js';
import { isImageDataUrl } from '../render/url.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

export interface CaptureRequest {
  readonly face: Face;
  readonly frame: Frame;
  /** The live <svg>: its computed style gives the theme colours the page's CSS sets. */
  readonly svg: SVGSVGElement;
  readonly debug: boolean;
  readonly width: number;
  readonly height: number;
  readonly format: 'svg' | 'png';
}

export async function captureFile(r: CaptureRequest): Promise<Blob> {
  const text = await standaloneSVG(r);
  return r.format === 'svg' ? new Blob([text], { type: 'image/svg+xml' }) : rasterise(text, r.width, r.height);
}

/** Theme slot names a face uses (colours like `skin:0xF1C27D`), cached per face. */
const themeCache = new WeakMap<Face, readonly string[]>();
function faceThemes(face: Face): readonly string[] {
  let names = themeCache.get(face);
  if (!names) themeCache.set(face, (names = [...themeColors(face.definition).keys()].sort()));
  return names;
}

/** The frame as a standalone SVG document: theme colours resolved, overlays inlined, sized. */
async function standaloneSVG({ face, frame, svg, debug, width, height }: CaptureRequest): Promise<string> {
  const theme: Record<string, string> = {};
  const style = getComputedStyle(svg);
  for (const name of faceThemes(face)) {
    const v = cssColor(style.getPropertyValue(`--grimace-${name}`).trim());
    if (v) theme[name] = v;
  }
  const text = renderSVGFrame(face, frame, { theme, debug, width, height });
  if (!/<image\b[^>]*\bhref="(?!data:)/.test(text)) return text;
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  await Promise.all(Array.from(doc.getElementsByTagNameNS(SVG_NS, 'image'), inlineImage));
  return new XMLSerializer().serializeToString(doc);
}

let colorProbe: CanvasRenderingContext2D | null | undefined;

/** A CSS colour as the browser normalises it (#rrggbb or rgba(…)), or '' when it is not one. */
function cssColor(value: string): string {
  if (!value) return '';
  colorProbe ??= document.createElement('canvas').getContext('2d');
  if (!colorProbe) return '';
  // An invalid value leaves fillStyle as it was: set it from two different colours and compare.
  colorProbe.fillStyle = '#000';
  colorProbe.fillStyle = value;
  const a = String(colorProbe.fillStyle);
  colorProbe.fillStyle = '#fff';
  colorProbe.fillStyle = value;
  return a === String(colorProbe.fillStyle) ? a : '';
}

const XLINK_NS = 'http://www.w3.org/1999/xlink';

/** Replaces an <image>'s URL with a data: URL, so the file stands alone (an <img>-drawn SVG loads nothing). */
async function inlineImage(img: Element): Promise<void> {
  const href = img.getAttribute('href') ?? img.getAttributeNS(XLINK_NS, 'href');
  if (!href || href.startsWith('data:')) return;
  const fallback = img.getAttribute('data-fallback');
  img.removeAttribute('data-fallback');
  const failures: string[] = [];
  for (const url of fallback ? [href, fallback] : [href]) {
    try {
      const response = await fetch(new URL(url, document.baseURI).href);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const data = await blobToDataURL(await response.blob());
      if (!isImageDataUrl(data)) throw new Error('not an image');
      img.setAttribute('href', data);
      img.removeAttributeNS(XLINK_NS, 'href');
      return;
    } catch (e) {
      failures.push(`${url}: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  // It would not show in the file either: better absent than a broken link, and said so.
  console.warn(`grimace-face capture: overlay image left out (${failures.join('; ')})`);
  img.remove();
}

function blobToDataURL(blob: Blob): Promise<string> {
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(String(reader.result));
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(blob);
  });
}

async function rasterise(svgText: string, width: number, height: number): Promise<Blob> {
  const url = URL.createObjectURL(new Blob([svgText], { type: 'image/svg+xml' }));
  try {
    const img = new Image(width, height);
    img.src = url;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('capture: no 2D canvas context');
    ctx.drawImage(img, 0, 0, width, height);
    return await new Promise<Blob>((resolve, reject) =>
      canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('capture: the PNG could not be encoded'))), 'image/png'));
  } finally {
    URL.revokeObjectURL(url);
  }
}
