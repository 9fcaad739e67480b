// State safety in Chromium: failed loads and bad input leave the face as it was and
// are reported once; a seeded run of random API calls and attribute changes always ends at
// evaluate(face, getEmotion()) with nothing escaping; a thousand faces leave no animation frames,
// observers, intervals or listeners behind; and text the element writes cannot inject markup.
// One browser, one page; the page is instrumented before the module loads.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

// Classic script, so it runs before the module: counts what is scheduled, observed and listened to.
const INSTRUMENT = `<script>
(() => {
  const frames = new Set();
  const raf = window.requestAnimationFrame.bind(window), caf = window.cancelAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => { const id = raf((t) => { frames.delete(id); cb(t); }); frames.add(id); return id; };
  window.cancelAnimationFrame = (id) => { frames.delete(id); caf(id); };

  const intervals = new Set();
  const si = window.setInterval.bind(window), ci = window.clearInterval.bind(window);
  window.setInterval = (...a) => { const id = si(...a); intervals.add(id); return id; };
  window.clearInterval = (id) => { intervals.delete(id); ci(id); };

  const observing = new Set();
  for (const name of ['ResizeObserver', 'MutationObserver', 'IntersectionObserver']) {
    const Orig = window[name];
    window[name] = class extends Orig {
      constructor(...a) { super(...a); this.__targets = new Set(); this.__kind = name; }
      observe(t, ...a) { this.__targets.add(t); observing.add(this); return super.observe(t, ...a); }
      unobserve(t) { this.__targets.delete(t); if (!this.__targets.size) observing.delete(this); return super.unobserve(t); }
      disconnect() { this.__targets.clear(); observing.delete(this); return super.disconnect(); }
    };
  }

  // Listeners on the page-wide targets: window, document, media queries.
  const listeners = new Map();
  const ids = new WeakMap();
  let nextId = 0;
  const targetName = (t) => t === window ? 'window' : t === document ? 'document' : (typeof MediaQueryList !== 'undefined' && t instanceof MediaQueryList) ? 'matchMedia(' + t.media + ')' : null;
  const key = (t, type, fn, opts) => {
    const name = targetName(t);
    if (!name || !fn) return null;
    if (!ids.has(fn)) ids.set(fn, ++nextId);
    const capture = typeof opts === 'boolean' ? opts : !!(opts && opts.capture);
    return name + ' ' + type + ' #' + ids.get(fn) + (capture ? ' capture' : '');
  };
  const add = EventTarget.prototype.addEventListener, remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (type, fn, opts) {
    const k = key(this, type, fn, opts);
    if (k && !(opts && opts.once)) listeners.set(k, String(fn).slice(0, 80));
    return add.call(this, type, fn, opts);
  };
  EventTarget.prototype.removeEventListener = function (type, fn, opts) {
    const k = key(this, type, fn, opts);
    if (k) listeners.delete(k);
    return remove.call(this, type, fn, opts);
  };
  if (typeof MediaQueryList !== 'undefined') {
    const al = MediaQueryList.prototype.addListener, rl = MediaQueryList.prototype.removeListener;
    MediaQueryList.prototype.addListener = function (fn) { const k = key(this, 'change(addListener)', fn); if (k) listeners.set(k, ''); return al.call(this, fn); };
    MediaQueryList.prototype.removeListener = function (fn) { const k = key(this, 'change(addListener)', fn); if (k) listeners.delete(k); return rl.call(this, fn); };
  }

  // What escapes: uncaught errors and unhandled rejections.
  const escaped = [];
  // (Only ErrorEvents: the element's own 'error' CustomEvents do not bubble, but a page's own may.)
  window.addEventListener('error', (e) => { if (e instanceof ErrorEvent) escaped.push('error: ' + (e.error && e.error.stack || e.message)); });
  window.alert = (m) => { window.__xss = 'alert(' + m + ')'; };
  window.addEventListener('unhandledrejection', (e) => escaped.push('unhandledrejection: ' + (e.reason && e.reason.stack || e.reason)));

  const visible = (el) => { for (let e = el; e && e.nodeType === 1; e = e.parentNode) if (e.getAttribute('display') === 'none') return false; return true; };
  window.S = {
    escaped,
    snapshot: () => ({ frames: frames.size, intervals: intervals.size, observing: [...observing].map((o) => o.__kind), listeners: [...listeners.keys()].sort() }),
    wait: (ms) => new Promise((r) => setTimeout(r, ms)),
    frames: async (n) => { for (let i = 0; i < n; i++) await new Promise((r) => raf(r)); },
    svg: (el) => el.shadowRoot.querySelector('svg'),
    paths: (svg) => [...svg.querySelectorAll('path[d]')].filter(visible).map((p) => p.getAttribute('d')),
    stringPaths: (text) => S.paths(new DOMParser().parseFromString(text, 'image/svg+xml').documentElement),
    /** Everything observable about an element's face, to compare before and after. */
    state: (el) => JSON.stringify({ face: el.face === S.lastFace ? 'same' : 'other', emotion: el.getEmotion(), geometry: el.grimace.getGeometry(), paths: S.paths(S.svg(el)), label: el.getAttribute('aria-label'), svg: S.svg(el) === S.lastSvg }),
    mark: (el) => { S.lastFace = el.face; S.lastSvg = S.svg(el); return S.state(el); },
    /** Waits until the element has no fade and no load in flight (or a generous time, for a busy machine, runs out). */
    settle: async (el, ms = 30000) => {
      const end = performance.now() + ms;
      while (performance.now() < end) {
        await S.frames(1);
        if (el.isConnected && !el.grimace.animating && el.isReady()) { await S.frames(2); if (!el.grimace.animating && el.isReady()) return true; }
      }
      return false;
    },
    /** Where the element is against where it should be: geometry, drawn paths and label. */
    check: (el) => {
      const { G } = window;
      const emotion = el.getEmotion();
      const out = [];
      if (JSON.stringify(el.grimace.getGeometry()) !== JSON.stringify(G.evaluate(el.face, emotion))) out.push('geometry differs from evaluate(face, ' + JSON.stringify(emotion) + ')');
      const drawn = S.paths(S.svg(el)), expected = S.stringPaths(G.renderSVG(el.face, emotion, { debug: el.debug }));
      if (JSON.stringify(drawn) !== JSON.stringify(expected)) out.push('drawn paths differ from renderSVG (' + drawn.length + ' vs ' + expected.length + ')');
      if (el.getAttribute('aria-label') !== G.describeEmotions(emotion)) out.push('aria-label ' + JSON.stringify(el.getAttribute('aria-label')) + ' for ' + JSON.stringify(emotion));
      if (el.shadowRoot.querySelectorAll('svg').length !== 1) out.push(el.shadowRoot.querySelectorAll('svg').length + ' <svg> in the shadow root');
      return out;
    },
  };
})();
</script>`;

const MINIMAL = '/tests/fixtures/minimal.xml';
const BROKEN = '/__ss/broken.xml';
const BAD_MODEL = '/__ss/bad-model.xml';
const MISSING = '/__ss/missing.xml';
const UNREACHABLE = 'http://127.0.0.1:9/unreachable.xml';
const MARKUP = '/__ss/markup.xml';
// Requests the tests provoke on purpose (Chromium logs them as console errors), and Facedata
// fetches cancelled because their load was superseded (the random run does that often).
const PROVOKED = [
  /missing\.xml/,
  /unreachable\.xml/,
  /127\.0\.0\.1:9\b/,
  /ERR_CONNECTION_REFUSED|ERR_UNSAFE_PORT/,
  /status of 404/,
  /\.xml: net::ERR_ABORTED$/,
];

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  h.server.file(BROKEN, '<?xml version="1.0"?>\n<facedata>\n  <feature>\n    <segment id="oops"\n</facedata>\n');
  h.server.file(
    BAD_MODEL,
    '<facedata>\n  <feature><segment id="s" color="0x0" width="1" alpha="1"><spline type="line"><point x="0" y="0"/><point x="1" y="1"/></spline>\n    <addmuscle group="nope" muscle="nope" nodenum="0" weight="1"/></segment></feature>\n</facedata>\n',
  );
  // Emotion labels with markup in them (escaped in the XML, as a real file would have them).
  h.server.file(
    MARKUP,
    `<facedata>
  <musclegroup id="g" color="0x336699" width="1" alpha="1" visible="false">
    <muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="-10"/></spline></muscle>
  </musclegroup>
  <feature><segment id="s" color="0x000000" width="2" alpha="1"><spline type="line"><point x="-20" y="40"/><point x="20" y="40"/></spline>
    <addmuscle group="g" muscle="m" nodenum="1" weight="1"/></segment></feature>
  <emotion id="e1" label="&lt;img src=x onerror=&quot;window.__xss=1&quot;&gt;">
    <addinfluence group="g" muscle="m"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence>
  </emotion>
  <emotion id="e2" label="&lt;script&gt;alert(2)&lt;/script&gt;">
    <addinfluence group="g" muscle="m"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="0.5"/></mapping></addinfluence>
  </emotion>
</facedata>`,
  );
  page = await h.open('<grimace-face id="a"></grimace-face>', { head: INSTRUMENT });
  await page.waitForFunction(() => !!(window as any).S && !!customElements.get('grimace-face'));
});

afterAll(async () => {
  await h?.close();
});

const escaped = (): Promise<string[]> => page.evaluate(() => (window as any).S.escaped.splice(0));

describe('a failed loadFacedata', () => {
  const failures: [string, string, RegExp][] = [
    ['a network error', UNREACHABLE, /unreachable\.xml: could not be fetched: /],
    ['a 404', MISSING, /missing\.xml: could not be fetched: HTTP 404/],
    ['bad XML', BROKEN, /broken\.xml:\d+:\d+: .*not well-formed/],
    ['a bad model', BAD_MODEL, /bad-model\.xml:\d+:\d+: <addmuscle> names/],
  ];

  it.each(failures)(
    '(%s) leaves the face and emotions, and is reported once: one error event, one rejection, with details',
    async (_, url, message) => {
      const r = await page.evaluate(
        async ({ url }) => {
          const { S, G } = window as any;
          const el = document.getElementById('a') as any;
          el.removeAttribute('facedata');
          el.setEmotion({ joy: 0.6, surprise: 0.3 });
          await S.settle(el);
          const out: Record<string, any> = {};
          const errors: any[] = [];
          const onError = (e: any) => errors.push(e.detail);
          el.addEventListener('error', onError);
          // 1. The element's method.
          let before = S.mark(el);
          let rejections = 0,
            rejected: any;
          await el.loadFacedata([url]).then(
            () => {},
            (e: any) => {
              rejections++;
              rejected = e;
            },
          );
          await S.settle(el);
          out.method = {
            same: S.state(el) === before,
            rejections,
            events: errors.length,
            sameError: errors[0] === rejected,
            name: rejected?.name,
            problems: rejected?.errors?.length,
            ready: el.isReady(),
          };
          // 2. The facedata attribute.
          errors.length = 0;
          before = S.mark(el);
          el.setAttribute('facedata', url);
          await S.wait(100);
          await S.settle(el);
          out.attribute = {
            same: S.state(el) === before,
            events: errors.length,
            name: errors[0]?.name,
            attr: el.getAttribute('facedata'),
            ready: el.isReady(),
          };
          el.removeEventListener('error', onError);
          // 3. The Grimace API, with a fade in progress when the load fails.
          const div = document.body.appendChild(document.createElement('div'));
          div.style.cssText = 'width:100px;height:120px';
          const g = new G.Grimace(div);
          const gErrors: any[] = [];
          g.addEventListener('error', (e: any) => gErrors.push(e.detail));
          g.setEmotion({ anger: 1 });
          const gFace = g.face,
            gSvg = g.svg,
            gGeo = JSON.stringify(g.getGeometry()),
            gEmo = JSON.stringify(g.getEmotion());
          let gRejections = 0,
            gRejected: any;
          await g.loadFacedata(url).then(
            () => {},
            (e: any) => {
              gRejections++;
              gRejected = e;
            },
          );
          out.api = {
            same:
              g.face === gFace &&
              g.svg === gSvg &&
              JSON.stringify(g.getGeometry()) === gGeo &&
              JSON.stringify(g.getEmotion()) === gEmo &&
              g.svg.isConnected,
            rejections: gRejections,
            events: gErrors.length,
            sameError: gErrors[0] === gRejected,
            ready: g.isReady(),
            message: String(gRejected?.message),
            problem: gRejected?.errors?.[0],
          };
          g.destroy();
          div.remove();
          out.check = S.check(el);
          return out;
        },
        { url },
      );
      expect(r.method).toEqual({
        same: true,
        rejections: 1,
        events: 1,
        sameError: true,
        name: 'FacedataError',
        problems: 1,
        ready: true,
      });
      expect(r.attribute).toEqual({ same: true, events: 1, name: 'FacedataError', attr: url, ready: true });
      expect(r.api).toMatchObject({
        same: true,
        rejections: 1,
        events: 1,
        sameError: true,
        ready: true,
        message: expect.stringMatching(message),
      });
      expect(r.api.problem).toMatchObject({
        file: expect.stringContaining(url.replace(/^\//, '')),
        line: expect.any(Number),
        message: expect.any(String),
      });
      expect(r.check).toEqual([]);
      expect(await escaped()).toEqual([]);
    },
  );

  it('a load superseded by a later one rejects with AbortError and fires nothing; the later one wins', async () => {
    const r = await page.evaluate(
      async ({ MISSING, MINIMAL }) => {
        const { S } = window as any;
        const el = document.getElementById('a') as any;
        el.removeAttribute('facedata');
        await S.settle(el);
        const events: string[] = [];
        const on = (e: Event) => events.push(e.type);
        el.addEventListener('error', on);
        el.addEventListener('loadcomplete', on);
        const first = el.loadFacedata([MISSING]).then(
          () => 'resolved',
          (e: any) => e.name,
        );
        const second = el.loadFacedata([MINIMAL]).then(
          () => 'resolved',
          (e: any) => e.name,
        );
        const results = [await first, await second];
        await S.settle(el);
        el.removeEventListener('error', on);
        el.removeEventListener('loadcomplete', on);
        const labels = el.emotionLabels;
        el.removeAttribute('facedata');
        el.grimace.setFace((window as any).G.getDefaultFace());
        await S.settle(el);
        return { results, events, labels, check: S.check(el) };
      },
      { MISSING, MINIMAL },
    );
    expect(r).toEqual({ results: ['AbortError', 'resolved'], events: ['loadcomplete'], labels: ['joy'], check: [] });
    expect(await escaped()).toEqual([]);
  });

  it("a load dropped by a later load, setFace or destroy has its fetch aborted, and says nothing (only setFace's own face says loadcomplete)", async () => {
    const r = await page.evaluate(async () => {
      const { G } = window as any;
      // A server that never answers: each fetch waits until its signal aborts.
      const signals: AbortSignal[] = [];
      const fetch = (_url: string, init?: { signal?: AbortSignal }) =>
        new Promise((_, reject) => {
          const signal = init!.signal!;
          signals.push(signal);
          signal.addEventListener('abort', () => reject(signal.reason));
        });
      const div = document.createElement('div');
      document.body.append(div);
      const g = new G.Grimace(div, { fetch });
      const events: string[] = [];
      for (const type of ['error', 'loadcomplete']) g.addEventListener(type, (e: Event) => events.push(e.type));
      const outcome = (p: Promise<unknown>) =>
        p.then(
          () => 'resolved',
          (e: any) => `${e.name}: ${e.message}`,
        );
      const until = async (n: number) => {
        while (signals.length < n) await new Promise((f) => setTimeout(f, 5));
      };
      const first = outcome(g.loadFacedata('a.xml'));
      await until(1);
      const second = outcome(g.loadFacedata('b.xml')); // supersedes the first
      await until(2);
      const afterLoad = [signals[0]!.aborted, signals[1]!.aborted];
      g.setFace(G.getDefaultFace()); // drops the second
      const afterSetFace = signals[1]!.aborted;
      const third = outcome(g.loadFacedata('c.xml'));
      await until(3);
      g.destroy(); // drops the third
      const fourth = outcome(g.loadFacedata('d.xml')); // after destroy: nothing to load into
      const results = [await first, await second, await third, await fourth];
      div.remove();
      return {
        afterLoad,
        afterSetFace,
        afterDestroy: signals[2]!.aborted,
        fetches: signals.length,
        results,
        events,
        ready: g.isReady(),
      };
    });
    expect(r.afterLoad).toEqual([true, false]);
    expect(r.afterSetFace).toBe(true);
    expect(r.afterDestroy).toBe(true);
    expect(r.results).toEqual([
      'AbortError: loadFacedata: superseded by a later call',
      'AbortError: loadFacedata: superseded by a later call',
      'AbortError: loadFacedata: the face was destroyed',
      'AbortError: loadFacedata: the face was destroyed',
    ]);
    expect(r.fetches).toBe(3);
    expect(r.events).toEqual(['loadcomplete']); // setFace's face, shown
    expect(r.ready).toBe(false);
    expect(await escaped()).toEqual([]);
  });
});

describe('invalid setEmotion input', () => {
  it('throws (or reports) and changes nothing: unknown names, NaN, strings, null, arrays, throwing getters', async () => {
    const r = await page.evaluate(async () => {
      const { S } = window as any;
      const el = document.getElementById('a') as any;
      el.removeAttribute('facedata');
      el.setEmotion({ sadness: 0.4 });
      await S.settle(el);
      const getter = {
        get joy() {
          throw new Error('getter');
        },
      };
      const keysThrow = new Proxy(
        {},
        {
          ownKeys() {
            throw new Error('ownKeys');
          },
        },
      );
      const inherited = Object.create({ joy: 1 });
      const inputs: [string, unknown, unknown?][] = [
        ['unknown name', { glee: 1 }],
        ['unknown with known', { joy: 1, glee: 1 }],
        ['NaN', { joy: NaN }],
        ['Infinity', { joy: Infinity }],
        ['string value', { joy: '0.5' }],
        ['null value', { joy: null }],
        ['undefined value', { joy: undefined }],
        ['bigint', { joy: 1n }],
        ['object value', { joy: { valueOf: () => 1 } }],
        ['null', null],
        ['undefined', undefined],
        ['string', 'joy'],
        ['number', 1],
        ['array', [0.5]],
        ['array of pairs', [['joy', 1]]],
        ['function', () => 1],
        ['throwing getter', getter],
        ['throwing ownKeys', keysThrow],
        ['__proto__ key', JSON.parse('{"__proto__": 1}')],
        ['constructor', { constructor: 1 }],
        ['toString', { toString: 1 }],
        ['fade NaN', { joy: 1 }, NaN],
        ['fade negative', { joy: 1 }, -1],
        ['fade string', { joy: 1 }, '1'],
        ['fade Infinity', { joy: 1 }, Infinity],
        ['fade null', { joy: 1 }, null],
      ];
      const out: Record<string, string> = {};
      const events: string[] = [];
      const on = (e: Event) => events.push(e.type);
      el.addEventListener('emotionset', on);
      for (const [name, set, fade] of inputs) {
        const before = S.mark(el);
        let thrown = 'nothing';
        try {
          if (fade === undefined) el.setEmotion(set);
          else el.setEmotion(set, fade);
        } catch (e: any) {
          thrown = e instanceof TypeError ? 'TypeError' : `${e?.name}: ${e?.message}`;
        }
        await S.frames(2);
        const same = S.state(el) === before && !el.grimace.animating;
        out[name] = `${thrown}${same ? '' : ', CHANGED'}`;
      }
      // The same through the Grimace API, and through resetEmotion / setRandomEmotion fade times.
      for (const [name, f] of [
        ['reset NaN', () => el.resetEmotion(NaN)],
        ['random -1', () => el.setRandomEmotion(-1)],
        ['grimace null', () => el.grimace.setEmotion(null)],
      ] as const) {
        const before = S.mark(el);
        let thrown = 'nothing';
        try {
          (f as () => void)();
        } catch (e: any) {
          thrown = e.name;
        }
        out[name] = `${thrown}${S.state(el) === before ? '' : ', CHANGED'}`;
      }
      el.removeEventListener('emotionset', on);
      return { out, events, emotion: el.getEmotion(), check: S.check(el) };
    });
    const expected: Record<string, string> = Object.fromEntries(Object.keys(r.out).map((k) => [k, 'TypeError']));
    // A getter that throws throws its own error; either way nothing changes.
    expected['throwing getter'] = 'Error: getter';
    expected['throwing ownKeys'] = 'Error: ownKeys';
    expect(r.out).toEqual(expected);
    expect(r.events).toEqual([]);
    expect(r.emotion).toEqual({ sadness: 0.4 });
    expect(r.check).toEqual([]);
    expect(await escaped()).toEqual([]);
  });

  it('a malformed or unknown `emotions` attribute is reported once and changes nothing', async () => {
    const r = await page.evaluate(async () => {
      const { S } = window as any;
      const el = document.getElementById('a') as any;
      el.emotions = 'fear:0.5';
      await S.settle(el);
      const values = [
        'joy',
        'joy:',
        ':1',
        'joy:2',
        'joy:-1',
        'joy:NaN',
        'joy:1e999',
        'joy:50%%',
        'joy:1 joy:1',
        'glee:1',
        '__proto__:1',
        'constructor:1',
        'joy:0x1',
        'joy:1,,fear',
        '<b>:1',
      ];
      const out: Record<string, string> = {};
      for (const v of values) {
        const errors: string[] = [];
        const on = (e: any) => errors.push(e.detail?.name ?? 'no detail');
        el.addEventListener('error', on);
        const before = S.mark(el);
        el.setAttribute('emotions', v);
        await S.frames(2);
        el.removeEventListener('error', on);
        out[v] = `${errors.join(',')}${S.state(el) === before ? '' : ', CHANGED'}`;
      }
      return { out, check: S.check(el) };
    });
    for (const [v, result] of Object.entries(r.out)) expect(result, v).toMatch(/^(?:EmotionsSyntaxError|TypeError)$/);
    expect(r.check).toEqual([]);
    expect(await escaped()).toEqual([]);
  });
});

describe('properties set before the element is defined', () => {
  it("are not lost: on upgrade they go through the element's setters", async () => {
    h.server.file(
      '/__ss/early.html',
      `<!doctype html><html><head><meta charset="utf-8"></head><body>
<grimace-face id="early" style="width:100px;height:120px"></grimace-face>
<script>
  // A page script that runs before the (deferred) module defines <grimace-face>.
  const el = document.getElementById('early');
  el.emotions = 'joy:0.5';
  el.debug = true;
  el.skin = 'tan';
  el.fade = 0.25;
</script>
<script type="module">import * as G from '/dist/grimace-face.js'; window.G = G; window.__ready = true;</script>
</body></html>`,
    );
    const early = await h.newPage();
    await early.goto(h.server.url + '/__ss/early.html');
    await early.waitForFunction(() => (window as any).__ready === true);
    const r = await early.evaluate(async () => {
      const el = document.getElementById('early') as any;
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      const own = ['emotions', 'debug', 'skin', 'fade'].filter((p) => Object.prototype.hasOwnProperty.call(el, p));
      const before = {
        emotion: el.getEmotion(),
        attrs: ['emotions', 'debug', 'skin', 'fade'].map((a) => el.getAttribute(a)),
        own,
      };
      el.emotions = 'surprise:1'; // and later sets still reach the element
      await new Promise((res) => setTimeout(res, 400));
      return { ...before, later: el.getEmotion(), label: el.getAttribute('aria-label') };
    });
    await early.close();
    expect(r).toEqual({
      emotion: { joy: 0.5 },
      attrs: ['joy:0.5', '', 'tan', '0.25'],
      own: [],
      later: { surprise: 1 },
      label: 'surprise 100%',
    });
  });
});

describe('calls from inside event listeners', () => {
  it('an emotionset listener may start the next fade (chained expressions), also from the emotions attribute', async () => {
    const r = await page.evaluate(async () => {
      const { S, G } = window as any;
      const el = document.getElementById('a') as any;
      el.removeAttribute('facedata');
      el.removeAttribute('emotions');
      el.setEmotion({});
      await S.settle(el);
      const chain: Record<string, number>[] = [{ joy: 1 }, { surprise: 0.8 }, { anger: 0.6 }];
      const seen: string[] = [];
      const next = (e: any) => {
        seen.push(JSON.stringify(e.detail.emotions));
        const set = chain.shift();
        if (set) el.setEmotion(set, 0.05);
      };
      el.addEventListener('emotionset', next);
      el.setEmotion({ sadness: 1 }, 0.05);
      const end = performance.now() + 30000;
      while (seen.length < 4 && performance.now() < end) await S.frames(1);
      await S.settle(el);
      el.removeEventListener('emotionset', next);
      const viaMethod = { seen, emotion: el.getEmotion(), check: S.check(el), fading: el.grimace.animating };
      // The same through the attribute, with a fade attribute.
      el.setAttribute('fade', '0.05');
      const steps = ['fear:0.5', 'disgust:0.7'];
      const seen2: string[] = [];
      const next2 = (e: any) => {
        seen2.push(JSON.stringify(e.detail.emotions));
        const v = steps.shift();
        if (v) el.setAttribute('emotions', v);
      };
      el.addEventListener('emotionset', next2);
      el.setAttribute('emotions', 'joy:0.3');
      const end2 = performance.now() + 30000;
      while (seen2.length < 3 && performance.now() < end2) await S.frames(1);
      await S.settle(el);
      el.removeEventListener('emotionset', next2);
      el.removeAttribute('fade');
      return {
        viaMethod,
        viaAttribute: { seen: seen2, emotion: el.getEmotion(), check: S.check(el) },
        exact: JSON.stringify(el.grimace.getGeometry()) === JSON.stringify(G.evaluate(el.face, { disgust: 0.7 })),
      };
    });
    expect(r.viaMethod).toEqual({
      seen: ['{"sadness":1}', '{"joy":1}', '{"surprise":0.8}', '{"anger":0.6}'],
      emotion: { anger: 0.6 },
      check: [],
      fading: false,
    });
    expect(r.viaAttribute).toEqual({
      seen: ['{"joy":0.3}', '{"fear":0.5}', '{"disgust":0.7}'],
      emotion: { disgust: 0.7 },
      check: [],
    });
    expect(r.exact).toBe(true);
    expect(await escaped()).toEqual([]);
  });
});

describe('a seeded run of random calls', () => {
  const SEED = Number(process.env.STATE_SEED ?? 20261212);
  const STEPS = Number(process.env.STATE_STEPS ?? 2500);

  it(`${STEPS} random API calls and attribute changes end at evaluate(face, getEmotion()), nothing escaping (seed ${SEED})`, async () => {
    const r = await page.evaluate(
      async ({ SEED, STEPS, MINIMAL, MISSING, BROKEN, BAD_MODEL }) => {
        const { S, G } = window as any;
        // mulberry32
        let a = SEED >>> 0;
        const rnd = () => {
          a = (a + 0x6d2b79f5) >>> 0;
          let t = a;
          t = Math.imul(t ^ (t >>> 15), t | 1);
          t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
          return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
        };
        const int = (n: number) => Math.floor(rnd() * n);
        const pick = <T>(list: readonly T[]): T => list[int(list.length)]!;
        const fade = () => (rnd() < 0.4 ? 0 : pick([0.01, 0.03, 0.08, 0.15]));
        const el = document.getElementById('a') as any;
        el.removeAttribute('facedata');
        el.removeAttribute('emotions');
        el.removeAttribute('fade');
        el.debug = false;
        el.grimace.setFace(G.getDefaultFace());
        const host = el.parentNode;
        const problems: string[] = [];
        const log: string[] = [];
        const names = () => el.emotionLabels as string[];
        const randomSet = (valid: boolean) => {
          const set: Record<string, unknown> = {};
          for (let k = int(3); k >= 0; k--) set[pick(names())] = pick([0, 0.25, 0.5, 1, rnd(), 1.5, -0.5]);
          if (!valid) set[pick(['glee', 'joy'])] = pick([NaN, '0.5', null, Infinity, undefined, {}]);
          return set;
        };
        const attrText = () => {
          if (rnd() < 0.25)
            return pick(['joy', 'joy:', 'glee:1', 'joy:2', 'joy:lots', ';;', '', 'joy:1 joy:0.5', 'surprise=150%']);
          return Object.entries(randomSet(true))
            .map(([k, v]) =>
              rnd() < 0.5
                ? `${k}:${Math.min(1, Math.max(0, v as number))}`
                : `${k}=${Math.round(Math.min(1, Math.max(0, v as number)) * 100)}%`,
            )
            .join(pick([' ', ', ', ';']));
        };
        const ops: [number, string, () => unknown][] = [
          [20, 'setEmotion', () => el.setEmotion(randomSet(true), fade())],
          [
            4,
            'setEmotion (invalid)',
            () => {
              try {
                el.setEmotion(randomSet(false), fade());
                return 'no throw';
              } catch (e: any) {
                if (!(e instanceof TypeError)) throw e;
              }
            },
          ],
          [4, 'resetEmotion', () => el.resetEmotion(fade())],
          [5, 'setRandomEmotion', () => el.setRandomEmotion(fade())],
          [10, 'emotions attribute', () => el.setAttribute('emotions', attrText())],
          [2, 'remove emotions', () => el.removeAttribute('emotions')],
          [3, 'fade attribute', () => el.setAttribute('fade', pick(['0', '0.02', '50ms', '0.1s', 'slow', '-1']))],
          [
            2,
            'load good (attribute)',
            () =>
              el.setAttribute(
                'facedata',
                pick([MINIMAL, `/facedata/muscles.xml /facedata/features.xml /facedata/emotions.xml`]),
              ),
          ],
          [2, 'load bad (attribute)', () => el.setAttribute('facedata', pick([MISSING, BROKEN, BAD_MODEL]))],
          [2, 'built-in face', () => el.removeAttribute('facedata')],
          [
            2,
            'loadFacedata',
            () =>
              el.loadFacedata([pick([MINIMAL, BROKEN, MISSING])]).catch((e: any) => {
                if (!['FacedataError', 'AbortError'].includes(e.name))
                  problems.push(`loadFacedata rejected with ${e.name}: ${e.message}`);
              }),
          ],
          [
            3,
            'remove and re-add',
            async () => {
              el.remove();
              if (rnd() < 0.5) await S.frames(1 + int(2));
              host.appendChild(el);
            },
          ],
          [2, 'remove (for a while)', () => el.remove()],
          [
            3,
            'resize',
            () => {
              el.style.width = `${50 + int(400)}px`;
              el.style.height = `${50 + int(400)}px`;
            },
          ],
          [
            2,
            'debug toggle',
            () => {
              el.debug = !el.debug;
            },
          ],
          [
            1,
            'scale mode',
            () =>
              rnd() < 0.5
                ? el.setScaleMode(pick(['showAll', 'noScale']))
                : el.setAttribute('scale-mode', pick(['showAll', 'no-scale', 'bogus'])),
          ],
          [1, 'position', () => el.setPosition(int(20) - 10, int(20) - 10)],
          [1, 'restart', () => el.restart()],
          [1, 'draw', () => el.draw()],
          [1, 'skin', () => el.setAttribute('skin', pick(['tan', 'deep', 'nope']))],
          [1, 'setFace', () => el.grimace.setFace(rnd() < 0.5 ? G.getDefaultFace() : el.face)],
          [
            1,
            'suspend, resume',
            async () => {
              el.grimace.suspend();
              await S.frames(int(3));
              el.grimace.resume();
            },
          ],
          [
            1,
            'emotions property',
            () => {
              el.emotions = randomSet(true);
            },
          ],
          // A capture still in flight when the element leaves the page is dropped (an AbortError).
          [
            1,
            'capture',
            () =>
              el.capture(pick(['svg', 'png'])).then(
                () => {},
                (e: any) => {
                  if (e?.name !== 'AbortError' || el.isConnected)
                    problems.push(`capture rejected: ${e?.name}: ${e?.message}`);
                },
              ),
          ],
          [
            1,
            'bounds',
            () =>
              rnd() < 0.5
                ? el.setMaxBounds(50 + int(300), rnd() < 0.5 ? Infinity : 50 + int(300))
                : el.setScale(0.2 + rnd()),
          ],
          [
            2,
            'chain from emotionset',
            () =>
              el.addEventListener(
                'emotionset',
                () => {
                  try {
                    el.setEmotion(randomSet(true), fade());
                  } catch (e: any) {
                    problems.push(`setEmotion in a listener threw ${e?.name}: ${e?.message}`);
                  }
                },
                { once: true },
              ),
          ],
          [6, 'wait frames', () => S.frames(1 + int(3))],
          [1, 'wait loads', () => S.wait(20)],
        ];
        const total = ops.reduce((s, o) => s + o[0], 0);
        for (let step = 0; step < STEPS && problems.length === 0; step++) {
          let roll = rnd() * total;
          const op = ops.find((o) => (roll -= o[0]) < 0) ?? ops[0]!;
          log.push(op[1]);
          if (log.length > 12) log.shift();
          try {
            await op[2]();
          } catch (e: any) {
            problems.push(`step ${step} (${op[1]}) threw ${e?.name}: ${e?.message}`);
          }
          if (!el.isConnected && rnd() < 0.3) host.appendChild(el);
          if (S.escaped.length) problems.push(`step ${step} (${op[1]}): ${S.escaped.splice(0).join('; ')}`);
          // Checkpoints: settle and compare, now and then and at the end.
          if (step % 250 === 249 || step === STEPS - 1) {
            if (!el.isConnected) host.appendChild(el);
            if (!(await S.settle(el)))
              problems.push(`step ${step}: did not settle (animating ${el.grimace.animating}, ready ${el.isReady()})`);
            await S.wait(30);
            await S.settle(el);
            for (const p of S.check(el)) problems.push(`step ${step}: ${p} (last calls: ${log.join(', ')})`);
          }
        }
        // The oracle notices a face that is off: tamper with a drawn path.
        const path = S.svg(el).querySelector('path[d]');
        const d = path.getAttribute('d');
        path.setAttribute('d', 'M0 0L1 1');
        const noticed = S.check(el).length > 0;
        path.setAttribute('d', d);
        await S.frames(1);
        return { problems, noticed, escaped: S.escaped.splice(0) };
      },
      { SEED, STEPS, MINIMAL, MISSING, BROKEN, BAD_MODEL },
    );
    expect(r.problems, `seed ${SEED} (rerun with STATE_SEED=${SEED})`).toEqual([]);
    expect(r.noticed).toBe(true);
    expect(r.escaped, `seed ${SEED}`).toEqual([]);
    expect(h.unexpected(PROVOKED), `seed ${SEED}`).toEqual([]);
  }, 180_000);
});

describe('no leaks', () => {
  it('a thousand faces created, animated and removed leave no frames, observers, intervals or listeners', async () => {
    const r = await page.evaluate(async () => {
      const { S, G } = window as any;
      const round = async (n: number) => {
        for (let batch = 0; batch < n; batch += 100) {
          const els = Array.from({ length: Math.min(100, n - batch) }, (_, i) => {
            const el = document.createElement('grimace-face') as any;
            el.style.cssText = 'width:60px;height:72px';
            if (i % 3 === 0) el.setAttribute('emotions', 'joy:0.5');
            if (i % 5 === 0) el.setAttribute('fade', '0.5');
            if (i % 7 === 0) el.debug = true;
            document.body.appendChild(el);
            el.setEmotion({ surprise: (i % 10) / 10 + 0.1 }, 0.5);
            return el;
          });
          // A few through the Grimace API too, destroyed mid-fade.
          const divs = Array.from({ length: 5 }, () => document.body.appendChild(document.createElement('div')));
          const gs = divs.map((d) => new G.Grimace(d, { emotions: { fear: 0.5 } }));
          gs.forEach((g: any) => g.setEmotion({ anger: 1 }, 1));
          await S.frames(2);
          els.forEach((el, i) => {
            if (i % 4 === 0) {
              el.remove();
              document.body.appendChild(el);
            }
          });
          await S.frames(1);
          els.forEach((el) => el.remove());
          gs.forEach((g: any) => g.destroy());
          divs.forEach((d) => d.remove());
        }
        await S.frames(3);
      };
      await round(10); // warm-up: anything created once per page (shared loop, media query) exists now
      const before = S.snapshot();
      await round(1000);
      await S.wait(50);
      const after = S.snapshot();
      // The counters notice a leak of each kind.
      const leak = () => {};
      window.addEventListener('resize', leak);
      const mq = matchMedia('(min-width: 1px)');
      mq.addEventListener('change', leak);
      const ro = new ResizeObserver(leak);
      ro.observe(document.body);
      const frame = requestAnimationFrame(leak);
      const interval = setInterval(leak, 1000);
      const leaking = S.snapshot();
      window.removeEventListener('resize', leak);
      mq.removeEventListener('change', leak);
      ro.disconnect();
      cancelAnimationFrame(frame);
      clearInterval(interval);
      const noticed = {
        frames: leaking.frames - after.frames,
        intervals: leaking.intervals - after.intervals,
        observing: leaking.observing.length - after.observing.length,
        listeners: leaking.listeners.length - after.listeners.length,
        clean: JSON.stringify(S.snapshot()) === JSON.stringify(after),
      };
      return { before, after, noticed, inPage: document.querySelectorAll('grimace-face').length };
    });
    expect(r.after.frames).toBe(0);
    expect(r.after.intervals).toBe(r.before.intervals);
    expect(r.after.observing).toEqual(r.before.observing);
    expect(r.after.listeners).toEqual(r.before.listeners);
    expect(r.inPage).toBe(1);
    expect(r.noticed).toEqual({ frames: 1, intervals: 1, observing: 1, listeners: 2, clean: true });
    expect(await escaped()).toEqual([]);
  }, 120_000);
});

describe('text the element writes', () => {
  it('emotion labels with markup go into aria-label as text, and nothing is injected', async () => {
    const r = await page.evaluate(async (MARKUP) => {
      const { S } = window as any;
      const el = document.getElementById('a') as any;
      el.removeAttribute('emotions');
      await el.loadFacedata([MARKUP]);
      const [img, script] = el.emotionLabels;
      el.setEmotion({ [img]: 1 });
      const label1 = el.getAttribute('aria-label');
      el.setAttribute('emotions', `${script}:0.5`); // the attribute grammar allows this one
      await S.frames(2);
      const label2 = el.getAttribute('aria-label');
      el.setEmotion({ [img]: 0.25, [script]: 1 }, 0.05);
      await S.settle(el);
      const label3 = el.getAttribute('aria-label');
      // Hostile theme values in the page's CSS do not reach the captured file either.
      el.style.setProperty('--grimace-skin', 'url(javascript:alert(3))');
      el.style.setProperty('--grimace-line', 'red;background:url(https://evil.test/x)');
      el.style.setProperty('--grimace-hair', '"/><script>alert(4)</script>');
      const svgText = await (await el.capture('svg')).text();
      for (const p of ['--grimace-skin', '--grimace-line', '--grimace-hair']) el.style.removeProperty(p);
      const doc = new DOMParser().parseFromString(svgText, 'image/svg+xml');
      await S.wait(50);
      const out = {
        labels: el.emotionLabels,
        label1,
        label2,
        label3,
        injected:
          document.querySelectorAll('img, [onerror]').length +
          [...document.scripts].filter((x) => x.text.includes('alert(2)')).length +
          el.shadowRoot.querySelectorAll('img, script, foreignObject, [onerror], [onload]').length,
        xss: (window as any).__xss ?? null,
        shadowHtml: el.shadowRoot.innerHTML.includes('<img') || el.shadowRoot.innerHTML.includes('<script'),
        capture:
          doc.querySelectorAll('parsererror, script, foreignObject, [onerror], [onload]').length +
          (/javascript|evil\.test|alert\(/.test(svgText) ? 100 : 0),
        check: S.check(el),
      };
      el.removeAttribute('emotions');
      el.grimace.setFace((window as any).G.getDefaultFace());
      return out;
    }, MARKUP);
    expect(r.labels).toEqual(['<img src=x onerror="window.__xss=1">', '<script>alert(2)</script>']);
    expect(r.label1).toBe('<img src=x onerror="window.__xss=1"> 100%');
    expect(r.label2).toBe('<script>alert(2)</script> 50%');
    expect(r.label3).toBe('<img src=x onerror="window.__xss=1"> 25%, <script>alert(2)</script> 100%');
    expect(r).toMatchObject({ injected: 0, xss: null, shadowHtml: false, capture: 0, check: [] });
    expect(await escaped()).toEqual([]);
  });

  it('no console errors or page errors beyond the provoked requests', () => {
    expect(h.unexpected(PROVOKED)).toEqual([]);
  });
});
