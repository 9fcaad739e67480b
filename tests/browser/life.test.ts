// Gaze and life in Chromium: lookAt and the gaze attribute (numbers, a point, the pointer),
// alive and setLife with blink events, pausing off screen and in a hidden page, reduced
// motion, nothing left running or listening when off, the canvas renderer, and captures of a
// living face that repeat for its seed. Gaze is checked on a test face of its own
// (tests/fixtures/gaze.xml: an iris that AU61–AU64 move, a lid that AU45 shuts).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ROOT, usePage } from './harness.js';

const GAZE_XML = readFileSync(join(ROOT, 'tests/fixtures/gaze.xml'), 'utf8');
const NO_GAZE_XML = readFileSync(join(ROOT, 'tests/fixtures/minimal.xml'), 'utf8'); // no AU61–AU64, no AU45
const { h, page } = usePage('<div id="box"></div>', { setup: instrument });

/** The gaze test face and its helpers in the page. */
async function instrument(page: Page): Promise<void> {
  // Counts the page's pointermove and visibilitychange listeners, to see that none is left.
  await page.evaluate((xml) => {
    const w = window as any;
    w.gazeFace = w.G.parseFacedata([xml]);
    w.listeners = new Map<string, number>();
    const add = document.addEventListener.bind(document),
      remove = document.removeEventListener.bind(document);
    const seen = new Set<unknown>();
    document.addEventListener = ((type: string, fn: any, o: any) => {
      if (!seen.has(fn)) {
        seen.add(fn);
        w.listeners.set(type, (w.listeners.get(type) ?? 0) + 1);
      }
      add(type, fn, o);
    }) as typeof document.addEventListener;
    document.removeEventListener = ((type: string, fn: any, o: any) => {
      if (seen.delete(fn)) w.listeners.set(type, w.listeners.get(type) - 1);
      remove(type, fn, o);
    }) as typeof document.removeEventListener;
    /** A <grimace-face> showing the gaze test face, 200 px wide at (x, y). */
    w.makeFace = async (html = '', x = 100, y = 100) => {
      const el = document.createElement('grimace-face') as any;
      el.style.cssText = `position:absolute;left:${x}px;top:${y}px;width:200px;height:240px`;
      if (html) for (const [k, v] of Object.entries(JSON.parse(html))) el.setAttribute(k, v as string);
      document.body.append(el);
      el.setFace(w.gazeFace);
      return el;
    };
    /** The iris's middle and the lid's height, in face units. */
    w.eye = (el: any) => {
      const g = el.getGeometry();
      const n = g.segments.iris.points,
        lid = g.segments.lid.points;
      return { x: (n[0][0] + n[1][0]) / 2, y: (n[0][1] + n[1][1]) / 2, lid: lid[0][1] };
    };
  }, GAZE_XML);
}

const eye = (id = 'f') => page.evaluate((id) => (window as any).eye((window as any)[id]), id);

describe('gaze', () => {
  it("lookAt turns the eyes (x to the page's right, y up) and leaves the expression alone", async () => {
    await page.evaluate(async () => {
      const w = window as any;
      w.f = await w.makeFace();
      w.f.setEmotion({ joy: 1 });
      await w.f.lookAt(0.5, 0);
    });
    await expect.poll(() => eye()).toMatchObject({ y: 0 });
    const right = await eye();
    expect(right.x).toBeGreaterThan(2); // the iris rests at x 0: AU61 moves it to +x
    await page.evaluate(() => (window as any).f.lookAt(-0.5, 0.5));
    await expect.poll(async () => (await eye()).x).toBeLessThan(-1);
    expect((await eye()).y).toBeLessThan(-1); // up is −y in face units
    expect(await page.evaluate(() => (window as any).f.getEmotion())).toEqual({ joy: 1 });
  });

  it("fades to a gaze in the fade time, and refuses bad arguments in the library's words", async () => {
    await page.evaluate(() => (window as any).f.lookAt(0, 0));
    await expect.poll(async () => (await eye()).x).toBeCloseTo(0, 6);
    await page.evaluate(() => (window as any).f.lookAt(1, 0, 1));
    await expect.poll(async () => (await eye()).x).toBeGreaterThan(0.5);
    await expect.poll(async () => (await eye()).x).toBeCloseTo(10, 6); // AU61 at 1: the muscle's whole 10 units
    const errors = await page.evaluate(async () => {
      const f = (window as any).f;
      const why = (p: Promise<void>) =>
        p.then(
          () => 'resolved',
          (e: Error) => `${e.name}: ${e.message}`,
        );
      return [
        await why(f.lookAt(2, 0)),
        await why(f.lookAt(0, 0, -1)),
        await why(f.lookAt({ x: Number.NaN, y: 0 })),
        await why(f.lookAt('up')),
        await why(f.setLife({ blink: 'yes' })),
        await why(f.setLife({ seed: 'a', speed: 2 })),
      ];
    });
    expect(errors).toEqual([
      'TypeError: lookAt(x, y, fadeTime): x must be a number from -1 to 1; got 2',
      'TypeError: fadeTime: -1 — the fade time must be a number of seconds from 0 to 60',
      expect.stringMatching(
        /^TypeError: lookAt\(point, fadeTime\): point must be an \{ x, y \} of finite client coordinates; got /,
      ),
      expect.stringMatching(/^TypeError: gaze: "up" — a gaze is two numbers from -1 to 1/),
      'TypeError: setLife(options): options.blink must be true or false; got "yes"',
      'TypeError: setLife(options): options.speed must be one of blink, gaze, breathe, seed, at; got "speed"',
    ]);
  });

  it('looks at a point of the page, saturating, and the gaze attribute sets the direction', async () => {
    await page.evaluate(async () => {
      const f = (window as any).f;
      const r = f.getBoundingClientRect();
      await f.lookAt({ x: r.right + 5000, y: r.top + r.height / 2 });
    });
    await expect.poll(async () => (await eye()).x).toBeGreaterThan(9); // far to the right: almost the whole turn
    await page.evaluate(() => (window as any).f.setAttribute('gaze', '-0.3 0.2'));
    await expect.poll(async () => (await eye()).x).toBeLessThan(-0.05);
    expect((await eye()).y).toBeLessThan(-0.05);
    const error = await page.evaluate(
      () =>
        new Promise<string>((resolve) => {
          const f = (window as any).f;
          f.addEventListener('error', (e: CustomEvent<Error>) => resolve(e.detail.message), { once: true });
          f.setAttribute('gaze', 'left');
        }),
    );
    expect(error).toMatch(/^gaze: "left" — a gaze is two numbers/);
  });

  it('gaze="pointer" follows the pointer over the page, and removes its listener when it stops', async () => {
    const before = await page.evaluate(() => (window as any).listeners.get('pointermove') ?? 0);
    await page.evaluate(() => (window as any).f.setAttribute('gaze', 'pointer'));
    await expect.poll(() => page.evaluate(() => (window as any).listeners.get('pointermove') ?? 0)).toBe(before + 1);
    await page.mouse.move(790, 200);
    await expect.poll(async () => (await eye()).x).toBeGreaterThan(3);
    await page.mouse.move(5, 200);
    await expect.poll(async () => (await eye()).x).toBeLessThan(-3);
    await page.evaluate(() => (window as any).f.removeAttribute('gaze'));
    await expect.poll(async () => (await eye()).x).toBeCloseTo(0, 6);
    expect(await page.evaluate(() => (window as any).listeners.get('pointermove') ?? 0)).toBe(before);
    expect(await page.evaluate(() => (window as any).f.grimace.animating)).toBe(false);
  });

  it('a face without the gaze channels has no gaze (and without AU45 no blinks), and no error', async () => {
    const moved = await page.evaluate(async (xml) => {
      const el = document.createElement('grimace-face') as any;
      document.body.append(el);
      el.setFace((window as any).G.parseFacedata([xml]));
      const before = JSON.stringify(el.getGeometry());
      await el.lookAt(0.8, 0.8);
      await el.setLife({ seed: 1, at: 2000 });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const after = JSON.stringify(el.getGeometry());
      el.remove();
      return before !== after;
    }, NO_GAZE_XML);
    expect(moved).toBe(false);
    expect(h.unexpected([/the server responded with a status of 404/, /favicon/])).toEqual([]); // (the favicon)
  });
});

describe('life', () => {
  it('blinks at the times the engine gives for its seed, with grimace-blink events', async () => {
    const { first, events } = await page.evaluate(async () => {
      const w = window as any;
      const seed = 'blinks';
      const life = w.G.createLife({ blink: true, gaze: true, breathe: true, seed });
      const first = life.blinksBetween(0, 60_000)[0];
      const f = (w.f2 = await w.makeFace('', 350, 100));
      const events: number[] = (w.events = []);
      f.addEventListener('grimace-blink', (e: CustomEvent<{ time: number }>) => events.push(e.detail.time));
      await f.setLife({ seed });
      return { first, events };
    });
    expect(events).toEqual([]);
    await expect.poll(() => page.evaluate(() => (window as any).events.length), { timeout: 60_000 }).toBeGreaterThan(0);
    expect(await page.evaluate(() => (window as any).events[0])).toBe(first);
    expect(await page.evaluate(() => (window as any).f2.getEmotion())).toEqual({});
  });

  it('pauses off screen and in a hidden page, and costs nothing when off', async () => {
    const animating = () => page.evaluate(() => (window as any).f2.grimace.animating);
    expect(await animating()).toBe(true);
    await page.evaluate(() => {
      (window as any).f2.style.top = '5000px';
    });
    await expect.poll(animating).toBe(false);
    await page.evaluate(() => {
      (window as any).f2.style.top = '100px';
    });
    await expect.poll(animating).toBe(true);
    await page.evaluate(() => {
      Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await expect.poll(animating).toBe(false);
    await page.evaluate(() => {
      delete (document as any).hidden;
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await expect.poll(animating).toBe(true);
    await page.evaluate(() => (window as any).f2.setLife(false));
    await expect.poll(animating).toBe(false);
    expect(await page.evaluate(() => (window as any).listeners.get('visibilitychange') ?? 0)).toBe(0);
    expect(await page.evaluate(() => (window as any).listeners.get('pointermove') ?? 0)).toBe(0);
    expect((await eye('f2')).lid).toBe(-12); // the lid open again
  });

  it('the alive attribute turns life on and off; its value is the seed', async () => {
    const states = await page.evaluate(async () => {
      const w = window as any;
      const f = await w.makeFace(JSON.stringify({ alive: 'a seed' }), 350, 100);
      await new Promise((r) => setTimeout(r, 0));
      await f.setLife({ seed: 'a seed' }); // the same life: loaded by now
      const on = f.alive && f.grimace.animating;
      f.alive = false;
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const off = f.grimace.animating || f.hasAttribute('alive');
      f.remove();
      return { on, off };
    });
    expect(states).toEqual({ on: true, off: false });
  });

  it('under prefers-reduced-motion keeps blinks and drops the gaze shifts and breathing', async () => {
    const p = await h.open('<div></div>');
    await p.emulateMedia({ reducedMotion: 'reduce' });
    const seen = await p.evaluate(async (xml) => {
      const w = window as any;
      const el = document.createElement('grimace-face') as any;
      document.body.append(el);
      el.setFace(w.G.parseFacedata([xml]));
      const iris = () => JSON.stringify(el.getGeometry().segments.iris.points);
      const rest = iris();
      // A seed whose first blink comes within 1.5 s at the reduced rate.
      const seed = Array.from({ length: 200 }, (_, i) => `s${i}`).find(
        (s) =>
          w.G.createLife({ blink: true, gaze: false, breathe: false, seed: s, blinkRate: 8.5 }).blinksBetween(0, 1500)
            .length > 0,
      );
      let blinked = false,
        moved = false;
      el.addEventListener('grimace-blink', () => {
        blinked = true;
      });
      await el.setLife({ seed });
      const start = performance.now();
      while (!blinked && performance.now() - start < 30_000) {
        await new Promise((r) => requestAnimationFrame(r));
        if (iris() !== rest) moved = true;
      }
      const picture = el.shadowRoot.querySelector('svg');
      return { blinked, moved, translate: picture.style.translate };
    }, GAZE_XML);
    expect(seen).toEqual({ blinked: true, moved: false, translate: '' });
    await p.close();
  });

  it('works with renderer="canvas", and a capture of a living face repeats for its seed and time', async () => {
    const shots = await page.evaluate(async () => {
      const w = window as any;
      const life = w.G.createLife({ blink: true, gaze: true, breathe: true, seed: 'shot' });
      const t = life.blinksBetween(0, 60_000)[0] + 50; // mid-blink
      const shot = async (renderer: string, at: number) => {
        const f = await w.makeFace(JSON.stringify({ renderer }), 600, 100);
        await f.setLife({ seed: 'shot', at });
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const lid = w.eye(f).lid;
        const blob: Blob = await f.capture('svg');
        f.remove();
        return { lid, svg: await blob.text() };
      };
      const a = await shot('canvas', t),
        b = await shot('canvas', t),
        c = await shot('svg', t),
        open = await shot('svg', 0);
      return { same: a.svg === b.svg && a.svg === c.svg, differs: open.svg !== a.svg, lid: a.lid, openLid: open.lid };
    });
    expect(shots.same).toBe(true);
    expect(shots.differs).toBe(true);
    expect(shots.lid).toBeGreaterThan(-6); // at least half shut, mid-blink
    expect(shots.openLid).toBe(-12);
    expect(h.unexpected([/the server responded with a status of 404/, /favicon/])).toEqual([]); // (the favicon)
  });
});
