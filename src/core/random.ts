// Seeded random numbers that are the same on every platform: integer arithmetic only (Math.imul),
// so a seed gives the same stream in every browser, Node and worker. Idle life and the identity
// generator draw from it.

/** A string seed (or a number, as its decimal string) → 32 bits: FNV-1a over the UTF-16 code units. */
export function hashSeed(seed: string | number): number {
  const text = String(seed);
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return h >>> 0;
}

/**
 * A small PRNG: a Weyl sequence (step 0x9e3779b9) through MurmurHash3's 32-bit finaliser.
 * Integer arithmetic only, so every platform gives the same numbers.
 */
export class Random {
  #seed: number;
  #state = 0;
  constructor(seed: number) {
    this.#seed = seed >>> 0;
    this.reset();
  }
  reset(): void {
    this.#state = this.#seed;
  }
  /** A uniform number in [0, 1). */
  next(): number {
    this.#state = (this.#state + 0x9e3779b9) | 0;
    let z = this.#state;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
    return ((z ^ (z >>> 16)) >>> 0) / 4294967296;
  }
  /** A standard normal deviate, approximated by the sum of four uniforms (Irwin–Hall; bounded at ±3.46). */
  normal(): number {
    return (this.next() + this.next() + this.next() + this.next() - 2) * SQRT3;
  }
  /** A log-normal deviate with the given median and σ of its logarithm. */
  logNormal(median: number, sigma: number): number {
    return median * Math.exp(sigma * this.normal());
  }
  between(lo: number, hi: number): number {
    return lo + (hi - lo) * this.next();
  }
}

const SQRT3 = Math.sqrt(3);
