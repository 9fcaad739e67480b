// The demo on a phone (375 × 700): the face stays in view, smaller, while the controls scroll,
// so a slider's effect is visible while it moves; on a desktop the layout is two columns.
import type { Browser } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { facePaths, openDemo, useDemo } from './demo-support.js';

const setup = useDemo();

/** The face's box in the viewport, and how much of it is visible. */
const faceInView = (page: import('playwright-core').Page) =>
  page.evaluate(() => {
    const r = document.querySelector('#face')!.getBoundingClientRect();
    const visible = Math.max(0, Math.min(r.bottom, innerHeight) - Math.max(r.top, 0));
    return { top: r.top, height: r.height, visible: visible / r.height, share: r.height / innerHeight };
  });

describe('the demo on a phone', () => {
  it('keeps the whole face in view while the sliders and the presets scroll, and it follows a slider', async () => {
    const demo = await openDemo(setup.browser, setup.server.url, '', { viewport: { width: 375, height: 700 } });
    const { page } = demo;
    const atTop = await faceInView(page);
    expect(atTop.share).toBeLessThan(0.4); // smaller than the screen, room for the controls
    for (const target of ['#sliders .slider[data-emotion="anger"] input', '#mood-pad', '.presets h2']) {
      await page.locator(target).scrollIntoViewIfNeeded();
      const view = await faceInView(page);
      expect(view.visible, target).toBe(1);
      // … and the control is on screen, not under the face.
      expect(
        await page.locator(target).evaluate((el) => {
          const r = el.getBoundingClientRect();
          const frame = document.querySelector('.face-frame')!.getBoundingClientRect();
          return r.top >= frame.bottom - 1 && r.top < innerHeight;
        }),
        target,
      ).toBe(true);
    }
    // The control and the face are on screen together: moving it changes what is shown.
    const slider = page.locator('#sliders .slider[data-emotion="anger"] input');
    await slider.scrollIntoViewIfNeeded();
    const before = await facePaths(page);
    await slider.focus();
    for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowRight');
    expect(await facePaths(page)).not.toBe(before);
    expect((await faceInView(page)).visible).toBe(1);
    expect(demo.problems).toEqual([]);
    await demo.close();
  });

  it('on a desktop, the face column stays beside the controls', async () => {
    const demo = await openDemo(setup.browser, setup.server.url, '', { viewport: { width: 1280, height: 800 } });
    const boxes = await demo.page.evaluate(() =>
      [document.querySelector('.stage')!, document.querySelector('.panels')!].map(
        (e) => e.getBoundingClientRect().left,
      ),
    );
    expect(boxes[1]! - boxes[0]!).toBeGreaterThan(300);
    await demo.close();
  });
});
