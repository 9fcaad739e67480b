// Drawing one spline piece into a PathSink, forwards or backwards and optionally mirrored.
import type { PathSink } from './path.js';

/** A drawable spline: a joiner is drawn as its cubic R0, R1, R2, R3 (nodes 1..4 of its 6). */
export type CurveType = 'line' | 'quadraticbezier' | 'cubicbezier';

export const CURVE_POINTS: Readonly<Record<CurveType, number>> = { line: 2, quadraticbezier: 3, cubicbezier: 4 };

/**
 * Writes the curve from its first control point to its last (or, with `reverse`, from the last
 * to the first) — everything but the initial moveTo, which is the caller's (it may be a lineTo
 * joining pieces). `p` holds the control points x,y-interleaved from index 0; x is multiplied
 * by `sx` (−1 mirrors at x = 0).
 */
export function writeCurve(sink: PathSink, type: CurveType, p: ArrayLike<number>, sx = 1, reverse = false): void {
  const n = CURVE_POINTS[type];
  // k(i): index of the i-th point in drawing order.
  const x = (i: number) => sx * p[2 * (reverse ? n - 1 - i : i)]!;
  const y = (i: number) => p[2 * (reverse ? n - 1 - i : i) + 1]!;
  if (type === 'line') sink.lineTo(x(1), y(1));
  else if (type === 'quadraticbezier') sink.quadraticCurveTo(x(1), y(1), x(2), y(2));
  else sink.bezierCurveTo(x(1), y(1), x(2), y(2), x(3), y(3));
}

/** The curve as a whole subpath: moveTo its start, then writeCurve. */
export function writeCurvePath(sink: PathSink, type: CurveType, p: ArrayLike<number>, sx = 1): void {
  sink.moveTo(sx * p[0]!, p[1]!);
  writeCurve(sink, type, p, sx);
}
