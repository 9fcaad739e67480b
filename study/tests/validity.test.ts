// Validity of a participant run in Chromium, on a phone-sized screen (375×667, 2× pixels, by
// touch): nothing in the DOM, the accessibility tree, the URLs or the participant API's traffic
// names a stimulus, an emotion or an intensity; every trial starts with the whole face in
// view; an in-page frame recorder sees only the trial's own face (never the default face
// first), a fade that morphs over many frames, and the export records what was drawn.
import { copyFileSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import { getDefaultFace } from 'grimace-face';
import { REPO_DIR } from '../src/paths.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { pgliteBackend } from './support/backends.js';

/** The built-in face's files, in its order (facedata/index.json). */
const FILES: string[] = JSON.parse(readFileSync(join(REPO_DIR, 'facedata/index.json'), 'utf8')).files;
const LABELS = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
const STIMULI = [
  { id: 'fear-70-rosa', emotions: { fear: 0.7 }, face: 'rosa', fade: 1.5 },
  { id: 'joy-50-custom', emotions: { joy: 0.5 }, face: { facedata: FILES }, fade: 1.5 },
  { id: 'mood-pleasant', mood: [0.6, 0.4] },
  { id: 'sadness-surprise', emotions: { sadness: 1, surprise: 0.5 } },
];

function study(overrides: Record<string, unknown> = {}): string {
  return JSON.stringify(
    {
      id: 'validity',
      title: 'Faces',
      consent: { text: 'You will see some faces.' },
      question: { type: 'single', labels: LABELS },
      intensity: { min: 1, max: 5 },
      stimuli: STIMULI,
      attentionChecks: [
        { id: 'attention-1', after: 2, prompt: 'Attention check: choose the third answer.', answer: 'fear' },
      ],
      end: { completionCode: 'DONE-1' },
      ...overrides,
    },
    null,
    2,
  );
}

/** Records, on every animation frame, what the trial's face box shows. */
const FRAME_RECORDER = () => {
  const w = window as unknown as { __frames: unknown[] };
  w.__frames = [];
  const hash = (s: string): number => {
    let h = 0x811c9dc5;
    for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193);
    return h >>> 0;
  };
  const loop = (t: number): void => {
    const el = document.querySelector('grimace-face') as
      (HTMLElement & { face?: { definition: { files: string[] } }; faceName: string }) | null;
    const box = el?.parentElement;
    if (el && box) {
      const svg = el.shadowRoot?.querySelector('svg');
      w.__frames.push({
        t,
        position: Number(document.querySelector('form.trial')?.getAttribute('data-position')),
        visible: getComputedStyle(box).visibility === 'visible',
        files: el.face?.definition.files.join(' ') ?? '',
        faceName: el.faceName,
        drawing: svg ? hash(svg.outerHTML) : 0,
      });
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
};

interface Frame {
  t: number;
  position: number;
  visible: boolean;
  files: string;
  faceName: string;
  drawing: number;
}

let browser: Browser;
let run: RunningStudy;
const pglite = pgliteBackend();
const dir = mkdtempSync(join(tmpdir(), 'study-validity-'));
for (const f of [...FILES, 'hair.svg']) copyFileSync(join(REPO_DIR, 'facedata', f), join(dir, f));
const problems: string[] = [];

beforeAll(async () => {
  [browser, run] = await Promise.all([
    launchChromium() as Promise<Browser>,
    (async () => startStudy(study(), (await pglite.fresh()).options, dir))(),
  ]);
});
afterAll(async () => {
  await browser?.close();
  await run?.close();
  await pglite.dispose();
  rmSync(dir, { recursive: true, force: true });
});

async function phone(
  options: Parameters<Browser['newContext']>[0] = {},
): Promise<{ context: BrowserContext; page: Page; traffic: string[]; urls: string[] }> {
  const context = await browser.newContext({
    viewport: { width: 375, height: 667 },
    deviceScaleFactor: 2,
    hasTouch: true,
    isMobile: true,
    ...options,
  });
  await context.addInitScript(FRAME_RECORDER);
  const page = await context.newPage();
  const traffic: string[] = [];
  const urls: string[] = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
  page.on('request', (r) => urls.push(r.url()));
  page.on('response', (r) => r.status() === 404 && problems.push(`404: ${r.url()}`));
  page.on('response', async (r) => {
    if (!new URL(r.url()).pathname.startsWith('/api/')) return;
    const text = await r.text().catch(() => '');
    // The study's question (its labels) and the check's instruction are meant to be read.
    const json = JSON.parse(text || '{}') as Record<string, unknown>;
    delete json.question;
    if (Array.isArray(json.trials))
      json.trials = (json.trials as Record<string, unknown>[]).map(({ prompt: _, ...t }) => t);
    traffic.push(JSON.stringify(json));
  });
  return { context, page, traffic, urls };
}

const participantOf = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const key = Object.keys(localStorage).find((k) => k.startsWith('grimace-study:'))!;
    return JSON.parse(localStorage.getItem(key)!).participantId as string;
  });

/** What a person or a screen reader can find on the page, less the question's own controls. */
async function visibleParts(page: Page): Promise<{ dom: string; text: string; aria: string; answerAria: string }> {
  const dom = await page.evaluate(() => {
    const copy = document.documentElement.cloneNode(true) as HTMLElement;
    copy.querySelectorAll('.answer').forEach((a) => a.remove());
    const shadow = [...document.querySelectorAll('grimace-face')].map((f) => f.shadowRoot?.innerHTML ?? '').join('');
    return copy.outerHTML + shadow + document.title + location.href;
  });
  const aria = [
    await page.locator('.face-box').ariaSnapshot(),
    await page.locator('.progress').ariaSnapshot(),
    await page.locator('.actions').ariaSnapshot(),
  ].join('\n');
  const answerAria = await page.locator('.answer').ariaSnapshot();
  const text = await page.evaluate(() =>
    [...document.querySelectorAll('main > form > :not(.answer)')]
      .map(
        (e) =>
          (e as HTMLElement).innerText +
          [...e.querySelectorAll('*')].map((x) => [...x.attributes].map((a) => a.value).join(' ')).join(' '),
      )
      .join('\n'),
  );
  return { dom, text, aria, answerAria };
}

describe('a whole participant run on a phone, by touch', () => {
  for (const [width, height] of [
    [375, 667],
    [390, 844],
  ] as const)
    it(`at ${width}×${height}: tells nothing of the answer, keeps the face in view, and records what was drawn`, async () => {
      const { context, page, traffic, urls } = await phone({ viewport: { width, height } });
      await page.goto(`${run.server.url}/`);
      await page.locator('form.consent button[type=submit]').tap();
      const faceNames = getDefaultFace().emotions;
      const secrets = [...STIMULI.map((s) => s.id), 'attention-1', ...faceNames, 'pleasant'];
      const answerParts = new Set<string>();
      const drawn: Record<string, number>[] = [];
      const total = STIMULI.length + 1;
      for (let n = 0; n < total; n++) {
        await page.waitForSelector(`form.trial[data-position="${n}"][data-ready]`);
        // The whole face is in view on the trial's first frame (the page was scrolled down to the last button).
        const rect = await page.locator('grimace-face').evaluate((el) => {
          const r = el.getBoundingClientRect();
          return { top: r.top, bottom: r.bottom, height: r.height, viewport: innerHeight };
        });
        expect(rect.top, `trial ${n}`).toBeGreaterThanOrEqual(0);
        expect(rect.bottom, `trial ${n}`).toBeLessThanOrEqual(rect.viewport);
        expect(rect.height).toBeGreaterThan(150);
        const parts = await visibleParts(page);
        expect(parts.aria).toContain(`img "face ${n + 1} of ${total}"`);
        for (const word of secrets) {
          expect(parts.dom.toLowerCase(), `DOM, trial ${n}: ${word}`).not.toContain(word.toLowerCase());
          expect(parts.aria.toLowerCase(), `accessibility tree, trial ${n}: ${word}`).not.toContain(word.toLowerCase());
        }
        // No percentage but the progress bar's width.
        expect(parts.text + parts.aria).not.toMatch(/(?<![\d.]|width: )\d+(\.\d+)?\s?%/);
        if (n !== 2) answerParts.add(parts.answerAria);
        // What the face shows once its fade is over, for the export's row below.
        await page.waitForFunction(
          () =>
            !(document.querySelector('grimace-face') as unknown as { grimace: { animating: boolean } }).grimace
              .animating,
        );
        drawn.push(
          await page
            .locator('grimace-face')
            .evaluate((el) => (el as unknown as { getEmotion(): Record<string, number> }).getEmotion()),
        );
        await page
          .locator('.choices label')
          .nth(n === 2 ? 2 : 0)
          .tap();
        await page.locator('.intensity .scale-option').nth(2).tap();
        // A person scrolls down to the button, as far as the page goes.
        await page.mouse.wheel(0, 2000);
        await page.waitForFunction(() => scrollY > 0 || document.documentElement.scrollHeight <= innerHeight);
        await page.locator('button[type=submit]').tap();
        await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), n);
      }
      await page.waitForSelector('.end');
      expect(await page.locator('.code strong').textContent()).toBe('DONE-1');
      // The question is the same under every face: it cannot carry the answer.
      expect(answerParts.size).toBe(1);
      for (const word of secrets) {
        for (const text of traffic) expect(text, `network: ${word}`).not.toContain(word);
        for (const url of urls) expect(url, `URL: ${word}`).not.toContain(word);
      }

      // The frame recorder: each trial's visible frames show only its own face.
      const id = await participantOf(page);
      const plan = (
        await run.db.query<{ plan: { position: number; stimulusId: string; fade: number }[] }>(
          'SELECT plan FROM participants WHERE id = $1',
          [id],
        )
      )[0]!.plan;
      const frames = (await page.evaluate(() => (window as unknown as { __frames: Frame[] }).__frames)) as Frame[];
      const positionOf = (stimulus: string): number => plan.find((t) => t.stimulusId === stimulus)!.position;
      const shown = (p: number): Frame[] => frames.filter((f) => f.position === p && f.visible);
      const rosa = shown(positionOf('fear-70-rosa'));
      expect(rosa.length).toBeGreaterThan(0);
      expect(rosa.every((f) => f.faceName === 'rosa')).toBe(true);
      // The fade morphs: many different drawings, not one jump (more than 10, or than half the
      // frames a busy machine drew in the fade's 1.5 s, when it drew fewer than 20).
      const morphs = (list: Frame[]): void => {
        const during = list.filter((f) => f.t <= list[0]!.t + 1500);
        expect(during.length).toBeGreaterThan(2);
        expect(new Set(during.map((f) => f.drawing)).size).toBeGreaterThan(Math.min(10, during.length / 2));
      };
      morphs(rosa);
      const custom = shown(positionOf('joy-50-custom'));
      expect(custom.length).toBeGreaterThan(0);
      expect(
        custom.every((f) => f.files === FILES.map((x) => `/files/${x}`).join(' ')),
        'the custom face, never the default first',
      ).toBe(true);
      // A loaded face fades like a built-in one.
      morphs(custom);
      expect(
        new Set(shown(positionOf('sadness-surprise')).map((f) => f.drawing)).size,
        'a still face is one drawing',
      ).toBe(1);
      for (const stimulus of ['mood-pleasant', 'sadness-surprise'])
        expect(shown(positionOf(stimulus)).every((f) => f.faceName === '' && f.files !== '')).toBe(true);

      // The export says what was drawn, on this screen.
      const res = await fetch(`${run.server.url}/api/researcher/export.json`, {
        headers: { Authorization: `Bearer ${run.token}` },
      });
      const rows = ((await res.json()) as { answers: Record<string, unknown>[] }).answers.filter(
        (r) => r.participant === id,
      );
      expect(rows).toHaveLength(total);
      for (const r of rows) {
        expect(r).toMatchObject({
          in_view: true,
          viewport: [width, height],
          dpr: 2,
          user_agent: expect.stringMatching(/Chrome/),
        });
        const [w, h] = r.face_css as [number, number];
        expect(w).toBeLessThanOrEqual(width);
        expect(r.face_device).toEqual([Math.round(w * 2), Math.round(h * 2)]);
      }
      // The row says what the face drew.
      for (const r of rows)
        if (r.kind === 'stimulus' && r.mood === null)
          expect(drawn[r.position as number], String(r.stimulus_id)).toEqual(r.shown);
      const byId = Object.fromEntries(rows.map((r) => [r.stimulus_id, r]));
      expect(byId['fear-70-rosa']).toMatchObject({ face: 'rosa', fade: 1.5, fade_played: 1.5, shown: { fear: 0.7 } });
      expect(byId['joy-50-custom']).toMatchObject({ face: FILES.join(' '), fade_played: 1.5 });
      await context.close();
      expect(problems).toEqual([]);
    });

  it('under reduced motion the fade is skipped, and the export says 0', async () => {
    const { context, page } = await phone({ reducedMotion: 'reduce' });
    await page.goto(`${run.server.url}/`);
    await page.locator('form.consent button[type=submit]').tap();
    const id = await participantOf(page).catch(async () => {
      await page.waitForSelector('form.trial');
      return participantOf(page);
    });
    const plan = (
      await run.db.query<{ plan: { position: number; stimulusId: string }[] }>(
        'SELECT plan FROM participants WHERE id = $1',
        [id],
      )
    )[0]!.plan;
    const at = plan.find((t) => t.stimulusId === 'fear-70-rosa')!.position;
    for (let n = 0; n <= at; n++) {
      await page.waitForSelector(`form.trial[data-position="${n}"][data-ready]`);
      await page
        .locator('.choices label')
        .nth(n === 2 ? 2 : 0)
        .tap();
      await page.locator('.intensity .scale-option').nth(2).tap();
      await page.locator('button[type=submit]').tap();
      await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), n);
    }
    const frames = (await page.evaluate(() => (window as unknown as { __frames: Frame[] }).__frames)) as Frame[];
    const visible = frames.filter((f) => f.position === at && f.visible);
    expect(new Set(visible.map((f) => f.drawing)).size, 'one drawing: no fade').toBe(1);
    const [row] = await run.db.query<{ display: { fadePlayed: number } }>(
      'SELECT display FROM answers WHERE participant_id = $1 AND position = $2',
      [id, at],
    );
    expect(row!.display.fadePlayed).toBe(0);
    await context.close();
    expect(problems).toEqual([]);
  });
});
