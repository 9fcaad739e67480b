// The drawing plan: what a face draws, as typed values (paints, colours, clips, tints,
// opacities), read by every renderer. The SVG renderers turn it into markup (svg-scene.ts);
// the canvas renderer draws it directly (canvas.ts). It holds no per-frame values: those come
// from a Frame, through segmentHalves and the path writers in scene.ts.
//
// Decisions:
// - Features in face.drawOrder (zindex, then document order). Inside a feature: fills first,
//   then its segments on top (unless stroked="false": then the segments only outline the clip).
// - A filled feature's segments, joined end to start and closed, clip its fills. The outline
//   is not painted: the fills give the colour. Each fill moves by its frame offset; the clip does not.
// - Fills are drawn once, clipped to both halves of a mirrored feature (the 2009 format draws
//   both eyes' irises in the fill, so that they look the same way).
// - Overlays (the hair) go on top of every feature, placed, faded and optionally tinted.
import { clamp01 } from '../core/compile.js';
import type { Face } from '../core/types.js';
import type { Color, DrawCommand } from '../facedata/types.js';
import type { Paint } from './color.js';
import { type Bounds, faceBoundsOf } from './scene.js';
import { type OverlaySource, overlaySource } from './url.js';

export interface SegmentPlan {
  /** Index into face.segments. */
  readonly segment: number;
  /** The segment's id (the SVG marks its path with it). */
  readonly id: string;
  /** Drawn as a filled brush outline, not a stroke. */
  readonly brush: boolean;
  readonly paint: Paint;
}

export interface FillPlan {
  /** Index into face.fills: its offset in a frame is frame.fillOffsets[2·fill], [2·fill + 1]. */
  readonly fill: number;
  /** Flash drawing commands: fillShapes (fill.ts) turns them into painted paths for any medium. */
  readonly commands: readonly DrawCommand[];
}

export interface FeaturePlan {
  /** Index into face.features. */
  readonly feature: number;
  /** Drawn twice: the half as defined and its mirror half (frame.mirrorNodes). */
  readonly mirrored: boolean;
  /** The fills are clipped to the feature's closed outline (writeFeatureOutline). */
  readonly clipped: boolean;
  readonly fills: readonly FillPlan[];
  /** The segments drawn on top of the fills; none for a feature that is not stroked. */
  readonly segments: readonly SegmentPlan[];
}

export interface OverlayPlan {
  readonly id: string;
  /** Where to load from; an error (an unsafe URL, say) when the overlay is not drawn. */
  readonly source: OverlaySource | { readonly error: string };
  readonly x: number;
  readonly y: number;
  readonly scale: number;
  /** In [0, 1]. */
  readonly alpha: number;
  /** The size in face units before `scale`, when the Facedata gives a positive one (else the image's own). */
  readonly width?: number;
  readonly height?: number;
  /** The image is multiplied by this colour, its alpha kept (none: drawn as it is). */
  readonly tint?: Color;
}

export interface FacePlan {
  readonly face: Face;
  readonly bounds: Bounds;
  /** In drawing order. */
  readonly features: readonly FeaturePlan[];
  /** On top of the features, in order. */
  readonly overlays: readonly OverlayPlan[];
}

/** Faces drawn narrower than this many device pixels get their thin lines widened (plan-size.ts). */
export const SMALL_FACE = 160;

const plans = new WeakMap<Face, FacePlan>();

/** The drawing plan of a face, made once per face. */
export function facePlan(face: Face): FacePlan {
  let plan = plans.get(face);
  if (!plan) plans.set(face, (plan = buildPlan(face)));
  return plan;
}

const positive = (v: number | undefined): number | undefined => (v !== undefined && v > 0 ? v : undefined);

function buildPlan(face: Face): FacePlan {
  const features = face.drawOrder.map((fi): FeaturePlan => {
    const f = face.features[fi]!;
    return {
      feature: fi,
      mirrored: f.mirrored,
      clipped: f.filled,
      fills: f.fills.map((k) => ({ fill: k, commands: face.fills[k]!.commands })),
      segments: !f.stroked
        ? []
        : f.segments.map((s): SegmentPlan => {
            const { id, brush, color, width } = face.segments[s]!;
            // A brush is a filled outline (non-zero), a line a stroke; the segment's opacity is the frame's.
            const paint: Paint = brush
              ? { fill: { color: brush.color, alpha: 1 } }
              : { stroke: { color, alpha: 1, thickness: width } };
            return { segment: s, id, brush: !!brush, paint };
          }),
    };
  });
  const overlays = face.overlays.map((o): OverlayPlan => ({
    ...o, // id, x, y, scale, tint
    source: overlaySource(o.url, o.baseUrl),
    alpha: clamp01(o.alpha),
    width: positive(o.width),
    height: positive(o.height),
  }));
  return { face, bounds: faceBoundsOf(face), features, overlays };
}
