// Panels and people: panel ids from the link stored with the participant, completion codes
// and the redirect per outcome, consent declined (its own screen, nothing stored), a shared
// browser (another panel id, or "start as a new participant") starting fresh, the participant
// code at the end and deletion by it (logged). The API, then the page in Chromium.
import { randomUUID } from 'node:crypto';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import { parseCsv } from '../src/analysis/export.js';
import { SIMULATED_DISPLAY, type ApiTrial } from '../src/bench/simulate.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { pgliteBackend } from './support/backends.js';
import { call } from './support/http.js';

const PROLIFIC = ['PROLIFIC_PID', 'STUDY_ID', 'SESSION_ID'];
const source = JSON.stringify(
  {
    id: 'panel',
    title: 'Faces on a panel',
    consent: { text: 'Two faces.' },
    panel: { params: PROLIFIC },
    question: { type: 'single', labels: ['joy', 'fear', 'anger'] },
    stimuli: [{ id: 'joy-1', emotions: { joy: 1 } }],
    attentionChecks: [{ id: 'check', after: 1, prompt: 'Choose anger.', answer: 'anger' }],
    end: {
      codes: { complete: 'C-OK', failedChecks: 'C-FAIL', declined: 'C-NO' },
      redirect: 'https://panel.invalid/complete?cc={code}&pid={PROLIFIC_PID}&o={outcome}',
    },
  },
  null,
  2,
);

let run: RunningStudy;
let base: string;
const pglite = pgliteBackend();
const auth = () => ({ Authorization: `Bearer ${run.token}` });

beforeAll(async () => {
  run = await startStudy(source, (await pglite.fresh()).options);
  base = run.server.url;
});
afterAll(async () => {
  await run?.close();
  await pglite.dispose();
});

async function participate(
  panel: Record<string, string>,
  choices: string[],
): Promise<{ id: string; last: Record<string, unknown> }> {
  const r = await call(base, 'POST', '/api/participants', { consent: true, panel });
  expect(r.status, r.text).toBe(201);
  const trials = r.body.trials as ApiTrial[];
  let last: Record<string, unknown> = {};
  for (const t of trials) {
    const choice = t.prompt ? choices[1]! : choices[0]!;
    const a = await call(base, 'POST', '/api/answers', {
      answerId: randomUUID(),
      participantId: r.body.id,
      position: t.position,
      token: t.token,
      response: { choice },
      rtMs: 900,
      display: SIMULATED_DISPLAY,
    });
    expect(a.status).toBe(201);
    last = a.body;
  }
  return { id: r.body.id as string, last };
}

describe('the API', () => {
  it('stores the named panel ids; codes and the redirect per outcome; an unknown parameter refused', async () => {
    const ok = await participate({ PROLIFIC_PID: 'p-1', STUDY_ID: 's', SESSION_ID: 'x' }, ['joy', 'anger']);
    expect(ok.last).toMatchObject({
      completed: true,
      outcome: 'complete',
      completionCode: 'C-OK',
      redirect: 'https://panel.invalid/complete?cc=C-OK&pid=p-1&o=complete',
    });
    expect(ok.last.participantCode).toMatch(/^[2-9A-Z]{4}-[2-9A-Z]{4}$/);
    const failed = await participate({ PROLIFIC_PID: 'p 2&x' }, ['joy', 'joy']);
    expect(failed.last).toMatchObject({
      outcome: 'failedChecks',
      completionCode: 'C-FAIL',
      redirect: 'https://panel.invalid/complete?cc=C-FAIL&pid=p%202%26x&o=failedChecks',
    });
    expect(
      (await call(base, 'POST', '/api/participants', { consent: true, panel: { workerId: 'w' } })).body.error,
    ).toMatch(/"workerId" is not a parameter this study stores/);

    const csv = parseCsv((await call(base, 'GET', '/api/researcher/participants.csv', undefined, auth())).text);
    const row = csv.find((r) => r.participant === ok.id)!;
    expect(row).toMatchObject({
      panel_PROLIFIC_PID: 'p-1',
      panel_STUDY_ID: 's',
      panel_SESSION_ID: 'x',
      outcome: 'complete',
      answered: '2',
      trials: '2',
      viewport: '1280x900',
    });
    expect(Date.parse(row.consented_at!)).toBeLessThanOrEqual(Date.parse(row.completed_at!));
    expect(csv.find((r) => r.participant === failed.id)).toMatchObject({ outcome: 'failedChecks' });
  });

  it('declining stores nothing and gives the declined code', async () => {
    const before = (await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM participants'))[0]!.n;
    const r = await call(base, 'POST', '/api/declines', { panel: { PROLIFIC_PID: 'p-3' } });
    expect(r.body).toEqual({
      outcome: 'declined',
      completionCode: 'C-NO',
      redirect: 'https://panel.invalid/complete?cc=C-NO&pid=p-3&o=declined',
    });
    expect((await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM participants'))[0]!.n).toBe(before);
  });

  it('deletes one participant by code, logged; refuses without the token or an unknown code', async () => {
    const gone = await participate({ PROLIFIC_PID: 'p-4' }, ['joy', 'anger']);
    const kept = await participate({ PROLIFIC_PID: 'p-5' }, ['fear', 'anger']);
    const code = gone.last.participantCode as string;
    expect((await call(base, 'DELETE', `/api/researcher/participants/${code}`)).status).toBe(401);
    expect((await call(base, 'DELETE', '/api/researcher/participants/ZZZZ-ZZZZ', undefined, auth())).status).toBe(404);
    const r = await call(base, 'DELETE', `/api/researcher/participants/${code.toLowerCase()}`, undefined, auth());
    expect(r.body).toEqual({ deleted: code, answers: 2 });
    const answers = (
      (await call(base, 'GET', '/api/researcher/export.json', undefined, auth())).body.answers as {
        participant: string;
      }[]
    ).map((a) => a.participant);
    expect(answers).not.toContain(gone.id);
    expect(answers.filter((p) => p === kept.id)).toHaveLength(2);
    expect(await run.db.query('SELECT 1 FROM participants WHERE id = $1', [gone.id])).toHaveLength(0);
    expect((await call(base, 'GET', '/api/researcher/deletions', undefined, auth())).body.deletions).toEqual([
      expect.objectContaining({ code, answers: 2 }),
    ]);
    expect((await call(base, 'DELETE', `/api/researcher/participants/${code}`, undefined, auth())).status).toBe(404);
  });
});

describe('the page', () => {
  let browser: Browser;
  const problems: string[] = [];
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(() => browser?.close());

  async function answerAll(page: Page): Promise<void> {
    for (const n of [0, 1]) {
      await page.waitForSelector(`form.trial[data-position="${n}"][data-ready]`);
      const prompt = await page.locator('legend').first().textContent();
      await page.getByLabel(prompt === 'Choose anger.' ? 'anger' : 'joy').check();
      await page.locator('button[type=submit]').click();
      await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), n);
    }
    await page.waitForSelector('.end');
  }

  it('a Prolific link to the end: codes and the redirect; another person on the same browser starts fresh', async () => {
    const context = await browser.newContext();
    const page = await context.newPage();
    page.on('pageerror', (e) => problems.push(e.message));
    await page.goto(`${base}/?PROLIFIC_PID=pp-1&STUDY_ID=st&SESSION_ID=se&other=ignored`);
    await page.locator('form.consent button[type=submit]').click();
    await answerAll(page);
    expect(await page.locator('[data-code=completion]').textContent()).toBe('C-OK');
    const code = await page.locator('[data-code=participant]').textContent();
    expect(code).toMatch(/^[2-9A-Z]{4}-[2-9A-Z]{4}$/);
    expect(await page.locator('a.button').getAttribute('href')).toBe(
      'https://panel.invalid/complete?cc=C-OK&pid=pp-1&o=complete',
    );
    const [row] = await run.db.query<{ panel: Record<string, string> }>(
      'SELECT panel FROM participants WHERE code = $1',
      [code],
    );
    expect(row!.panel).toEqual({ PROLIFIC_PID: 'pp-1', STUDY_ID: 'st', SESSION_ID: 'se' });

    // The same link again: the same person, still at the end.
    await page.goto(`${base}/?PROLIFIC_PID=pp-1&STUDY_ID=st&SESSION_ID=se`);
    await page.waitForSelector('.end');
    // Another panel id on this browser: a new person, who never sees the previous pages.
    await page.goto(`${base}/?PROLIFIC_PID=pp-2&STUDY_ID=st&SESSION_ID=se2`);
    await page.waitForSelector('form.consent');
    await page.locator('form.consent button[type=submit]').click();
    await answerAll(page);
    expect(await page.locator('[data-code=participant]').textContent()).not.toBe(code);
    // "Start as a new participant": the consent page again, nothing of the last person kept.
    await page.getByRole('button', { name: 'Start as a new participant' }).click();
    await page.waitForSelector('form.consent');
    expect(await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('grimace-study:')))).toEqual(
      [],
    );
    await context.close();
    expect(problems).toEqual([]);
  });

  it('the researcher deletes a participant by code on the page; the log shows it', async () => {
    const gone = await participate({ PROLIFIC_PID: 'p-page' }, ['joy', 'anger']);
    const code = gone.last.participantCode as string;
    const page = await browser.newPage();
    page.on('dialog', (d) => void d.accept());
    await page.goto(`${base}/researcher#token=${run.token}`);
    await page.waitForSelector('#withdrawal');
    await page.fill('#delete-code', code.toLowerCase());
    await page.getByRole('button', { name: "Delete this participant's data" }).click();
    await expect
      .poll(() => page.locator('#withdrawal .status').textContent())
      .toBe(`Deleted participant ${code} (2 answers). Refresh to see the results without them.`);
    await expect
      .poll(() => page.locator('.deletions li').allTextContents())
      .toContainEqual(expect.stringMatching(new RegExp(`^${code}: 2 answers deleted`)));
    expect(await run.db.query('SELECT 1 FROM participants WHERE id = $1', [gone.id])).toHaveLength(0);
    await page.close();
  });

  it('declining consent: its own screen, the declined code, nothing stored', async () => {
    const before = (await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM participants'))[0]!.n;
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto(`${base}/?PROLIFIC_PID=pp-9`);
    await page.getByRole('button', { name: 'I do not agree' }).click();
    await page.waitForSelector('.declined');
    expect(await page.locator('.declined h1').textContent()).toBe('Not taking part');
    expect(await page.locator('[data-code=completion]').textContent()).toBe('C-NO');
    expect(await page.locator('a.button').getAttribute('href')).toBe(
      'https://panel.invalid/complete?cc=C-NO&pid=pp-9&o=declined',
    );
    expect((await run.db.query<{ n: number }>('SELECT count(*)::int AS n FROM participants'))[0]!.n).toBe(before);
    await page.reload();
    await page.waitForSelector('form.consent');
    await context.close();
  });
});
