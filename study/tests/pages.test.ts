// The pages in Chromium: a whole participation with the keyboard only (and a dropped network
// on the way), resume after a reload (also with an answer in flight), a rating study by
// keyboard, and the researcher page's numbers against counts made from the CSV export.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import { parseCsv } from '../src/analysis/export.js';
import { simulateCrowd } from '../src/bench/simulate.js';
import { startStudyServer } from '../src/server/app.js';
import { registerStudy } from '../src/store.js';
import { readStudyWithFaces } from '../src/study/faces.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { softwareVersions } from '../src/version.js';
import { pgliteBackend } from './support/backends.js';
import { smallStudy } from './support/studies.js';

let browser: Browser;
let run: RunningStudy;
let base: string;
const pglite = pgliteBackend();
const problems: string[] = [];

async function newPage(width = 800): Promise<Page> {
  const context = await browser.newContext({ viewport: { width, height: 900 } });
  const page = await context.newPage();
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    // A request the test itself cut off shows as a failed load; nothing else may.
    if (m.type() === 'error' && !/net::ERR_FAILED|ERR_INTERNET_DISCONNECTED/.test(m.text()))
      problems.push(`console: ${m.text()}`);
  });
  return page;
}

async function startStudyIn(source: string): Promise<RunningStudy> {
  return startStudy(source, (await pglite.fresh()).options);
}

beforeAll(async () => {
  [browser, run] = await Promise.all([launchChromium() as Promise<Browser>, startStudyIn(smallStudy())]);
  base = run.server.url;
});
afterAll(async () => {
  await browser?.close();
  await run?.close();
  await pglite.dispose();
});

const position = (page: Page): Promise<number> => page.locator('form.trial').getAttribute('data-position').then(Number);
const answersOf = async (id: string) =>
  run.db.query<{
    position: number;
    response: { choice: string };
    intensity: number;
    free_text: string | null;
    check_passed: boolean | null;
  }>(
    'SELECT position, response, intensity, free_text, check_passed FROM answers WHERE participant_id = $1 ORDER BY position',
    [id],
  );
const participantOf = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const key = Object.keys(localStorage).find((k) => k.startsWith('grimace-study:'))!;
    return JSON.parse(localStorage.getItem(key)!).participantId as string;
  });

/** Consent by keyboard: Tab to the age field, type, Enter. */
async function consent(page: Page): Promise<void> {
  await page.goto(`${base}/`);
  await page.waitForSelector('form.consent');
  await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.id)).toBe('demo-age');
  await page.keyboard.type('41');
  await page.keyboard.press('Enter');
  await page.waitForSelector('form.trial[data-position="0"][data-ready]');
}

/** The expression the page's face shows now (the element's API). */
const shownEmotions = (page: Page): Promise<Record<string, number>> =>
  page.evaluate(() =>
    (document.querySelector('grimace-face') as unknown as { getEmotion(): Record<string, number> }).getEmotion(),
  );

/** One single-choice trial by keyboard: a digit picks the label, Tab to the intensity, Space and arrows, Enter. */
async function answerByKeyboard(page: Page, digit: string, arrows: number, comment = ''): Promise<void> {
  const at = await position(page);
  // The face is shown (loaded, drawn, visible): answers count from then.
  await page.waitForSelector(`form.trial[data-position="${at}"][data-ready]`);
  await page.keyboard.press(digit);
  await page.keyboard.press('Tab');
  await page.keyboard.press('Space');
  for (let i = 0; i < arrows; i++) await page.keyboard.press('ArrowRight');
  if (comment) {
    await page.keyboard.press('Tab');
    await page.keyboard.type(comment);
    await page.keyboard.press('Shift+Tab');
  }
  await page.keyboard.press('Enter');
  await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), at);
}

describe('the participant page', () => {
  it('a whole participation with the keyboard only, through a dropped connection', async () => {
    const page = await newPage();
    await consent(page);
    const id = await participantOf(page);
    const face = page.locator('grimace-face');
    const plan = (
      await run.db.query<{ plan: { stimulusId: string; emotions: Record<string, number> }[] }>(
        'SELECT plan FROM participants WHERE id = $1',
        [id],
      )
    )[0]!.plan;
    // The trial's expression, set through the API: no attribute names it, the label is neutral.
    expect(await shownEmotions(page)).toEqual(plan[0]!.emotions);
    expect(await face.getAttribute('emotions')).toBeNull();
    expect(await face.getAttribute('aria-label')).toBe('face 1 of 4');
    expect(await page.locator('.progress').getAttribute('aria-valuetext')).toBe('0 of 4 answered');

    // The network drops for the first answer, twice: the page says it is not saved and stays.
    // Its second try is held (then dropped) while the test looks, so that no retry can get
    // through before, however quickly the page retries.
    let tries = 0;
    let release!: () => void;
    const looked = new Promise<void>((r) => {
      release = r;
    });
    await page.route('**/api/answers', async (route) => {
      const n = ++tries;
      if (n > 1) await looked;
      if (n <= 2)
        await route.abort('internetdisconnected').catch(() => {}); // (a try the page gave up on meanwhile is gone already)
      else await route.continue();
    });
    await page.keyboard.press('1');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Space');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Tab');
    await page.keyboard.type('a smile');
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Enter');
    await expect.poll(() => page.locator('.status').textContent()).toMatch(/Not saved yet: no connection/);
    await expect.poll(() => tries).toBe(2);
    expect(await position(page)).toBe(0);
    expect(await answersOf(id)).toHaveLength(0);
    release();
    await page.waitForSelector('form.trial[data-position="1"]');
    expect(tries).toBeGreaterThanOrEqual(3); // two dropped, then through (a held try the page gave up on is one more)
    expect(await answersOf(id)).toHaveLength(1);

    await answerByKeyboard(page, '3', 0);
    // The attention check shows its own instruction.
    await expect.poll(() => page.locator('legend').first().textContent()).toBe('Attention check: choose anger.');
    await answerByKeyboard(page, '6', 4);
    await expect.poll(() => page.locator('button[type=submit]').textContent()).toBe('Finish');
    await answerByKeyboard(page, '2', 2);
    await page.waitForSelector('.end');
    expect(await page.locator('.end h1').textContent()).toBe('Done');
    expect(await page.locator('.code strong').textContent()).toBe('C0DE');
    expect(await page.locator('.status').textContent()).toBe('All 4 answers are saved.');

    const stored = await answersOf(id);
    expect(stored.map((a) => [a.position, a.response.choice, a.intensity])).toEqual([
      [0, 'joy', 2],
      [1, 'fear', 1],
      [2, 'anger', 5],
      [3, 'surprise', 3],
    ]);
    expect(stored[0]!.free_text).toBe('a smile');
    expect(stored[2]!.check_passed).toBe(true);
    await page.context().close();
    expect(problems).toEqual([]);
  });

  it('a reload resumes: the same participant, the same order, at the next trial', async () => {
    const page = await newPage();
    await consent(page);
    const id = await participantOf(page);
    const order = (
      await run.db.query<{ plan: { emotions: Record<string, number> }[] }>(
        'SELECT plan FROM participants WHERE id = $1',
        [id],
      )
    )[0]!.plan.map((t) => t.emotions);
    await answerByKeyboard(page, '1', 1);
    await answerByKeyboard(page, '2', 1);
    await page.reload();
    await page.waitForSelector('form.trial[data-position="2"][data-ready]');
    expect(await participantOf(page)).toBe(id);
    expect(await shownEmotions(page)).toEqual(order[2]);
    expect(await page.locator('.progress').getAttribute('aria-valuetext')).toBe('2 of 4 answered');

    // A reload while an answer cannot get through: the page resends it (same id), stored once.
    await page.route('**/api/answers', (route) => route.abort('internetdisconnected'));
    await page.keyboard.press('6');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Space');
    await page.keyboard.press('Enter');
    await expect.poll(() => page.locator('.status').textContent()).toMatch(/Not saved yet/);
    await page.unroute('**/api/answers');
    await page.reload();
    await page.waitForSelector('form.trial[data-position="3"]');
    expect(await answersOf(id)).toHaveLength(3);
    await answerByKeyboard(page, '1', 0);
    await page.waitForSelector('.end');
    await page.reload();
    await page.waitForSelector('.end');
    expect((await answersOf(id)).map((a) => a.position)).toEqual([0, 1, 2, 3]);
    await page.context().close();
    expect(problems).toEqual([]);
  });

  it('two tabs of one participant: the second answer to a trial is refused, and that tab catches up', async () => {
    const first = await newPage();
    await consent(first);
    const id = await participantOf(first);
    const second = await first.context().newPage();
    await second.goto(`${base}/`);
    await second.waitForSelector('form.trial[data-position="0"][data-ready]');
    await answerByKeyboard(first, '1', 0);
    await second.bringToFront();
    await second.keyboard.press('2');
    await second.keyboard.press('Tab');
    await second.keyboard.press('Space');
    await second.keyboard.press('Enter');
    await second.waitForSelector('form.trial[data-position="1"][data-ready]');
    expect((await answersOf(id)).map((a) => a.response.choice)).toEqual(['joy']);
    await first.context().close();
    // The refusal (409) shows in the console as a failed load; nothing else may.
    expect(problems.filter((p) => !/status of 409/.test(p))).toEqual([]);
    problems.length = 0;
  });

  it('a refused answer says what is wrong and can be sent again; a stored id the server refuses starts over', async () => {
    const page = await newPage();
    await consent(page);
    const id = await participantOf(page);
    await page.keyboard.press('1');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Space');
    // A NUL character in the comment: the server refuses it (400), naming the field.
    await page.locator('textarea').evaluate((t) => {
      (t as HTMLTextAreaElement).value = 'a\u0000b';
    });
    await page.locator('button[type=submit]').click();
    await expect
      .poll(() => page.locator('.status').textContent())
      .toMatch(/Not saved: text \(your comment\) contains a NUL character/);
    expect(await page.locator('button[type=submit]').isDisabled()).toBe(false);
    expect(await answersOf(id)).toHaveLength(0);
    await page.locator('textarea').fill('ab');
    await page.locator('button[type=submit]').click();
    await page.waitForSelector('form.trial[data-position="1"][data-ready]');
    expect((await answersOf(id)).map((a) => a.free_text)).toEqual(['ab']);
    // The kept participant id is not one the server takes (400) or knows (404): a new start.
    const key = await page.evaluate(() => Object.keys(localStorage).find((k) => k.startsWith('grimace-study:'))!);
    for (const stored of ['not-a-uuid', '00000000-0000-4000-8000-000000000000']) {
      await page.evaluate(([k, v]) => localStorage.setItem(k!, JSON.stringify({ participantId: v })), [key, stored]);
      await page.reload();
      await page.waitForSelector('form.consent');
    }
    await page.context().close();
    expect(problems.filter((p) => !/status of 40[04]/.test(p))).toEqual([]);
    problems.length = 0;
  });

  it('a rating study by keyboard: Tab to each emotion, Space and arrows, Enter', async () => {
    // A second study in the same database (each study file version is its own row).
    const source = smallStudy({
      id: 'rating',
      demographics: [],
      intensity: undefined,
      freeText: undefined,
      question: { type: 'rating', labels: ['joy', 'fear', 'anger'] },
      stimuli: [
        { id: 'joy-50', emotions: { joy: 0.5 } },
        { id: 'anger-100', emotions: { anger: 1 } },
      ],
      attentionChecks: [],
    });
    const { study, faces } = await readStudyWithFaces(source, 'rating.json', undefined);
    const record = await registerStudy(run.db, study, source, softwareVersions());
    const rating = await startStudyServer({ db: run.db, record, faces, token: run.token });
    try {
      const page = await newPage(375);
      await page.goto(`${rating.url}/`);
      await page.waitForSelector('form.consent');
      await page.keyboard.press('Tab');
      await page.keyboard.press('Enter');
      for (const values of [
        [2, 0, 1],
        [0, 1, 4],
      ]) {
        await page.waitForSelector('form.trial[data-ready]');
        const at = await position(page);
        // The first group has the focus already.
        for (const [i, v] of values.entries()) {
          if (i > 0) await page.keyboard.press('Tab');
          await page.keyboard.press('Space');
          for (let k = 0; k < v; k++) await page.keyboard.press('ArrowRight');
        }
        await page.keyboard.press('Enter');
        await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), at);
      }
      await page.waitForSelector('.end');
      const rows = await run.db.query<{ response: unknown }>(
        'SELECT response FROM answers WHERE study_id = $1 ORDER BY position',
        [record.id],
      );
      expect(rows.map((r) => r.response)).toEqual([
        { ratings: { joy: 2, fear: 0, anger: 1 } },
        { ratings: { joy: 0, fear: 1, anger: 4 } },
      ]);
      await page.context().close();
    } finally {
      await rating.close();
    }
    expect(problems).toEqual([]);
  });
});

describe('the researcher page', () => {
  it('needs the token', async () => {
    const page = await newPage();
    await page.goto(`${base}/researcher`);
    await page.waitForSelector('form.token-form');
    await page.fill('#token', 'wrong');
    await page.keyboard.press('Enter');
    await expect.poll(() => page.locator('.token-form [role=alert]').textContent()).toMatch(/token is wrong/);
    expect(await page.locator('#confusion').count()).toBe(0);
    await page.context().close();
    // The refusals this test provoked, and nothing else.
    expect(problems.filter((p) => !/status of 403/.test(p))).toEqual([]);
    problems.length = 0;
  });

  it('a malformed or wrong token link shows the token form, saying so; a link pasted into the open page works', async () => {
    const page = await newPage();
    for (const hash of ['#token=%ZZ', '#token=', `#token=${run.token}x`]) {
      await page.goto(`${base}/researcher${hash}`);
      await expect
        .poll(() => page.locator('.token-form [role=alert]').textContent(), { message: hash })
        .toMatch(/this link's token is malformed or wrong/i);
      expect(page.url()).toBe(`${base}/researcher`);
    }
    // The same tab, a good link pasted: only the hash changes.
    await page.evaluate((t) => {
      location.hash = `token=${t}`;
    }, run.token);
    await page.waitForSelector('#confusion');
    await page.context().close();
    expect(problems.filter((p) => !/status of 403/.test(p))).toEqual([]);
    problems.length = 0;
  });

  it('shows the numbers a count from the CSV export gives', async () => {
    await simulateCrowd(base, 12, Infinity, 3);
    await simulateCrowd(base, 3, 2, 4); // some stop half-way
    const page = await newPage(1280);
    await page.goto(`${base}/researcher#token=${run.token}`);
    await page.waitForSelector('#confusion table');
    // The token leaves the address bar once read.
    expect(page.url()).toBe(`${base}/researcher`);

    const res = await fetch(`${base}/api/researcher/export.csv`, { headers: { Authorization: `Bearer ${run.token}` } });
    const rows = parseCsv(await res.text());
    const stat = (name: string) => page.locator(`[data-stat="${name}"]`).textContent();
    const people = (
      await run.db.query<{ n: number; done: number }>(
        'SELECT count(*)::int AS n, count(completed_at)::int AS done FROM participants WHERE study_id = $1',
        [run.record.id],
      )
    )[0]!;
    expect(await stat('participants')).toBe(String(people.n));
    expect(await stat('completed')).toBe(String(people.done));
    expect(await stat('answers')).toBe(String(rows.length));
    const checks = rows.filter((r) => r.kind === 'check');
    expect(await stat('checks')).toBe(`${checks.filter((r) => r.check_passed === 'true').length} of ${checks.length}`);

    const labels = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
    const stimuli = rows.filter((r) => r.kind === 'stimulus');
    // Confusion: rows of single-emotion stimuli (one "name:value" in the emotions column).
    for (const shown of labels) {
      const mine = stimuli.filter((r) => r.emotions!.split(' ').length === 1 && r.emotions!.startsWith(`${shown}:`));
      if (!mine.length) continue;
      expect(await page.locator(`[data-row-total="${shown}"]`).textContent()).toBe(String(mine.length));
      for (const answered of labels) {
        const count = mine.filter((r) => r[`chose_${answered}`] === '1').length;
        expect(
          await page.locator(`td[data-shown="${shown}"][data-answered="${answered}"]`).getAttribute('data-count'),
          `${shown} → ${answered}`,
        ).toBe(String(count));
      }
    }
    for (const id of ['joy-75', 'fear-100', 'joy+surprise']) {
      expect(await page.locator(`tr[data-stimulus="${id}"] td[data-n]`).textContent()).toBe(
        String(stimuli.filter((r) => r.stimulus_id === id).length),
      );
    }
    // Blends and response times are tables too, not only bars and boxes with tooltips.
    expect(await page.locator('table.blend-table tr[data-stimulus="joy+surprise"] td.num').first().textContent()).toBe(
      String(stimuli.filter((r) => r.stimulus_id === 'joy+surprise').length),
    );
    expect(await page.locator('table.rt-table tbody tr').count()).toBeGreaterThan(0);
    // A stimulus opens in the demo and the editor with the demo's hash.
    expect(
      await page
        .locator('tr[data-stimulus="joy+surprise"] a')
        .evaluateAll((as) => as.map((a) => a.getAttribute('href'))),
    ).toEqual(['http://127.0.0.1:8080/#joy=75&surprise=75', 'http://127.0.0.1:8080/editor.html#joy=75&surprise=75']);
    // The CSV download is the same export.
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download CSV' }).click(),
    ]);
    expect(download.suggestedFilename()).toBe('small-v1-answers.csv');
    await page.context().close();
    expect(problems).toEqual([]);
  });
});
