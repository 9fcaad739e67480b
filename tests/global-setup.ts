// Runs once before the `full` project's test files (vitest.config.ts):
// 1. Chromium: when there is none, the run stops here, before any test, with one message that
//    says how to install it, instead of every browser test failing on its own.
// 2. dist/ and the demo bundle, brought up to date (each is rebuilt only when one of its inputs
//    changed, scripts/build-cache.mjs), so no test file builds and none sees another rewrite them.
// 3. One Chromium for every browser test file: each connects to it (scripts/chromium.mjs reads
//    the endpoint from the environment) and opens contexts of its own, which it closes.
import type { BrowserServer } from 'playwright-core';
// @ts-expect-error: a plain .mjs script without type declarations
import { buildDemo } from '../scripts/serve.mjs';
// @ts-expect-error: a plain .mjs script without type declarations
import { CHROMIUM_ARGS, SHARED_CHROMIUM_ENV, findChromium } from '../scripts/chromium.mjs';

export default async function setup(): Promise<() => Promise<void>> {
  let executablePath: string;
  try {
    executablePath = findChromium();
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    // One message, and the run ends: the message is the whole story (no stack, no list of files).
    console.error(
      `\nnpm test needs Chromium for its browser tests, and found none.\n${why}\n(\`npm run test:quick\` runs the unit tests without a browser.)\n`,
    );
    process.exit(1);
  }
  await buildDemo({ full: true });
  const { chromium } = await import('playwright-core');
  const server: BrowserServer = await chromium.launchServer({ executablePath, args: CHROMIUM_ARGS });
  process.env[SHARED_CHROMIUM_ENV] = server.wsEndpoint();
  return async () => {
    delete process.env[SHARED_CHROMIUM_ENV];
    await server.close();
  };
}
