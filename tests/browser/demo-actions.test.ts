// The demo's actions panel, mood pad, exaggeration, expression presets and share links, on the
// built-in face (its actions and expressions), in Debian's Chromium, driven like a person.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { moodToEmotions } from '../../src/core/mood.js';
import {
  canvasPicture,
  facePaths,
  launchChromium,
  openDemo,
  sliderValues,
  startDemoServer,
  type DemoPage,
  type DemoServer,
} from './demo-support.js';

let server: DemoServer;
let browser: Browser;
let neutral: string;

beforeAll(async () => {
  [server, browser] = await Promise.all([startDemoServer(), launchChromium()]);
  const d = await openDemo(browser, server.url);
  neutral = await facePaths(d.page);
  await d.close();
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

const emotionOf = (page: Page) =>
  page.evaluate(() =>
    document.querySelector<HTMLElement & { getEmotion(): Record<string, number> }>('#face')!.getEmotion(),
  );
const exaggerationOf = (page: Page) =>
  page.evaluate(() => document.querySelector<HTMLElement & { getExaggeration(): number }>('#face')!.getExaggeration());
const hashOf = (page: Page) => page.evaluate(() => location.hash);
const action = (page: Page, id: string) => page.locator(`.au[data-action="${id}"]`);

/** Opens the demo with the actions panel open and no fade. */
async function open(suffix = '', viewport?: { width: number; height: number }): Promise<DemoPage> {
  const d = await openDemo(browser, server.url, suffix, { viewport });
  await d.page.locator('#fade').fill('0');
  if (!(await d.page.locator('#actions-card').evaluate((el) => (el as HTMLDetailsElement).open))) {
    await d.page.locator('#actions-card summary').click();
  }
  return d;
}

describe('demo: actions', () => {
  it('has one slider per action of the face, labelled with its id and name', async () => {
    const d = await open();
    const { actions, labels } = await d.page.evaluate(() => {
      const el = document.querySelector<
        HTMLElement & {
          grimace: { face: { actions: string[]; definition: { actions: { id: string; label?: string }[] } } };
        }
      >('#face')!;
      const face = el.grimace.face;
      return { actions: face.actions, labels: face.definition.actions.map((a) => a.label ?? '') };
    });
    expect(actions.length).toBeGreaterThan(0);
    expect(await d.page.locator('.au').count()).toBe(actions.length);
    const i = Math.max(0, actions.indexOf('AU12'));
    expect((await action(d.page, actions[i]!).locator('.au-name').textContent())?.trim()).toBe(
      `${actions[i]} ${labels[i]}`.trim(),
    );
    // Each has a left / both / right choice, "both" to begin with.
    expect(
      await action(d.page, actions[i]!)
        .locator('input[type="radio"]')
        .evaluateAll((rs) => rs.map((r) => (r as HTMLInputElement).value)),
    ).toEqual(['left', 'both', 'right']);
    expect(await action(d.page, actions[i]!).locator('input[type="radio"]:checked').getAttribute('value')).toBe('both');
    expect(d.problems).toEqual([]);
    await d.close();
  });

  it('sets exactly the key of the chosen side on the element', async () => {
    const d = await open();
    const au = action(d.page, 'AU12');
    const slider = au.locator('input[type="range"]');
    await au.locator('label[title^="the face\'s left"]').click();
    await slider.fill('60');
    expect(await emotionOf(d.page)).toEqual({ 'AU12.left': 0.6 });
    expect(await hashOf(d.page)).toBe('#AU12.left=60');
    expect(await au.locator('output').textContent()).toBe('L 60 · R 0');
    const leftOnly = await facePaths(d.page);
    expect(leftOnly).not.toBe(neutral);

    // The side choice is a radio group: arrow keys move it (left → both → right).
    await au.locator('input[value="left"]').focus();
    await d.page.keyboard.press('ArrowRight');
    await d.page.keyboard.press('ArrowRight');
    expect(await au.locator('input[type="radio"]:checked').getAttribute('value')).toBe('right');
    expect(await slider.inputValue()).toBe('0'); // the right side's own value
    await slider.fill('30');
    expect(await emotionOf(d.page)).toEqual({ 'AU12.left': 0.6, 'AU12.right': 0.3 });

    await au.locator('label[title="both sides"]').click();
    await slider.fill('20');
    expect(await emotionOf(d.page)).toEqual({ AU12: 0.2, 'AU12.left': 0.6, 'AU12.right': 0.3 });
    expect(await hashOf(d.page)).toBe('#AU12=20&AU12.left=60&AU12.right=30');
    expect(await d.page.locator('#snippet').textContent()).toContain(
      'emotions="AU12:0.2 AU12.left:0.6 AU12.right:0.3"',
    );

    // The face's left only and its right only are mirror images, not the same drawing.
    await d.page.locator('#actions-clear').click();
    expect(await emotionOf(d.page)).toEqual({});
    expect(await facePaths(d.page)).toBe(neutral);
    await au.locator('label[title^="the face\'s right"]').click();
    await slider.fill('60');
    expect(await emotionOf(d.page)).toEqual({ 'AU12.right': 0.6 });
    expect(await facePaths(d.page)).not.toBe(leftOnly);
    expect(d.problems).toEqual([]);
    await d.close();
  });
});

describe('demo: mood pad', () => {
  /** The sliders moodToEmotions gives (whole percents, zeros left out). */
  const expected = (v: number, a: number): Record<string, number> =>
    Object.fromEntries(
      Object.entries(moodToEmotions(v, a))
        .map(([k, x]) => [k, Math.round(x * 100)] as const)
        .filter(([, x]) => x !== 0),
    );
  const activeSliders = async (page: Page) =>
    Object.fromEntries(Object.entries(await sliderValues(page)).filter(([, v]) => v > 0));

  it('moves with the arrow keys and sets the emotion sliders and the face', async () => {
    const d = await open();
    const pad = d.page.locator('#mood-pad');
    expect(await pad.getAttribute('role')).toBe('slider');
    expect(await pad.getAttribute('aria-label')).toMatch(/valence.*arousal/);
    await pad.focus();
    for (let i = 0; i < 6; i++) await d.page.keyboard.press('ArrowRight');
    await d.page.keyboard.press('Shift+ArrowUp');
    expect(await pad.getAttribute('aria-valuetext')).toBe('valence 0.30, arousal 0.25 (excited / alert)');
    const want = expected(0.3, 0.25);
    expect(Object.keys(want).length).toBeGreaterThan(0);
    expect(await activeSliders(d.page)).toEqual(want);
    expect(await emotionOf(d.page)).toEqual(Object.fromEntries(Object.entries(want).map(([k, v]) => [k, v / 100])));
    const moved = await facePaths(d.page);
    expect(moved).not.toBe(neutral);
    expect(await hashOf(d.page)).toContain('mood=0.3,0.25');

    await d.page.keyboard.press('Shift+ArrowLeft');
    await d.page.keyboard.press('Shift+ArrowLeft');
    await d.page.keyboard.press('Shift+ArrowLeft');
    expect(await pad.getAttribute('aria-valuetext')).toBe('valence −0.45, arousal 0.25 (tense / upset)');
    expect(await activeSliders(d.page)).toEqual(expected(-0.45, 0.25));
    expect(await facePaths(d.page)).not.toBe(moved);

    await d.page.keyboard.press('Home');
    expect(await pad.getAttribute('aria-valuetext')).toBe('valence 0.00, arousal 0.00 (neutral)');
    expect(await activeSliders(d.page)).toEqual({});
    expect(await facePaths(d.page)).toBe(neutral);

    // Moving a slider afterwards: the pad no longer says what the face shows, and the link drops the mood.
    await d.page.keyboard.press('ArrowDown');
    await d.page.locator('.slider[data-emotion="joy"] input').fill('40');
    expect(await pad.getAttribute('aria-valuetext')).toContain('the sliders have changed since');
    expect(await hashOf(d.page)).toContain('joy=40');
    expect(await hashOf(d.page)).not.toContain('mood=');
    expect(d.problems).toEqual([]);
    await d.close();
  });

  it('follows the pointer: a drag to the lower left is sad / bored, and actions stay', async () => {
    const d = await open();
    await action(d.page, 'AU12').locator('input[type="range"]').fill('50');
    const pad = d.page.locator('#mood-pad');
    await pad.scrollIntoViewIfNeeded();
    const box = (await pad.boundingBox())!;
    await d.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await d.page.mouse.down();
    await d.page.mouse.move(box.x + box.width * 0.1, box.y + box.height * 0.85, { steps: 6 });
    await d.page.mouse.up();
    expect(await pad.getAttribute('aria-valuetext')).toMatch(/^valence −0\.\d\d, arousal −0\.\d\d \(sad \/ bored\)$/);
    const set = await emotionOf(d.page);
    expect(set.AU12).toBe(0.5);
    expect(set.sadness).toBeGreaterThan(0);
    expect(d.problems).toEqual([]);
    await d.close();
  });
});

describe('demo: exaggeration', () => {
  it('reaches the element, the link and the snippet', async () => {
    const d = await open('#joy=100');
    const normal = await facePaths(d.page);
    expect(await exaggerationOf(d.page)).toBe(1);
    const presets = '#preset-grid canvas.preset-faces';
    const presetsAtStart = await canvasPicture(d.page, presets);
    expect(presetsAtStart.painted).toBeGreaterThan(0.1);
    const input = d.page.locator('#exaggeration');
    await input.fill('150');
    expect(await exaggerationOf(d.page)).toBe(1.5);
    expect(await d.page.locator('#exaggeration-value').textContent()).toBe('150 %');
    expect(await facePaths(d.page)).not.toBe(normal);
    expect(await hashOf(d.page)).toBe('#joy=100&exaggeration=150');
    expect(await d.page.locator('#snippet').textContent()).toContain(
      '<grimace-face emotions="joy:1" exaggeration="1.5"></grimace-face>',
    );
    // 0 % is the neutral face whatever the emotions.
    await input.fill('0');
    expect(await exaggerationOf(d.page)).toBe(0);
    expect(await facePaths(d.page)).toBe(neutral);
    // The presets' faces (drawn on one canvas over the grid) follow once the slider is let go.
    await input.dispatchEvent('change');
    expect(await d.page.locator(presets).getAttribute('data-exaggeration')).toBe('0');
    await expect.poll(async () => (await canvasPicture(d.page, presets)).digest).not.toBe(presetsAtStart.digest);
    const presetsAtZero = await canvasPicture(d.page, presets);
    await input.fill('100');
    await input.dispatchEvent('change');
    expect(await d.page.locator(presets).getAttribute('data-exaggeration')).toBe('1');
    await expect.poll(async () => (await canvasPicture(d.page, presets)).digest).not.toBe(presetsAtZero.digest);
    expect(await facePaths(d.page)).toBe(normal);
    expect(await hashOf(d.page)).toBe('#joy=100');
    expect(d.problems).toEqual([]);
    await d.close();
  });
});

describe('demo: expression presets', () => {
  it("shows the face's named expressions and its other emotions in an Expressions row", async () => {
    const d = await open();
    const { expressions, emotions } = await d.page.evaluate(() => {
      const el = document.querySelector<HTMLElement & { expressions: string[]; emotionLabels: string[] }>('#face')!;
      return { expressions: [...el.expressions], emotions: [...el.emotionLabels] };
    });
    expect(expressions.length).toBeGreaterThan(0);
    const row = d.page.locator('.preset-row.expressions .preset');
    const names = await row.evaluateAll((bs) => bs.map((b) => (b as HTMLElement).dataset.preset));
    const others = emotions.filter((e) => !['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'].includes(e));
    expect(names).toEqual([...others, ...expressions]);
    if (emotions.includes('contempt')) expect(names).toContain('contempt');
    expect(await d.page.locator('.preset-row.primaries .preset').count()).toBe(6);
    expect(await d.page.locator('.preset-row.blends .preset').count()).toBe(15);
    await d.close();
  });

  it('shows an expression: the face as the element draws it by name, the sliders, and the side', async () => {
    const d = await open();
    const name = await d.page.evaluate(() => {
      const list = document.querySelector<HTMLElement & { expressions: string[] }>('#face')!.expressions;
      return list.includes('wink') ? 'wink' : list[0]!;
    });
    const preset = d.page.locator(`.preset[data-preset="${name}"]`);
    await preset.click();
    expect(await preset.getAttribute('aria-pressed')).toBe('true');
    const set = await emotionOf(d.page);
    expect(Object.keys(set).length).toBeGreaterThan(0);
    expect(await facePaths(d.page)).not.toBe(neutral);
    // The same drawing as the element's own expression at intensity 1.
    const byName = await openDemo(browser, server.url);
    await byName.page.evaluate(
      (n) => document.querySelector<HTMLElement & { setEmotion(s: object): void }>('#face')!.setEmotion({ [n]: 1 }),
      name,
    );
    expect(await facePaths(d.page)).toBe(await facePaths(byName.page));
    await byName.close();
    // A key set on one side alone shows on its slider with that side chosen.
    const sided = Object.keys(set).find(
      (k) =>
        /\.(left|right)$/.test(k) &&
        !Object.keys(set).some((o) => o !== k && o.startsWith(k.replace(/\.(left|right)$/, '') + '.')) &&
        !(k.replace(/\.(left|right)$/, '') in set),
    );
    if (sided) {
      const [id, side] = sided.split(/\.(?=left$|right$)/) as [string, string];
      const au = action(d.page, id);
      if (await au.count()) {
        expect(await au.locator('input[type="radio"]:checked').getAttribute('value')).toBe(side);
        expect(Number(await au.locator('input[type="range"]').inputValue())).toBe(Math.round(set[sided]! * 100));
      }
    }
    // Another preset replaces it.
    await d.page.locator('.preset[data-preset="joy"]').click();
    expect(await emotionOf(d.page)).toEqual({ joy: 1 });
    expect(d.problems).toEqual([]);
    await d.close();
  });
});

describe('demo: share links', () => {
  it('round-trips actions per side, the mood and the exaggeration; the snippet reproduces the face', async () => {
    const a = await open();
    await action(a.page, 'AU12').locator('label[title^="the face\'s left"]').click();
    await action(a.page, 'AU12').locator('input[type="range"]').fill('60');
    await a.page.locator('#mood-pad').focus();
    for (let i = 0; i < 4; i++) await a.page.keyboard.press('ArrowLeft');
    await a.page.keyboard.press('Shift+ArrowDown');
    await a.page.locator('#exaggeration').fill('140');
    const hash = await hashOf(a.page);
    expect(hash).toMatch(/AU12\.left=60/);
    expect(hash).toMatch(/mood=-0\.2,-0\.25/);
    expect(hash).toMatch(/exaggeration=140$/);
    const face = await facePaths(a.page);
    const set = await emotionOf(a.page);
    const sliders = await sliderValues(a.page);
    const snippet = (await a.page.locator('#snippet').textContent())!;
    const valuetext = await a.page.locator('#mood-pad').getAttribute('aria-valuetext');
    await a.close();

    const b = await openDemo(browser, server.url, hash);
    expect(await facePaths(b.page)).toBe(face);
    expect(await emotionOf(b.page)).toEqual(set);
    expect(await exaggerationOf(b.page)).toBe(1.4);
    expect(await sliderValues(b.page)).toEqual(sliders);
    expect(await b.page.locator('#mood-pad').getAttribute('aria-valuetext')).toBe(valuetext);
    expect(await b.page.locator('#exaggeration').inputValue()).toBe('140');
    // The panel opens for a link that sets actions, with the side shown.
    expect(await b.page.locator('#actions-card').evaluate((el) => (el as HTMLDetailsElement).open)).toBe(true);
    expect(await action(b.page, 'AU12').locator('input[type="radio"]:checked').getAttribute('value')).toBe('left');
    expect(await hashOf(b.page)).toBe(hash);
    expect(b.problems).toEqual([]);

    // The snippet's HTML, pasted into a page of its own, draws the same face.
    const html = snippet.split('\n')[1]!;
    expect(html).toContain('AU12.left:0.6');
    expect(html).toContain('exaggeration="1.4"');
    await b.page.evaluate((h) => {
      document.querySelector('#face')!.remove();
      const holder = document.createElement('div');
      holder.innerHTML = h;
      holder.firstElementChild!.id = 'pasted';
      document.body.append(holder);
    }, html);
    await b.page.waitForFunction(() => !!document.querySelector('#pasted')?.shadowRoot?.querySelector('svg path'));
    expect(await facePaths(b.page, '#pasted')).toBe(face);
    await b.close();
  });

  it('opens a hand-written mood link, and survives bad input in the hash', async () => {
    const m = await openDemo(browser, server.url, '#mood=0.6,-0.2');
    const want = Object.entries(moodToEmotions(0.6, -0.2)).map(([k, v]) => [k, Math.round(v * 100)]);
    const sliders = await sliderValues(m.page);
    for (const [k, v] of want) expect(sliders[k as string]).toBe(v);
    expect(await m.page.locator('#mood-pad').getAttribute('aria-valuetext')).toBe(
      'valence 0.60, arousal −0.20 (calm / content)',
    );
    expect(await facePaths(m.page)).not.toBe(neutral);
    await m.close();

    for (const hash of [
      '#mood=abc&AU12.left=x&exaggeration=9999&%E0%A4%A',
      '#AU12.middle=5&wink=100&joy.left.right=3&=&&',
      '#exaggeration=-5&mood=1,2,3',
    ]) {
      const d = await openDemo(browser, server.url, hash);
      expect(d.problems, hash).toEqual([]);
      const x = await exaggerationOf(d.page);
      expect(x >= 0 && x <= 2, hash).toBe(true);
      await d.close();
    }
  });
});

describe('demo: phone layout', () => {
  it('fits a 390 px wide screen, the actions and the mood pad usable by touch', async () => {
    const d = await open('', { width: 390, height: 844 });
    expect(await d.page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    const pad = (await d.page.locator('#mood-pad').boundingBox())!;
    expect(pad.width).toBeGreaterThanOrEqual(200);
    expect(Math.abs(pad.width - pad.height)).toBeLessThan(2);
    const au = action(d.page, 'AU12');
    for (const box of await au
      .locator('.sides label')
      .evaluateAll((ls) => ls.map((l) => l.getBoundingClientRect().toJSON() as DOMRect))) {
      expect(box.height).toBeGreaterThanOrEqual(24);
      expect(box.width).toBeGreaterThanOrEqual(24);
    }
    const range = (await au.locator('input[type="range"]').boundingBox())!;
    expect(range.width).toBeGreaterThan(120);
    expect(d.problems).toEqual([]);
    await d.close();
  });
});
