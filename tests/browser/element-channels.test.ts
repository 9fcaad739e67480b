// <grimace-face> and Grimace with sides, actions, mood and exaggeration: the attribute and the
// API take the same sets, getEmotion returns what was set, and bad input changes nothing.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  page = await h.open(
    '<grimace-face id="a"></grimace-face><grimace-face id="b" mood="0.8 0.3" emotions="joy:0.4"></grimace-face>',
  );
});

afterAll(async () => {
  await h?.close();
});

describe('channels on the element', () => {
  it('the attribute and setEmotion take side keys and give the same face; getEmotion returns what was set', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('a') as any;
      el.setAttribute('emotions', 'joy:0.4 surprise.right:0.8');
      const fromAttribute = { set: el.getEmotion(), geometry: el.grimace.getGeometry() };
      el.removeAttribute('emotions');
      el.setEmotion({ joy: 0.4, 'surprise.right': 0.8 });
      const fromApi = { set: el.getEmotion(), geometry: el.grimace.getGeometry() };
      el.setEmotion({ joy: 1, 'joy.left': 0 });
      const switchedOff = el.getEmotion();
      el.emotions = { joy: 0.5, 'joy.right': 0 };
      return {
        fromAttribute,
        fromApi,
        switchedOff,
        attribute: el.getAttribute('emotions'),
        label: el.getAttribute('aria-label'),
      };
    });
    expect(r.fromAttribute.set).toEqual({ joy: 0.4, 'surprise.right': 0.8 });
    expect(r.fromApi).toEqual(r.fromAttribute);
    // surprise on the face's right, the half as defined: the left half stays as at rest
    expect(r.fromApi.geometry.segments.lid_upper.mirror).toBeDefined();
    expect(r.switchedOff).toEqual({ joy: 1, 'joy.left': 0 });
    expect(r.attribute).toBe('joy:0.5 joy.right:0');
    expect(r.label).toBe('joy 50%');
  });

  it('mood: the attribute and setMood show moodToEmotions; a non-empty emotions attribute wins', async () => {
    const r = await page.evaluate(() => {
      const G = (window as any).G;
      const a = document.getElementById('a') as any;
      const b = document.getElementById('b') as any;
      const first = b.getEmotion(); // emotions="joy:0.4" wins over mood
      b.setAttribute('emotions', '');
      const fromMoodAttribute = b.getEmotion();
      a.setMood(0.8, 0.3);
      return { first, fromMoodAttribute, fromSetMood: a.getEmotion(), expected: G.moodToEmotions(0.8, 0.3) };
    });
    expect(r.first).toEqual({ joy: 0.4 });
    expect(r.fromMoodAttribute).toEqual(r.expected);
    expect(r.fromSetMood).toEqual(r.expected);
    expect(Object.keys(r.expected).length).toBeGreaterThan(0);
  });

  it('exaggeration: the attribute, the API and evaluate agree; 1 is as defined', async () => {
    const r = await page.evaluate(() => {
      const G = (window as any).G;
      const el = document.getElementById('a') as any;
      el.setEmotion({ joy: 0.5 });
      const plain = el.grimace.getGeometry();
      el.setAttribute('exaggeration', '1.5');
      const attribute = { k: el.getExaggeration(), geometry: el.grimace.getGeometry() };
      el.setExaggeration(1);
      const back = el.grimace.getGeometry();
      return {
        plain,
        attribute,
        back,
        expected: G.evaluate(el.face, { joy: 0.5 }, { exaggeration: 1.5 }),
        none: G.evaluate(el.face, { joy: 0.5 }),
      };
    });
    expect(r.attribute.k).toBe(1.5);
    expect(r.attribute.geometry).toEqual(r.expected);
    expect(r.back).toEqual(r.plain);
    expect(r.plain).toEqual(r.none);
  });

  it('bad input: a clear error, one error event, and the face stays', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('a') as any;
      el.removeAttribute('exaggeration');
      el.setEmotion({ 'joy.left': 0.7 });
      const before = JSON.stringify(el.grimace.getGeometry());
      const errors: string[] = [];
      el.addEventListener('error', (e: CustomEvent) => errors.push(String((e.detail as Error).message)));
      const thrown: string[] = [];
      for (const bad of [{ 'joy.up': 1 }, new Map([['joy', 1]]), { 'wink.left': 1 }]) {
        try {
          el.setEmotion(bad);
        } catch (e) {
          thrown.push((e as Error).message);
        }
      }
      try {
        el.setExaggeration(3);
      } catch (e) {
        thrown.push((e as Error).message);
      }
      el.setAttribute('emotions', 'joy.up:1');
      el.setAttribute('exaggeration', 'lots');
      el.setAttribute('mood', 'up');
      return { same: JSON.stringify(el.grimace.getGeometry()) === before, set: el.getEmotion(), thrown, errors };
    });
    expect(r.same).toBe(true);
    expect(r.set).toEqual({ 'joy.left': 0.7 });
    expect(r.thrown).toHaveLength(4);
    expect(r.thrown[0]).toMatch(/Unknown emotion "joy\.up"/);
    expect(r.thrown[1]).toMatch(/plain object.*a Map/);
    expect(r.thrown[3]).toMatch(/exaggeration must be a number from 0 to 2/);
    expect(r.errors).toEqual([
      expect.stringMatching(/Unknown emotion "joy\.up"/),
      expect.stringMatching(/^exaggeration: "lots"/),
      expect.stringMatching(/^mood: "up" — a mood is two numbers/),
    ]);
    // (the browser's own favicon request may 404: it is no 'http' problem of the page)
    expect(h.unexpected([/the server responded with a status of 404/])).toEqual([]);
  });

  it('fades both sides together and arrives at evaluate()', async () => {
    const r = await page.evaluate(async () => {
      const G = (window as any).G;
      const el = document.getElementById('a') as any;
      el.setEmotion({}, 0);
      const arrived = new Promise((resolve) => el.addEventListener('emotionset', resolve, { once: true }));
      el.setEmotion({ 'joy.left': 1, 'anger.right': 0.5 }, 0.2);
      await arrived;
      return {
        geometry: el.grimace.getGeometry(),
        expected: G.evaluate(el.face, { 'joy.left': 1, 'anger.right': 0.5 }),
      };
    });
    expect(r.geometry).toEqual(r.expected);
    expect(r.geometry.segments.lip_upper.mirror).toBeDefined();
  });
});
