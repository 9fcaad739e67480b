// Load: 200 simulated participants answering at once on loopback, bounded in count (3
// answers each, 0.1–0.5 s apart), against the server in its own process (as
// `npm run study` runs it);
// every acknowledged answer must be stored. The p95 latency is printed here and measured at
// full size by `npm run bench` (scripts/bench.ts).
import { afterAll, describe, expect, it } from 'vitest';
import { kill, startCli, storedAnswerIds } from '../src/bench/cli-server.js';
import { formatLoad, runLoad } from '../src/bench/load.js';
import { backends } from './support/backends.js';
import { EXAMPLE_PATH } from './support/studies.js';

for (const backend of backends()) {
  describe.skipIf(backend.unavailable !== undefined)(`200 participants at once on ${backend.name}`, () => {
    afterAll(() => backend.dispose());

    it('stores every acknowledged answer, none of them stalled (p95 under 30 s)', async () => {
      const { env, dataArgs } = await backend.fresh();
      const server = await startCli(EXAMPLE_PATH, dataArgs, env);
      try {
        const t0 = performance.now();
        // 0.1–0.5 s per face: all 200 busy at once, without the test measuring only its own queue.
        const result = await runLoad(server.url, 200, 3, () => storedAnswerIds(server), 1, [100, 500]).catch(
          (e: unknown) => {
            throw new Error(`${String(e)}; the server said:\n${server.output()}`);
          },
        );
        console.log(formatLoad(backend.name, result));
        expect(result.answers).toBe(600);
        expect(result.stored).toBe(600);
        const summary = await fetch(`${server.url}/api/researcher/summary`, {
          headers: { Authorization: `Bearer ${server.token}` },
        });
        expect(((await summary.json()) as { counts: unknown }).counts).toEqual({
          participants: 200,
          completed: 0,
          answers: 600,
        });
        // A loose bound that catches a server that stalls; no bound on the whole run's time, which
        // a shared machine can stretch many times over (the bench reports the real figures).
        console.log(`the run took ${Math.round(performance.now() - t0)} ms`);
        expect(result.p95).toBeLessThan(30_000);
      } finally {
        await kill(server, 'SIGTERM');
      }
    }, 300_000);
  });
}
