// The seeded generator (src/identity/seed.ts): deterministic on every platform, every parameter
// over its range and every choice across seeds, coherent people (hair greys with age, beards
// mostly with a masculine presentation), and skin tone independent of every shape parameter.
import { describe, expect, it } from 'vitest';
import {
  formatIdentity,
  IDENTITY_CHOICES,
  IDENTITY_COLORS,
  IDENTITY_PARAMETERS,
  identityFromSeed,
} from '../../src/index.js';

const SEEDS = Array.from({ length: 1000 }, (_, i) => `person ${i}`);
const people = SEEDS.map(identityFromSeed);
const values = (id: string): number[] => people.map((p) => p.values![id]!);
const mean = (xs: readonly number[]): number => xs.reduce((a, b) => a + b, 0) / xs.length;
function correlation(xs: readonly number[], ys: readonly number[]): number {
  const mx = mean(xs),
    my = mean(ys);
  let sxy = 0,
    sxx = 0,
    syy = 0;
  xs.forEach((x, i) => {
    sxy += (x - mx) * (ys[i]! - my);
    sxx += (x - mx) ** 2;
    syy += (ys[i]! - my) ** 2;
  });
  return sxy / Math.sqrt(sxx * syy);
}

describe('identityFromSeed', () => {
  it('gives "ada@example.org" the same face on every platform', () => {
    // Pinned: the generator uses integer hashing (Math.imul) and only +, −, ×, ÷ and rounding
    // after it (no Math.random, no locale, no exp/log/pow, whose last bits may differ between
    // engines), so this code is the same in every browser, Node and worker. A change to the
    // generator changes it: then every stored "seed:…" face changes too, which is a break.
    expect(formatIdentity(identityFromSeed('ada@example.org'))).toBe('~1ZKqJlopTSF11OPdisX5EAABNF');
    expect(identityFromSeed('ada@example.org')).toEqual(identityFromSeed('ada@example.org'));
    expect(formatIdentity(identityFromSeed('ada@example.org '))).not.toBe(
      formatIdentity(identityFromSeed('ada@example.org')),
    );
  });

  it('gives every parameter, one style of each kind and the three colours', () => {
    for (const p of people.slice(0, 50)) {
      expect(Object.keys(p.values!).sort()).toEqual(IDENTITY_PARAMETERS.map((q) => q.id).sort());
      expect(Object.keys(p.styles!).sort()).toEqual(IDENTITY_CHOICES.map((c) => c.kind).sort());
      expect(Object.keys(p.colors!).sort()).toEqual(IDENTITY_COLORS.map((c) => c.slot).sort());
    }
  });

  it.each(IDENTITY_PARAMETERS.map((p) => [p.id, p] as const))('covers the range of %s across 1,000 seeds', (id, p) => {
    const v = values(id);
    const range = p.max - p.min;
    expect(Math.min(...v)).toBeLessThanOrEqual(p.min + 0.05 * range);
    expect(Math.max(...v)).toBeGreaterThanOrEqual(p.max - 0.05 * range);
    // spread over it, not only at the ends: at least 40 of its 63 steps used, and at most a tenth at either end
    expect(new Set(v).size).toBeGreaterThanOrEqual(40);
    expect(v.filter((x) => x === p.min || x === p.max).length).toBeLessThan(100);
  });

  it('gives every style and every palette colour across 1,000 seeds', () => {
    for (const c of IDENTITY_CHOICES) expect(new Set(people.map((p) => p.styles![c.kind]))).toEqual(new Set(c.options));
    for (const c of IDENTITY_COLORS) expect(new Set(people.map((p) => p.colors![c.slot]))).toEqual(new Set(c.palette));
  });

  it('draws skin tone independently of every shape parameter', () => {
    // |r| < 0.1 over 1,000 independent draws (the standard error is about 0.03).
    const skin = people.map((p) => IDENTITY_COLORS[0]!.palette.indexOf(p.colors!['skin']!));
    for (const p of IDENTITY_PARAMETERS) expect(Math.abs(correlation(skin, values(p.id))), p.id).toBeLessThan(0.1);
    for (const c of IDENTITY_CHOICES) {
      // each style about as likely on light as on deep skin: the mean tone index of its wearers near the overall one
      for (const option of c.options) {
        const tones = skin.filter((_, i) => people[i]!.styles![c.kind] === option);
        expect(Math.abs(mean(tones) - mean(skin)), `${c.kind}: ${option}`).toBeLessThan(1.5);
      }
    }
  });

  it('greys the hair with age, and only with age', () => {
    const greys = new Set(IDENTITY_COLORS[1]!.palette.slice(-4));
    const age = values('age');
    const greyAt = (lo: number, hi: number): number => {
      const group = people.filter((_, i) => age[i]! >= lo && age[i]! < hi);
      return group.filter((p) => greys.has(p.colors!['hair']!)).length / group.length;
    };
    expect(greyAt(0, 0.5)).toBe(0);
    expect(greyAt(0.85, 1.01)).toBeGreaterThan(0.7);
    expect(greyAt(0.5, 0.7)).toBeLessThan(greyAt(0.7, 0.85));
  });

  it('gives beards only sometimes, mostly to masculine faces, and glasses sometimes', () => {
    const bearded = people.filter((p) => p.styles!['beard'] !== 'none');
    expect(bearded.length / people.length).toBeGreaterThan(0.1);
    expect(bearded.length / people.length).toBeLessThan(0.35);
    // presentation leans the jaw and brows: the bearded are clearly on the masculine side
    const shaven = people.filter((p) => p.styles!['beard'] === 'none');
    for (const id of ['jaw', 'brow_thickness']) {
      expect(mean(bearded.map((p) => p.values![id]!)) - mean(shaven.map((p) => p.values![id]!)), id).toBeGreaterThan(
        0.2,
      );
    }
    const glasses = people.filter((p) => p.styles!['glasses'] !== 'none').length / people.length;
    expect(glasses).toBeGreaterThan(0.15);
    expect(glasses).toBeLessThan(0.5);
  });
});
