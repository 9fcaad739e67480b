// The hostile-input battery, in Chromium: every asynchronous operation of a face has a
// timeout and is cancelled when its element goes away, fade times have one upper bound shared
// by the attribute and the API, and one bad attribute value is one `error` event.
//
// "A server that never answers" is a real one here: a second HTTP server on 127.0.0.1 that
// accepts requests and holds them (it answers only the paths a test tells it to). It counts
// the requests whose connection the browser closed before an answer: a cancelled fetch. The
// page's fetch is wrapped too, to see each request's signal (as state-safety.test.ts does).
import { createServer, type Server, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from 'playwright-core';
import { afterAll, beforeEach, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, useHarness } from './harness.js';

// Classic script, before the module: what escapes, and fetch's signals.
const INSTRUMENT = `<script>
(() => {
  const escaped = [];
  window.addEventListener('error', (e) => { if (e instanceof ErrorEvent) escaped.push('error: ' + (e.error && e.error.stack || e.message)); });
  window.addEventListener('unhandledrejection', (e) => escaped.push('unhandledrejection: ' + (e.reason && e.reason.stack || e.reason)));
  const fetches = [];
  const realFetch = window.fetch.bind(window);
  window.fetch = (input, init) => {
    fetches.push({ url: String(input), signal: init && init.signal });
    return realFetch(input, init);
  };
  window.H = {
    escaped,
    fetches,
    /** The fetches so far of URLs containing \`part\`. */
    fetchesOf: (part) => fetches.filter((f) => f.url.includes(part)),
    wait: (ms) => new Promise((r) => setTimeout(r, ms)),
    frames: async (n) => { for (let i = 0; i < n; i++) await new Promise((r) => requestAnimationFrame(r)); },
    /** Resolves once test() holds; throws after a generous minute (a busy machine is slow, not wrong). */
    async until(test, ms = 60000) { const end = performance.now() + ms; while (!(await test())) { if (performance.now() > end) throw new Error('H.until: not within ' + ms + ' ms: ' + test); await H.wait(5); } },
    /** The events of the given types on a target, as they come: [type, detail message]. */
    record(target, types = ['error', 'loadcomplete', 'capturecomplete']) {
      const seen = [];
      for (const t of types) target.addEventListener(t, (e) => seen.push([t, e.detail instanceof Error ? e.detail.name + ': ' + e.detail.message : '']));
      return seen;
    },
    outcome: (p) => p.then((v) => 'resolved ' + (v && v.type || ''), (e) => (e && e.name) + ': ' + (e && e.message)),
  };
})();
</script>`;

interface Holding {
  readonly url: string;
  /** Requests that arrived, by path. */
  readonly requests: string[];
  /** Requests the browser gave up on (their connection closed before an answer). */
  cancelled: number;
  /** Paths answered from now on (with CORS), instead of held. */
  readonly answers: Map<string, { body: string | Buffer; type: string }>;
  close(): Promise<void>;
}

function startHoldingServer(): Promise<Holding> {
  const held = new Set<ServerResponse>();
  const state = {
    requests: [] as string[],
    cancelled: 0,
    answers: new Map<string, { body: string | Buffer; type: string }>(),
  };
  const server: Server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    state.requests.push(path);
    const answer = state.answers.get(path);
    if (answer) {
      res
        .writeHead(200, {
          'Content-Type': answer.type,
          'Access-Control-Allow-Origin': '*',
          'Cache-Control': 'no-store',
        })
        .end(answer.body);
      return;
    }
    held.add(res);
    res.on('close', () => {
      held.delete(res);
      if (!res.writableEnded) state.cancelled++;
    });
  });
  return new Promise((resolve) =>
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as AddressInfo;
      resolve(
        Object.assign(state, {
          url: `http://127.0.0.1:${port}`,
          close: () =>
            new Promise<void>((done) => {
              server.closeAllConnections();
              server.close(() => done());
            }),
        }),
      );
    }),
  );
}

let hold: Holding;
let page: Page;

const h = useHarness(async (h) => {
  hold = await startHoldingServer();
  h.server.file('/favicon.ico', Buffer.alloc(0), 'image/x-icon'); // (Chromium asks for it; a 404 would be a console error)
  // A face whose overlay lives on the server that never answers.
  h.server.file(
    '/__h13/hang-overlay.xml',
    `<facedata>
  <feature stroked="true"><segment id="s" color="0x000000" width="2" alpha="1">
    <spline type="line"><point x="0" y="0"/><point x="40" y="40"/></spline>
  </segment></feature>
  <overlay id="hat" url="${hold.url}/hat.png" x="0" y="0" width="10" height="10" scale="1" alpha="1"/>
</facedata>`,
  );
  page = await h.open('<div id="host"></div>', { head: INSTRUMENT });
  await page.waitForFunction(() => !!(window as any).H && !!customElements.get('grimace-face'));
  // How many requests for a path the holding server has received: a fetch the page aborts before
  // its request arrived (a busy machine) is never seen going, so the tests wait for the arrival.
  await page.exposeFunction('arrivedAtHold', (path: string) => hold.requests.filter((p) => p === path).length);
});

afterAll(async () => {
  await hold?.close();
});

beforeEach(async () => {
  await page.evaluate(() => (document.getElementById('host')!.innerHTML = ''));
});

const escaped = (): Promise<string[]> => page.evaluate(() => (window as any).H.escaped.splice(0));
/** console.warn messages from now on. */
const warningsFrom = (): (() => string[]) => {
  const start = h.warnings.length;
  return () => h.warnings.slice(start);
};

describe('capture() with an overlay whose server never answers', () => {
  it('20 captures all reject after 10 s, naming the overlay URL, with one error event each', async () => {
    const r = await page.evaluate(async () => {
      const { H } = window as any;
      const el = document.createElement('grimace-face') as any;
      const loaded = new Promise((res) => el.addEventListener('loadcomplete', res, { once: true }));
      el.setAttribute('facedata', '/__h13/hang-overlay.xml');
      document.getElementById('host')!.append(el);
      await loaded;
      const events = H.record(el);
      const t0 = performance.now();
      const times: number[] = [];
      const results = await Promise.all(
        Array.from({ length: 20 }, (_, i) =>
          H.outcome(el.capture(i % 2 ? 'png' : 'svg')).then((o: string) => {
            times.push(performance.now() - t0);
            return o;
          }),
        ),
      );
      await H.wait(50);
      return { results, events, min: Math.min(...times), max: Math.max(...times), ready: el.isReady() };
    });
    const message = `TimeoutError: capture: not done within 10 s, still waiting for the overlay image ${hold.url}/hat.png`;
    expect(r.results).toEqual(Array(20).fill(message));
    // One error event per capture, carrying the capture's error; no capturecomplete.
    expect(r.events).toEqual(Array(20).fill(['error', message]));
    expect(r.min).toBeGreaterThanOrEqual(9_900);
    // Each at its own timeout, started with it: not one after another (those would be 10 s apart).
    // A gap, not a bound on the time, so that a busy machine's late timers do not count.
    expect(r.max - r.min).toBeLessThan(5_000);
    expect(await escaped()).toEqual([]);
  });

  it('destroy() or removing the element drops a capture in flight: its fetch is aborted, it rejects with an AbortError and fires nothing', async () => {
    const r = await page.evaluate(async (holdUrl) => {
      const { H, G } = window as any;
      const overlay = `${holdUrl}/hat.png`;
      const face = await G.loadFacedata(['/__h13/hang-overlay.xml']);
      const out: Record<string, unknown> = {};

      // The Grimace API: destroy.
      const div = document.getElementById('host')!.appendChild(document.createElement('div'));
      const g = new G.Grimace(div, { face });
      const gEvents = H.record(g, ['error', 'capturecomplete']); // (its first face's loadcomplete is not the capture's)
      const before = H.fetchesOf(overlay).length;
      const gCapture = H.outcome(g.capture('png'));
      await H.until(() => H.fetchesOf(overlay).length > before);
      const gFetch = H.fetchesOf(overlay).at(-1);
      g.destroy();
      out.destroyed = {
        result: await gCapture,
        aborted: gFetch.signal.aborted,
        events: gEvents,
        after: await H.outcome(g.capture('svg')),
      };
      div.remove();

      // The element: removed from the page.
      const el = document.createElement('grimace-face') as any;
      el.face = face;
      document.getElementById('host')!.append(el);
      const events = H.record(el);
      const n = H.fetchesOf(overlay).length;
      const captures = [H.outcome(el.capture('svg')), H.outcome(el.capture('png'))];
      await H.until(() => H.fetchesOf(overlay).length >= n + 2);
      const fetches = H.fetchesOf(overlay).slice(n);
      el.remove();
      const results = await Promise.all(captures);
      await H.wait(50);
      out.removed = { results, aborted: fetches.map((f: any) => f.signal.aborted), events };
      // Put back, it captures again (and the timeout still applies: drop this one too).
      document.getElementById('host')!.append(el);
      const again = H.outcome(el.capture('svg'));
      await H.until(() => H.fetchesOf(overlay).length > n + 2);
      el.remove();
      out.again = await again;
      return out;
    }, hold.url);
    expect(r.destroyed).toEqual({
      result: 'AbortError: capture: the face was destroyed',
      aborted: true,
      events: [],
      after: 'AbortError: capture: the face was destroyed',
    });
    expect(r.removed).toEqual({
      results: Array(2).fill('AbortError: capture: the element was removed from the page'),
      aborted: [true, true],
      events: [],
    });
    expect(r.again).toBe('AbortError: capture: the element was removed from the page');
    expect(await escaped()).toEqual([]);
  });
});

describe('fade times have one upper bound, shared by the attribute and the API', () => {
  // The same numbers to both: the attribute as `el.fade = v` writes it, setEmotion as given.
  const VALUES = [0, 0.25, 3, 59.999, 60, 60.001, 61, 600, 1e9, 1e305, Number.MAX_VALUE, Infinity, -1, NaN];

  it('the `fade` attribute and setEmotion / setMood / setExaggeration accept and refuse exactly the same values', async () => {
    const warnings = warningsFrom();
    const r = await page.evaluate(async (values) => {
      const { H } = window as any;
      const el = document.createElement('grimace-face') as any;
      document.getElementById('host')!.append(el);
      const out: Record<string, Record<string, string>> = {};
      for (const v of values) {
        const row: Record<string, string> = {};
        // The attribute: accepted (it is the fade in use) or one error event, the fade in use kept.
        el.fade = 0.125;
        const events = H.record(el, ['error']);
        el.fade = v;
        row.attribute =
          events.length === 0 && el.fade === v
            ? 'accepted'
            : events.length === 1 && el.fade === 0.125
              ? `refused (${events[0][1].split(':')[0]})`
              : `odd: ${JSON.stringify(events)} fade ${el.fade}`;
        el.removeAttribute('fade');
        // The API: accepted (fading, or at once for 0) or a TypeError with nothing changed.
        for (const [name, call] of [
          ['setEmotion', () => el.setEmotion({ joy: 0.5 }, v)],
          ['setMood', () => el.setMood(0.5, 0.5, v)],
          ['setExaggeration', () => el.setExaggeration(1.5, v)],
          ['grimace.setEmotion', () => el.grimace.setEmotion({ surprise: 0.5 }, v)],
        ] as const) {
          el.setEmotion({}, 0);
          el.setExaggeration(1, 0);
          const before = JSON.stringify([el.getEmotion(), el.getExaggeration()]);
          try {
            (call as () => void)();
            row[name] = 'accepted';
          } catch (e: any) {
            row[name] =
              JSON.stringify([el.getEmotion(), el.getExaggeration()]) === before && !el.grimace.animating
                ? `refused (${e.name})`
                : 'refused, CHANGED';
          }
        }
        out[String(v)] = row;
      }
      el.setEmotion({}, 0);
      el.setExaggeration(1, 0);
      return out;
    }, VALUES);
    for (const v of VALUES) {
      const accepted = v >= 0 && v <= 60;
      const want = accepted ? 'accepted' : 'refused (TypeError)';
      expect(r[String(v)], `fade ${v}`).toEqual({
        attribute: want,
        setEmotion: want,
        setMood: want,
        setExaggeration: want,
        'grimace.setEmotion': want,
      });
    }
    // One warning per refused attribute value, naming the rule.
    const refused = VALUES.filter((v) => !(v >= 0 && v <= 60));
    expect(warnings()).toEqual(
      refused.map(
        (v) =>
          `<grimace-face>: fade: ${JSON.stringify(String(v))} — the fade time must be a number of seconds from 0 to 60, like 0.5 (or a CSS time like 0.5s or 500ms)`,
      ),
    );
    expect(await escaped()).toEqual([]);
  });

  it('with fade="1e305" (refused) a change of `emotions` arrives at once and leaves the animation loop; the longest fade, 60 s, animates', async () => {
    const r = await page.evaluate(async () => {
      const { H } = window as any;
      const el = document.createElement('grimace-face') as any;
      document.getElementById('host')!.append(el);
      el.setAttribute('fade', '1e305');
      el.setAttribute('emotions', 'joy:1');
      await H.frames(1);
      el.setAttribute('emotions', 'sadness:1');
      await H.frames(2);
      const huge = { animating: el.grimace.animating, emotion: el.getEmotion(), fade: el.fade };
      el.setAttribute('fade', '60s');
      el.setAttribute('emotions', 'anger:1');
      await H.frames(3);
      const longest = { animating: el.grimace.animating, fade: el.fade };
      el.setEmotion({}, 0); // a new call ends it
      await H.frames(2);
      return { huge, longest, after: el.grimace.animating };
    });
    expect(r.huge).toEqual({ animating: false, emotion: { sadness: 1 }, fade: 0 });
    expect(r.longest).toEqual({ animating: true, fade: 60 });
    expect(r.after).toBe(false);
    expect(await escaped()).toEqual([]);
  });
});

describe('a removed element drops its Facedata load', () => {
  it('removing it aborts the fetch (the server sees it go); moving it does not', async () => {
    const warnings = warningsFrom();
    const cancelledBefore = hold.cancelled;
    hold.answers.delete('/face3.xml');
    const r = await page.evaluate(
      async ([holdUrl, arrivedBefore]) => {
        const { H } = window as any;
        const url = `${holdUrl}/face3.xml`;
        const host = document.getElementById('host')!;
        const el = document.createElement('grimace-face') as any;
        const events = H.record(el);
        el.setAttribute('facedata', url);
        el.setAttribute('emotions', 'joy:0.5'); // known to the face that loads, not to the built-in one
        host.append(el);
        await H.until(() => H.fetchesOf(url).length === 1);
        await H.until(async () => (await (window as any).arrivedAtHold('/face3.xml')) > arrivedBefore);
        const first = H.fetchesOf(url)[0];
        // Moved (removed and put back in the same task): it keeps loading.
        const other = document.body.appendChild(document.createElement('div'));
        other.append(el);
        await H.wait(20);
        const moved = { aborted: first.signal.aborted, fetches: H.fetchesOf(url).length, ready: el.isReady() };
        el.remove();
        await H.wait(20);
        const removed = { aborted: first.signal.aborted, ready: el.isReady(), events: [...events] };
        other.remove();
        return { moved, removed };
      },
      [hold.url, hold.requests.filter((p) => p === '/face3.xml').length] as const,
    );
    expect(r.moved).toEqual({ aborted: false, fetches: 1, ready: false });
    expect(r.removed).toEqual({ aborted: true, ready: true, events: [] });
    await expect.poll(() => hold.cancelled - cancelledBefore).toBe(1);

    expect(warnings()).toEqual([]);
    expect(await escaped()).toEqual([]);
  });

  it('put back, it loads the face again (and the `emotions` that waited for it); a method load is dropped too, and not repeated', async () => {
    const warnings = warningsFrom();
    hold.answers.delete('/face3b.xml');
    const cancelledBefore = hold.cancelled;
    const first = await page.evaluate(
      async ([holdUrl, arrivedBefore]) => {
        const { H } = window as any;
        const url = `${holdUrl}/face3b.xml`;
        const el = document.createElement('grimace-face') as any;
        (window as any).__el = el;
        (window as any).__events = H.record(el);
        el.setAttribute('facedata', url);
        el.setAttribute('emotions', 'joy:0.5');
        document.getElementById('host')!.append(el);
        await H.until(() => H.fetchesOf(url).length === 1);
        await H.until(async () => (await (window as any).arrivedAtHold('/face3b.xml')) > arrivedBefore);
        el.remove();
        await H.wait(20);
        return { aborted: H.fetchesOf(url)[0].signal.aborted, fetches: H.fetchesOf(url).length };
      },
      [hold.url, hold.requests.filter((p) => p === '/face3b.xml').length] as const,
    );
    expect(first).toEqual({ aborted: true, fetches: 1 });
    await expect.poll(() => hold.cancelled - cancelledBefore).toBe(1);
    hold.answers.set('/face3b.xml', {
      body: readFileSync(join(ROOT, 'tests/fixtures/minimal.xml')),
      type: 'application/xml',
    });
    const r = await page.evaluate(async (holdUrl) => {
      const { H } = window as any;
      const url = `${holdUrl}/face3b.xml`;
      const el = (window as any).__el;
      const events = (window as any).__events;
      const loaded = new Promise((res) => el.addEventListener('loadcomplete', res, { once: true }));
      document.getElementById('host')!.append(el);
      await loaded;
      await H.frames(2);
      const out: Record<string, unknown> = {
        fetches: H.fetchesOf(url).length,
        labels: el.emotionLabels,
        emotion: el.getEmotion(),
        events: [...events],
        ready: el.isReady(),
      };
      // A load through the method, dropped by removal: an AbortError, no event; back in the page nothing reloads.
      const pending = H.outcome(el.loadFacedata([`${holdUrl}/never.xml`]));
      await H.until(() => H.fetchesOf('/never.xml').length === 1);
      el.remove();
      out.method = await pending;
      out.methodAborted = H.fetchesOf('/never.xml')[0].signal.aborted;
      document.getElementById('host')!.append(el);
      await H.wait(50);
      out.afterMethod = {
        fetches: H.fetchesOf('/never.xml').length + H.fetchesOf(url).length,
        labels: el.emotionLabels,
        ready: el.isReady(),
        events: events.length,
      };
      return out;
    }, hold.url);
    expect(r).toEqual({
      fetches: 2,
      labels: ['joy'],
      emotion: { joy: 0.5 },
      events: [['loadcomplete', '']],
      ready: true,
      method: 'AbortError: loadFacedata: the element was removed from the page',
      methodAborted: true,
      afterMethod: { fetches: 3, labels: ['joy'], ready: true, events: 1 },
    });
    expect(warnings()).toEqual([]);
    expect(await escaped()).toEqual([]);
  });

  it('200 elements removed while loading hold no fetch: every signal is aborted, and the server sees them go', async () => {
    hold.answers.delete('/many.xml');
    const cancelledBefore = hold.cancelled;
    const r = await page.evaluate(async (holdUrl) => {
      const { H } = window as any;
      const url = `${holdUrl}/many.xml`;
      const host = document.getElementById('host')!;
      const els = Array.from({ length: 200 }, () => {
        const el = document.createElement('grimace-face') as any;
        el.style.cssText = 'width:30px;height:36px';
        el.setAttribute('facedata', url);
        host.append(el);
        return el;
      });
      await H.until(() => H.fetchesOf(url).length === 200);
      els.forEach((el) => el.remove());
      await H.wait(20);
      const fetches = H.fetchesOf(url);
      return { fetches: fetches.length, aborted: fetches.filter((f: any) => f.signal.aborted).length };
    }, hold.url);
    expect(r).toEqual({ fetches: 200, aborted: 200 });
    // Chromium sends a few at a time to one server (the rest wait in the browser): each one
    // that reached the server is cancelled there, and nothing more arrives.
    // (A request still on its way when the elements went counts once it arrives: both counts are read live.)
    const arrivedHere = () => hold.requests.filter((p) => p === '/many.xml').length;
    await expect.poll(() => arrivedHere() >= 1 && hold.cancelled - cancelledBefore === arrivedHere()).toBe(true);
    const sent = arrivedHere();
    await new Promise((res) => setTimeout(res, 200));
    expect(hold.requests.filter((p) => p === '/many.xml').length).toBe(sent);
    expect(await escaped()).toEqual([]);
  });
});

describe('a detached element given bad attribute values', () => {
  const BAD: [string, string, RegExp][] = [
    ['emotions', 'joy:lots', /^<grimace-face>: emotions: "joy:lots" — /],
    ['fade', 'slow', /^<grimace-face>: fade: "slow" — /],
    ['mood', 'calm', /^<grimace-face>: mood: "calm" — /],
  ];

  it.each([
    ['never connected', 'never'],
    ['removed', 'removed'],
    ['removed, with emotions="" (the mood applies)', 'empty'],
    ['never connected, with a face loading', 'loading'],
  ])('%s: attached, it fires exactly one error event and one console.warn per bad attribute', async (_, mode) => {
    const warnings = warningsFrom();
    const r = await page.evaluate(
      async ({ mode, BAD }) => {
        const { H } = window as any;
        const host = document.getElementById('host')!;
        const el = document.createElement('grimace-face') as any;
        if (mode === 'removed' || mode === 'empty') {
          host.append(el);
          await H.frames(1);
          el.remove();
        }
        const events: [string, string][] = H.record(el, ['error', 'loadcomplete']);
        for (const [name, value] of BAD) el.setAttribute(name, value);
        if (mode === 'empty') el.setAttribute('emotions', '');
        if (mode === 'loading') el.setAttribute('facedata', '/tests/fixtures/minimal.xml');
        // A load is waited for (it may take long on a busy machine); the pauses leave room for anything more to come.
        const loads = (n: number) => H.until(() => events.filter(([t]: string[]) => t === 'loadcomplete').length >= n);
        host.append(el);
        if (mode === 'loading') await loads(1);
        await H.wait(300);
        await H.frames(2);
        // Removed and put back, and the face loaded again: still nothing new to say.
        el.remove();
        await H.wait(20);
        host.append(el);
        if (mode === 'loading') el.setAttribute('facedata', '/tests/fixtures/minimal.xml ');
        if (mode === 'loading') await loads(2);
        await H.wait(300);
        return { events, emotion: el.getEmotion(), fade: el.fade };
      },
      { mode, BAD: BAD.map(([a, v]) => [a, v]) },
    );
    const bad = mode === 'empty' ? BAD.filter(([a]) => a !== 'emotions') : BAD;
    const errors = r.events.filter(([t]) => t === 'error');
    expect(errors.map(([, m]) => m.split(':')[1]!.trim()).sort()).toEqual(bad.map(([a]) => a).sort());
    expect(errors).toHaveLength(bad.length);
    if (mode === 'loading') expect(r.events.filter(([t]) => t === 'loadcomplete')).toHaveLength(2);
    const got = warnings();
    expect(got).toHaveLength(bad.length);
    for (const [, , re] of bad)
      expect(
        got.filter((w) => re.test(w)),
        String(re),
      ).toHaveLength(1);
    expect(r.emotion).toEqual({});
    expect(r.fade).toBe(0);
    expect(await escaped()).toEqual([]);
  });

  it('a connected element: a bad mood is reported once, also when a change of `emotions` applies it again; a new bad value is reported', async () => {
    const warnings = warningsFrom();
    const r = await page.evaluate(async () => {
      const { H } = window as any;
      const el = document.createElement('grimace-face') as any;
      document.getElementById('host')!.append(el);
      const events: [string, string][] = H.record(el, ['error']);
      el.setAttribute('mood', 'calm');
      el.setAttribute('emotions', 'joy:0.5');
      el.setAttribute('emotions', '');
      el.removeAttribute('emotions');
      const once = events.length;
      el.setAttribute('mood', 'very calm'); // a new bad value
      el.setAttribute('emotions', 'joy:lots');
      el.setAttribute('emotions', 'joy:lots '); // a new (bad) value, reported
      el.setAttribute('emotions', 'joy:lots '); // the same again: no change
      return { once, events, emotion: el.getEmotion() };
    });
    // The bad mood never applied: the face stayed at the last good expression.

    expect(r.once).toBe(1);
    expect(r.events.map(([, m]) => m.replace(/ — .*/, ''))).toEqual([
      'TypeError: mood: "calm"',
      'TypeError: mood: "very calm"',
      'EmotionsSyntaxError: emotions: "joy:lots"',
      'EmotionsSyntaxError: emotions: "joy:lots"',
    ]);
    expect(r.emotion).toEqual({ joy: 0.5 });
    expect(warnings()).toHaveLength(4);
    expect(await escaped()).toEqual([]);
  });

  it('no page errors; the only failed requests are the fetches the tests cancelled', () => {
    expect(h.unexpected([new RegExp(`^${hold.url.replace(/[.:/]/g, '\\$&')}/.*: net::ERR_ABORTED$`)])).toEqual([]);
  });
});
