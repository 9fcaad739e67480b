// The load run behind the load test and the bench: `participants` simulated participants at
// once over loopback, each answering `answers` trials in turn, against a server in another
// process; then every acknowledged answer is looked for among those the server has stored.
import { percentile, simulateCrowd } from './simulate.js';

export interface LoadResult {
  readonly participants: number;
  readonly answers: number;
  readonly stored: number;
  readonly seconds: number;
  readonly p50: number;
  readonly p95: number;
  readonly p99: number;
  readonly max: number;
}

/** `storedIds` lists the answer ids the server has stored (cli-server.ts's storedAnswerIds). */
export async function runLoad(
  base: string,
  participants: number,
  answers: number,
  storedIds: () => Promise<string[]>,
  seed = 1,
  thinkMs: readonly [number, number] = [0, 0],
): Promise<LoadResult> {
  const t0 = performance.now();
  const results = await simulateCrowd(base, participants, answers, seed, thinkMs);
  const seconds = (performance.now() - t0) / 1000;
  const latencies = results.flatMap((r) => r.latencies);
  const acknowledged = results.flatMap((r) => r.acknowledged);
  const stored = new Set(await storedIds());
  return {
    participants,
    answers: acknowledged.length,
    stored: acknowledged.filter((id) => stored.has(id)).length,
    seconds,
    p50: percentile(latencies, 50),
    p95: percentile(latencies, 95),
    p99: percentile(latencies, 99),
    max: Math.max(...latencies),
  };
}

export function formatLoad(kind: string, r: LoadResult): string {
  const ms = (x: number): string => `${x.toFixed(1)} ms`;
  return [
    `study server, ${kind}: ${r.participants} participants at once, ${r.answers} answers in ${r.seconds.toFixed(2)} s (${Math.round(r.answers / r.seconds)} answers/s), ${r.stored} stored`,
    `  answer latency (POST /api/answers to its 201): p50 ${ms(r.p50)}, p95 ${ms(r.p95)}, p99 ${ms(r.p99)}, max ${ms(r.max)}`,
  ].join('\n');
}
