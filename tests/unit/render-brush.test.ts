import { describe, expect, it } from 'vitest';
import { brushNormals, brushOutline, writeBrushOutline } from '../../src/render/brush.js';
import { pathData } from '../../src/render/path.js';

const widths = (startWidth: number, maxWidth: number, endWidth: number) => ({ startWidth, maxWidth, endWidth });
const list = (a: Float64Array) => Array.from(a, (v) => Math.round(v * 1e6) / 1e6 + 0);

describe('brush outline', () => {
  it('a horizontal line: ±width/2 along the normal, start and end widths', () => {
    const o = brushOutline('line', [0, 0, 10, 0], widths(2, 99, 4));
    expect(list(o.upper)).toEqual([0, -1, 10, -2]);
    expect(list(o.lower)).toEqual([0, 1, 10, 2]);
    expect(pathData((p) => writeBrushOutline(p, o))).toBe('M0 -1L10 -2L10 2L0 1Z');
  });

  it('a quadratic: the inner point moves by maxwidth/2 perpendicular to the chord of its neighbours', () => {
    const o = brushOutline('quadraticbezier', [0, 0, 5, 5, 10, 0], widths(2, 4, 2));
    const r = Math.SQRT1_2;
    // Ends: tangent towards/from the control point (±45°), offset 1.
    expect(list(o.upper)).toEqual(list(Float64Array.from([r, -r, 5, 3, 10 - r, -r])));
    expect(list(o.lower)).toEqual(list(Float64Array.from([-r, r, 5, 7, 10 + r, r])));
    expect(pathData((p) => writeBrushOutline(p, o))).toBe('M0.71 -0.71Q5 3 9.29 -0.71L10.71 0.71Q5 7 -0.71 0.71Z');
  });

  it('a vertical cubic: normals point to the left of the direction of travel', () => {
    const o = brushOutline('cubicbezier', [0, 0, 0, 10, 0, 20, 0, 30], widths(0, 6, 0));
    expect(list(o.upper)).toEqual([0, 0, 3, 10, 3, 20, 0, 30]);
    expect(list(o.lower)).toEqual([0, 0, -3, 10, -3, 20, 0, 30]);
  });

  it('tapers to a point with zero end widths and treats negative widths as zero', () => {
    const o = brushOutline('line', [0, 0, 10, 0], widths(-5, 1, 0));
    expect(list(o.upper)).toEqual([0, 0, 10, 0]);
  });

  it('coincident points never give NaN', () => {
    for (const p of [
      [3, 3, 3, 3],
      [1, 1, 1, 1, 1, 1],
      [0, 0, 0, 0, 5, 0, 5, 0],
      [2, 2, 2, 2, 2, 2, 2, 2],
    ]) {
      const type = p.length === 4 ? 'line' : p.length === 6 ? 'quadraticbezier' : 'cubicbezier';
      const o = brushOutline(type, p, widths(2, 4, 2));
      for (const v of [...o.upper, ...o.lower]) expect(Number.isFinite(v)).toBe(true);
      const n = brushNormals(type, p);
      for (let i = 0; i < n.length; i += 2) expect(Math.hypot(n[i]!, n[i + 1]!)).toBeCloseTo(1, 12);
      expect(pathData((s) => writeBrushOutline(s, o))).not.toMatch(/NaN/);
    }
    // First two points coincident: the start normal comes from the next distinct point.
    expect(list(brushNormals('cubicbezier', [0, 0, 0, 0, 5, 0, 10, 0]))).toEqual([0, -1, 0, -1, 0, -1, 0, -1]);
  });

  it('mirrored (sx = −1): negated x, traversed lower-first so the winding is kept', () => {
    const o = brushOutline('line', [0, 0, 10, 0], widths(2, 99, 4));
    expect(pathData((p) => writeBrushOutline(p, o, -1))).toBe('M0 1L-10 2L-10 -2L0 -1Z');
  });
});

describe('brush ends on the mirror axis', () => {
  it('are mitred along x = 0 so the mirrored half meets them exactly', () => {
    // From (10, 0) to the axis at (0, 10), 45° down-left; width 2 at the axis end.
    const o = brushOutline('line', [10, 0, 0, 10], widths(2, 2, 2), { mirrorAxis: true });
    const r = Math.SQRT1_2;
    // Start (not on the axis): perpendicular offsets as usual; the normal is (r, r).
    expect(list(o.upper).slice(0, 2)).toEqual(list(Float64Array.from([10 + r, r])));
    // End: the offset lines (distance 1) cross x = 0 at 10 ± √2.
    expect(list(o.upper).slice(2)).toEqual(list(Float64Array.from([0, 10 + Math.SQRT2])));
    expect(list(o.lower).slice(2)).toEqual(list(Float64Array.from([0, 10 - Math.SQRT2])));
    // Without the option: a perpendicular cut.
    expect(list(brushOutline('line', [10, 0, 0, 10], widths(2, 2, 2)).upper).slice(2)).toEqual(
      list(Float64Array.from([r, 10 + r])),
    );
  });
  it('limit the mitre to 4× the half width when the curve runs along the axis', () => {
    const o = brushOutline('line', [0, 0, 0.0000001, 10], widths(2, 2, 2), { mirrorAxis: true });
    for (const v of [...o.upper, ...o.lower]) expect(Math.abs(v)).toBeLessThanOrEqual(14);
  });
});
