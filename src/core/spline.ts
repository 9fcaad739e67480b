// Splines as functions of t in [0, 1], on points stored x,y-interleaved in a Float64Array.
import type { SplineType } from '../facedata/types.js';

/**
 * The point at t of a spline whose control points start at `o` in `p` (x,y interleaved).
 * Writes x,y into out[k], out[k+1]. Joiners are passed as their drawn cubic (R0,R1,R2,R3).
 */
export function splineAt(
  type: SplineType,
  p: ArrayLike<number>,
  o: number,
  t: number,
  out: Float64Array,
  k: number,
): void {
  const s = 1 - t;
  if (type === 'line') {
    out[k] = p[o]! * s + p[o + 2]! * t;
    out[k + 1] = p[o + 1]! * s + p[o + 3]! * t;
  } else if (type === 'quadraticbezier') {
    const a = s * s,
      b = 2 * s * t,
      c = t * t;
    out[k] = a * p[o]! + b * p[o + 2]! + c * p[o + 4]!;
    out[k + 1] = a * p[o + 1]! + b * p[o + 3]! + c * p[o + 5]!;
  } else {
    const a = s * s * s,
      b = 3 * s * s * t,
      c = 3 * s * t * t,
      d = t * t * t;
    out[k] = a * p[o]! + b * p[o + 2]! + c * p[o + 4]! + d * p[o + 6]!;
    out[k + 1] = a * p[o + 1]! + b * p[o + 3]! + c * p[o + 5]! + d * p[o + 7]!;
  }
}

/**
 * A joiner's derived control point: R = R0 + (R0 − A)·(|R0R3| / 3) / |R0A|, so the curve
 * leaves R0 in the direction the neighbour arrived (C1). With A on R0 there is no direction
 * to continue: the control point then lies a third of the way to R3.
 */
export function joinerControl(
  ax: number,
  ay: number,
  r0x: number,
  r0y: number,
  r3x: number,
  r3y: number,
  out: Float64Array,
  k: number,
): void {
  const chord = Math.hypot(r3x - r0x, r3y - r0y) / 3;
  const len = Math.hypot(r0x - ax, r0y - ay);
  if (len > 1e-9) {
    out[k] = r0x + ((r0x - ax) * chord) / len;
    out[k + 1] = r0y + ((r0y - ay) * chord) / len;
  } else {
    out[k] = r0x + (r3x - r0x) / 3;
    out[k + 1] = r0y + (r3y - r0y) / 3;
  }
}
