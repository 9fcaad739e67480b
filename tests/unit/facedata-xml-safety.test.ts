// Hostile XML: entities, external DTDs, deep nesting, huge values and files. Each is
// rejected with a located FacedataError, quickly (a generous bound that only catches a hang or
// an expansion), with bounded memory, and nothing is fetched.
import { readFileSync } from 'node:fs';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { FacedataError, formatProblem, LIMITS, readFacedata } from '../../src/facedata/index.js';
import { FaceState } from '../../src/element/state.js';
import { evaluate, loadFacedata, parseFacedata } from '../../src/index.js';

/** CPU time: far above any real rejection (milliseconds), far below what a hang or an expansion costs. */
const QUICK_MS = 2000;

function problems(xml: string): string[] {
  try {
    readFacedata([xml]);
  } catch (e) {
    if (e instanceof FacedataError) return e.errors.map(formatProblem);
    throw e;
  }
  return [];
}

/** This process's CPU time since `start`, in ms. */
function cpuMsSince(start: NodeJS.CpuUsage): number {
  const { user, system } = process.cpuUsage(start);
  return (user + system) / 1000;
}
/** Reads and reports how long it took, so tests can demand a quick rejection. */
function timed(xml: string): { problems: string[]; ms: number } {
  // CPU time, not the clock's: other processes on a busy machine do not count.
  const start = process.cpuUsage();
  const result = problems(xml);
  return { problems: result, ms: cpuMsSince(start) };
}

const label = (value: string): string => `<facedata><emotion id="e" label="${value}"/></facedata>`;
const ENTITY_MESSAGE =
  '<!ENTITY> declarations are not allowed: grimace-face expands no entities beyond &amp; &lt; &gt; &quot; &apos;';

describe('entities', () => {
  it('decodes the five predefined entities and character references, once', () => {
    const face = readFacedata([
      label('a &amp; b &lt;c&gt; &quot;d&quot; &apos;e&apos; &#38; &#x41;&#x1F600; &amp;lt;'),
    ]);
    expect(face.emotions[0]?.label).toBe('a & b <c> "d" \'e\' & A\u{1F600} &lt;');
  });

  it('rejects any other entity, a bare &, a bad character reference and a raw <', () => {
    expect(problems(label('&nbsp;'))).toEqual([
      '#1:1:11: <emotion> attribute label: uses the entity &nbsp;, which grimace-face does not expand (only &amp; &lt; &gt; &quot; &apos; and character references)',
    ]);
    expect(problems(label('&constructor;'))[0]).toMatch(
      /uses the entity &constructor;, which grimace-face does not expand/,
    );
    expect(problems(label('fish & chips'))).toEqual([
      '#1:1:11: <emotion> attribute label: has an "&" that starts no reference (write &amp;)',
    ]);
    expect(problems(label('&#0;'))).toEqual(['#1:1:11: <emotion> attribute label: &#0; is not a character XML allows']);
    expect(problems(label('a<b'))).toEqual([
      '#1:1:11: <emotion> attribute label: "<" is not allowed in an attribute value (write &lt;)',
    ]);
  });

  it('rejects billion laughs quickly, at the first entity declaration', () => {
    const { problems: found, ms } = timed(readFileSync('tests/fixtures/invalid/billion-laughs.xml', 'utf8'));
    expect(found).toEqual([`#1:3:3: ${ENTITY_MESSAGE}`]);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('rejects external and parameter entities', () => {
    expect(problems(readFileSync('tests/fixtures/invalid/external-entity.xml', 'utf8'))).toEqual([
      `#1:3:3: ${ENTITY_MESSAGE}`,
    ]);
    expect(
      problems('<!DOCTYPE facedata [\n <!ENTITY % ext SYSTEM "http://example.com/evil.dtd"> %ext;\n]>\n<facedata/>'),
    ).toEqual([`#1:2:2: ${ENTITY_MESSAGE}`]);
  });
});

describe('external entities and DTDs: nothing is fetched or read', () => {
  afterEach(() => vi.unstubAllGlobals());

  const entity = (decl: string): string =>
    `<?xml version="1.0"?>\n<!DOCTYPE facedata [\n  ${decl}\n]>\n<facedata>\n  <emotion id="e1" label="&x;"/>\n</facedata>`;
  const hostile = [
    entity('<!ENTITY x SYSTEM "file:///etc/passwd">'),
    entity('<!ENTITY x SYSTEM "http://127.0.0.1:9/secret">'),
    entity('<!ENTITY x PUBLIC "-//evil//EN" "https://example.com/x.xml">'),
    entity('<!ENTITY % p SYSTEM "http://example.com/evil.dtd"> %p;'),
    entity('<!ENTITY x SYSTEM "data:text/plain,pwned">'),
  ];

  it('rejects SYSTEM and PUBLIC entities (file:, http:, https:, data:) at the declaration, fetching nothing', () => {
    const fetch = vi.fn(() => Promise.reject(new Error('no network in tests')));
    vi.stubGlobal('fetch', fetch);
    for (const xml of hostile) {
      const { problems: found, ms } = timed(xml);
      expect(found).toEqual([`#1:3:3: ${ENTITY_MESSAGE}`]);
      expect(ms).toBeLessThan(QUICK_MS);
    }
    expect(fetch).not.toHaveBeenCalled();
  });

  it('loadFacedata fetches the listed files and nothing they name (DTDs, entities)', async () => {
    const files: Record<string, string> = {
      'https://faces.test/dtd.xml':
        '<!DOCTYPE facedata SYSTEM "https://evil.test/facedata.dtd">\n<facedata><feature/></facedata>',
      'https://faces.test/public.xml':
        '<!DOCTYPE facedata PUBLIC "-//x//EN" "file:///etc/passwd">\n<facedata><feature/></facedata>',
      'https://faces.test/entity.xml': hostile[1]!,
    };
    const fetch = vi.fn(async (url: string) => {
      const body = files[url];
      return {
        ok: body !== undefined,
        status: body === undefined ? 404 : 200,
        statusText: '',
        text: async () => body ?? '',
      };
    });
    vi.stubGlobal('fetch', fetch);
    const face = await loadFacedata(['dtd.xml', 'public.xml'], { urlPrefix: 'https://faces.test/' });
    expect(face.definition.features).toHaveLength(2);
    const error = await loadFacedata(['entity.xml'], { urlPrefix: 'https://faces.test/' }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(FacedataError);
    expect((error as FacedataError).errors.map(formatProblem)).toEqual([
      `https://faces.test/entity.xml:3:3: ${ENTITY_MESSAGE}`,
    ]);
    expect(fetch.mock.calls.map((c) => c[0])).toEqual([
      'https://faces.test/dtd.xml',
      'https://faces.test/public.xml',
      'https://faces.test/entity.xml',
    ]);
  });

  it('never puts what an entity names into the face or the error', () => {
    let error: unknown;
    try {
      readFacedata([hostile[0]!]);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(FacedataError);
    const { errors, message } = error as FacedataError;
    expect(JSON.stringify(errors) + message).not.toMatch(/root:|passwd|secret/);
  });
});

describe('memory stays bounded', () => {
  // Heap growth while rejecting: an expansion (billion laughs is 3 GB) or a copy per level
  // would show; 64 MB is far above the few MB a rejection allocates.
  const growth = (f: () => void): number => {
    const before = process.memoryUsage().heapUsed;
    f();
    return process.memoryUsage().heapUsed - before;
  };

  it('billion laughs and a quadratic blow-up (one big entity, referenced many times)', () => {
    const laughs = readFileSync('tests/fixtures/invalid/billion-laughs.xml', 'utf8');
    const quadratic = `<!DOCTYPE facedata [<!ENTITY a "${'a'.repeat(100_000)}">]>\n<facedata>${'<emotion id="e" label="&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"/>'.repeat(1000)}</facedata>`;
    for (const xml of [laughs, quadratic]) {
      let found: string[] = [];
      expect(growth(() => (found = problems(xml)))).toBeLessThan(64 * 2 ** 20);
      expect(found).toHaveLength(1);
      expect(found[0]).toContain(ENTITY_MESSAGE);
    }
  });

  it('undeclared entities, referenced many times, are located problems, not expansions', () => {
    const xml = `<facedata>\n${[1, 2, 3].map((i) => `<emotion id="e${i}" label="&lol9;"/>\n`).join('')}</facedata>`;
    expect(problems(xml)).toEqual([
      expect.stringMatching(/^#1:2:1: <emotion> attribute label: uses the entity &lol9;/),
      expect.stringMatching(/^#1:3:1: <emotion> attribute label: uses the entity &lol9;/),
      expect.stringMatching(/^#1:4:1: <emotion> attribute label: uses the entity &lol9;/),
    ]);
  });
});

describe('huge responses from a server', () => {
  const ok = (init: { body?: ReadableStream<Uint8Array> | string; headers?: Record<string, string> }): Response =>
    new Response(init.body ?? '', { status: 200, headers: init.headers });

  it('an endless body is cut off at the limit: a FacedataError, the stream cancelled, memory bounded', async () => {
    let pulls = 0;
    let cancelled = false;
    const chunk = new TextEncoder().encode('<!-- ' + 'x'.repeat(65_530) + ' -->');
    const endless = new ReadableStream<Uint8Array>({
      pull(c) {
        pulls++;
        c.enqueue(chunk);
      },
      cancel() {
        cancelled = true;
      },
    });
    const start = process.cpuUsage();
    const error = await loadFacedata(['endless.xml'], {
      urlPrefix: 'https://faces.test/',
      fetch: async () => ok({ body: endless }),
    }).catch((e: unknown) => e);
    expect(cpuMsSince(start)).toBeLessThan(QUICK_MS);
    expect(error).toBeInstanceOf(FacedataError);
    expect((error as FacedataError).errors.map(formatProblem)).toEqual([
      `https://faces.test/endless.xml: is longer than ${LIMITS.sourceLength} characters (the limit); not read further`,
    ]);
    expect(cancelled).toBe(true);
    // About the limit's worth of 64 KB chunks were read, not more.
    expect(pulls).toBeLessThan(LIMITS.sourceLength / 65_536 + 4);
  });

  it('a Content-Length over the limit is refused without reading the body', async () => {
    let pulls = 0;
    const body = new ReadableStream<Uint8Array>({
      pull(c) {
        pulls++;
        c.enqueue(new Uint8Array(1024));
      },
    });
    const error = await loadFacedata(['big.xml'], {
      fetch: async () => ok({ body, headers: { 'content-length': String(100_000_000) } }),
    }).catch((e: unknown) => e);
    expect((error as FacedataError).errors.map(formatProblem)).toEqual([
      `big.xml: is longer than ${LIMITS.sourceLength} characters (the limit); not read further`,
    ]);
    expect(pulls).toBeLessThanOrEqual(1); // the stream may prefetch one chunk; nothing is read
  });

  it('a connection that drops mid-body is a FacedataError naming the file, not a bare TypeError', async () => {
    let sent = false;
    const body = new ReadableStream<Uint8Array>({
      pull(c) {
        if (sent) c.error(new TypeError('network error'));
        else {
          sent = true;
          c.enqueue(new TextEncoder().encode('<facedata>'));
        }
      },
    });
    const error = await loadFacedata(['drop.xml'], { fetch: async () => ok({ body }) }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(FacedataError);
    expect((error as FacedataError).errors.map(formatProblem)).toEqual(['drop.xml: could not be read: network error']);
  });

  it('a file under the limit streams in whole, multi-byte characters split across chunks included', async () => {
    const xml = new TextEncoder().encode('<facedata><emotion id="e" label="日本 😀"/></facedata>');
    const body = new ReadableStream<Uint8Array>({
      start(c) {
        for (let i = 0; i < xml.length; i += 3) c.enqueue(xml.slice(i, i + 3));
        c.close();
      },
    });
    const face = await loadFacedata(['ok.xml'], { fetch: async () => ok({ body }) });
    expect(face.emotions).toEqual(['日本 😀']);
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
      [
        '<facedata>',
        ...Array.from({ length: depth - 1 }, () => '<x>'),
        ...Array.from({ length: depth - 1 }, () => '</x>'),
        '</facedata>',
      ].join('\n');
    expect(LIMITS.depth).toBe(32);
    // At the limit the file is read (and its unknown element reported) ...
    expect(problems(nested(32))).toEqual(['#1:2:1: <x> is not a Facedata element']);
    // ... one deeper is refused before parsing.
    expect(problems(nested(33))).toEqual(['#1:33:1: is nested 33 deep; the limit is 32']);
  });

  it('rejects a million levels quickly', () => {
    const { problems: found, ms } = timed('<x>'.repeat(1_000_000));
    expect(found).toEqual(['#1:1:97: is nested 33 deep; the limit is 32']);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('rejects a huge attribute value', () => {
    expect(problems(label('x'.repeat(10_000)))).toEqual([]);
    expect(problems(label('x'.repeat(10_001)))).toEqual([
      '#1:1:11: <emotion> attribute label is 10001 characters long; the limit is 10000',
    ]);
  });

  it('rejects a huge attribute value quickly, even one of megabytes', () => {
    const { problems: found, ms } = timed(label('x'.repeat(4_000_000)));
    expect(found).toEqual(['#1:1:11: <emotion> attribute label is 4000000 characters long; the limit is 10000']);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('rejects an element with too many attributes before parsing, at the element', () => {
    const attrs = (n: number): string => Array.from({ length: n }, (_, i) => ` a${i}="${i}"`).join('');
    expect(LIMITS.attributes).toBe(100);
    expect(problems(`<facedata><feature${attrs(100)}/></facedata>`)).toHaveLength(100); // each an unknown attribute
    expect(problems(`<facedata>\n<feature${attrs(101)}/></facedata>`)).toEqual([
      '#1:2:1: has 101 attributes; the limit is 100 per element',
    ]);
    // 300,000 attributes in one tag (about 4 MB) took seconds to parse; now refused at once.
    const { problems: found, ms } = timed(`<facedata><feature${attrs(300_000)}/></facedata>`);
    expect(found).toEqual(['#1:1:11: has 300000 attributes; the limit is 100 per element']);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('rejects a huge file without parsing it', () => {
    const { problems: found, ms } = timed(`<facedata>${' '.repeat(5_000_000)}</facedata>`);
    expect(found).toEqual(['#1: is 5000021 characters long; the limit is 5000000']);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('rejects too many elements, at the first one over the limit', () => {
    const many = (n: number): string => `<facedata>${'<feature/>'.repeat(n)}</facedata>`;
    expect(readFacedata([many(49_999)]).features).toHaveLength(49_999);
    // <facedata> is element 1, so feature number 50000 is element 50001, at column 11 + 49999·10.
    expect(problems(many(50_000))).toEqual([
      '#1:1:500001: is element number 50001; the limit is 50000 elements per file',
    ]);
  });
});

describe('names that could reach JavaScript objects', () => {
  it('reports __proto__ and other object keys as problems, and pollutes nothing', () => {
    expect(
      problems('<facedata><feature __proto__="x" constructor="x" toString="y" hasOwnProperty="z"/></facedata>'),
    ).toEqual([
      '#1:1:11: <feature> has an unknown attribute __proto__',
      '#1:1:11: <feature> has an unknown attribute constructor',
      '#1:1:11: <feature> has an unknown attribute toString',
      '#1:1:11: <feature> has an unknown attribute hasOwnProperty',
    ]);
    expect(
      problems('<facedata>\n<constructor/><__proto__></__proto__><prototype x="1"/><toString/>\n</facedata>'),
    ).toEqual([
      '#1:2:1: <constructor> is not a Facedata element',
      '#1:2:15: <__proto__> is not a Facedata element',
      '#1:2:38: <prototype> is not a Facedata element',
      '#1:2:56: <toString> is not a Facedata element',
    ]);
    expect(({} as Record<string, unknown>).x).toBeUndefined();
  });
  it('refuses __proto__ as an id or an emotion label: as a key of the geometry or getEmotion() it would vanish', () => {
    const minimal = readFileSync('tests/fixtures/minimal.xml', 'utf8');
    const named = (name: string, label?: string): string =>
      minimal
        .replace('id="e1" label="joy"', label === undefined ? `id="${name}"` : `id="e1" label="${label}"`)
        .replace('muscle id="smile"', `muscle id="${name}"`)
        .replace(/muscle="smile"/g, `muscle="${name}"`)
        .replace('segment id="lip"', `segment id="${name}"`);
    // (References to the refused muscle are reported too: it is not defined.)
    expect(problems(named('__proto__')).filter((p) => p.includes('reserved'))).toEqual([
      '#1:7:5: <muscle> has id "__proto__", which is reserved',
      '#1:15:5: <segment> has id "__proto__", which is reserved',
      '#1:23:3: <emotion> has id "__proto__", which is reserved',
    ]);
    expect(problems(named('m', '__proto__'))).toEqual(['#1:23:3: <emotion> has label "__proto__", which is reserved']);
    // Other Object.prototype names are plain own keys: they work throughout.
    for (const name of ['constructor', 'toString', 'hasOwnProperty']) {
      const face = parseFacedata([named(name)]);
      const geometry = evaluate(face, { [name]: 1 });
      expect(Object.keys(geometry.muscles)).toEqual([name]);
      expect(Object.keys(geometry.segments)).toEqual([name]);
      expect(geometry.muscles[name]!.tension).toBe(1);
      expect(new FaceState(face, { [name]: 0.5 }).getEmotion()).toEqual({ [name]: 0.5 });
    }
  });
});
