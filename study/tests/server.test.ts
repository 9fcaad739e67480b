// The server against both databases: a whole participation through the API, every refusal
// (4xx with a message, nothing stored), the token, the export, and versioned migrations.
import { randomUUID } from 'node:crypto';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { migrate, MIGRATIONS } from '../src/db/migrations.js';
import { readExport } from '../src/analysis/export.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { SIMULATED_DISPLAY, type ApiTrial } from '../src/bench/simulate.js';
import { backends } from './support/backends.js';
import { call } from './support/http.js';
import { getDefaultFace } from 'grimace-face';
import { smallStudy } from './support/studies.js';

for (const backend of backends()) {
  describe.skipIf(backend.unavailable !== undefined)(`the server on ${backend.name}`, () => {
    let run: RunningStudy;
    let base: string;
    let dbUrl: string | undefined;
    const auth = () => ({ Authorization: `Bearer ${run.token}` });
    const stored = async (): Promise<number> =>
      (await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM answers'))[0]!.n;
    const participants = async (): Promise<number> =>
      (await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM participants'))[0]!.n;

    beforeAll(async () => {
      const { options } = await backend.fresh();
      dbUrl = options.url;
      run = await startStudy(smallStudy(), options);
      base = run.server.url;
    });
    afterAll(async () => {
      await run?.close();
      await backend.dispose();
    });

    async function enrol(): Promise<{ id: string; trials: ApiTrial[] }> {
      const r = await call(base, 'POST', '/api/participants', { consent: true, demographics: { age: 30 } });
      expect(r.status).toBe(201);
      return { id: r.body.id as string, trials: r.body.trials as ApiTrial[] };
    }
    const answer = (p: { id: string; trials: ApiTrial[] }, position: number, extra: Record<string, unknown> = {}) => ({
      answerId: randomUUID(),
      participantId: p.id,
      position,
      token: p.trials[position]!.token,
      response: { choice: position === 2 ? 'anger' : 'joy' },
      intensity: 3,
      rtMs: 1500 + position,
      display: SIMULATED_DISPLAY,
      ...extra,
    });

    it('a whole participation: consent, every trial in order, the end, the export', async () => {
      const study = await call(base, 'GET', '/api/study');
      expect(study.status).toBe(200);
      // Participants learn the question, not the stimuli or what passes a check.
      expect(study.text).not.toContain('joy-75');
      expect(study.text).not.toContain('"answer"');
      const p = await enrol();
      // Only the attention check says something of its own (its instruction).
      expect(p.trials.map((t) => t.prompt !== undefined)).toEqual([false, false, true, false]);
      for (let i = 0; i < p.trials.length; i++) {
        const r = await call(base, 'POST', '/api/answers', answer(p, i, i === 0 ? { text: 'looks happy' } : {}));
        expect(r.status, r.text).toBe(201);
        expect(r.body).toMatchObject({ stored: true, duplicate: false });
      }
      const state = await call(base, 'GET', `/api/participants/${p.id}`);
      expect(state.body).toMatchObject({ answered: 4, completed: true });
      expect(state.body.trials).toEqual(p.trials);

      const json = await call(base, 'GET', '/api/researcher/export.json', undefined, auth());
      const rows = (json.body.answers as Record<string, unknown>[]).filter((r) => r.participant === p.id);
      expect(rows).toHaveLength(4);
      expect(rows[2]).toMatchObject({
        kind: 'check',
        check_passed: true,
        response: { choice: 'anger' },
        answered: { anger: 1 },
      });
      expect(rows[0]).toMatchObject({
        free_text: 'looks happy',
        intensity: 3,
        demographics: { age: 30 },
        face: 'default',
        size: 300,
        face_css: [300, 360],
        fade_played: 0,
        in_view: true,
      });
      const csv = await call(base, 'GET', '/api/researcher/export.csv', undefined, auth());
      expect(csv.status).toBe(200);
      // Both exports read back into the library's emotion sets, the same from either.
      const fromCsv = readExport(csv.text).filter((r) => r.participant === p.id);
      const fromJson = readExport(json.text).filter((r) => r.participant === p.id);
      expect(fromCsv).toEqual(fromJson);
      const byId = Object.fromEntries(fromCsv.map((r) => [r.stimulusId, r]));
      expect(byId['joy+surprise']!.shown).toEqual({ joy: 0.75, surprise: 0.75 });
      expect(byId['joy-75']).toMatchObject({ shown: { joy: 0.75 }, answered: { joy: 1 } });
      expect(byId['joy-75']!.demoLink).toBe('http://127.0.0.1:8080/#joy=75');

      const summary = await call(base, 'GET', '/api/researcher/summary', undefined, auth());
      expect(summary.body.counts).toMatchObject({ completed: 1 });
      const file = await call(base, 'GET', '/api/researcher/study', undefined, auth());
      expect(file.body.source).toBe(smallStudy());
      expect(file.body.software).toMatchObject({ kit: 'grimace-study@0.1.0', face: 'grimace-face@0.1.0' });
    });

    it('participant responses name no stimulus, emotion or intensity; the completion code comes with the last answer', async () => {
      const secret = [
        'joy-75',
        'fear-100',
        'joy+surprise',
        '"check"',
        'joy',
        'surprise',
        'fear',
        'anger',
        '75%',
        'C0DE',
        'stimulus',
        'emotions',
      ];
      const texts: string[] = [];
      const r = await call(base, 'POST', '/api/participants', { consent: true, demographics: { age: 30 } });
      const p = { id: r.body.id as string, trials: r.body.trials as ApiTrial[] };
      for (let i = 0; i < p.trials.length; i++) {
        // The check's own instruction names its answer (as it must); everything else is numbers.
        texts.push(
          JSON.stringify({ ...r.body, trials: (r.body.trials as ApiTrial[]).map(({ prompt: _, ...t }) => t) }),
        );
        const a = await call(base, 'POST', '/api/answers', answer(p, i));
        if (i < p.trials.length - 1) texts.push(a.text);
        else expect(a.body).toMatchObject({ completed: true, completionCode: 'C0DE' });
        const state = await call(base, 'GET', `/api/participants/${p.id}`);
        if (i < p.trials.length - 1) {
          expect(state.body.completionCode).toBeUndefined();
          texts.push(
            JSON.stringify({
              ...state.body,
              trials: (state.body.trials as ApiTrial[]).map(({ prompt: _, ...t }) => t),
            }),
          );
        } else expect(state.body.completionCode).toBe('C0DE');
      }
      texts.push((await call(base, 'GET', '/api/study')).text.replace(/"question":\{.*?\}\}/, ''));
      for (const text of texts) for (const word of secret) expect(text, word).not.toContain(word);
      // The values are what the face shows, in its channel order: joy 0.75 on both sides.
      const face = getDefaultFace();
      const joy = face.channels.indexOf('joy');
      const stored = (
        await run.db.query<{ plan: { token: string; stimulusId: string }[] }>(
          'SELECT plan FROM participants WHERE id = $1',
          [p.id],
        )
      )[0]!.plan;
      const at = stored.findIndex((t) => t.stimulusId === 'joy-75');
      expect(p.trials[at]!.values).toHaveLength(face.channels.length * 2);
      expect([p.trials[at]!.values[joy], p.trials[at]!.values[face.channels.length + joy]]).toEqual([0.75, 0.75]);
      expect(p.trials[at]!.values.filter((v) => v > 0)).toHaveLength(2);
    });

    it('refusals: a 4xx with a message, and nothing stored', async () => {
      const p = await enrol();
      const first = answer(p, 0);
      expect((await call(base, 'POST', '/api/answers', first)).status).toBe(201);
      const before = await stored();
      const peopleBefore = await participants();
      const cases: [string, Promise<{ status: number; body: Record<string, unknown> }>, number, RegExp][] = [
        [
          'not JSON',
          call(base, 'POST', '/api/answers', 'answer=joy', { 'Content-Type': 'text/plain' }),
          415,
          /application\/json/,
        ],
        ['malformed JSON', call(base, 'POST', '/api/answers', '{"answerId": '), 400, /not valid JSON/],
        ['not an object', call(base, 'POST', '/api/answers', [1, 2]), 400, /JSON object/],
        [
          'oversized',
          call(base, 'POST', '/api/answers', { ...answer(p, 1), text: 'x'.repeat(20_000) }),
          413,
          /larger than/,
        ],
        [
          'unknown participant',
          call(base, 'POST', '/api/answers', { ...answer(p, 1), participantId: randomUUID() }),
          404,
          /unknown participant/,
        ],
        ['malformed participant id', call(base, 'GET', '/api/participants/42'), 400, /UUID/],
        [
          'unknown participant (GET)',
          call(base, 'GET', `/api/participants/${randomUUID()}`),
          404,
          /unknown participant/,
        ],
        [
          "another trial's token",
          call(base, 'POST', '/api/answers', { ...answer(p, 1), token: p.trials[3]!.token }),
          400,
          /not trial 1's token/,
        ],
        [
          'no display record',
          call(base, 'POST', '/api/answers', { ...answer(p, 1), display: undefined }),
          400,
          /display must be an object/,
        ],
        [
          'outside the options',
          call(base, 'POST', '/api/answers', { ...answer(p, 1), response: { choice: 'contempt' } }),
          400,
          /one of/,
        ],
        [
          'outside the intensity',
          call(base, 'POST', '/api/answers', { ...answer(p, 1), intensity: 6 }),
          400,
          /intensity/,
        ],
        ['out of turn', call(base, 'POST', '/api/answers', { ...answer(p, 2) }), 409, /trial 1 comes first/],
        ['past the end', call(base, 'POST', '/api/answers', { ...answer(p, 1), position: 4 }), 404, /unknown trial/],
        ['answered again', call(base, 'POST', '/api/answers', { ...answer(p, 0) }), 409, /already answered/],
        ['reused answer id', call(base, 'POST', '/api/answers', { ...first, rtMs: 999 }), 409, /already used/],
        ['no consent', call(base, 'POST', '/api/participants', { demographics: { age: 30 } }), 400, /consent/],
        [
          'bad demographics',
          call(base, 'POST', '/api/participants', { consent: true, demographics: { age: 5 } }),
          400,
          /Age: must be from 16/,
        ],
        [
          'missing demographics',
          call(base, 'POST', '/api/participants', { consent: true }),
          400,
          /Age: an answer is required/,
        ],
        ['no token', call(base, 'GET', '/api/researcher/export.json'), 401, /token is missing/],
        [
          'wrong token',
          call(base, 'GET', '/api/researcher/summary', undefined, { Authorization: 'Bearer nope' }),
          403,
          /token is wrong/,
        ],
        ['wrong method', call(base, 'DELETE', '/api/answers'), 405, /use POST/],
        ['nothing there', call(base, 'GET', '/api/secrets'), 404, /nothing at/],
      ];
      for (const [what, reply, status, message] of cases) {
        const r = await reply;
        expect(r.status, what).toBe(status);
        expect(String(r.body.error), what).toMatch(message);
      }
      expect(await stored()).toBe(before);
      expect(await participants()).toBe(peopleBefore);

      // A replay of the same answer (a page resending after a lost response) is acknowledged, stored once.
      const replay = await call(base, 'POST', '/api/answers', first);
      expect(replay.status).toBe(200);
      expect(replay.body).toMatchObject({ stored: true, duplicate: true });
      expect(await stored()).toBe(before);
      // The study file is the researcher's: no study details without the token.
      for (const path of ['/api/researcher/study', '/api/researcher/export.csv', '/api/researcher/summary']) {
        expect((await call(base, 'GET', path)).status).toBe(401);
      }
    });

    it('participant text: NUL and lone surrogates refused with a 400 naming the field, markup stored exactly; a resend is idempotent', async () => {
      const p = await enrol();
      const before = await stored();
      for (const text of ['a\u0000b', 'x\ud800y', '\udfff']) {
        const r = await call(base, 'POST', '/api/answers', answer(p, 0, { text }));
        expect(r.status, JSON.stringify(text)).toBe(400);
        expect(String(r.body.error)).toMatch(/^text \(your comment\) contains/);
      }
      expect(await stored()).toBe(before);
      const odd = '<b>"hi"</b> \u0001 \u{1F600} é';
      const a = answer(p, 0, { text: odd });
      expect((await call(base, 'POST', '/api/answers', a)).status).toBe(201);
      expect((await call(base, 'POST', '/api/answers', a)).body).toMatchObject({ duplicate: true });
      const [row] = await run.db.query<{ free_text: string }>('SELECT free_text FROM answers WHERE id = $1', [
        a.answerId,
      ]);
      expect(row!.free_text).toBe(odd);
    });

    it('face files are served as data: Content-Security-Policy sandbox and the other security headers', async () => {
      for (const path of ['/facedata/hair.svg', '/facedata/features.xml']) {
        const res = await fetch(base + path);
        expect(res.status, path).toBe(200);
        expect(res.headers.get('content-security-policy'), path).toMatch(/^sandbox;/);
        expect(res.headers.get('x-content-type-options')).toBe('nosniff');
        expect(res.headers.get('cross-origin-resource-policy')).toBe('same-origin');
        expect(res.headers.get('referrer-policy')).toBe('no-referrer');
        await res.arrayBuffer();
      }
    });

    it.skipIf(backend.name !== 'postgres')(
      'a connection the database ends (pg_terminate_backend): 503 meanwhile, then answers again',
      async () => {
        const p = await enrol();
        const { default: pg } = await import('pg');
        const admin = new pg.Client({ connectionString: dbUrl });
        await admin.connect();
        try {
          // Another session holds the participant's row: the answer's transaction waits on it.
          await admin.query('BEGIN');
          await admin.query('SELECT 1 FROM participants WHERE id = $1 FOR UPDATE', [p.id]);
          const a = answer(p, 0);
          const reply = call(base, 'POST', '/api/answers', a);
          let pid: number | undefined;
          await expect
            .poll(async () => {
              pid = (
                await admin.query<{ pid: number }>(
                  "SELECT pid FROM pg_stat_activity WHERE wait_event_type = 'Lock' AND datname = current_database()",
                )
              ).rows[0]?.pid;
              return pid;
            })
            .toBeDefined();
          await admin.query('SELECT pg_terminate_backend($1)', [pid]);
          const r = await reply;
          expect(r.status).toBe(503);
          expect(String(r.body.error)).toMatch(/cannot store answers this moment/);
          await admin.query('ROLLBACK');
          // Every other connection of the server ends too (its idle pool).
          await admin.query(
            'SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE datname = current_database() AND pid <> pg_backend_pid()',
          );
          // The page resends the same answer until it is stored: the server reconnects (as soon
          // as it can: a busy machine may take seconds, so the bound is a generous minute).
          let status = 0;
          for (const end = performance.now() + 60_000; status !== 201 && performance.now() < end;) {
            status = (await call(base, 'POST', '/api/answers', a)).status;
            if (status !== 201) {
              expect(status).toBe(503);
              await new Promise((res) => setTimeout(res, 100));
            }
          }
          expect(status).toBe(201);
          expect((await call(base, 'GET', `/api/participants/${p.id}`)).body).toMatchObject({ answered: 1 });
        } finally {
          await admin.end();
        }
      },
    );

    it('concurrent resends of one answer store it once', async () => {
      const p = await enrol();
      const a = answer(p, 0);
      const replies = await Promise.all(Array.from({ length: 8 }, () => call(base, 'POST', '/api/answers', a)));
      expect(replies.map((r) => r.status).sort()).toEqual([200, 200, 200, 200, 200, 200, 200, 201]);
      const rows = await run.db.query('SELECT id FROM answers WHERE participant_id = $1', [p.id]);
      expect(rows).toHaveLength(1);
    });

    it('serves the library, the faces and custom Facedata, and nothing beside them', async () => {
      const dir = mkdtempSync(join(tmpdir(), 'study-files-'));
      writeFileSync(join(dir, 'face.xml'), '<facedata/>');
      writeFileSync(join(dir, 'study.json'), smallStudy());
      const files = await startStudy(smallStudy({ id: 'files' }), (await backend.fresh()).options, dir);
      try {
        const get = (path: string) =>
          fetch(files.server.url + path).then(async (r) => ({
            status: r.status,
            type: r.headers.get('content-type'),
            body: await r.text(),
          }));
        expect(await get('/lib/grimace-face.element.js')).toMatchObject({
          status: 200,
          type: expect.stringMatching(/javascript/),
        });
        expect((await get('/facedata/index.json')).status).toBe(200);
        expect(await get('/files/face.xml')).toMatchObject({ status: 200, body: '<facedata/>' });
        // The study file holds the checks' answers: never served, nor anything outside the folders.
        for (const path of [
          '/files/study.json',
          '/files/../package.json',
          '/lib/../package.json',
          '/lib/%2e%2e/package.json',
          '/facedata/../README.md',
        ]) {
          expect((await get(path)).status, path).toBe(404);
        }
        const page = await get('/');
        expect(page.body).toContain('<script type="module" src="/lib/grimace-face.element.js"></script>');
      } finally {
        await files.close();
        rmSync(dir, { recursive: true, force: true });
      }
    });

    it('migrations: versioned, applied once, a newer database refused', async () => {
      // The running server's database, migrated once at its start: again changes nothing.
      const db = run.db;
      expect(await migrate(db)).toBe(MIGRATIONS.length);
      const rows = await db.query<{ version: number }>('SELECT version FROM schema_migrations ORDER BY version');
      expect(rows.map((r) => r.version)).toEqual(MIGRATIONS.map((m) => m.version));
      await db.query('INSERT INTO schema_migrations (version, name) VALUES (999, $1)', ['from the future']);
      await expect(migrate(db)).rejects.toThrow(/schema version 999, newer than this kit knows/);
      await db.query('DELETE FROM schema_migrations WHERE version = 999');
    });
  });
}
