// The face at the size it is drawn. Below about 96 px a face's lines get thinner than a device
// pixel and anti-aliasing washes them out (the head's outline, the brows, the ears). Every
// renderer asks this one rule how much wider to draw a segment, given how many device pixels a
// face unit covers (k):
// - a line's widest part is drawn at least LINE_FLOOR device pixels wide (a brush, a filled
//   outline, gets a stroke of its own colour for that, so its taper stays);
// - except where widening would fill a feature in or blot it: the outlines of small filled
//   features (the eyes, the mouth: under a fifth of the face's width) and the lines of
//   features under 15 % of it (the nose, a lip's edge) keep their width;
// - and wrinkles keep theirs: widened at 32 px they turn into smudges, so at small sizes they
//   fade into the skin and the expression reads from the brows, eyes and mouth;
// - except a wrinkle marked keepsmall (the data's `<alphamapping keepsmall="true">`): the one that
//   names an expression where nothing else does (disgust's nasolabial folds and nose wrinkles:
//   without them a 32 px disgust and anger are both lowered brows over teeth) gets the floor.
// The floor comes in gradually below SMALL_FACE device pixels of face width and holds in full
// from 96 px down, so a face that is resized never jumps, and large faces draw as defined.
import type { Face } from '../core/types.js';
import { type Attr, type Paint, type PaintContext, paintAttrs } from './color.js';
import { type SegmentPlan, SMALL_FACE, facePlan } from './plan.js';
import type { Dyn } from './svg-element.js';
import { faceBoundsOf, neutralFrame } from './scene.js';

/** The narrowest a segment's widest part is drawn, in device pixels. */
export const LINE_FLOOR = 1;

const widths = new WeakMap<Face, Float64Array>();

/**
 * Per segment: the width the floor is measured against (a line's, a brush's widest), or -1 for a segment the floor
 * leaves alone.
 */
function floorWidths(face: Face): Float64Array {
  let out = widths.get(face);
  if (out) return out;
  const nodes = neutralFrame(face).nodes,
    faceWidth = faceBoundsOf(face).width;
  // Each feature's size at rest: the larger side of its nodes' box.
  const box = face.features.map(() => [Infinity, -Infinity, Infinity, -Infinity]);
  for (const s of face.segments) {
    const b = box[s.feature]!;
    for (const n of s.nodes) {
      const x = nodes[2 * n]!,
        y = nodes[2 * n + 1]!;
      b[0] = Math.min(b[0]!, x);
      b[1] = Math.max(b[1]!, x);
      b[2] = Math.min(b[2]!, y);
      b[3] = Math.max(b[3]!, y);
    }
  }
  out = new Float64Array(face.segments.length);
  face.segments.forEach((s, i) => {
    const b = box[s.feature]!,
      size = Math.max(b[1]! - b[0]!, b[3]! - b[2]!) / faceWidth;
    const kept = !s.keepSmall && (s.alphaMapping || size < 0.15 || (face.features[s.feature]!.filled && size < 0.2));
    out![i] = kept ? -1 : s.brush ? s.brush.maxWidth : s.width;
  });
  widths.set(face, out);
  return out;
}

/**
 * The floor (device pixels) for a face drawn `px` device pixels wide: none from SMALL_FACE up, LINE_FLOOR from 96 down.
 */
export function lineFloor(px: number): number {
  return LINE_FLOOR * Math.min(1, Math.max(0, (SMALL_FACE - px) / (SMALL_FACE - 96)));
}

/**
 * How much wider (face units) to draw segment s at k device pixels per unit: 0 when it carries as it is (or k is not
 * known).
 */
export function lineBoost(face: Face, s: number, k: number): number {
  const w = floorWidths(face)[s]!;
  const b = w < 0 || !(k > 0) ? 0 : lineFloor(k * faceBoundsOf(face).width) / k - w;
  return b > 1e-6 ? b : 0;
}

/** A segment's paint widened by `boost` face units: a line's stroke, or a stroke of a brush's fill colour. */
export function boostedPaint(paint: Paint, boost: number): Paint {
  if (boost === 0) return paint;
  if (paint.stroke) return { ...paint, stroke: { ...paint.stroke, thickness: paint.stroke.thickness + boost } };
  return paint.fill
    ? { ...paint, stroke: { color: paint.fill.color, alpha: paint.fill.alpha, thickness: boost } }
    : paint;
}

/** The paint of each segment of a face shown `pixelWidth` device pixels wide (buildScene's paintOf). */
export function sizedPaints(face: Face, pixelWidth: number): (segment: SegmentPlan) => Paint {
  const k = pixelWidth / faceBoundsOf(face).width;
  return (s) => boostedPaint(s.paint, lineBoost(face, s.segment, k));
}

/**
 * The live SVG view's segment paths drawn for a face shown `pixelWidth` device pixels wide:
 * each segment entry gets its paint's attributes for that size (kept for a path made later)
 * and `repaint` sets them on its path.
 */
export function sizeEntries(
  face: Face,
  pixelWidth: number,
  ctx: PaintContext,
  entries: readonly { readonly dyn: Dyn; readonly el: Element | null; paint?: Attr[] }[],
  repaint: (el: Element, attrs: readonly Attr[]) => void,
): void {
  const plans: SegmentPlan[] = [],
    paintOf = sizedPaints(face, pixelWidth);
  for (const f of facePlan(face).features) for (const p of f.segments) plans[p.segment] = p;
  for (const en of entries) {
    const d = en.dyn;
    if (d.kind !== 'segment' && d.kind !== 'mirror') continue;
    en.paint = paintAttrs(paintOf(plans[d.segment]!), ctx);
    if (en.el) repaint(en.el, en.paint);
  }
}
