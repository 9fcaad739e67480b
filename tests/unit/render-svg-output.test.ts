// renderSVG's output for use outside a browser and many to a page: the document size keeps
// the face's aspect ratio, ids are unique per call, and overlays can be drawn as inline markup
// (checked against an allowlist) that rsvg-convert draws like the <image> form — compared
// pixel by pixel through rsvg-convert and Chromium.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { XMLValidator } from 'fast-xml-parser';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import type { EmotionSet } from '../../src/index.js';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { evaluateFrame } from '../../src/core/evaluate.js';
import { faceBounds, renderSVG, renderSVGFrame } from '../../src/render/index.js';
import { inlineOverlay } from '../../src/render/overlay-inline.js';
import { LIMIT, growth } from './helpers/complexity.js';
import { face, overlay, rgb } from './render-helpers.js';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';

const attr = (svg: string, name: string): string | undefined =>
  new RegExp(`^<svg [^>]*?\\b${name}="([^"]*)"`).exec(svg)?.[1];
const svgData = (markup: string): string => `data:image/svg+xml,${encodeURIComponent(markup)}`;

/** Every id in the text, and every reference (url(#…), href="#…") with whether it resolves among `ids`. */
function ids(svg: string): string[] {
  return [...svg.matchAll(/\sid="([^"]*)"/g)].map((m) => m[1]!);
}
function references(svg: string): string[] {
  return [...svg.matchAll(/url\(#([^)]*)\)|\shref="#([^"]*)"/g)].map((m) => (m[1] ?? m[2])!);
}
/** What breaks the inline rule in rendered output: nothing may load, run or style the page. */
function audit(svg: string): string[] {
  const out: string[] = [];
  const valid = XMLValidator.validate(svg);
  if (valid !== true) out.push(`not well-formed: ${valid.err.msg}`);
  for (const tag of ['script', 'style', 'foreignObject', 'image', 'a', 'animate', 'set', 'iframe', 'text', 'feImage']) {
    if (new RegExp(`<${tag}[\\s/>]`, 'i').test(svg)) out.push(`<${tag}>`);
  }
  if (/\son[a-z]+\s*=/i.test(svg)) out.push('event attribute');
  if (/url\(\s*(?!#)/i.test(svg)) out.push('url() that is not local');
  if (/href="(?!#)/.test(svg.replace(/<image [^>]*>/g, ''))) out.push('href that is not local');
  if (/javascript:|evil|expression|\\/i.test(svg)) out.push('script or external text');
  if (/\sclass="pagecss"/.test(svg)) out.push('class from the overlay');
  for (const r of references(svg)) if (!ids(svg).includes(r)) out.push(`unresolved #${r}`);
  return out;
}

/** An overlay that tries everything an SVG can do to a page that inlines it. */
const hostileMarkup = `<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment --><!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="100" height="50" onload="alert(1)" class="pagecss">
  <title>hair</title>
  <script>alert(1)</script>
  <style>body { display: none } @import url(http://evil.example/x.css);</style>
  <foreignObject width="10" height="10"><iframe xmlns="http://www.w3.org/1999/xhtml" src="http://evil.example/"/></foreignObject>
  <image href="http://evil.example/track.png" width="1" height="1"/>
  <a href="javascript:alert(1)"><rect width="10" height="10"/></a>
  <defs><linearGradient id="grad"><stop offset="0" stop-color="red"/><stop offset="1" stop-color="rgb(0, 0, 255)"/></linearGradient></defs>
  <rect id="r" width="10" height="10" fill="url(#grad)" onclick="alert(1)" class="pagecss" style="fill:url(http://evil.example/x); stroke: red; behavior: url(x.htc); stroke-width: 2"/>
  <rect width="5" height="5" fill="url(http://evil.example/#grad)" stroke="url(#nowhere)" opacity="0.5"/>
  <use href="#r" x="20" xlink:href="#grad"/><use xlink:href="http://evil.example/sprite.svg#x"/><use href="javascript:alert(1)"/>
  <g id="loop"><use href="#loop"/></g>
  <animate attributeName="href" values="javascript:alert(1)"/>
  <set attributeName="onmouseover" to="alert(1)"/>
  <path d="M0 0L1 1" transform="rotate(45) expression(alert(1))" stroke="\\75rl(x)"/>
  <text x="0" y="10">hi</text>
  <filter id="f"><feImage href="http://evil.example/x.png"/><feGaussianBlur stdDeviation="1"/></filter>
  <circle r="3" filter="url(#f)" inkscape:label="x" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"/>
</svg>`;

describe('renderSVG: width alone or height alone keeps the aspect ratio', () => {
  const f = getDefaultFace();
  const b = faceBounds(f);
  const k = b.height / b.width;

  it('width alone: the height follows (the README example, width 300)', () => {
    const svg = renderSVG(f, { sadness: 1 }, { width: 300 });
    expect(attr(svg, 'width')).toBe('300');
    expect(Number(attr(svg, 'height'))).toBeCloseTo(300 * k, 2);
    expect(attr(svg, 'height')).not.toBe(String(b.height));
  });

  it('height alone: the width follows', () => {
    const svg = renderSVG(f, {}, { height: 200 });
    expect(attr(svg, 'height')).toBe('200');
    expect(Number(attr(svg, 'width'))).toBeCloseTo(200 / k, 2);
  });

  it('in the unit given; a percentage alone leaves the other out', () => {
    expect([
      attr(renderSVG(f, {}, { width: '10em' }), 'width'),
      attr(renderSVG(f, {}, { width: '10em' }), 'height'),
    ]).toEqual(['10em', `${Math.round(10 * k * 100) / 100}em`]);
    expect(attr(renderSVG(f, {}, { height: '300px' }), 'width')).toBe(`${Math.round((300 / k) * 100) / 100}px`);
    const pct = renderSVG(f, {}, { width: '100%' });
    expect(attr(pct, 'width')).toBe('100%');
    expect(attr(pct, 'height')).toBeUndefined();
  });

  it('both given: as given (as before); neither: the viewBox size', () => {
    expect(renderSVG(f, {}, { width: 300, height: 300 })).toMatch(/^<svg [^>]* width="300" height="300">/);
    expect(attr(renderSVG(f, {}), 'width')).toBe(String(b.width));
    expect(attr(renderSVG(f, {}), 'height')).toBe(String(b.height));
  });

  it('bad lengths are still refused', () => {
    expect(() => renderSVG(f, {}, { width: '100" onload="x' })).toThrow(TypeError);
    expect(() => renderSVG(f, {}, { height: -1 })).toThrow(TypeError);
  });
});

describe('renderSVG: ids are unique per call', () => {
  const f = getDefaultFace();

  it("two renders in one document share no id, and each one's references resolve inside it", () => {
    for (const options of [{}, { debug: true }, { overlays: 'inline' as const }, { colorMode: 'css' as const }]) {
      const a = renderSVG(f, { joy: 1 }, options);
      const b = renderSVG(f, { anger: 1 }, options);
      const c = renderSVGFrame(f, evaluateFrame(f, { anger: 1 }), options);
      for (const svg of [a, b, c]) {
        expect(ids(svg).length).toBeGreaterThan(0);
        expect(new Set(ids(svg)).size).toBe(ids(svg).length);
        expect(references(svg).length).toBeGreaterThan(0);
        for (const r of references(svg)) expect(ids(svg)).toContain(r);
      }
      const page = [a, b, c].flatMap(ids);
      expect(new Set(page).size).toBe(page.length);
    }
  });

  it('an idPrefix wins, and gives the same bytes every time', () => {
    const a = renderSVG(f, { joy: 1 }, { idPrefix: 'face-a', overlays: 'inline' });
    expect(renderSVG(f, { joy: 1 }, { idPrefix: 'face-a', overlays: 'inline' })).toBe(a);
    expect(ids(a).every((id) => id.startsWith('face-a-'))).toBe(true);
    expect(a).toContain('filter="url(#face-a-tint-0)"');
  });

  it("the default prefix is namespaced apart from the element's (grimace<n>-<n>-)", () => {
    expect(ids(renderSVG(f, {}))[0]).toMatch(/^grimace-svg\d+-(?:tint|clip)-\d+$/);
  });
});

describe("renderSVG: overlays: 'inline'", () => {
  const f = getDefaultFace();

  it('the built-in face: no <image>, the hair as a nested <svg> in a tinted group, nothing reported', () => {
    const warnings: string[] = [];
    const svg = renderSVG(f, {}, { overlays: 'inline', idPrefix: 'g', onWarning: (m) => warnings.push(m) });
    expect(warnings).toEqual([]);
    expect(svg).not.toContain('<image');
    expect(svg).toContain(
      '<g class="grimace-overlay" data-overlay="hair" transform="translate(-190,-268) scale(1)" filter="url(#g-tint-0)"><svg width="380" height="240" viewBox="0 0 380 240"><g stroke-linecap="round"',
    );
    // The filter has the image's rectangle as its region, in user units.
    expect(svg).toContain(
      '<filter id="g-tint-0" filterUnits="userSpaceOnUse" x="0" y="0" width="380" height="240" color-interpolation-filters="sRGB"><feFlood flood-color="#5a3825"',
    );
    expect(audit(svg)).toEqual([]);
    // The themed colour and 'css' mode tint it the same way as the image.
    expect(renderSVG(f, {}, { overlays: 'inline', theme: { hair: '#ff0000' } })).toContain(
      '<feFlood flood-color="#ff0000"',
    );
    expect(renderSVG(f, {}, { overlays: 'inline', colorMode: 'css' })).toContain(
      '<feFlood style="flood-color:var(--grimace-hair, #5a3825)"',
    );
    // The default stays the image.
    expect(renderSVG(f, {})).toContain('<image class="grimace-overlay" data-overlay="hair" href="data:image/svg+xml,');
    expect(renderSVG(f, {}, { overlays: 'image', idPrefix: 'g' })).toBe(renderSVG(f, {}, { idPrefix: 'g' }));
  });

  it('the option is checked', () => {
    expect(() => renderSVG(f, {}, { overlays: 'svg' as never })).toThrow(
      /options\.overlays must be 'image' or 'inline'/,
    );
  });

  const hostile = hostileMarkup;

  it('hostile markup: only the allowlist gets through, ids are prefixed, everything left out is reported', () => {
    const warnings: string[] = [];
    const g = face({ overlays: [overlay('o', svgData(hostile), { tint: rgb(0x5a3825, 'hair') })] });
    const svg = renderSVG(g, {}, { overlays: 'inline', idPrefix: 'p', onWarning: (m) => warnings.push(m) });
    // The audit finds what the markup tries, as it is…
    expect(audit(hostileMarkup.slice(hostileMarkup.indexOf('<svg'))).length).toBeGreaterThan(8);
    // …and none of it once inlined.
    expect(audit(svg)).toEqual([]);
    expect(svg).toContain('<svg width="100" height="50" viewBox="0 0 100 50">');
    expect(svg).toContain(
      '<linearGradient id="p-overlay0-grad"><stop offset="0" stop-color="red"/><stop offset="1" stop-color="rgb(0, 0, 255)"/></linearGradient>',
    );
    expect(svg).toContain(
      '<rect id="p-overlay0-r" width="10" height="10" fill="url(#p-overlay0-grad)" style="stroke:red;stroke-width:2"/>',
    );
    expect(svg).toContain('<rect width="5" height="5" opacity="0.5"/>');
    expect(svg).toContain('<use href="#p-overlay0-r" x="20"/><use/><use/><g id="p-overlay0-loop"><use/></g>');
    expect(svg).toContain('<path d="M0 0L1 1"/>');
    expect(svg).toContain(
      '<filter id="p-overlay0-f"><feGaussianBlur stdDeviation="1"/></filter><circle r="3" filter="url(#p-overlay0-f)"/>',
    );
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/^overlay "o": left out of the inline markup \(not allowed there\): /);
    for (const what of [
      'onload',
      'class',
      '<script>',
      '<style>',
      '<foreignObject>',
      '<image>',
      '<a>',
      'onclick',
      'style fill',
      'style behavior',
    ])
      expect(warnings[0]).toContain(what);
    expect(warnings[0]).toMatch(/and \d+ more$/);
  });

  it('base64 data, a viewBox without a size, one size in the Facedata: drawn at the size the image would have', () => {
    const markup =
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 40 20"><rect width="40" height="20" fill="#fff"/></svg>';
    const g = face({ overlays: [overlay('o', `data:image/svg+xml;base64,${btoa(markup)}`, { width: 80 })] });
    const svg = renderSVG(g, {}, { overlays: 'inline', idPrefix: 'g' });
    expect(svg).toContain(
      '<g class="grimace-overlay" data-overlay="o" transform="translate(0,0) scale(1)"><svg width="80" height="40" viewBox="0 0 40 20"><rect width="40" height="20" fill="#fff"/></svg></g>',
    );
  });

  it('what cannot be inlined: raster data stays an image, a URL to load stays an image (said), unreadable markup is not drawn (said)', () => {
    const warnings: string[] = [];
    const g = face({
      overlays: [
        overlay('png', 'data:image/png;base64,AAAA'),
        overlay('url', 'hair.svg', { baseUrl: 'https://example.com/f/features.xml' }),
        overlay('broken', svgData('<svg xmlns="http://www.w3.org/2000/svg"><rect>')),
        overlay(
          'entity',
          svgData('<!DOCTYPE svg [<!ENTITY a "aaaa">]><svg xmlns="http://www.w3.org/2000/svg">&a;</svg>'),
        ),
        overlay('html', svgData('<html><body/></html>')),
        overlay('nosize', svgData('<svg xmlns="http://www.w3.org/2000/svg"><rect width="1" height="1"/></svg>')),
        overlay('bad-encoding', 'data:image/svg+xml,%E0%A4%A'),
        overlay('no-data', 'data:image/svg+xml;utf8'),
      ],
    });
    const svg = renderSVG(g, {}, { overlays: 'inline', onWarning: (m) => warnings.push(m) });
    expect([...svg.matchAll(/<image [^>]*data-overlay="([^"]*)"/g)].map((m) => m[1])).toEqual(['png', 'url', 'nosize']);
    expect(warnings).toEqual([
      'overlay "url": only data: URLs can be inlined (renderSVG loads nothing); drawn as an image',
      expect.stringMatching(/^overlay "broken": its markup is not well-formed: the overlay:1:\d+: .*; not drawn$/),
      'overlay "entity": its markup does not start with an <svg> element (or has a DOCTYPE with declarations); not drawn',
      'overlay "html": its markup is not one <svg> element; not drawn',
      'overlay "nosize": its size is unknown (no width and height in the Facedata or in its <svg>); drawn as an image',
      'overlay "bad-encoding": its data is not percent-encoded UTF-8; not drawn',
      'overlay "no-data": it has no data (no ","); not drawn',
    ]);
  });

  it('an entity is not expanded: the attribute is left out, and said', () => {
    const warnings: string[] = [];
    const g = face({
      overlays: [
        overlay(
          'o',
          svgData('<svg xmlns="http://www.w3.org/2000/svg" width="1" height="1"><rect fill="&lol;"/></svg>'),
        ),
      ],
    });
    const svg = renderSVG(g, {}, { overlays: 'inline', onWarning: (m) => warnings.push(m) });
    expect(svg).toContain('<rect/>');
    expect(warnings).toEqual([
      'overlay "o": left out of the inline markup: <rect> attribute fill: uses the entity &lol;, which grimace-face does not expand (only &amp; &lt; &gt; &quot; &apos; and character references)',
    ]);
  });
});

describe('the inline markup takes time linear in its length', () => {
  const svg = (body: string, attrs = '') =>
    `<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"${attrs}>${body}</svg>`;
  /** `unit` repeated to about n characters. */
  const times = (unit: string, n: number) => unit.repeat(Math.max(1, Math.floor(n / unit.length)));
  // Attribute values are at most 10,000 characters (the reader's limit): those cases start at 150.
  const cases: [string, (n: number) => string, number][] = [
    ['a value of letters', (n) => svg(`<path d="${times('a', n)}"/>`), 150],
    ['a value of "a("', (n) => svg(`<path transform="${times('a(', n)}"/>`), 150],
    ['a value of "url(#"', (n) => svg(`<path fill="${times('url(#', n)}"/>`), 150],
    ['a value of "url( #a "', (n) => svg(`<g id="a"/><path fill="${times('url( #a ', n)}"/>`), 150],
    ['a style of ";:"', (n) => svg(`<path style="${times(';:', n)}"/>`), 150],
    ['a style of "fill:url(#a);"', (n) => svg(`<g id="a"/><path style="${times('fill:url(#a);', n)}"/>`), 150],
    ['many elements', (n) => svg(times('<g id="a"><use href="#a"/></g>', n)), 2000],
    [
      'many ids and references',
      (n) => svg(Array.from({ length: Math.ceil(n / 40) }, (_, i) => `<path id="p${i}" fill="url(#p${i})"/>`).join('')),
      2000,
    ],
    ['many comments before the root', (n) => times('<!-- - -->', n) + svg(''), 2000],
    ['many processing instructions before the root', (n) => times('<?a ?>', n) + svg(''), 2000],
    ['a DOCTYPE of quotes', (n) => `<!DOCTYPE svg ${times('"\'" ', n)}>` + svg(''), 2000],
    ['an unclosed DOCTYPE', (n) => `<!DOCTYPE svg ${times('a', n)}`, 2000],
  ];
  it.each(cases)('%s', (_label, make, base) => {
    const g = growth(
      (n) => svgData(make(n)),
      (url) => inlineOverlay(url, 'p-', () => {}),
      base,
    );
    expect(g.ratio, `${g.times.map((t) => t.toFixed(3)).join(' / ')} ms`).toBeLessThan(LIMIT);
  });
});

// ---------------------------------------------------------------------------------------------
// Pixels: rsvg-convert (a renderer that is not a browser) and Chromium.

const RSVG = '/usr/bin/rsvg-convert';
const hasRsvg = existsSync(RSVG);

/** A PNG as RGBA over white. */
function pixels(png: Buffer): { width: number; height: number; data: Uint8Array } {
  const p = PNG.sync.read(png);
  const data = new Uint8Array(p.width * p.height * 3);
  for (let i = 0, j = 0; i < p.data.length; i += 4, j += 3) {
    const a = p.data[i + 3]! / 255;
    for (let c = 0; c < 3; c++) data[j + c] = Math.round(p.data[i + c]! * a + 255 * (1 - a));
  }
  return { width: p.width, height: p.height, data };
}

/** The share of pixels whose colour differs by more than `tolerance` in some channel, and the mean difference. */
function difference(
  a: ReturnType<typeof pixels>,
  b: ReturnType<typeof pixels>,
  tolerance = 48,
): { differing: number; mean: number } {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let differing = 0,
    sum = 0;
  for (let i = 0; i < a.data.length; i += 3) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[i + c]! - b.data[i + c]!));
    if (d > tolerance) differing++;
    sum += d;
  }
  const n = a.data.length / 3;
  return { differing: differing / n, mean: sum / n };
}

const rsvg = (svg: string): Buffer => execFileSync(RSVG, ['-f', 'png'], { input: svg, maxBuffer: 64 << 20 });

/** The pixel at face coordinates (x, y) of a render at the viewBox size. */
function at(img: ReturnType<typeof pixels>, x: number, y: number): number[] {
  const b = faceBounds(getDefaultFace());
  const i = 3 * (Math.round(y - b.y) * img.width + Math.round(x - b.x));
  return [img.data[i]!, img.data[i + 1]!, img.data[i + 2]!];
}

describe.skipIf(!hasRsvg)(
  `overlays: 'inline' through rsvg-convert${hasRsvg ? '' : ' (skipped: no /usr/bin/rsvg-convert)'}`,
  () => {
    const f = getDefaultFace();
    const sets: EmotionSet[] = [{}, { joy: 1 }, { anger: 0.8, surprise: 0.4 }];

    it("the hostile overlay's inline form converts without a complaint", () => {
      const g = face({ overlays: [overlay('o', svgData(hostileMarkup))] });
      const png = execFileSync(RSVG, ['-f', 'png'], {
        input: renderSVG(g, {}, { overlays: 'inline', width: 100 }),
        stdio: ['pipe', 'pipe', 'pipe'],
      });
      expect(PNG.sync.read(png).width).toBe(100);
    });

    it('the inline form draws like the image form (both through rsvg-convert), hair tinted', () => {
      for (const set of sets) {
        const inline = pixels(rsvg(renderSVG(f, set, { overlays: 'inline' })));
        const image = pixels(rsvg(renderSVG(f, set)));
        // rsvg draws an <image> of an SVG at its own resolution and resamples it (here by half a
        // pixel): the hair's outline is a little softer than the inline markup's, nothing else.
        const d = difference(inline, image);
        expect(d.differing, JSON.stringify(set)).toBeLessThan(0.005);
        expect(d.mean).toBeLessThan(1);
        // The hair over the crown is the hair colour (#5a3825 times the overlay's white).
        expect(at(inline, 0, -240).every((v, c) => Math.abs(v - [0x5a, 0x38, 0x25][c]!) < 12)).toBe(true);
      }
    });

    it('a theme colour reaches the inline hair', () => {
      const red = pixels(rsvg(renderSVG(f, {}, { overlays: 'inline', theme: { hair: '#ff0000' } })));
      expect(at(red, 0, -240)).toEqual([255, 0, 0]);
    });

    it("a width alone gives a PNG of the face's aspect ratio", () => {
      const b = faceBounds(f);
      const p = PNG.sync.read(rsvg(renderSVG(f, {}, { width: 300, overlays: 'inline' })));
      expect(p.width).toBe(300);
      expect(p.height).toBe(Math.round((300 * b.height) / b.width));
    });
  },
);

describe('in Chromium', () => {
  let browser: Browser | undefined;
  let why = '';
  beforeAll(async () => {
    try {
      browser = await launchChromium();
    } catch (e) {
      why = e instanceof Error ? e.message : String(e);
    }
  });
  afterAll(async () => browser?.close());

  /** Screenshots of every <svg> in a page holding `html`, each at its own size. */
  async function shots(html: string): Promise<Buffer[]> {
    const page = await browser!.newPage({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1 });
    try {
      await page.setContent(`<!doctype html><body style="margin:0;background:#fff">${html}</body>`);
      const svgs = page.locator('body > svg');
      const out: Buffer[] = [];
      for (let i = 0; i < (await svgs.count()); i++) out.push(await svgs.nth(i).screenshot());
      return out;
    } finally {
      await page.close();
    }
  }

  it.skipIf(!hasRsvg)('the image form in Chromium and the inline form in rsvg-convert agree', async (ctx) => {
    if (!browser) ctx.skip(`no Chromium (${why})`);
    const sets: EmotionSet[] = [{}, { joy: 1 }];
    for (const set of sets) {
      const [chromium] = await shots(renderSVG(f(), set));
      const inline = pixels(rsvg(renderSVG(f(), set, { overlays: 'inline' })));
      const d = difference(pixels(chromium!), inline);
      // Two rasterisers: anti-aliased edges differ a little, nothing else.
      expect(d.differing, JSON.stringify(set)).toBeLessThan(0.01);
      expect(d.mean).toBeLessThan(2);
    }
  });

  it('several renders in one page each show their own hair colour (ids do not collide)', async (ctx) => {
    if (!browser) ctx.skip(`no Chromium (${why})`);
    const colours = ['#ff0000', '#00aa00', '#0000ff'];
    for (const overlays of ['image', 'inline'] as const) {
      const svgs = colours.map((hair) => renderSVG(f(), {}, { theme: { hair }, overlays }));
      const together = await shots(svgs.join(''));
      for (let i = 0; i < colours.length; i++) {
        const [alone] = await shots(svgs[i]!);
        // The same but for a few anti-aliased pixels (each <svg> sits at another x in the page).
        expect(difference(pixels(together[i]!), pixels(alone!)).differing, `${overlays} ${colours[i]}`).toBeLessThan(
          0.0005,
        );
        const hair = at(pixels(together[i]!), 0, -240);
        expect(hair.map((v) => v.toString(16).padStart(2, '0')).join(''), `${overlays} ${colours[i]}`).toBe(
          colours[i]!.slice(1),
        );
      }
    }
  });
});

function f(): ReturnType<typeof getDefaultFace> {
  return getDefaultFace();
}
