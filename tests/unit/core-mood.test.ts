import { describe, expect, it } from 'vitest';
import { MOOD_ANGLES, moodToEmotions } from '../../src/core/mood.js';

type Primary = keyof typeof MOOD_ANGLES;
const PRIMARIES: Primary[] = ['anger', 'joy', 'surprise', 'disgust', 'sadness', 'fear']; // emission order
const RING = [...PRIMARIES].sort((p, q) => MOOD_ANGLES[p] - MOOD_ANGLES[q]); // around the circle

const rad = (deg: number): number => (deg * Math.PI) / 180;
/** The mood point at angle `deg` (degrees) and radius r. */
const polar = (deg: number, r: number): Record<string, number> =>
  moodToEmotions(r * Math.cos(rad(deg)), r * Math.sin(rad(deg)));
const value = (e: Record<string, number>, p: Primary): number => e[p] ?? 0;
const sum = (e: Record<string, number>): number => Object.values(e).reduce((s, x) => s + x, 0);

/** The arcs between adjacent primaries: [from, to, span in degrees]. */
const ARCS = RING.map((p, i): [Primary, Primary, number] => {
  const q = RING[(i + 1) % RING.length]!;
  return [p, q, (MOOD_ANGLES[q] - MOOD_ANGLES[p] + 360) % 360];
});
const MIN_GAP = Math.min(...ARCS.map(([, , span]) => span));

/** The largest change of any emotion between two sets. */
function jump(e: Record<string, number>, f: Record<string, number>): number {
  return Math.max(...PRIMARIES.map((p) => Math.abs(value(e, p) - value(f, p))));
}

describe('MOOD_ANGLES', () => {
  it('places the six primaries at distinct angles in 0…360', () => {
    const angles = PRIMARIES.map((p) => MOOD_ANGLES[p]);
    expect(new Set(angles).size).toBe(6);
    for (const x of angles) {
      expect(x).toBeGreaterThanOrEqual(0);
      expect(x).toBeLessThan(360);
    }
    // the closest pair (anger/fear) is 17° apart: the slope bound below depends on it
    expect(MIN_GAP).toBeCloseTo(17, 9);
  });
  it('is frozen', () => {
    expect(Object.isFrozen(MOOD_ANGLES)).toBe(true);
  });
});

describe('moodToEmotions', () => {
  it('is neutral at the centre', () => {
    expect(moodToEmotions(0, 0)).toEqual({});
    expect(moodToEmotions(-0, -0)).toEqual({});
  });

  it('gives each primary alone, at 1, at its own angle on the unit circle', () => {
    // (cos A, sin A) cannot hold a decimal angle exactly, so atan2 may come back an ulp off
    // (99° reads 99.00000000000001): "alone" is up to 1e-12.
    for (const p of PRIMARIES) {
      const e = polar(MOOD_ANGLES[p], 1);
      expect(value(e, p)).toBeCloseTo(1, 12);
      for (const q of PRIMARIES) if (q !== p) expect(value(e, q)).toBeLessThan(1e-12);
    }
    // where the angle is exact, so is the result
    expect(polar(MOOD_ANGLES.joy, 1)).toEqual({ joy: 1 });
  });

  it('shares the intensity evenly halfway (by angle) between adjacent primaries', () => {
    for (const [p, q, span] of ARCS) {
      for (const r of [1, 0.5, 0.1]) {
        const e = polar(MOOD_ANGLES[p] + span / 2, r);
        expect(Object.keys(e).sort()).toEqual([p, q].sort());
        expect(value(e, p)).toBeCloseTo(0.5 * r, 12);
        expect(value(e, q)).toBeCloseTo(0.5 * r, 12);
      }
    }
  });

  it('interpolates linearly by angle', () => {
    // 45° is (45 − 7.8)/(69.8 − 7.8) = 0.6 of the way from joy to surprise
    const e = polar(45, 1);
    expect(Object.keys(e)).toEqual(['joy', 'surprise']);
    expect(e.joy).toBeCloseTo(0.4, 12);
    expect(e.surprise).toBeCloseTo(0.6, 12);
    // straight down (270°) is 62.5/160.3 of the way from sadness to joy, across 0°
    const d = moodToEmotions(0, -1);
    expect(d.sadness).toBeCloseTo(1 - 62.5 / 160.3, 12);
    expect(d.joy).toBeCloseTo(62.5 / 160.3, 12);
  });

  it('scales with the radius and saturates at r ≥ 1', () => {
    for (const deg of [0, 30, 100, 135, 200, 300]) {
      const unit = polar(deg, 1);
      for (const r of [0.25, 0.5, 0.9]) {
        const e = polar(deg, r);
        expect(Object.keys(e)).toEqual(Object.keys(unit));
        for (const p of PRIMARIES) expect(value(e, p)).toBeCloseTo(r * value(unit, p), 12);
      }
    }
    // the corners are beyond the unit circle: intensity 1, not √2
    const corner = moodToEmotions(1, 1);
    expect(Object.keys(corner)).toEqual(['joy', 'surprise']);
    expect(corner.joy).toBeCloseTo(0.4, 12);
    expect(corner.surprise).toBeCloseTo(0.6, 12);
    expect(sum(corner)).toBeCloseTo(1, 12);
    expect(sum(moodToEmotions(-0.9, -0.9))).toBeCloseTo(1, 12);
    expect(sum(moodToEmotions(0.8, 0.8))).toBe(sum(moodToEmotions(1, 1)));
  });

  it('clamps inputs outside −1…1', () => {
    expect(moodToEmotions(5, 5)).toEqual(moodToEmotions(1, 1));
    expect(moodToEmotions(-3, 0)).toEqual(moodToEmotions(-1, 0));
    expect(moodToEmotions(0.2, 1e9)).toEqual(moodToEmotions(0.2, 1));
    expect(moodToEmotions(Number.MAX_VALUE, -Number.MAX_VALUE)).toEqual(moodToEmotions(1, -1));
  });

  it('emits its keys in a fixed order', () => {
    // every pair of adjacent primaries, both ways round the arc
    for (const [p, q, span] of ARCS) {
      const keys = Object.keys(polar(MOOD_ANGLES[p] + span / 3, 1));
      expect(keys).toEqual(PRIMARIES.filter((x) => x === p || x === q));
    }
  });

  describe('continuity', () => {
    // Every value is r·w(θ), with w a piecewise-linear function of the angle whose slope is at
    // most 1/MIN_GAP per degree (1/17: anger → fear), and 0 ≤ w ≤ 1. So between two points:
    //   same r, angles Δθ apart:  |Δvalue| ≤ r·Δθ/MIN_GAP ≤ Δθ/MIN_GAP
    //   same θ, radii Δr apart:   |Δvalue| = w·Δr ≤ Δr
    // On a grid of 720 angles (Δθ = 0.5°) and radii 0, 0.02, …, 1 (Δr = 0.02) that is
    // max(0.5/17, 0.02) ≈ 0.0294. SLACK covers floating-point error (atan2, the cos/sin of the
    // grid point; about 1e-15). A jump — say a point given the wrong pair of primaries — moves
    // some value by a sizeable part of r: up to r itself.
    const ANGLES = 720;
    const RADII = 50;
    const D_THETA = 360 / ANGLES;
    const D_R = 1 / RADII;
    const SLACK = 1e-12;
    const GRID_BOUND = Math.max(D_THETA / MIN_GAP, D_R) + SLACK;

    const grid: Record<string, number>[][] = [];
    for (let k = 0; k <= RADII; k++) {
      const row: Record<string, number>[] = [];
      for (let i = 0; i < ANGLES; i++) row.push(polar(i * D_THETA, k * D_R));
      grid.push(row);
    }

    it('moves no value by more than the slope bound between neighbouring grid points', () => {
      let worst = 0;
      for (let k = 0; k <= RADII; k++) {
        for (let i = 0; i < ANGLES; i++) {
          const e = grid[k]![i]!;
          worst = Math.max(worst, jump(e, grid[k]![(i + 1) % ANGLES]!)); // round the circle, across 0°
          if (k < RADII) worst = Math.max(worst, jump(e, grid[k + 1]![i]!)); // outwards
        }
      }
      expect(worst).toBeLessThanOrEqual(GRID_BOUND);
      expect(worst).toBeGreaterThan(0.02); // the bound is close to what the grid really shows
    });

    it('keeps every value in 0…1 and their sum equal to r', () => {
      // gathered first, checked once: 36,720 points
      let least = Infinity;
      let most = -Infinity;
      let sumError = 0;
      let mostKeys = 0;
      for (let k = 0; k <= RADII; k++) {
        for (let i = 0; i < ANGLES; i++) {
          const e = grid[k]![i]!;
          for (const x of Object.values(e)) {
            least = Math.min(least, x);
            most = Math.max(most, x);
          }
          sumError = Math.max(sumError, Math.abs(sum(e) - k * D_R));
          mostKeys = Math.max(mostKeys, Object.keys(e).length);
        }
      }
      expect(least).toBeGreaterThan(0); // zero entries are left out
      expect(most).toBeLessThanOrEqual(1);
      expect(most).toBeCloseTo(1, 12); // reached at the primaries' own angles on the grid
      expect(sumError).toBeLessThan(1e-12);
      expect(mostKeys).toBe(2);
      expect(grid[0]!.every((e) => Object.keys(e).length === 0)).toBe(true); // the centre row
    });

    it('does not jump just either side of each primary’s angle and of 0°', () => {
      // points ε either side of an angle: |Δvalue| ≤ r·2ε/MIN_GAP (+ SLACK); for ε = 1e-9° that
      // is about 1e-10, so any jump bigger than about 1e-12 fails here
      const EPS = 1e-9;
      const bound = (2 * EPS) / MIN_GAP + SLACK;
      const places = [0, ...PRIMARIES.map((p) => MOOD_ANGLES[p])];
      for (const deg of places) {
        for (const r of [1, 0.6, 0.05]) {
          const below = polar(deg - EPS, r);
          const at = polar(deg, r);
          const above = polar(deg + EPS, r);
          expect(jump(below, at)).toBeLessThanOrEqual(bound);
          expect(jump(at, above)).toBeLessThanOrEqual(bound);
          expect(jump(below, above)).toBeLessThanOrEqual(bound);
        }
      }
      // exactly on the positive valence axis, from below (a → −0) and from above
      expect(jump(moodToEmotions(0.7, -1e-300), moodToEmotions(0.7, 1e-300))).toBeLessThanOrEqual(SLACK);
      expect(jump(moodToEmotions(0.7, -0), moodToEmotions(0.7, 0))).toBe(0);
    });

    it('fades to neutral near the centre from every direction', () => {
      for (let i = 0; i < 360; i++) {
        const e = polar(i, 1e-9);
        expect(sum(e)).toBeCloseTo(1e-9, 20);
        for (const x of Object.values(e)) expect(x).toBeLessThanOrEqual(1e-9);
      }
      expect(jump(moodToEmotions(1e-300, 0), moodToEmotions(0, 0))).toBeLessThanOrEqual(1e-300);
    });
  });

  describe('bad arguments', () => {
    it('throws a TypeError naming the argument for non-finite numbers', () => {
      expect(() => moodToEmotions(NaN, 0)).toThrow(
        new TypeError('moodToEmotions: valence must be a finite number from -1 to 1; got NaN'),
      );
      expect(() => moodToEmotions(0, Infinity)).toThrow(
        new TypeError('moodToEmotions: arousal must be a finite number from -1 to 1; got Infinity'),
      );
      expect(() => moodToEmotions(-Infinity, 0)).toThrow(/valence .*got -Infinity/);
    });

    it('throws a TypeError naming the argument for non-numbers', () => {
      const bad: unknown[] = ['0.5', null, undefined, {}, [0.5], true, 1n, () => 0, new Number(0.5)];
      for (const x of bad) {
        expect(() => moodToEmotions(x as number, 0)).toThrow(TypeError);
        expect(() => moodToEmotions(x as number, 0)).toThrow(/^moodToEmotions: valence must be a finite number/);
        expect(() => moodToEmotions(0, x as number)).toThrow(/^moodToEmotions: arousal must be a finite number/);
      }
      expect(() => moodToEmotions('0.5' as unknown as number, 0)).toThrow(/got "0\.5"$/);
      expect(() => moodToEmotions(undefined as unknown as number, 0)).toThrow(/got undefined$/);
      // valence is checked first
      expect(() => moodToEmotions(NaN, NaN)).toThrow(/valence/);
    });
  });
});
