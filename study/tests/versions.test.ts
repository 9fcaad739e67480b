// Versions: a changed study file is a new version; the server says so when it starts, the
// earlier version's data stays and is shown by version or all together, and every export row
// carries its version. Through the command line, as a researcher runs it.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { parseCsv } from '../src/analysis/export.js';
import { kill, startCli } from '../src/bench/cli-server.js';
import { simulateCrowd } from '../src/bench/simulate.js';
import { pgliteBackend } from './support/backends.js';
import { smallStudy } from './support/studies.js';

const pglite = pgliteBackend();
const dir = mkdtempSync(join(tmpdir(), 'study-versions-'));
afterAll(async () => {
  await pglite.dispose();
  rmSync(dir, { recursive: true, force: true });
});

describe('a study file that changes', () => {
  it('becomes a new version: announced at start, listed with counts, shown per version or all, exported with its number', async () => {
    const file = join(dir, 'study.json');
    const { dataArgs, env } = await pglite.fresh();
    writeFileSync(file, smallStudy());
    let server = await startCli(file, dataArgs, env);
    try {
      expect(server.output()).toMatch(/version 1,/);
      await simulateCrowd(server.url, 3, Infinity, 5);
    } finally {
      await kill(server, 'SIGTERM');
    }
    // The researcher edits the prompt: a new version.
    writeFileSync(
      file,
      smallStudy({
        question: {
          type: 'single',
          prompt: 'Which feeling?',
          labels: ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'],
        },
      }),
    );
    server = await startCli(file, dataArgs, env);
    try {
      expect(server.output()).toMatch(
        /the study file has changed: this is a new version \(version 2 of 2\)\. The other versions keep their data \(version 1: 3 participants\)/,
      );
      await simulateCrowd(server.url, 1, Infinity, 6);
      const get = async (path: string) =>
        await fetch(server.url + path, { headers: { Authorization: `Bearer ${server.token}` } });
      const versions = (await (await get('/api/researcher/versions')).json()) as {
        current: number;
        versions: { version: number; participants: number; answers: number }[];
      };
      expect(versions.current).toBe(2);
      expect(versions.versions.map((v) => [v.version, v.participants, v.answers])).toEqual([
        [1, 3, 12],
        [2, 1, 4],
      ]);
      const summary = async (q: string) =>
        (await (await get(`/api/researcher/summary${q}`)).json()) as {
          counts: { participants: number };
          version: number | string;
        };
      expect(await summary('')).toMatchObject({ version: 2, counts: { participants: 1 } });
      expect(await summary('?version=1')).toMatchObject({ version: 1, counts: { participants: 3 } });
      expect(await summary('?version=all')).toMatchObject({ version: 'all', counts: { participants: 4 } });
      expect((await get('/api/researcher/summary?version=7')).status).toBe(404);
      const rows = parseCsv(await (await get('/api/researcher/export.csv?version=all')).text());
      expect(rows.filter((r) => r.study_version === '1')).toHaveLength(12);
      expect(rows.filter((r) => r.study_version === '2')).toHaveLength(4);
      const people = parseCsv(await (await get('/api/researcher/participants.csv?version=all')).text());
      expect(people.map((p) => p.study_version).sort()).toEqual(['1', '1', '1', '2']);
      expect((await get('/api/researcher/export.csv?version=1')).headers.get('content-disposition')).toMatch(
        /small-v1-answers\.csv/,
      );
    } finally {
      await kill(server, 'SIGTERM');
    }
  }, 120_000);
});
