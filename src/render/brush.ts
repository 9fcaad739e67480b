// The brush stroke style as pure functions (in the manner of perfect-freehand's getStroke):
// a spline and three widths → an upper and a lower offset curve → a closed, tapering outline.
//
// Widths are the TOTAL thickness of the stroke at a point: each control point is pushed out by
// width/2 along the normal on either side, so `startwidth="2"` gives a 2-unit-thick start.
//
// Normals (unit length, rotated −90° from the tangent so that on a left-to-right line the upper
// side is y−, up on screen):
// - first point: towards the first later control point that does not coincide with it;
// - last point: from the last earlier control point that does not coincide with it;
// - inner points: along the chord between the two neighbours (prev → next), falling back to
//   next − this, this − prev when the chord is degenerate;
// - all points coincident (or a degenerate direction everywhere): the normal of the x axis.
// So coincident points never give NaN; the outline then collapses to a bar of the given widths.
//
// Mirrored features (option `mirrorAxis`): an end lying on x = 0 meets its own mirror image
// there. A cut perpendicular to the curve would leave a wedge-shaped gap on one side when the
// curve crosses the axis at an angle, so such an end is cut along the axis instead: its offset
// points are where the offset lines cross x = 0 (a mitre, limited to 4× the half width), and
// both halves share them exactly.
import { type CurveType, CURVE_POINTS, writeCurve } from './curve.js';
import type { PathSink } from './path.js';

export interface BrushWidths {
  readonly startWidth: number;
  readonly maxWidth: number;
  readonly endWidth: number;
}

/** The two offset control polygons, of the same curve type as the spline (x,y interleaved). */
export interface BrushOutline {
  readonly type: CurveType;
  readonly upper: Float64Array;
  readonly lower: Float64Array;
}

const EPS = 1e-9;

/**
 * Unit normals at each control point, written into `out` (x,y interleaved, n points).
 * `p` has n = CURVE_POINTS[type] points.
 */
export function brushNormals(
  type: CurveType,
  p: ArrayLike<number>,
  out: Float64Array = new Float64Array(2 * CURVE_POINTS[type]),
): Float64Array {
  const n = CURVE_POINTS[type];
  const X = (i: number) => p[2 * i]!,
    Y = (i: number) => p[2 * i + 1]!;
  // Fallback direction for fully degenerate spots: first → last, else the x axis.
  let fx = X(n - 1) - X(0),
    fy = Y(n - 1) - Y(0);
  if (Math.hypot(fx, fy) <= EPS) {
    fx = 1;
    fy = 0;
  }
  for (let i = 0; i < n; i++) {
    let tx = 0,
      ty = 0,
      found = false;
    const tryDir = (ax: number, ay: number): void => {
      if (!found && Math.hypot(ax, ay) > EPS) {
        tx = ax;
        ty = ay;
        found = true;
      }
    };
    if (i === 0) {
      for (let j = 1; j < n && !found; j++) tryDir(X(j) - X(0), Y(j) - Y(0));
    } else if (i === n - 1) {
      for (let j = n - 2; j >= 0 && !found; j--) tryDir(X(n - 1) - X(j), Y(n - 1) - Y(j));
    } else {
      tryDir(X(i + 1) - X(i - 1), Y(i + 1) - Y(i - 1));
      tryDir(X(i + 1) - X(i), Y(i + 1) - Y(i));
      tryDir(X(i) - X(i - 1), Y(i) - Y(i - 1));
    }
    if (!found) {
      tx = fx;
      ty = fy;
    }
    const len = Math.hypot(tx, ty);
    // hypot of finite numbers can overflow only for |coords| > 1e308; then fall back too.
    const ux = Number.isFinite(len) && len > 0 ? tx / len : 1,
      uy = Number.isFinite(len) && len > 0 ? ty / len : 0;
    out[2 * i] = uy;
    out[2 * i + 1] = -ux;
  }
  return out;
}

const normalScratch = new Float64Array(8);

export interface BrushOptions {
  /** The spline belongs to a mirrored feature: ends on x = 0 are mitred along the axis. */
  readonly mirrorAxis?: boolean;
}

const AXIS_EPS = 1e-6;
const MITRE_LIMIT = 4;

/**
 * Writes the upper and lower offset control points of the brush outline into `upper` and
 * `lower` (each 2·n numbers). Widths below 0 count as 0. Allocates nothing.
 */
export function brushOutlineInto(
  type: CurveType,
  p: ArrayLike<number>,
  w: BrushWidths,
  upper: Float64Array,
  lower: Float64Array,
  options: BrushOptions = {},
): void {
  const n = CURVE_POINTS[type];
  const nrm = brushNormals(type, p, normalScratch);
  for (let i = 0; i < n; i++) {
    const width = i === 0 ? w.startWidth : i === n - 1 ? w.endWidth : w.maxWidth;
    const h = width > 0 ? width / 2 : 0;
    const x = p[2 * i]!,
      y = p[2 * i + 1]!,
      nx = nrm[2 * i]!,
      ny = nrm[2 * i + 1]!;
    upper[2 * i] = x + h * nx;
    upper[2 * i + 1] = y + h * ny;
    lower[2 * i] = x - h * nx;
    lower[2 * i + 1] = y - h * ny;
    if (options.mirrorAxis && (i === 0 || i === n - 1) && Math.abs(x) < AXIS_EPS && ny !== 0) {
      // The offset line through (x, y) + h·n along the tangent crosses x = 0 at y + h / ny.
      const m = h / (Math.sign(ny) * Math.max(Math.abs(ny), 1 / MITRE_LIMIT));
      upper[2 * i] = 0;
      upper[2 * i + 1] = y + m;
      lower[2 * i] = 0;
      lower[2 * i + 1] = y - m;
    }
  }
}

/** The brush outline of a spline (`p`: its control points, x,y interleaved). */
export function brushOutline(
  type: CurveType,
  p: ArrayLike<number>,
  widths: BrushWidths,
  options: BrushOptions = {},
): BrushOutline {
  const n = CURVE_POINTS[type];
  const upper = new Float64Array(2 * n),
    lower = new Float64Array(2 * n);
  brushOutlineInto(type, p, widths, upper, lower, options);
  return { type, upper, lower };
}

/**
 * The outline as one closed subpath: along the upper curve, across the end, back along the
 * lower curve, closed across the start. With sx = −1 it is mirrored at x = 0 and traversed
 * lower-first, so it keeps the original's orientation (winding): mirrored halves written into
 * one path then add up instead of cancelling where they touch (no seam at x = 0).
 */
export function writeBrushOutline(sink: PathSink, o: BrushOutline, sx = 1): void {
  const n = CURVE_POINTS[o.type];
  const a = sx < 0 ? o.lower : o.upper,
    b = sx < 0 ? o.upper : o.lower;
  sink.moveTo(sx * a[0]!, a[1]!);
  writeCurve(sink, o.type, a, sx);
  sink.lineTo(sx * b[2 * (n - 1)]!, b[2 * (n - 1) + 1]!);
  writeCurve(sink, o.type, b, sx, true);
  sink.closePath();
}
