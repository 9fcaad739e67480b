// Measuring how a function's cost grows with its input, for tests/unit/complexity-api.test.ts:
// the cost at ×64 of a base size against ×8. Linear work gives a ratio near 8 (up to about 18
// where the larger input no longer fits a cache, or makes more garbage, on a machine whose two
// cores other processes hold), quadratic near 64; the tests allow 8 × 3.5 = 28, under half of
// what a quadratic case shows.
//
// The cost is this process's CPU time, not the clock's: on a busy machine the clock also counts
// the time other processes held the core, which grows with a batch's length and so with the
// input. Sizes are measured in interleaved rounds (×8, ×64, ×64, ×8, …) and each keeps its best
// round, so a collection of garbage or a cache another process emptied counts in neither.

export const SCALES = [1, 8, 64] as const;
export const LIMIT = 8 * 3.5;

const cpuMs = (): number => {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
};

/** The smallest step the CPU clock takes here, in ms (microseconds on Linux; coarser elsewhere). */
const CPU_STEP = ((): number => {
  let step = Infinity;
  for (let i = 0; i < 5; i++) {
    const a = cpuMs();
    let b = a;
    while (b === a) b = cpuMs();
    step = Math.min(step, b - a);
  }
  return step;
})();

/** A batch lasts at least this much CPU time, so that the clock's step is under 1 % of it. */
const BATCH_MS = Math.max(1, 100 * CPU_STEP);

/** How many calls make a batch of about BATCH_MS. */
function batchSize(call: () => void): number {
  const t0 = cpuMs();
  call();
  let once = cpuMs() - t0;
  if (once === 0) {
    // Under the clock's step: time a few calls together.
    let n = 1;
    while (once < BATCH_MS && n < 1e6) {
      n *= 4;
      const s = cpuMs();
      for (let i = 0; i < n; i++) call();
      once = (cpuMs() - s) / n;
      if (once * n >= BATCH_MS) break;
    }
  }
  return Math.max(1, Math.min(1_000_000, Math.ceil(BATCH_MS / Math.max(once, 1e-6))));
}

/**
 * One batch's CPU time per call, in ms. A batch the CPU clock did not see advance (a call
 * refused in nanoseconds, a clock that steps coarsely) is run again, longer: a zero would make
 * the ratio infinite.
 */
function batch(call: () => void, count: number): number {
  for (let n = count; ; n *= 4) {
    const s = cpuMs();
    for (let i = 0; i < n; i++) call();
    const spent = cpuMs() - s;
    if (spent > 0 || n >= 1e8) return spent / n;
  }
}

export interface Growth {
  /** CPU ms per call at ×1, ×8, ×64 of the base size (the best round of each). */
  readonly times: readonly number[];
  /** times at ×64 / times at ×8. */
  readonly ratio: number;
}

/**
 * How `run(make(n))` grows with n = base × 1, 8, 64. `run` may throw (malformed input is often
 * refused with an error): that is part of what it costs. Inputs are built before timing; ×1
 * runs first and warms the code up. A ratio over the limit is measured again, twice at most,
 * with twice the rounds: only one that stays over it counts. A quadratic case stays over every time.
 */
export function growth(make: (n: number) => string, run: (input: string) => unknown, base: number, rounds = 5): Growth {
  const inputs = SCALES.map((k) => make(base * k));
  const calls = inputs.map((input) => (): void => {
    try {
      run(input);
    } catch {
      // refused: fine, the time counts
    }
  });
  const counts = calls.map(batchSize);
  const best = [Infinity, Infinity, Infinity];
  best[0] = batch(calls[0]!, counts[0]!);
  const measure = (r: number): void => {
    for (let i = 0; i < r; i++) {
      for (const k of i % 2 ? [2, 1] : [1, 2]) best[k] = Math.min(best[k]!, batch(calls[k]!, counts[k]!));
    }
  };
  measure(rounds);
  for (let again = 0; again < 2 && !(best[2]! / best[1]! < LIMIT); again++) measure(2 * rounds);
  return { times: best, ratio: best[2]! / best[1]! };
}

/** A run of one string, between a prefix and a suffix: `chars` repeated to about n characters. */
export function runOf(chars: string, prefix = '', suffix = ''): (n: number) => string {
  return (n) => prefix + chars.repeat(Math.max(1, Math.floor(n / chars.length))) + suffix;
}

/**
 * `object` behind a proxy that counts what is done to it (property reads, key listings, checks
 * of a key, each key a listing returns): a count of the work a function does on an object it
 * is given, free of the engine's own costs (V8 lists the keys of a large object in n log n).
 */
export function counted<T extends object>(object: T): { readonly proxy: T; readonly count: () => number } {
  let n = 0;
  const proxy = new Proxy(object, {
    get(target, key, receiver) {
      n++;
      return Reflect.get(target, key, receiver);
    },
    has(target, key) {
      n++;
      return Reflect.has(target, key);
    },
    ownKeys(target) {
      const keys = Reflect.ownKeys(target);
      n += 1 + keys.length;
      return keys;
    },
    getOwnPropertyDescriptor(target, key) {
      n++;
      return Reflect.getOwnPropertyDescriptor(target, key);
    },
  });
  return { proxy, count: () => n };
}
