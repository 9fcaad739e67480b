// Measures of cubic Bézier curves and polygons that the geometry rules are made of: points along
// a curve, the gap between two, whether a point is inside an outline. Plain numbers, no face.
import type { Vec2 } from './types.js';

/** A point of a cubic Bézier given by its four points. */
export function cubic(p: readonly Vec2[], t: number): Vec2 {
  const u = 1 - t;
  const [a, b, c, d] = p as [Vec2, Vec2, Vec2, Vec2];
  return [
    u * u * u * a[0] + 3 * u * u * t * b[0] + 3 * u * t * t * c[0] + t * t * t * d[0],
    u * u * u * a[1] + 3 * u * u * t * b[1] + 3 * u * t * t * c[1] + t * t * t * d[1],
  ];
}

/** n + 1 points along a cubic Bézier. */
export const sample = (p: readonly Vec2[], n = 48): Vec2[] => Array.from({ length: n + 1 }, (_, i) => cubic(p, i / n));

/** y of a sampled curve (x monotonic) at x, by linear interpolation; undefined outside it. */
export function yAt(curve: readonly Vec2[], x: number): number | undefined {
  for (let i = 0; i + 1 < curve.length; i++) {
    const [x0, y0] = curve[i]!;
    const [x1, y1] = curve[i + 1]!;
    if ((x0 - x) * (x1 - x) <= 0 && x0 !== x1) return y0 + ((x - x0) / (x1 - x0)) * (y1 - y0);
  }
  return undefined;
}

/** Whether a sampled curve runs one way in x (does not fold over). */
export const monotonicX = (curve: readonly Vec2[]): boolean => {
  const sign = Math.sign(curve[curve.length - 1]![0] - curve[0]![0]);
  return curve.every((p, i) => i === 0 || Math.sign(p[0] - curve[i - 1]![0]) !== -sign);
};

/** The largest gap (lower − upper) between two curves: how far the eye or mouth is open. */
export function maxGap(upper: readonly Vec2[], lower: readonly Vec2[]): number {
  let gap = -Infinity;
  for (const [x, y] of upper) {
    const yl = yAt(lower, x);
    if (yl !== undefined) gap = Math.max(gap, yl - y);
  }
  return gap;
}

/**
 * The smallest gap (lower − upper) between two curves that share their end points, over the
 * inner 90 % of their span; negative when they cross.
 */
export function minGap(upper: readonly Vec2[], lower: readonly Vec2[]): number {
  const xs = upper.map((p) => p[0]);
  const lo = Math.min(...xs),
    hi = Math.max(...xs),
    margin = 0.05 * (hi - lo);
  let gap = Infinity;
  for (let i = 0; i <= 40; i++) {
    const x = lo + margin + ((hi - lo - 2 * margin) * i) / 40;
    const yu = yAt(upper, x),
      yl = yAt(lower, x);
    if (yu !== undefined && yl !== undefined) gap = Math.min(gap, yl - yu);
  }
  return gap;
}

/** Whether a point lies inside a closed polygon (even-odd). */
export function insidePolygon(polygon: readonly Vec2[], [x, y]: Vec2): boolean {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i]!,
      [xj, yj] = polygon[j]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** The head outline of a mirrored face (both halves) as a polygon, from its neutral segments. */
export function headPolygon(
  points: (id: string) => readonly Vec2[],
  ids: readonly string[] = ['head_crown', 'head_cheek', 'head_jaw'],
): Vec2[] {
  const half = ids.flatMap((id) => sample(points(id), 24));
  return [
    ...half,
    ...half
      .slice()
      .reverse()
      .map(([x, y]): Vec2 => [-x, y]),
  ];
}
