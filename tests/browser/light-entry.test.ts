// The light entry, dist/grimace-face.element.js: the element with the built-in face, whose
// Facedata reader, capture and debug drawing load only when first used.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

let h: Harness;
let page: Page;
const requested: string[] = [];

beforeAll(async () => {
  h = await startHarness();
  h.server.file('/favicon.ico', '', 'image/x-icon'); // Chromium asks for it; a 404 would be noise
  h.server.file(
    '/__light/index.html',
    `<!doctype html><html><head><meta charset="utf-8">
<script type="module">import * as L from '/dist/grimace-face.element.js'; window.L = L; window.__ready = true;</script>
</head><body><grimace-face id="f" emotions="joy:0.75"></grimace-face></body></html>`,
  );
  page = await h.newPage();
  page.on('request', (r) => requested.push(new URL(r.url()).pathname));
  await page.goto(h.server.url + '/__light/index.html');
  await page.waitForFunction(() => (window as any).__ready === true);
});

afterAll(async () => {
  await h?.close();
});

const scripts = () => requested.filter((p) => p.startsWith('/dist/'));

describe('the light entry', () => {
  it('shows the built-in face with nothing but its own file loaded', async () => {
    const r = await page.evaluate(() => {
      const el = document.getElementById('f') as any;
      return {
        paths: el.shadowRoot.querySelectorAll('path[d]').length,
        label: el.getAttribute('aria-label'),
        emotion: el.getEmotion(),
      };
    });
    expect(r.paths).toBeGreaterThan(20);
    expect(r.label).toBe('joy 75%');
    expect(r.emotion).toEqual({ joy: 0.75 });
    expect(scripts()).toEqual(['/dist/grimace-face.element.js']);
    expect(await page.evaluate(() => typeof (window as any).L.parseFacedata)).toBe('undefined');
  });

  it('loads the reader on the first loadFacedata, the capture code on the first capture, the debug drawing with debug', async () => {
    const r = await page.evaluate(async () => {
      const el = document.getElementById('f') as any;
      const face = await el.loadFacedata(
        ['muscles.xml', 'features.xml', 'emotions.xml', 'actions.xml', 'expressions.xml'],
        '/facedata/',
      );
      const png = await el.capture('png');
      const before = el.shadowRoot.querySelectorAll('path[d]').length;
      el.debug = true;
      // The debug drawing loads on first use: wait for it (a generous bound for a busy machine).
      for (let i = 0; i < 3000 && el.shadowRoot.querySelectorAll('path[d]').length === before; i++)
        await new Promise((res) => setTimeout(res, 20));
      return {
        emotions: face.emotions.length,
        actions: face.actions.length,
        expressions: face.expressions.length,
        shown: el.face === face,
        emotion: el.getEmotion(),
        png: [png.type, png.size > 1000],
        debugAdded: el.shadowRoot.querySelectorAll('path[d]').length - before,
      };
    });
    expect([r.emotions, r.actions, r.expressions]).toEqual([7, 25, 6]);
    expect(r.shown).toBe(true);
    expect(r.emotion).toEqual({ joy: 0.75 });
    expect(r.png).toEqual(['image/png', true]);
    expect(r.debugAdded).toBeGreaterThan(0);
    expect(scripts()).toEqual([
      '/dist/grimace-face.element.js',
      '/dist/grimace-face.reader.js',
      '/dist/grimace-face.capture.js',
      '/dist/grimace-face.debug.js',
    ]);
  });

  it('loads a second built-in face from its own file, only when face="rosa" asks for it; without the attribute the default again', async () => {
    expect(scripts()).not.toContain('/dist/grimace-face.face-rosa.js');
    const r = await page.evaluate(async () => {
      const L = (window as any).L;
      const el = document.createElement('grimace-face') as any;
      el.setAttribute('face', 'rosa');
      el.setAttribute('emotions', 'surprise:0.5');
      const events: string[] = [];
      el.addEventListener('loadcomplete', () => events.push('loadcomplete'));
      el.addEventListener('error', (e: any) => events.push(`error: ${e.detail.message}`));
      document.body.append(el);
      for (let i = 0; i < 6000 && !(el.isReady() && el.face !== L.getDefaultFace()); i++)
        await new Promise((res) => setTimeout(res, 10));
      const rosa = await L.getBuiltInFace('rosa');
      const out = {
        names: [...L.BUILT_IN_FACES],
        shown: el.face === rosa,
        faceName: el.faceName,
        emotion: el.getEmotion(),
        label: el.getAttribute('aria-label'),
        events: [...events],
      };
      el.removeAttribute('face');
      const back = el.face === L.getDefaultFace();
      el.setAttribute('face', 'nobody');
      const kept = el.face === L.getDefaultFace();
      el.remove();
      return { ...out, back, kept, after: events.slice(out.events.length) };
    });
    expect(r.names).toEqual(['default', 'rosa', 'ada', 'kofi', 'mei', 'arjun', 'elena', 'tom']);
    expect(r.shown).toBe(true);
    expect(r.faceName).toBe('rosa');
    expect(r.emotion).toEqual({ surprise: 0.5 });
    expect(r.label).toBe('surprise 50%');
    expect(r.events).toEqual(['loadcomplete']);
    expect(r.back).toBe(true);
    expect(r.kept).toBe(true);
    expect(r.after).toEqual([
      'loadcomplete',
      'error: face: "nobody" — not a built-in face; use one of default, rosa, ada, kofi, mei, arjun, elena, tom (or facedata="…" for a face of your own)',
    ]);
    expect(scripts()).toContain('/dist/grimace-face.face-rosa.js');
  });

  it('no console errors, page errors or failed requests', () => {
    expect(h.unexpected()).toEqual([]);
  });
});
