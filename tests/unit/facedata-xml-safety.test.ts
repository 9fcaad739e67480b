// Hostile XML (issue 6): entities, external DTDs, deep nesting, huge values and files.
import { readFileSync } from 'node:fs';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { FacedataError, formatProblem, LIMITS, readFacedata } from '../../src/facedata/index.js';

function problems(xml: string): string[] {
  try {
    readFacedata([xml]);
  } catch (e) {
    if (e instanceof FacedataError) return e.errors.map(formatProblem);
    throw e;
  }
  return [];
}

/** Reads and reports how long it took, so tests can demand a quick rejection. */
function timed(xml: string): { problems: string[]; ms: number } {
  const start = performance.now();
  const result = problems(xml);
  return { problems: result, ms: performance.now() - start };
}

const label = (value: string): string => `<facedata><emotion id="e" label="${value}"/></facedata>`;
const ENTITY_MESSAGE = '<!ENTITY> declarations are not allowed: grimace-face expands no entities beyond &amp; &lt; &gt; &quot; &apos;';

describe('entities', () => {
  it('decodes the five predefined entities and character references, once', () => {
    const face = readFacedata([label('a &amp; b &lt;c&gt; &quot;d&quot; &apos;e&apos; &#38; &#x41;&#x1F600; &amp;lt;')]);
    expect(face.emotions[0]?.label).toBe('a & b <c> "d" \'e\' & A\u{1F600} &lt;');
  });

  it('rejects any other entity, a bare &, a bad character reference and a raw <', () => {
    expect(problems(label('&nbsp;'))).toEqual([
      '#1:1:11: <emotion> attribute label: uses the entity &nbsp;, which grimace-face does not expand (only &amp; &lt; &gt; &quot; &apos; and character references)',
    ]);
    expect(problems(label('&constructor;'))[0]).toMatch(/uses the entity &constructor;, which grimace-face does not expand/);
    expect(problems(label('fish & chips'))).toEqual(['#1:1:11: <emotion> attribute label: has an "&" that starts no reference (write &amp;)']);
    expect(problems(label('&#0;'))).toEqual(['#1:1:11: <emotion> attribute label: &#0; is not a character XML allows']);
    expect(problems(label('a<b'))).toEqual(['#1:1:11: <emotion> attribute label: "<" is not allowed in an attribute value (write &lt;)']);
  });

  it('rejects billion laughs quickly, at the first entity declaration', () => {
    const { problems: found, ms } = timed(readFileSync('tests/fixtures/invalid/billion-laughs.xml', 'utf8'));
    expect(found).toEqual([`#1:3:3: ${ENTITY_MESSAGE}`]);
    expect(ms).toBeLessThan(100);
  });

  it('rejects external and parameter entities', () => {
    expect(problems(readFileSync('tests/fixtures/invalid/external-entity.xml', 'utf8'))).toEqual([`#1:3:3: ${ENTITY_MESSAGE}`]);
    expect(problems('<!DOCTYPE facedata [\n <!ENTITY % ext SYSTEM "http://example.com/evil.dtd"> %ext;\n]>\n<facedata/>')).toEqual([
      `#1:2:2: ${ENTITY_MESSAGE}`,
    ]);
  });
});

describe('DOCTYPE', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('is allowed and ignored, external or internal, and nothing is fetched', () => {
    const fetch = vi.fn(() => Promise.reject(new Error('no network in tests')));
    vi.stubGlobal('fetch', fetch);
    const docs = [
      '<!DOCTYPE facedata SYSTEM "file:///etc/passwd">\n<facedata><feature/></facedata>',
      '<!DOCTYPE facedata PUBLIC "-//x//EN" "http://example.com/facedata.dtd">\n<facedata><feature/></facedata>',
      // An internal subset without entities.
      '<!DOCTYPE facedata [\n  <!-- no entities here -->\n  <!ELEMENT facedata ANY>\n  <!ATTLIST feature zindex CDATA "1">\n]>\n<facedata><feature/></facedata>',
    ];
    for (const xml of docs) {
      // The ATTLIST default is not applied: grimace-face does not read DTDs.
      expect(readFacedata([xml]).features.map((f) => f.zindex)).toEqual([0]);
    }
    expect(fetch).not.toHaveBeenCalled();
  });

  it('does not mistake <!ENTITY in a comment of the document for a declaration', () => {
    expect(problems('<facedata>\n  <!-- <!ENTITY x "y"> -->\n</facedata>')).toEqual([]);
  });
});

describe('limits', () => {
  it('rejects nesting deeper than the limit, at the element that goes too deep', () => {
    const nested = (depth: number): string =>
      ['<facedata>', ...Array.from({ length: depth - 1 }, () => '<x>'), ...Array.from({ length: depth - 1 }, () => '</x>'), '</facedata>'].join('\n');
    expect(LIMITS.depth).toBe(32);
    // At the limit the file is read (and its unknown element reported) ...
    expect(problems(nested(32))).toEqual(['#1:2:1: <x> is not a Facedata element']);
    // ... one deeper is refused before parsing.
    expect(problems(nested(33))).toEqual(['#1:33:1: is nested 33 deep; the limit is 32']);
  });

  it('rejects a million levels quickly', () => {
    const { problems: found, ms } = timed('<x>'.repeat(1_000_000));
    expect(found).toEqual(['#1:1:97: is nested 33 deep; the limit is 32']);
    expect(ms).toBeLessThan(500);
  });

  it('rejects a huge attribute value', () => {
    expect(problems(label('x'.repeat(10_000)))).toEqual([]);
    expect(problems(label('x'.repeat(10_001)))).toEqual(['#1:1:11: <emotion> attribute label is 10001 characters long; the limit is 10000']);
  });

  it('rejects a huge file without parsing it', () => {
    const { problems: found, ms } = timed(`<facedata>${' '.repeat(5_000_000)}</facedata>`);
    expect(found).toEqual(['#1: is 5000021 characters long; the limit is 5000000']);
    expect(ms).toBeLessThan(100);
  });

  it('rejects too many elements, at the first one over the limit', () => {
    const many = (n: number): string => `<facedata>${'<feature/>'.repeat(n)}</facedata>`;
    expect(readFacedata([many(49_999)]).features).toHaveLength(49_999);
    // <facedata> is element 1, so feature number 50000 is element 50001, at column 11 + 49999·10.
    expect(problems(many(50_000))).toEqual(['#1:1:500001: is element number 50001; the limit is 50000 elements per file']);
  });
});

describe('names that could reach JavaScript objects', () => {
  it('reports __proto__ and other object keys as problems, and pollutes nothing', () => {
    expect(problems('<facedata><feature __proto__="x" constructor="x" toString="y" hasOwnProperty="z"/></facedata>')).toEqual([
      '#1:1:11: <feature> has an unknown attribute __proto__',
      '#1:1:11: <feature> has an unknown attribute constructor',
      '#1:1:11: <feature> has an unknown attribute toString',
      '#1:1:11: <feature> has an unknown attribute hasOwnProperty',
    ]);
    expect(problems('<facedata>\n<constructor/><__proto__></__proto__><prototype x="1"/><toString/>\n</facedata>')).toEqual([
      '#1:2:1: <constructor> is not a Facedata element',
      '#1:2:15: <__proto__> is not a Facedata element',
      '#1:2:38: <prototype> is not a Facedata element',
      '#1:2:56: <toString> is not a Facedata element',
    ]);
    expect(({} as Record<string, unknown>).x).toBeUndefined();
  });
});
