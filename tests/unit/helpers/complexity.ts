// Measuring how a function's time grows with its input, for tests/unit/complexity-api.test.ts:
// the time at ×64 of a base size against ×8 (best of a few repetitions each). Linear work gives
// a ratio near 8 (up to about 15 where the larger input no longer fits a cache, or makes more
// garbage), quadratic near 64; the tests allow 8 × 2.5 = 20.

export const SCALES = [1, 8, 64] as const;
export const LIMIT = 8 * 2.5;

/**
 * The clock, in ms. (Not the process's CPU time, process.cpuUsage: it often does not move over
 * a batch of calls well under a millisecond. The best of several batches leaves out most of
 * what other processes cost, and a ratio over the limit is measured again.)
 */
const now = (): number => performance.now();

/** One call's time in ms: the best of `reps` batches, each repeating the call for about 0.5 ms so that tiny times are measurable. */
function bestTime(call: () => void, reps: number): number {
  const t0 = now();
  call();
  const once = now() - t0;
  // A call that takes long is run once more only (a collection of garbage may have slowed the first).
  if (once > 100) {
    const s = now();
    call();
    return Math.min(once, now() - s);
  }
  const count = Math.max(1, Math.min(10_000, Math.ceil(0.5 / Math.max(once, 1e-4))));
  let best = once;
  for (let r = 0; r < reps; r++) {
    const s = now();
    for (let i = 0; i < count; i++) call();
    best = Math.min(best, (now() - s) / count);
  }
  return best;
}

export interface Growth {
  /** ms per call at ×1, ×8, ×64 of the base size. */
  readonly times: readonly number[];
  /** times at ×64 / times at ×8. */
  readonly ratio: number;
}

/**
 * How `run(make(n))` grows with n = base × 1, 8, 64. `run` may throw (malformed input is often
 * refused with an error): that is part of what it costs. Inputs are built before timing; ×1
 * runs first and warms the code up. A ratio over the limit is measured up to twice more, with
 * three times the repetitions (a collection of garbage, or another process, can slow a
 * measurement): only one that stays over it counts. A quadratic case stays over it every time.
 */
export function growth(make: (n: number) => string, run: (input: string) => unknown, base: number, reps = 3): Growth {
  const inputs = SCALES.map((k) => make(base * k));
  const call = (input: string) => (): void => {
    try {
      run(input);
    } catch {
      // refused: fine, the time counts
    }
  };
  const measure = (r: number): number[] => inputs.map((input) => bestTime(call(input), r));
  let times = measure(reps);
  for (let round = 0; round < 2 && !(times[2]! / times[1]! < LIMIT) && times[2]! < 200; round++) {
    const again = measure(3 * reps);
    times = times.map((t, i) => Math.min(t, again[i]!));
  }
  return { times, ratio: times[2]! / times[1]! };
}

/** A run of one string, between a prefix and a suffix: `chars` repeated to about n characters. */
export function runOf(chars: string, prefix = '', suffix = ''): (n: number) => string {
  return (n) => prefix + chars.repeat(Math.max(1, Math.floor(n / chars.length))) + suffix;
}
