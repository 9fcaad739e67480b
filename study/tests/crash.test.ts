// Nothing acknowledged is lost: participants answer at full speed, the server is killed with
// SIGKILL in the middle, restarted on the same data, and every acknowledged answer is there
// exactly once, with nothing that was never sent. Then the pages' resend of what was in
// flight (same answer ids) completes the record without duplicates. Against PGlite (data in a
// folder) and a real PostgreSQL server.
import { randomUUID } from 'node:crypto';
import { writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { plausibleResponse, SIMULATED_DISPLAY, type ApiTrial } from '../src/bench/simulate.js';
import { randomSequence } from '../src/study/random.js';
import { readStudy } from '../src/study/read.js';
import { backends } from './support/backends.js';
import { kill, startCli, type CliServer } from '../src/bench/cli-server.js';
import { EXAMPLE } from './support/studies.js';

const PARTICIPANTS = 20;
const KILL_AFTER = 120;

const dir = mkdtempSync(join(tmpdir(), 'study-crash-'));
const studyFile = join(dir, 'study.json');
writeFileSync(studyFile, EXAMPLE);
const study = readStudy(EXAMPLE);
afterAll(() => rmSync(dir, { recursive: true, force: true }));

interface Sent {
  readonly body: Record<string, unknown>;
  acked: boolean;
}

async function post(url: string, body: unknown): Promise<number> {
  const res = await fetch(url, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  await res.arrayBuffer();
  return res.status;
}

async function storedAnswers(
  server: CliServer,
): Promise<{ answer_id: string; participant: string; position: number }[]> {
  const res = await fetch(`${server.url}/api/researcher/export.json`, {
    headers: { Authorization: `Bearer ${server.token}` },
  });
  expect(res.status).toBe(200);
  return ((await res.json()) as { answers: { answer_id: string; participant: string; position: number }[] }).answers;
}

for (const backend of backends()) {
  describe.skipIf(backend.unavailable !== undefined)(`SIGKILL mid-run on ${backend.name}`, () => {
    afterAll(() => backend.dispose());

    it('keeps every acknowledged answer exactly once, and nothing else', async () => {
      const { env, dataArgs } = await backend.fresh();
      let server = await startCli(studyFile, dataArgs, env);
      const sent = new Map<string, Sent>();
      const people: { id: string; trials: ApiTrial[] }[] = [];
      let acked = 0;
      let killed: Promise<void> | undefined;

      // Each participant answers its trials one after another until the server dies.
      const participant = async (n: number): Promise<void> => {
        const res = await fetch(`${server.url}/api/participants`, {
          method: 'POST',
          headers: { 'Content-Type': 'application/json' },
          body: '{"consent":true}',
        });
        const p = (await res.json()) as { id: string; trials: ApiTrial[] };
        people.push(p);
        const random = randomSequence(n + 1);
        for (const t of p.trials) {
          const body = {
            answerId: randomUUID(),
            participantId: p.id,
            position: t.position,
            token: t.token,
            response: plausibleResponse(study.question, t, random),
            rtMs: 1000 + n,
            display: SIMULATED_DISPLAY,
          };
          const entry: Sent = { body, acked: false };
          sent.set(body.answerId, entry);
          let status: number;
          try {
            status = await post(`${server.url}/api/answers`, body);
          } catch {
            return; // the server is gone: this answer was sent but never acknowledged
          }
          expect(status).toBe(201);
          entry.acked = true;
          if (++acked === KILL_AFTER) killed = kill(server);
        }
      };
      await Promise.all(Array.from({ length: PARTICIPANTS }, (_, n) => participant(n)));
      await killed;
      expect(server.proc.signalCode).toBe('SIGKILL');
      const acknowledged = [...sent].filter(([, s]) => s.acked).map(([id]) => id);
      expect(acknowledged.length).toBeGreaterThanOrEqual(KILL_AFTER);
      const inFlight = [...sent].filter(([, s]) => !s.acked);
      expect(inFlight.length, 'the kill came while answers were on their way').toBeGreaterThan(0);

      server = await startCli(studyFile, dataArgs, env);
      try {
        const rows = await storedAnswers(server);
        const ids = rows.map((r) => r.answer_id);
        expect(new Set(ids).size, 'no answer stored twice').toBe(ids.length);
        for (const id of acknowledged) expect(ids, `acknowledged ${id}`).toContain(id);
        for (const id of ids) expect(sent.has(id), `stored ${id} was sent`).toBe(true);
        // Each participant's answers are its first trials, each once.
        for (const p of people) {
          const mine = rows.filter((r) => r.participant === p.id).map((r) => r.position);
          expect(mine).toEqual([...mine.keys()]);
        }

        // The pages resend what they had in flight, with the same ids: stored if the commit
        // had not happened, acknowledged as a duplicate if it had.
        for (const [, s] of inFlight) {
          const status = await post(`${server.url}/api/answers`, s.body);
          expect([200, 201]).toContain(status);
        }
        const after = (await storedAnswers(server)).map((r) => r.answer_id).sort();
        expect(after).toEqual([...sent.keys()].sort());
      } finally {
        await kill(server, 'SIGTERM');
      }
    });
  });
}
