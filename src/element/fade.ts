// A fade between two sets of muscle tensions, eased out: y = 1 − (1 − x)². Pure numbers.

/** Ease-out: fast at first, slowing into the target. easeOut(0) = 0, easeOut(1) = 1. */
export function easeOut(x: number): number {
  const u = 1 - x;
  return 1 - u * u;
}

export class TensionFade {
  readonly from: Float64Array;
  readonly to: Float64Array;
  start = 0;
  /** Milliseconds. */
  duration = 0;

  constructor(size: number) {
    this.from = new Float64Array(size);
    this.to = new Float64Array(size);
  }

  /** Starts a fade from `from` to `to`, beginning at `start` (ms) and lasting `duration` ms (> 0). */
  begin(from: ArrayLike<number>, to: ArrayLike<number>, start: number, duration: number): void {
    this.from.set(from);
    this.to.set(to);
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
    const e = easeOut(x > 0 ? x : 0);
    const { from, to } = this;
    for (let i = 0; i < out.length; i++) out[i] = from[i]! + (to[i]! - from[i]!) * e;
    return false;
  }
}
