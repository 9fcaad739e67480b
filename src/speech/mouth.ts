// The coarticulation sampler: the 15 viseme weights (VISEMES order) at a time of a timeline.
//
// Each cue owns a segment of time, from a boundary a little before its own time to the boundary
// before the next cue; silence owns the time before the first segment and after the last. The
// weights at t are the segments' shares of a raised-cosine (Hann) window of half-width `smoothing`
// centred on t, scaled by each viseme's dominance and normalised to sum 1: the weighted average of
// targets under dominance functions of Cohen & Massaro (1993, "Modeling coarticulation in
// synthetic visual speech"), with a window of compact support, so a shape rises before its cue,
// holds through a long segment, fades into the next, and neighbours blend. The boundary sits
// `anticipation` before a cue (at most half the gap to the previous one), so a cue's shape peaks
// at its time at any rate: the lips lead the sound, as they do in speech. DOM-free; `sample`
// allocates nothing.
import { checkArray } from '../core/check.js';
import { VISEMES, visemeIndex, type Viseme } from '../facedata/visemes.js';
import type { Timeline } from './timeline.js';

/** The sampler's time constants, in seconds. */
export interface MouthOptions {
  /** Half-width of the blending window: a transition takes twice this. Default 0.07. */
  readonly smoothing?: number;
  /** How far before its cue a segment begins (at most half the gap to the previous cue). Default 0.05. */
  readonly anticipation?: number;
  /** How long the last cue holds when it is not sil, before silence. Default 0.12. */
  readonly tail?: number;
}

/** The sampler createMouth makes. */
export interface Mouth {
  /** The 15 weights (VISEMES order, summing to 1) at `t` seconds into `timeline`, written into `out`. */
  sample(timeline: Timeline, t: number, out: Float64Array): Float64Array;
  /** The time after which the mouth is closed (sil = 1): nothing of the timeline shows any more. */
  end(timeline: Timeline): number;
  /** The time before which the mouth is closed: the first shape starts to rise here (may be < 0). */
  start(timeline: Timeline): number;
}

/** The defaults of MouthOptions. */
export const MOUTH_DEFAULTS: Required<MouthOptions> = Object.freeze({
  smoothing: 0.07,
  anticipation: 0.05,
  tail: 0.12,
});

/**
 * How strongly a viseme holds its shape against its neighbours (Cohen–Massaro's dominance): the
 * lip closure of p, b, m and the lip–teeth contact of f, v must show even in fast speech; every
 * other viseme 1.
 */
export const DOMINANCE: Readonly<Partial<Record<Viseme, number>>> = Object.freeze({ PP: 1.5, FF: 1.3 });

const SIL = visemeIndex('sil');
const ALPHA = Float64Array.from(VISEMES, (v) => DOMINANCE[v] ?? 1);

/** Makes a sampler with the given time constants (seconds; defaults MOUTH_DEFAULTS). */
export function createMouth(options: MouthOptions = {}): Mouth {
  const h = positive(options.smoothing, MOUTH_DEFAULTS.smoothing, 'smoothing');
  const lead = positive(options.anticipation, MOUTH_DEFAULTS.anticipation, 'anticipation');
  const tail = positive(options.tail, MOUTH_DEFAULTS.tail, 'tail');

  /** The share of the window at t that lies before x: the raised cosine's integral. */
  const before = (x: number, t: number): number => {
    const u = (x - t) / h;
    return u <= -1 ? 0 : u >= 1 ? 1 : (u + 1) / 2 + Math.sin(Math.PI * u) / (2 * Math.PI);
  };
  /** The boundary where cue i's segment begins (i = length: where the last one ends). */
  const boundary = (timeline: Timeline, i: number): number => {
    if (i === timeline.length) return timeline[i - 1]!.time + (timeline[i - 1]!.viseme === 'sil' ? 0 : tail);
    const t = timeline[i]!.time;
    return i === 0 ? t - lead : t - Math.min(lead, (t - timeline[i - 1]!.time) / 2);
  };

  return {
    sample(timeline, t, out) {
      checkArray(
        'mouth.sample(timeline, t, out)',
        'out',
        out,
        VISEMES.length,
        'one weight per viseme, in VISEMES order',
      );
      out.fill(0);
      const n = timeline.length;
      if (n === 0 || !(t > boundary(timeline, 0) - h && t < boundary(timeline, n) + h)) {
        out[SIL] = 1;
        return out;
      }
      // The first cue whose segment can reach into the window: segments end at or before the next cue.
      let lo = 0,
        hi = n;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (timeline[mid]!.time > t - h) hi = mid;
        else lo = mid + 1;
      }
      let i = Math.max(0, lo - 1);
      let a = boundary(timeline, i);
      // silence before the first segment and after the last
      let total = before(boundary(timeline, 0), t) + 1 - before(boundary(timeline, n), t);
      out[SIL] = total;
      for (; i < n && a < t + h; i++) {
        const b = boundary(timeline, i + 1);
        const share = before(b, t) - before(a, t);
        if (share > 0) {
          const k = visemeIndex(timeline[i]!.viseme);
          const w = share * ALPHA[k]!;
          out[k]! += w;
          total += w;
        }
        a = b;
      }
      for (let k = 0; k < out.length; k++) out[k]! /= total;
      return out;
    },
    end: (timeline) => (timeline.length ? boundary(timeline, timeline.length) + h : -Infinity),
    start: (timeline) => (timeline.length ? boundary(timeline, 0) - h : Infinity),
  };
}

function positive(v: number | undefined, fallback: number, name: string): number {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !(v > 0) || v === Infinity) {
    throw new RangeError(`createMouth(options): options.${name} must be a number of seconds > 0, not ${String(v)}`);
  }
  return v;
}
