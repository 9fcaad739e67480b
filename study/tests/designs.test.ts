// The designs researchers use: practice trials (first, recorded, flagged, left out of the
// results), between-subject conditions balanced within 1 under 200 arrivals at once,
// Latin-square counterbalancing of blocks, timed exposure (fixation, exposure, mask, ITI;
// the frames achieved recorded), and translations (every text from the study file, `lang`).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import { exportRows } from '../src/analysis/export.js';
import { linkBases } from '../src/analysis/links.js';
import { summarise } from '../src/analysis/summary.js';
import { STUDY_DIR } from '../src/paths.js';
import { readStudy } from '../src/study/read.js';
import { TEXTS } from '../src/study/texts.js';
import { latinSquareRow, planTrials } from '../src/study/trials.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { backends } from './support/backends.js';
import { call } from './support/http.js';
import { smallStudy } from './support/studies.js';

describe('Latin squares', () => {
  for (const n of [2, 3, 4, 5, 6]) {
    it(`n = ${n}: every block once per row and per position, each block after every other equally often`, () => {
      const rows = Array.from({ length: n % 2 === 0 ? n : 2 * n }, (_, r) => latinSquareRow(n, r));
      for (const row of rows) expect([...row].sort()).toEqual([...Array(n).keys()]);
      for (let pos = 0; pos < n; pos++) expect(new Set(rows.map((r) => r[pos])).size).toBe(n);
      const follows = new Map<string, number>();
      for (const row of rows)
        for (let i = 1; i < n; i++)
          follows.set(`${row[i - 1]}>${row[i]}`, (follows.get(`${row[i - 1]}>${row[i]}`) ?? 0) + 1);
      expect(follows.size).toBe(n * (n - 1));
      expect(new Set(follows.values()).size).toBe(1);
      // The square repeats: participant n (or 2n) gets row 0 again.
      expect(latinSquareRow(n, rows.length)).toEqual(rows[0]);
    });
  }
});

describe('plans', () => {
  const study = readStudy(
    smallStudy({
      conditions: ['calm', 'quick'],
      order: { blocks: ['a', 'b', 'c'], counterbalance: 'latin', randomize: false },
      stimuli: [
        { id: 'try-1', emotions: { joy: 1 }, practice: true },
        { id: 'a1', emotions: { joy: 0.5 }, block: 'a' },
        { id: 'b1', emotions: { fear: 0.5 }, block: 'b' },
        { id: 'c1', emotions: { anger: 0.5 }, block: 'c', condition: 'calm' },
        { id: 'c2', emotions: { anger: 1 }, block: 'c', condition: 'quick' },
      ],
      attentionChecks: [{ id: 'check', after: 2, prompt: 'Choose anger.', answer: 'anger' }],
    }),
  );

  it("practice first and flagged; checks count the other trials; a condition sees its own stimuli; blocks in the square's row", () => {
    const calm0 = planTrials(study, 'p', { condition: 'calm', index: 0 });
    expect(calm0.map((t) => t.stimulusId)).toEqual(['try-1', 'a1', 'b1', 'check', 'c1']);
    expect(calm0.map((t) => t.practice === true)).toEqual([true, false, false, false, false]);
    expect(planTrials(study, 'p', { condition: 'calm', index: 1 }).map((t) => t.stimulusId)).toEqual([
      'try-1',
      'b1',
      'c1',
      'check',
      'a1',
    ]);
    expect(planTrials(study, 'p', { condition: 'quick', index: 0 }).map((t) => t.stimulusId)).toEqual([
      'try-1',
      'a1',
      'b1',
      'check',
      'c2',
    ]);
  });

  it('practice answers are left out of the results', () => {
    const trials = planTrials(study, 'p', { condition: 'calm', index: 0 });
    const record = { id: 1, version: 1, hash: 'h', study, source: '', software: {}, createdAt: new Date() };
    const answer = (position: number, choice: string) => ({
      answer_id: `a${position}`,
      participant_id: 'p',
      participant_number: 1,
      position,
      stimulus_id: trials[position]!.stimulusId,
      trial: trials[position]!,
      response: { choice },
      intensity: 3,
      free_text: null,
      rt_ms: 1000,
      check_passed: null,
      received_at: new Date(),
      display: null,
      demographics: {},
      client: { userAgent: '' },
      condition: 'calm',
    });
    const rows = exportRows(record, [answer(0, 'fear'), answer(1, 'joy')], linkBases());
    expect(rows.map((r) => [r.stimulus_id, r.practice, r.condition])).toEqual([
      ['try-1', true, 'calm'],
      ['a1', false, 'calm'],
    ]);
    const summary = summarise(study, rows);
    expect(summary.answers).toBe(1);
    expect(summary.stimuli.map((s) => s.id)).not.toContain('try-1');
    expect(summary.stimuli.find((s) => s.id === 'a1')!.n).toBe(1);
  });

  it('refuses a condition not listed, a mask without an exposure, a square of one block', () => {
    expect(() =>
      readStudy(
        smallStudy({
          conditions: ['x', 'y'],
          stimuli: [{ id: 'a', emotions: { joy: 1 }, condition: 'z' }, { id: 'b' }, { id: 'c' }],
        }),
      ),
    ).toThrow(/"z" is not in conditions/);
    expect(() =>
      readStudy(smallStudy({ stimuli: [{ id: 'a', emotions: { joy: 1 }, mask: 100 }, { id: 'b' }, { id: 'c' }] })),
    ).toThrow(/a mask follows a timed exposure/);
    expect(() =>
      readStudy(
        smallStudy({
          order: { blocks: ['a'], counterbalance: 'latin' },
          stimuli: [{ id: 'a', block: 'a' }, { id: 'b' }, { id: 'c' }],
        }),
      ),
    ).toThrow(/at least two blocks/);
    expect(() => readStudy(smallStudy({ texts: { nxet: 'Weiter' } }))).toThrow(
      /"nxet" is not a text of the participant page/,
    );
  });
});

for (const backend of backends()) {
  describe.skipIf(backend.unavailable !== undefined)(`assignment on ${backend.name}`, () => {
    let run: RunningStudy;
    beforeAll(async () => {
      run = await startStudy(
        smallStudy({
          conditions: ['a', 'b', 'c'],
          order: { blocks: ['x', 'y'], counterbalance: 'latin' },
          stimuli: [
            { id: 'x1', emotions: { joy: 1 }, block: 'x' },
            { id: 'y1', emotions: { fear: 1 }, block: 'y' },
            { id: 'z', emotions: { anger: 1 } },
          ],
          attentionChecks: [],
        }),
        (await backend.fresh()).options,
      );
    });
    afterAll(async () => {
      await run?.close();
      await backend.dispose();
    });

    it('200 participants arriving at once: conditions balanced within 1, Latin rows in turn within each', async () => {
      const replies = await Promise.all(
        Array.from({ length: 200 }, () =>
          call(run.server.url, 'POST', '/api/participants', { consent: true, demographics: { age: 30 } }),
        ),
      );
      expect(replies.every((r) => r.status === 201)).toBe(true);
      const rows = await run.db.query<{ condition: string; arrival: number; plan: { stimulusId: string }[] }>(
        'SELECT condition, arrival, plan FROM participants WHERE study_id = $1',
        [run.record.id],
      );
      const per = ['a', 'b', 'c'].map((c) => rows.filter((r) => r.condition === c));
      const sizes = per.map((p) => p.length);
      expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
      for (const p of per) {
        expect(p.map((r) => r.arrival).sort((x, y) => x - y)).toEqual([...p.keys()]);
        const xFirst = p.filter((r) => r.plan[0]!.stimulusId === 'x1').length;
        expect(Math.abs(xFirst - (p.length - xFirst))).toBeLessThanOrEqual(1);
        for (const r of p) expect(r.plan[0]!.stimulusId).toBe(r.arrival % 2 === 0 ? 'x1' : 'y1');
      }
    }, 120_000);
  });
}

describe('in Chromium', () => {
  let browser: Browser;
  let run: RunningStudy;
  const pg = backends()[0]!;
  beforeAll(async () => {
    [browser, run] = await Promise.all([
      launchChromium() as Promise<Browser>,
      (async () =>
        startStudy(
          smallStudy({
            demographics: [],
            intensity: undefined,
            freeText: undefined,
            attentionChecks: [],
            stimuli: [
              { id: 'brief', emotions: { fear: 1 }, exposure: 200, fixation: 300, mask: 150, iti: 100 },
              { id: 'still', emotions: { joy: 1 } },
            ],
            order: { randomize: false },
          }),
          (await pg.fresh()).options,
        ))(),
    ]);
  });
  afterAll(async () => {
    await browser?.close();
    await run?.close();
    await pg.dispose();
  });

  it('a timed exposure: blank, cross, the face for 200 ms, the mask; the frames achieved recorded', async () => {
    const page = await browser.newPage();
    // Records, per frame, what the face's place shows.
    await page.addInitScript(() => {
      const w = window as unknown as { __frames: { t: number; face: boolean; cross: boolean; mask: boolean }[] };
      w.__frames = [];
      const loop = (t: number): void => {
        const box = document.querySelector('.face-box') as HTMLElement | null;
        const face = box?.querySelector('grimace-face') as HTMLElement | null;
        if (box && face) {
          w.__frames.push({
            t,
            face: getComputedStyle(box).visibility === 'visible' && getComputedStyle(face).visibility === 'visible',
            cross: !!box.querySelector('.fixation'),
            mask: !!box.querySelector('.mask'),
          });
        }
        requestAnimationFrame(loop);
      };
      requestAnimationFrame(loop);
    });
    await page.goto(`${run.server.url}/`);
    await page.locator('form.consent button[type=submit]').click();
    await page.waitForSelector('form.trial[data-position="0"][data-ready]');
    await page.waitForFunction(() =>
      (window as unknown as { __frames: { mask: boolean }[] }).__frames.some((f) => f.mask),
    );
    await page.waitForFunction(() => !document.querySelector('.mask'));
    const frames = await page.evaluate(
      () => (window as unknown as { __frames: { t: number; face: boolean; cross: boolean; mask: boolean }[] }).__frames,
    );
    const firstCross = frames.findIndex((f) => f.cross);
    const firstFace = frames.findIndex((f) => f.face);
    const lastFace = frames.length - 1 - [...frames].reverse().findIndex((f) => f.face);
    const firstMask = frames.findIndex((f) => f.mask);
    expect(firstCross).toBeGreaterThanOrEqual(0);
    expect(firstCross).toBeLessThan(firstFace);
    expect(frames.slice(firstFace, lastFace + 1).every((f) => f.face && !f.cross)).toBe(true);
    expect(firstMask).toBeGreaterThan(lastFace);
    await page.getByLabel('fear').check();
    await page.locator('button[type=submit]').click();
    await page.waitForSelector('form.trial[data-position="1"][data-ready]');
    const [row] = await run.db.query<{ display: { exposureFrames: number; exposureMs: number } }>(
      "SELECT display FROM answers WHERE stimulus_id = 'brief'",
    );
    const { exposureFrames, exposureMs } = row!.display;
    // What was achieved: the recorder saw about as many frames with the face (its own rAF may differ by one).
    expect(Math.abs(exposureFrames - (lastFace - firstFace + 1))).toBeLessThanOrEqual(1);
    const deltas = frames
      .slice(firstFace, lastFace + 2)
      .map((f, i, a) => (i ? f.t - a[i - 1]!.t : 0))
      .slice(1);
    const longest = Math.max(...deltas);
    expect(Math.abs(exposureMs - 200)).toBeLessThanOrEqual(longest);
    await page.close();
  });

  it('translations: the German example sets lang and every text, the English defaults none', async () => {
    const de = JSON.parse(readFileSync(join(STUDY_DIR, 'examples/grimace-2009.de.json'), 'utf8')) as {
      texts: Record<string, string>;
    };
    expect(Object.keys(de.texts).sort()).toEqual(Object.keys(TEXTS).sort());
    const german = await startStudy(
      readFileSync(join(STUDY_DIR, 'examples/grimace-2009.de.json'), 'utf8'),
      (await pg.fresh()).options,
    );
    try {
      const page = await browser.newPage();
      await page.goto(`${german.server.url}/`);
      await page.waitForSelector('form.consent');
      expect(await page.evaluate(() => document.documentElement.lang)).toBe('de');
      await page.getByRole('button', { name: 'Ich stimme zu, los geht’s' }).click();
      await page.waitForSelector('form.trial[data-ready]');
      expect(await page.locator('button[type=submit]').textContent()).toBe('Weiter');
      expect(await page.locator('grimace-face').getAttribute('aria-label')).toBe('Gesicht 1 von 41');
      expect(await page.locator('.progress-text').textContent()).toBe('0 von 41');
      const text = await page.locator('main').innerText();
      for (const english of ['Next', 'Progress', 'joy', 'not at all', 'How much']) expect(text).not.toContain(english);
      expect(text).toContain('Freude');
      await page.close();
    } finally {
      await german.close();
    }
  });
});
