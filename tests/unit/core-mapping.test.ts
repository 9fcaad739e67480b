import { describe, expect, it } from 'vitest';
import { MAX_OUTPUT, evaluateMapping, gauss, polynomial, sine } from '../../src/core/mapping.js';

describe('sine mapping', () => {
  it('holds y0 below x0 and y1 from x1 on', () => {
    expect(sine(0.1, 0.2, 0.8, 0.5, 1)).toBe(0.5);
    expect(sine(0.8, 0.2, 0.8, 0.5, 1)).toBe(1);
    expect(sine(3, 0.2, 0.8, 0.5, 1)).toBe(1);
  });
  it('starts at y0 at x0 and passes the midpoint halfway', () => {
    // u = 0: 0.5·sin(1.5π) + 0.5 = 0 → y0
    expect(sine(0.2, 0.2, 0.8, 0, 1)).toBeCloseTo(0, 12);
    // u = 0.5: 0.5·sin(2π) + 0.5 = 0.5
    expect(sine(0.5, 0.2, 0.8, 0, 2)).toBeCloseTo(1, 12);
    // u = 0.25: 0.5·sin(1.75π) + 0.5 = 0.5 − √2/4 ≈ 0.14645; scaled to [−1, 1]: −0.70711
    expect(sine(0.35, 0.2, 0.8, -1, 1)).toBeCloseTo(2 * (0.5 - Math.SQRT2 / 4) - 1, 12);
  });
  it('falls when y1 < y0', () => {
    expect(sine(0.5, 0, 1, 1, 0)).toBeCloseTo(0.5, 12);
    expect(sine(0.75, 0, 1, 1, 0)).toBeCloseTo(1 - (0.5 + Math.SQRT2 / 4), 12);
  });
});

describe('gauss mapping', () => {
  it('peaks at the mean with value/(σ√2π)', () => {
    // σ² = 0.25 → σ = 0.5; 1/(0.5·√(2π)) = 0.797885
    expect(gauss(0.5, 0.5, 0.25, 1)).toBeCloseTo(0.7978845608, 9);
  });
  it('falls off by e^(−d²/2σ²)', () => {
    // d = 0.5, σ² = 0.25: e^(−0.25/0.5) = e^(−0.5)
    expect(gauss(1, 0.5, 0.25, 2)).toBeCloseTo((2 / Math.sqrt(2 * Math.PI * 0.25)) * Math.exp(-0.5), 12);
  });
});

describe('polynomial mapping', () => {
  it('sums a_k (x − x0)^k', () => {
    // 1 + 2(x−0.5) + 3(x−0.5)² at x = 1: 1 + 1 + 0.75
    const terms = [
      { exponent: 0, value: 1 },
      { exponent: 1, value: 2 },
      { exponent: 2, value: 3 },
    ];
    expect(polynomial(1, 0.5, terms)).toBeCloseTo(2.75, 12);
    expect(polynomial(0.5, 0.5, terms)).toBeCloseTo(1, 12);
  });
  it('is 0 with no terms', () => {
    expect(polynomial(0.3, 0, [])).toBe(0);
  });
});

describe('evaluateMapping', () => {
  it('dispatches on type', () => {
    expect(evaluateMapping({ type: 'sine', x0: 0, x1: 1, y0: 0, y1: 1 }, 0.5)).toBeCloseTo(0.5, 12);
    expect(evaluateMapping({ type: 'polynomial', x0: 0, terms: [{ exponent: 1, value: 0.5 }] }, 0.8)).toBeCloseTo(
      0.4,
      12,
    );
    expect(evaluateMapping({ type: 'gauss', mean: 0, variance: 1, value: 1 }, 0)).toBeCloseTo(
      1 / Math.sqrt(2 * Math.PI),
      12,
    );
  });
  it('bounds its output so that geometry stays finite', () => {
    expect(
      evaluateMapping(
        {
          type: 'polynomial',
          x0: 0,
          terms: [
            { exponent: 1, value: 1e308 },
            { exponent: 0, value: 1e308 },
          ],
        },
        1,
      ),
    ).toBe(MAX_OUTPUT);
    expect(evaluateMapping({ type: 'polynomial', x0: 0, terms: [{ exponent: -1, value: -1 }] }, 0)).toBe(-MAX_OUTPUT);
    expect(evaluateMapping({ type: 'gauss', mean: 0.5, variance: 1e-300, value: 1 }, 0.5)).toBe(MAX_OUTPUT);
    // 0 · ∞ is NaN: no tension at all rather than NaN
    expect(evaluateMapping({ type: 'polynomial', x0: 0, terms: [{ exponent: -1, value: 0 }] }, 0)).toBe(0);
  });
});
