import { describe, expect, it } from 'vitest';
import { joinerControl, splineAt } from '../../src/core/spline.js';

const at = (type: Parameters<typeof splineAt>[0], pts: number[], t: number) => {
  const out = new Float64Array(2);
  splineAt(type, pts, 0, t, out, 0);
  return [out[0], out[1]];
};

describe('splineAt', () => {
  it('interpolates a line', () => {
    expect(at('line', [0, 0, 10, 20], 0.25)).toEqual([2.5, 5]);
  });
  it('evaluates a quadratic Bézier P0(1−t)² + 2P1t(1−t) + P2t²', () => {
    // t = 0.5: 0.25·P0 + 0.5·P1 + 0.25·P2 = (0 + 5 + 5, 0 + 5 + 0)
    expect(at('quadraticbezier', [0, 0, 10, 10, 20, 0], 0.5)).toEqual([10, 5]);
    expect(at('quadraticbezier', [0, 0, 10, 10, 20, 0], 1)).toEqual([20, 0]);
  });
  it('evaluates a cubic Bézier', () => {
    // t = 0.5: (P0 + 3P1 + 3P2 + P3)/8 = (0 + 0 + 30 + 10, 0 + 30 + 30 + 0)/8
    expect(at('cubicbezier', [0, 0, 0, 10, 10, 10, 10, 0], 0.5)).toEqual([5, 7.5]);
    // t = 0.25: weights 27/64, 27/64, 9/64, 1/64 → x = (9·10 + 10)/64, y = (27·10 + 9·10)/64
    const [x, y] = at('cubicbezier', [0, 0, 0, 10, 10, 10, 10, 0], 0.25);
    expect(x).toBeCloseTo(100 / 64, 12);
    expect(y).toBeCloseTo(360 / 64, 12);
  });
  it('reads points at an offset', () => {
    const out = new Float64Array(4);
    splineAt('line', [99, 99, 0, 0, 4, 8], 2, 0.5, out, 2);
    expect(Array.from(out)).toEqual([0, 0, 2, 4]);
  });
});

describe('joinerControl', () => {
  it('continues the incoming direction for a third of the chord', () => {
    // A = (−3, 0), R0 = (0, 0), R3 = (6, 8): |R0R3| = 10; direction R0−A = (1, 0) → R1 = (10/3, 0)
    const out = new Float64Array(2);
    joinerControl(-3, 0, 0, 0, 6, 8, out, 0);
    expect(out[0]).toBeCloseTo(10 / 3, 12);
    expect(out[1]).toBeCloseTo(0, 12);
  });
  it('falls back to the chord when A lies on R0', () => {
    const out = new Float64Array(2);
    joinerControl(1, 1, 1, 1, 4, 7, out, 0);
    expect(Array.from(out)).toEqual([2, 3]);
  });
});
