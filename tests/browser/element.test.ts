// <grimace-face> and the Grimace API in Chromium. One browser and one page for most tests.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, startHarness, type Harness } from './harness.js';

// In-page helpers (window.T), loaded with every page.
const HELPERS = `<script type="module">
const visible = (el) => { for (let e = el; e && e.nodeType === 1; e = e.parentNode) if (e.getAttribute('display') === 'none') return false; return true; };
window.T = {
  /** The d strings of the drawn paths, in document order. */
  paths(svg) { return [...svg.querySelectorAll('path[d]')].filter(visible).map((p) => p.getAttribute('d')); },
  /** The same for the string renderer's document. */
  stringPaths(text) { return T.paths(new DOMParser().parseFromString(text, 'image/svg+xml').documentElement); },
  svg(el) { return el.shadowRoot.querySelector('svg'); },
  events: [],
  wait: (ms) => new Promise((r) => setTimeout(r, ms)),
  next(el, type) { return new Promise((resolve) => el.addEventListener(type, resolve, { once: true })); },
  /**
   * Holds the page's clock, so a test can look at a fade at a time it chooses, however fast or
   * slow the machine: performance.now() and the timestamps animation frames get are the held
   * time until release(); the real frames still come, and each steps the fades to that time.
   */
  holdClock() {
    const now = performance.now, raf = window.requestAnimationFrame;
    let at = now.call(performance);
    performance.now = () => at;
    window.requestAnimationFrame = (cb) => raf.call(window, () => cb(at));
    return {
      get at() { return at; },
      set(ms) { at = ms; },
      /** Resolves after the next animation frame (the loop's, requested earlier, runs before it). */
      frame: () => new Promise((r) => raf.call(window, () => r())),
      release() { performance.now = now; window.requestAnimationFrame = raf; },
    };
  },
};
for (const type of ['loadcomplete', 'emotionset', 'capturecomplete', 'error']) {
  // In the capture phase, which also sees the events that do not bubble (error).
  document.addEventListener(type, (e) => T.events.push({ type, target: e.target.id || e.target.localName, composed: e.composed, bubbles: e.bubbles, detail: type === 'error' ? String(e.detail && e.detail.message) : null }), true);
}
</script>`;

const FACEDATA = '/facedata/muscles.xml /facedata/features.xml /facedata/emotions.xml /facedata/styles.xml';

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  h.server.file(
    '/__test/broken.xml',
    '<?xml version="1.0"?>\n<facedata version="0.1">\n  <muscles>\n    <musclegroup id="oops"\n</facedata>\n',
  );
  page = await h.open('<grimace-face id="a"></grimace-face>', { head: HELPERS });
  await page.waitForFunction(() => !!(window as any).T);
});

afterAll(async () => {
  await h?.close();
});

/** Clears the event log. */
const resetEvents = () => page.evaluate(() => void ((window as any).T.events.length = 0));
const events = (): Promise<
  { type: string; target: string; composed: boolean; bubbles: boolean; detail: string | null }[]
> => page.evaluate(() => (window as any).T.events);

describe('<grimace-face>', () => {
  it('renders the built-in face, 300 × 360 by default, labelled', async () => {
    const r = await page.evaluate(() => {
      const { T, G } = window as any;
      const el = document.getElementById('a') as any;
      const svg = T.svg(el);
      const box = el.getBoundingClientRect();
      return {
        defined: !!customElements.get('grimace-face'),
        part: svg.getAttribute('part'),
        box: [box.width, box.height],
        svgBox: [svg.getBoundingClientRect().width, svg.getBoundingClientRect().height],
        paths: T.paths(svg),
        expected: T.stringPaths(G.renderSVG(G.getDefaultFace(), {})),
        role: el.getAttribute('role'),
        label: el.getAttribute('aria-label'),
        builtIn: el.face === G.getDefaultFace(),
        labels: el.emotionLabels,
        ready: el.isReady(),
      };
    });
    expect(r.defined).toBe(true);
    expect(r.part).toBe('face');
    expect(r.box).toEqual([300, 360]);
    expect(r.svgBox).toEqual([300, 360]);
    expect(r.paths.length).toBeGreaterThan(10);
    expect(r.paths).toEqual(r.expected);
    expect(r.role).toBe('img');
    expect(r.label).toBe('neutral');
    expect(r.builtIn).toBe(true);
    expect(r.labels).toEqual(expect.arrayContaining(['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust']));
    expect(r.ready).toBe(true);
  });

  it("changing `emotions` changes the paths to the string renderer's, and the label", async () => {
    await resetEvents();
    const r = await page.evaluate(() => {
      const { T, G } = window as any;
      const el = document.getElementById('a') as any;
      const before = T.paths(T.svg(el));
      el.setAttribute('emotions', 'joy:75%, surprise=0.5');
      return {
        before,
        after: T.paths(T.svg(el)),
        expected: T.stringPaths(G.renderSVG(el.face, { joy: 0.75, surprise: 0.5 })),
        emotion: el.getEmotion(),
        label: el.getAttribute('aria-label'),
        exact:
          JSON.stringify(el.grimace.getGeometry()) ===
          JSON.stringify(G.evaluate(el.face, { joy: 0.75, surprise: 0.5 })),
      };
    });
    expect(r.after).not.toEqual(r.before);
    expect(r.after).toEqual(r.expected);
    expect(r.emotion).toEqual({ joy: 0.75, surprise: 0.5 });
    expect(r.label).toBe('joy 75%, surprise 50%');
    expect(r.exact).toBe(true);
    expect(await events()).toEqual([{ type: 'emotionset', target: 'a', composed: true, bubbles: true, detail: null }]);
  });

  it('fades over `fade` seconds, eased, ends exactly at evaluate() and fires emotionset once', async () => {
    await resetEvents();
    const r = await page.evaluate(async () => {
      const { T, G } = window as any;
      const el = document.getElementById('a') as any;
      el.fade = 0.4;
      const geometry = () => JSON.stringify(el.grimace.getGeometry());
      const start = geometry();
      const end = JSON.stringify(G.evaluate(el.face, { anger: 1 }));
      // The clock is held: the fade is looked at 200 ms and 399 ms in, whatever the machine's speed.
      const clock = T.holdClock();
      const t0 = clock.at;
      let took = -1;
      el.addEventListener(
        'emotionset',
        () => {
          took = clock.at - t0;
        },
        { once: true },
      );
      const arrived = T.next(el, 'emotionset');
      el.emotions = 'anger:1';
      const inLoop = el.grimace.animating;
      clock.set(t0 + 200);
      await clock.frame();
      const mid = geometry();
      clock.set(t0 + 399);
      await clock.frame();
      const before = { animating: el.grimace.animating, took, notYet: geometry() !== end };
      clock.set(t0 + 400);
      await arrived;
      clock.release();
      await T.wait(150);
      return {
        inLoop,
        took,
        before,
        midIsNew: mid !== start && mid !== end,
        exact: geometry() === end,
        paths: T.paths(T.svg(el)),
        expected: T.stringPaths(G.renderSVG(el.face, { anger: 1 })),
        animating: el.grimace.animating,
      };
    });
    expect(r.inLoop).toBe(true);
    expect(r.midIsNew).toBe(true);
    expect(r.before).toEqual({ animating: true, took: -1, notYet: true }); // 1 ms before the end: still fading
    expect(r.took).toBe(400); // it arrives when the fade's time is up
    expect(r.exact).toBe(true);
    expect(r.paths).toEqual(r.expected);
    expect(r.animating).toBe(false); // out of the loop once arrived
    expect((await events()).filter((e) => e.type === 'emotionset')).toHaveLength(1);
  });

  it('a new setEmotion during a fade starts where the face is (no jump), one emotionset', async () => {
    await resetEvents();
    const r = await page.evaluate(async () => {
      const { T, G } = window as any;
      const el = document.getElementById('a') as any;
      const tension = () => Object.values(el.grimace.getGeometry().muscles).map((m: any) => m.tension);
      // The clock is held: the new call comes a third into the first fade, at the time of the last drawn frame.
      const clock = T.holdClock();
      const t0 = clock.at;
      el.setEmotion({ sadness: 1 }, 3);
      clock.set(t0 + 1000);
      await clock.frame();
      const before = tension();
      const midway = el.grimace.animating;
      el.setEmotion({ joy: 1 }, 0.3);
      const after = tension();
      const target = Object.values(G.evaluate(el.face, { joy: 1 }).muscles).map((m: any) => m.tension);
      const dist = (a: number[], b: number[]) => Math.max(...a.map((t, i) => Math.abs(t - b[i]!)));
      const jump = dist(before, after),
        way = dist(before, target);
      const arrived = T.next(el, 'emotionset');
      clock.set(t0 + 1300);
      await arrived;
      clock.release();
      await T.wait(100);
      return {
        midway,
        jump,
        way,
        exact: JSON.stringify(el.grimace.getGeometry()) === JSON.stringify(G.evaluate(el.face, { joy: 1 })),
      };
    });
    expect(r.midway).toBe(true);
    expect(r.way).toBeGreaterThan(0.01);
    // The new fade starts where the face was drawn.
    expect(r.jump).toBeLessThan(1e-9);
    expect(r.exact).toBe(true);
    expect((await events()).map((e) => e.type)).toEqual(['emotionset']);
  });

  it('one animation frame loop for many faces; removing a face stops it, re-adding resumes', async () => {
    const r = await page.evaluate(async () => {
      const { T } = window as any;
      const faces = Array.from(
        { length: 5 },
        () => document.body.appendChild(document.createElement('grimace-face')) as any,
      );
      // The clock is held: the face is removed a quarter into the fades, however slow the machine.
      const clock = T.holdClock();
      const t0 = clock.at;
      let requests = 0;
      const raf = window.requestAnimationFrame;
      window.requestAnimationFrame = (cb) => (requests++, raf.call(window, cb));
      let frames = 0;
      const count = () => {
        frames++;
        if (frames < 1000) raf.call(window, count);
      };
      raf.call(window, count);
      // Each of the others says when its fade has arrived: the test waits for that, not for a time.
      const arrivals = faces.slice(1).map((f) => T.next(f, 'emotionset'));
      faces.forEach((f, i) => f.setEmotion({ fear: 0.2 * (i + 1) }, 2));
      clock.set(t0 + 500);
      await clock.frame();
      const untouched = document.getElementById('a') as any;
      const aStill = !untouched.grimace.animating;
      // Removing one mid-fade: it leaves the loop and holds still.
      const gone = faces[0];
      gone.remove();
      const removedAnimating = gone.grimace.animating;
      const held = JSON.stringify(gone.grimace.getGeometry());
      clock.set(t0 + 2000);
      await Promise.all(arrivals);
      const stillHeld = JSON.stringify(gone.grimace.getGeometry()) === held;
      window.requestAnimationFrame = raf;
      const perFrame = requests / frames;
      const others = faces.slice(1).map((f) => f.grimace.animating);
      // Back in the page: the fade (long over) completes on the next frame.
      const arrived = T.next(gone, 'emotionset');
      document.body.appendChild(gone);
      await arrived;
      clock.release();
      const label = gone.getAttribute('aria-label');
      faces.forEach((f) => f.remove());
      return { aStill, removedAnimating, stillHeld, perFrame, others, label };
    });
    expect(r.aStill).toBe(true);
    expect(r.removedAnimating).toBe(false);
    expect(r.stillHeld).toBe(true);
    expect(r.perFrame).toBeLessThanOrEqual(1.5); // not one request per face
    expect(r.others).toEqual([false, false, false, false]);
    expect(r.label).toBe('fear 20%');
  });

  it('removing a hundred fading faces leaves no animation frame running', async () => {
    const requests = await page.evaluate(async () => {
      const { T } = window as any;
      const faces = Array.from({ length: 100 }, (_, i) => {
        const f = document.body.appendChild(document.createElement('grimace-face')) as any;
        f.setEmotion({ joy: (i % 10) / 10 + 0.1 }, 1);
        return f;
      });
      await T.wait(50);
      faces.forEach((f) => f.remove());
      let requests = 0;
      const raf = window.requestAnimationFrame;
      window.requestAnimationFrame = (cb) => (requests++, raf.call(window, cb));
      await T.wait(150);
      window.requestAnimationFrame = raf;
      return requests;
    });
    expect(requests).toBe(0);
  });

  it('loads facedata and fires loadcomplete on the document (composed, bubbling)', async () => {
    await resetEvents();
    const r = await page.evaluate(async (urls) => {
      const { T } = window as any;
      const el = document.getElementById('a') as any;
      el.setEmotion({ joy: 0.5 });
      const before = el.face;
      const loaded = T.next(document, 'loadcomplete');
      el.facedata = urls;
      const readyWhileLoading = el.isReady();
      await loaded;
      return {
        readyWhileLoading,
        ready: el.isReady(),
        newFace: el.face !== before,
        emotion: el.getEmotion(),
        paths: T.paths(T.svg(el)).length,
      };
    }, FACEDATA);
    expect(r.readyWhileLoading).toBe(false);
    expect(r.ready).toBe(true);
    expect(r.newFace).toBe(true);
    // setEmotion came after the `emotions` attribute (anger:1 from the fade test): the latest
    // word stays on the loaded face
    expect(r.emotion).toEqual({ joy: 0.5 });
    expect(r.paths).toBeGreaterThan(10);
    expect((await events()).filter((e) => e.type === 'loadcomplete')).toEqual([
      { type: 'loadcomplete', target: 'a', composed: true, bubbles: true, detail: null },
    ]);
  });

  it('keeps the face and emotions on bad input: 404, broken XML, bad emotions, unknown emotion', async () => {
    await resetEvents();
    h.warnings.length = 0;
    const r = await page.evaluate(async () => {
      const { T } = window as any;
      const el = document.getElementById('a') as any;
      el.removeAttribute('facedata'); // back to the built-in face
      el.fade = 0;
      el.emotions = 'joy:0.5';
      const face = el.face;
      const paths = JSON.stringify(T.paths(T.svg(el)));
      const same = () =>
        el.face === face &&
        JSON.stringify(T.paths(T.svg(el))) === paths &&
        JSON.stringify(el.getEmotion()) === '{"joy":0.5}';
      const out: Record<string, boolean> = {};
      let failed = T.next(el, 'error');
      el.facedata = '/__test/missing.xml';
      await failed;
      await T.wait(50);
      out.after404 = same();
      failed = T.next(el, 'error');
      el.facedata = '/__test/broken.xml';
      await failed;
      await T.wait(50);
      out.afterBrokenXml = same();
      el.emotions = 'joy:lots';
      out.afterMalformed = same();
      el.emotions = 'glee:1';
      out.afterUnknown = same();
      let threw = '';
      try {
        el.setEmotion({ joy: NaN });
      } catch (e: any) {
        threw = e.name;
      }
      out.afterNaN = same() && threw === 'TypeError';
      let rejected = '';
      await el.loadFacedata(['/__test/missing.xml']).catch((e: any) => {
        rejected = e.name;
      });
      out.rejected = rejected === 'FacedataError' && same();
      return out;
    });
    expect(r).toEqual({
      after404: true,
      afterBrokenXml: true,
      afterMalformed: true,
      afterUnknown: true,
      afterNaN: true,
      rejected: true,
    });
    const errors = (await events()).filter((e) => e.type === 'error');
    expect(errors.map((e) => e.detail)).toEqual([
      expect.stringMatching(/missing\.xml.*404/),
      expect.stringMatching(/broken\.xml:\d+/),
      'emotions: "joy:lots" — the value must be a number like 0.75 or a percentage like 75%',
      expect.stringMatching(/Unknown emotion "glee"/),
      expect.stringMatching(/missing\.xml.*404/), // loadFacedata() on the element: event and rejection, once
    ]);
    expect(errors.every((e) => !e.composed && !e.bubbles && e.target === 'a')).toBe(true); // the platform's rule for an element's error
    expect(h.warnings).toEqual([
      expect.stringMatching(/^<grimace-face> facedata="\/__test\/missing\.xml": .*404/),
      expect.stringMatching(/^<grimace-face> facedata="\/__test\/broken\.xml": .*broken\.xml:\d+/),
      '<grimace-face>: emotions: "joy:lots" — the value must be a number like 0.75 or a percentage like 75%',
      expect.stringMatching(/^<grimace-face>: emotions: "glee:1" — Unknown emotion "glee"\. This face knows: /),
    ]);
  });

  it('capture("png") gives a decodable PNG of the element\'s size; capture("svg") resolves theme colours', async () => {
    await resetEvents();
    const r = await page.evaluate(async () => {
      const el = document.getElementById('a') as any;
      el.style.setProperty('--grimace-skin', 'rgb(10, 200, 30)');
      const png = await el.capture('png');
      const svg = await (await el.capture('svg')).text();
      el.style.removeProperty('--grimace-skin');
      const bytes = new Uint8Array(await png.arrayBuffer());
      let bin = '';
      for (const b of bytes) bin += String.fromCharCode(b);
      const box = el.getBoundingClientRect();
      return { type: png.type, b64: btoa(bin), size: { width: box.width, height: box.height }, svg };
    });
    expect(r.type).toBe('image/png');
    const png = PNG.sync.read(Buffer.from(r.b64, 'base64'));
    expect(png.width).toBe(Math.round(r.size.width));
    expect(png.height).toBe(Math.round(r.size.height));
    expect([png.width, png.height]).toEqual([300, 360]); // the element's default size
    let opaque = 0;
    for (let i = 3; i < png.data.length; i += 4) if (png.data[i]! > 200) opaque++;
    expect(opaque / (png.width * png.height)).toBeGreaterThan(0.1); // a face was drawn
    expect(r.svg).toMatch(/^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
    expect(r.svg).not.toContain('var(--');
    expect(r.svg).toContain('#0ac81e');
    expect((await events()).map((e) => e.type)).toEqual(['capturecomplete', 'capturecomplete']);
  });

  it('capture inlines an overlay written without extension from its .png when there is no .svg', async () => {
    const png = new PNG({ width: 2, height: 2 });
    png.data.fill(255);
    h.server.file('/__test/fb/hat.png', PNG.sync.write(png), 'image/png');
    h.server.file(
      '/__test/fb/face.xml',
      `<facedata>
      <feature stroked="true"><segment id="s" color="0x000000" width="2" alpha="1">
        <spline type="line"><point x="0" y="0"/><point x="40" y="40"/></spline>
      </segment></feature>
      <overlay id="hat" url="hat" x="0" y="0" width="10" height="10" scale="1" alpha="1"/>
    </facedata>`,
    );
    const svg = await page.evaluate(async () => {
      const { T } = window as any;
      const box = document.body.appendChild(document.createElement('div'));
      const el = document.createElement('grimace-face') as any;
      const loaded = T.next(el, 'loadcomplete');
      el.setAttribute('facedata', '/__test/fb/face.xml');
      box.appendChild(el);
      await loaded;
      const text = await (await el.capture('svg')).text();
      box.remove();
      return text;
    });
    expect(svg).toMatch(/<image[^>]*href="data:image\/png;base64,/);
    expect(svg).not.toContain('data-fallback');
  });

  it('fills the box CSS gives it, follows resizes, and offers skin tones', async () => {
    const r = await page.evaluate(async () => {
      const { T } = window as any;
      const el = document.getElementById('a') as any;
      const scale0 = el.getScale();
      el.style.width = '600px';
      el.style.height = '300px';
      await T.wait(50);
      const svgBox = T.svg(el).getBoundingClientRect();
      const scale1 = el.getScale();
      el.style.width = el.style.height = '';
      const skin = () => getComputedStyle(T.svg(el)).getPropertyValue('--grimace-skin').trim();
      el.skin = 'deep';
      const deep = skin();
      el.style.setProperty('--grimace-skin', 'red'); // the page's own value wins
      const page = skin();
      el.style.removeProperty('--grimace-skin');
      el.skin = null;
      return { scale0, scale1, svgBox: [svgBox.width, svgBox.height], deep, page, bounds: el.getMaxBounds() };
    });
    expect(r.svgBox).toEqual([600, 300]);
    expect(r.scale1).toBeCloseTo(300 / r.bounds.height, 6);
    expect(r.scale0).toBeCloseTo(Math.min(300 / r.bounds.width, 360 / r.bounds.height), 6);
    expect(r.deep).toBe('#6b4430');
    expect(r.page).toBe('red');
  });

  it('with prefers-reduced-motion: reduce, fades are instant', async () => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await resetEvents();
    const r = await page.evaluate(() => {
      const { G } = window as any;
      const el = document.getElementById('a') as any;
      el.setEmotion({ surprise: 1 }, 2);
      return {
        animating: el.grimace.animating,
        exact: JSON.stringify(el.grimace.getGeometry()) === JSON.stringify(G.evaluate(el.face, { surprise: 1 })),
      };
    });
    await page.emulateMedia({ reducedMotion: 'no-preference' });
    expect(r).toEqual({ animating: false, exact: true });
    expect((await events()).map((e) => e.type)).toEqual(['emotionset']);
  });

  it('keeps the aria-label up to date; removing `emotions` goes back to neutral', async () => {
    const labels = await page.evaluate(() => {
      const el = document.getElementById('a') as any;
      el.fade = 0;
      el.emotions = 'joy:1';
      const a = el.getAttribute('aria-label');
      el.removeAttribute('emotions');
      return [a, el.getAttribute('aria-label'), JSON.stringify(el.getEmotion())];
    });
    expect(labels).toEqual(['joy 100%', 'neutral', '{}']);
  });

  it('applies `emotions` given with `facedata` to the loaded face; debug shows the muscles', async () => {
    const r = await page.evaluate(async (urls) => {
      const { T, G } = window as any;
      const box = document.body.appendChild(document.createElement('div'));
      const loaded = T.next(box, 'loadcomplete');
      box.innerHTML = `<grimace-face facedata="${urls}" emotions="sadness:0.5 disgust:25%"></grimace-face>`;
      const el = box.firstElementChild as any;
      await loaded;
      const out = {
        emotion: el.getEmotion(),
        exact:
          JSON.stringify(el.grimace.getGeometry()) ===
          JSON.stringify(G.evaluate(el.face, { sadness: 0.5, disgust: 0.25 })),
        label: el.getAttribute('aria-label'),
        plain: T.paths(T.svg(el)).length,
        debug: 0,
      };
      el.debug = true;
      out.debug = T.paths(T.svg(el)).length;
      el.debug = false;
      box.remove();
      return out;
    }, FACEDATA);
    expect(r.emotion).toEqual({ sadness: 0.5, disgust: 0.25 });
    expect(r.exact).toBe(true);
    expect(r.label).toBe('sadness 50%, disgust 25%');
    expect(r.debug).toBeGreaterThan(r.plain);
  });

  it('shows a Face the page parsed itself through the `face` property, keeping known emotions', async () => {
    const r = await page.evaluate(async () => {
      const { T, G } = window as any;
      const box = document.body.appendChild(document.createElement('div'));
      box.innerHTML = '<grimace-face emotions="joy:0.5"></grimace-face>';
      const el = box.firstElementChild as any;
      const xml = `<facedata>
        <musclegroup id="g" color="0x000000" width="1" alpha="1" visible="false">
          <muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="-20"/></spline></muscle>
        </musclegroup>
        <feature stroked="true"><segment id="s" color="0x000000" width="2" alpha="1">
          <spline type="line"><point x="-30" y="0"/><point x="30" y="0"/></spline>
          <addmuscle group="g" muscle="m" nodenum="1" weight="1"/>
        </segment></feature>
        <emotion id="e" label="joy"><addinfluence group="g" muscle="m"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence></emotion>
      </facedata>`;
      const face = G.parseFacedata([{ xml, url: 'picked.xml' }]);
      el.face = face;
      const out = {
        same: el.face === face,
        labels: [...el.emotionLabels],
        emotion: el.getEmotion(),
        paths: T.paths(T.svg(el)),
        expected: T.stringPaths(G.renderSVG(face, { joy: 0.5 })),
      };
      box.remove();
      return out;
    });
    expect(r.same).toBe(true);
    expect(r.labels).toEqual(['joy']);
    expect(r.emotion).toEqual({ joy: 0.5 });
    expect(r.paths).toEqual(r.expected);
    expect(r.paths.length).toBeGreaterThan(0);
  });

  it('a new face during a fade still fires emotionset once, at the target', async () => {
    const r = await page.evaluate(async () => {
      const { T, G } = window as any;
      const box = document.body.appendChild(document.createElement('div'));
      box.innerHTML = '<grimace-face></grimace-face>';
      const el = box.firstElementChild as any;
      const arrived: unknown[] = [];
      el.addEventListener('emotionset', (e: CustomEvent) => arrived.push(e.detail.emotions));
      // The clock is held a tenth into the fade while the face changes, then moved past the fade's end.
      const clock = T.holdClock();
      const t0 = clock.at;
      el.setEmotion({ joy: 1 }, 1);
      clock.set(t0 + 100);
      await clock.frame();
      const midway = el.grimace.animating;
      el.face = G.compileFace(G.getDefaultFace().definition); // a new Face, same drawing
      clock.set(t0 + 2000);
      await clock.frame();
      await clock.frame();
      clock.release();
      await T.wait(100);
      const out = {
        midway,
        arrived,
        animating: el.grimace.animating,
        exact: JSON.stringify(el.grimace.getGeometry()) === JSON.stringify(G.evaluate(el.face, { joy: 1 })),
      };
      box.remove();
      return out;
    });
    expect(r.midway).toBe(true);
    expect(r.arrived).toEqual([{ joy: 1 }]);
    expect(r.animating).toBe(false);
    expect(r.exact).toBe(true);
  });

  it('an `emotions` change made while a face loads applies to it, also when removed or when a face is set instead', async () => {
    const r = await page.evaluate(async (urls) => {
      const { T, G } = window as any;
      const box = document.body.appendChild(document.createElement('div'));
      box.innerHTML = '<grimace-face emotions="joy:0.5"></grimace-face>';
      const el = box.firstElementChild as any;
      const loaded = T.next(el, 'loadcomplete');
      el.setAttribute('facedata', urls);
      el.removeAttribute('emotions'); // while loading
      await loaded;
      const removed = el.getEmotion();
      el.setAttribute('emotions', 'fear:0.5');
      el.setAttribute('facedata', urls + ' '); // the same files, loaded again
      el.setAttribute('emotions', 'anger:0.25'); // while loading …
      el.face = G.getDefaultFace(); // … which this cuts short
      const cut = el.getEmotion();
      box.remove();
      return { removed, cut };
    }, FACEDATA);
    expect(r.removed).toEqual({});
    expect(r.cut).toEqual({ anger: 0.25 });
  });

  it('the Grimace class: events on the instance, placement, loading, random emotions, restart, destroy', async () => {
    const r = await page.evaluate(async (urls) => {
      const { G } = window as any;
      const div = document.body.appendChild(document.createElement('div'));
      div.style.cssText = 'width: 400px; height: 200px';
      const g = new G.Grimace(div);
      const seen: string[] = [];
      for (const t of ['loadcomplete', 'emotionset', 'capturecomplete', 'error'])
        g.addEventListener(t, (e: any) => seen.push(t));
      const out: Record<string, unknown> = {};
      out.label = g.svg.getAttribute('aria-label');
      out.showAll = g.getScale() === Math.min(400 / g.getMaxBounds().width, 200 / g.getMaxBounds().height);
      const loading = g.loadFacedata(
        urls.split(' ').map((u: string) => u.replace('/facedata/', '')),
        '/facedata/',
      );
      out.readyWhileLoading = g.isReady();
      g.setEmotion({ fear: 0.5, anger: 2 }); // set during the load, clamped: applies to the loaded face
      await loading;
      out.carried = g.getEmotion();
      g.setScale(2);
      out.noScale = [g.getScaleMode(), g.svg.getBoundingClientRect().width === g.getMaxBounds().width * 2];
      g.setPosition(10, 20);
      out.position = g.getPosition();
      const svgText = await (await g.capture('svg')).text();
      out.inlined = !/<image\b[^>]*href="(?!data:)/.test(svgText) && /<image\b/.test(svgText);
      let bad = '';
      try {
        g.setEmotion(null);
      } catch (e: any) {
        bad = e.name;
      }
      try {
        g.setScaleMode('fit');
      } catch (e: any) {
        bad += ' ' + e.name;
      }
      out.bad = bad;
      const set = g.setRandomEmotion();
      // (getEmotion keeps the set's order, which is the order the names were drawn in: compare sorted.)
      const sorted = (o: Record<string, number>) => JSON.stringify(Object.entries(o).sort());
      out.random =
        Object.keys(set).length >= 1 &&
        Object.keys(set).length <= 2 &&
        sorted(g.getEmotion()) ===
          sorted(Object.fromEntries(g.emotions.filter((n: string) => n in set).map((n: string) => [n, set[n]])));
      g.restart();
      out.restarted = JSON.stringify(g.getEmotion());
      g.destroy();
      out.removed = div.querySelector('svg') === null;
      out.seen = seen;
      div.remove();
      return out;
    }, FACEDATA);
    expect(r).toEqual({
      label: 'neutral',
      showAll: true,
      readyWhileLoading: false,
      carried: { fear: 0.5, anger: 1 },
      noScale: ['noScale', true],
      position: { x: 10, y: 20 },
      inlined: true,
      bad: 'TypeError TypeError',
      random: true,
      restarted: '{}',
      removed: true,
      seen: ['emotionset', 'loadcomplete', 'capturecomplete', 'emotionset'],
    });
  });

  it('screenshots of a few expressions (tests/output/element/)', async () => {
    const dir = join(ROOT, 'tests/output/element');
    mkdirSync(dir, { recursive: true });
    const shots = ['', 'joy:1', 'sadness:1', 'surprise:1', 'fear:1', 'anger:1', 'disgust:1', 'joy:0.75 surprise:0.75'];
    for (const emotions of shots) {
      await page.evaluate((e) => {
        const el = document.getElementById('a') as any;
        el.fade = 0;
        el.emotions = e;
      }, emotions);
      const png = await page.locator('#a').screenshot();
      writeFileSync(join(dir, `${emotions.replace(/[: .]+/g, '-') || 'neutral'}.png`), png);
      expect(PNG.sync.read(png).width).toBe(300);
    }
    // capture('png') with each named skin tone, and the debug view
    const captures: Record<string, string> = await page.evaluate(async () => {
      const el = document.getElementById('a') as any;
      el.emotions = 'joy:0.5';
      const out: Record<string, string> = {};
      for (const skin of Object.keys((window as any).G.SKIN_TONES)) {
        el.skin = skin;
        const bytes = new Uint8Array(await (await el.capture('png')).arrayBuffer());
        let bin = '';
        for (const b of bytes) bin += String.fromCharCode(b);
        out[skin] = btoa(bin);
      }
      el.skin = null;
      el.debug = true;
      return out;
    });
    for (const [skin, b64] of Object.entries(captures))
      writeFileSync(join(dir, `capture-${skin}.png`), Buffer.from(b64, 'base64'));
    writeFileSync(join(dir, 'debug-joy-0-5.png'), await page.locator('#a').screenshot());
    await page.evaluate(() => ((document.getElementById('a') as any).debug = false));
  });

  it('no console errors, page errors or failed requests beyond the provoked ones', () => {
    expect(
      h.unexpected([/__test\/missing\.xml/, /__test\/fb\/hat\.svg/, /the server responded with a status of 404/]),
    ).toEqual([]);
  });
});
