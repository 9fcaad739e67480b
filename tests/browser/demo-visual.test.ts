// Visual regression of the demo's face: screenshots of fixed expressions against the PNGs in
// tests/browser/baselines/. After an intended change to the face or the renderer, look at the
// new screenshots and refresh the baselines with `npm run test:baselines`
// (UPDATE_BASELINES=1 vitest run tests/browser/demo-visual.test.ts).
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { comparePng, openDemo, stableScreenshot, useDemo } from './demo-support.js';

const baselines = join(import.meta.dirname, 'baselines');
const output = join(import.meta.dirname, '../output/demo-visual');
const update = !!process.env.UPDATE_BASELINES;
/** A pixel differs when a channel is off by more than this (0–255)… */
const THRESHOLD = 32;
/** …and a screenshot fails when more than this share of its pixels differ. */
const TOLERANCE = 0.0005;

const STATES: [name: string, hash: string][] = [
  ['neutral', ''],
  ['joy', '#joy=100'],
  ['surprise', '#surprise=100'],
  ['fear', '#fear=100'],
  ['sadness', '#sadness=100'],
  ['disgust', '#disgust=100'],
  ['anger', '#anger=100'],
  ['joy-surprise', '#joy=100&surprise=100'],
  ['sadness-anger', '#sadness=100&anger=100'],
];

const setup = useDemo();

describe('demo face screenshots', () => {
  it.each(STATES)('%s matches its baseline', async (name, hash) => {
    // A fixed window and no motion: fades are instant, animations off.
    const d = await openDemo(setup.browser, setup.server.url, `?visual=${name}${hash}`, {
      viewport: { width: 1200, height: 900 },
    });
    // The face alone at a fixed size on white, so that restyling the page leaves the baselines be.
    await d.page.addStyleTag({
      content: `*, *::before, *::after { transition: none !important; animation: none !important; }
        .face-frame { background: #ffffff !important; }
        #face { position: fixed !important; left: 0; top: 0; z-index: 10; background: #ffffff;
          width: 400px !important; height: 480px !important; }`,
    });
    const actual = await stableScreenshot(d.page, '#face');
    await d.close();
    expect(d.problems).toEqual([]);

    const file = join(baselines, `${name}.png`);
    if (update) {
      mkdirSync(baselines, { recursive: true });
      writeFileSync(file, actual);
      return;
    }
    expect(existsSync(file), `${name}: no baseline ${file}; run npm run test:baselines`).toBe(true);
    const result = comparePng(readFileSync(file), actual, THRESHOLD);
    if (result.sizeMismatch || result.differing > result.total * TOLERANCE) {
      mkdirSync(output, { recursive: true });
      writeFileSync(join(output, `${name}.actual.png`), actual);
      writeFileSync(join(output, `${name}.diff.png`), PNG.sync.write(result.diff));
    }
    expect(result.sizeMismatch, `${name}: screenshot size differs from the baseline`).toBe(false);
    expect(
      result.differing / result.total,
      `${name}: share of differing pixels (see tests/output/demo-visual/)`,
    ).toBeLessThanOrEqual(TOLERANCE);
  });
});
