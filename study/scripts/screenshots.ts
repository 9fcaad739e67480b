// `npm run screenshots` (in study/): the pages in Chromium at desktop (1280 px) and phone
// (375 px) widths, with 30 simulated participants' answers behind the researcher page, saved
// as study/docs/*.png for docs/studies.md.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import type { Browser, Page } from 'playwright-core';
import { simulateCrowd } from '../src/bench/simulate.js';
import { startStudy } from '../src/testing.js';
import { STUDY_DIR } from '../src/paths.js';

const out = join(STUDY_DIR, 'docs');
const data = mkdtempSync(join(tmpdir(), 'study-shots-'));
const run = await startStudy(readFileSync(join(STUDY_DIR, 'examples/grimace-2009.json'), 'utf8'), { dataDir: data });
const browser: Browser = await launchChromium();
const base = run.server.url;

async function page(width: number): Promise<Page> {
  const p = await browser.newPage({
    viewport: { width, height: width > 600 ? 900 : 740 },
    deviceScaleFactor: width > 600 ? 1 : 2,
  });
  p.on('pageerror', (e) => console.error('page error:', e));
  p.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  return p;
}

try {
  await simulateCrowd(base, 30, Infinity, 7);
  for (const [width, tag] of [
    [1280, 'desktop'],
    [375, 'phone'],
  ] as const) {
    const p = await page(width);
    await p.goto(`${base}/`);
    await p.waitForSelector('form.consent');
    await p.fill('#demo-age', '34');
    await p.screenshot({ path: join(out, `consent-${tag}.png`), fullPage: true });
    await p.click('form.consent button[type=submit]');
    await p.waitForSelector('form.trial[data-ready]');
    // Two ratings given, so the picture shows the controls in use.
    await p.locator('.rating').nth(0).locator('.scale-option').nth(3).click();
    await p.locator('.rating').nth(2).locator('.scale-option').nth(1).click();
    await p.screenshot({ path: join(out, `trial-${tag}.png`), fullPage: true });
    await p.evaluate(() => localStorage.clear());
    await p.close();
  }
  // The end page: a participant who has answered everything, then reloads.
  const [done] = await simulateCrowd(base, 1, Infinity, 99);
  const p = await page(375);
  await p.goto(`${base}/`);
  const { hash } = (await (await fetch(`${base}/api/study`)).json()) as { hash: string };
  await p.evaluate(
    ([k, id]) => localStorage.setItem(k!, JSON.stringify({ participantId: id })),
    [`grimace-study:${hash}`, done!.participantId],
  );
  await p.reload();
  await p.waitForSelector('.end');
  await p.screenshot({ path: join(out, 'end-phone.png') });
  await p.close();
  for (const [width, tag] of [
    [1280, 'desktop'],
    [375, 'phone'],
  ] as const) {
    const r = await page(width);
    await r.goto(`${base}/researcher#token=${run.token}`);
    await r.waitForSelector('#confusion table');
    // The phone picture stops after the first plots: the rest is the same page, narrower.
    await r.screenshot({
      path: join(out, `researcher-${tag}.png`),
      fullPage: true,
      ...(width < 600 && { clip: { x: 0, y: 0, width, height: 1500 } }),
    });
    await r.close();
  }
  console.log(`screenshots in ${out}`);
} finally {
  await browser.close();
  await run.close();
  rmSync(data, { recursive: true, force: true });
}
