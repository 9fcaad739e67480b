// Life and gaze per face in both crowds (createCrowd and createWorkerCrowd), in Chromium: each
// face blinks on its own clock and seed, life leaves the expression's channels alone, lookAt
// turns the eyes by the gaze channels' convention (the same picture as the channels set), the
// worker runs life itself (no message per frame), and life stops while the crowd is off
// screen or the page hidden, and goes on when it is shown again.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createLife } from '../../src/life/life.js';
import { ROOT, usePage } from './harness.js';
import { CROWD_HELPERS, KINDS } from './crowd-helpers.js';

const { page } = usePage('<div id="box"></div>', { setup: (page) => page.evaluate(CROWD_HELPERS) });

/** The built-in face's files, and one that gives it eye turns (AU61–AU64) where it has none, pulling muscles any picture shows. */
const FILES = (JSON.parse(readFileSync(join(ROOT, 'facedata/index.json'), 'utf8')) as { files: string[] }).files.map(
  (f) => ({ xml: readFileSync(join(ROOT, 'facedata', f), 'utf8'), url: f }),
);
const turn = (id: string, group: string, muscle: string): string =>
  `<action id="${id}" label="${id}"><addinfluence group="${group}" muscle="${muscle}"><mapping type="polynomial"><values x0="0"/><param exponent="1" value="1"/></mapping></addinfluence></action>`;
const GAZE_FILE = {
  url: 'gaze.xml',
  xml: `<facedata>${turn('AU61', 'mouth', 'zygomaticus_major')}${turn('AU62', 'mouth', 'depressor_anguli_oris')}${turn('AU63', 'brow', 'frontalis_medial')}${turn('AU64', 'brow', 'corrugator')}</facedata>`,
};

describe('life per face in a crowd', () => {
  for (const kind of KINDS) {
    it(`${kind}: each face blinks on its own seed and clock, and keeps its expression`, async () => {
      const r = await page.evaluate(async (kind) => {
        const { T } = window as any;
        const { crowd, el } = T.crowd(kind, 600, 120);
        const faces = Array.from({ length: 6 }, (_, i) =>
          crowd.add({ x: i * 100, y: 0, width: 100, height: 120, emotions: { joy: 1 } }),
        );
        const first: number[] = faces.map(() => -1);
        faces.forEach((f: any, i: number) =>
          f.addEventListener('grimace-blink', () => {
            if (first[i]! < 0) first[i] = performance.now();
          }),
        );
        const before = faces.map((f: any) => f.life);
        const t0 = performance.now();
        for (const f of faces) f.setLife();
        const settings = faces.map((f: any) => f.life);
        const emotions = faces.map((f: any) => f.getEmotion());
        const blinked = await T.until(() => first.every((t) => t >= 0));
        const stillJoy = faces.map((f: any) => f.getEmotion());
        crowd.destroy();
        el.remove();
        return { before, settings, emotions, stillJoy, blinked, first: first.map((t) => t - t0) };
      }, kind);
      expect(r.before).toEqual(Array(6).fill(false));
      // On by default, each face with its own seed.
      expect(r.settings).toEqual(
        [1, 2, 3, 4, 5, 6].map((n) => ({ blink: true, gaze: true, breathe: true, seed: `crowd face ${n}` })),
      );
      expect(r.blinked).toBe(true);
      expect(r.emotions).toEqual(Array(6).fill({ joy: 1 }));
      expect(r.stillJoy).toEqual(Array(6).fill({ joy: 1 }));
      // Each face's first blink comes when its own seed says (its clock started at setLife), not together.
      const expected = r.settings.map((s) => createLife(s).blinksBetween(0, 60_000)[0]!);
      const spread = Math.max(...expected) - Math.min(...expected);
      expect(spread).toBeGreaterThan(500);
      const seen = Math.max(...r.first) - Math.min(...r.first);
      expect(seen).toBeGreaterThan(spread * 0.5); // one seed for all would blink them within a frame or two
    });
  }

  for (const kind of KINDS) {
    it(`${kind}: lookAt turns the eyes as the gaze channels do, and setLife(false) ends life where the face was`, async () => {
      const r = await page.evaluate(
        async ([kind, files, gazeFile]) => {
          const { G, T } = window as any;
          const built = G.getDefaultFace();
          const face = built.channelIndex.has('AU61') ? built : G.parseFacedata([...files, gazeFile]);
          const W = 300,
            H = 120;
          const { crowd, el } = T.crowd(kind, W, H, undefined, { cache: false });
          const a = crowd.add({ face, x: 0, y: 0, width: 100, height: 120, emotions: { joy: 0.5 } });
          const b = crowd.add({ face, x: 100, y: 0, width: 100, height: 120, emotions: { joy: 0.5 } });
          const c = crowd.add({ face, x: 200, y: 0, width: 100, height: 120, emotions: { joy: 0.5 } });
          await T.still(crowd, W, H, 0);
          const plain = T.picture(crowd, W, H);
          // a looks to the page's right and up; b is given the channels that convention names.
          a.lookAt(0.6, 0.4, 0.2);
          b.setEmotion({ joy: 0.5, AU61: 0.6, AU63: 0.4 });
          c.lookAt(-0.5, -0.7);
          let f = T.frames(crowd);
          await T.still(crowd, W, H, f);
          const looked = T.picture(crowd, W, H);
          const slice = (data: Uint8ClampedArray, i: number) => {
            const out = [];
            for (let y = 0; y < H; y++)
              for (let x = i * 100; x < i * 100 + 100; x++)
                for (let k = 0; k < 4; k++) out.push(data[(y * W + x) * 4 + k]);
            return out;
          };
          const aVsB = T.differ(slice(looked, 0), slice(looked, 1));
          const aMoved = T.differ(slice(looked, 0), slice(plain, 0));
          // c: the opposite turns.
          c.setEmotion({ joy: 0.5, AU62: 0.5, AU64: 0.7 });
          c.lookAt(0, 0);
          f = T.frames(crowd);
          await T.still(crowd, W, H, f);
          const cAsChannels = slice(T.picture(crowd, W, H), 2);
          c.setEmotion({ joy: 0.5 });
          c.lookAt(-0.5, -0.7);
          f = T.frames(crowd);
          await T.still(crowd, W, H, f);
          const cLooking = slice(T.picture(crowd, W, H), 2);
          const emotions = [a.getEmotion(), c.getEmotion()];
          // Life on and off again: the face shows its target and gaze, as before.
          let blinks = 0;
          a.addEventListener('grimace-blink', () => blinks++);
          a.setLife({ seed: 'x', gaze: false, breathe: false });
          await T.until(() => blinks > 0);
          a.setLife(false);
          f = T.frames(crowd);
          await T.still(crowd, W, H, f);
          const afterLife = T.differ(slice(T.picture(crowd, W, H), 0), slice(looked, 0));
          crowd.destroy();
          el.remove();
          return { aVsB, aMoved, cVsChannels: T.differ(cLooking, cAsChannels), emotions, afterLife, blinks };
        },
        [kind, FILES, GAZE_FILE] as const,
      );
      expect(r.aMoved).toBeGreaterThan(0.002); // the turn shows
      expect(r.aVsB).toBeLessThan(0.0005); // …as the channels it names
      expect(r.cVsChannels).toBeLessThan(0.0005);
      expect(r.emotions).toEqual([{ joy: 0.5 }, { joy: 0.5 }]); // gaze is not part of the expression
      expect(r.blinks).toBeGreaterThan(0);
      expect(r.afterLife).toBeLessThan(0.0005);
    });
  }

  it('refuses wrong life settings and directions, changing nothing', async () => {
    const r = await page.evaluate(() => {
      const { G, T } = window as any;
      const el = T.host('canvas', 100, 120);
      const crowd = G.createCrowd(el);
      const f = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
      const tries = [
        () => f.setLife('yes'),
        () => f.setLife({ blink: 1 }),
        () => f.setLife({ seed: {} }),
        () => f.setLife({ rate: 3 }),
        () => f.setLife(null),
        () => f.lookAt(2, 0),
        () => f.lookAt(0, Number.NaN),
        () => f.lookAt('0', 0),
        () => f.lookAt(0, 0, -1),
      ];
      const out = tries.map((t) => {
        try {
          t();
          return 'no error';
        } catch (e: any) {
          return `${e.name}: ${e.message}`;
        }
      });
      const life = f.life;
      crowd.destroy();
      el.remove();
      return { out, life };
    });
    // The element's checks, word for word.
    expect(r.out[0]).toMatch(/^TypeError: setLife\(options\): options must be an object .*; got "yes"/);
    expect(r.out[1]).toMatch(/^TypeError: setLife\(options\): options\.blink must be true or false; got 1/);
    expect(r.out[2]).toMatch(/options\.seed must be a string or a finite number/);
    expect(r.out[3]).toMatch(
      /^TypeError: setLife\(options\): options\.rate must be one of blink, gaze, breathe, seed, at/,
    );
    expect(r.out[4]).toMatch(/^TypeError: setLife\(options\): options must be an object/);
    expect(r.out[5]).toMatch(/^TypeError: lookAt\(x, y, fadeTime\): x must be a number from -1 to 1; got 2/);
    expect(r.out[6]).toMatch(/y must be a number from -1 to 1; got NaN/);
    expect(r.out[7]).toMatch(/^TypeError: gaze: "0" — a gaze is two numbers from -1 to 1/); // a string is read as the gaze attribute, as Grimace's lookAt reads it
    expect(r.out[8]).toMatch(/^TypeError: .*fade/);
    expect(r.life).toBe(false);
  });

  it('under reduced motion keeps slower blinks only, as the element does; `at` holds life at one time', async () => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    const r = await page.evaluate(async () => {
      const { G, T } = window as any;
      const el = T.host('canvas', 200, 120);
      const crowd = G.createCrowd(el);
      const [a, b] = [0, 1].map((i) => crowd.add({ x: i * 100, y: 0, width: 100, height: 120 }));
      a.setLife();
      b.setLife({ at: 1234, seed: 's' });
      const life = [a.life, b.life];
      await T.until(() => crowd.stats.frames > 1);
      (window as any).lifeCrowd = { crowd, el, a };
      return life;
    });
    expect(r[0]).toEqual({ blink: true, gaze: false, breathe: false, seed: 'crowd face 1', blinkRate: 8.5 });
    expect(r[1]).toMatchObject({ blink: true, gaze: false, breathe: false, seed: 's' });
    // Reduced motion off again: the face's life as set, at once.
    await page.emulateMedia({ reducedMotion: 'no-preference' });
    await expect
      .poll(() => page.evaluate(() => (window as any).lifeCrowd.a.life))
      .toEqual({ blink: true, gaze: true, breathe: true, seed: 'crowd face 1' });
    await page.evaluate(() => {
      const { crowd, el } = (window as any).lifeCrowd;
      crowd.destroy();
      el.remove();
    });
  });
});

describe('a crowd face looks at a point of the page, or follows the pointer', () => {
  for (const kind of KINDS) {
    it(`${kind}: from its own eyes, where its box is drawn: faces either side of a point look opposite ways`, async () => {
      const r = await page.evaluate(
        async ([kind, files, gazeFile]) => {
          const { G, T } = window as any;
          const built = G.getDefaultFace();
          const face = built.channelIndex.has('AU61') ? built : G.parseFacedata([...files, gazeFile]);
          const W = 300,
            H = 120;
          const { crowd, el } = T.crowd(kind, W, H, undefined, { cache: false });
          const a = crowd.add({ face, x: 0, y: 0, width: 100, height: 120 });
          const b = crowd.add({ face, x: 200, y: 0, width: 100, height: 120 });
          await T.still(crowd, W, H, 0);
          const plain = T.picture(crowd, W, H);
          const rect = el.getBoundingClientRect();
          const mid = { x: rect.left + 150, y: rect.top + 60 };
          a.lookAt({ x: rect.left + 5000, y: mid.y });
          const farRight = a.gaze;
          a.lookAt({ x: rect.left - 5000, y: mid.y }, 0.1);
          const farLeft = a.gaze;
          a.lookAt(mid);
          b.lookAt(mid, 0.2);
          const f = T.frames(crowd);
          await T.still(crowd, W, H, f);
          const looked = T.picture(crowd, W, H);
          // Moved by setBox to the point's other side, the same face looks the other way.
          a.setBox({ x: 200, y: 0, width: 100, height: 120 });
          b.setBox({ x: 0, y: 0, width: 100, height: 120 });
          const before = [a.gaze, b.gaze];
          a.lookAt(mid);
          b.lookAt(mid);
          const swapped = [a.gaze, b.gaze];
          crowd.destroy();
          el.remove();
          return { farRight, farLeft, a: before[0], b: before[1], swapped, changed: T.differ(looked, plain) };
        },
        [kind, FILES, GAZE_FILE] as const,
      );
      expect(r.farRight[0]).toBeGreaterThan(0.99); // far to the right: the whole turn right
      expect(r.farLeft[0]).toBeLessThan(-0.99);
      expect(r.a[0]).toBeGreaterThan(0.3); // a, left of the point, looks right…
      expect(r.b[0]).toBeCloseTo(-r.a[0], 6); // …b, as far to its right, as far left
      expect(r.b[1]).toBeCloseTo(r.a[1], 6);
      expect(r.changed).toBeGreaterThan(0.002); // and the eyes moved in the picture
      expect(r.swapped[0]).toEqual(r.b);
      expect(r.swapped[1]).toEqual(r.a);
    });
  }

  for (const kind of KINDS) {
    it(`${kind}: 'pointer' follows pointermove with one listener per crowd, until another lookAt; none after destroy`, async () => {
      const r = await page.evaluate(async (kind) => {
        const { T } = window as any;
        // Counts the document's pointermove listeners.
        let listeners = 0;
        const add = document.addEventListener,
          remove = document.removeEventListener;
        const seen = new Set<unknown>();
        document.addEventListener = function (this: Document, type: string, fn: any, o?: any) {
          if (type === 'pointermove' && !seen.has(fn)) {
            seen.add(fn);
            listeners++;
          }
          return add.call(this, type, fn, o);
        } as typeof add;
        document.removeEventListener = function (this: Document, type: string, fn: any, o?: any) {
          if (type === 'pointermove' && seen.delete(fn)) listeners--;
          return remove.call(this, type, fn, o);
        } as typeof remove;
        try {
          const W = 300,
            H = 120;
          const { crowd, el } = T.crowd(kind, W, H, undefined, { cache: false });
          const a = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
          const b = crowd.add({ x: 200, y: 0, width: 100, height: 120 });
          await T.still(crowd, W, H, 0);
          const plain = T.picture(crowd, W, H);
          const rect = el.getBoundingClientRect();
          const move = (x: number, y: number) =>
            document.dispatchEvent(new PointerEvent('pointermove', { clientX: x, clientY: y }));
          const out: Record<string, unknown> = { idle: listeners };
          a.lookAt('pointer');
          b.lookAt('pointer', 0.5);
          out.following = listeners;
          out.notYet = [a.gaze, b.gaze]; // the eyes stay until the pointer moves
          move(rect.left + 5000, rect.top + 60);
          out.right = [a.gaze, b.gaze];
          const f = T.frames(crowd);
          // The picture follows (in a worker crowd, drawn by its worker).
          out.drawn = await T.until(() => T.frames(crowd) > f && T.differ(T.picture(crowd, W, H), plain) > 0.002);
          move(rect.left - 5000, rect.top + 60);
          out.left = [a.gaze, b.gaze];
          move(rect.left + 150, rect.top + 60); // between them
          out.between = [a.gaze, b.gaze];
          a.lookAt(0.25, 0);
          move(rect.left + 5000, rect.bottom + 5000);
          out.aStopped = a.gaze;
          out.bFollows = b.gaze;
          out.oneLeft = listeners;
          b.lookAt({ x: rect.left, y: rect.top });
          out.none = listeners;
          a.lookAt('pointer');
          out.again = listeners;
          crowd.destroy();
          out.destroyed = listeners;
          b.lookAt('pointer'); // a face of a destroyed crowd follows nothing
          out.destroyedFollow = listeners;
          move(rect.left - 5000, rect.top);
          out.afterDestroy = a.gaze;
          el.remove();
          return out as any;
        } finally {
          document.addEventListener = add;
          document.removeEventListener = remove;
        }
      }, kind);
      expect(r.idle).toBe(0);
      expect(r.following).toBe(1); // two faces, one listener
      expect(r.notYet).toEqual([
        [0, 0],
        [0, 0],
      ]);
      expect(r.right[0][0]).toBeGreaterThan(0.99);
      expect(r.right[1][0]).toBeGreaterThan(0.99);
      expect(r.right[0][1]).toBeCloseTo(r.right[1][1], 6);
      expect(r.drawn).toBe(true);
      expect(r.left[0][0]).toBeLessThan(-0.99);
      expect(r.left[1][0]).toBeLessThan(-0.99);
      expect(r.between[0][0]).toBeGreaterThan(0.3);
      expect(r.between[1][0]).toBeCloseTo(-r.between[0][0], 6);
      expect(r.aStopped).toEqual([0.25, 0]);
      expect(r.bFollows[0]).toBeGreaterThan(0.5);
      expect(r.bFollows[1]).toBeLessThan(-0.99); // far below: down
      expect(r.oneLeft).toBe(1);
      expect(r.none).toBe(0);
      expect(r.again).toBe(1);
      expect(r.destroyed).toBe(0);
      expect(r.afterDestroy).toEqual([0.25, 0]);
      expect(r.destroyedFollow).toBe(0);
    });
  }

  it('refuses a bad point, and changes nothing: the gaze and the following stay', async () => {
    const r = await page.evaluate(() => {
      const { G, T } = window as any;
      const el = T.host('canvas', 200, 120);
      const crowd = G.createCrowd(el);
      const f = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
      const g = crowd.add({ x: 100, y: 0, width: 100, height: 120 });
      f.lookAt(0.3, -0.2);
      g.lookAt('pointer');
      const tries = [
        () => f.lookAt({ x: Number.NaN, y: 0 }),
        () => f.lookAt({ x: 10 }),
        () => f.lookAt({ x: 0, y: Infinity }),
        () => f.lookAt('left'),
        () => f.lookAt({ x: 0, y: 0 }, -1),
        () => g.lookAt({ x: 0, y: '5' }),
        () => g.lookAt('up', 0),
      ];
      const out = tries.map((t) => {
        try {
          t();
          return 'no error';
        } catch (e: any) {
          return `${e.name}: ${e.message}`;
        }
      });
      const gaze = f.gaze;
      const rect = el.getBoundingClientRect();
      document.dispatchEvent(new PointerEvent('pointermove', { clientX: rect.left - 5000, clientY: rect.top + 60 }));
      const g1 = g.gaze;
      crowd.destroy();
      el.remove();
      return { out, gaze, g1 };
    });
    // Grimace's lookAt's words.
    expect(r.out[0]).toMatch(
      /^TypeError: lookAt\(point, fadeTime\): point must be an \{ x, y \} of finite client coordinates; got /,
    );
    expect(r.out[1]).toMatch(/^TypeError: lookAt\(point, fadeTime\): point must be an \{ x, y \}/);
    expect(r.out[2]).toMatch(/^TypeError: lookAt\(point, fadeTime\): point must be/);
    expect(r.out[3]).toMatch(/^TypeError: gaze: "left" — a gaze is two numbers from -1 to 1/);
    expect(r.out[4]).toMatch(/^TypeError: .*fade/);
    expect(r.out[5]).toMatch(/^TypeError: lookAt\(point, fadeTime\): point must be/);
    expect(r.out[6]).toMatch(/^TypeError: gaze: "up"/);
    expect(r.gaze).toEqual([0.3, -0.2]);
    expect(r.g1[0]).toBeLessThan(-0.99); // still following
  });
});

describe('a worker crowd runs life in its workers', () => {
  it('sends nothing per frame while its faces live', async () => {
    const r = await page.evaluate(async () => {
      const { T } = window as any;
      let posted = 0;
      const post = Worker.prototype.postMessage;
      Worker.prototype.postMessage = function (this: Worker, ...args: any[]) {
        posted++;
        return (post as any).apply(this, args);
      };
      try {
        const { crowd, el } = T.crowd('workers', 400, 240);
        const faces = Array.from({ length: 8 }, (_, i) =>
          crowd.add({ x: (i % 4) * 100, y: Math.floor(i / 4) * 120, width: 100, height: 120 }),
        );
        for (const f of faces) f.setLife();
        await T.until(() => crowd.stats.frames > 2);
        const sent = posted,
          frames = crowd.stats.frames;
        let blinks = 0;
        for (const f of faces) f.addEventListener('grimace-blink', () => blinks++);
        await T.until(() => crowd.stats.frames >= frames + 30 && blinks > 0);
        const result = {
          perFrame: (posted - sent) / (crowd.stats.frames - frames),
          frames: crowd.stats.frames - frames,
          blinks,
          workers: crowd.workers,
        };
        crowd.destroy();
        el.remove();
        return result;
      } finally {
        Worker.prototype.postMessage = post;
      }
    });
    expect(r.workers).toBe(2);
    expect(r.frames).toBeGreaterThanOrEqual(30);
    expect(r.blinks).toBeGreaterThan(0);
    expect(r.perFrame).toBe(0);
  });
});

describe('life pauses while a crowd is not shown', () => {
  for (const kind of KINDS) {
    it(`${kind}: off screen, and in a hidden page, its faces stand still; shown again, they live on`, async () => {
      const r = await page.evaluate(async (kind) => {
        const { T } = window as any;
        // A crowd far below the viewport, and one in it: both living (a living face repaints only
        // while it blinks, its eyes move or its breath lifts it by a pixel).
        const away = T.crowd(kind, 200, 120, 5000);
        const here = T.crowd(kind, 200, 120, 0);
        for (const { crowd } of [away, here])
          for (let i = 0; i < 2; i++) crowd.add({ x: i * 100, y: 0, width: 100, height: 120 }).setLife();
        await T.until(() => here.frames() > 5);
        // While the one in view repaints 40 times, the one off screen does not (once, at most, before its observer said).
        let a0 = away.frames(),
          h0 = here.frames();
        await T.until(() => here.frames() >= h0 + 15);
        const offScreen = { away: away.frames() - a0, here: here.frames() - h0 };
        // Brought into view, it lives.
        away.el.style.top = '130px';
        a0 = away.frames();
        const resumed = await T.until(() => away.frames() >= a0 + 5);
        // A hidden page: neither lives; a third crowd's fade goes on meanwhile (fades do not pause).
        const fader = T.crowd(kind, 100, 120, 260);
        const f = fader.crowd.add({ x: 0, y: 0, width: 100, height: 120 });
        let fades = 0;
        f.addEventListener('emotionset', () => {
          fades++;
          f.setEmotion(fades % 2 ? { joy: 1 } : {}, 0.3);
        });
        Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
        document.dispatchEvent(new Event('visibilitychange'));
        f.setEmotion({ sadness: 1 }, 0.3);
        // (A worker may have a repaint or two on the way when it is told.)
        await T.until(() => fades >= 2);
        a0 = away.frames();
        h0 = here.frames();
        await T.until(() => fades >= 5);
        const inHidden = { away: away.frames() - a0, here: here.frames() - h0, fades };
        delete (document as any).visibilityState; // the prototype's again
        document.dispatchEvent(new Event('visibilitychange'));
        h0 = here.frames();
        const shownAgain = await T.until(() => here.frames() >= h0 + 5);
        for (const c of [away, here, fader]) {
          c.crowd.destroy();
          c.el.remove();
        }
        return { offScreen, resumed, inHidden, shownAgain };
      }, kind);
      expect(r.offScreen.here).toBeGreaterThanOrEqual(15);
      expect(r.offScreen.away).toBeLessThanOrEqual(1);
      expect(r.resumed).toBe(true);
      expect(r.inHidden.fades).toBeGreaterThanOrEqual(5);
      expect(r.inHidden.away).toBeLessThanOrEqual(1);
      expect(r.inHidden.here).toBeLessThanOrEqual(1);
      expect(r.shownAgain).toBe(true);
    });
  }
});
