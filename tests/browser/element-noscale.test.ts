// scale-mode="noScale" in Chromium: the face is drawn at its scale, and the element's box holds
// it as an <img> with object-fit: none would: what lies outside the box is clipped, unless the
// page lets it show (grimace-face { overflow: visible }).
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  page = await h.open(
    '<style>body { margin: 0; background: #fff; } #box { position: absolute; left: 20px; top: 20px; }</style><div id="box"></div>',
  );
});

afterAll(async () => {
  await h?.close();
});

/** An element of 100 × 120 CSS px drawn at 1 px per face unit (about 4 times its box), and the painted pixels right of and below its box. */
async function outside(
  renderer: 'svg' | 'canvas',
  style = '',
): Promise<{ right: number; below: number; inside: number; drawn: boolean }> {
  await page.evaluate(
    async ([renderer, style]) => {
      const box = document.getElementById('box')!;
      box.replaceChildren();
      const el = document.createElement('grimace-face') as any;
      el.setAttribute('style', `width: 100px; height: 120px; ${style}`);
      el.setAttribute('renderer', renderer!);
      el.setAttribute('scale-mode', 'noScale');
      box.append(el);
      await el.ready;
      el.setScale(1);
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    },
    [renderer, style],
  );
  const drawn = await page.evaluate(() => {
    const el = document.querySelector('grimace-face') as any;
    const r = el.shadowRoot.querySelector('svg, canvas').getBoundingClientRect();
    return r.width > 200 && r.height > 200; // the face is larger than the box
  });
  const shot = PNG.sync.read(await page.screenshot({ clip: { x: 0, y: 0, width: 600, height: 600 } }));
  const painted = (x0: number, y0: number, x1: number, y1: number): number => {
    let n = 0;
    for (let y = y0; y < y1; y++)
      for (let x = x0; x < x1; x++) {
        const i = (y * shot.width + x) * 4;
        if (shot.data[i]! < 240 || shot.data[i + 1]! < 240 || shot.data[i + 2]! < 240) n++;
      }
    return n;
  };
  return {
    right: painted(125, 0, 600, 600),
    below: painted(0, 145, 125, 600),
    inside: painted(20, 20, 120, 140),
    drawn,
  };
}

describe('scale-mode="noScale"', () => {
  for (const renderer of ['svg', 'canvas'] as const) {
    it(`keeps the face inside the element's box (${renderer}), and shows the rest where the page asks for it`, async () => {
      const clipped = await outside(renderer);
      expect(clipped.drawn).toBe(true);
      expect(clipped.inside).toBeGreaterThan(1000);
      expect([clipped.right, clipped.below]).toEqual([0, 0]);
      const visible = await outside(renderer, 'overflow: visible');
      expect(visible.right + visible.below).toBeGreaterThan(1000);
      expect(h.unexpected([/the server responded with a status of 404/])).toEqual([]); // (the favicon)
    });
  }
});
