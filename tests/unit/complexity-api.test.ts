// Every public function that takes a string takes time linear in its
// length, for inputs built to hurt: long runs of one character (spaces, ':', '=', '%', digits,
// '.', 'e', '/', '#', …), long names, many entries, unclosed constructs. For each, the time at
// ×64 of a base size is compared with ×8 (CPU time, the best of interleaved rounds,
// helpers/complexity.ts; objects with many entries: operations counted through a proxy):
// linear work gives about 8, quadratic about 64; the limit is 8 × 3.5 = 28.
//
// It catches what it is for: before the emotion-syntax fix, parseEmotions(' '.repeat(80000))
// took seconds (a `\s*([:=])\s*` regex); that parser, put back in a scratch copy, fails here
// (ratio about 60). Each case runs well under a second.
import { describe, expect, it } from 'vitest';
import { formatEmotions, parseEmotions } from '../../src/facedata/emotion-syntax.js';
import { describeEmotions, parseExaggeration, parseFadeTime, parseMood } from '../../src/element/emotions-attr.js';
import { hasExtension, isAllowedImageUrl, overlaySource, resolveUrl } from '../../src/render/url.js';
import { escapeXml } from '../../src/render/svg-string.js';
import { isSafeCssColor } from '../../src/render/color.js';
import { applyUrlPrefix } from '../../src/facedata/load.js';
import { emotionValues, evaluate, parseFacedata, renderSVG } from '../../src/index.js';
import { LIMIT, counted, growth, runOf } from './helpers/complexity.js';
import { testFace } from './render-helpers.js';

type Case = readonly [label: string, make: (n: number) => string, base: number];

/** The runs of one character every text function here is tried on. */
const RUNS = [' ', ':', '=', '%', '0', '.', 'e', '/', '#', 'a'];
const runs = (base: number, prefix = '', suffix = ''): Case[] =>
  RUNS.map((c) => [`${prefix}${JSON.stringify(c)}×n${suffix}`, runOf(c, prefix, suffix), base]);

/** n characters of entries "e0:0.5 e1:0.5 …" (distinct names, so nothing stops early) with `sep` between. */
const entries =
  (sep: string, value = '0.5') =>
  (n: number): string => {
    const out: string[] = [];
    for (let i = 0, len = 0; len < n; i++) {
      const e = `e${i}:${value}`;
      out.push(e);
      len += e.length + sep.length;
    }
    return out.join(sep);
  };

/** The cases whose ×64 / ×8 ratio is not under the limit, described. */
function superlinear(run: (input: string) => unknown, cases: readonly Case[]): string[] {
  const slow: string[] = [];
  for (const [label, make, base] of cases) {
    const g = growth(make, run, base);
    if (process.env.COMPLEXITY_LOG)
      console.log(`${label}: ${g.times.map((t) => t.toFixed(3)).join(' / ')} ms, ratio ${g.ratio.toFixed(1)}`);
    if (!(g.ratio < LIMIT))
      slow.push(
        `${label}: ×8 ${g.times[1]!.toFixed(3)} ms, ×64 ${g.times[2]!.toFixed(3)} ms (ratio ${g.ratio.toFixed(1)})`,
      );
  }
  return slow;
}
const expectLinear = (run: (input: string) => unknown, cases: readonly Case[]): void =>
  expect(superlinear(run, cases)).toEqual([]);

// ×64: 64,000 characters (128 KB): large enough to show quadratic work, small enough to stay in
// the caches, whose edge otherwise makes even linear work look up to twice as slow per character.
const B = 1000;

describe('the emotion set text (parseEmotions, formatEmotions, describeEmotions)', () => {
  it('parseEmotions', () => {
    expectLinear(parseEmotions, [
      ...runs(B),
      ...runs(B, 'joy'), // a name, then a long run: "joy::::…", "joy    …"
      ...runs(B, 'joy:'), // an unclosed value: "joy:0000…", "joy:....", "joy:eeee…"
      ['"1e"×n', runOf('1e', 'joy:'), B],
      ['"a:"×n (one long token)', runOf('a:'), B],
      ['a long name', runOf('a', '', ':0.5'), B],
      ['a long number', runOf('5', 'joy:0.'), B],
      ['a long percentage', runOf('5', 'joy:0.', '%'), B],
      ['many entries, ","', entries(','), B],
      ['many entries, ";"', entries(';'), B],
    ]);
  });

  // Building the text with += and reading its last character back flattened it at every run of
  // whitespace (quadratic: 100,000 characters took seconds); this keeps that from coming back.
  it('parseEmotions: entries separated by whitespace', () => {
    expectLinear(parseEmotions, [
      // At ×64 of 2000: where the copying shows (below about 30,000 characters it hardly does).
      ['many entries, " "', entries(' '), 2 * B],
      ['" :"×n', runOf(' :'), 2 * B],
    ]);
  });

  // A set's entries are counted, not timed: what matters is the work these functions do on the
  // set, and V8 lists the keys of an object of over about 1,000 properties in n log n.
  it('formatEmotions and describeEmotions: the work on a set grows linearly with its entries (counted through a proxy)', () => {
    const sets: [string, (i: number) => [string, number]][] = [
      ['many entries', (i) => [`e${i}`, 0.5]],
      ['many side keys at 0', (i) => [`e${i}.left`, 0]],
    ];
    for (const f of [formatEmotions, describeEmotions]) {
      for (const [label, entry] of sets) {
        const work = (n: number): number => {
          const { proxy, count } = counted(Object.fromEntries(Array.from({ length: n }, (_, i) => entry(i))));
          f(proxy);
          return count();
        };
        const at8 = work((8 * B) / 8),
          at64 = work((64 * B) / 8);
        expect(at64 / at8, `${f.name}, ${label}: ${at8} operations at ×8, ${at64} at ×64`).toBeLessThan(LIMIT);
      }
      const longName = (n: number): string => 'a'.repeat(n);
      expect(
        superlinear((name) => f({ [name]: 0.5 }), [['a long name', longName, B]]),
        f.name,
      ).toEqual([]);
    }
  });
});

describe("the element's other attribute texts (parseFadeTime, parseMood, parseExaggeration)", () => {
  const numbers: Case[] = [
    ...runs(B),
    ...runs(B, '0.5'),
    ...runs(B, '', 'ms'),
    ['a long number', runOf('5', '0.'), B],
    ['a long exponent', runOf('9', '1e'), B],
    ['"ms"×n', runOf('ms'), B],
    ['lines', runOf('1\n'), B],
    ['spaces inside', runOf(' ', '1', '1'), B],
  ];
  it('parseFadeTime', () => expectLinear(parseFadeTime, numbers));
  it('parseExaggeration', () => expectLinear(parseExaggeration, numbers));
  it('parseMood', () =>
    expectLinear(parseMood, [...numbers, ['many numbers', runOf('0.5 '), B], ['many commas', runOf('0.5,'), B]]));
});

describe('URLs (resolveUrl, overlaySource, isAllowedImageUrl, hasExtension, applyUrlPrefix)', () => {
  const special: Case[] = [
    ['a long scheme', runOf('a', '', ':x'), B],
    ['a scheme-like run', runOf('a+.-'), B],
    ['"../"×n', runOf('../', 'https://faces.example/'), B],
    ['"%2e%2e/"×n', runOf('%2e%2e/', 'https://faces.example/'), B],
    ['a long query', runOf('a=1&', 'hair?'), B],
    ['"?#"×n', runOf('?#', 'hair'), B],
    ['a long path without extension', runOf('dir/', 'https://faces.example/'), B],
  ];
  // The runs after each prefix only where the prefix leads to other code (the checks of a URL with a scheme, of a data: URL).
  const urls: Case[] = [...runs(B), ...special];
  const all: Case[] = [...urls, ...runs(B, 'https://faces.example/'), ...runs(B, 'DATA:image/png;base64,')];
  it('isAllowedImageUrl and hasExtension', () => {
    expectLinear(isAllowedImageUrl, all);
    expectLinear(hasExtension, all);
  });
  it('resolveUrl: long URLs against an absolute and a relative base, and long bases', () => {
    expectLinear((u) => resolveUrl(u, 'https://faces.example/f/features.xml'), all);
    expectLinear((u) => resolveUrl(u, 'faces/f/features.xml?x=1'), urls);
    expectLinear((b) => resolveUrl('hair.png', b), urls);
  });
  it('overlaySource', () => {
    expectLinear((u) => overlaySource(u, 'https://faces.example/f/features.xml'), all);
    expectLinear((b) => overlaySource('hair', b), urls);
  });
  it("applyUrlPrefix (loadFacedata's URLs and urlPrefix)", () => {
    expectLinear((u) => applyUrlPrefix(u, 'https://faces.example/f/'), urls);
    expectLinear((u) => applyUrlPrefix(u, 'faces/'), urls);
    expectLinear((p) => applyUrlPrefix('face.xml', p), urls);
  });
});

describe("renderSVG's string options (title, theme, width, height, idPrefix) and escapeXml", () => {
  const face = testFace();
  const text: Case[] = [
    ...runs(B),
    ['markup', runOf('<&>"\''), B],
    ['controls', runOf('\u0000\u001f\ud800'), B],
    ['pairs', runOf('\u{1F600}'), B],
  ];
  it('escapeXml and the title', () => {
    expectLinear(escapeXml, text);
    expectLinear((title) => renderSVG(face, {}, { title }), text);
  });
  it('theme values (a long value is refused by its length first) and many theme entries', () => {
    expectLinear(isSafeCssColor, [...runs(B), ...runs(B, 'rgb('), ...runs(B, 'rgb(', ')')]);
    expectLinear((v) => renderSVG(face, {}, { theme: { skin: v, hair: v }, onWarning: () => {} }), runs(B, 'rgb('));
    // Many entries: counted through a proxy, as the emotion sets above are.
    const work = (n: number): number => {
      const { proxy, count } = counted(
        Object.fromEntries(Array.from({ length: n }, (_, i) => [`slot-${i}`, i % 2 ? 'red' : `rgb(${i}, 0, 0`])),
      );
      renderSVG(face, {}, { theme: proxy, onWarning: () => {} });
      return count();
    };
    const at8 = work((8 * B) / 16),
      at64 = work((64 * B) / 16);
    expect(at64 / at8, `many theme entries: ${at8} operations at ×8, ${at64} at ×64`).toBeLessThan(LIMIT);
  });
  it('width, height and idPrefix (refused, or written as they are)', () => {
    const cases: Case[] = [
      ...runs(B),
      ['"0"×n, "px"', runOf('0', '', 'px'), B],
      ['a long length', runOf('1', '', 'px'), B],
      ['a long fraction', runOf('5', '1.', 'x'), B],
      ['a long prefix, then a bad character', runOf('a', '', ' '), B],
    ];
    expectLinear((width) => renderSVG(face, {}, { width }), cases);
    expectLinear((height) => renderSVG(face, {}, { height }), cases);
    expectLinear((idPrefix) => renderSVG(face, {}, { idPrefix }), cases);
  });
});

describe('names in an emotion set (evaluate, emotionValues: an unknown name is an error)', () => {
  const face = testFace();
  it('long names', () => {
    expectLinear(
      (name) => emotionValues(face, { [name]: 1 }),
      [
        ...runs(B),
        ...runs(B, 'joy'),
        ['".left"×n', runOf('.left'), B],
        ['a long name.left', runOf('a', '', '.left'), B],
      ],
    );
    // Not "many names": the check stops at the first unknown one, and a set can hold only a few
    // known ones, so what a set of many names costs is Object.keys (V8's, n log n for objects of
    // over about 1,000 properties).
    expectLinear((name) => evaluate(face, { joy: 0.5, 'joy.left': 1, [name]: 1 }), runs(B, 'joy.'));
  });
});

describe('Facedata text (parseFacedata)', () => {
  const doc = (inner: string): string => `<facedata>${inner}</facedata>`;
  const group = (i: number, x = '0', attrs = '') =>
    `<musclegroup id="g${i}" color="0x0" width="1" alpha="1" visible="false"${attrs}><muscle id="m${i}"><spline type="line"><point x="${x}" y="0"/><point x="1" y="0"/></spline></muscle></musclegroup>`;
  const groups =
    (x: string) =>
    (n: number): string =>
      doc(Array.from({ length: Math.ceil(n / 200) }, (_, i) => group(i, x)).join(''));
  it('runs, unclosed constructs, many elements and attributes, long values', () => {
    expectLinear(
      (xml) => parseFacedata([xml]),
      [
        ...runs(B, '<facedata>', '</facedata>'),
        ...runs(B, '<facedata><!--'), // an unclosed comment
        ...runs(B, '<facedata><![CDATA['), // an unclosed CDATA section
        ...runs(B, '<facedata '), // an unclosed start tag
        ...runs(B, '<facedata a="'), // an unclosed attribute value
        ['"<"×n', runOf('<', '<facedata>'), B],
        ['"&"×n', runOf('&', '<facedata>'), B],
        ['"&#"×n', runOf('&#', '<facedata>'), B],
        ['"<!"×n', runOf('<!', '<facedata>'), B],
        ['"<?"×n', runOf('<?', '<facedata>'), B],
        ['"<a>"×n (unclosed elements, within the depth limit at once)', runOf('<a>', '<facedata>'), B],
        ['a long DOCTYPE', runOf('a', '<!DOCTYPE facedata [', ']><facedata/>'), B],
        // Within the reader's limits at ×64 (50,000 elements, 100 attributes, 10,000 characters a value), so it reads them all.
        ['many empty elements', (n) => doc('<x/>'.repeat(Math.ceil(n / 8))), B],
        [
          'many elements of 90 attributes',
          (n) => doc(`<x${Array.from({ length: 90 }, (_, i) => ` a${i}="v"`).join('')}/>`.repeat(Math.ceil(n / 1000))),
          B,
        ],
        ['a long attribute value', (n) => doc(group(0, '0', ` label="${'l'.repeat(n / 16)}"`)), B],
        ['a long expression set', (n) => doc(`<expression id="x" set="${entries(',')(n / 16)}"/>`), B],
        ['many muscle groups', groups('0'), B],
        ['many bad numbers', groups('1e'), B],
      ],
    );
  });
});
