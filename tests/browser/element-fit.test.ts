// <grimace-face> in a page of someone else's: the author's label, one image in the
// accessibility tree, errors that do not reach the page's error trackers, a bad value of any
// attribute that changes nothing, loadcomplete on every path, and captures of a chosen size.
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.js';
import type { GrimaceFaceElement } from '../../src/element/element.js';

let h: Harness;
let page: Page;

beforeAll(async () => {
  h = await startHarness();
  page = await h.open('<main id="box"></main>');
});

afterAll(async () => {
  await h?.close();
});

/** A new element in #box, connected, with `attributes`. */
const make = (attributes: Record<string, string> = {}) =>
  page.evaluate((attributes) => {
    const el = document.createElement('grimace-face');
    el.id = 'x' + Math.random().toString(36).slice(2);
    for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
    document.getElementById('box')!.append(el);
    return el.id;
  }, attributes);

const drop = () => page.evaluate(() => document.getElementById('box')!.replaceChildren());

describe('accessibility', () => {
  it('the live label is the default; an aria-label the author wrote stays, and the <svg> is hidden from the tree', async () => {
    const id = await make({ emotions: 'joy:0.5' });
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id) as any;
      const live = el.getAttribute('aria-label');
      el.setAttribute('aria-label', 'Our guide, Sam');
      el.setEmotion({ sadness: 1 });
      const kept = el.getAttribute('aria-label');
      el.removeAttribute('aria-label');
      el.setEmotion({ anger: 0.25 });
      const back = el.getAttribute('aria-label');
      return {
        live,
        kept,
        back,
        role: el.getAttribute('role'),
        svgHidden: el.shadowRoot.querySelector('svg').getAttribute('aria-hidden'),
      };
    }, id);
    expect(r).toEqual({ live: 'joy 50%', kept: 'Our guide, Sam', back: 'anger 25%', role: 'img', svgHidden: 'true' });
    // Removing the author's label brings the live one back at once, not at the next change.
    const back = await page.evaluate((id) => {
      const el = document.getElementById(id)!;
      el.setAttribute('aria-label', 'Sam');
      el.removeAttribute('aria-label');
      return el.getAttribute('aria-label');
    }, id);
    expect(back).toBe('anger 25%');
    // The accessibility tree has exactly one image for the element, named by the author's label.
    await page.evaluate((id) => document.getElementById(id)!.setAttribute('aria-label', 'Our guide, Sam'), id);
    const tree = await page.locator('#box').ariaSnapshot();
    expect(tree.match(/- img/g)).toHaveLength(1);
    expect(tree).toContain('img "Our guide, Sam"');
    await drop();
  });

  it('an author label given before the element is defined or connected stays too', async () => {
    const id = await make({ 'aria-label': 'A face that changes', emotions: 'fear:1' });
    const label = await page.evaluate((id) => document.getElementById(id)!.getAttribute('aria-label'), id);
    expect(label).toBe('A face that changes');
    await drop();
  });
});

describe('errors', () => {
  it('a bad value fires `error` on the element (the Error in detail), not bubbling and not reaching window', async () => {
    const id = await make();
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id) as GrimaceFaceElement;
      const seen: string[] = [];
      const onWindow = (e: Event) => seen.push('window ' + e.type);
      const onDocument = (e: Event) => seen.push('document ' + e.type);
      window.addEventListener('error', onWindow);
      document.addEventListener('error', onDocument);
      let detail: unknown;
      el.addEventListener('error', (e) => {
        detail = e.detail;
      });
      el.setAttribute('emotions', 'joy:lots');
      window.removeEventListener('error', onWindow);
      document.removeEventListener('error', onDocument);
      return { seen, isError: detail instanceof Error, message: (detail as Error).message };
    }, id);
    expect(r.seen).toEqual([]);
    expect(r.isError).toBe(true);
    expect(r.message).toMatch(/^emotions: "joy:lots"/);
    await drop();
  });
});

describe('a bad value of any attribute keeps the face exactly as it was', () => {
  // Each attribute: a good value to start from, then a bad one.
  const cases: [string, string, string][] = [
    ['emotions', 'joy:0.6', 'joy:2x'],
    ['mood', '0.5 0.5', 'happy'],
    ['exaggeration', '1.5', '9'],
    ['fade', '0', 'slow'],
    ['scale-mode', 'noScale', 'zoom'],
    ['skin', 'tan', 'purple'],
    ['skin', '#336699', '#33669'],
    ['facedata', '', '/__test/none.xml'],
  ];
  for (const [name, good, bad] of cases) {
    it(`${name}="${bad}" after "${good}"`, async () => {
      const id = await make({ [name]: good });
      const look = () =>
        page.evaluate((id) => {
          const el = document.getElementById(id) as any;
          const svg = el.shadowRoot.querySelector('svg');
          const style = getComputedStyle(svg);
          return {
            paths: [...svg.querySelectorAll('path')]
              .map(
                (p: Element) =>
                  p.getAttribute('d') + ' ' + (p.getAttribute('fill') ?? '') + ' ' + (p.getAttribute('opacity') ?? ''),
              )
              .join('|'),
            size: [svg.getBoundingClientRect().width, svg.getBoundingClientRect().height],
            colours: ['skin', 'line', 'hair'].map((k) => style.getPropertyValue('--grimace-' + k).trim()),
            fills: [...svg.querySelectorAll('[fill]')].map((p: Element) => getComputedStyle(p).fill).join(' '),
            emotion: el.getEmotion(),
            fade: el.fade,
            face: el.face === (window as any).G.getDefaultFace(),
          };
        }, id);
      await page.waitForTimeout(30);
      const before = await look();
      const errored = page.evaluate(
        (id) =>
          new Promise<string>((resolve) =>
            document
              .getElementById(id)!
              .addEventListener('error', (e: any) => resolve(e.detail.message), { once: true }),
          ),
        id,
      );
      await page.evaluate(
        ([id, name, bad]) => document.getElementById(id!)!.setAttribute(name!, bad!),
        [id, name, bad],
      );
      expect(await errored).toBeTruthy();
      await page.waitForTimeout(50);
      expect(await look()).toEqual(before);
      await drop();
    });
  }

  it('skin takes a tone or a colour, and sets the colours it names', async () => {
    const id = await make({ skin: 'brown' });
    const colours = () =>
      page.evaluate((id) => {
        const style = getComputedStyle((document.getElementById(id) as any).shadowRoot.querySelector('svg'));
        return ['skin', 'line', 'hair'].map((k) => style.getPropertyValue('--grimace-' + k).trim());
      }, id);
    expect(await colours()).toEqual(['#8f5b3a', '#1c120c', '#1f1712']);
    await page.evaluate((id) => {
      (document.getElementById(id) as any).skin = '#a1b2c3';
    }, id);
    expect((await colours())[0]).toBe('#a1b2c3');
    await page.evaluate((id) => {
      (document.getElementById(id) as any).skin = null;
    }, id);
    expect((await colours())[0]).toBe('');
    await drop();
  });
});

describe('what the element says and holds', () => {
  it('the first connection says loadcomplete, then one emotionset for where it arrived', async () => {
    const log = await page.evaluate(async () => {
      const log: string[] = [];
      const el = document.createElement('grimace-face') as any;
      for (const t of ['loadcomplete', 'emotionset'])
        el.addEventListener(t, (e: any) =>
          log.push(t + (t === 'emotionset' ? ' ' + JSON.stringify(e.detail.emotions) : '')),
        );
      el.exaggeration = 1.3; // as a framework sets properties before connecting
      el.setAttribute('emotions', 'joy:0.75');
      document.getElementById('box')!.append(el);
      await new Promise((f) => setTimeout(f, 30));
      el.remove();
      return log;
    });
    expect(log).toEqual(['loadcomplete', 'emotionset {"joy":0.75}']);
  });

  it('setting the emotions attribute again applies it again, after setEmotion moved the face', async () => {
    const id = await make({ emotions: 'joy:1' });
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id) as any;
      el.setEmotion({ anger: 1 });
      const moved = el.getEmotion();
      el.setAttribute('emotions', 'joy:1');
      return { moved, back: el.getEmotion() };
    }, id);
    expect(r).toEqual({ moved: { anger: 1 }, back: { joy: 1 } });
    await drop();
  });

  it('setEmotion after the emotions attribute survives a face change (face=, facedata=)', async () => {
    const r = await page.evaluate(async () => {
      const box = document.getElementById('box')!;
      const out: Record<string, unknown> = {};
      for (const [attr, value] of [
        ['face', 'rosa'],
        ['facedata', '/facedata/muscles.xml /facedata/features.xml /facedata/emotions.xml'],
      ]) {
        const el = document.createElement('grimace-face') as any;
        el.setAttribute('emotions', 'joy:0.2');
        el.setAttribute(attr!, value!);
        box.append(el);
        el.setEmotion({ fear: 0.5 }); // while the face loads
        await new Promise((f) =>
          el.addEventListener('loadcomplete', (e: any) => {
            if (e.detail.face !== (window as any).G.getDefaultFace()) f(null);
          }),
        );
        await new Promise((f) => setTimeout(f, 30));
        out[attr!] = el.getEmotion();
        el.setAttribute('emotions', 'anger:1'); // and the attribute, set later, wins again
        out[attr + ' then attribute'] = el.getEmotion();
        el.remove();
      }
      return out;
    });
    expect(r).toEqual({
      face: { fear: 0.5 },
      'face then attribute': { anger: 1 },
      facedata: { fear: 0.5 },
      'facedata then attribute': { anger: 1 },
    });
  });

  it('the skin property is the skin in use: a bad value set keeps the one before', async () => {
    const id = await make({ skin: 'tan' });
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id) as any;
      el.skin = 'nope';
      const bad = [el.skin, el.getAttribute('skin')];
      el.skin = 'deep';
      return { bad, good: el.skin };
    }, id);
    expect(r).toEqual({ bad: ['tan', 'nope'], good: 'deep' });
    await drop();
  });
});

describe('loadcomplete on every path', () => {
  it('the built-in face (a new element, new Grimace), setFace, and facedata="" after a loaded face', async () => {
    const r = await page.evaluate(async () => {
      const { G } = window as any;
      const log: string[] = [];
      const note = (where: string) => (e: any) =>
        log.push(
          `${where}: ${e.detail.urls.length} url(s), ${e.detail.face === G.getDefaultFace() ? 'built-in' : 'other'}`,
        );
      const el = document.createElement('grimace-face');
      el.addEventListener('loadcomplete', note('new element'));
      document.getElementById('box')!.append(el);
      await new Promise((f) => setTimeout(f, 20));
      const div = document.getElementById('box')!.appendChild(document.createElement('div'));
      const g = new G.Grimace(div);
      g.addEventListener('loadcomplete', note('new Grimace'));
      await new Promise((f) => setTimeout(f, 20));
      g.setFace(G.getDefaultFace());
      const loaded = new Promise((f) => el.addEventListener('loadcomplete', f, { once: true }));
      el.setAttribute('facedata', '/facedata/features.xml /facedata/muscles.xml /facedata/emotions.xml');
      await loaded;
      el.setAttribute('facedata', '');
      const withFacedata = document.createElement('grimace-face');
      withFacedata.addEventListener('loadcomplete', note('element with facedata'));
      const second = new Promise((f) => withFacedata.addEventListener('loadcomplete', f, { once: true }));
      withFacedata.setAttribute('facedata', '/facedata/features.xml /facedata/muscles.xml /facedata/emotions.xml');
      document.getElementById('box')!.append(withFacedata);
      await second;
      await new Promise((f) => setTimeout(f, 20));
      g.destroy();
      return log;
    });
    expect(r).toEqual([
      'new element: 0 url(s), built-in',
      'new Grimace: 0 url(s), built-in',
      'new Grimace: 0 url(s), built-in', // setFace
      'new element: 3 url(s), other',
      'new element: 0 url(s), built-in', // facedata="" again
      'element with facedata: 3 url(s), other', // and not first for the built-in face it showed while loading
    ]);
    await drop();
  });
});

describe('capture size', () => {
  const capture = (id: string, format: string, options?: object) =>
    page.evaluate(
      async ([id, format, options]) => {
        const el = document.getElementById(id as string) as any;
        try {
          const blob: Blob = await el.capture(format, options);
          const bytes = new Uint8Array(await blob.arrayBuffer());
          let bin = '';
          for (const b of bytes) bin += String.fromCharCode(b);
          return { b64: btoa(bin), text: format === 'svg' ? await blob.text() : '' };
        } catch (e: any) {
          return { error: `${e.name}: ${e.message}` };
        }
      },
      [id, format, options] as const,
    );
  const size = (r: { b64?: string }) => {
    const png = PNG.sync.read(Buffer.from(r.b64!, 'base64'));
    return [png.width, png.height];
  };

  it("a PNG is the element's size by default; pixelRatio, width or height change it; bad options change nothing", async () => {
    const id = await make({ style: 'width: 120px; height: 144px', emotions: 'joy:1' });
    expect(size(await capture(id, 'png'))).toEqual([120, 144]);
    expect(size(await capture(id, 'png', { pixelRatio: 2 }))).toEqual([240, 288]);
    expect(size(await capture(id, 'png', { width: 60 }))).toEqual([60, 72]);
    expect(size(await capture(id, 'png', { height: 72, pixelRatio: 1.5 }))).toEqual([90, 108]);
    const svg = await capture(id, 'svg', { width: 240, height: 288 });
    expect(svg.text).toMatch(/^<svg[^>]* width="240" height="288"/);
    for (const bad of [
      { width: 0 },
      { pixelRatio: -1 },
      { width: NaN },
      { height: '100' },
      { width: 8000, pixelRatio: 2 },
    ]) {
      expect((await capture(id, 'png', bad)).error).toMatch(/^TypeError: capture: /);
    }
    expect((await capture(id, 'gif')).error).toBe('TypeError: capture: the format must be "svg" or "png"; got "gif"');
    expect((await capture(id, 'png', { width: 8000, pixelRatio: 2 })).error).toBe(
      'TypeError: capture: 8000 × 9600 at pixelRatio 2 is more than 8192 pixels on a side',
    );
    expect(size(await capture(id, 'png'))).toEqual([120, 144]);
    await drop();
  });

  it('a 2× PNG is the same picture drawn with twice the pixels, not the 1× one enlarged', async () => {
    const id = await make({ style: 'width: 120px; height: 144px' });
    const r1 = PNG.sync.read(Buffer.from((await capture(id, 'png')).b64!, 'base64'));
    const r2 = PNG.sync.read(Buffer.from((await capture(id, 'png', { pixelRatio: 2 })).b64!, 'base64'));
    let diff = 0;
    let detailed = 0;
    let blocks = 0;
    for (let y = 0; y < r1.height; y++)
      for (let x = 0; x < r1.width; x++) {
        const at = (png: PNG, px: number, py: number, c: number) => png.data[(py * png.width + px) * 4 + c]!;
        const quad = [
          [0, 0],
          [1, 0],
          [0, 1],
          [1, 1],
        ].map(([dx, dy]) => (at(r2, 2 * x + dx!, 2 * y + dy!, 1) * at(r2, 2 * x + dx!, 2 * y + dy!, 3)) / 255);
        diff += Math.abs(quad.reduce((a, b) => a + b) / 4 - (at(r1, x, y, 1) * at(r1, x, y, 3)) / 255);
        if (at(r1, x, y, 3) > 0) {
          blocks++;
          if (Math.max(...quad) - Math.min(...quad) > 24) detailed++;
        }
      }
    expect(diff / (r1.width * r1.height)).toBeLessThan(6); // the same picture, on average within a few levels
    expect(detailed / blocks).toBeGreaterThan(0.03); // an enlarged 1× picture would have uniform 2 × 2 blocks
    await drop();
  });
});

describe('from a third newcomer run', () => {
  it('renderer="canvas" with a fade started in the same task fades to the end, and says so when it arrives', async () => {
    const r = await page.evaluate(async () => {
      const el = document.createElement('grimace-face') as any;
      el.setAttribute('renderer', 'canvas');
      document.getElementById('box')!.append(el);
      const arrived = new Promise((f) =>
        el.addEventListener('emotionset', (e: any) => {
          if (e.detail.emotions.sadness) f(null);
        }),
      );
      el.setEmotion({ sadness: 1 }, 0.3); // while the canvas renderer is still loading
      await arrived;
      const tension = (s: any) => Math.max(...Object.values(s.muscles).map((m: any) => m.tension));
      const out = {
        renderer: el.grimace.getRenderer(),
        drawn: tension(el.getGeometry()),
        expected: tension((window as any).G.evaluate(el.face, { sadness: 1 })),
      };
      el.remove();
      return out;
    });
    expect(r.renderer).toBe('canvas');
    expect(r.drawn).toBeCloseTo(r.expected, 6);
  });

  it('faceName is the face in use; with face="rosa" loadcomplete comes first, then one emotionset for the loaded face', async () => {
    const r = await page.evaluate(async () => {
      const el = document.createElement('grimace-face') as any;
      const log: string[] = [];
      for (const t of ['loadcomplete', 'emotionset'])
        el.addEventListener(t, (e: any) =>
          log.push(
            t +
              ' ' +
              (t === 'emotionset'
                ? JSON.stringify(e.detail.emotions)
                : e.detail.face === (window as any).G.getDefaultFace()
                  ? 'default'
                  : 'rosa'),
          ),
        );
      el.setAttribute('face', 'rosa');
      el.setAttribute('emotions', 'joy:0.75');
      document.getElementById('box')!.append(el);
      await new Promise((f) => el.addEventListener('loadcomplete', f, { once: true }));
      await new Promise((f) => setTimeout(f, 30));
      let message = '';
      el.addEventListener(
        'error',
        (e: any) => {
          message = e.detail.message;
        },
        { once: true },
      );
      el.setAttribute('face', 'nobody');
      const named = el.faceName;
      el.remove();
      return { log, named, message };
    });
    expect(r.log).toEqual(['loadcomplete rosa', 'emotionset {"joy":0.75}']);
    expect(r.named).toBe('rosa');
    expect(r.message).toMatch(/^face: "nobody" — not a built-in face/);
  });

  it('the error event names its attribute, as the console does; getGeometry, setDebug and setRenderer are on the element', async () => {
    const id = await make();
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id) as any;
      let message = '';
      el.addEventListener(
        'error',
        (e: any) => {
          message = e.detail.message;
        },
        { once: true },
      );
      el.setAttribute('emotions', 'happy:1');
      el.setDebug(true);
      el.setRenderer('canvas');
      return {
        message,
        geometry: typeof el.getGeometry().segments,
        debug: el.hasAttribute('debug'),
        renderer: el.getAttribute('renderer'),
      };
    }, id);
    expect(r.message).toMatch(/^emotions: "happy:1" — Unknown emotion "happy"/);
    expect(r).toMatchObject({ geometry: 'object', debug: true, renderer: 'canvas' });
    await drop();
  });
});
