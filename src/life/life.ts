// Idle life for one face: spontaneous blinks, small gaze shifts (fixations joined by
// saccades) and breathing, as a pure function of a seed and a time. DOM-free (it runs in
// workers) and imports only the core's seeded random numbers (src/core/random.ts): the
// element, Grimace and the crowds turn a LifeSample into channel values. The figures and their sources are in
// docs/life.md.
//
// Each of the three streams is a renewal process (an event, then a random interval, then the
// next) drawn from its own PRNG. A stream keeps a cursor over its events; a time before the
// cursor restarts the stream from its seed, so a sample depends only on (settings, time),
// whatever order the times come in. Event times are whole milliseconds, so the schedule is
// the same on every platform (the random numbers are exact integer arithmetic).

import { hashSeed, Random } from '../core/random.js';

export { hashSeed };

/** What lives: each part on or off, and the seed that makes a face's life repeatable. */
export interface LifeSettings {
  readonly blink: boolean;
  readonly gaze: boolean;
  readonly breathe: boolean;
  readonly seed: string | number;
  /** Blinks per minute on average (default BLINK.ratePerMinute, the rate at rest). */
  readonly blinkRate?: number;
}

/**
 * One moment of life. blink: the AU45 value 0…1; gazeX/gazeY: offsets added to the face's gaze (−1…1, x to the page's
 * right, y up); breathe: the breathing phase −1 (breathed out) … 1 (in).
 */
export interface LifeSample {
  blink: number;
  gazeX: number;
  gazeY: number;
  breathe: number;
}

/** One face's life (createLife): its samples and its blinks, for its settings. */
export interface Life {
  readonly settings: LifeSettings;
  /**
   * Pure in (settings, timeMs): the same seed and time give the same sample; allocation-free. Times before 0 are time
   * 0.
   */
  sample(timeMs: number, out: LifeSample): LifeSample;
  /** The start times of the blinks in [fromMs, toMs), for `blink` events. */
  blinksBetween(fromMs: number, toMs: number): number[];
}

/** Spontaneous blinks (docs/life.md: the rate, the interval distribution, double blinks, the lid's movement). */
export const BLINK = {
  /** Blinks per minute at rest; in conversation about 26. */
  ratePerMinute: 17,
  /** The log-normal inter-blink interval's σ (of ln interval): a coefficient of variation of about 0.6. */
  intervalSigma: 0.55,
  /** No blink starts sooner than this after the one before (a double blink's pair aside). */
  minIntervalMs: 400,
  /** The share of blinks followed at once by a second one. */
  doubleShare: 0.08,
  /** A double blink's pause, from the end of the first to the start of the second. */
  doubleGapMs: [60, 180] as const,
  /** A blink's whole duration, closing and opening. */
  durationMs: [100, 150] as const,
  /** The closing phase's share of the duration: the lid falls faster than it rises. */
  closeShare: 0.4,
} as const;

/** Small idle gaze shifts: fixations joined by saccades (docs/life.md). */
export const GAZE = {
  /** Fixation durations, log-normal: the median and σ of ln duration. */
  fixationMedianMs: 900,
  fixationSigma: 0.5,
  /** The share of shifts that return to the face's own gaze (the centre) from an offset. */
  returnShare: 0.6,
  /** Offsets from the centre, in gaze units (1 = the extreme eye turn): the mean amplitude and the largest. */
  meanAmplitude: 0.07,
  maxAmplitude: 0.2,
  /** Vertical shifts are smaller than horizontal ones. */
  verticalScale: 0.6,
  /** The saccade's main sequence: duration = baseMs + msPerDegree × amplitude in degrees. */
  saccadeBaseMs: 21,
  saccadeMsPerDegree: 2.2,
  /** Degrees of eye rotation at gaze 1. */
  degreesAtFull: 40,
} as const;

/** Breathing at rest (docs/life.md). Each face draws its own rate in the range. */
export const BREATHE = {
  ratePerMinute: [12, 18] as const,
  /** Breath-to-breath variation of the period (coefficient of variation). */
  periodVariation: 0.2,
  /** The inhalation's share of a breath (inspiration : expiration about 1 : 1.5). */
  inhaleShare: 0.4,
} as const;

/** Blink events: the current blink's start and duration, and the next one's start. */
class Blinks {
  readonly #random: Random;
  readonly #medianMs: number;
  start = 0;
  duration = 0;
  next = 0;
  /** The start of the current blink, or of the double blink it is the second of: intervals run from there. */
  #pairStart = 0;
  /** `next` is the second blink of a double blink. */
  #secondNext = false;

  constructor(seed: number, ratePerMinute: number) {
    this.#random = new Random(seed);
    const meanMs = 60000 / ratePerMinute;
    this.#medianMs = meanMs / Math.exp((BLINK.intervalSigma * BLINK.intervalSigma) / 2);
    this.restart();
  }

  restart(): void {
    this.#random.reset();
    this.start = -1; // no blink yet
    this.duration = 0;
    this.#secondNext = false;
    // The first blink comes a part of an interval in, as if life had been going on before.
    this.next = Math.round(this.#interval() * this.#random.next());
  }

  /** Moves the cursor to the last blink starting at or before t (none yet: start −1). */
  seek(t: number): void {
    if (t < this.start) this.restart();
    while (this.next <= t) this.#advance();
  }

  #advance(): void {
    const r = this.#random;
    this.start = this.next;
    this.duration = Math.round(r.between(BLINK.durationMs[0], BLINK.durationMs[1]));
    if (this.#secondNext) {
      this.#secondNext = false;
    } else {
      this.#pairStart = this.start;
      this.#secondNext = r.next() < BLINK.doubleShare;
    }
    this.next = this.#secondNext
      ? this.start + this.duration + Math.round(r.between(BLINK.doubleGapMs[0], BLINK.doubleGapMs[1]))
      : Math.max(this.start + BLINK.minIntervalMs, this.#pairStart + Math.round(this.#interval()));
  }

  #interval(): number {
    return this.#random.logNormal(this.#medianMs, BLINK.intervalSigma);
  }

  /**
   * The lid at t (0 open … 1 closed), for t in the current blink or after it, written into out (a number returned from
   * a call that is not inlined would be boxed).
   */
  write(t: number, out: LifeSample): void {
    const p = (t - this.start) / this.duration;
    const c = BLINK.closeShare;
    if (p >= 0 && p < 1) out.blink = p < c ? smooth(p / c) : 1 - smooth((p - c) / (1 - c));
  }
}

/** Fixations: the current one's saccade (start, duration, from → to) and the next one's start. */
class Fixations {
  readonly #random: Random;
  start = 0;
  duration = 0;
  next = 0;
  fromX = 0;
  fromY = 0;
  toX = 0;
  toY = 0;

  constructor(seed: number) {
    this.#random = new Random(seed);
    this.restart();
  }

  restart(): void {
    this.#random.reset();
    this.start = this.duration = this.fromX = this.fromY = this.toX = this.toY = 0;
    this.next = Math.round(this.#random.next() * GAZE.fixationMedianMs);
  }

  seek(t: number): void {
    if (t < this.start) this.restart();
    while (this.next <= t) this.#advance();
  }

  #advance(): void {
    const r = this.#random;
    this.fromX = this.toX;
    this.fromY = this.toY;
    const away = this.toX !== 0 || this.toY !== 0;
    if (away && r.next() < GAZE.returnShare) {
      this.toX = this.toY = 0;
    } else {
      const amplitude = Math.min(GAZE.maxAmplitude, -GAZE.meanAmplitude * Math.log(1 - r.next()));
      const angle = 2 * Math.PI * r.next();
      this.toX = amplitude * Math.cos(angle);
      this.toY = amplitude * Math.sin(angle) * GAZE.verticalScale;
    }
    const degrees = Math.hypot(this.toX - this.fromX, this.toY - this.fromY) * GAZE.degreesAtFull;
    this.start = this.next;
    this.duration = Math.round(GAZE.saccadeBaseMs + GAZE.saccadeMsPerDegree * degrees);
    this.next = this.start + this.duration + Math.round(r.logNormal(GAZE.fixationMedianMs, GAZE.fixationSigma));
  }

  /** The eyes' offset at t, written into out. */
  write(t: number, out: LifeSample): void {
    const p = this.duration > 0 ? Math.min(1, (t - this.start) / this.duration) : 1;
    const s = smooth(p);
    out.gazeX = this.fromX + (this.toX - this.fromX) * s;
    out.gazeY = this.fromY + (this.toY - this.fromY) * s;
  }
}

/** Breaths: the current one's start and period, and the face's own mean period. */
class Breaths {
  readonly #random: Random;
  readonly #periodMs: number;
  start = 0;
  period = 1;

  constructor(seed: number) {
    this.#random = new Random(seed);
    const [lo, hi] = BREATHE.ratePerMinute;
    this.#periodMs = 60000 / this.#random.between(lo, hi);
    this.restart();
  }

  restart(): void {
    this.#random.reset();
    this.#random.next(); // the rate's draw
    this.period = this.#draw();
    this.start = -Math.round(this.period * this.#random.next()); // life starts mid-breath
  }

  seek(t: number): void {
    if (t < this.start) this.restart();
    while (this.start + this.period <= t) {
      this.start += this.period;
      this.period = this.#draw();
    }
  }

  #draw(): number {
    return Math.max(1000, Math.round(this.#periodMs * (1 + BREATHE.periodVariation * this.#random.normal())));
  }

  write(t: number, out: LifeSample): void {
    const p = (t - this.start) / this.period;
    const i = BREATHE.inhaleShare;
    out.breathe = p < i ? -Math.cos((Math.PI * p) / i) : Math.cos((Math.PI * (p - i)) / (1 - i));
  }
}

/** Hermite smoothstep: 0 → 1 with zero speed at both ends. */
function smooth(p: number): number {
  return p <= 0 ? 0 : p >= 1 ? 1 : p * p * (3 - 2 * p);
}

/** A face's life for its settings (copied). The three streams have seeds of their own, derived from the one seed. */
export function createLife(settings: LifeSettings): Life {
  const own: LifeSettings = { ...settings };
  const rate = own.blinkRate ?? BLINK.ratePerMinute;
  if (!(typeof rate === 'number' && rate > 0 && rate <= 120))
    throw new TypeError(`blinkRate: ${String(rate)} — blinks per minute, more than 0 and at most 120`);
  const base = hashSeed(own.seed);
  const blinks = new Blinks(stream(base, 1), rate);
  const probe = new Blinks(stream(base, 1), rate); // blinksBetween's cursor, so sample's stays where it is
  const fixations = new Fixations(stream(base, 2));
  const breaths = new Breaths(stream(base, 3));
  return {
    settings: own,
    sample(timeMs, out) {
      const t = timeMs > 0 ? timeMs : 0;
      out.blink = out.gazeX = out.gazeY = out.breathe = 0;
      if (own.blink) {
        blinks.seek(t);
        blinks.write(t, out);
      }
      if (own.gaze) {
        fixations.seek(t);
        fixations.write(t, out);
      }
      if (own.breathe) {
        breaths.seek(t);
        breaths.write(t, out);
      }
      return out;
    },
    blinksBetween(fromMs, toMs) {
      const starts: number[] = [];
      if (!own.blink || !(toMs > fromMs)) return starts;
      const from = Math.max(0, fromMs);
      probe.seek(from);
      if (probe.start >= from && probe.start < toMs) starts.push(probe.start);
      while (probe.next < toMs) {
        probe.seek(probe.next);
        if (probe.start >= from) starts.push(probe.start);
      }
      return starts;
    },
  };
}

/** A stream's seed from the face's: the finaliser over the seed and the stream's number. */
function stream(base: number, n: number): number {
  let z = (base ^ Math.imul(n, 0x9e3779b9)) | 0;
  z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
  z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
  return (z ^ (z >>> 16)) >>> 0;
}
