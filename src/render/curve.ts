// Drawing one spline piece into a PathSink, forwards or backwards and optionally mirrored.
import { POINT_COUNT } from '../facedata/types.js';
import type { PathSink } from './path.js';

/** A drawable spline: a joiner is drawn as its cubic R0, R1, R2, R3 (nodes 1..4 of its 6). */
export type CurveType = 'line' | 'quadraticbezier' | 'cubicbezier';

/** Points per drawable type: the format's own counts. */
export const CURVE_POINTS: Readonly<Record<CurveType, number>> = POINT_COUNT;

/**
 * Writes the curve from its first control point to its last (or, with `reverse`, from the last
 * to the first) — everything but the initial moveTo, which is the caller's (it may be a lineTo
 * joining pieces). `p` holds the control points x,y-interleaved from index 0; x is multiplied
 * by `sx` (−1 mirrors at x = 0).
 */
export function writeCurve(sink: PathSink, type: CurveType, p: ArrayLike<number>, sx = 1, reverse = false): void {
  // The points in drawing order, as indices into p (no closures: this runs for every segment of every frame).
  const last = 2 * (CURVE_POINTS[type] - 1);
  const a = reverse ? last - 2 : 2,
    b = reverse ? last - 4 : 4,
    c = reverse ? 0 : last;
  if (type === 'line') sink.lineTo(sx * p[c]!, p[c + 1]!);
  else if (type === 'quadraticbezier') sink.quadraticCurveTo(sx * p[a]!, p[a + 1]!, sx * p[c]!, p[c + 1]!);
  else sink.bezierCurveTo(sx * p[a]!, p[a + 1]!, sx * p[b]!, p[b + 1]!, sx * p[c]!, p[c + 1]!);
}

/** The curve as a whole subpath: moveTo its start, then writeCurve. */
export function writeCurvePath(sink: PathSink, type: CurveType, p: ArrayLike<number>, sx = 1): void {
  sink.moveTo(sx * p[0]!, p[1]!);
  writeCurve(sink, type, p, sx);
}
