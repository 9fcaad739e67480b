// createWorkerCrowd in Chromium: the same pictures as the one-canvas crowd (1× and 2×), the
// faces' API and events with the fades run in workers, accessibility, theming, many faces added
// and removed with nothing left behind, and the page's thread taking over where workers cannot
// draw (no OffscreenCanvas) or a worker fails, at its start or later, and faces moving between
// the page's bands and the workers' mid-fade.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { ROOT, startHarness, usePage, type Harness } from './harness.js';

const { h, page } = usePage('<div id="box"></div>');

/** In the page: helpers the tests share (window.T). */
const HELPERS = `
window.T = {
  wait: (ms) => new Promise((f) => setTimeout(f, ms)),
  /** Resolves once test() holds (true), or after a generous ms (false): a busy machine is slow, not wrong. */
  async until(test, ms = 30000) {
    const end = performance.now() + ms;
    while (!test()) { if (performance.now() > end) return false; await T.wait(10); }
    return true;
  },
  host(width, height) {
    const el = document.createElement('div');
    el.style.cssText = 'width:' + width + 'px;height:' + height + 'px';
    document.getElementById('box').append(el);
    return el;
  },
  /** The crowd's canvases drawn into one canvas of the element's size (device pixels). */
  picture(crowd, width, height, ratio) {
    const out = document.createElement('canvas');
    out.width = width * ratio; out.height = height * ratio;
    const ctx = out.getContext('2d');
    for (const c of crowd.canvases) ctx.drawImage(c, parseFloat(c.style.left) * ratio, parseFloat(c.style.top) * ratio, parseFloat(c.style.width) * ratio, parseFloat(c.style.height) * ratio);
    return ctx.getImageData(0, 0, out.width, out.height).data;
  },
  inked(data) { let n = 0; for (let i = 3; i < data.length; i += 4) if (data[i] > 0) n++; return n; },
  /** Mean of the largest channel difference, and the share of pixels off by more than 96. */
  diff(a, b) {
    let sum = 0, off = 0;
    for (let i = 0; i < a.length; i += 4) {
      let d = 0;
      for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(a[i + c] - b[i + c]));
      sum += d;
      if (d > 96) off++;
    }
    return { mean: sum / (a.length / 4), off: off / (a.length / 4) };
  },
  /** The crowd workers of the page that are running, each with what it asked the page for and was given. */
  workers: new Set(),
  /** Whether every overlay image a worker asked for has been given to it, and it has painted since. */
  imagesIn() {
    return [...T.workers].every((w) => w.asked === w.answered && (w.answered === 0 || w.paintedSince));
  },
  /**
   * Resolves once a band has repainted (a band that has nothing new to draw does not), every
   * worker has the overlay images (the hair) it asked for and has painted with them, and the
   * picture then holds still over 100 ms.
   */
  async painted(crowd) {
    const start = crowd.stats.bands.map((b) => b.frames);
    await T.until(() => crowd.stats.bands.some((b, i) => b.frames > (start[i] ?? 0)));
    await T.until(() => T.imagesIn());
    const w = crowd.element.clientWidth, h = crowd.element.clientHeight;
    const digest = () => { let d = 0; for (const v of T.picture(crowd, w, h, 1)) d = (Math.imul(d, 31) + v) | 0; return d; };
    let last = digest();
    for (const end = performance.now() + 30000; performance.now() < end;) {
      await T.wait(100);
      const now = digest();
      if (now === last) return;
      last = now;
    }
  },
};
// Each crowd worker, watched: the overlay images it asks for, the ones it is given, its paints.
window.Worker = class extends window.Worker {
  constructor(...args) {
    super(...args);
    Object.assign(this, { asked: 0, answered: 0, paintedSince: false });
    T.workers.add(this);
    this.addEventListener('message', ({ data }) => {
      if (data && data.type === 'image') this.asked++;
      if (data && data.type === 'painted') this.paintedSince = true;
    });
  }
  postMessage(message, transfer) {
    if (message && message.type === 'image') { this.answered++; this.paintedSince = false; }
    return super.postMessage(message, transfer);
  }
  terminate() {
    T.workers.delete(this);
    return super.terminate();
  }
};`;

beforeAll(async () => {
  await page.evaluate(HELPERS);
});

const SETS = [
  { joy: 1 },
  { sadness: 1 },
  { surprise: 0.7, fear: 0.5 },
  { anger: 1 },
  { 'AU2.left': 1, 'AU12.right': 0.8 },
  { disgust: 1 },
];

describe('createWorkerCrowd draws what the one-canvas crowd draws', () => {
  for (const ratio of [1, 2]) {
    it(`six faces in two workers at ${ratio}×`, async () => {
      const r = await page.evaluate(
        async ([sets, ratio]) => {
          const { G, T } = window as any;
          const W = 360,
            H = 240;
          const a = T.host(W, H);
          const crowd = G.createWorkerCrowd(a, { workers: 2, pixelRatio: ratio, cache: false });
          sets.forEach((set: any, i: number) =>
            crowd.add({ x: (i % 3) * 120, y: Math.floor(i / 3) * 120, width: 120, height: 120, emotions: set }),
          );
          const canvas = document.createElement('canvas');
          canvas.style.cssText = `display:block;width:${W}px;height:${H}px`;
          document.getElementById('box')!.append(canvas);
          const single = G.createCrowd(canvas, { pixelRatio: ratio, cache: false });
          sets.forEach((set: any, i: number) =>
            single.add({ x: (i % 3) * 120, y: Math.floor(i / 3) * 120, width: 120, height: 120, emotions: set }),
          );
          await T.painted(crowd);
          const ours = T.picture(crowd, W, H, ratio);
          const theirs = canvas.getContext('2d')!.getImageData(0, 0, W * ratio, H * ratio).data;
          const result = {
            workers: crowd.workers,
            bands: crowd.canvases.map((c: HTMLCanvasElement) => c.style.top),
            inked: T.inked(ours),
            ...T.diff(ours, theirs),
          };
          // Another expression in one box must show as a clear difference (the comparison can fail).
          crowd.faces[4].setEmotion({ joy: 1 });
          await T.painted(crowd);
          const changed = T.diff(T.picture(crowd, W, H, ratio), theirs);
          changed.off *= 6; // of the one box that changed, not of all six
          crowd.destroy();
          single.destroy();
          a.remove();
          canvas.remove();
          return { ...result, changed };
        },
        [SETS, ratio] as const,
      );
      expect(r.workers).toBe(2);
      expect(r.bands).toEqual(['0px', '120px']); // a row each
      expect(r.inked).toBeGreaterThan(0.4 * 360 * 240 * ratio * ratio);
      expect(r.mean).toBeLessThan(1.5);
      expect(r.off).toBeLessThan(0.001);
      expect(r.changed.off).toBeGreaterThan(0.005);
    });
  }
});

describe('the faces of a worker crowd', () => {
  it('fade in their workers, say when they arrive (the last change only), and check values on the page', async () => {
    const r = await page.evaluate(async () => {
      const { G, T } = window as any;
      const crowd = G.createWorkerCrowd(T.host(300, 120), { workers: 2 });
      const [a, b] = [0, 1].map((i) => crowd.add({ x: i * 100, y: 0, width: 100, height: 120 }));
      const seen: string[] = [];
      a.addEventListener('emotionset', (e: any) => seen.push('a ' + JSON.stringify(e.detail.emotions)));
      b.addEventListener('emotionset', (e: any) => seen.push('b ' + JSON.stringify(e.detail.emotions)));
      // A second: repainted more than once even where a busy machine gives few frames.
      a.setEmotion({ fear: 1 }, 1);
      a.setEmotion({ joy: 1 }, 1); // before the first fade ends: only this one arrives
      b.setEmotion({ anger: 0.5 }); // no fade: at once
      const atOnce = [...seen];
      const during = a.getEmotion();
      const frames0 = crowd.stats.bands[0].frames;
      await T.until(() => seen.length >= 2);
      const frames = crowd.stats.bands[0].frames - frames0; // a's band (b's stood still)
      let bad = '';
      try {
        a.setEmotion({ joy: 'lots' });
      } catch (e: any) {
        bad = `${e.name}: ${e.message}`;
      }
      a.setExaggeration(1.5, 0.2);
      await T.until(() => seen.length >= 3);
      const after = { a: a.getEmotion(), count: seen.length };
      crowd.destroy();
      return { atOnce, during, seen, frames, bad, after };
    });
    expect(r.atOnce).toEqual(['b {"anger":0.5}']);
    expect(r.during).toEqual({ joy: 1 });
    expect(r.seen.slice(0, 2)).toEqual(['b {"anger":0.5}', 'a {"joy":1}']);
    expect(r.frames).toBeGreaterThan(1); // repainted through the fade (how often depends on the machine's frame rate)
    expect(r.bad).toMatch(/^TypeError: .*joy/);
    expect(r.after).toEqual({ a: { joy: 1 }, count: 3 }); // the bad value changed nothing; the exaggeration fade arrived
  });

  it('keeps the element accessible, follows its CSS colours, and leaves nothing behind', async () => {
    const r = await page.evaluate(async () => {
      const { G, T } = window as any;
      const el = T.host(500, 240);
      el.style.setProperty('--grimace-skin', 'rgb(0, 0, 255)');
      const crowd = G.createWorkerCrowd(el, { workers: 2, pixelRatio: 1 });
      const faces = Array.from({ length: 40 }, (_, i) =>
        crowd.add({ x: (i % 10) * 50, y: Math.floor(i / 10) * 60, width: 50, height: 60 }),
      );
      const a11y = {
        role: el.getAttribute('role'),
        label: el.getAttribute('aria-label'),
        hidden: crowd.canvases.map((c: HTMLCanvasElement) => c.getAttribute('aria-hidden')),
      };
      await T.painted(crowd);
      // The middle of the first face's cheek: the skin colour.
      const pixel = (d: Uint8ClampedArray, x: number, y: number) =>
        Array.from(d.slice((y * 500 + x) * 4, (y * 500 + x) * 4 + 4));
      const blue = pixel(T.picture(crowd, 500, 240, 1), 15, 38);
      el.style.setProperty('--grimace-skin', 'rgb(255, 0, 0)');
      crowd.refreshTheme();
      await T.painted(crowd);
      const red = pixel(T.picture(crowd, 500, 240, 1), 15, 38);
      for (const f of faces) f.remove();
      await T.painted(crowd);
      const emptied = {
        faces: crowd.faces.length,
        inked: T.inked(T.picture(crowd, 500, 240, 1)),
        label: el.getAttribute('aria-label'),
      };
      crowd.destroy();
      let afterDestroy = '';
      try {
        crowd.add({ x: 0, y: 0, width: 10, height: 10 });
      } catch (e: any) {
        afterDestroy = e.message;
      }
      return { a11y, blue, red, emptied, canvasesLeft: el.querySelectorAll('canvas').length, afterDestroy };
    });
    expect(r.a11y).toEqual({ role: 'img', label: '40 faces', hidden: ['true', 'true'] });
    expect(r.blue.slice(0, 3)).toEqual([0, 0, 255]);
    expect(r.red.slice(0, 3)).toEqual([255, 0, 0]);
    expect(r.emptied).toEqual({ faces: 0, inked: 0, label: '0 faces' });
    expect(r.canvasesLeft).toBe(0);
    expect(r.afterDestroy).toBe('crowd.add: the crowd was destroyed');
  });

  it('refuses what it cannot use, with messages that say why', async () => {
    const r = await page.evaluate(() => {
      const { G } = window as any;
      const div = () => document.createElement('div');
      const tries = [
        () => G.createWorkerCrowd(document.createElement('canvas')),
        () => G.createWorkerCrowd(null),
        () => G.createWorkerCrowd(div(), { workers: 0 }),
        () => G.createWorkerCrowd(div(), { workers: 1.5 }),
        () => G.createWorkerCrowd(div(), { pixelRatio: 0 }),
        () => G.createCrowd(document.createElement('canvas'), { pixelRatio: NaN }),
        () => G.createWorkerCrowd(div(), { pixelRatio: 1e4 }),
        () => G.createCrowd(document.createElement('canvas'), { pixelRatio: 1e308 }),
        () => G.createWorkerCrowd(div(), { cache: { maxBytes: 1 } }),
        () => G.createCrowd(document.createElement('canvas'), { cache: new Map() }),
        () => G.createCrowd(document.createElement('canvas'), { cache: true }),
        () => G.createCrowd(document.createElement('canvas'), { pixelRatio: Infinity }),
      ];
      // what is allowed at the bounds still makes a crowd
      const ok = [
        G.createCrowd(document.createElement('canvas'), { pixelRatio: 8, cache: new G.FrameCache(1024) }),
        G.createCrowd(document.createElement('canvas'), { cache: false }),
      ];
      ok.forEach((c) => c.destroy());
      return tries.map((t) => {
        try {
          t();
          return 'no error';
        } catch (e: any) {
          return `${e.name}: ${e.message}`;
        }
      });
    });
    expect(r[0]).toMatch(
      /^TypeError: createWorkerCrowd\(element, options\): element must be an element .*not a <canvas>/,
    );
    expect(r[1]).toMatch(/^TypeError: createWorkerCrowd/);
    expect(r[2]).toBe(
      'TypeError: createWorkerCrowd(element, options): workers must be a whole number from 1 to 8; got 0',
    );
    expect(r[3]).toMatch(/got 1\.5$/);
    const ratio = 'pixelRatio must be a number above 0 and at most 8 (device pixels per CSS pixel)';
    expect(r[4]).toBe(`TypeError: createWorkerCrowd(element, options): ${ratio}; got 0`);
    expect(r[5]).toBe(`TypeError: createCrowd(canvas, options): ${ratio}; got NaN`);
    expect(r[6]).toBe(`TypeError: createWorkerCrowd(element, options): ${ratio}; got 10000`);
    expect(r[7]).toBe(`TypeError: createCrowd(canvas, options): ${ratio}; got 1e+308`);
    const cache = 'cache must be a FrameCache (new FrameCache(maxBytes)), or false for none';
    expect(r[8]).toBe(`TypeError: createWorkerCrowd(element, options): ${cache}; got an object`);
    expect(r[9]).toBe(`TypeError: createCrowd(canvas, options): ${cache}; got a Map`);
    expect(r[10]).toBe(`TypeError: createCrowd(canvas, options): ${cache}; got true`);
    expect(r[11]).toBe(`TypeError: createCrowd(canvas, options): ${ratio}; got Infinity`);
  });
});

/** Two faces in a worker crowd, one fading to `set`: what was drawn on the page's canvases and what arrived. */
const twoFaces = (p: Page, set: Record<string, number>) =>
  p.evaluate(async (set) => {
    const { G, T } = window as any;
    const crowd = G.createWorkerCrowd(T.host(200, 120), { workers: 2 });
    const a = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
    crowd.add({ x: 100, y: 0, width: 100, height: 120 });
    const seen: string[] = [];
    a.addEventListener('emotionset', (e: any) => seen.push(JSON.stringify(e.detail.emotions)));
    a.setEmotion(set, 0.3);
    await T.until(() => seen.length >= 1);
    for (let i = 0; i < 2; i++) await new Promise((f) => requestAnimationFrame(f)); // drawn
    const inked = crowd.canvases.map((c: HTMLCanvasElement) =>
      T.inked(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data),
    );
    const workers = crowd.workers;
    crowd.destroy();
    return { workers, inked, seen };
  }, set);

describe('where workers cannot draw, the page does', () => {
  it('without OffscreenCanvas: the bands are drawn on the page, the same faces and events', async () => {
    const p = await h.open('<div id="box"></div>', { head: '<script>delete window.OffscreenCanvas;</script>' });
    await p.evaluate(HELPERS);
    const r = await twoFaces(p, { sadness: 1 });
    await p.close();
    expect(r.workers).toBe(0);
    expect(r.inked.every((n: number) => n > 3000)).toBe(true);
    expect(r.seen).toEqual(['{"sadness":1}']);
  });

  it('a worker that fails to start: its band moves to the page, with a warning, and its faces go on', async () => {
    const h2 = await startHarness();
    try {
      h2.server.file(
        '/dist/grimace-face.crowd-worker.js',
        'throw new Error("a broken worker file");',
        'text/javascript',
      );
      const p = await h2.open('<div id="box"></div>');
      await p.evaluate(HELPERS);
      const r = await twoFaces(p, { surprise: 1 });
      expect(r.workers).toBe(0);
      expect(r.inked.every((n: number) => n > 3000)).toBe(true);
      expect(r.seen).toEqual(['{"surprise":1}']);
      expect(h2.warnings.filter((w) => /a worker failed/.test(w))).toHaveLength(2);
      expect(h2.problems.filter((x) => x.kind === 'pageerror')).toEqual([]);
    } finally {
      await h2.close();
    }
  });
});

/**
 * A harness whose crowd worker is the real one wrapped: after the first layout it is given
 * (one listing face `crashId`, if given), it throws `delay` ms later, as a worker that breaks.
 */
async function crashingWorkers(delay: number, crashId?: number): Promise<Harness> {
  const h2 = await startHarness();
  h2.server.file(
    '/dist/real-crowd-worker.js',
    readFileSync(join(ROOT, 'dist/grimace-face.crowd-worker.js')),
    'text/javascript',
  );
  h2.server.file(
    '/dist/grimace-face.crowd-worker.js',
    `import './real-crowd-worker.js';
const real = self.onmessage;
let first = true;
self.onmessage = (e) => {
  real(e);
  if (e.data.type !== 'layout' || !first) return;
  first = false;
  if (${crashId === undefined ? 'true' : `e.data.faces.some((f) => f.id === ${crashId})`}) setTimeout(() => { throw new Error('a worker that breaks'); }, ${delay});
};`,
    'text/javascript',
  );
  return h2;
}

describe('every emotionset once, wherever a face is drawn', () => {
  it('on the page: a fade started from an emotionset listener runs and arrives too', async () => {
    const p = await h.open('<div id="box"></div>', { head: '<script>delete window.OffscreenCanvas;</script>' });
    await p.evaluate(HELPERS);
    const r = await p.evaluate(async () => {
      const { G, T } = window as any;
      const crowd = G.createWorkerCrowd(T.host(100, 120), { workers: 1 });
      const a = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
      const next = [{ joy: 1 }, { fear: 1 }, { anger: 1 }];
      const seen: string[] = [];
      a.addEventListener('emotionset', (e: any) => {
        seen.push(JSON.stringify(e.detail.emotions));
        const set = next.shift();
        if (set) a.setEmotion(set, 0.15);
      });
      a.setEmotion({ sadness: 1 }, 0.15);
      await T.until(() => seen.length >= 4);
      crowd.destroy();
      return seen;
    });
    await p.close();
    expect(r).toEqual(['{"sadness":1}', '{"joy":1}', '{"fear":1}', '{"anger":1}']);
  });

  it('a worker that breaks later: a fade it finished is not told again; one it had not finished arrives once', async () => {
    const h2 = await crashingWorkers(700);
    try {
      const p = await h2.open('<div id="box"></div>');
      await p.evaluate(HELPERS);
      const r = await p.evaluate(async () => {
        const { G, T } = window as any;
        const crowd = G.createWorkerCrowd(T.host(100, 120), { workers: 1 });
        const a = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
        const seen: string[] = [];
        a.addEventListener('emotionset', (e: any) => seen.push(JSON.stringify(e.detail.emotions)));
        a.setEmotion({ joy: 1 }, 0.15); // arrives in the worker
        await T.until(() => seen.length >= 1);
        a.setEmotion({ fear: 1 }, 2); // still fading when the worker breaks
        await T.until(() => crowd.workers === 0 && seen.length >= 2);
        const out = {
          seen,
          workers: crowd.workers,
          inked: T.inked(crowd.canvases[0].getContext('2d').getImageData(0, 0, 100, 120).data),
        };
        crowd.destroy();
        return out;
      });
      expect(r.workers).toBe(0);
      expect(r.seen).toEqual(['{"joy":1}', '{"fear":1}']);
      expect(r.inked).toBeGreaterThan(3000);
      expect(h2.warnings.filter((w) => /a worker failed/.test(w))).toHaveLength(1);
    } finally {
      await h2.close();
    }
  });

  it("faces moved mid-fade between a band on the page and a worker's arrive once, at the move", async () => {
    const h2 = await crashingWorkers(0, 1); // the first band's worker breaks: that band is the page's
    try {
      const p = await h2.open('<div id="box"></div>');
      await p.evaluate(HELPERS);
      const r = await p.evaluate(async () => {
        const { G, T } = window as any;
        const crowd = G.createWorkerCrowd(T.host(300, 240), { workers: 2 });
        const f = [
          [0, 0],
          [100, 0],
          [0, 120],
          [100, 120],
        ].map(([x, y]) => crowd.add({ x, y, width: 100, height: 120 }));
        const seen: string[] = [];
        f.forEach((face: any, i: number) =>
          face.addEventListener('emotionset', (e: any) => seen.push(`${i + 1} ${JSON.stringify(e.detail.emotions)}`)),
        );
        await T.until(() => crowd.workers === 1);
        const mixed = crowd.workers;
        // Fades far longer than the test: each can only arrive by its move, however slow the machine.
        f[0].setEmotion({ joy: 1 }, 60); // on the page's band
        f[3].setEmotion({ anger: 1 }, 60); // in the worker's band
        await T.wait(100);
        f[0].setBox({ x: 200, y: 120, width: 100, height: 120 }); // into the worker's band
        await T.until(() => seen.length >= 1);
        const afterFirst = [...seen];
        f[3].setBox({ x: 200, y: 0, width: 100, height: 120 }); // into the page's band
        await T.until(() => seen.length >= 2);
        crowd.destroy();
        return { mixed, afterFirst, seen };
      });
      expect(r.mixed).toBe(1);
      expect(r.afterFirst).toEqual(['1 {"joy":1}']);
      expect(r.seen).toEqual(['1 {"joy":1}', '4 {"anger":1}']);
    } finally {
      await h2.close();
    }
  });
});
