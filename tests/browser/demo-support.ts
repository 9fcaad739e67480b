// Shared by the demo's browser tests: the demo server (scripts/serve.mjs), a demo page that
// records what goes wrong in it (console errors, page errors, failed requests, HTTP errors), and a
// small pixel comparison for the visual tests. Chromium is launched by the shared harness.
import type { Browser, BrowserContext, BrowserContextOptions, Download, Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { startServer } from '../../scripts/serve.mjs';

export interface DemoServer {
  url: string;
  close(): Promise<void>;
}

/**
 * The demo server and Chromium for a test file: started before its tests, closed after them.
 * The browser is the suite's shared one, or with `ownBrowser`, one of the file's own.
 */
export function useDemo(options: { ownBrowser?: boolean } = {}): {
  readonly server: DemoServer;
  readonly browser: Browser;
} {
  const demo = {} as { server: DemoServer; browser: Browser };
  beforeAll(async () => {
    [demo.server, demo.browser] = await Promise.all([
      startDemoServer(),
      launchChromium({ own: options.ownBrowser ?? false }),
    ]);
  });
  afterAll(async () => {
    await demo.browser?.close();
    await demo.server?.close();
  });
  return demo;
}

/** The demo server; the demo bundle is already built (tests/global-setup.ts). */
export function startDemoServer(): Promise<DemoServer> {
  return startServer({ port: 0, build: false });
}

import { launchChromium } from './harness.js';

export { launchChromium };

export interface DemoPage {
  page: Page;
  context: BrowserContext;
  /** What went wrong in the page so far, one line each (see recordProblems). */
  problems: string[];
  close(): Promise<void>;
}

/** What counts as a problem in a page beyond console errors, page errors and HTTP errors. */
export interface ProblemRules {
  /** console.warn messages too. */
  readonly warnings?: boolean;
  /** Failed requests: every one, every one but blob: URLs (the default), or none. */
  readonly failedRequests?: 'all' | 'not-blob' | 'none';
}

/**
 * Records what goes wrong in `page` from now on, into the array returned: `console error: …`
 * (and `console warning: …`), `pageerror: …`, `requestfailed: URL reason` and `HTTP status: URL`.
 */
export function recordProblems(page: Page, rules: ProblemRules = {}): string[] {
  const problems: string[] = [];
  const failed = rules.failedRequests ?? 'not-blob';
  page.on('console', (m) => {
    if (m.type() === 'error' || (rules.warnings && m.type() === 'warning'))
      problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => {
    if (failed === 'all' || (failed === 'not-blob' && !r.url().startsWith('blob:')))
      problems.push(`requestfailed: ${r.url()} ${r.failure()?.errorText ?? ''}`);
  });
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  return problems;
}

/**
 * Opens `url` in a new context (scale 1, light colour scheme, unless `context` says otherwise;
 * or in the context given), recording its problems from the start, and waits until the page
 * says it is ready (html[data-ready="true"]). `init` runs in the page before its own scripts.
 */
export async function openPage(
  browser: Browser,
  url: string,
  options: {
    readonly context?: BrowserContextOptions | BrowserContext;
    readonly permissions?: string[];
    readonly init?: () => void;
    readonly problems?: ProblemRules;
  } = {},
): Promise<DemoPage> {
  const given = options.context;
  const context =
    given && 'newPage' in given
      ? given
      : await browser.newContext({ deviceScaleFactor: 1, colorScheme: 'light', ...given });
  if (options.permissions?.length) await context.grantPermissions(options.permissions);
  const page = await context.newPage();
  if (options.init) await page.addInitScript(options.init);
  const problems = recordProblems(page, options.problems);
  await page.goto(url);
  await page.waitForSelector('html[data-ready="true"]');
  return { page, context, problems, close: () => context.close() };
}

/** Waits until the face of the page (`#face`) has drawn its first path. */
export async function faceDrawn(page: Page): Promise<void> {
  await page.waitForFunction(() => !!document.querySelector('#face')?.shadowRoot?.querySelector('svg path'));
}

/** Opens the demo (optionally with a hash or query) and waits until the face is drawn. */
export async function openDemo(
  browser: Browser,
  base: string,
  suffix = '',
  options: {
    viewport?: { width: number; height: number };
  } = {},
): Promise<DemoPage> {
  const demo = await openPage(browser, base + suffix, {
    context: {
      acceptDownloads: true,
      reducedMotion: 'reduce',
      viewport: options.viewport ?? { width: 1280, height: 900 },
    },
  });
  await faceDrawn(demo.page);
  return demo;
}

/**
 * The face's drawing as text: each visible element's `d`, `opacity` and `transform`, in
 * document order. The live renderer hides what is invisible with display="none" (and keeps
 * its last `d`), so hidden elements are left out.
 */
export function facePaths(page: Page, selector = '#face'): Promise<string> {
  return page.evaluate((sel) => {
    const svg = document.querySelector(sel)?.shadowRoot?.querySelector('svg');
    if (!svg) return '';
    return [...svg.querySelectorAll('path, g, image, circle, ellipse, rect, use')]
      .filter((el) => !el.closest('[display="none"]'))
      .map((el) => ['d', 'opacity', 'transform'].map((a) => el.getAttribute(a) ?? '').join('|'))
      .filter((line) => line !== '||')
      .join('\n');
  }, selector);
}

/** Slider values shown on the page, by emotion. */
export function sliderValues(page: Page): Promise<Record<string, number>> {
  return page.$$eval('#sliders .slider', (rows) =>
    Object.fromEntries(
      rows.map((r) => [
        (r as HTMLElement).dataset.emotion!,
        (r.querySelector('input') as HTMLInputElement).valueAsNumber,
      ]),
    ),
  );
}

/**
 * Waits for the images drawn in the locator (the hair: its URL and fallback, through shadow roots)
 * to load and decode, however long that takes, then until two consecutive screenshots are
 * identical, and returns it.
 */
export async function stableScreenshot(page: Page, selector: string): Promise<Buffer> {
  await page.evaluate(async (sel) => {
    const images: { href: string; fallback: string | null }[] = [];
    const walk = (root: ParentNode): void => {
      for (const el of root.querySelectorAll('*')) {
        const href = el.localName === 'image' ? (el.getAttribute('href') ?? el.getAttribute('xlink:href')) : null;
        if (href) images.push({ href, fallback: el.getAttribute('data-fallback') });
        if (el.shadowRoot) walk(el.shadowRoot);
      }
    };
    const root = document.querySelector(sel);
    if (root) walk(root.shadowRoot ?? root);
    const decoded = (href: string): Promise<void> => {
      const img = new Image();
      img.src = new URL(href, document.baseURI).href;
      return img.decode();
    };
    // The fallback only where the first choice fails, as the renderer does.
    await Promise.all(
      images.map(({ href, fallback }) =>
        decoded(href)
          .catch(() => (fallback ? decoded(fallback) : undefined))
          .catch(() => {}),
      ),
    );
  }, selector);
  const el = page.locator(selector);
  let previous = await el.screenshot({ animations: 'disabled' });
  for (let i = 0; i < 10; i++) {
    await page.waitForTimeout(100);
    const next = await el.screenshot({ animations: 'disabled' });
    if (next.equals(previous)) return next;
    previous = next;
  }
  return previous;
}

export interface PixelDiff {
  /** Pixels whose largest channel difference exceeds the threshold. */
  differing: number;
  total: number;
  /** The two images' sizes differ (then differing = total). */
  sizeMismatch: boolean;
  /** Red where pixels differ, a faded copy of the expected image elsewhere. */
  diff: PNG;
}

/** Compares two PNGs pixel by pixel; a pixel differs when any channel differs by more than `threshold` (0–255). */
export function comparePng(expected: Buffer, actual: Buffer, threshold = 40): PixelDiff {
  const a = PNG.sync.read(expected);
  const b = PNG.sync.read(actual);
  const width = Math.max(a.width, b.width);
  const height = Math.max(a.height, b.height);
  const diff = new PNG({ width, height });
  if (a.width !== b.width || a.height !== b.height) {
    return { differing: width * height, total: width * height, sizeMismatch: true, diff };
  }
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(a.data[i + c]! - b.data[i + c]!));
    if (d > threshold) {
      differing++;
      diff.data.set([255, 0, 0, 255], i);
    } else {
      const grey = 255 - (255 - (a.data[i]! + a.data[i + 1]! + a.data[i + 2]!) / 3) * 0.25;
      diff.data.set([grey, grey, grey, 255], i);
    }
  }
  return { differing, total: width * height, sizeMismatch: false, diff };
}

/**
 * What a canvas shows, in short: the share of its pixels that are not transparent, and a
 * digest of its pixels (equal digests: the same picture). For the presets' faces, which the
 * demo draws on one canvas over the grid, and the crowd page.
 */
export function canvasPicture(
  page: Page,
  selector: string,
): Promise<{ width: number; height: number; painted: number; digest: number }> {
  return page.evaluate((sel) => {
    const canvas = document.querySelector<HTMLCanvasElement>(sel);
    if (!canvas || !canvas.width || !canvas.height) return { width: 0, height: 0, painted: 0, digest: 0 };
    // Read through a copy made for reading, so the page's own canvas stays as it is (and
    // Chromium does not warn about repeated readbacks).
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(canvas, 0, 0);
    const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let painted = 0,
      digest = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3]! > 0) painted++;
      digest =
        (Math.imul(digest, 31) + data[i]! + (data[i + 1]! << 8) + (data[i + 2]! << 16) + (data[i + 3]! << 24)) | 0;
    }
    return { width: canvas.width, height: canvas.height, painted: painted / (canvas.width * canvas.height), digest };
  }, selector);
}

/** A download's bytes (read through its stream: the shared browser is connected to, and a connected browser's downloads have no local path). */
export async function downloaded(download: Download): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks);
}
