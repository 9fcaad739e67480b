import { describe, expect, it } from 'vitest';
import { evaluate, evaluateFrame } from '../../src/core/evaluate.js';
import { sine } from '../../src/core/mapping.js';
import { faceBounds, renderSVG, renderSVGFrame } from '../../src/render/index.js';
import {
  P,
  addMuscle,
  brush,
  emotion,
  face,
  feature,
  fill,
  group,
  overlay,
  rgb,
  segment,
  sineMap,
  testFace,
} from './render-helpers.js';

/** All elements `<tag …>` with their attributes, in document order. */
function elements(svg: string, tag = '[a-zA-Z]+'): { tag: string; attrs: Record<string, string>; index: number }[] {
  const out: { tag: string; attrs: Record<string, string>; index: number }[] = [];
  for (const m of svg.matchAll(new RegExp(`<(${tag})((?:\\s+[\\w:-]+="[^"]*")*)\\s*/?>`, 'g'))) {
    const attrs: Record<string, string> = {};
    for (const a of m[2]!.matchAll(/([\w:-]+)="([^"]*)"/g)) attrs[a[1]!] = a[2]!;
    out.push({ tag: m[1]!, attrs, index: m.index });
  }
  return out;
}
const segmentPath = (svg: string, id: string) => elements(svg, 'path').find((e) => e.attrs['data-segment'] === id);
/** The numbers of a path's subpaths: [[x, y, x, y, …], …]. */
const subpaths = (d: string) =>
  d
    .split('M')
    .filter(Boolean)
    .map((s) =>
      s
        .replace(/[A-Za-z]/g, ' ')
        .trim()
        .split(/\s+/)
        .map(Number),
    );

describe('renderSVG: document', () => {
  const f = testFace();

  it('is a standalone SVG document with a viewBox fitted to the neutral face', () => {
    const svg = renderSVG(f, {});
    expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg" viewBox="')).toBe(true);
    expect(svg.endsWith('</svg>')).toBe(true);
    const b = faceBounds(f);
    // Head: x ∈ [−100, 100] (mirrored), y ∈ [−130, 130]; pad = half the widest stroke (the
    // brow's maxwidth 7) + 2% of 260.
    const pad = 3.5 + 0.02 * 260;
    expect(b.x).toBeCloseTo(-100 - pad, 9);
    expect(b.y).toBeCloseTo(-130 - pad, 9);
    expect(b.width).toBeCloseTo(200 + 2 * pad, 9);
    expect(b.height).toBeCloseTo(260 + 2 * pad, 9);
    expect(svg).toContain('viewBox="-108.7 -138.7 217.4 277.4"');
    expect(svg).toContain('width="217.4" height="277.4"');
  });

  it('every expression has the same viewBox', () => {
    const vb = (s: string) => /viewBox="([^"]*)"/.exec(s)![1];
    expect(vb(renderSVG(f, { joy: 1, sleepy: 1, look: 1, angry: 1 }))).toBe(vb(renderSVG(f, {})));
  });

  it('width, height and title options', () => {
    const svg = renderSVG(f, {}, { width: 300, height: '360px', title: 'joy 75%' });
    expect(svg).toContain('width="300" height="360px"');
    expect(svg).toContain('<title>joy 75%</title>');
    expect(() => renderSVG(f, {}, { width: '100" onload="x' })).toThrow(TypeError);
    expect(() => renderSVG(f, {}, { idPrefix: 'a"b' })).toThrow(TypeError);
  });

  it('is deterministic with an idPrefix: same input, same bytes; equals the frame variant', () => {
    const set = { joy: 0.75, look: 0.3 };
    const a = renderSVG(f, set, { debug: true, idPrefix: 'g' });
    expect(renderSVG(f, set, { debug: true, idPrefix: 'g' })).toBe(a);
    expect(renderSVGFrame(f, evaluateFrame(f, set), { debug: true, idPrefix: 'g' })).toBe(a);
    expect(renderSVG(testFace(), set, { debug: true, idPrefix: 'g' })).toBe(a);
  });

  it('without an idPrefix, each call has ids of its own, and is otherwise the same', () => {
    const a = renderSVG(f, { joy: 0.5 }),
      b = renderSVGFrame(f, evaluateFrame(f, { joy: 0.5 }));
    const prefix = (svg: string) => /id="(grimace-svg\d+)-clip-/.exec(svg)![1]!;
    expect(prefix(a)).not.toBe(prefix(b));
    expect(a.replaceAll(prefix(a), 'g')).toBe(renderSVG(f, { joy: 0.5 }, { idPrefix: 'g' }));
    expect(b.replaceAll(prefix(b), 'g')).toBe(renderSVG(f, { joy: 0.5 }, { idPrefix: 'g' }));
  });

  it('coordinates have at most two decimals and never NaN or -0', () => {
    const svg = renderSVG(f, { joy: 0.333, look: 0.777, sleepy: 0.1234, angry: 0.51 }, { debug: true });
    expect(svg).not.toMatch(/NaN|Infinity/);
    for (const e of elements(svg, 'path')) {
      const d = e.attrs.d ?? '';
      expect(d).not.toMatch(/\d\.\d{3}/);
      expect(d).not.toMatch(/-0(?![.\d])/);
    }
  });

  it('a degenerate face (all points on one spot, zero widths) still renders without NaN', () => {
    const g = face({
      features: [
        feature(
          [
            segment('a', 'cubicbezier', [P(0, 0), P(0, 0), P(0, 0), P(0, 0)], { brush: brush(0, 0, 0) }),
            segment('b', 'joiner', [P(0, 0), P(0, 0), P(0, 0), P(0, 0)], { width: 0 }),
          ],
          {
            filled: true,
            mirrored: true,
            fills: [
              fill([
                { op: 'beginFill', color: rgb(1), alpha: 1 },
                { op: 'drawCircle', x: 0, y: 0, radius: 0 },
                { op: 'lineTo', x: 1, y: 1 },
              ]),
            ],
          },
        ),
      ],
    });
    const svg = renderSVG(g, {}, { debug: true });
    expect(svg).not.toMatch(/NaN|Infinity/);
    expect(renderSVG(face({}), {})).toContain('viewBox="-50 -50 100 100"');
  });
});

describe('renderSVG: drawing rules', () => {
  const f = testFace();

  it('stroked segments: colour, width, round caps and joins, native curves', () => {
    const e = segmentPath(renderSVG(f, {}), 'lowerlid')!;
    expect(e.attrs).toMatchObject({
      fill: 'none',
      stroke: '#333333',
      'stroke-width': '1.5',
      'stroke-linecap': 'round',
      'stroke-linejoin': 'round',
    });
    expect(e.attrs.d).toBe('M15 -20C25 0 55 0 65 -20M-15 -20C-25 0 -55 0 -65 -20');
  });

  it('mirrored features: the mirrored subpaths (x → −x) follow in the same path', () => {
    const svg = renderSVG(f, {});
    const [orig, mirror] = subpaths(segmentPath(svg, 'head_top')!.attrs.d!);
    expect(mirror).toEqual(orig!.map((v, i) => (i % 2 === 0 ? -v || 0 : v)));
    // A not-mirrored feature has one subpath.
    expect(subpaths(segmentPath(renderSVG(f, { joy: 1 }), 'wrinkle')!.attrs.d!)).toHaveLength(1);
  });

  it('mirrored brush outlines keep their winding, so the halves add up where they touch', () => {
    const area = (p: number[]) => {
      let a = 0;
      for (let i = 0; i < p.length; i += 2) {
        const j = (i + 2) % p.length;
        a += p[i]! * p[j + 1]! - p[j]! * p[i + 1]!;
      }
      return a;
    };
    const [orig, mirror] = subpaths(segmentPath(renderSVG(f, {}), 'brow')!.attrs.d!);
    expect(Math.sign(area(orig!))).toBe(Math.sign(area(mirror!)));
    expect(Math.abs(area(orig!))).toBeCloseTo(Math.abs(area(mirror!)), 1);
  });

  it('brush segments are filled outlines in the brush colour', () => {
    const e = segmentPath(renderSVG(f, {}), 'mouth')!;
    expect(e.attrs.fill).toBe('#8a3324');
    expect(e.attrs.stroke).toBeUndefined();
    expect(e.attrs.d).toMatch(/^M[^M]*C[^M]*L[^M]*C[^M]*Z$/); // a joiner is drawn as a cubic
  });

  it('fills: clipped to the feature outline, moved by the fill offset inside the clip', () => {
    const svg = renderSVG(f, { look: 1 }, { idPrefix: 'g' }); // m_iris: line (0,0)→(8,0), tension 1 → offset (8, 0)
    const clip = elements(svg, 'clipPath').find((e) => e.attrs.id === 'g-clip-1')!;
    const clipD = elements(svg.slice(clip.index), 'path')[0]!.attrs.d!;
    // The eye outline: upper lid then lower lid, closed; the mirrored half reversed.
    expect(clipD).toBe(
      'M65 -20C55 -45 25 -45 15 -20C25 0 55 0 65 -20ZM-65 -20C-55 0 -25 0 -15 -20C-25 -45 -55 -45 -65 -20Z',
    );
    expect(svg).toContain(
      '<g class="grimace-fills" clip-path="url(#g-clip-1)"><g data-fill="1" transform="translate(8,0)">',
    );
    // Neutral: no offset. The lids closing move the clip, not the fill.
    const sleepy = renderSVG(f, { sleepy: 1 }, { idPrefix: 'g' });
    expect(sleepy).toContain('<g data-fill="1" transform="translate(0,0)">');
    expect(sleepy).toContain('<clipPath id="g-clip-1"><path d="M65 -20C55 -33 25 -33 15 -20');
    // The clip is defined before the clipped group; the segments are drawn after the fills.
    const fills = svg.indexOf('clip-path="url(#g-clip-1)"');
    expect(svg.indexOf('id="g-clip-1"')).toBeLessThan(fills);
    expect(svg.indexOf('data-segment="upperlid"')).toBeGreaterThan(fills);
  });

  it('fill commands: drawRect, drawCircle (centre), drawEllipse (top-left corner), curveTo as a quadratic, pen starting at 0,0', () => {
    const g = face({
      features: [
        feature([], {
          fills: [
            fill([
              { op: 'beginFill', color: rgb(0x112233), alpha: 0.5 },
              { op: 'drawEllipse', x: 10, y: 20, width: 40, height: 20 },
              { op: 'endFill' },
              { op: 'lineStyle', thickness: 2, color: rgb(0xff0000), alpha: 1 },
              { op: 'lineTo', x: 5, y: 0 },
              { op: 'curveTo', controlX: 10, controlY: 10, anchorX: 20, anchorY: 0 },
            ]),
          ],
        }),
      ],
    });
    const paths = elements(renderSVG(g, {}), 'path').filter(
      (e) => e.attrs['fill-rule'] || e.attrs.stroke === '#ff0000',
    );
    expect(paths[0]!.attrs).toMatchObject({ fill: '#112233', 'fill-opacity': '0.5', 'fill-rule': 'evenodd' });
    // Centre (30, 30), radii 20 × 10: starts at the right end (50, 30).
    expect(paths[0]!.attrs.d).toMatch(/^M50 30C50 35.52 41.05 40 30 40C/);
    // The pen stays where the ellipse started (as in Flash).
    expect(paths[1]!.attrs).toMatchObject({
      fill: 'none',
      stroke: '#ff0000',
      'stroke-width': '2',
      d: 'M50 30L5 0Q10 10 20 0',
    });
    const pen = face({
      features: [
        feature([], {
          fills: [
            fill([
              { op: 'lineStyle', thickness: 0, color: rgb(0), alpha: 0.5 },
              { op: 'lineTo', x: 5, y: 5 },
            ]),
          ],
        }),
      ],
    });
    // The pen starts at 0,0; thickness 0 is a hairline.
    expect(renderSVG(pen, {})).toContain(
      '<path fill="none" stroke="#000000" stroke-opacity="0.5" stroke-width="1" vector-effect="non-scaling-stroke" stroke-linecap="round" stroke-linejoin="round" d="M0 0L5 5"/>',
    );
    // Not a filled feature: no clip.
    expect(renderSVG(g, {})).not.toContain('clip-path');
  });

  it('stroked="false": the segments only outline the clip', () => {
    const g = face({
      features: [
        feature([segment('s', 'line', [P(0, 0), P(10, 0)]), segment('t', 'line', [P(10, 0), P(0, 10)])], {
          stroked: false,
          filled: true,
          fills: [
            fill([
              { op: 'beginFill', color: rgb(0), alpha: 1 },
              { op: 'drawRect', x: 0, y: 0, width: 9, height: 9 },
            ]),
          ],
        }),
      ],
    });
    const svg = renderSVG(g, {}, { idPrefix: 'g' });
    expect(svg).not.toContain('data-segment');
    expect(svg).toContain('<clipPath id="g-clip-0"><path d="M0 0L10 0L0 10Z"/></clipPath>');
  });

  it('features in zindex order, equal zindex in document order', () => {
    const line = (id: string) => segment(id, 'line', [P(0, 0), P(1, 1)]);
    const g = face({
      features: [
        feature([line('a')], { zindex: 2 }),
        feature([line('b')], { zindex: 0 }),
        feature([line('c')], { zindex: 1 }),
        feature([line('d')], { zindex: 0 }),
        feature([line('e')], { zindex: -1 }),
      ],
    });
    const order = elements(renderSVG(g, {}), 'path').map((e) => e.attrs['data-segment']);
    expect(order).toEqual(['e', 'b', 'd', 'c', 'a']);
  });

  it('segment opacity comes from the geometry: 0 is not drawn, otherwise written', () => {
    expect(segmentPath(renderSVG(f, {}), 'wrinkle')).toBeUndefined();
    for (const joy of [0.3, 0.5, 0.9]) {
      const expected = evaluate(f, { joy }).segments.wrinkle!.opacity;
      expect(expected).toBeCloseTo(sine(sine(joy, 0, 1, 0, 1), 0.2, 0.8, 0, 1), 12);
      const e = segmentPath(renderSVG(f, { joy }), 'wrinkle');
      if (expected >= 0.9995) expect(e!.attrs.opacity).toBeUndefined();
      else expect(Number(e!.attrs.opacity)).toBeCloseTo(expected, 3);
    }
    expect(segmentPath(renderSVG(f, { joy: 1 }), 'wrinkle')!.attrs.opacity).toBeUndefined(); // 1: not written
  });

  it('static features are drawn from the neutral face whatever the emotions', () => {
    const mk = (isStatic: boolean) =>
      face({
        muscleGroups: [group('g', [{ id: 'm', type: 'line', points: [P(0, 0), P(0, 10)] }])],
        features: [
          feature([segment('s', 'line', [P(0, 0), P(10, 0)], { muscles: [addMuscle('g', 'm')] })], {
            static: isStatic,
          }),
        ],
        emotions: [emotion('e', [{ group: 'g', muscle: 'm', mapping: sineMap(0, 1, 0, 1) }])],
      });
    expect(segmentPath(renderSVG(mk(true), { e: 1 }), 's')!.attrs.d).toBe('M0 0L10 0');
    expect(segmentPath(renderSVG(mk(false), { e: 1 }), 's')!.attrs.d).toBe('M0 10L10 10');
  });

  it('a static segment with an alpha mapping keeps its shape but still fades with its muscle', () => {
    const f = face({
      muscleGroups: [group('g', [{ id: 'm', type: 'line', points: [P(0, 0), P(0, 10)] }])],
      features: [
        feature(
          [
            segment('s', 'line', [P(0, 0), P(10, 0)], {
              muscles: [addMuscle('g', 'm')],
              alphaMapping: { group: 'g', muscle: 'm', mapping: sineMap(0, 1, 0, 1) },
            }),
          ],
          { static: true },
        ),
      ],
      emotions: [emotion('e', [{ group: 'g', muscle: 'm', mapping: sineMap(0, 1, 0, 1) }])],
    });
    expect(segmentPath(renderSVG(f, {}), 's')).toBeUndefined(); // opacity 0: not drawn
    const half = segmentPath(renderSVG(f, { e: 0.5 }), 's')!;
    expect(half.attrs.d).toBe('M0 0L10 0');
    expect(Number(half.attrs.opacity)).toBeCloseTo(evaluate(f, { e: 0.5 }).segments.s!.opacity, 3);
  });
});

describe('renderSVG: colours and themes', () => {
  const f = testFace();

  it("'resolved' (default) writes #rrggbb; the theme option supplies themed values", () => {
    expect(renderSVG(f, {})).toContain('fill="#f1c27d"');
    const svg = renderSVG(f, {}, { theme: { skin: '#E0AC69', eyes: 'rgb(10, 20, 30)' } });
    expect(svg).toContain('fill="#e0ac69"');
    expect(svg).toContain('fill="rgb(10, 20, 30)"');
    expect(svg).not.toContain('#f1c27d');
  });

  it("'css' writes themed colours as custom properties in style, others as attributes", () => {
    const svg = renderSVG(f, {}, { colorMode: 'css' });
    expect(svg).toContain('style="fill:var(--grimace-skin, #f1c27d)"');
    expect(svg).toContain('style="fill:var(--grimace-eyes, #3a7bd5)"');
    expect(svg).toContain('fill="#ffffff"');
    expect(renderSVG(f, {}, { colorMode: 'css', theme: { skin: 'peru' } })).toContain(
      'style="fill:var(--grimace-skin, peru)"',
    );
  });
});

describe('renderSVG: escaping and unsafe input', () => {
  it('theme values outside the safe colour grammar never reach the output', () => {
    const warnings: string[] = [];
    const svg = renderSVG(
      testFace(),
      {},
      {
        theme: { skin: 'red" onload="alert(1)', eyes: 'url(javascript:x)', 'x"><script>': '#fff' },
        onWarning: (m) => warnings.push(m),
      },
    );
    expect(svg).not.toMatch(/onload|javascript|<script/);
    expect(svg).toContain('fill="#f1c27d"');
    expect(warnings).toHaveLength(3);
  });

  it('ids, titles and URLs are XML-escaped', () => {
    const g = face({
      features: [feature([segment('a"b<c>&\'d', 'line', [P(0, 0), P(1, 0)])])],
      overlays: [overlay('o"<x>', 'hair.png?a=1&b="2"')],
    });
    const svg = renderSVG(g, {}, { title: '</title><script>alert(1)</script>' });
    expect(svg).toContain('data-segment="a&quot;b&lt;c&gt;&amp;&apos;d"');
    expect(svg).toContain('<title>&lt;/title&gt;&lt;script&gt;alert(1)&lt;/script&gt;</title>');
    expect(svg).toContain('href="hair.png?a=1&amp;b=&quot;2&quot;"');
    expect(svg).not.toContain('<script');
    expect(elements(svg, 'path')[0]!.attrs['data-segment']).toBe('a&quot;b&lt;c&gt;&amp;&apos;d');
  });

  it('unsafe overlay URLs are not drawn and are reported', () => {
    const bad = [
      'javascript:alert(1)',
      'data:text/html,<script>alert(1)</script>',
      ' javascript:alert(1)',
      'java\tscript:x',
      'vbscript:x',
      'file:///etc/passwd',
      'data:image/svg+xml\\x',
      '',
    ];
    const warnings: string[] = [];
    const svg = renderSVG(
      face({ overlays: bad.map((u, i) => overlay(`o${i}`, u)) }),
      {},
      { onWarning: (m) => warnings.push(m) },
    );
    expect(svg).not.toContain('<image');
    expect(warnings).toHaveLength(bad.length);
  });

  it('overlays: allowed URLs, resolved against baseUrl, .svg added when the extension is missing, on top of the features', () => {
    const g = face({
      features: [feature([segment('s', 'line', [P(0, 0), P(1, 0)])], { zindex: 99 })],
      overlays: [
        overlay('a', 'hairdo', {
          baseUrl: 'https://example.com/faces/features.xml',
          x: -239,
          y: -87,
          scale: 0.93,
          alpha: 0.5,
        }),
        overlay('b', 'img/hair.png', {
          baseUrl: 'facedata/face.xml',
          width: 100,
          height: 50,
          tint: rgb(0x5a3825, 'hair'),
        }),
        overlay('c', 'data:image/png;base64,AAAA'),
        overlay('d', 'http://example.com/x.webp'),
      ],
    });
    const svg = renderSVG(g, {}, { idPrefix: 'g' });
    const imgs = elements(svg, 'image');
    expect(imgs.map((i) => i.attrs.href)).toEqual([
      'https://example.com/faces/hairdo.svg',
      'facedata/img/hair.png',
      'data:image/png;base64,AAAA',
      'http://example.com/x.webp',
    ]);
    expect(imgs[0]!.attrs).toMatchObject({ transform: 'translate(-239,-87) scale(0.93)', opacity: '0.5' });
    expect(imgs[1]!.attrs).toMatchObject({ width: '100', height: '50', filter: 'url(#g-tint-0)' });
    expect(svg).toContain('<filter id="g-tint-0"');
    expect(svg).toContain('<feFlood flood-color="#5a3825"');
    expect(renderSVG(g, {}, { colorMode: 'css' })).toContain(
      '<feFlood style="flood-color:var(--grimace-hair, #5a3825)"',
    );
    expect(svg.indexOf('<image')).toBeGreaterThan(svg.indexOf('data-segment="s"'));
    // Overlays with a known size count in the bounds.
    expect(faceBounds(g).y + faceBounds(g).height).toBeGreaterThan(50);
  });
});

describe('renderSVG: debug', () => {
  const f = testFace();
  it('muscles, tension dots and nodes only with debug; visible groups always', () => {
    expect(renderSVG(f, {})).not.toContain('grimace-muscle-group');
    const svg = renderSVG(f, { look: 1 }, { debug: true });
    expect(svg).toContain(
      '<g class="grimace-muscle-group" data-group="feature" stroke="#00aaff" stroke-width="1.5" stroke-linecap="round" stroke-linejoin="round" opacity="0.8">',
    );
    expect(svg).toContain('<path data-muscle="m_iris" fill="none" d="M0 0L8 0"/>');
    expect(svg).toMatch(/<circle [^>]*transform="translate\(8,0\)"\/>/);
    expect(svg).toContain('class="grimace-nodes"');
    const visible = testFace({
      muscleGroups: [
        group(
          'feature',
          [
            { id: 'm_lid', type: 'line', points: [P(0, 0), P(0, 12)] },
            { id: 'm_iris', type: 'line', points: [P(0, 0), P(8, 0)] },
            { id: 'm_mouth', type: 'line', points: [P(0, 0), P(0, -20)] },
            { id: 'm_brow', type: 'line', points: [P(0, 0), P(0, -10)] },
          ],
          { visible: true },
        ),
      ],
    });
    const v = renderSVG(visible, {});
    expect(v).toContain('grimace-muscle-group');
    expect(v).not.toContain('grimace-nodes');
  });
});

describe('theme values', () => {
  it('a word that is not a CSS colour, and a slot the face does not have, are left out and reported', async () => {
    const lib = await import('../../src/index.js');
    const warnings: string[] = [];
    const svg = lib.renderSVG(
      lib.getDefaultFace(),
      {},
      { idPrefix: 'g', theme: { iris: 'notacolor', bogus: '#fff', skin: 'Tan' }, onWarning: (m) => warnings.push(m) },
    );
    expect(svg).not.toContain('notacolor');
    expect(svg).toContain('tan'); // a colour keyword, any case
    expect(warnings).toEqual([
      'theme: ignoring "bogus": the face has no such slot (it has line, skin, iris, hair)',
      'theme: ignoring the value of "iris": not a plain CSS colour (#hex, rgb(), hsl() or a colour name)',
    ]);
  });
});
