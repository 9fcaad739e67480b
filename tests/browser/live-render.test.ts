// The live renderer in Chromium: elements built once, only changed attributes written, and the
// same path data as the string renderer for the same frame.
import { join } from 'node:path';
import { build } from 'esbuild';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium } from './harness.js';

const root = join(import.meta.dirname, '../..');
let browser: Browser;
let page: Page;

const ENTRY = `
import { createLiveRenderer, renderSVGFrame } from './src/render/index.js';
import { evaluateFrame } from './src/core/evaluate.js';
import * as H from './tests/unit/render-helpers.js';
window.T = { createLiveRenderer, renderSVGFrame, evaluateFrame, testFace: H.testFace, H };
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
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setContent(
    '<!doctype html><body><svg id="s" xmlns="http://www.w3.org/2000/svg" width="300" height="360"></svg></body>',
  );
  await page.addScriptTag({ content: bundle.outputFiles[0]!.text });
  expect(errors).toEqual([]);
});

afterAll(async () => {
  await browser?.close();
});

type W = typeof window & { T: any; R: any; F: any; face: any; count: () => number; reset: () => void };

describe('createLiveRenderer', () => {
  it('builds the elements once, writes only what changed, and matches the string renderer', async () => {
    const result = await page.evaluate(async () => {
      const w = window as W;
      const { createLiveRenderer, renderSVGFrame, evaluateFrame, testFace } = w.T;
      const face = testFace();
      const svg = document.getElementById('s') as unknown as SVGSVGElement;
      const r = createLiveRenderer(svg, face, { colorMode: 'resolved' });
      const frame = evaluateFrame(face, {});
      r.update(frame);
      const nodesBefore = Array.from(svg.querySelectorAll('*'));
      const paths = () =>
        Object.fromEntries(
          Array.from(svg.querySelectorAll('[data-segment]'), (e) => [
            e.getAttribute('data-segment'),
            { d: e.getAttribute('d'), opacity: e.getAttribute('opacity'), display: e.getAttribute('display') },
          ]),
        );

      let mutations: MutationRecord[] = [];
      const mo = new MutationObserver((m) => mutations.push(...m));
      mo.observe(svg, { attributes: true, childList: true, subtree: true });
      const flush = async () => {
        await Promise.resolve();
        const m = mutations.concat(mo.takeRecords());
        mutations = [];
        return m;
      };

      // Same frame again: nothing written.
      r.update(frame);
      const sameFrame = (await flush()).length;

      // A new expression: only d/opacity/transform/display change, no child list changes.
      const set = { joy: 0.9, look: 0.5, sleepy: 0.4 };
      r.update(evaluateFrame(face, set, frame));
      const changed = await flush();
      const kinds = [...new Set(changed.map((m) => (m.type === 'attributes' ? m.attributeName! : m.type)))].sort();
      const perTarget = new Map<Node, Set<string>>();
      for (const m of changed) {
        const s = perTarget.get(m.target) ?? new Set();
        if (s.has(m.attributeName!)) return { error: 'attribute written twice' };
        s.add(m.attributeName!);
        perTarget.set(m.target, s);
      }

      const live = paths();
      const ref = document.createElement('div');
      ref.innerHTML = renderSVGFrame(face, frame, { idPrefix: 'g' });
      const fromString = Object.fromEntries(
        Array.from(ref.querySelectorAll('[data-segment]'), (e) => [
          e.getAttribute('data-segment'),
          { d: e.getAttribute('d'), opacity: e.getAttribute('opacity'), display: e.getAttribute('display') },
        ]),
      );
      const clipLive = svg.querySelector('clipPath#g-clip-1 path')!.getAttribute('d');
      const clipString = ref.querySelector('clipPath#g-clip-1 path')!.getAttribute('d');
      const fillLive = svg.querySelector('[data-fill="1"]')!.getAttribute('transform');
      const fillString = ref.querySelector('[data-fill="1"]')!.getAttribute('transform');
      const nodesAfter = Array.from(svg.querySelectorAll('*'));
      const sameNodes = nodesBefore.length === nodesAfter.length && nodesBefore.every((n, i) => n === nodesAfter[i]);

      // Back to neutral: the wrinkle (opacity 0) is hidden, not removed, and its d not rewritten.
      const wrinkle = svg.querySelector('[data-segment="wrinkle"]')!;
      r.update(evaluateFrame(face, {}, frame));
      const back = await flush();
      const wrinkleWrites = back.filter((m) => m.target === wrinkle).map((m) => m.attributeName);

      mo.disconnect();
      r.destroy();
      return {
        sameFrame,
        kinds,
        live,
        fromString,
        clipLive,
        clipString,
        fillLive,
        fillString,
        sameNodes,
        wrinkleWrites,
        wrinkleHidden: wrinkle.getAttribute('display'),
        leftAfterDestroy: svg.childNodes.length,
      };
    });
    expect(result).not.toHaveProperty('error');
    if ('error' in result) throw new Error(result.error); // (for the types: the line above has failed)
    expect(result.sameFrame).toBe(0);
    expect(result.kinds.every((k: string) => ['d', 'opacity', 'transform', 'display'].includes(k))).toBe(true);
    expect(result.kinds).toContain('d');
    expect(result.live).toEqual(result.fromString);
    expect(result.live.wrinkle.d).toBe(result.fromString.wrinkle.d);
    expect(result.clipLive).toBe(result.clipString);
    expect(result.fillLive).toBe(result.fillString);
    expect(result.fillLive).toBe('translate(4,0)');
    expect(result.sameNodes).toBe(true);
    expect(result.wrinkleWrites).toEqual(['display']);
    expect(result.wrinkleHidden).toBe('none');
    expect(result.leftAfterDestroy).toBe(0);
  });

  it('a static feature stays neutral: only its alpha-mapped opacity is written, as the string renderer has it', async () => {
    const result = await page.evaluate(async () => {
      const w = window as W;
      const { createLiveRenderer, renderSVGFrame, evaluateFrame, H } = w.T;
      // A static feature whose segment, clip outline and fill all name a muscle, and whose
      // segment fades with it: none may move; the opacity must follow the muscle.
      const f = H.face({
        muscleGroups: [H.group('g', [{ id: 'm', type: 'line', points: [H.P(0, 0), H.P(0, 20)] }])],
        features: [
          H.feature(
            [
              H.segment('crease', 'line', [H.P(-20, 0), H.P(20, 0)], {
                width: 1.5,
                muscles: [H.addMuscle('g', 'm')],
                alphaMapping: { group: 'g', muscle: 'm', mapping: H.sineMap(0, 1, 0, 1) },
              }),
              H.segment('crease_back', 'line', [H.P(20, 0), H.P(-20, 10)], {
                width: 1.5,
                muscles: [H.addMuscle('g', 'm')],
              }),
            ],
            {
              static: true,
              filled: true,
              fills: [
                H.fill(
                  [
                    { op: 'beginFill', color: H.rgb(0xff0000), alpha: 1 },
                    { op: 'drawRect', x: -30, y: -30, width: 60, height: 60 },
                    { op: 'endFill' },
                  ],
                  { group: 'g', muscle: 'm', weight: 1 },
                ),
              ],
            },
          ),
        ],
        emotions: [H.emotion('e', [{ group: 'g', muscle: 'm', mapping: H.sineMap(0, 1, 0, 1) }])],
      });
      const svg = document.getElementById('s') as unknown as SVGSVGElement;
      const r = createLiveRenderer(svg, f, { colorMode: 'resolved' });
      const frame = evaluateFrame(f, { e: 0.2 });
      r.update(frame);
      const crease = svg.querySelector('[data-segment="crease"]')!;
      const state = () => ({
        d: crease.getAttribute('d'),
        opacity: crease.getAttribute('opacity'),
        clip: svg.querySelector('clipPath path')!.getAttribute('d'),
        fill: svg.querySelector('[data-fill="0"]')!.getAttribute('transform'),
      });
      const first = state();
      const writes: string[] = [];
      const mo = new MutationObserver((m) =>
        writes.push(
          ...m.map(
            (x) =>
              `${(x.target as Element).getAttribute('data-segment') ?? (x.target as Element).tagName}:${x.attributeName}`,
          ),
        ),
      );
      mo.observe(svg, { attributes: true, subtree: true });
      r.update(evaluateFrame(f, { e: 0.9 }, frame));
      await Promise.resolve();
      writes.push(
        ...mo
          .takeRecords()
          .map(
            (x) =>
              `${(x.target as Element).getAttribute('data-segment') ?? (x.target as Element).tagName}:${x.attributeName}`,
          ),
      );
      mo.disconnect();
      const second = state();
      const ref = document.createElement('div');
      ref.innerHTML = renderSVGFrame(f, frame, {});
      const refCrease = ref.querySelector('[data-segment="crease"]')!;
      r.destroy();
      return {
        first,
        second,
        writes,
        refD: refCrease.getAttribute('d'),
        refOpacity: refCrease.getAttribute('opacity'),
      };
    });
    expect(result.second.d).toBe(result.first.d);
    expect(result.second.clip).toBe(result.first.clip);
    expect(result.second.fill).toBe(result.first.fill);
    expect(result.first.fill).toBe('translate(0,0)');
    expect(Number(result.first.opacity)).toBeLessThan(Number(result.second.opacity));
    expect(result.writes).toEqual(['crease:opacity']);
    expect(result.second.d).toBe(result.refD);
    expect(result.second.opacity).toBe(result.refOpacity);
  });

  it('themes through CSS custom properties by default; debug toggles without rebuilding', async () => {
    const result = await page.evaluate(() => {
      const w = window as W;
      const { createLiveRenderer, evaluateFrame, testFace } = w.T;
      const face = testFace();
      const svg = document.getElementById('s') as unknown as SVGSVGElement;
      svg.style.setProperty('--grimace-skin', 'rgb(1, 2, 3)');
      const r = createLiveRenderer(svg, face);
      r.update(evaluateFrame(face, { look: 1 }));
      const skin = svg.querySelector('[data-fill="0"] path')!;
      const computed = getComputedStyle(skin).fill;
      const group = svg.querySelector('.grimace-muscle-group')!;
      const nodes = svg.querySelector('.grimace-nodes')!;
      const before = { group: group.getAttribute('display'), nodesD: nodes.getAttribute('d') };
      r.setDebug(true);
      const after = {
        group: group.getAttribute('display'),
        nodesD: (nodes.getAttribute('d') ?? '').length,
        dot: svg.querySelector('.grimace-muscle-group circle')!.getAttribute('transform'),
      };
      r.setDebug(false);
      const off = group.getAttribute('display');
      r.destroy();
      svg.removeAttribute('style');
      return { computed, before, after, off, viewBox: svg.getAttribute('viewBox') };
    });
    expect(result.computed).toBe('rgb(1, 2, 3)');
    expect(result.before).toEqual({ group: 'none', nodesD: null });
    expect(result.after.group).toBeNull();
    expect(result.after.nodesD).toBeGreaterThan(100);
    expect(result.after.dot).toBe('translate(0,0)'); // m_lid at rest (its tension is 0)
    expect(result.off).toBe('none');
    expect(result.viewBox).toBe('-108.7 -138.7 217.4 277.4');
  });

  it('an overlay URL without extension loads as .svg, then once as .png', async () => {
    const hrefs = await page.evaluate(async () => {
      const w = window as W;
      const { createLiveRenderer, evaluateFrame, testFace } = w.T;
      const face = testFace({
        overlays: [
          { id: 'hair', url: 'missing-hair', x: 0, y: 0, scale: 1, alpha: 1, loc: { file: '#1', line: 1, column: 1 } },
        ],
      });
      const svg = document.getElementById('s') as unknown as SVGSVGElement;
      const r = createLiveRenderer(svg, face);
      r.update(evaluateFrame(face, {}));
      const img = svg.querySelector('image')!;
      const seen = [img.getAttribute('href')];
      // The .svg's 404 comes when it comes (a generous minute on a busy machine); then nothing more happens.
      for (const end = performance.now() + 60_000; img.getAttribute('href') === seen[0] && performance.now() < end;)
        await new Promise((res) => setTimeout(res, 20));
      seen.push(img.getAttribute('href'));
      await new Promise((res) => setTimeout(res, 300));
      seen.push(img.getAttribute('href'));
      r.destroy();
      return seen;
    });
    expect(hrefs).toEqual(['missing-hair.svg', 'missing-hair.png', 'missing-hair.png']);
  });
});

describe('overlay tint', () => {
  it('multiplies the image by the colour and keeps its alpha (resolved and CSS-themed)', async () => {
    const { PNG } = await import('pngjs');
    // A 40×40 image: left half light gray (#c0c0c0), right half transparent.
    const img =
      'data:image/svg+xml,' +
      encodeURIComponent(
        '<svg xmlns="http://www.w3.org/2000/svg" width="40" height="40"><rect width="20" height="40" fill="#c0c0c0"/></svg>',
      );
    const px = (buf: Buffer, x: number, y: number) => {
      const p = PNG.sync.read(buf);
      const i = (y * p.width + x) * 4;
      return [p.data[i], p.data[i + 1], p.data[i + 2]];
    };
    const mul = (c: number, g = 0xc0) => Math.round((c * g) / 255);
    const near = (a: (number | undefined)[], b: number[]) => a.every((v, i) => Math.abs(v! - b[i]!) <= 2);
    const expected = { resolved: [mul(0x5a), mul(0x38), mul(0x25)], css: [mul(0x20), mul(0x40), mul(0x80)] };
    const shots: Buffer[] = [];
    for (const mode of ['resolved', 'css'] as const) {
      await page.evaluate(
        ({ img, mode }) => {
          const w = window as W;
          const { createLiveRenderer, renderSVGFrame, evaluateFrame, testFace } = w.T;
          const loc = { file: '#1', line: 1, column: 1 };
          const face = testFace({
            features: [],
            overlays: [
              {
                id: 'o',
                url: img,
                x: -20,
                y: -20,
                scale: 1,
                alpha: 1,
                width: 40,
                height: 40,
                tint: { rgb: 0x5a3825, theme: 'hair' },
                loc,
              },
            ],
          });
          document.body.innerHTML = '<div id="host" style="width:40px;height:40px;background:#fff"></div>';
          const host = document.getElementById('host')!;
          if (mode === 'resolved') {
            host.innerHTML = renderSVGFrame(face, evaluateFrame(face, {}), { width: 40, height: 40 }).replace(
              /viewBox="[^"]*"/,
              'viewBox="-20 -20 40 40"',
            );
          } else {
            const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
            svg.setAttribute('viewBox', '-20 -20 40 40');
            svg.setAttribute('width', '40');
            svg.setAttribute('height', '40');
            svg.style.setProperty('--grimace-hair', '#204080');
            host.appendChild(svg);
            createLiveRenderer(svg, face).update(evaluateFrame(face, {}));
          }
        },
        { img, mode },
      );
      // The image decodes when it does: wait for the tinted picture (a white one until then).
      let shot: Buffer = Buffer.alloc(0);
      await expect
        .poll(async () => near(px((shot = await page.locator('#host').screenshot()), 10, 20), expected[mode]))
        .toBe(true);
      shots.push(shot);
    }
    // Left: gray × colour. Right: transparent stays transparent (white page shows).
    expect(near(px(shots[0]!, 10, 20), expected.resolved)).toBe(true);
    expect(px(shots[0]!, 30, 20)).toEqual([255, 255, 255]);
    expect(near(px(shots[1]!, 10, 20), expected.css)).toBe(true);
    expect(px(shots[1]!, 30, 20)).toEqual([255, 255, 255]);
  });
});
