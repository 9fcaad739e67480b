// Injection: nothing in Facedata, nor in the options a page passes to renderSVG, can
// put markup, script or CSS into the SVG. Each rendered document is parsed back with a strict
// XML parser and inspected as a tree: only the renderer's own elements, no event handlers, no
// href but allowed image URLs, no url() but local references, nothing outside the tree.
// (The element's side, aria-label and attributes written in the page, is tested in Chromium:
// tests/browser/state-safety.test.ts.)
import { XMLParser, XMLValidator } from 'fast-xml-parser';
import { describe, expect, it } from 'vitest';
import { FacedataError, formatProblem } from '../../src/facedata/index.js';
import { hasExtension, isAllowedImageUrl, overlaySource, resolveUrl } from '../../src/render/url.js';
import { isSafeCssColor } from '../../src/render/color.js';
import { compileFace, parseFacedata, renderSVG, renderSVGFrame, evaluateFrame, type Face } from '../../src/index.js';
import { wellFormedErrors } from './helpers/libxml2.js';
import {
  definition,
  face as defFace,
  feature,
  fill,
  group,
  emotion,
  overlay,
  P,
  rgb,
  segment,
  sineMap,
  testFace,
} from './render-helpers.js';

// ── Inspecting a rendered document ───────────────────────────────────────────────────────

/** What the renderer writes; anything else in a document is an injection. */
const TAGS = new Set([
  'svg',
  'title',
  'defs',
  'g',
  'path',
  'circle',
  'clipPath',
  'filter',
  'feFlood',
  'feComposite',
  'image',
]);
const ATTRS = new Set([
  'xmlns',
  'viewBox',
  'width',
  'height',
  'class',
  'id',
  'd',
  'fill',
  'stroke',
  'stroke-width',
  'stroke-linecap',
  'stroke-linejoin',
  'stroke-miterlimit',
  'fill-rule',
  'opacity',
  'fill-opacity',
  'stroke-opacity',
  'transform',
  'style',
  'clip-path',
  'filter',
  'href',
  'x',
  'y',
  'r',
  'cx',
  'cy',
  'display',
  'color-interpolation-filters',
  'flood-color',
  'flood-opacity',
  'in',
  'in2',
  'operator',
  'result',
  'k1',
  'k2',
  'k3',
  'k4',
  'data-feature',
  'data-segment',
  'data-fill',
  'data-overlay',
  'data-group',
  'data-muscle',
  'vector-effect',
  'clipPathUnits',
  'data-fallback',
]);
const SAFE_STYLE = /^(?:(?:fill|stroke|flood-color):var\(--grimace-[a-z][a-z0-9-]*, #[0-9a-f]{6}\);?)+$/;

/** The test's own idea of an image URL that cannot run script (independent of src/render/url.ts). */
function safeHref(v: string): boolean {
  if (v === '' || /[\u0000-\u0020\u007f-\u009f\\]/.test(v)) return false;
  const scheme = /^([^/?#]*):/.exec(v)?.[1]?.toLowerCase();
  return (
    scheme === undefined ||
    scheme === 'http' ||
    scheme === 'https' ||
    /^data:image\/(?:png|jpeg|gif|webp|svg\+xml)[;,]/i.test(v)
  );
}

interface Node {
  tag: string;
  attrs: Record<string, string>;
  children: Node[];
  text: string[];
}

/** Parses an SVG document strictly; throws when it is not well-formed or not one <svg>. */
function parseSvg(svg: string): Node {
  const valid = XMLValidator.validate(svg);
  if (valid !== true) throw new Error(`not well-formed: ${valid.err.msg} at ${valid.err.line}:${valid.err.col}`);
  const raw = new XMLParser({
    preserveOrder: true,
    ignoreAttributes: false,
    attributeNamePrefix: '',
    processEntities: true,
    htmlEntities: false,
    parseAttributeValue: false,
    parseTagValue: false,
    trimValues: false,
    commentPropName: '#comment',
    cdataPropName: '#cdata',
  }).parse(svg) as RawNode[];
  const convert = (n: RawNode): Node => {
    const tag = Object.keys(n).find((k) => k !== ':@')!;
    const node: Node = { tag, attrs: (n[':@'] as Record<string, string>) ?? {}, children: [], text: [] };
    for (const c of n[tag] as RawNode[]) {
      const ct = Object.keys(c).find((k) => k !== ':@')!;
      if (ct === '#text') node.text.push(String(c['#text']));
      else node.children.push(convert(c));
    }
    return node;
  };
  const roots = raw.map(convert);
  if (roots.length !== 1 || roots[0]!.tag !== 'svg')
    throw new Error(`expected one <svg> root; got ${roots.map((r) => r.tag).join(', ')}`);
  return roots[0]!;
}
type RawNode = Record<string, unknown>;

function* walk(n: Node): Generator<Node> {
  yield n;
  for (const c of n.children) yield* walk(c);
}

/** Everything unsafe in a rendered document (empty when it is clean). */
function audit(svg: string): string[] {
  const found: string[] = [];
  const root = parseSvg(svg);
  for (const n of walk(root)) {
    if (!TAGS.has(n.tag)) found.push(`element <${n.tag}>`);
    if (n.tag !== 'title' && n.text.some((t) => t.trim() !== '')) found.push(`text in <${n.tag}>: ${n.text.join('')}`);
    for (const [name, value] of Object.entries(n.attrs)) {
      if (/^on/i.test(name)) found.push(`handler ${name} on <${n.tag}>`);
      else if (!ATTRS.has(name)) found.push(`attribute ${name} on <${n.tag}>`);
      // data-fallback: the .png an extensionless overlay URL is retried as; held to the href rules.
      if ((name === 'href' || name === 'data-fallback') && (n.tag !== 'image' || !safeHref(value)))
        found.push(`${name} ${JSON.stringify(value)} on <${n.tag}>`);
      if (name === 'style' && !SAFE_STYLE.test(value)) found.push(`style ${JSON.stringify(value)}`);
      if (name !== 'href' && /url\(\s*(?!#[A-Za-z_][\w-]*\))/i.test(value)) found.push(`url() in ${name}: ${value}`);
      if (name !== 'href' && /javascript:|expression\(|@import/i.test(value))
        found.push(`${name}=${JSON.stringify(value)}`);
    }
  }
  return found;
}

const problemsOf = (f: () => unknown): string[] => {
  try {
    f();
  } catch (e) {
    if (e instanceof FacedataError) return e.errors.map(formatProblem);
    throw e;
  }
  return [];
};

// ── A face to attack: every place a Facedata value reaches the SVG ──────────────────────

interface Holes {
  color?: string;
  segmentId?: string;
  segmentLabel?: string;
  emotionId?: string;
  emotionLabel?: string;
  overlayId?: string;
  url?: string;
  tint?: string;
  groupColor?: string;
}

/** Attribute values are written as given: the tests put entity references in them on purpose. */
function facedata(h: Holes = {}): string {
  return `<facedata>
  <musclegroup id="mouth" color="${h.groupColor ?? '0x336699'}" width="1" alpha="0.5" visible="true">
    <muscle id="smile"><spline type="line"><point x="0" y="0"/><point x="0" y="-10"/></spline></muscle>
  </musclegroup>
  <feature stroked="true" filled="true">
    <fill><draw><beginFill color="${h.color ?? 'skin:0xF1C27D'}" alpha="1"/><drawCircle x="0" y="0" radius="30"/><endFill/></draw></fill>
    <segment id="${h.segmentId ?? 'lip'}" label="${h.segmentLabel ?? 'lip'}" color="${h.color ?? '0x000000'}" width="2" alpha="1">
      <spline type="line"><point x="-20" y="40"/><point x="20" y="40"/></spline>
      <addmuscle group="mouth" muscle="smile" nodenum="1" weight="1"/>
    </segment>
  </feature>
  <emotion id="${h.emotionId ?? 'e1'}" label="${h.emotionLabel ?? 'joy'}">
    <addinfluence group="mouth" muscle="smile"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence>
  </emotion>
  <overlay id="${h.overlayId ?? 'hair'}" url="${h.url ?? 'hair.png'}"${h.tint ? ` tint="${h.tint}"` : ''}/>
</facedata>`;
}

/** Renders every way the package can: resolved and css colours, debug, every emotion at 1. */
function renderings(face: Face, extra: Parameters<typeof renderSVG>[2] = {}): string[] {
  const all = Object.fromEntries(face.emotions.map((e) => [e, 1]));
  return [
    renderSVG(face, {}, extra),
    renderSVG(face, all, { ...extra, debug: true }),
    renderSVG(face, all, { ...extra, colorMode: 'css' }),
  ];
}

describe('the audit itself', () => {
  it('passes a real face and catches what it is meant to', () => {
    for (const svg of renderings(parseFacedata([facedata()]))) expect(audit(svg)).toEqual([]);
    expect(audit('<svg><g onload="x"/></svg>')).toEqual(['handler onload on <g>']);
    expect(audit('<svg><script>alert(1)</script></svg>')).toEqual(['element <script>', 'text in <script>: alert(1)']);
    expect(audit('<svg><path style="fill:url(http://x)"/></svg>')).toEqual([
      'style "fill:url(http://x)"',
      'url() in style: fill:url(http://x)',
    ]);
    expect(audit('<svg><image href="javascript:x"/></svg>')).toEqual(['href "javascript:x" on <image>']);
    expect(() => audit('<svg><g a="1" a="2"/></svg>')).toThrow(/not well-formed/);
  });
});

describe('colours in Facedata', () => {
  const attacks = [
    'red&quot; onload=&quot;alert(1)',
    '0x000000&quot; onload=&quot;alert(1)',
    '0x000000&quot;/&gt;&lt;script&gt;alert(1)&lt;/script&gt;',
    'red',
    'url(javascript:alert(1))',
    '0x00000g',
    '0x0000000',
    '#12',
    'skin:url(x)',
    'skin:0xF1C27D;background:url(x)',
    'skin&quot;:0xF1C27D',
    'x);background:url(x);y:(0x000000',
    'Skin:0x000000',
    'skin-:0x000000)',
    ' expression(alert(1))',
  ];
  it.each(attacks)('color="%s" is refused, located', (color) => {
    for (const holes of [{ color }, { groupColor: color }, { tint: color }]) {
      const found = problemsOf(() => parseFacedata([facedata(holes)]));
      expect(found.length, JSON.stringify(holes)).toBeGreaterThan(0);
      expect(found.every((p) => /^#1:\d+:\d+: /.test(p))).toBe(true);
    }
  });

  it('a theme name is a CSS identifier of lowercase letters, digits and "-": it cannot leave var()', () => {
    const svg = renderings(parseFacedata([facedata({ color: 'a-b-0:0x123456', tint: 'hair:0xABCDEF' })]));
    for (const s of svg) expect(audit(s)).toEqual([]);
    expect(svg[2]).toContain('var(--grimace-a-b-0, #123456)');
  });

  it('a theme name smuggled past the parser (a hand-built face) is dropped, the colour kept', () => {
    const evil = ['x);background:url(http://e/x', 'x, red) } * { color: red', 'x" onload="y', 'X'];
    const g = defFace({
      features: [
        feature(evil.map((t, i) => segment(`s${i}`, 'line', [P(0, 0), P(1, 0)], { color: rgb(0x123456, t) }))),
      ],
    });
    for (const s of renderings(g)) {
      expect(audit(s)).toEqual([]);
      expect(s).not.toMatch(/background|onload|\} \*/);
    }
  });
});

describe('ids and labels', () => {
  const markup = [
    '&lt;script&gt;alert(1)&lt;/script&gt;',
    'a&quot;b',
    'a&apos;b',
    ']]&gt;',
    'x&quot; onload=&quot;alert(1)',
    '&lt;!--',
    '--&gt;',
  ];

  it.each(markup)('ids holding %s are refused, located', (id) => {
    for (const holes of [{ segmentId: id }, { emotionId: id }, { overlayId: id }]) {
      const found = problemsOf(() => parseFacedata([facedata(holes)]));
      expect(
        found.some((p) => /has id .* which is not a name/.test(p)),
        `${JSON.stringify(holes)}: ${found.join('; ')}`,
      ).toBe(true);
    }
  });

  it.each(markup)('labels holding %s are kept as text and never reach the SVG as markup', (label) => {
    const face = parseFacedata([facedata({ segmentLabel: label, emotionLabel: `x${label}` })]);
    const emotion = face.emotions[0]!;
    expect(emotion).toMatch(/^x/);
    for (const s of renderings(face)) expect(audit(s)).toEqual([]);
    // And with that emotion set (its label is the name the API takes).
    expect(audit(renderSVG(face, { [emotion]: 1 }))).toEqual([]);
  });

  it('ids and labels that got past the parser are escaped (hand-built face)', () => {
    const g = defFace({
      features: [
        feature([segment('a"b<c>&\'d]]>', 'line', [P(0, 0), P(1, 0)], { label: '<script>alert(1)</script>' })]),
      ],
      overlays: [overlay('o" onload="alert(1)', 'hair.png')],
    });
    for (const s of renderings(g)) {
      expect(audit(s)).toEqual([]);
      expect(
        parseSvg(s)
          .children.flatMap((c) => [...walk(c)])
          .find((n) => n.attrs['data-segment'])?.attrs['data-segment'],
      ).toBe('a"b<c>&\'d]]>');
    }
  });
});

describe('overlay URLs', () => {
  // As written in the XML attribute (&#9; is a tab, &#10; a newline).
  const refused = [
    'javascript:alert(1)',
    'JaVaScRiPt:alert(1)',
    ' javascript:alert(1)',
    '&#9;javascript:alert(1)',
    '&#10;javascript:alert(1)',
    '&#13;&#10; javascript:alert(1)',
    'java&#9;script:alert(1)',
    'java&#10;script:alert(1)',
    'javascript&#0xA;:alert(1)'.replace('&#0xA;', '&#x0A;'),
    '&#x6A;avascript:alert(1)',
    'vbscript:msgbox(1)',
    'data:text/html,&lt;script&gt;alert(1)&lt;/script&gt;',
    'data:text/html;base64,PHNjcmlwdD5hbGVydCgxKTwvc2NyaXB0Pg==',
    'DATA:text/html,x',
    'data:image/svg',
    'data:application/xml,x',
    'data:,x',
    'file:///etc/passwd',
    'blob:https://example.com/x',
    'ftp://example.com/x.png',
    '\\\\evil.com\\x.png',
    '/\\evil.com/x.png',
    'http://a&#x0;b/x.png',
    '',
  ];
  it.each(refused)('url="%s" is not drawn (reported as a warning)', (url) => {
    let face: Face | undefined;
    const found = problemsOf(() => (face = parseFacedata([facedata({ url })])));
    if (face) {
      const warnings: string[] = [];
      const svgs = renderings(face, { onWarning: (m) => warnings.push(m) });
      for (const s of svgs) {
        expect(audit(s)).toEqual([]);
        expect(s).not.toContain('<image');
      }
      expect(warnings.some((w) => /overlay "hair": overlay URL .* is not allowed/.test(w))).toBe(true);
    } else {
      expect(found.length).toBeGreaterThan(0); // refused by the reader: a bad reference
    }
  });

  const allowed: [string, string, string][] = [
    // [url, the file's URL (base), href drawn]
    ['hair.png', 'https://faces.example/f/features.xml', 'https://faces.example/f/hair.png'],
    ['img/hair', 'https://faces.example/f/features.xml', 'https://faces.example/f/img/hair.svg'],
    ['//cdn.example/hair.png', 'https://faces.example/f/features.xml', 'https://cdn.example/hair.png'],
    ['//cdn.example/hair.png', '', '//cdn.example/hair.png'],
    ['HTTPS://cdn.example/hair.webp', '', 'HTTPS://cdn.example/hair.webp'],
    ['data:image/png;base64,AAAA', 'https://faces.example/f/features.xml', 'data:image/png;base64,AAAA'],
    // The XML reader trims attribute values (as XML normalises their whitespace).
    ['  data:image/png;base64,AAAA ', '', 'data:image/png;base64,AAAA'],
    [
      'data:image/svg+xml,%3Csvg%20onload%3D%22alert(1)%22%2F%3E',
      '',
      'data:image/svg+xml,%3Csvg%20onload%3D%22alert(1)%22%2F%3E',
    ],
    ['hair.png?a=1&amp;b=&quot;2&quot;', '', 'hair.png?a=1&b="2"'],
    // Schemes in any case (a DATA: URL was given an extension, "…AAAA.svg").
    ['DATA:image/png;base64,AAAA', 'https://faces.example/f/features.xml', 'DATA:image/png;base64,AAAA'],
    ['Data:image/svg+xml,%3Csvg%2F%3E', '', 'Data:image/svg+xml,%3Csvg%2F%3E'],
    ['HTTPS://cdn.example/img/hair', 'https://faces.example/f/features.xml', 'HTTPS://cdn.example/img/hair.svg'],
    ['Http://cdn.example/hair.png', '', 'Http://cdn.example/hair.png'],
  ];
  it.each(allowed)('url="%s" (in %s) is drawn as an <image> of %s, escaped', (url, base, href) => {
    const face = parseFacedata([base ? { xml: facedata({ url }), url: base } : facedata({ url })]);
    for (const s of renderings(face)) {
      expect(audit(s)).toEqual([]);
      const images = [...walk(parseSvg(s))].filter((n) => n.tag === 'image');
      expect(images.map((n) => n.attrs.href)).toEqual([href]);
    }
  });

  it("the library's URL check agrees with this test's on every case above", () => {
    const decode = (u: string): string =>
      u
        .replace(/&#x([0-9a-f]+);/gi, (_, h) => String.fromCodePoint(parseInt(h, 16)))
        .replace(/&#(\d+);/g, (_, d) => String.fromCodePoint(Number(d)))
        .replace(/&lt;/g, '<')
        .replace(/&gt;/g, '>')
        .replace(/&quot;/g, '"')
        .replace(/&amp;/g, '&');
    for (const u of refused) expect(isAllowedImageUrl(decode(u)), u).toBe(false);
    for (const u of refused) expect(safeHref(decode(u)), u).toBe(false);
    for (const [, , href] of allowed) expect([isAllowedImageUrl(href), safeHref(href)], href).toEqual([true, true]);
  });

  it('a file URL that is itself hostile cannot make a relative overlay unsafe', () => {
    for (const base of ['javascript:alert(1)//x.xml', 'data:text/html,x/', 'vbscript:x/']) {
      const face = parseFacedata([{ xml: facedata({ url: 'hair.png' }), url: base }]);
      for (const s of renderings(face, { onWarning: () => {} })) {
        expect(audit(s)).toEqual([]);
        expect(s).not.toMatch(/href="(?:javascript|data:text|vbscript)/i);
      }
    }
    expect(overlaySource('x', 'javascript:alert(1)//')).toMatchObject({
      href: expect.not.stringMatching(/^javascript/i),
    });
  });
});

describe('options a page passes to renderSVG', () => {
  const face = (): Face => testFace();

  it('theme values are plain colours only; anything else is dropped and reported', () => {
    const bad = [
      'red; background:url(x)',
      'red;background:url(javascript:alert(1))',
      'url(x)',
      'red" onload="alert(1)',
      'red</style><script>',
      'var(--x)',
      'expression(alert(1))',
      'rgb(1,2,3);x:url(y)',
      'rgb(1,2,3)) url(x',
      'red\\;x',
      '#fff;',
      'red !important',
      'a'.repeat(101),
      '/* */red',
    ];
    for (const value of bad) {
      const warnings: string[] = [];
      const svgs = renderings(face(), {
        theme: { skin: value, hair: value, iris: value, line: value },
        onWarning: (m) => warnings.push(m),
      });
      for (const s of svgs) {
        expect(audit(s), value).toEqual([]);
        expect(s).not.toMatch(/background|onload|<script|!important|expression/);
      }
      expect(warnings.length, value).toBeGreaterThan(0);
      expect(isSafeCssColor(value)).toBe(false);
    }
  });

  it('theme names are checked too, and good values are written lowercased', () => {
    const warnings: string[] = [];
    const svg = renderSVG(
      face(),
      {},
      {
        theme: { 'skin" onload="x': '#fff', 'x;y': 'red', SKIN: 'red', skin: 'RGB(1, 2, 3)' },
        onWarning: (m) => warnings.push(m),
      },
    );
    expect(audit(svg)).toEqual([]);
    expect(warnings).toHaveLength(3);
    expect(svg).toContain('rgb(1, 2, 3)');
  });

  it('title, width and height are escaped or refused; idPrefix is checked', () => {
    const svg = renderSVG(
      face(),
      {},
      { title: '</title><script>alert(1)</script><title>', width: '300px', height: 200 },
    );
    expect(audit(svg)).toEqual([]);
    // Parsed back, the title is one text node (its markup was escaped), with no elements in it.
    expect(parseSvg(svg).children[0]).toMatchObject({
      tag: 'title',
      children: [],
      text: ['</title><script>alert(1)</script><title>'],
    });
    for (const width of ['300px" onload="x', '1e3', 'calc(1px)', '-1', 'Infinity', NaN, -1, Infinity]) {
      expect(() => renderSVG(face(), {}, { width: width as string })).toThrow(TypeError);
    }
    for (const idPrefix of ['x" onload="y', '1x', 'a b', '', 'a)url(b']) {
      expect(() => renderSVG(face(), {}, { idPrefix })).toThrow(TypeError);
    }
  });
});

describe('numbers', () => {
  it('are decimal, finite and bounded: anything else is a located problem, never text in the SVG', () => {
    for (const n of [
      '1&quot; onload=&quot;x',
      '1e999',
      'NaN',
      'Infinity',
      '0x10',
      '1,5',
      '1 2',
      '1e7',
      '--1',
      '1)url(x',
    ]) {
      const xml = facedata().replace('<point x="-20" y="40"/>', `<point x="${n}" y="40"/>`);
      const found = problemsOf(() => parseFacedata([xml]));
      expect(found, n).toEqual([
        expect.stringMatching(/^#1:\d+:\d+: <point> attribute x=.* (?:is not a number|is out of range)/),
      ]);
    }
  });
});

describe('schemes in any case', () => {
  it('data: in any case needs no extension and is never given one', () => {
    for (const url of [
      'DATA:image/png;base64,AAAA',
      'Data:image/png;base64,AAAA',
      'dAtA:image/jpeg;base64,AAAA',
      'data:image/png;base64,AAAA',
    ]) {
      expect(hasExtension(url), url).toBe(true);
      expect(overlaySource(url), url).toEqual({ href: url });
      expect(overlaySource(url, 'https://faces.example/f/features.xml'), url).toEqual({ href: url });
      expect(resolveUrl(url, 'https://faces.example/f/'), url).toBe(url);
    }
  });

  it('http: and https: in any case are absolute, allowed, and get an extension like lowercase ones', () => {
    for (const scheme of ['https', 'HTTPS', 'Https', 'http', 'HTTP']) {
      expect(isAllowedImageUrl(`${scheme}://cdn.example/hair`)).toBe(true);
      expect(resolveUrl(`${scheme}://cdn.example/hair.png`, 'https://faces.example/f/')).toBe(
        `${scheme}://cdn.example/hair.png`,
      );
      expect(overlaySource(`${scheme}://cdn.example/img/hair?v=1`)).toEqual({
        href: `${scheme}://cdn.example/img/hair.svg?v=1`,
        fallback: `${scheme}://cdn.example/img/hair.png?v=1`,
      });
    }
  });

  it('data: URLs that are not images stay refused in any case', () => {
    for (const url of ['DATA:text/html,x', 'Data:image/svg,x', 'DATA:,x', 'JAVASCRIPT:alert(1)']) {
      expect(isAllowedImageUrl(url), url).toBe(false);
      expect(overlaySource(url)).toHaveProperty('error');
    }
  });
});

// ── Control characters ────────────────────────────────────────────────────────

// XML 1.0's Char production: tab, newline, carriage return, U+0020–U+D7FF, U+E000–U+FFFD, and
// U+10000 and above (a surrogate pair). fast-xml-parser's validator does not check it.
const NOT_XML_CHAR = /[^\t\n\r\u0020-\ud7ff\ue000-\ufffd\u{10000}-\u{10ffff}]/u;
/** Throws unless the document is well-formed XML: fast-xml-parser's validator, the Char production, and libxml2. */
function wellFormed(svg: string): void {
  const valid = XMLValidator.validate(svg);
  if (valid !== true) throw new Error(`not well-formed: ${valid.err.msg}`);
  const bad = NOT_XML_CHAR.exec(svg);
  if (bad)
    throw new Error(
      `not well-formed: U+${bad[0].codePointAt(0)!.toString(16).padStart(4, '0')} at ${bad.index}: ${JSON.stringify(svg.slice(Math.max(0, bad.index - 30), bad.index + 10))}`,
    );
  const errors = wellFormedErrors(svg, 'render.svg');
  if (errors) throw new Error(`not well-formed (libxml2): ${errors}`);
}

/** Every character an XML document cannot hold, and the other controls (DEL, C1). */
const CONTROLS = [
  '\u0000',
  '\u0001',
  '\u0008',
  '\u000b',
  '\u000c',
  '\u000e',
  '\u001b',
  '\u001f',
  '\u007f',
  '\u0080',
  '\u0085',
  '\u009f',
  '\udfff',
  '\ud800',
  '\ufffe',
  '\uffff',
]; // the surrogates: low, then high, so they are no pair
const nasty = (s: string): string => `${s}${CONTROLS.join('')}\t\n\r${s}`;

describe('control characters never make the SVG malformed', () => {
  it('the check itself catches what the validator lets through', () => {
    expect(XMLValidator.validate('<svg><title>a\u0000b</title></svg>')).toBe(true); // why the Char check is needed
    expect(() => wellFormed('<svg><title>a\u0000b</title></svg>')).toThrow(/U\+0000/);
    expect(() => wellFormed('<svg a="\ud800"/>')).toThrow(/U\+d800/);
    expect(() => wellFormed('<svg><title>a\u{1F600}\t\n</title></svg>')).not.toThrow();
  });

  it('renderSVG(face, {}, { title: "a\\u0000b" }) is well-formed: a title is text, what XML cannot hold is dropped', () => {
    const svg = renderSVG(testFace(), {}, { title: 'a\u0000b' });
    wellFormed(svg);
    expect(svg).toContain('<title>ab</title>');
    // Tab, newline, carriage return and characters beyond U+FFFF (a surrogate pair) stay.
    const all = renderSVG(testFace(), {}, { title: nasty('x<&>\u{1F600}') });
    wellFormed(all);
    expect(parseSvg(all).children[0]!.text.join('')).toBe('x<&>\u{1F600}\t\n\nx<&>\u{1F600}'); // the parser normalises \r\n to \n
  });

  // Ids are names, written as attributes: a hand-built definition with one is refused (a cleaned id would name something else).
  const withIds = (id: string) =>
    definition({
      muscleGroups: [group(`g${id}`, [{ id: `m${id}`, type: 'line', points: [P(0, 0), P(0, 10)] }])],
    });
  it.each(CONTROLS.concat(['\t', '\n', '\r']).map((c) => [JSON.stringify(c), c]))(
    'an id holding %s is refused by compileFace',
    (_shown, c) => {
      const cases: [string, () => unknown][] = [
        ['muscleGroups[0].id', () => compileFace(withIds(c))],
        [
          'features[0].segments[0].id',
          () => defFace({ features: [feature([segment(`s${c}`, 'line', [P(0, 0), P(1, 0)])])] }),
        ],
        ['overlays[0].id', () => defFace({ overlays: [overlay(`o${c}`, 'hair.png')] })],
        ['emotions[0].label', () => defFace({ emotions: [emotion(`joy${c}`, [])] })],
      ];
      for (const [path, build] of cases)
        expect(build, path).toThrow(
          new RegExp(
            `^compileFace\\(definition\\): definition\\.${path.replace(/[.[\]]/g, '\\$&')} must be a non-empty name without control characters`,
          ),
        );
    },
  );

  it('a hand-built face full of them, everywhere else a string can go, renders well-formed in every way', () => {
    const c = nasty('');
    const face = defFace({
      files: [`file${c}`],
      muscleGroups: [
        group('g', [{ id: 'm', type: 'line', points: [P(0, 0, `node${c}`), P(0, 10)] }], {
          visible: true,
          color: rgb(0x00ff00, `theme${c}`),
        }),
      ],
      features: [
        feature(
          [
            segment('s', 'line', [P(0, 0, `node${c}`), P(10, 0)], {
              label: `label${c}`,
              color: rgb(0x123456, `x${c}`),
              muscles: [{ group: 'g', muscle: 'm', weight: 1 }],
            }),
            segment('t', 'line', [P(10, 0), P(10, 10)], { color: rgb(0x111111, 'iris') }),
          ],
          {
            filled: true,
            mirrored: true,
            fills: [
              fill([
                { op: 'beginFill', color: rgb(0xabcdef, `skin${c}`), alpha: 1 },
                { op: 'drawCircle', x: 0, y: 0, radius: 5 },
              ]),
            ],
          },
        ),
      ],
      emotions: [{ ...emotion('joy', [{ group: 'g', muscle: 'm', mapping: sineMap(0, 1, 0, 1) }]), id: `e${c}` }],
      overlays: [
        overlay('o1', `hair${c}.png`),
        overlay('o2', `data:image/png;base64,AA${c}AA`),
        overlay('o3', 'hair.png', { baseUrl: `https://faces.example/${c}/features.xml` }),
        overlay('o4', 'hair.png', { baseUrl: `faces${c}/features.xml`, tint: rgb(0x808080, `tint${c}`) }),
        overlay('o5', `hair\ud83d.png`), // a lone high surrogate
      ],
    });
    const warnings: string[] = [];
    const options = {
      title: `t${c}`,
      theme: { skin: `#fff${c}`, hair: `rgb(1,${c}2,3)`, [`line${c}`]: '#000', iris: '#ABCDEF' },
      onWarning: (m: string) => warnings.push(m),
    };
    const svgs = [
      ...renderings(face, options),
      renderSVGFrame(face, evaluateFrame(face, { joy: 1, 'joy.left': 0.2 }), {
        ...options,
        colorMode: 'css',
        debug: true,
      }),
    ];
    for (const svg of svgs) {
      wellFormed(svg);
      expect(audit(svg), svg).toEqual([]);
      expect(NOT_XML_CHAR.test(svg) || /[\u007f-\u009f]/.test(svg)).toBe(false);
    }
    // Overlay URLs are refused (reported, not drawn), never cleaned: o3 resolves through new URL, which percent-encodes.
    const drawn = [...walk(parseSvg(svgs[0]!))].filter((n) => n.tag === 'image').map((n) => n.attrs['data-overlay']);
    expect(drawn).not.toContain('o1');
    expect(drawn).not.toContain('o2');
    expect(drawn).not.toContain('o4');
    expect(drawn).not.toContain('o5');
    for (const id of ['o1', 'o2', 'o4', 'o5'])
      expect(
        warnings.some((w) => w.startsWith(`overlay "${id}": overlay URL`)),
        id,
      ).toBe(true);
    // Theme values and names are refused (reported and left out); plain whitespace in rgb() is fine.
    expect(new Set(warnings.filter((w) => w.startsWith('theme: ignoring'))).size).toBe(3);
    expect(svgs[0]).toContain('stroke="#abcdef"');
    // Plain whitespace in rgb() is kept (as the CSS it is).
    const spaced = renderSVG(face, {}, { theme: { iris: 'RGB(1,\t2,\n3)' } });
    wellFormed(spaced);
    expect(spaced).toContain('stroke="rgb(1,\t2,\n3)"');
  });

  it('even an id changed after compiling (past every check) cannot break the document: escapeXml drops what XML cannot hold', () => {
    const face = testFace();
    (face.segments[0] as { id: string }).id = nasty('head');
    const svg = renderSVG(face, {}, { debug: true });
    wellFormed(svg);
  });

  it('idPrefix is a name: refused, with its control characters', () => {
    for (const idPrefix of CONTROLS.concat('\t').map((c) => `g${c}`))
      expect(() => renderSVG(testFace(), {}, { idPrefix })).toThrow(TypeError);
  });

  it('the theme grammar takes no whitespace but space, tab, newline, carriage return', () => {
    for (const w of ['\u000b', '\u000c', '\u00a0', '\u2028', '\ufeff', '\u0000'])
      expect(isSafeCssColor(`rgb(1,${w}2,3)`), JSON.stringify(w)).toBe(false);
    for (const w of [' ', '\t', '\n', '\r']) expect(isSafeCssColor(`rgb(1,${w}2,3)`), JSON.stringify(w)).toBe(true);
  });

  it('overlay URLs with lone surrogates or U+FFFE/U+FFFF are refused; a surrogate pair is fine', () => {
    for (const u of ['a\ud800.png', 'a\udc00.png', 'a\ufffe.png', 'a\uffff.png', 'https://x/\ud83d'])
      expect(isAllowedImageUrl(u), JSON.stringify(u)).toBe(false);
    expect(isAllowedImageUrl('https://x/\u{1F600}.png')).toBe(true);
  });
});
