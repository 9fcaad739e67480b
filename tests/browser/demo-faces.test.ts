// The demo's face picker: the built-in faces by name, the choice in the share link (`face=`),
// a link with a face opening on it, and the expression kept across the switch.
import type { Browser } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { facePaths, openDemo, sliderValues, useDemo } from './demo-support.js';

const setup = useDemo();

/** The overlay's place on the big face: which built-in face is shown. */
const hairX = (page: import('playwright-core').Page) =>
  page.evaluate(
    () =>
      (document.querySelector('#face') as unknown as { face: { definition: { overlays: { x: number }[] } } }).face
        .definition.overlays[0]!.x,
  );

describe('demo: built-in faces', () => {
  it('picks the second face, keeps the expression, and puts face= in the link; back to the default leaves it out', async () => {
    const d = await openDemo(setup.browser, setup.server.url, '#joy=75');
    const { page } = d;
    expect(await page.locator('#face-picker option').allTextContents()).toEqual([
      'default',
      'rosa',
      'ada',
      'kofi',
      'mei',
      'arjun',
      'elena',
      'tom',
    ]);
    expect(await page.locator('#face-picker').inputValue()).toBe('default');
    const before = await facePaths(page);
    await page.locator('#face-picker').selectOption('rosa');
    await expect.poll(() => page.evaluate(() => location.hash)).toBe('#face=rosa&joy=75');
    expect(await hairX(page)).toBe(-230);
    expect(await facePaths(page)).not.toBe(before);
    expect((await sliderValues(page)).joy).toBe(75);
    expect(await page.locator('#face-name').textContent()).toBe('the built-in face “rosa”');
    expect(await page.locator('#snippet').textContent()).toContain('<grimace-face face="rosa" emotions="joy:0.75">');
    await page.locator('#face-picker').selectOption('default');
    await expect.poll(() => page.evaluate(() => location.hash)).toBe('#joy=75');
    expect(await hairX(page)).toBe(-190);
    expect(d.problems).toEqual([]);
    await d.close();
  });

  it('opens a link with face= on that face, and ignores a name that is not one', async () => {
    const d = await openDemo(setup.browser, setup.server.url, '#face=rosa&surprise=60');
    await expect.poll(() => hairX(d.page)).toBe(-230);
    expect(await d.page.locator('#face-picker').inputValue()).toBe('rosa');
    expect((await sliderValues(d.page)).surprise).toBe(60);
    expect(await d.page.evaluate(() => location.hash)).toBe('#face=rosa&surprise=60');
    await d.page.evaluate(() => {
      location.hash = '#face=nobody&joy=20';
    });
    await expect.poll(() => hairX(d.page)).toBe(-190);
    expect((await sliderValues(d.page)).joy).toBe(20);
    expect(d.problems).toEqual([]);
    await d.close();
  });
});
