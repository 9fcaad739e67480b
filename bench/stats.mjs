// Repeated rounds → median, p95, min–max: one number from a noisy machine tells little.
export function summarize(samples) {
  const s = [...samples].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { median: q(0.5), p95: q(0.95), min: s[0], max: s[s.length - 1], rounds: s.length };
}

/** Times fn over `rounds` rounds of `iterations` calls; returns per-call figures in `unit`. */
export function timeRounds(fn, { rounds = 15, iterations = 1, unit = 'ms', warmup = 2 } = {}) {
  const scale = unit === 'µs' ? 1000 : 1;
  for (let i = 0; i < warmup; i++) for (let k = 0; k < iterations; k++) fn(k);
  const samples = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = performance.now();
    for (let k = 0; k < iterations; k++) fn(k);
    samples.push(((performance.now() - t0) / iterations) * scale);
  }
  return { unit, ...summarize(samples) };
}

/** timeRounds for an async fn (awaited one call at a time). */
export async function timeRoundsAsync(fn, { rounds = 15, iterations = 1, unit = 'ms', warmup = 2 } = {}) {
  const scale = unit === 'µs' ? 1000 : 1;
  for (let i = 0; i < warmup; i++) for (let k = 0; k < iterations; k++) await fn(k);
  const samples = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = performance.now();
    for (let k = 0; k < iterations; k++) await fn(r * iterations + k);
    samples.push(((performance.now() - t0) / iterations) * scale);
  }
  return { unit, ...summarize(samples) };
}

export function formatRow(name, r) {
  const f = (v) => (v >= 100 ? v.toFixed(0) : v >= 10 ? v.toFixed(1) : v.toFixed(2));
  return `${name.padEnd(58)} ${f(r.median).padStart(8)} ${f(r.p95).padStart(8)}   ${(f(r.min) + '–' + f(r.max)).padStart(15)} ${r.unit}`;
}
