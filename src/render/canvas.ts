// The canvas renderer: the drawing plan (plan.ts) the SVG renderers turn into markup, drawn
// straight onto a 2D canvas. The geometry is written by the same path code, through the
// PathSink boundary (a canvas context is one), so the pictures match the SVG's. Built for many
// faces at once:
// - layers: the features at the bottom of the drawing order that never move (the head, the
//   ears) and the overlays on top (the tinted hair) are drawn once into bitmaps and reused;
//   only the features between them are replayed each frame;
// - a frame cache shared by every face on the page (frame-cache.ts): a face whose tensions
//   match a frame drawn recently for the same face data, size and theme draws that bitmap.
//
// The debug drawing is the SVG renderers' only; a canvas face draws without it.
import type { Face, Frame } from '../core/types.js';
import { stillFeatures } from '../core/motion.js';
import { type FrameCache, sharedFrameCache } from './frame-cache.js';
import { type Paint, type Theme, compileTheme, resolveColor } from './color.js';
import { fillShapes } from './fill.js';
import { type FeaturePlan, type SegmentPlan, facePlan } from './plan.js';
import {
  type Bounds,
  HALF,
  MIRROR_APART,
  neutralFrame,
  segmentHalves,
  writeFeatureOutline,
  writeSegment,
} from './scene.js';
import { lineBoost } from './plan-size.js';

type Ctx = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;
type Bitmap = HTMLCanvasElement | OffscreenCanvas;

/** A Paint with its colours resolved for one theme. */
interface CanvasPaint {
  readonly fill: string | null;
  readonly fillAlpha: number;
  readonly evenOdd: boolean;
  readonly stroke: string | null;
  readonly strokeAlpha: number;
  readonly width: number;
  /** A hairline of one device pixel. */
  readonly hairline: boolean;
}

/** A feature of the plan, its colours resolved and its fill shapes as Path2D. */
interface CanvasFeature {
  readonly plan: FeaturePlan;
  readonly fills: readonly {
    readonly fill: number;
    readonly shapes: readonly { readonly path: Path2D; readonly paint: CanvasPaint }[];
  }[];
  readonly segments: readonly { readonly plan: SegmentPlan; readonly paint: CanvasPaint }[];
}

interface OverlayOp {
  readonly href: string;
  readonly fallback?: string;
  readonly width?: number;
  readonly height?: number;
  readonly x: number;
  readonly y: number;
  readonly scale: number;
  readonly alpha: number;
  readonly tint: string | null;
}

/** The plan with one theme's colours: what to draw, and in which layer. */
interface Program {
  readonly bounds: Bounds;
  readonly under: readonly CanvasFeature[];
  readonly moving: readonly CanvasFeature[];
  readonly over: readonly OverlayOp[];
}

/**
 * Where a face's pixels go: the whole device pixel of its box, the scale, the sub-pixel shift inside its bitmaps, their
 * size.
 */
interface Placement {
  readonly ox: number;
  readonly oy: number;
  readonly k: number;
  readonly fx: number;
  readonly fy: number;
  readonly w: number;
  readonly h: number;
}

/**
 * Where the SVG would put the face (centred in the box, proportions kept), as a whole device
 * pixel (ox, oy) for the bitmaps plus the fraction (in 1/16 px) the drawing inside them is
 * shifted by, so a face drawn again at the same place reuses its bitmaps.
 */
function placement(b: Bounds, box: CanvasBox, pixelRatio: number): Placement {
  const s = Math.min(box.width / b.width, box.height / b.height);
  const k = s * pixelRatio;
  const x = (box.x + (box.width - b.width * s) / 2) * pixelRatio;
  const y = (box.y + (box.height - b.height * s) / 2) * pixelRatio;
  const ox = Math.floor(x),
    oy = Math.floor(y);
  return {
    ox,
    oy,
    k,
    fx: Math.round((x - ox) * 16) / 16,
    fy: Math.round((y - oy) * 16) / 16,
    w: Math.max(1, Math.ceil(b.width * k) + 1),
    h: Math.max(1, Math.ceil(b.height * k) + 1),
  };
}

/** The still bottom layer and the overlays on top, drawn once for a placement. */
interface Layers {
  readonly key: string;
  readonly under: Bitmap | null;
  readonly over: Bitmap | null;
}

/** The layers of `program` at placement `p`, with the overlay images loaded so far. */
function drawLayers(
  face: Face,
  program: Program,
  loaded: readonly (OverlayImage | null | undefined)[],
  p: Placement,
  key: string,
): Layers {
  const { bounds: b } = program;
  const make = (draw: (ctx: Ctx) => void, empty: boolean): Bitmap | null => {
    if (empty) return null;
    const bmp = newBitmap(p.w, p.h);
    const ctx = context(bmp);
    ctx.setTransform(p.k, 0, 0, p.k, p.fx - p.k * b.x, p.fy - p.k * b.y);
    draw(ctx);
    return bmp;
  };
  // The still layers' nodes are the same in every frame: drawn from the neutral one.
  const neutral = neutralFrame(face);
  return {
    key,
    under: make((ctx) => drawFeatures(ctx, face, neutral, program.under, p.k), program.under.length === 0),
    over: make(
      (ctx) =>
        program.over.forEach((op, i) => {
          const img = loaded[i];
          if (img) drawOverlay(ctx, op, img, p.k);
        }),
      !program.over.some((_, i) => loaded[i]),
    ),
  };
}

/** Where `CanvasRenderer.draw` puts a face in the canvas, in CSS pixels. */
export interface CanvasBox {
  /** The box the face is fitted into (centred, proportions kept), in CSS pixels of the canvas. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Options of `createCanvasRenderer`. */
export interface CanvasRendererOptions {
  /** Colours for the face's themable slots ({ skin: '#c08a5b' }); CSS colours. */
  readonly theme?: Readonly<Record<string, string>>;
  /** The frame cache to use (default: the page's shared one); false: none. */
  readonly cache?: FrameCache | false;
  /** Told when the picture may have changed by itself (an overlay image has loaded): draw again. */
  readonly onChange?: () => void;
  /** Receives what could not be drawn (a bad theme value, an overlay that did not load). */
  readonly onWarning?: (message: string) => void;
  /**
   * Loads an overlay's image (default: an <img> of the page, once per URL). A worker, which
   * cannot decode SVG images, passes one that asks the page for a bitmap.
   */
  readonly loadImage?: (href: string, fallback: string | undefined) => Promise<OverlayImage | null>;
}

/** An overlay's picture and its natural size in face units (the bitmap may have more pixels). */
export interface OverlayImage {
  readonly source: CanvasImageSource;
  readonly width: number;
  readonly height: number;
}

/** The canvas renderer of one face, made by `createCanvasRenderer`: draws frames into a canvas context. */
export interface CanvasRenderer {
  readonly bounds: Bounds;
  /**
   * Draws the frame into `ctx`, fitted into `box` (CSS pixels), with `pixelRatio` device pixels
   * per CSS pixel (the context's transform is set, and left as identity). Returns 'cache' when
   * the picture came from the frame cache, 'drawn' otherwise. `fading`: the frame is one of a
   * fade, a new picture every time, so the cache is not asked (building its key is wasted work then).
   */
  draw(ctx: Ctx, frame: Frame, box: CanvasBox, pixelRatio: number, fading?: boolean): 'cache' | 'drawn';
  /**
   * New theme colours (what CSS gives the page's --grimace-* properties, say). Returns whether
   * the picture changes; the same colours as before cost a comparison, and warn only once.
   */
  setTheme(theme: Readonly<Record<string, string>> | undefined): boolean;
  destroy(): void;
}

// ---------------------------------------------------------------------------------------------

const faceIds = new WeakMap<Face, number>();
let faces = 0;
/** A number for the face in frame-cache keys. */
function faceId(face: Face): number {
  let id = faceIds.get(face);
  if (id === undefined) faceIds.set(face, (id = ++faces));
  return id;
}

/** A paint's alpha as SVG applies it: at most 1 (no attribute is written then), at least 0. */
const alpha = (style: { readonly alpha: number } | undefined): number =>
  !style || style.alpha >= 1 ? 1 : Math.max(0, style.alpha);

function canvasPaint(p: Paint, theme: ReadonlyMap<string, string>): CanvasPaint {
  return {
    fill: p.fill ? resolveColor(p.fill.color, theme) : null,
    fillAlpha: alpha(p.fill),
    evenOdd: !!p.evenOdd,
    stroke: p.stroke ? resolveColor(p.stroke.color, theme) : null,
    strokeAlpha: alpha(p.stroke),
    width: p.stroke ? p.stroke.thickness : 0,
    hairline: !(p.stroke && p.stroke.thickness > 0),
  };
}

/** The face's plan with the theme's colours, in three layers; overlays not drawn are reported. */
function compileProgram(face: Face, theme: ReadonlyMap<string, string>, warn: (message: string) => void): Program {
  const plan = facePlan(face);
  const still = stillFeatures(face);
  const features: CanvasFeature[] = [];
  for (const f of plan.features) {
    if (f.fills.length === 0 && f.segments.length === 0) continue;
    features.push({
      plan: f,
      fills: f.fills.map((fill) => ({
        fill: fill.fill,
        shapes: fillShapes(fill.commands, () => new Path2D()).map((sh) => ({
          path: sh.path,
          paint: canvasPaint(sh.paint, theme),
        })),
      })),
      segments: f.segments.map((s) => ({ plan: s, paint: canvasPaint(s.paint, theme) })),
    });
  }
  const over: OverlayOp[] = [];
  for (const o of plan.overlays) {
    if ('error' in o.source) {
      warn(`overlay "${o.id}": ${o.source.error}; not drawn`);
      continue;
    }
    over.push({
      ...o.source,
      width: o.width,
      height: o.height,
      x: o.x,
      y: o.y,
      scale: o.scale,
      alpha: o.alpha,
      tint: o.tint ? resolveColor(o.tint, theme) : null,
    });
  }
  // The still features before the first one that moves are the bottom layer.
  let split = features.findIndex((f) => !still[f.plan.feature]);
  if (split < 0) split = features.length;
  return { bounds: plan.bounds, under: features.slice(0, split), moving: features.slice(split), over };
}

// ---------------------------------------------------------------------------------------------
// Images, loaded once per URL for the page.

const images = new Map<string, Promise<HTMLImageElement | null>>();

/** The page's image for an overlay URL (its fallback if that fails; null if both do), loaded once. */
export function pageImage(href: string, fallback: string | undefined): Promise<HTMLImageElement | null> {
  const key = href + '\n' + (fallback ?? '');
  let p = images.get(key);
  if (!p) {
    const attempt = (url: string): Promise<HTMLImageElement> =>
      new Promise((resolve, reject) => {
        const img = new Image();
        img.decoding = 'async';
        img.onload = () => resolve(img);
        img.onerror = () => reject(new Error(`the overlay image ${url} did not load`));
        img.src = url;
      });
    p = attempt(href)
      .catch((e: unknown) => (fallback ? attempt(fallback) : Promise.reject(e)))
      .catch(() => null);
    images.set(key, p);
  }
  return p;
}

function newBitmap(width: number, height: number): Bitmap {
  if (typeof OffscreenCanvas === 'function') return new OffscreenCanvas(width, height);
  const c = document.createElement('canvas');
  c.width = width;
  c.height = height;
  return c;
}

function context(b: Bitmap): Ctx {
  const ctx = b.getContext('2d') as Ctx | null;
  if (!ctx) throw new Error('grimace-face: no 2D canvas context');
  return ctx;
}

// ---------------------------------------------------------------------------------------------
// Drawing.

/**
 * `boost`: face units a segment is drawn wider at this size (plan-size.ts): a line's stroke, or a stroke of a brush's
 * fill colour.
 */
function applyPaint(ctx: Ctx, path: Path2D | null, p: CanvasPaint, k: number, alpha: number, boost = 0): void {
  if (p.fill) {
    ctx.globalAlpha = alpha * p.fillAlpha;
    ctx.fillStyle = p.fill;
    if (path) ctx.fill(path, p.evenOdd ? 'evenodd' : 'nonzero');
    else ctx.fill(p.evenOdd ? 'evenodd' : 'nonzero');
    if (boost > 0 && !p.stroke) stroke(ctx, path, p.fill, boost);
  }
  if (p.stroke) {
    ctx.globalAlpha = alpha * p.strokeAlpha;
    stroke(ctx, path, p.stroke, p.hairline ? 1 / k : p.width + boost);
  }
}

function stroke(ctx: Ctx, path: Path2D | null, color: string, width: number): void {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  if (path) ctx.stroke(path);
  else ctx.stroke();
}

/**
 * A feature: its fills (clipped to its outline, each at its offset), then its segments' halves as segmentHalves says.
 */
function drawFeature(ctx: Ctx, face: Face, frame: Frame, f: CanvasFeature, k: number): void {
  const { feature, mirrored, clipped } = f.plan;
  if (f.fills.length > 0) {
    ctx.save();
    if (clipped) {
      ctx.beginPath();
      writeFeatureOutline(ctx, face, feature, frame, mirrored);
      ctx.clip();
    }
    for (const fill of f.fills) {
      const dx = frame.fillOffsets[2 * fill.fill]!,
        dy = frame.fillOffsets[2 * fill.fill + 1]!;
      if (dx !== 0 || dy !== 0) ctx.translate(dx, dy);
      for (const sh of fill.shapes) applyPaint(ctx, sh.path, sh.paint, k, 1);
      if (dx !== 0 || dy !== 0) ctx.translate(-dx, -dy);
    }
    ctx.restore();
  }
  for (const {
    plan: { segment: s, brush },
    paint,
  } of f.segments) {
    const halves = segmentHalves(frame, s, mirrored);
    const boost = lineBoost(face, s, k);
    if (halves & HALF) {
      ctx.beginPath();
      writeSegment(ctx, face, frame, s, brush, mirrored, halves, false);
      applyPaint(ctx, null, paint, k, Math.min(1, frame.opacities[s]!), boost);
    }
    if (halves & MIRROR_APART) {
      ctx.beginPath();
      writeSegment(ctx, face, frame, s, brush, mirrored, halves, true);
      applyPaint(ctx, null, paint, k, Math.min(1, frame.mirrorOpacities[s]!), boost);
    }
  }
}

function drawFeatures(ctx: Ctx, face: Face, frame: Frame, features: readonly CanvasFeature[], k: number): void {
  for (const f of features) drawFeature(ctx, face, frame, f, k);
  ctx.globalAlpha = 1;
}

const loadPageImage = (href: string, fallback: string | undefined): Promise<OverlayImage | null> =>
  pageImage(href, fallback).then((img) => img && { source: img, width: img.naturalWidth, height: img.naturalHeight });

/** An overlay, tinted as the SVG filter does (the image times the colour, its alpha kept). */
function drawOverlay(ctx: Ctx, op: OverlayOp, image: OverlayImage, k: number): void {
  const img = image.source;
  const w = op.width ?? image.width,
    h = op.height ?? image.height;
  if (!(w > 0 && h > 0)) return;
  ctx.save();
  ctx.translate(op.x, op.y);
  ctx.scale(op.scale, op.scale);
  ctx.globalAlpha = Math.max(0, Math.min(1, op.alpha));
  if (op.tint) {
    const pw = Math.max(1, Math.ceil(w * op.scale * k)),
      ph = Math.max(1, Math.ceil(h * op.scale * k));
    const tinted = newBitmap(pw, ph);
    const t = context(tinted);
    t.imageSmoothingQuality = 'high'; // a worker's bitmap has more pixels than drawn
    t.drawImage(img, 0, 0, pw, ph);
    t.globalCompositeOperation = 'multiply';
    t.fillStyle = op.tint;
    t.fillRect(0, 0, pw, ph);
    t.globalCompositeOperation = 'destination-in';
    t.drawImage(img, 0, 0, pw, ph);
    ctx.drawImage(tinted, 0, 0, w, h);
  } else {
    ctx.imageSmoothingQuality = 'high';
    ctx.drawImage(img, 0, 0, w, h);
  }
  ctx.restore();
}

// ---------------------------------------------------------------------------------------------

/** A canvas renderer for `face`. Draw it into any 2D context with draw(). */
export function createCanvasRenderer(face: Face, options: CanvasRendererOptions = {}): CanvasRenderer {
  const warn = options.onWarning ?? (() => {});
  const cache = options.cache === false ? null : (options.cache ?? sharedFrameCache);
  let theme: Theme = compileTheme(options.theme, face.themeSlots);
  for (const w of theme.warnings) warn(w);
  let program = compileProgram(face, theme.values, warn);
  /** Names the face and its colours in frame-cache keys. */
  let cacheName = `${faceId(face)}:${theme.key}`;
  let destroyed = false;
  /** The overlay images, once loaded (null: failed), by index. */
  const loaded: (OverlayImage | null | undefined)[] = [];
  const load = options.loadImage ?? loadPageImage;
  /** The layer bitmaps for the current program and pixel size. */
  let layers: Layers | null = null;
  program.over.forEach((op, i) => {
    void load(op.href, op.fallback)
      .catch(() => null)
      .then((img) => {
        if (destroyed) return;
        loaded[i] = img;
        if (!img) warn(`overlay ${op.href}: the image did not load; drawn without it`);
        layers = null; // the top layer gains the image
        options.onChange?.();
      });
  });
  const overlaysPending = (): boolean => program.over.some((_, i) => loaded[i] === undefined);

  /** The whole face with its pixel box at (ox, oy) of `ctx` (a bitmap of its own, or a place in a canvas). */
  function drawFace(ctx: Ctx, frame: Frame, p: Placement, ox: number, oy: number): void {
    const key = `${p.w}x${p.h}@${p.k}+${p.fx},${p.fy}`;
    const l = layers?.key === key ? layers : (layers = drawLayers(face, program, loaded, p, key));
    const { bounds: b } = program;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (l.under) ctx.drawImage(l.under, ox, oy);
    ctx.setTransform(p.k, 0, 0, p.k, ox + p.fx - p.k * b.x, oy + p.fy - p.k * b.y);
    drawFeatures(ctx, face, frame, program.moving, p.k);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (l.over) ctx.drawImage(l.over, ox, oy);
  }

  return {
    get bounds() {
      return program.bounds;
    },
    draw(ctx, frame, box, pixelRatio, fading = false) {
      const p = placement(program.bounds, box, pixelRatio);
      const { ox, oy } = p;
      if (!cache || fading || overlaysPending()) {
        drawFace(ctx, frame, p, ox, oy);
        return 'drawn';
      }
      const key = cache.key(`${cacheName}+${p.fx},${p.fy}`, p.w, p.h, p.k, frame.tensions);
      const hit = cache.get(key);
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      if (hit) {
        ctx.drawImage(hit, ox, oy);
        return 'cache';
      }
      if (cache.admit(key)) {
        const bmp = newBitmap(p.w, p.h);
        drawFace(context(bmp), frame, p, 0, 0);
        cache.set(key, bmp, p.w * p.h * 4);
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.drawImage(bmp, ox, oy);
      } else drawFace(ctx, frame, p, ox, oy);
      return 'drawn';
    },
    setTheme(given) {
      const next = compileTheme(given, face.themeSlots);
      // What was left out is said once, not again for the same colours.
      if (next.warnings.join('\n') !== theme.warnings.join('\n')) for (const w of next.warnings) warn(w);
      const changed = next.key !== theme.key;
      theme = next;
      if (!changed) return false;
      program = compileProgram(face, theme.values, () => {});
      cacheName = `${faceId(face)}:${theme.key}`;
      layers = null;
      return true;
    },
    destroy() {
      destroyed = true;
      layers = null;
    },
  };
}
