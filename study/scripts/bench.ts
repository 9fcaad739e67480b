// `npm run bench` in study/ (or `npm run bench:study` at the root): the study server (started
// as `npm run study` starts it, in its own process) under 200 simulated participants answering
// at once on loopback, with the answer latency's p95. PGlite in a temporary folder; with
// DATABASE_URL set, that PostgreSQL server (tables created if missing; the run's rows stay).
// --participants N, --answers N per participant.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { kill, startCli, storedAnswerIds } from '../src/bench/cli-server.js';
import { formatLoad, runLoad } from '../src/bench/load.js';
import { STUDY_DIR } from '../src/paths.js';

function option(name: string, fallback: number): number {
  const i = process.argv.indexOf(`--${name}`);
  const v = i >= 0 ? Number(process.argv[i + 1]) : fallback;
  if (!Number.isInteger(v) || v < 1) throw new Error(`--${name} must be a whole number ≥ 1`);
  return v;
}

const participants = option('participants', 200);
const answers = option('answers', 20);
const url = process.env.DATABASE_URL || undefined;
const dir = url ? undefined : mkdtempSync(join(tmpdir(), 'study-bench-'));
const server = await startCli(join(STUDY_DIR, 'examples/grimace-2009.json'), dir ? ['--data', dir] : [], {});
try {
  // A short warm-up, so the first requests' JIT and connection set-up are not in the figures.
  await runLoad(server.url, 10, 2, async () => [], 99);
  const kind = url ? 'PostgreSQL (DATABASE_URL)' : 'PGlite (data in a folder)';
  // Stress: every participant answers back to back, no pause. Paced: 1–3 s to look at each
  // face first (people take longer), so the latency is the server's, not a queue's.
  const stress = await runLoad(server.url, participants, answers, () => storedAnswerIds(server), 1);
  console.log(formatLoad(`${kind}, back to back`, stress));
  const paced = await runLoad(
    server.url,
    participants,
    Math.min(answers, 5),
    () => storedAnswerIds(server),
    2,
    [1000, 3000],
  );
  console.log(formatLoad(`${kind}, 1–3 s per face`, paced));
  for (const r of [stress, paced]) {
    if (r.stored !== r.answers) {
      console.error(`LOST ANSWERS: ${r.answers - r.stored} acknowledged answers are not stored`);
      process.exitCode = 1;
    }
  }
} finally {
  await kill(server, 'SIGTERM');
  if (dir) rmSync(dir, { recursive: true, force: true });
}
