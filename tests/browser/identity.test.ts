// The element's `identity` attribute (dist/grimace-face.element.js, the light entry): the face
// shown is createFace(identity), the generator loads with the first identity, a bad value fires
// the element's error event and keeps the face shown, `facedata` wins over it and it over `face`.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';

let h: Harness;
let page: Page;
const requested: string[] = [];

beforeAll(async () => {
  h = await startHarness();
  h.server.file('/favicon.ico', '', 'image/x-icon');
  h.server.file(
    '/__identity/index.html',
    `<!doctype html><html><head><meta charset="utf-8">
<script type="module">import * as L from '/dist/grimace-face.element.js'; window.L = L; window.__ready = true;</script>
</head><body><grimace-face id="f" emotions="joy:0.5"></grimace-face></body></html>`,
  );
  page = await h.newPage();
  page.on('request', (r) => requested.push(new URL(r.url()).pathname));
  await page.goto(h.server.url + '/__identity/index.html');
  await page.waitForFunction(() => (window as any).__ready === true);
  // the element's events, in the page
  await page.evaluate(() => {
    const el = document.getElementById('f') as any;
    (window as any).events = [] as string[];
    el.addEventListener('loadcomplete', () => (window as any).events.push('loadcomplete'));
    el.addEventListener('error', (e: any) => (window as any).events.push(`error: ${e.detail.message}`));
  });
});

afterAll(async () => {
  await h?.close();
});

const events = (): Promise<string[]> => page.evaluate(() => [...(window as any).events]);
/** Whether the element shows the face createFace(text) makes, drawn at the element's emotion: its geometry and its paths. */
const showsIdentity = (text: string): Promise<boolean> =>
  page.evaluate(async (t) => {
    const L = (window as any).L,
      el = document.getElementById('f') as any;
    if (!el.isReady() || el.face === L.getDefaultFace()) return false;
    const made = await L.createFace(t);
    const same = JSON.stringify(el.getGeometry()) === JSON.stringify(L.evaluate(made, el.getEmotion()));
    // the same colours too (an identity sets the skin, hair and iris colours)
    return same && JSON.stringify([...el.face.themeSlots]) === JSON.stringify([...made.themeSlots]);
  }, text);

describe('<grimace-face identity>', () => {
  it('loads nothing for identities until one is asked for', () => {
    expect(requested).not.toContain('/dist/grimace-face.identity.js');
  });

  it('shows createFace(identity) for a seed, loading the generator', async () => {
    await page.evaluate(() => document.getElementById('f')!.setAttribute('identity', 'seed:ada@example.org'));
    await expect.poll(() => showsIdentity('seed:ada@example.org')).toBe(true);
    expect(requested).toContain('/dist/grimace-face.identity.js');
    expect(await events()).toEqual(['loadcomplete']);
    expect(await page.evaluate(() => (document.getElementById('f') as any).identity)).toBe('seed:ada@example.org');
    // the emotions carried over
    expect(await page.evaluate(() => (document.getElementById('f') as any).getEmotion())).toEqual({ joy: 0.5 });
  });

  it('shows a named identity and a parameter string, set as the property', async () => {
    await page.evaluate(() => ((document.getElementById('f') as any).identity = 'kofi'));
    await expect.poll(() => showsIdentity('kofi')).toBe(true);
    const code = 'jaw:-0.4 eye_size:0.3 hair:bun skin:#8e5638';
    expect(await page.evaluate(() => (document.getElementById('f') as any).face.themeSlots.get('skin'))).toBe(0x623824); // kofi's
    await page.evaluate((c) => ((document.getElementById('f') as any).identity = c), code);
    await expect.poll(() => showsIdentity(code)).toBe(true);
    expect((await events()).filter((e) => e !== 'loadcomplete')).toEqual([]);
  });

  it('fires error for a bad value, naming the token, and keeps the face shown', async () => {
    const before = await page.evaluate(() => {
      const el = document.getElementById('f') as any;
      (window as any).kept = el.face;
      (window as any).events.length = 0;
      el.setAttribute('identity', 'jaw:0.2 hair:mohawk');
      return el.shadowRoot.querySelector('svg').innerHTML;
    });
    await expect.poll(events).toHaveLength(1);
    const e = await events();
    expect(e[0]).toMatch(/^error: identity: "hair:mohawk" — not a hair style; use one of short, long/);
    const after = await page.evaluate(() => {
      const el = document.getElementById('f') as any;
      return {
        same: el.face === (window as any).kept,
        svg: el.shadowRoot.querySelector('svg').innerHTML,
        ready: el.isReady(),
      };
    });
    expect(after).toEqual({ same: true, svg: before, ready: true });
  });

  it('wins over face, and without it the face attribute shows again', async () => {
    await page.evaluate(() => {
      const el = document.getElementById('f') as any;
      el.setAttribute('identity', 'seed:someone');
      el.setAttribute('face', 'rosa');
    });
    await expect.poll(() => showsIdentity('seed:someone')).toBe(true);
    await page.evaluate(() => document.getElementById('f')!.removeAttribute('identity'));
    await expect
      .poll(() =>
        page.evaluate(async () => {
          const L = (window as any).L,
            el = document.getElementById('f') as any;
          return el.isReady() && el.face === (await L.getBuiltInFace('rosa'));
        }),
      )
      .toBe(true);
  });

  it('no console errors, page errors or failed requests', () => {
    // the bad value's console.warn is a warning, not an error
    expect(h.unexpected()).toEqual([]);
  });
});
