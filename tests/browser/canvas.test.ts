// The canvas renderer, the frame cache and the crowd in Chromium: the same pictures as the SVG
// renderer (every emotion, a blend, one side, 1× and 2×), cache hits and eviction within the
// budget, theming from CSS, the element's API, events and accessibility with renderer="canvas",
// and many faces added and removed with nothing left behind.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  page = await h.open('<div id="box"></div>');
});

afterAll(async () => {
  await h?.close();
});

/**
 * SVG (renderSVGFrame drawn as an image) and canvas pictures of the same frame, compared; the
 * SVG is told the face's width in device pixels (pixelWidth) as the canvas knows it, unless
 * `sized` is false.
 */
const compare = (set: Record<string, number>, ratio: number, W = 200, sized = true) =>
  page.evaluate(
    async ([set, ratio, W, sized]) => {
      const G = (window as any).G;
      const face = G.getDefaultFace();
      const frame = G.evaluateFrame(face, set);
      const H = W * 1.2,
        w = W * ratio,
        h = H * ratio;
      const b0 = G.faceBounds(face),
        pixelWidth = Math.min(w / b0.width, h / b0.height) * b0.width;
      const img = new Image();
      img.src = URL.createObjectURL(
        new Blob([G.renderSVGFrame(face, frame, { width: w, height: h, ...(sized ? { pixelWidth } : {}) })], {
          type: 'image/svg+xml',
        }),
      );
      await img.decode();
      const a = document.createElement('canvas');
      a.width = w;
      a.height = h;
      a.getContext('2d')!.drawImage(img, 0, 0, w, h);
      const b = document.createElement('canvas');
      b.width = w;
      b.height = h;
      const renderer = G.createCanvasRenderer(face, { cache: false });
      // The overlays (the hair) are images: wait for a renderer to say each has loaded (it tells
      // once per overlay; `renderer`, made first, has them by then), however long a busy machine takes.
      await new Promise<void>((resolve) => {
        let toLoad = face.overlays.length;
        const r2 = G.createCanvasRenderer(face, {
          cache: false,
          onChange: () => {
            if (--toLoad === 0) resolve();
          },
        });
        r2.draw(b.getContext('2d'), frame, { x: 0, y: 0, width: W, height: H }, ratio);
        if (toLoad === 0) resolve();
      });
      renderer.draw(b.getContext('2d'), frame, { x: 0, y: 0, width: W, height: H }, ratio);
      const da = a.getContext('2d')!.getImageData(0, 0, w, h).data;
      const db = b.getContext('2d')!.getImageData(0, 0, w, h).data;
      let sum = 0,
        off = 0,
        opaque = 0;
      for (let i = 0; i < da.length; i += 4) {
        let d = 0;
        for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(da[i + c]! - db[i + c]!));
        sum += d;
        if (d > 96) off++;
        if (db[i + 3]! > 200) opaque++;
      }
      return { mean: sum / (w * h), off: off / (w * h), opaque: opaque / (w * h) };
    },
    [set, ratio, W, sized] as const,
  );

describe('the canvas renderer draws what the SVG renderer draws', () => {
  const sets: Record<string, number>[] = [
    {},
    { joy: 1 },
    { sadness: 1 },
    { surprise: 1 },
    { fear: 1 },
    { anger: 1 },
    { disgust: 1 },
    { contempt: 1 },
    { joy: 0.75, surprise: 0.75 },
    { 'AU2.left': 1, 'AU12.right': 0.8 },
    { wink: 1 },
  ];
  for (const ratio of [1, 2]) {
    for (const set of sets) {
      it(`${JSON.stringify(set)} at ${ratio}×`, async () => {
        const r = await compare(set, ratio);
        expect(r.opaque).toBeGreaterThan(0.4); // a face was drawn
        expect(r.mean).toBeLessThan(1.5); // of 255, over every pixel
        expect(r.off).toBeLessThan(0.003); // pixels that differ clearly: antialiasing at edges only
      });
    }
  }

  // Small faces: both renderers widen the same thin lines (src/render/plan-size.ts).
  for (const W of [32, 64]) {
    const small: Record<string, number>[] = [{}, { anger: 1 }, { surprise: 1 }];
    for (const set of small) {
      it(`${JSON.stringify(set)} at ${W} px`, async () => {
        const r = await compare(set, 1, W);
        expect(r.opaque).toBeGreaterThan(0.4);
        // at 32 px a face is a few hundred pixels, each edge a large share of them
        expect(r.mean).toBeLessThan(W === 32 ? 9 : 4);
        expect(r.off).toBeLessThan(W === 32 ? 0.03 : 0.01);
      });
    }
  }

  it('the small-face comparison can fail: an SVG not told its size differs from the canvas at 32 px', async () => {
    const told = await compare({ anger: 1 }, 1, 32),
      untold = await compare({ anger: 1 }, 1, 32, false);
    expect(untold.mean, JSON.stringify({ told, untold })).toBeGreaterThan(2 * told.mean);
  });

  it('the comparison can fail: another expression differs clearly', async () => {
    const r = await page.evaluate(async () => {
      const G = (window as any).G;
      const face = G.getDefaultFace();
      const draw = (set: object) => {
        const c = document.createElement('canvas');
        c.width = 200;
        c.height = 240;
        G.createCanvasRenderer(face, { cache: false }).draw(
          c.getContext('2d'),
          G.evaluateFrame(face, set),
          { x: 0, y: 0, width: 200, height: 240 },
          1,
        );
        return c.getContext('2d')!.getImageData(0, 0, 200, 240).data;
      };
      const a = draw({ joy: 1 }),
        b = draw({ anger: 1 });
      let off = 0;
      for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i]! - b[i]!) > 96) off++;
      return off / (200 * 240);
    });
    expect(r).toBeGreaterThan(0.003);
  });
});

describe('the frame cache', () => {
  it('keeps a frame asked for twice, draws it from the cache after that, and evicts the oldest past its budget', async () => {
    const r = await page.evaluate(async () => {
      const G = (window as any).G;
      const face = G.getDefaultFace();
      const cache = new G.FrameCache();
      const c = document.createElement('canvas');
      c.width = 100;
      c.height = 120;
      const ctx = c.getContext('2d')!;
      const renderer = G.createCanvasRenderer(face, { cache });
      const plain = G.createCanvasRenderer(face, { cache: false });
      await new Promise((f) => setTimeout(f, 100)); // the hair image: frames are cached once it is in
      const box = { x: 0, y: 0, width: 100, height: 120 };
      const joy = G.evaluateFrame(face, { joy: 1 });
      const first = [1, 2, 3, 4].map(() => renderer.draw(ctx, joy, box, 1));
      const picture = (f: unknown) => {
        ctx.clearRect(0, 0, 100, 120);
        renderer.draw(ctx, f, box, 1);
        return ctx.getImageData(0, 0, 100, 120).data;
      };
      const fromCache = picture(joy);
      const direct = (() => {
        ctx.clearRect(0, 0, 100, 120);
        plain.draw(ctx, joy, box, 1);
        return ctx.getImageData(0, 0, 100, 120).data;
      })();
      // The same picture, but for rounding where a bitmap is composited (antialiased edges).
      let sum = 0,
        off = 0;
      for (let i = 0; i < direct.length; i++) {
        const d = Math.abs(direct[i]! - fromCache[i]!);
        sum += d;
        if (d > 32) off++;
      }
      const most = { mean: sum / direct.length, off: off / direct.length };
      const afterJoy = cache.stats;
      // A budget of two pictures: a third evicts the least recently used.
      const bytes = afterJoy.bytes;
      cache.maxBytes = bytes * 2;
      for (const set of [{ anger: 1 }, { fear: 1 }])
        for (let i = 0; i < 2; i++) renderer.draw(ctx, G.evaluateFrame(face, set), box, 1);
      const afterThree = cache.stats;
      const again = renderer.draw(ctx, joy, box, 1); // evicted: drawn again
      return { first, most, afterJoy, afterThree, again };
    });
    expect(r.first).toEqual(['drawn', 'drawn', 'cache', 'cache']);
    expect(r.most.mean).toBeLessThan(0.5);
    expect(r.most.off).toBeLessThan(0.003);
    expect(r.afterJoy.entries).toBe(1);
    expect(r.afterThree.entries).toBe(2);
    expect(r.afterThree.evictions).toBe(1);
    expect(r.afterThree.bytes).toBeLessThanOrEqual(r.afterThree.maxBytes);
    expect(r.again).toBe('drawn');
  });

  it('a new theme or size is another picture, never a stale one', async () => {
    const r = await page.evaluate(() => {
      const G = (window as any).G;
      const face = G.getDefaultFace();
      const cache = new G.FrameCache();
      const c = document.createElement('canvas');
      c.width = 200;
      c.height = 240;
      const ctx = c.getContext('2d')!;
      const renderer = G.createCanvasRenderer(face, { cache });
      const frame = G.evaluateFrame(face, { joy: 1 });
      const skinAt = () => Array.from(ctx.getImageData(100, 150, 1, 1).data.slice(0, 3));
      for (let i = 0; i < 3; i++) renderer.draw(ctx, frame, { x: 0, y: 0, width: 200, height: 240 }, 1);
      const before = skinAt();
      renderer.setTheme({ skin: '#00ff00' });
      ctx.clearRect(0, 0, 200, 240);
      const drawn = renderer.draw(ctx, frame, { x: 0, y: 0, width: 200, height: 240 }, 1);
      const after = skinAt();
      const smaller = renderer.draw(ctx, frame, { x: 0, y: 0, width: 100, height: 120 }, 1);
      return { before, after, drawn, smaller };
    });
    expect(r.drawn).toBe('drawn');
    expect(r.smaller).toBe('drawn');
    expect(r.after).toEqual([0, 255, 0]);
    expect(r.before).not.toEqual(r.after);
  });
});

describe('<grimace-face renderer="canvas">', () => {
  it('keeps the API, events, accessibility and theming; switches back to SVG', async () => {
    const r = await page.evaluate(async () => {
      const box = document.getElementById('box')!;
      box.innerHTML =
        '<grimace-face id="c" renderer="canvas" emotions="joy:0.5" aria-label="Sam" style="width: 200px; height: 240px"></grimace-face>';
      const el = box.firstElementChild as any;
      const events: string[] = [];
      el.addEventListener('emotionset', (e: any) => events.push('emotionset ' + JSON.stringify(e.detail.emotions)));
      // Waits for the state, up to a generous 30 s (a busy machine is slow, not wrong).
      const until = async (test: () => boolean) => {
        for (let i = 0; i < 1500 && !test(); i++) await new Promise((f) => setTimeout(f, 20));
      };
      await until(() => el.shadowRoot.querySelector('canvas'));
      const canvas = el.shadowRoot.querySelector('canvas') as HTMLCanvasElement;
      // Drawn at its size (the face's middle is inked), however long that takes.
      await until(
        () =>
          canvas.width === 200 &&
          canvas.height === 240 &&
          canvas.getContext('2d')!.getImageData(canvas.width / 2, canvas.height / 2, 1, 1).data[3]! > 0,
      );
      const pixel = () =>
        Array.from(
          canvas
            .getContext('2d')!
            .getImageData(canvas.width / 2, canvas.height * 0.62, 1, 1)
            .data.slice(0, 3),
        );
      const out: Record<string, unknown> = {
        size: [canvas.width, canvas.height],
        hidden: canvas.getAttribute('aria-hidden'),
        label: el.getAttribute('aria-label'),
        role: el.getAttribute('role'),
        svg: el.shadowRoot.querySelector('svg') === null,
      };
      el.setEmotion({ anger: 1 });
      out.emotion = el.getEmotion();
      const skinBefore = pixel();
      el.style.setProperty('--grimace-skin', '#00ff00');
      await until(() => pixel().join() === '0,255,0');
      out.themed = pixel();
      out.skinBefore = skinBefore;
      el.setAttribute('renderer', 'svg');
      // Back to SVG at once: nothing to load.
      out.atOnce = [el.grimace.svg instanceof SVGSVGElement, el.shadowRoot.querySelector('canvas') === null];
      await until(() => el.shadowRoot.querySelector('svg'));
      out.back = [el.grimace.getRenderer(), el.shadowRoot.querySelector('canvas') === null, el.getEmotion()];
      el.setAttribute('renderer', 'webgl');
      await new Promise((f) => setTimeout(f, 20));
      out.afterBad = el.grimace.getRenderer();
      out.events = events;
      box.replaceChildren();
      return out;
    });
    expect(r.size).toEqual([200, 240]);
    expect(r.hidden).toBe('true');
    expect(r.label).toBe('Sam');
    expect(r.role).toBe('img');
    expect(r.svg).toBe(true);
    expect(r.emotion).toEqual({ anger: 1 });
    expect(r.themed).toEqual([0, 255, 0]);
    expect(r.skinBefore).not.toEqual([0, 255, 0]);
    expect(r.atOnce).toEqual([true, true]);
    expect(r.back).toEqual(['svg', true, { anger: 1 }]);
    expect(r.afterBad).toBe('svg');
    // The first expression's emotionset comes once listeners added in the same task can hear it.
    expect(r.events).toEqual(['emotionset {"joy":0.5}', 'emotionset {"anger":1}']);
  });
});

describe('<grimace-face renderer="canvas"> fading', () => {
  it('draws the frames of a fade without asking the frame cache (only the arriving frame may)', async () => {
    const r = await page.evaluate(async () => {
      const G = (window as any).G;
      // The page loads each overlay image once: load the face's first, so that none arrives mid-fade.
      await new Promise<void>((resolve) => {
        let toLoad = G.getDefaultFace().overlays.length;
        if (toLoad === 0) resolve();
        G.createCanvasRenderer(G.getDefaultFace(), {
          cache: false,
          onChange: () => {
            if (--toLoad === 0) resolve();
          },
        });
      });
      const box = document.getElementById('box')!;
      box.innerHTML = '<grimace-face renderer="canvas" style="width: 200px; height: 240px"></grimace-face>';
      const el = box.firstElementChild as any;
      const until = async (test: () => boolean) => {
        for (let i = 0; i < 1500 && !test(); i++) await new Promise((f) => setTimeout(f, 20));
      };
      await until(() => el.shadowRoot.querySelector('canvas'));
      const asked = () => G.sharedFrameCache.stats.hits + G.sharedFrameCache.stats.misses;
      const canvas = el.shadowRoot.querySelector('canvas') as HTMLCanvasElement;
      const ink = () => {
        const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4 * 97) n += d[i]! + d[i + 1]!;
        return n;
      };
      // Drawn, with the hair, before the fade starts.
      await until(() => ink() > 0);
      await new Promise((f) => requestAnimationFrame(() => requestAnimationFrame(f)));
      // The clock is held (performance.now and the frames' timestamps): the fade is drawn at
      // 100, 200, … 500 ms, one frame each, however many frames the machine manages.
      const realNow = performance.now,
        raf = window.requestAnimationFrame;
      let at = realNow.call(performance);
      performance.now = () => at;
      window.requestAnimationFrame = (cb) => raf.call(window, () => cb(at));
      const t0 = at;
      let frames = 0,
        changed = 0,
        last = ink();
      const arrived = new Promise((f) => el.addEventListener('emotionset', f, { once: true }));
      const before = asked();
      el.setEmotion({ joy: 1, surprise: 1 }, 0.6);
      for (let k = 1; k <= 5; k++) {
        at = t0 + 100 * k;
        await new Promise((f) => raf.call(window, f));
        frames++;
        const now = ink();
        if (now !== last) changed++;
        last = now;
      }
      at = t0 + 600;
      await arrived;
      performance.now = realNow;
      window.requestAnimationFrame = raf;
      const during = asked() - before;
      box.replaceChildren();
      return { frames, changed, during };
    });
    expect(r.changed).toBeGreaterThan(2); // the fade was drawn, frame by frame
    expect(r.during).toBeLessThanOrEqual(1); // only the arriving frame may ask
  });
});

describe('createCrowd', () => {
  it('draws many faces, fades them, says when each arrives, and leaves nothing behind when they go', async () => {
    const r = await page.evaluate(async () => {
      const G = (window as any).G;
      const canvas = document.createElement('canvas');
      canvas.style.cssText = 'width: 500px; height: 240px; display: block';
      document.getElementById('box')!.append(canvas);
      const crowd = G.createCrowd(canvas, { cache: new G.FrameCache() });
      const faces = Array.from({ length: 20 }, (_, i) =>
        crowd.add({ x: (i % 10) * 50, y: Math.floor(i / 10) * 120, width: 50, height: 120 }),
      );
      const label = canvas.getAttribute('aria-label');
      const arrived: string[] = [];
      faces[3].addEventListener('emotionset', (e: any) => arrived.push(JSON.stringify(e.detail.emotions)));
      faces[3].setEmotion({ fear: 1 }, 1); // a second: repainted more than once even where a busy machine gives few frames
      for (let i = 0; i < 1500 && arrived.length === 0; i++) await new Promise((f) => setTimeout(f, 20));
      await new Promise((f) => requestAnimationFrame(() => requestAnimationFrame(f)));
      const inked = () => {
        const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
        let n = 0;
        for (let i = 3; i < d.length; i += 4) if (d[i]! > 0) n++;
        return n;
      };
      const drawnWith20 = inked();
      const statsFading = crowd.stats;
      for (const f of faces) f.remove();
      for (let i = 0; i < 1500 && inked() > 0; i++) await new Promise((f) => setTimeout(f, 20));
      const afterRemove = { faces: crowd.faces.length, inked: inked(), label: canvas.getAttribute('aria-label') };
      let bad = '';
      try {
        crowd.add({ x: 0, y: 0, width: 0, height: 10 });
      } catch (e: any) {
        bad = e.message;
      }
      crowd.destroy();
      canvas.remove();
      return { label, arrived, drawnWith20, statsFading, afterRemove, bad };
    });
    expect(r.label).toBe('20 faces');
    expect(r.arrived).toEqual(['{"fear":1}']);
    expect(r.drawnWith20).toBeGreaterThan(1000);
    expect(r.statsFading.frames).toBeGreaterThan(1); // how many depends on the machine's frame rate
    expect(r.statsFading.cached).toBeGreaterThan(0); // the 19 faces that stood still
    expect(r.afterRemove).toEqual({ faces: 0, inked: 0, label: '0 faces' });
    expect(r.bad).toMatch(/^crowd\.add\(options\): width must be a finite number above 0; got 0/);
  });
});
