// The demo page (demo/, served by scripts/serve.mjs) in Debian's Chromium, driven like a person.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  canvasPicture,
  downloaded,
  facePaths,
  launchChromium,
  openDemo,
  sliderValues,
  startDemoServer,
  type DemoPage,
  type DemoServer,
} from './demo-support.js';

const fixtures = join(import.meta.dirname, '../fixtures/demo');
const PRIMARIES = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
/** The built-in face's emotions (the six primaries and any others, such as contempt) and named expressions. */
let EMOTIONS: string[];
let EXPRESSIONS: string[];
/** Every emotion slider at 0 except these. */
const sliders = (set: Record<string, number>) => ({ ...Object.fromEntries(EMOTIONS.map((e) => [e, 0])), ...set });

let server: DemoServer;
let browser: Browser;
let demo: DemoPage;
let neutral: string;

beforeAll(async () => {
  [server, browser] = await Promise.all([startDemoServer(), launchChromium()]);
  demo = await openDemo(browser, server.url);
  neutral = await facePaths(demo.page);
  [EMOTIONS, EXPRESSIONS] = await demo.page.evaluate(() => {
    const el = document.querySelector<HTMLElement & { emotionLabels: string[]; expressions: string[] }>('#face')!;
    return [[...el.emotionLabels], [...el.expressions]];
  });
});

afterAll(async () => {
  await demo?.close();
  await browser?.close();
  await server?.close();
});

/** Sets fade to 0 so that buttons and presets change the face at once. */
async function noFade(d: DemoPage): Promise<void> {
  await d.page.locator('#fade').fill('0');
}

describe('demo page', () => {
  it('loads with a slider per emotion, the presets, and no console errors or failed requests', async () => {
    const d = await openDemo(browser, server.url);
    await d.page.waitForTimeout(300);
    expect(d.problems).toEqual([]);
    expect(EMOTIONS).toEqual(expect.arrayContaining(PRIMARIES));
    expect(Object.keys(await sliderValues(d.page)).sort()).toEqual([...EMOTIONS].sort());
    // The six primaries, their fifteen blends, then the other emotions and the named expressions.
    const count = 6 + 15 + (EMOTIONS.length - 6) + EXPRESSIONS.length;
    expect(await d.page.locator('#preset-grid .preset').count()).toBe(count);
    // The presets' faces: one canvas over the grid (hidden from assistive technology: the
    // buttons carry the names), a face drawn in each button's face box.
    const presets = d.page.locator('#preset-grid canvas.preset-faces');
    expect(await presets.getAttribute('aria-hidden')).toBe('true');
    expect(await presets.getAttribute('data-faces')).toBe(String(count));
    expect(
      await d.page.locator('#preset-grid .preset').evaluateAll((bs) => bs.every((b) => b.textContent!.trim() !== '')),
    ).toBe(true);
    const drawnIn = await d.page.evaluate(() => {
      const canvas = document.querySelector<HTMLCanvasElement>('#preset-grid canvas.preset-faces')!;
      const origin = canvas.getBoundingClientRect(),
        k = canvas.width / origin.width;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      return [...document.querySelectorAll('#preset-grid .preset-face')].map((spot) => {
        const r = spot.getBoundingClientRect();
        // The middle of the box (the nose, on every face) is painted; a corner is not.
        const at = (x: number, y: number) =>
          data[(Math.round((y - origin.top) * k) * canvas.width + Math.round((x - origin.left) * k)) * 4 + 3]!;
        return at(r.left + r.width / 2, r.top + r.height / 2) > 0 && at(r.left + 1, r.top + 1) === 0;
      });
    });
    expect(drawnIn).toEqual(Array(count).fill(true));
    expect(await d.page.locator('#expression').textContent()).toBe('neutral');
    expect(neutral).toContain('M');
    await d.close();
  });

  it('moves the face and the shown value with each slider', async () => {
    const { page } = demo;
    for (const emotion of EMOTIONS) {
      const row = page.locator(`.slider[data-emotion="${emotion}"]`);
      await row.locator('input').fill('80');
      await expect.poll(() => row.locator('output').textContent()).toBe('80 %');
      const moved = await facePaths(page);
      expect(moved, emotion).not.toBe(neutral);
      expect(await page.locator('#expression').textContent()).toBe(`${emotion} 80%`);
      expect(await page.evaluate(() => location.hash)).toBe(`#${emotion}=80`);
      await row.locator('input').fill('0');
      expect(await facePaths(page), `${emotion} back to 0`).toBe(neutral);
    }
    expect(demo.problems).toEqual([]);
  });

  it('moves a slider with the keyboard', async () => {
    const { page } = demo;
    const input = page.locator('.slider[data-emotion="joy"] input');
    await input.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    expect((await sliderValues(page)).joy).toBe(5);
    expect(await page.locator('.slider[data-emotion="joy"] output').textContent()).toBe('5 %');
    const five = await facePaths(page);
    expect(five).not.toBe(neutral);
    await page.keyboard.press('End');
    expect((await sliderValues(page)).joy).toBe(100);
    expect(await facePaths(page)).not.toBe(five);
    await page.keyboard.press('Home');
    expect((await sliderValues(page)).joy).toBe(0);
    expect(await facePaths(page)).toBe(neutral);
  });

  it('shows a random expression of one or two emotions, and resets to neutral', async () => {
    const { page } = demo;
    await noFade(demo);
    for (let i = 0; i < 3; i++) {
      await page.locator('#random').click();
      const values = await sliderValues(page);
      const active = Object.values(values).filter((v) => v > 0);
      expect(active.length).toBeGreaterThanOrEqual(1);
      expect(active.length).toBeLessThanOrEqual(2);
      await expect.poll(() => facePaths(page)).not.toBe(neutral);
    }
    await page.locator('#reset').click();
    expect(Object.values(await sliderValues(page)).every((v) => v === 0)).toBe(true);
    await expect.poll(() => facePaths(page)).toBe(neutral);
    expect(await page.evaluate(() => location.hash)).toBe('');
  });

  it('shows a preset when it is clicked: sliders and face', async () => {
    const { page } = demo;
    await noFade(demo);
    await page.locator('.preset[data-preset="joy + surprise"]').click();
    const values = await sliderValues(page);
    expect(values).toEqual(sliders({ joy: 100, surprise: 100 }));
    await expect
      .poll(() => page.locator('.preset[data-preset="joy + surprise"]').getAttribute('aria-pressed'))
      .toBe('true');
    const blended = await facePaths(page);
    expect(blended).not.toBe(neutral);
    // The same face as moving the two sliders by hand.
    const other = await openDemo(browser, server.url);
    await other.page.locator('.slider[data-emotion="joy"] input').fill('100');
    await other.page.locator('.slider[data-emotion="surprise"] input').fill('100');
    expect(await facePaths(other.page)).toBe(blended);
    await other.close();
    await page.locator('#reset').click();
  });

  it('round-trips the hash: a link with a hash opens with those sliders and that face', async () => {
    const byHand = await openDemo(browser, server.url);
    await byHand.page.locator('.slider[data-emotion="joy"] input').fill('75');
    await byHand.page.locator('.slider[data-emotion="surprise"] input').fill('50');
    const hash = await byHand.page.evaluate(() => location.hash);
    expect(hash).toBe('#joy=75&surprise=50');
    const expected = await facePaths(byHand.page);
    await byHand.close();

    const linked = await openDemo(browser, server.url, hash);
    expect(await sliderValues(linked.page)).toEqual(sliders({ joy: 75, surprise: 50 }));
    expect(await linked.page.locator('#expression').textContent()).toBe('joy 75%, surprise 50%');
    expect(await facePaths(linked.page)).toBe(expected);
    const snippet = await linked.page.locator('#snippet').textContent();
    expect(snippet).toContain('<grimace-face emotions="joy:0.75 surprise:0.5"></grimace-face>');
    expect(snippet).toContain('face.setEmotion({ joy: 0.75, surprise: 0.5 }, 0.6);');
    expect(linked.problems).toEqual([]);
    await linked.close();
  });

  it('downloads the face as a standalone SVG', async () => {
    const d = await openDemo(browser, server.url, '#anger=100');
    const [download] = await Promise.all([d.page.waitForEvent('download'), d.page.locator('#download-svg').click()]);
    expect(download.suggestedFilename()).toBe('grimace-anger100.svg');
    const svg = (await downloaded(download)).toString('utf8');
    expect(svg).toMatch(/<svg[^>]*xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    expect(svg).toMatch(/viewBox="[-\d.]+ [-\d.]+ [\d.]+ [\d.]+"/);
    expect(svg.trimEnd()).toMatch(/<\/svg>$/);
    expect((svg.match(/<path /g) ?? []).length).toBeGreaterThan(10);
    expect(svg).not.toContain('NaN');
    // Well-formed: the browser's XML parser accepts it.
    const parsed = await d.page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      return doc.querySelector('parsererror') ? 'error' : doc.documentElement.localName;
    }, svg);
    expect(parsed).toBe('svg');
    await d.close();
  });

  it('downloads the face as a decodable PNG', async () => {
    const d = await openDemo(browser, server.url, '#joy=60');
    const [download] = await Promise.all([d.page.waitForEvent('download'), d.page.locator('#download-png').click()]);
    expect(download.suggestedFilename()).toBe('grimace-joy60.png');
    const png = PNG.sync.read(await downloaded(download));
    expect(png.width).toBeGreaterThan(50);
    expect(png.height).toBeGreaterThan(50);
    // Not blank: some pixels are opaque.
    let opaque = 0;
    for (let i = 3; i < png.data.length; i += 4) if (png.data[i]! > 200) opaque++;
    expect(opaque).toBeGreaterThan(png.width * png.height * 0.1);
    await d.close();
  });

  it('shows the line of a broken facedata file and keeps the face', async () => {
    const d = await openDemo(browser, server.url, '#joy=50');
    const before = await facePaths(d.page);
    await d.page.locator('#files').setInputFiles({
      name: 'broken-face.xml',
      mimeType: 'application/xml',
      buffer: readFileSync(join(fixtures, 'broken-face.xml')),
    });
    const errors = d.page.locator('#errors');
    await expect.poll(() => errors.isVisible()).toBe(true);
    const text = await errors.textContent();
    expect(text).toContain('broken-face.xml, line 67');
    expect(text).toContain('corners_dwn');
    expect(await facePaths(d.page)).toBe(before);
    expect((await sliderValues(d.page)).joy).toBe(50);
    expect(await d.page.locator('#face-name').textContent()).toBe('the built-in face');
    await d.close();
  });

  it('loads a valid facedata file, then returns to the built-in face', async () => {
    const d = await openDemo(browser, server.url);
    await d.page.locator('#files').setInputFiles({
      name: 'button-face.xml',
      mimeType: 'application/xml',
      buffer: readFileSync(join(fixtures, 'button-face.xml')),
    });
    await expect.poll(() => d.page.locator('#face-name').textContent()).toBe('button-face.xml');
    expect(await d.page.locator('#errors').isVisible()).toBe(false);
    const custom = await facePaths(d.page);
    expect(custom).not.toBe(neutral);
    expect(Object.keys(await sliderValues(d.page))).toEqual(['joy', 'sadness']);
    expect(await d.page.locator('#preset-grid .preset').count()).toBe(3);
    expect(await d.page.locator('#preset-grid canvas.preset-faces').getAttribute('data-faces')).toBe('3');
    await d.page.locator('.slider[data-emotion="joy"] input').fill('100');
    expect(await facePaths(d.page)).not.toBe(custom);

    await d.page.locator('#builtin').click();
    expect(Object.keys(await sliderValues(d.page)).length).toBe(EMOTIONS.length);
    await d.page.locator('.slider[data-emotion="joy"] input').fill('0');
    expect(await facePaths(d.page)).toBe(neutral);
    expect(d.problems).toEqual([]);
    await d.close();
  });
});

describe('demo page, theme and drag-and-drop', () => {
  it('applies a named skin tone and a hair colour, and puts them in the snippet', async () => {
    const d = await openDemo(browser, server.url, '#joy=40');
    const style = (name: string, sel = '#face') =>
      d.page.evaluate(
        ([s, n]) => getComputedStyle(document.querySelector(s!)!).getPropertyValue(n!).trim(),
        [sel, name],
      );
    const presetsBefore = await canvasPicture(d.page, '#preset-grid canvas.preset-faces');
    await d.page.locator('#skin-tone').selectOption('brown');
    expect(await d.page.locator('#face').getAttribute('skin')).toBe('brown');
    const tone = await style('--grimace-skin');
    expect(tone).toMatch(/^#[0-9a-f]{6}$/);
    // The presets' faces are drawn on one canvas over the grid: it takes the tone's colours, and draws them.
    const presets = '#preset-grid canvas.preset-faces';
    expect(await style('--grimace-skin', presets)).toBe(tone);
    await expect.poll(async () => (await canvasPicture(d.page, presets)).digest).not.toBe(presetsBefore.digest);
    expect(await d.page.locator('#theme-skin').inputValue()).toBe(tone);
    // A picked colour wins over the tone's own hair colour, on the big face and the presets.
    await d.page.locator('#theme-hair').fill('#d4a017');
    expect(await style('--grimace-hair')).toBe('#d4a017');
    expect(await style('--grimace-hair', presets)).toBe('#d4a017');
    const snippet = await d.page.locator('#snippet').textContent();
    expect(snippet).toContain(
      '<grimace-face emotions="joy:0.4" skin="brown" style="--grimace-hair: #d4a017"></grimace-face>',
    );
    await d.page.locator('#theme-reset').click();
    expect(await d.page.locator('#face').getAttribute('skin')).toBe(null);
    expect(await style('--grimace-hair')).not.toBe('#d4a017');
    expect(d.problems).toEqual([]);
    await d.close();
  });

  it('loads a face dropped onto the drop zone', async () => {
    const d = await openDemo(browser, server.url);
    await d.page.evaluate(
      (xml) => {
        const data = new DataTransfer();
        data.items.add(new File([xml], 'dropped-face.xml', { type: 'application/xml' }));
        document
          .querySelector('#drop')!
          .dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
      },
      readFileSync(join(fixtures, 'button-face.xml'), 'utf8'),
    );
    await expect.poll(() => d.page.locator('#face-name').textContent()).toBe('dropped-face.xml');
    expect(await facePaths(d.page)).not.toBe(neutral);
    await d.close();
  });
});

describe('demo: gaze and life', () => {
  it('follows the pointer and lives with its switches, and stops with them', async () => {
    const d = await openDemo(browser, server.url);
    const face = d.page.locator('#face');
    const still = await facePaths(d.page);
    await d.page.getByLabel('Eyes follow the pointer').check();
    expect(await face.getAttribute('gaze')).toBe('pointer');
    await d.page.getByLabel('Alive').check();
    expect(await face.getAttribute('alive')).toBe('');
    // It blinks (slower, under the reduced motion these pages open with): the drawing changes, the expression does not.
    await expect.poll(() => facePaths(d.page)).not.toBe(still);
    expect(await d.page.locator('#expression').textContent()).toBe('neutral');
    await d.page.getByLabel('Alive').uncheck();
    await d.page.getByLabel('Eyes follow the pointer').uncheck();
    expect(await face.getAttribute('alive')).toBe(null);
    expect(await face.getAttribute('gaze')).toBe(null);
    await expect.poll(() => facePaths(d.page)).toBe(still); // straight ahead, eyes open
    expect(d.problems).toEqual([]);
    await d.close();
  });
});
