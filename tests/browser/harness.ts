// Shared helpers for the browser tests: Debian's Chromium driven by playwright-core, and a tiny
// static server on 127.0.0.1 (random port) serving the repository root, so pages load
// /dist/grimace-face.js and /facedata/*. Tests can add in-memory files (pages, broken XML).
// Everything that goes wrong in a page is collected: console errors, page errors, failed
// requests and HTTP errors — tests assert there are none (or only the ones they provoked).
// useHarness and usePage start a file's harness (and page) in a beforeAll and close it in an afterAll.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium as launch } from '../../scripts/chromium.mjs';
// @ts-expect-error: a plain .mjs script without type declarations
import { startStaticServer } from '../../scripts/static-server.mjs';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

export interface StaticServer {
  readonly url: string;
  /** Serves `body` at `path` (from memory, ahead of the files). */
  file(path: string, body: string | Buffer, type?: string): void;
  close(): Promise<void>;
}

/** A static server for the repository root on 127.0.0.1 with a random port. */
export function startServer(root = ROOT): Promise<StaticServer> {
  return startStaticServer({ mounts: [['/', root]] });
}

/** The suite's shared Chromium (tests/global-setup.ts), or with `own`, a Chromium of this file's own. */
export function launchChromium(options: { own?: boolean } = {}): Promise<Browser> {
  return launch([], options);
}

/** What went wrong in a page. */
export interface Problem {
  readonly kind: 'console' | 'pageerror' | 'requestfailed' | 'http';
  readonly text: string;
}

export interface Harness {
  readonly browser: Browser;
  readonly server: StaticServer;
  /** Problems seen so far in every page opened through the harness. */
  readonly problems: Problem[];
  /** console.warn messages seen so far. */
  readonly warnings: string[];
  /** A new page (viewport 800×600) that records its problems. */
  newPage(): Promise<Page>;
  /** A page that has loaded dist/grimace-face.js (as window.G) with `body` in it. */
  open(body?: string, options?: { head?: string }): Promise<Page>;
  /** The problems not matching any of `expected` (e.g. the 404 a test provoked). */
  unexpected(expected?: readonly RegExp[]): Problem[];
  close(): Promise<void>;
}

let pages = 0;

export async function startHarness(): Promise<Harness> {
  const [server, browser] = await Promise.all([startServer(), launchChromium()]);
  const problems: Problem[] = [];
  const warnings: string[] = [];
  const newPage = async (): Promise<Page> => {
    const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push({ kind: 'console', text: m.text() });
      if (m.type() === 'warning') warnings.push(m.text());
    });
    page.on('pageerror', (e) => problems.push({ kind: 'pageerror', text: String(e.stack ?? e) }));
    page.on('requestfailed', (r) =>
      problems.push({ kind: 'requestfailed', text: `${r.url()}: ${r.failure()?.errorText ?? ''}` }),
    );
    page.on('response', (r) => {
      if (r.status() >= 400) problems.push({ kind: 'http', text: `${r.status()} ${r.url()}` });
    });
    return page;
  };
  return {
    browser,
    server,
    problems,
    warnings,
    newPage,
    async open(body = '', { head = '' } = {}) {
      const path = `/__test/page${++pages}.html`;
      server.file(
        path,
        `<!doctype html><html><head><meta charset="utf-8">${head}
<script type="module">import * as G from '/dist/grimace-face.js'; window.G = G; window.__ready = true;</script>
</head><body>${body}</body></html>`,
      );
      const page = await newPage();
      await page.goto(server.url + path);
      await page.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
      return page;
    },
    unexpected(expected = []) {
      return problems.filter((p) => !expected.some((re) => re.test(p.text)));
    },
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * A stand-in for a value made in a beforeAll, so that a test file can name it at its top: each use forwards to the
 * value `get` returns then (methods bound to it).
 */
function standIn<T extends object>(what: string, get: () => T | undefined): T {
  const real = (): T => {
    const value = get();
    if (value === undefined) throw new Error(`${what} is made in beforeAll: use it in a test or a hook`);
    return value;
  };
  return new Proxy({} as T, {
    get(_, key) {
      const value = Reflect.get(real(), key) as unknown;
      return typeof value === 'function' ? (value as (...a: unknown[]) => unknown).bind(real()) : value;
    },
  });
}

/**
 * The harness for a test file: started in a beforeAll (then `setup` runs, given it), closed in an afterAll, both
 * registered here.
 */
export function useHarness(setup?: (h: Harness) => Promise<unknown>): Harness {
  let started: Harness | undefined;
  beforeAll(async () => {
    started = await startHarness();
    await setup?.(started);
  });
  afterAll(async () => {
    await started?.close();
  });
  return standIn('the harness', () => started);
}

/**
 * The harness and one page for a test file, as useHarness: the page opened with `body` (and `head`) in the beforeAll,
 * then `setup` run with it.
 */
export function usePage(
  body = '',
  options: { readonly head?: string; readonly setup?: (page: Page, h: Harness) => Promise<unknown> } = {},
): { readonly h: Harness; readonly page: Page } {
  let page: Page | undefined;
  const h = useHarness(async (started) => {
    page = await started.open(body, { head: options.head ?? '' });
    await options.setup?.(page, started);
  });
  return { h, page: standIn('the page', () => page) };
}
