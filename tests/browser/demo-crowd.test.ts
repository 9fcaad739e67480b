// The crowd page (demo/crowd.html): 100 faces animating at once on one crowd canvas, as canvas
// elements or as SVG elements, the frame rate and the frame cache's hit rate on screen, in
// Debian's Chromium: it loads from the demo's link, draws, animates, measures, switches
// renderer and motion, pauses, honours reduced motion, and logs no errors.
import type { Browser, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { type DemoPage, canvasPicture, openPage, useDemo } from './demo-support.js';

const setup = useDemo();

/** Opens crowd.html (with a query), recording console errors and warnings, page errors and failed requests. */
function openCrowd(
  suffix = '',
  reducedMotion: 'reduce' | 'no-preference' = 'no-preference',
  viewport = { width: 1280, height: 900 },
): Promise<DemoPage> {
  return openPage(setup.browser, `${setup.server.url}crowd.html${suffix}`, {
    context: { reducedMotion, viewport },
    problems: { warnings: true, failedRequests: 'all' },
  });
}

const CANVAS = '#faces canvas';
const fps = async (page: Page) => Number(await page.locator('#fps').textContent());
/** How the faces are shown now: canvases and elements in the grid, and what the elements hold. */
const shown = (page: Page) =>
  page.evaluate(() => {
    const faces = document.querySelector('#faces')!;
    const els = [...faces.querySelectorAll('grimace-face')];
    return {
      renderer: (faces as HTMLElement).dataset.renderer,
      canvases: faces.querySelectorAll(':scope > canvas').length,
      elements: els.length,
      withSvg: els.filter((el) => el.shadowRoot?.querySelector('svg path')).length,
      withCanvas: els.filter((el) => el.getAttribute('renderer') === 'canvas' && el.shadowRoot?.querySelector('canvas'))
        .length,
      label: faces.getAttribute('aria-label'),
      role: faces.getAttribute('role'),
    };
  });

/** A worker crowd's bands, read through copies of their CSS size (the workers own them). */
const workerBands = (page: Page) =>
  page.evaluate(() => {
    let painted = 0,
      area = 0,
      digest = 0;
    const canvases = [...document.querySelectorAll<HTMLCanvasElement>('#faces .worker-crowd canvas')];
    for (const canvas of canvases) {
      const { width, height } = canvas.getBoundingClientRect();
      const copy = document.createElement('canvas');
      copy.width = Math.round(width);
      copy.height = Math.round(height);
      const ctx = copy.getContext('2d', { willReadFrequently: true })!;
      ctx.drawImage(canvas, 0, 0, copy.width, copy.height);
      const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i + 3]! > 0) painted++;
        digest = (Math.imul(digest, 31) + data[i]! + (data[i + 1]! << 8) + (data[i + 2]! << 16)) | 0;
      }
      area += copy.width * copy.height;
    }
    return { count: canvases.length, painted: area ? painted / area : 0, digest };
  });

/** Resolves once the picture (`read`) is the same over 400 ms: it never would while anything moves. */
async function standsStill(page: Page, read: () => Promise<{ digest: number }>): Promise<{ digest: number }> {
  let last = await read();
  await expect
    .poll(async () => {
      await page.waitForTimeout(400);
      const now = await read();
      const same = now.digest === last.digest;
      last = now;
      return same;
    })
    .toBe(true);
  return last;
}

describe('crowd page', () => {
  it('is linked from the demo page', async () => {
    const context = await setup.browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await page.goto(setup.server.url);
    await page.waitForSelector('html[data-ready="true"]');
    await page.locator('#crowd-link').click();
    await page.waitForSelector('html[data-ready="true"]');
    expect(new URL(page.url()).pathname).toBe('/crowd.html');
    await context.close();
  });

  it('draws 100 animating faces on one canvas, with the frame rate and the cache hit rate on screen', async () => {
    const c = await openCrowd();
    expect(await shown(c.page)).toMatchObject({
      renderer: 'crowd',
      canvases: 1,
      elements: 0,
      role: 'img',
      label: '100 animated faces, drawn on one canvas',
    });
    expect(await c.page.locator(CANVAS).getAttribute('aria-hidden')).toBe('true');
    // Drawn: a good part of the canvas is faces.
    await expect.poll(async () => (await canvasPicture(c.page, CANVAS)).painted).toBeGreaterThan(0.3);
    // The canvas covers 100 faces' boxes, 6:5 tall, at most 96 px wide.
    const size = await c.page
      .locator(CANVAS)
      .evaluate((el) => ({ w: el.getBoundingClientRect().width, h: el.getBoundingClientRect().height }));
    const cols = Math.ceil(size.w / 96),
      w = Math.floor(size.w / cols);
    expect(size.h).toBe(Math.ceil(100 / cols) * Math.round(w * 1.2));
    // Animating: the picture changes from one moment to the next.
    const a = await canvasPicture(c.page, CANVAS);
    await expect.poll(async () => (await canvasPicture(c.page, CANVAS)).digest).not.toBe(a.digest);
    // The frame rate, measured with requestAnimationFrame, and the cache's hit rate.
    await expect.poll(() => fps(c.page)).toBeGreaterThan(0);
    expect(await fps(c.page)).toBeLessThan(500);
    await expect.poll(() => c.page.locator('#hit-rate').textContent()).toMatch(/^\d+ %$/);
    expect(c.problems).toEqual([]);
    await c.close();
  });

  it("draws the crowd in workers, with its own repaint rate, and presets from the workers' caches", async () => {
    const c = await openCrowd('?renderer=workers');
    expect(await shown(c.page)).toMatchObject({
      renderer: 'workers',
      canvases: 0,
      elements: 0,
      label: '100 animated faces, drawn in workers',
    });
    const bands = () => workerBands(c.page);
    await expect.poll(async () => (await bands()).painted).toBeGreaterThan(0.3);
    const a = await bands();
    expect(a.count).toBe(2);
    await expect.poll(async () => (await bands()).digest).not.toBe(a.digest); // animating
    await expect.poll(() => fps(c.page)).toBeGreaterThan(0);
    expect(await fps(c.page)).toBeLessThan(500);
    await c.page.getByLabel('presets, no fade').check();
    expect(new URL(c.page.url()).search).toBe('?renderer=workers&motion=presets');
    await expect
      .poll(async () => parseInt((await c.page.locator('#hit-rate').textContent())!, 10))
      .toBeGreaterThanOrEqual(80);
    expect(c.problems).toEqual([]);
    await c.close();
  });

  it('switches between the crowd canvas, canvas elements and SVG elements, and to presets from the cache', async () => {
    const c = await openCrowd();
    await c.page.getByLabel('100 SVG elements').check();
    await expect
      .poll(() => shown(c.page))
      .toMatchObject({
        renderer: 'svg',
        canvases: 0,
        elements: 100,
        withSvg: 100,
        withCanvas: 0,
        label: '100 animated faces, drawn as SVG elements',
      });
    expect(new URL(c.page.url()).search).toBe('?renderer=svg');
    await expect.poll(() => c.page.locator('#hit-rate').textContent()).toBe('n/a');
    await expect.poll(() => fps(c.page)).toBeGreaterThan(0);

    await c.page.getByLabel('100 canvas elements').check();
    await expect
      .poll(() => shown(c.page))
      .toMatchObject({ renderer: 'canvas', canvases: 0, elements: 100, withCanvas: 100 });
    expect(new URL(c.page.url()).search).toBe('?renderer=canvas');
    await expect.poll(() => c.page.locator('#hit-rate').textContent()).toMatch(/^\d+ %$/);

    await c.page.getByLabel('one crowd canvas').check();
    await expect.poll(() => shown(c.page)).toMatchObject({ renderer: 'crowd', canvases: 1, elements: 0 });
    expect(new URL(c.page.url()).search).toBe('');
    await expect.poll(async () => (await canvasPicture(c.page, CANVAS)).painted).toBeGreaterThan(0.3);

    // Presets with no fade: after the first second, nearly every face comes from the frame cache.
    await c.page.getByLabel('presets, no fade').check();
    expect(new URL(c.page.url()).search).toBe('?motion=presets');
    await expect
      .poll(async () => parseInt((await c.page.locator('#hit-rate').textContent())!, 10))
      .toBeGreaterThanOrEqual(80);
    expect(c.problems).toEqual([]);
    await c.close();
  });

  it('opens in the mode its link says, pauses, and starts paused under reduced motion', async () => {
    const c = await openCrowd('?renderer=canvas&motion=presets');
    expect(await c.page.getByLabel('100 canvas elements').isChecked()).toBe(true);
    expect(await c.page.getByLabel('presets, no fade').isChecked()).toBe(true);
    await expect.poll(() => shown(c.page)).toMatchObject({ renderer: 'canvas', withCanvas: 100 });
    await c.close();

    const p = await openCrowd();
    const pause = p.page.locator('#pause');
    await pause.click();
    expect(await pause.getAttribute('aria-pressed')).toBe('true');
    expect(await pause.textContent()).toBe('Play');
    // The fades under way end (each 1.2 s at most); then the picture stands still: the same over
    // 400 ms (it never would, were the crowd still playing).
    let still = await canvasPicture(p.page, CANVAS);
    await expect
      .poll(async () => {
        await p.page.waitForTimeout(400);
        const now = await canvasPicture(p.page, CANVAS);
        const same = now.digest === still.digest;
        still = now;
        return same;
      })
      .toBe(true);
    await pause.click();
    await expect.poll(async () => (await canvasPicture(p.page, CANVAS)).digest).not.toBe(still.digest);
    expect(p.problems).toEqual([]);
    await p.close();

    const r = await openCrowd('', 'reduce');
    expect(await r.page.locator('#pause').textContent()).toBe('Play');
    await expect.poll(async () => (await canvasPicture(r.page, CANVAS)).painted).toBeGreaterThan(0.3);
    expect(r.problems).toEqual([]);
    await r.close();
  });

  for (const renderer of ['crowd', 'workers'] as const) {
    it(`a life switch: with the expressions paused, the faces blink on (${renderer})`, async () => {
      const c = await openCrowd(renderer === 'crowd' ? '' : '?renderer=workers', 'reduce'); // starts paused
      const read = renderer === 'crowd' ? () => canvasPicture(c.page, CANVAS) : () => workerBands(c.page);
      await expect.poll(async () => (await read()).painted).toBeGreaterThan(0.3);
      const still = await standsStill(c.page, read);
      await c.page.getByLabel('Life').check();
      expect(new URL(c.page.url()).searchParams.get('life')).toBe('on');
      // Blinks and glances: the picture changes, and again.
      let seen = still.digest;
      for (let i = 0; i < 3; i++) {
        await expect.poll(async () => (await read()).digest).not.toBe(seen);
        seen = (await read()).digest;
      }
      await c.page.getByLabel('Life').uncheck();
      expect(new URL(c.page.url()).searchParams.get('life')).toBe(null);
      await standsStill(c.page, read);
      expect(c.problems).toEqual([]);
      await c.close();
    });
  }

  it('gives every element the alive attribute with the life switch', async () => {
    const c = await openCrowd('?renderer=svg&life=on', 'reduce');
    expect(await c.page.getByLabel('Life').isChecked()).toBe(true);
    await expect
      .poll(() => c.page.evaluate(() => document.querySelectorAll('#faces grimace-face[alive]').length))
      .toBe(100);
    await c.page.getByLabel('Life').uncheck();
    expect(await c.page.evaluate(() => document.querySelectorAll('#faces grimace-face[alive]').length)).toBe(0);
    expect(c.problems).toEqual([]);
    await c.close();
  });

  it('fits a phone: the faces in columns across the width, the controls inside the page', async () => {
    const c = await openCrowd('', 'reduce', { width: 390, height: 844 });
    const fit = await c.page.evaluate(() => {
      const over = [...document.querySelectorAll('.crowd-controls *')].filter(
        (el) => el.getBoundingClientRect().right > document.documentElement.clientWidth,
      );
      const canvas = document.querySelector('#faces canvas')!.getBoundingClientRect();
      return {
        over: over.length,
        scrollWidth: document.documentElement.scrollWidth,
        width: document.documentElement.clientWidth,
        canvasRight: canvas.right,
      };
    });
    expect(fit.over).toBe(0);
    expect(fit.scrollWidth).toBe(fit.width);
    expect(fit.canvasRight).toBeLessThanOrEqual(fit.width);
    await expect.poll(async () => (await canvasPicture(c.page, CANVAS)).painted).toBeGreaterThan(0.3);
    expect(c.problems).toEqual([]);
    await c.close();
  });
});
