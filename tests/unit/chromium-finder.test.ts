// The browser tests find a browser on Linux, macOS and Windows, or say what to install.
import { existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { findChromium } from '../../scripts/chromium.mjs';

const only = (path: string) => (p: string) => p === path;

describe('findChromium', () => {
  it('takes CHROMIUM_PATH first, and says when it does not exist', () => {
    expect(findChromium({ platform: 'linux', env: { CHROMIUM_PATH: '/x/chrome' }, exists: only('/x/chrome') })).toBe(
      '/x/chrome',
    );
    expect(() => findChromium({ platform: 'linux', env: { CHROMIUM_PATH: '/x/none' }, exists: () => false })).toThrow(
      /CHROMIUM_PATH is \/x\/none, which does not exist/,
    );
  });

  it('finds an installed Chrome or Chromium on each platform', () => {
    expect(findChromium({ platform: 'linux', env: {}, exists: only('/usr/bin/google-chrome') })).toBe(
      '/usr/bin/google-chrome',
    );
    expect(
      findChromium({
        platform: 'darwin',
        env: {},
        exists: only('/Applications/Google Chrome.app/Contents/MacOS/Google Chrome'),
      }),
    ).toMatch(/Google Chrome$/);
    const win = findChromium({
      platform: 'win32',
      env: { PROGRAMFILES: 'C:\\Program Files' },
      exists: (p: string) => p.includes('Google') && p.endsWith('chrome.exe'),
    });
    expect(win).toMatch(/Google.Chrome.Application.chrome\.exe$/);
  });

  it("falls back to Playwright's own Chromium, the newest build", () => {
    const cache = mkdtempSync(join(tmpdir(), 'ms-playwright-'));
    try {
      for (const build of ['chromium-1100', 'chromium-1200']) {
        mkdirSync(join(cache, build, 'chrome-linux64'), { recursive: true });
        writeFileSync(join(cache, build, 'chrome-linux64/chrome'), '');
      }
      expect(
        findChromium({
          platform: 'linux',
          env: { PLAYWRIGHT_BROWSERS_PATH: cache },
          exists: (p: string) => p.startsWith(cache) && existsSync(p),
        }),
      ).toBe(join(cache, 'chromium-1200/chrome-linux64/chrome'));
    } finally {
      rmSync(cache, { recursive: true, force: true });
    }
  });

  it('says what to install when there is none', () => {
    expect(() => findChromium({ platform: 'darwin', env: {}, exists: () => false })).toThrow(
      /install Google Chrome.*npx playwright install chromium.*CHROMIUM_PATH/,
    );
    expect(() => findChromium({ platform: 'linux', env: {}, exists: () => false })).toThrow(
      /apt-get install -y chromium/,
    );
  });
});
