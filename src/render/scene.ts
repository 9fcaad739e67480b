// A face's geometry for one frame, written into any PathSink: each segment's halves, a
// feature's closed outline, and the face's bounds. Every renderer draws with these functions
// (the SVG ones through path strings, the canvas straight into its context), so for one frame
// they draw the same paths.
//
// Mirrored features: the frame holds both halves (the mirror half already reflected). A
// segment's half and its mirror half are written as one path, so they meet without an
// anti-aliasing seam; only when their opacities differ (one side's wrinkle, say) does the mirror
// half get a path of its own (segmentHalves says which). Filled shapes (clip outlines) take the
// mirror half in reverse order, so both halves wind the same way and add up where they touch;
// a brush outline computed from the reflected points already does. A segment's opacity is
// frame.opacities[s] (its alpha mapping's value, or its constant alpha); at 0 it is not drawn.
import type { Face, Frame } from '../core/types.js';
import { evaluateFrame } from '../core/evaluate.js';
import { checkFace } from '../core/check.js';
import { brushOutlineInto, writeBrushOutline } from './brush.js';
import { type CurveType, CURVE_POINTS, writeCurve, writeCurvePath } from './curve.js';
import type { PathSink } from './path.js';

/** A rectangle in face units: a face's bounds, as `faceBounds` gives them. */
export interface Bounds {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

const neutralFrames = new WeakMap<Face, Frame>();
/** The face at rest (no emotions): initial nodes. Cached per face; do not modify. */
export function neutralFrame(face: Face): Frame {
  let f = neutralFrames.get(face);
  if (!f) neutralFrames.set(face, (f = evaluateFrame(face, {})));
  return f;
}

const pts = new Float64Array(8);
const upper = new Float64Array(8),
  lower = new Float64Array(8);

/** The drawn control points of segment s (a joiner: its cubic R0..R3) into `out`; returns the curve type. */
export function segmentCurve(face: Face, s: number, nodes: Float64Array, out: Float64Array): CurveType {
  const seg = face.segments[s]!;
  const type: CurveType = seg.type === 'joiner' ? 'cubicbezier' : seg.type;
  const first = seg.type === 'joiner' ? 1 : 0;
  const n = CURVE_POINTS[type];
  for (let i = 0; i < n; i++) {
    const node = seg.nodes[first + i]!;
    out[2 * i] = nodes[2 * node]!;
    out[2 * i + 1] = nodes[2 * node + 1]!;
  }
  return type;
}

/** A stroked segment from `nodes` (one half, or a mirror half, already reflected). */
export function writeSegmentStroke(sink: PathSink, face: Face, s: number, nodes: Float64Array): void {
  writeCurvePath(sink, segmentCurve(face, s, nodes, pts), pts);
}

/** A brush segment's filled outline from `nodes`. */
export function writeSegmentBrush(sink: PathSink, face: Face, s: number, nodes: Float64Array, mirrored: boolean): void {
  const type = (outline.type = segmentCurve(face, s, nodes, pts));
  brushOutlineInto(type, pts, face.segments[s]!.brush!, upper, lower, mirrored ? MIRROR_AXIS : NO_AXIS);
  writeBrushOutline(sink, outline);
}
/**
 * A mirrored brush segment in a symmetric frame: its half, then the mirror half as the exact
 * reflection of that outline (the same numbers, x negated) instead of a second computation.
 */
export function writeSymmetricBrush(sink: PathSink, face: Face, s: number, nodes: Float64Array): void {
  writeSegmentBrush(sink, face, s, nodes, true);
  writeBrushOutline(sink, outline, -1);
}
/** The outline last written (into `upper`, `lower`), reused so a frame allocates nothing. */
const outline: { type: CurveType; readonly upper: Float64Array; readonly lower: Float64Array } = {
  type: 'line',
  upper,
  lower,
};
const MIRROR_AXIS = { mirrorAxis: true },
  NO_AXIS = { mirrorAxis: false };

/**
 * A feature's closed outline: its segments in order, each joined to the previous one's end by
 * a line when they do not meet, closed back to the start. Mirrored: the mirror half follows,
 * traversed backwards so it winds the same way.
 */
export function writeFeatureOutline(
  sink: PathSink,
  face: Face,
  feature: number,
  frame: Frame,
  mirrored: boolean,
): void {
  writeChain(sink, face, feature, frame.nodes, false);
  if (mirrored) writeChain(sink, face, feature, frame.mirrorNodes, true);
}

function writeChain(sink: PathSink, face: Face, feature: number, nodes: Float64Array, reverse: boolean): void {
  const segs = face.features[feature]!.segments;
  let first = true,
    cx = 0,
    cy = 0;
  for (let k = 0; k < segs.length; k++) {
    const s = segs[reverse ? segs.length - 1 - k : k]!;
    const type = segmentCurve(face, s, nodes, pts);
    const last = CURVE_POINTS[type] - 1;
    const a = reverse ? last : 0,
      b = reverse ? 0 : last;
    const ax = pts[2 * a]!,
      ay = pts[2 * a + 1]!;
    if (first) sink.moveTo(ax, ay);
    else if (Math.abs(ax - cx) > 1e-6 || Math.abs(ay - cy) > 1e-6) sink.lineTo(ax, ay);
    writeCurve(sink, type, pts, 1, reverse);
    cx = pts[2 * b]!;
    cy = pts[2 * b + 1]!;
    first = false;
  }
  if (!first) sink.closePath();
}

/** segmentHalves: the segment's path (its half) is drawn. */
export const HALF = 1;
/** segmentHalves: the mirror half is in the same path as the half (both share an opacity). */
export const TOGETHER = 2;
/** segmentHalves: the mirror half is drawn as a path of its own (its opacity differs). */
export const MIRROR_APART = 4;

/**
 * What segment s draws in `frame`, as HALF | TOGETHER | MIRROR_APART flags (0: nothing). The
 * half's opacity is frame.opacities[s], a mirror half apart has frame.mirrorOpacities[s].
 */
export function segmentHalves(frame: Frame, s: number, mirrored: boolean): number {
  const o = frame.opacities[s]!;
  let h = o > 0 ? HALF : 0;
  if (mirrored) {
    const m = frame.mirrorOpacities[s]!;
    if (m === o) {
      if (h) h |= TOGETHER;
    } else if (m > 0) h |= MIRROR_APART;
  }
  return h;
}

/**
 * Segment s's path for `frame` into the sink: with `apart` false, its half (and its mirror
 * half when `halves` has TOGETHER); with `apart` true, the mirror half alone.
 */
export function writeSegment(
  sink: PathSink,
  face: Face,
  frame: Frame,
  s: number,
  brush: boolean,
  mirrored: boolean,
  halves: number,
  apart: boolean,
): void {
  if (apart) writeHalf(sink, face, s, frame.mirrorNodes, brush, true);
  else if (halves & TOGETHER && frame.symmetric && brush) writeSymmetricBrush(sink, face, s, frame.nodes);
  else {
    writeHalf(sink, face, s, frame.nodes, brush, mirrored);
    if (halves & TOGETHER) writeHalf(sink, face, s, frame.mirrorNodes, brush, true);
  }
}

/** One half of a segment (`nodes`: the frame's nodes, or its mirror nodes) into the sink. */
function writeHalf(
  sink: PathSink,
  face: Face,
  s: number,
  nodes: Float64Array,
  brush: boolean,
  mirrored: boolean,
): void {
  if (brush) writeSegmentBrush(sink, face, s, nodes, mirrored);
  else writeSegmentStroke(sink, face, s, nodes);
}

/**
 * The face's drawing box, from the NEUTRAL face, so every expression of a face gets the same
 * viewBox: every node (mirrored copies too), overlays with a known width/height × scale, grown
 * by half the largest stroke width and a 2% margin. A face with nothing to measure gets
 * (−50, −50, 100, 100).
 */
export function faceBounds(face: Face): Bounds {
  checkFace('faceBounds(face)', face);
  return faceBoundsOf(face);
}

/** faceBounds without the check, for the renderers (their callers checked the face). */
export function faceBoundsOf(face: Face): Bounds {
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  const add = (x: number, y: number): void => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  };
  const { nodes, mirrorNodes } = neutralFrame(face);
  let stroke = 0;
  for (const s of face.segments) {
    const mirrored = face.features[s.feature]!.mirrored;
    for (const n of s.nodes) {
      add(nodes[2 * n]!, nodes[2 * n + 1]!);
      if (mirrored) add(mirrorNodes[2 * n]!, mirrorNodes[2 * n + 1]!);
    }
    const b = s.brush;
    stroke = Math.max(stroke, b ? Math.max(b.startWidth, b.maxWidth, b.endWidth) : s.width);
  }
  for (const o of face.overlays) {
    add(o.x, o.y);
    if (o.width !== undefined && o.height !== undefined) add(o.x + o.width * o.scale, o.y + o.height * o.scale);
  }
  if (x0 > x1) return { x: -50, y: -50, width: 100, height: 100 };
  const pad = (Number.isFinite(stroke) ? stroke / 2 : 0) + 0.02 * Math.max(x1 - x0, y1 - y0, 1);
  return { x: x0 - pad, y: y0 - pad, width: x1 - x0 + 2 * pad, height: y1 - y0 + 2 * pad };
}
