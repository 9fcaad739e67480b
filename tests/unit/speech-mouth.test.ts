// The coarticulation sampler (src/speech/mouth.ts): smooth (no jump between samples 1 ms apart),
// each cue's viseme dominating at its time, every cue still reaching 0.7 at 15 cues per second,
// weights summing to 1, and a closed mouth before the start and after the end.
import { describe, expect, it } from 'vitest';
import { createMouth, MOUTH_DEFAULTS } from '../../src/speech/mouth.js';
import type { Timeline, VisemeCue } from '../../src/speech/timeline.js';
import { VISEMES, visemeIndex, type Viseme } from '../../src/facedata/visemes.js';

const SIL = visemeIndex('sil');
const SPOKEN = VISEMES.filter((v) => v !== 'sil');

/** A seeded generator (mulberry32), so a failure can be replayed. */
function random(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let x = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    x = (x + Math.imul(x ^ (x >>> 7), 61 | x)) ^ x;
    return ((x ^ (x >>> 14)) >>> 0) / 4294967296;
  };
}

/** `count` cues, no viseme twice in a row, gaps drawn from `gap()`, ending in sil. */
function timeline(count: number, gap: () => number, pick: () => number): Timeline {
  const cues: VisemeCue[] = [];
  let time = 0.3,
    last: Viseme = 'sil';
  for (let i = 0; i < count; i++) {
    let v: Viseme;
    do v = SPOKEN[Math.floor(pick() * SPOKEN.length)]!;
    while (v === last);
    cues.push({ time, viseme: v });
    last = v;
    time += gap();
  }
  cues.push({ time, viseme: 'sil' });
  return cues;
}

const argmax = (w: Float64Array): number => w.indexOf(Math.max(...w));

describe('createMouth().sample', () => {
  const mouth = createMouth();
  const out = new Float64Array(VISEMES.length);

  it('writes 15 weights in [0, 1] that sum to 1, into the array it was given', () => {
    const rnd = random(1);
    const t = timeline(40, () => 0.03 + rnd() * 0.2, rnd);
    for (let s = -0.5; s < 10; s += 0.0037) {
      expect(mouth.sample(t, s, out)).toBe(out);
      expect(out.every((w) => w >= 0 && w <= 1)).toBe(true);
      expect(out.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
    }
  });

  it('moves smoothly: no weight changes by more than 0.02 between samples 1 ms apart', () => {
    // the window's steepest slope is 1/smoothing per second (0.0143 per ms); 0.02 leaves room for dominance
    for (const seed of [2, 3, 4]) {
      const rnd = random(seed);
      // gaps from 0 (two cues at once) to 0.3 s, as services give them
      const t = timeline(60, () => (rnd() < 0.1 ? 0 : 0.02 + rnd() * 0.28), rnd);
      const prev = new Float64Array(VISEMES.length);
      mouth.sample(t, -0.3, prev);
      let jump = 0;
      for (let ms = -299; ms < 12_000; ms++) {
        mouth.sample(t, ms / 1000, out);
        for (let k = 0; k < out.length; k++) jump = Math.max(jump, Math.abs(out[k]! - prev[k]!));
        prev.set(out);
      }
      expect(jump).toBeGreaterThan(0.005);
      expect(jump).toBeLessThan(0.02);
    }
  });

  it('at each cue’s time its viseme has the largest weight, at any rate from 4 to 20 cues per second', () => {
    for (const rate of [4, 8, 12, 15, 20]) {
      const rnd = random(rate);
      const t = timeline(50, () => 1 / rate, rnd);
      for (const cue of t.slice(0, -1)) {
        mouth.sample(t, cue.time, out);
        expect(VISEMES[argmax(out)], `${cue.viseme} at ${cue.time} (${rate}/s)`).toBe(cue.viseme);
      }
    }
  });

  it('at each cue’s time its viseme dominates in irregular speech too (gaps 40–250 ms)', () => {
    const rnd = random(7);
    const t = timeline(200, () => 0.04 + rnd() * 0.21, rnd);
    for (const cue of t.slice(0, -1)) {
      mouth.sample(t, cue.time, out);
      expect(VISEMES[argmax(out)], `${cue.viseme} at ${cue.time}`).toBe(cue.viseme);
    }
  });

  it('at 15 cues per second every cue reaches at least 0.7 of its shape (docs/speech.md)', () => {
    for (const seed of [11, 12, 13]) {
      const rnd = random(seed);
      const t = timeline(90, () => 1 / 15, rnd);
      let least = 1;
      for (const cue of t.slice(0, -1))
        least = Math.min(least, mouth.sample(t, cue.time, out)[visemeIndex(cue.viseme)]!);
      expect(least).toBeGreaterThanOrEqual(0.7);
    }
    // between two bilabials, which dominate, the weakest case
    const pap: Timeline = [0, 1, 2, 3, 4].map((i) => ({ time: 0.2 + i / 15, viseme: i % 2 ? 'aa' : 'PP' }));
    expect(mouth.sample(pap, pap[1]!.time, out)[visemeIndex('aa')]).toBeGreaterThanOrEqual(0.7);
  });

  it('holds a long segment’s shape fully, and blends where two cues meet', () => {
    const t: Timeline = [
      { time: 0.2, viseme: 'aa' },
      { time: 1.2, viseme: 'oh' },
      { time: 2.2, viseme: 'sil' },
    ];
    expect(mouth.sample(t, 0.7, out)[visemeIndex('aa')]).toBe(1);
    mouth.sample(t, 1.2 - MOUTH_DEFAULTS.anticipation, out);
    expect(out[visemeIndex('aa')]).toBeCloseTo(0.5, 10);
    expect(out[visemeIndex('oh')]).toBeCloseTo(0.5, 10);
    // the shape rises before its cue and is still fading after the next one
    expect(mouth.sample(t, 1.2 - 0.09, out)[visemeIndex('oh')]).toBeGreaterThan(0);
    expect(mouth.sample(t, 1.2 + 0.01, out)[visemeIndex('aa')]).toBeGreaterThan(0);
  });

  it('is closed (sil 1, the rest 0) before start() and after end(), and for an empty timeline', () => {
    const t: Timeline = [
      { time: 0.3, viseme: 'PP' },
      { time: 0.4, viseme: 'aa' },
    ];
    const closed = (w: Float64Array): boolean => w[SIL] === 1 && w.every((x, k) => k === SIL || x === 0);
    expect(closed(mouth.sample(t, mouth.start(t), out))).toBe(true);
    expect(closed(mouth.sample(t, mouth.start(t) + 0.005, out))).toBe(false);
    expect(closed(mouth.sample(t, mouth.end(t) - 0.005, out))).toBe(false);
    expect(closed(mouth.sample(t, mouth.end(t), out))).toBe(true);
    expect(closed(mouth.sample(t, 99, out))).toBe(true);
    expect(closed(mouth.sample(t, -1, out))).toBe(true);
    expect(closed(mouth.sample([], 0.1, out))).toBe(true);
    // a last cue that is not sil holds for `tail`, then closes
    expect(mouth.end(t)).toBeCloseTo(0.4 + MOUTH_DEFAULTS.tail + MOUTH_DEFAULTS.smoothing, 12);
    expect(mouth.end([...t, { time: 0.6, viseme: 'sil' }])).toBeCloseTo(0.6 + MOUTH_DEFAULTS.smoothing, 12);
    expect(mouth.start(t)).toBeCloseTo(0.3 - MOUTH_DEFAULTS.anticipation - MOUTH_DEFAULTS.smoothing, 12);
  });

  it('takes other time constants, and refuses a wrong one or a wrong output array', () => {
    const slow = createMouth({ smoothing: 0.2 });
    const t: Timeline = [
      { time: 0.5, viseme: 'ou' },
      { time: 0.6, viseme: 'sil' },
    ];
    expect(slow.sample(t, 0.3, out)[visemeIndex('ou')]).toBeGreaterThan(0);
    expect(mouth.sample(t, 0.3, out)[visemeIndex('ou')]).toBe(0);
    expect(() => createMouth({ smoothing: 0 })).toThrow(RangeError);
    expect(() => createMouth({ tail: Number.NaN })).toThrow('options.tail must be a number of seconds > 0, not NaN');
    expect(() => mouth.sample(t, 0, new Float64Array(14))).toThrow(TypeError);
  });
});
