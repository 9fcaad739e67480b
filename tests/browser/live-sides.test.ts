// The live renderer with faces whose sides differ: it draws what the string renderer draws
// for every frame (a mirror half gets an element of its own only while its opacity differs,
// created on first use), and a symmetric frame leaves the DOM as it was before sides existed.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'esbuild';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium } from './harness.js';

const root = join(import.meta.dirname, '../..');
const xml = readFileSync(join(root, 'tests/fixtures/sides.xml'), 'utf8');
let browser: Browser;
let page: Page;

const ENTRY = `
import { createLiveRenderer, renderSVGFrame } from './src/render/index.js';
import { evaluateFrame } from './src/core/evaluate.js';
import { compileFace } from './src/core/compile.js';
import { readFacedata } from './src/facedata/read.js';
import { getDefaultFace } from './src/faces/default-face.js';
window.T = { createLiveRenderer, renderSVGFrame, evaluateFrame, compileFace, readFacedata, getDefaultFace };
`;

beforeAll(async () => {
  const bundle = await build({
    stdin: { contents: ENTRY, resolveDir: root, loader: 'ts' },
    bundle: true,
    write: false,
    format: 'iife',
    logLevel: 'silent',
  });
  browser = await launchChromium();
  page = await browser.newPage();
  await page.setContent(
    '<!doctype html><body><svg id="s" xmlns="http://www.w3.org/2000/svg" width="300" height="360"></svg></body>',
  );
  await page.addScriptTag({ content: bundle.outputFiles[0]!.text });
});

afterAll(async () => {
  await browser?.close();
});

type Drawn = [string, string | null, string | null, string | null][];

describe('live renderer, one side at a time', () => {
  for (const which of ['sides fixture', 'built-in face'] as const) {
    it(`matches the string renderer frame by frame (${which})`, async () => {
      const sets = [
        {},
        { 'joy.left': 1 },
        {},
        { 'joy.left': 1 },
        { joy: 0.6, 'joy.right': 0 },
        { 'surprise.left': 0.7, anger: 0.3 },
        { joy: 1 },
        {},
        { 'AU1.left': 0.5 },
        { AU1: 0.5 },
        { 'AU1.right': 1, AU12: 0.4 },
        { doubt: 1 },
        { smirk: 1 },
        {},
      ];
      const result = await page.evaluate(
        ({ xml, which, sets }) => {
          const { createLiveRenderer, renderSVGFrame, evaluateFrame, compileFace, readFacedata, getDefaultFace } = (
            window as any
          ).T;
          const face =
            which === 'built-in face' ? getDefaultFace() : compileFace(readFacedata([{ xml, url: 'sides.xml' }]));
          const svg = document.getElementById('s')!;
          svg.replaceChildren();
          const r = createLiveRenderer(svg, face, { colorMode: 'resolved', idPrefix: 'g' });
          const drawn = (root: Element): Drawn =>
            Array.from(root.querySelectorAll('[data-segment]'))
              .filter((e) => e.getAttribute('display') !== 'none')
              .map((e) => [
                e.getAttribute('data-segment')!,
                e.getAttribute('data-half'),
                e.getAttribute('d'),
                e.getAttribute('opacity'),
              ]);
          const out: { set: string; live: Drawn; string: Drawn; elements: number }[] = [];
          for (const set of sets) {
            const known = Object.keys(set).every(
              (k) => face.channelIndex.has(k.replace(/\.(left|right)$/, '')) || face.expressionValues.has(k),
            );
            if (!known) continue;
            const frame = evaluateFrame(face, set);
            r.update(frame);
            const doc = new DOMParser().parseFromString(
              renderSVGFrame(face, frame, { idPrefix: 'g' }),
              'image/svg+xml',
            );
            out.push({
              set: JSON.stringify(set),
              live: drawn(svg),
              string: drawn(doc.documentElement),
              elements: svg.querySelectorAll('*').length,
            });
          }
          return out;
        },
        { xml, which, sets },
      );
      expect(result.length).toBeGreaterThanOrEqual(which === 'built-in face' ? 6 : 10);
      for (const r of result) expect(r.live, r.set).toEqual(r.string);
      // the mirror halves appear only for frames that need one, and they are created once
      const first = result[0]!;
      expect(first.live.some(([, half]) => half)).toBe(false);
      expect(result.some((r) => r.live.some(([, half]) => half === 'mirror'))).toBe(true);
      const last = result[result.length - 1]!;
      expect(last.live).toEqual(first.live);
    });
  }
});
