// A fade between two sets of muscle tensions, eased out: y = 1 − (1 − x)². Pure numbers.
import { describe, fail } from '../core/check.js';

/** Ease-out: fast at first, slowing into the target. easeOut(0) = 0, easeOut(1) = 1. */
export function easeOut(x: number): number {
  if (typeof x !== 'number') fail('easeOut(x)', 'x', 'a number from 0 to 1', x);
  return ease(x);
}

/** easeOut, unchecked: what a fade runs every frame. */
function ease(x: number): number {
  const u = 1 - x;
  return 1 - u * u;
}

/**
 * How far a fade of `duration` ms begun at `start` has come at `now`, eased out: 0…1, and 1 once over (or with no
 * duration).
 */
export function fadeProgress(now: number, start: number, duration: number): number {
  const x = duration > 0 ? (now - start) / duration : 1;
  return x >= 1 ? 1 : ease(x > 0 ? x : 0);
}

/** A fade of muscle tensions; times in milliseconds. */
export class TensionFade {
  readonly from: Float64Array;
  readonly to: Float64Array;
  start = 0;
  duration = 0;

  constructor(size: number) {
    this.from = new Float64Array(size);
    this.to = new Float64Array(size);
  }

  /** Starts a fade from `from` to `to` (which may be this fade's own `to`), at `start`, lasting `duration` (> 0). */
  begin(from: ArrayLike<number>, to: ArrayLike<number>, start: number, duration: number): void {
    this.from.set(from);
    if (to !== this.to) this.to.set(to);
    this.start = start;
    this.duration = duration;
  }

  /** Writes the tensions at time `now` into `out`; true when the fade has arrived (`out` is then exactly `to`). */
  step(now: number, out: Float64Array): boolean {
    const x = (now - this.start) / this.duration;
    if (!(x < 1)) {
      out.set(this.to);
      return true;
    }
    const e = ease(x > 0 ? x : 0);
    const { from, to } = this;
    for (let i = 0; i < out.length; i++) out[i] = from[i]! + (to[i]! - from[i]!) * e;
    return false;
  }
}

/**
 * The longest fade, in seconds. A fade is a morph from one expression to the next: the 2009
 * component's were fractions of a second, the demo's slider ends at 3 s, and well before a
 * minute a change of expression no longer reads as one (each frame would move the face by less
 * than a thousandth of the way). A slower drift is a chain of fades, started from `emotionset`.
 * The bound is what guarantees that a face leaves the animation loop: a minute after the last
 * call at most (without it, `fade="1e305"` would keep it there for good).
 */
export const MAX_FADE_SECONDS = 60;

/** What a fade time must be, for the messages of every check of one (see isFadeTime). */
export const FADE_TIME_RULE = `the fade time must be a number of seconds from 0 to ${MAX_FADE_SECONDS}`;

/**
 * The one rule for fade times, in seconds: the `fade` attribute (parseFadeTime), setEmotion's
 * fadeTime and every other fading call of Grimace (fadeMs, which converts to the milliseconds
 * FaceState takes) and FaceState all check with it, so they accept and refuse exactly the same values: 0 to
 * MAX_FADE_SECONDS,
 * both included (NaN, Infinity and non-numbers are refused).
 */
export function isFadeTime(seconds: unknown): seconds is number {
  return typeof seconds === 'number' && seconds >= 0 && seconds <= MAX_FADE_SECONDS;
}

let reducedMotionQuery: MediaQueryList | null | undefined;

function prefersReducedMotion(): boolean {
  if (reducedMotionQuery === undefined) {
    reducedMotionQuery =
      typeof globalThis.matchMedia === 'function' ? globalThis.matchMedia('(prefers-reduced-motion: reduce)') : null;
  }
  return reducedMotionQuery?.matches ?? false;
}

/**
 * A fade time in seconds, checked by the rule the `fade` attribute follows too (fade.ts
 * isFadeTime: 0 to MAX_FADE_SECONDS), as the milliseconds to fade (none with prefers-reduced-motion).
 */
export function fadeMs(v: unknown): number {
  if (!isFadeTime(v)) throw new TypeError(`fadeTime: ${describe(v)} — ${FADE_TIME_RULE}`);
  return prefersReducedMotion() ? 0 : v * 1000;
}
