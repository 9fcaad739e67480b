// Chromium (or Chrome) through playwright-core, launched the same way by the browser tests, the
// benchmark and the contact sheets. The browser is found, in this order: CHROMIUM_PATH; the
// system's Chromium or Chrome (Linux packages, macOS applications, Windows installs);
// Playwright's own Chromium when `npx playwright install chromium` has put one in its cache.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { homedir } from 'node:os';
import { extname, join } from 'node:path';

/** Headless flags for a container: no sandbox, software raster, nothing phoning home. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/** Where a system browser is installed, per platform. */
export function systemBrowserPaths(platform = process.platform, env = process.env) {
  if (platform === 'darwin') {
    return ['Google Chrome', 'Chromium', 'Google Chrome Canary', 'Microsoft Edge'].map(
      (app) => `/Applications/${app}.app/Contents/MacOS/${app}`,
    );
  }
  if (platform === 'win32') {
    const roots = [env.LOCALAPPDATA, env.PROGRAMFILES, env['PROGRAMFILES(X86)']].filter(Boolean);
    return roots.flatMap((r) => [
      join(r, 'Google/Chrome/Application/chrome.exe'),
      join(r, 'Chromium/Application/chrome.exe'),
      join(r, 'Microsoft/Edge/Application/msedge.exe'),
    ]);
  }
  return [
    '/usr/bin/chromium',
    '/usr/bin/chromium-browser',
    '/usr/bin/google-chrome',
    '/usr/bin/google-chrome-stable',
    '/snap/bin/chromium',
    '/opt/google/chrome/chrome',
  ];
}

/** Playwright's downloaded Chromium builds, newest first. */
export function playwrightBrowserPaths(platform = process.platform, env = process.env) {
  const cache =
    env.PLAYWRIGHT_BROWSERS_PATH ||
    (platform === 'darwin'
      ? join(homedir(), 'Library/Caches/ms-playwright')
      : platform === 'win32'
        ? join(env.LOCALAPPDATA ?? homedir(), 'ms-playwright')
        : join(homedir(), '.cache/ms-playwright'));
  if (!existsSync(cache)) return [];
  const inside =
    platform === 'darwin'
      ? [
          'chrome-mac/Chromium.app/Contents/MacOS/Chromium',
          'chrome-mac-arm64/Google Chrome for Testing.app/Contents/MacOS/Google Chrome for Testing',
          'chrome-mac/Google Chrome for Testing.app/Contents/MacOS/Google Chrome for Testing',
        ]
      : platform === 'win32'
        ? ['chrome-win/chrome.exe', 'chrome-win64/chrome.exe']
        : ['chrome-linux/chrome', 'chrome-linux64/chrome'];
  return readdirSync(cache)
    .filter((d) => /^chromium-\d+$/.test(d))
    .sort((a, b) => Number(b.slice(9)) - Number(a.slice(9)))
    .flatMap((d) => inside.map((p) => join(cache, d, p)));
}

/** The browser to drive: the first that exists, or an Error that says what to install. */
export function findChromium({ platform = process.platform, env = process.env, exists = existsSync } = {}) {
  if (env.CHROMIUM_PATH) {
    if (exists(env.CHROMIUM_PATH)) return env.CHROMIUM_PATH;
    throw new Error(`CHROMIUM_PATH is ${env.CHROMIUM_PATH}, which does not exist`);
  }
  const tried = [...systemBrowserPaths(platform, env), ...playwrightBrowserPaths(platform, env)];
  const found = tried.find((p) => exists(p));
  if (found) return found;
  const install =
    platform === 'darwin'
      ? 'install Google Chrome (or `brew install --cask chromium`)'
      : platform === 'win32'
        ? 'install Google Chrome'
        : 'install Chromium (Debian/Ubuntu: `apt-get install -y chromium`)';
  throw new Error(
    `No Chromium or Chrome found for the browser tests: ${install}, or run \`npx playwright install chromium\`, or set CHROMIUM_PATH to a Chromium-based browser. Looked in: ${tried.join(', ')}`,
  );
}

/**
 * The environment variable that holds the endpoint of a Chromium already running for this
 * process and its children (the test suite's one browser, tests/global-setup.ts).
 */
export const SHARED_CHROMIUM_ENV = 'GRIMACE_CHROMIUM_ENDPOINT';

/**
 * Launches Chromium with CHROMIUM_ARGS and `extraArgs`, or, when a shared one is running and no
 * extra flags (nor `own`) are asked for, connects to it (then close() disconnects, closing only the
 * contexts this connection opened). A shared browser that is gone (it crashed, or something
 * ended it) is replaced by one of this process's own, with a warning.
 */
export async function launchChromium(extraArgs = [], { own = false } = {}) {
  const { chromium } = await import('playwright-core');
  const shared = process.env[SHARED_CHROMIUM_ENV];
  if (shared && extraArgs.length === 0 && !own) {
    try {
      return withStepTimeout(await chromium.connect(shared, { timeout: 60_000 }));
    } catch (e) {
      console.warn(
        `The shared Chromium at ${shared} cannot be reached (${String(e?.message ?? e).split('\n')[0]}); launching one for this process`,
      );
    }
  }
  return withStepTimeout(
    await chromium.launch({ executablePath: findChromium(), args: [...CHROMIUM_ARGS, ...extraArgs] }),
  );
}

/**
 * Each page's waits (waitForFunction, waitForSelector, a locator's actions, navigation) time out
 * after 60 s instead of Playwright's 30 s: an outer bound for a busy machine, like the tests' own.
 */
function withStepTimeout(browser) {
  const newContext = browser.newContext.bind(browser);
  browser.newContext = async (options) => {
    const context = await newContext(options);
    context.setDefaultTimeout(60_000);
    return context;
  };
  return browser;
}

const REPO_HOST = 'http://grimace-repo.invalid';
const REPO_TYPES = {
  '.js': 'text/javascript',
  '.svg': 'image/svg+xml',
  '.xml': 'application/xml',
  '.html': 'text/html',
  '.json': 'application/json',
  '.css': 'text/css',
};

/**
 * A page of `browser` that serves the repository's files (`root`) at its origin, and `body` (HTML
 * inside <body>) as its own page, for the scripts that draw faces with dist/grimace-face.js.
 * `options` are newPage's (viewport, deviceScaleFactor).
 */
export async function repoPage(browser, root, body, options = {}) {
  const page = await browser.newPage(options);
  await page.route(REPO_HOST + '/**', async (route) => {
    const path = decodeURIComponent(new URL(route.request().url()).pathname);
    if (path === '/page.html')
      return route.fulfill({
        status: 200,
        contentType: 'text/html',
        body: `<!doctype html><meta charset="utf-8"><body style="margin:0;background:#fff">${body}</body>`,
      });
    const file = join(root, path);
    if (!file.startsWith(root) || !existsSync(file)) return route.fulfill({ status: 404, body: 'not found' });
    return route.fulfill({
      status: 200,
      contentType: REPO_TYPES[extname(file)] ?? 'application/octet-stream',
      body: readFileSync(file),
    });
  });
  await page.goto(REPO_HOST + '/page.html');
  return page;
}

/** A script's option value (`--name value`), or `fallback`. */
export function option(args, name, fallback) {
  const i = args.indexOf(name);
  return i >= 0 && args[i + 1] ? args[i + 1] : fallback;
}
