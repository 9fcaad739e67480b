// writeFacedata, the reader's inverse: read → write → read gives the same definition and the
// same geometry in every state, for the built-in face, the fixtures, the 2009 example, mutants
// of the built-in face that still load, and generated faces; the output is DTD-valid, stable,
// readable, escaped, and keeps programmatic edits.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  FacedataError,
  readFacedata,
  writeFacedata,
  type FaceDefinition,
  type FacedataFile,
  type FacedataSource,
} from '../../src/facedata/index.js';
import { compileFace, evaluate, getDefaultFace, renderSVG, type EmotionSet, type Face } from '../../src/index.js';
// @ts-expect-error: plain ES module shared with scripts/fuzz.mjs
import { MUTATIONS, rng } from '../../scripts/fuzz/mutate.mjs';
import { dtdErrors, dtdErrorsByFile } from './helpers/libxml2.js';

type Source = { url: string; xml: string };
type Split = 'one' | 'original';

const root = join(import.meta.dirname, '../..');
const readDir = (dir: string, names: readonly string[]): Source[] =>
  names.map((url) => ({ url, xml: readFileSync(join(dir, url), 'utf8') }));
const BUILTIN_FILES: string[] = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files;
const builtin = readDir(join(root, 'facedata'), BUILTIN_FILES);
const fixtures = join(root, 'tests/fixtures');

// ---- helpers -----------------------------------------------------------------------------------

/** The definition without what a trip through a file cannot keep the same: locations (and, through one file, the file names). */
function comparable(def: FaceDefinition, split: Split): unknown {
  const drop = split === 'one' ? new Set(['loc', 'baseUrl', 'files']) : new Set(['loc']);
  const strip = (v: unknown): unknown => {
    if (Array.isArray(v)) return v.map(strip);
    if (v === null || typeof v !== 'object') return v;
    return Object.fromEntries(
      Object.entries(v)
        .filter(([k]) => !drop.has(k))
        .map(([k, x]) => [k, strip(x)]),
    );
  };
  return strip(def);
}

/** The written files as sources: under the definition's own file names for 'original' (so overlay base URLs match). */
function asSources(def: FaceDefinition, files: readonly FacedataFile[], split: Split): FacedataSource[] {
  return files.map((f, i) => {
    const url = split === 'original' ? def.files[i] : f.name;
    return url === undefined || url.startsWith('#') ? f.xml : { xml: f.xml, url };
  });
}

function roundTrip(def: FaceDefinition, split: Split): { files: FacedataFile[]; again: FaceDefinition } {
  const files = writeFacedata(def, { split });
  return { files, again: readFacedata(asSources(def, files, split)) };
}

/** Every channel at 0.5 and 1, blends, side keys and expressions (`few`: a sample, for the property tests). */
function states(face: Face, few = false): EmotionSet[] {
  const channels = few ? face.channels.filter((_, i) => i % 4 === 0) : face.channels;
  const out: EmotionSet[] = [{}];
  for (const c of channels) out.push({ [c]: 0.5 }, { [c]: 1 });
  channels.forEach((c, i) => {
    const next = channels[(i + 1) % channels.length]!;
    if (next !== c) out.push({ [c]: 0.75, [next]: 0.5 });
    out.push({ [`${c}.left`]: 1, [`${c}.right`]: 0.25 }, { [c]: 0.6, [`${c}.right`]: 0 });
  });
  if (face.channels.length) out.push(Object.fromEntries(face.channels.map((c) => [c, 0.3])));
  for (const x of face.expressions) out.push({ [x]: 0.5 }, { [x]: 1 });
  return out;
}

function expectSameGeometry(a: FaceDefinition, b: FaceDefinition, few = false): void {
  const fa = compileFace(a),
    fb = compileFace(b);
  for (const set of states(fa, few)) expect(evaluate(fb, set), JSON.stringify(set)).toEqual(evaluate(fa, set));
}

/** Where two plain values first differ ('' when they are equal, +0 and -0 apart): for readable failures of the property tests. */
function difference(a: unknown, b: unknown, path = ''): string {
  if (Object.is(a, b)) return '';
  if (
    typeof a !== 'object' ||
    typeof b !== 'object' ||
    a === null ||
    b === null ||
    Array.isArray(a) !== Array.isArray(b)
  ) {
    return `${path || 'value'}: ${JSON.stringify(a) ?? String(a)} ≠ ${JSON.stringify(b) ?? String(b)}`;
  }
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  for (const k of keys) {
    const d = difference(
      (a as Record<string, unknown>)[k],
      (b as Record<string, unknown>)[k],
      Array.isArray(a) ? `${path}[${k}]` : `${path}.${k}`,
    );
    if (d) return d;
  }
  return '';
}

/**
 * The round trip of one definition as a list of problems (for the property tests, which report
 * every case). Geometry is compared for the split only: through one file the definition is the
 * same but for file names, which evaluation does not read.
 */
function roundTripProblems(def: FaceDefinition, split: Split): { files: FacedataFile[]; problems: string[] } {
  const { files, again } = roundTrip(def, split);
  const problems = [difference(comparable(again, split), comparable(def, split))];
  const fa = compileFace(def),
    fb = compileFace(again);
  for (const set of split === 'one' ? [] : states(fa, true)) {
    const d = difference(evaluate(fb, set), evaluate(fa, set));
    if (d) problems.push(`${JSON.stringify(set)}: ${d}`);
  }
  return { files, problems: problems.filter(Boolean).map((p) => `${split}: ${p}`) };
}

/** The neutral face as SVG, without the per-render id counter. */
const svg = (def: FaceDefinition): string => renderSVG(compileFace(def), {}).replace(/grimace-svg\d+/g, 'grimace-svg');

/**
 * The fuzzer's mutations that often leave a face loadable (scripts/fuzz/mutate.mjs; not the
 * growing, cutting and byte-flipping ones, which the reader rejects), 1–3 of them per case.
 */
const KEEP_LOADING = [
  'deleteElement',
  'duplicateElement',
  'moveElement',
  'perturbNumber',
  'edgeNumber',
  'edgeNumber',
  'deleteAttribute',
  'swapAttributeValues',
  'insertMarkup',
];
function mutant(seed: number): { sources: Source[]; applied: string[] } {
  const r = rng(seed) as Rng;
  const sources = builtin.map((s) => ({ ...s }));
  const applied: string[] = [];
  for (let k = 1 + r.int(3); k > 0; k--) {
    const source = r.pick(sources);
    const name = r.pick(KEEP_LOADING);
    source.xml = MUTATIONS[name](source.xml, r);
    applied.push(`${source.url}: ${name}`);
  }
  return { sources, applied };
}

/** Which of the files do not validate against the DTD (by index). */
function invalidFiles(files: readonly { name: string; xml: string }[]): Set<number> {
  return new Set(dtdErrorsByFile(files).flatMap((errors, i) => (errors ? [i] : [])));
}

/** The full round trip of one face, both ways of splitting it. */
function expectRoundTrip(sources: readonly Source[] | readonly FacedataSource[]): {
  one: FacedataFile[];
  original: FacedataFile[];
} {
  const def = readFacedata(sources as FacedataSource[]);
  const written = { one: [] as FacedataFile[], original: [] as FacedataFile[] };
  for (const split of ['one', 'original'] as const) {
    const { files, again } = roundTrip(def, split);
    expect(comparable(again, split)).toEqual(comparable(def, split));
    expectSameGeometry(def, again);
    // Through one file, overlay URLs resolve against the new file's name: only the split keeps the SVG.
    if (split === 'original') expect(svg(again)).toBe(svg(def));
    written[split] = files;
  }
  expect(written.original).toHaveLength(sources.length);
  expect(dtdErrors([...written.one, ...written.original])).toBe('');
  return written;
}

// ---- the built-in face, the fixtures and the 2009 example ---------------------------------------

describe('writeFacedata: round trips', () => {
  it('the built-in face, split as it was read: the same file names, in order', () => {
    const { original, one } = expectRoundTrip(builtin);
    expect(original.map((f) => f.name)).toEqual(BUILTIN_FILES);
    expect(one.map((f) => f.name)).toEqual(['facedata.xml']);
  });

  it("the built-in face read from URLs and from strings: names from the URL's last part, or facedata-N.xml", () => {
    const def = readFacedata(builtin.map((s) => ({ xml: s.xml, url: `https://example.org/faces/${s.url}?v=2` })));
    expect(writeFacedata(def, { split: 'original' }).map((f) => f.name)).toEqual(BUILTIN_FILES);
    const fromStrings = readFacedata(builtin.map((s) => s.xml));
    expect(writeFacedata(fromStrings, { split: 'original' }).map((f) => f.name)).toEqual(
      BUILTIN_FILES.map((_, i) => `facedata-${i + 1}.xml`),
    );
    expect(writeFacedata(fromStrings, { name: 'face.xml' }).map((f) => f.name)).toEqual(['face.xml']);
  });

  const valid = (dir: string): string[] =>
    readdirSync(join(fixtures, dir))
      .filter((n) => n.endsWith('.xml'))
      .sort()
      .filter((n) => {
        try {
          readFacedata([readFileSync(join(fixtures, dir, n), 'utf8')]);
          return true;
        } catch (e) {
          if (e instanceof FacedataError) return false;
          throw e;
        }
      });
  const single = [...valid('.'), ...valid('demo').map((n) => `demo/${n}`)];
  const pairs = [['two-files-a.xml', 'two-files-b.xml']];

  it('covers every fixture at the top of tests/fixtures, alone or in its set', () => {
    const top = readdirSync(fixtures).filter((n) => n.endsWith('.xml'));
    expect(top.filter((n) => !single.includes(n) && !pairs.flat().includes(n))).toEqual([]);
    expect(single).toContain('full.xml');
    expect(single).toContain('demo/button-face.xml');
    expect(single).not.toContain('demo/broken-face.xml'); // broken on purpose
  });

  it.each(single)('the fixture %s', (name) => {
    expectRoundTrip(readDir(fixtures, [name]));
  });

  it.each(pairs.map((p) => [p.join(' + '), p] as const))('the fixtures %s, as two files', (_, names) => {
    const { original } = expectRoundTrip(readDir(fixtures, names));
    expect(original.map((f) => f.name)).toEqual(names);
  });

  // The 2009 documentation's example (CC BY-NC-SA): read where it is, never copied into the project.
  const reference = join(root, '../shared/reference/facedataexample.xml');
  it.skipIf(!existsSync(reference))(
    `the 2009 example${existsSync(reference) ? '' : ' (skipped: ../shared/reference/ is not beside this checkout)'}`,
    () => {
      expectRoundTrip([{ url: 'facedataexample.xml', xml: readFileSync(reference, 'utf8') }]);
    },
  );
});

// ---- property tests ------------------------------------------------------------------------------

describe('writeFacedata: property tests', () => {
  it("mutants of the built-in face that still load (the fuzzer's mutations, seeded) round-trip", () => {
    const failures: string[] = [];
    const written: { name: string; xml: string }[] = [];
    const inputs: { name: string; xml: string }[] = [];
    let accepted = 0;
    for (let seed = 7000; seed < 8000 && accepted < 60; seed++) {
      const { sources, applied } = mutant(seed);
      let def: FaceDefinition;
      try {
        def = readFacedata(sources);
      } catch (e) {
        if (e instanceof FacedataError) continue;
        throw e;
      }
      accepted++;
      try {
        for (const split of ['one', 'original'] as const) {
          const { files, problems } = roundTripProblems(def, split);
          failures.push(...problems.map((p) => `seed ${seed} (${applied.join('; ')}): ${p}`));
          if (split === 'original')
            files.forEach((f, i) => {
              written.push(f);
              inputs.push({ name: f.name, xml: sources[i]!.xml });
            });
        }
      } catch (e) {
        failures.push(`seed ${seed} (${applied.join('; ')}): ${(e as Error).message.slice(0, 300)}`);
      }
    }
    expect(failures).toEqual([]);
    expect(accepted).toBe(60);
    // A mutant may be DTD-invalid where the reader is more lenient (two kinds sharing an id in
    // one file): what was valid must stay valid.
    const badOut = invalidFiles(written),
      badIn = invalidFiles(inputs);
    expect([...badOut].filter((i) => !badIn.has(i)).map((i) => written[i]!.name)).toEqual([]);
  }, 120_000);

  it('150 generated faces (every element and extension, 1–3 files) round-trip and validate', () => {
    const failures: string[] = [];
    const written: FacedataFile[] = [];
    for (let seed = 1; seed <= 150; seed++) {
      const sources = generateFace(seed);
      try {
        const def = readFacedata(sources);
        for (const split of ['one', 'original'] as const) {
          const { files, problems } = roundTripProblems(def, split);
          failures.push(...problems.map((p) => `seed ${seed}: ${p}`));
          // Writing what was read back changes nothing: a fixed point.
          if (difference(writeFacedata(readFacedata(asSources(def, files, split)), { split }), files))
            failures.push(`seed ${seed}: ${split}: not a fixed point`);
          written.push(...files);
        }
      } catch (e) {
        failures.push(`seed ${seed}: ${(e as Error).message.slice(0, 400)}`);
      }
    }
    expect(failures).toEqual([]);
    expect(dtdErrors(written)).toBe('');
  }, 120_000);
});

// ---- output qualities ------------------------------------------------------------------------------

describe('writeFacedata: the output', () => {
  const def = readFacedata(builtin);

  it('is stable: the same definition gives the same bytes, and writing what it wrote changes nothing', () => {
    for (const split of ['one', 'original'] as const) {
      const first = writeFacedata(def, { split });
      expect(writeFacedata(def, { split })).toEqual(first);
      expect(writeFacedata(structuredClone(def), { split })).toEqual(first);
      expect(writeFacedata(roundTrip(def, split).again, { split })).toEqual(first);
    }
  });

  it('is indented by two spaces, one element a line (a mapping on one), with the XML declaration', () => {
    const [file] = writeFacedata(readFacedata(readDir(fixtures, ['minimal.xml'])));
    expect(file!.xml).toBe(`<?xml version="1.0" encoding="UTF-8"?>
<facedata>
  <musclegroup id="mouth" color="0x336699" width="1" alpha="0.5" visible="false" zindex="0">
    <muscle id="smile" inittension="0">
      <spline type="line">
        <point x="0" y="0"/>
        <point x="0" y="-10"/>
      </spline>
    </muscle>
  </musclegroup>
  <feature stroked="true" filled="false" mirrored="false" static="false" zindex="0">
    <segment id="lip" color="0x000000" width="2" alpha="1">
      <spline type="line">
        <point x="-20" y="40"/>
        <point x="20" y="40"/>
      </spline>
      <addmuscle group="mouth" muscle="smile" nodenum="1" weight="1"/>
    </segment>
  </feature>
  <emotion id="e1" label="joy">
    <addinfluence group="mouth" muscle="smile" priority="1">
      <mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping>
    </addinfluence>
  </emotion>
</facedata>
`);
  });

  it('keeps themes, brushes, alpha mappings, fills, sides, actions, expressions, overlays and underlays', () => {
    const full = writeFacedata(readFacedata(readDir(fixtures, ['full.xml'])))[0]!.xml;
    expect(full).toMatch(/color="[a-z][a-z0-9-]*:0x[0-9A-F]{6}"/);
    for (const tag of [
      '<strokestyle type="brush">',
      '<alphamapping ',
      '<fill>',
      '<drawEllipse ',
      '<overlay ',
      '<underlays>',
      '<image ',
    ])
      expect(full).toContain(tag);
    const sides = writeFacedata(readFacedata(readDir(fixtures, ['sides.xml'])))[0]!.xml;
    for (const tag of ['<action ', 'side="left"', '<expression ']) expect(sides).toContain(tag);
    // the small-face mark on a wrinkle (the built-in face's nasolabial folds and nose wrinkles)
    const def = readFacedata(builtin),
      again = readFacedata(writeFacedata(def).map((f) => f.xml));
    const marked = (d: FaceDefinition): string[] =>
      d.features
        .flatMap((f) => f.segments)
        .filter((s) => s.alphaMapping?.keepSmall)
        .map((s) => s.id);
    expect(marked(def)).toEqual(['wr_nasolabial', 'wr_nose_1', 'wr_nose_2']);
    expect(marked(again)).toEqual(marked(def));
    expect(marked(getDefaultFace().definition), 'the bundled face (the compact format) keeps it too').toEqual(
      marked(def),
    );
  });

  it('writes numbers without float noise, and every number a file gives back exactly', () => {
    const values = [0.1 + 0.2, 1 / 3, -0, 5e-324, 1e-7, 999999.9999999, 123.456, -1e6, 0.000001, 2 ** -20];
    const xml = writeFacedata(tinyFace(values))[0]!.xml;
    expect([...xml.matchAll(/<param exponent="\d+" value="([^"]*)"/g)].map((m) => m[1])).toEqual([
      '0.3',
      '0.333333333333333',
      '-0',
      '5e-324',
      '1e-7',
      '999999.9999999',
      '123.456',
      '-1000000',
      '0.000001',
      '9.5367431640625e-7',
    ]);
    const mapping = readFacedata([xml]).emotions[0]!.influences[0]!.mapping;
    const back = mapping.type === 'polynomial' ? mapping.terms.map((t) => t.value) : [];
    expect(back).toEqual([0.3, 0.333333333333333, -0, 5e-324, 1e-7, 999999.9999999, 123.456, -1e6, 0.000001, 2 ** -20]);
  });

  it('escapes &, <, > and quotes in labels, URLs and underlay ids (and tab, LF, CR as references), and reads them back', () => {
    const nasty = 'Tom & Jerry <3 "quoted" \'single\' >';
    const xml = `<facedata>
  <musclegroup id="g" color="0x0" width="1" alpha="1" visible="false">
    <muscle id="m" label="${attr(nasty)}"><spline type="line"><point x="0" y="0"/><point x="0" y="1"/></spline></muscle>
  </musclegroup>
  <feature><segment id="s" label="${attr(nasty)}&#9;&#10;&#13;end" color="0x0" width="1" alpha="1"><spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline></segment></feature>
  <emotion id="e" label="a&amp;b&lt;&quot;c'"/>
  <action id="AU1" label="${attr(nasty)}"/>
  <expression id="x" label="${attr(nasty)}" set="a&amp;b&lt;&quot;c':0.5 AU1.left:1"/>
  <overlay id="o" url="hair/a%20b&amp;c.png?x=&quot;1&quot;"/>
  <underlays><underlaygroup id="${attr(nasty)}" base_url="guides/&lt;front&gt;/"><image id="${attr(nasty)}" url="f&amp;g.png"/></underlaygroup></underlays>
</facedata>`;
    const def = readFacedata([xml]);
    expect(def.emotions[0]!.label).toBe('a&b<"c\'');
    expect(def.features[0]!.segments[0]!.label).toBe(`${nasty}\t\n\rend`);
    const [out] = writeFacedata(def);
    expect(out!.xml).toContain(`label="Tom &amp; Jerry &lt;3 &quot;quoted&quot; 'single' &gt;"`);
    expect(out!.xml).toContain('&#9;&#10;&#13;end"');
    expect(out!.xml).toContain('set="a&amp;b&lt;&quot;c\':0.5 AU1.left:1"');
    expect(comparable(readFacedata([out!.xml]), 'original')).toEqual(comparable(def, 'original'));
    expect(dtdErrors([out!])).toBe('');
  });
});

// ---- edits, splits and wrong input -------------------------------------------------------------------

describe('writeFacedata: definitions edited in code', () => {
  const def = readFacedata(builtin);

  it('writes a moved node (everywhere it is used) and a changed weight, and reads them back', () => {
    const node = 'ear_top';
    const move = (p: { x: number; y: number; node: string }) =>
      p.node === node ? { ...p, x: p.x + 0.5, y: p.y - 0.25 } : p;
    const edited: FaceDefinition = {
      ...def,
      features: def.features.map((f) => ({
        ...f,
        segments: f.segments.map((s) => ({ ...s, spline: { ...s.spline, points: s.spline.points.map(move) } })),
      })),
      emotions: def.emotions.map((e, i) =>
        i !== 0 ? e : { ...e, influences: e.influences.map((inf, k) => (k !== 0 ? inf : { ...inf, priority: 2.5 })) },
      ),
    };
    const segment = edited.features.flatMap((f) => f.segments).find((s) => s.muscles.length > 0)!;
    const changed: FaceDefinition = {
      ...edited,
      features: edited.features.map((f) => ({
        ...f,
        segments: f.segments.map((s) =>
          s !== segment ? s : { ...s, muscles: s.muscles.map((m, k) => (k !== 0 ? m : { ...m, weight: 0.42 })) },
        ),
      })),
    };
    const files = writeFacedata(changed, { split: 'original' });
    const features = files.find((f) => f.name === 'features.xml')!.xml;
    expect(features).toContain('<point id="ear_top" x="-159.5" y="-32.25"/>');
    const again = readFacedata(files.map((f) => ({ xml: f.xml, url: f.name })));
    expect(comparable(again, 'original')).toEqual(comparable(changed, 'original'));
    const ear = again.features
      .flatMap((f) => f.segments)
      .flatMap((s) => s.spline.points)
      .filter((p) => p.node === node);
    expect(ear.length).toBeGreaterThan(1);
    for (const p of ear) expect(p).toEqual({ x: -159.5, y: -32.25, node });
    expect(again.emotions[0]!.influences[0]!.priority).toBe(2.5);
    expect(again.features.flatMap((f) => f.segments).find((s) => s.id === segment.id)!.muscles[0]!.weight).toBe(0.42);
    expectSameGeometry(changed, again);
    expect(evaluate(compileFace(again), { joy: 1 })).not.toEqual(evaluate(compileFace(def), { joy: 1 }));
  });

  it('gives an anonymous node that several segments share (a hand-built definition) an id, so it stays one node', () => {
    const face = tinyFace([1]);
    const seg = face.features[0]!.segments[0]!;
    const shared = { x: 1, y: 0, node: '~shared' };
    const two: FaceDefinition = {
      ...face,
      features: [
        {
          ...face.features[0]!,
          segments: [
            { ...seg, spline: { type: 'line', points: [{ x: 0, y: 0, node: '~a' }, shared] } },
            { ...seg, id: 't', spline: { type: 'line', points: [shared, { x: 2, y: 0, node: '~b' }] } },
          ],
        },
      ],
    };
    const xml = writeFacedata(two)[0]!.xml;
    expect(xml).toContain('<point id="s.1" x="1" y="0"/>');
    expect(xml).toContain('<point ref="s.1"/>');
    expectSameGeometry(two, readFacedata([xml]));
  });

  it("'original': an element without a location goes with the one before it; no element goes to an earlier file than its predecessor", () => {
    const pair = readFacedata(readDir(fixtures, ['two-files-a.xml', 'two-files-b.xml']));
    const [first, ...rest] = pair.emotions;
    expect(first?.loc.file).toBe('two-files-b.xml');
    const extra = {
      ...first!,
      id: 'e_new',
      label: 'calm',
      loc: undefined,
    } as unknown as (typeof pair.emotions)[number];
    const muscleGroup = pair.muscleGroups[0]!; // in two-files-a.xml
    const edited: FaceDefinition = {
      ...pair,
      emotions: [first!, extra, ...rest],
      // A group of the first file listed after one of the second: it moves to the second file, so the order holds.
      muscleGroups: [
        { ...muscleGroup, loc: { ...muscleGroup.loc, file: 'two-files-b.xml' } },
        { ...muscleGroup, id: 'early', muscles: [] },
      ],
    };
    const files = writeFacedata(edited, { split: 'original' });
    expect(files.map((f) => f.name)).toEqual(['two-files-a.xml', 'two-files-b.xml']);
    expect(files[1]!.xml).toContain('<emotion id="e_new" label="calm">');
    expect(files[0]!.xml).not.toContain('id="early"');
    const again = readFacedata(files.map((f) => ({ xml: f.xml, url: f.name })));
    expect(again.emotions.map((e) => e.id)).toEqual(edited.emotions.map((e) => e.id));
    expect(again.muscleGroups.map((g) => g.id)).toEqual([muscleGroup.id, 'early']);
  });

  it("'original' with nothing to split by (no location in one of the definition's files) writes one file", () => {
    const face = tinyFace([1], '');
    const files = writeFacedata(face, { split: 'original', name: 'mine.xml' });
    expect(files.map((f) => f.name)).toEqual(['mine.xml']);
    expectSameGeometry(face, readFacedata([files[0]!.xml]));
  });

  it('writes the bundled built-in face (getDefaultFace().definition: no locations, numbered nodes) as the same face', () => {
    const face = getDefaultFace();
    const files = writeFacedata(face.definition, { split: 'original' });
    expect(files.map((f) => f.name)).toEqual(['facedata.xml']);
    // Its shared nodes have numbers, not ids: each is named after its first point, and stays one node.
    expect(files[0]!.xml).toMatch(/<point ref="[a-z_]+\.\d"\/>/);
    const again = readFacedata([files[0]!.xml]);
    expectSameGeometry(face.definition, again);
    expectSameGeometry(readFacedata(builtin), again);
    expect(dtdErrors(files)).toBe('');
  });

  it('refuses what it cannot write: a number that is not finite or out of range, a bad colour, a character XML lacks, a node with two positions, bad options', () => {
    const face = tinyFace([1]);
    expect(() => writeFacedata(tinyFace([NaN]))).toThrow(/<param> value is NaN; a number must be finite/);
    expect(() => writeFacedata(tinyFace([2e6]))).toThrow(/within ±1000000/);
    const seg = face.features[0]!.segments[0]!;
    const withSegment = (s: Partial<typeof seg>): FaceDefinition => ({
      ...face,
      features: [{ ...face.features[0]!, segments: [{ ...seg, ...s }] }],
    });
    expect(() => writeFacedata(withSegment({ color: { rgb: 0x1000000 } }))).toThrow(
      /<segment id="s"> color has rgb 16777216/,
    );
    expect(() => writeFacedata(withSegment({ color: { rgb: 0, theme: 'Skin!' } }))).toThrow(/theme "Skin!"/);
    expect(() => writeFacedata(withSegment({ label: 'bell\u0007' }))).toThrow(/U\+0007, which XML cannot carry/);
    const twice = withSegment({
      spline: {
        type: 'line',
        points: [
          { x: 0, y: 0, node: 'p' },
          { x: 1, y: 0, node: 'p' },
        ],
      },
    });
    expect(() => writeFacedata(twice)).toThrow(/node "p" is at \(0, 0\) and at \(1, 0\)/);
    expect(() => writeFacedata(face, { split: 'two' as 'one' })).toThrow(TypeError);
    expect(() => writeFacedata(face, { name: '' })).toThrow(TypeError);
  });
});

// ---- fixtures made here --------------------------------------------------------------------------

/** A one-segment face with an emotion whose polynomial mapping has one term per value. */
function tinyFace(values: number[], file = '#1'): FaceDefinition {
  const loc = { file, line: 1, column: 1 };
  const line = (x: number, key: string) => ({
    type: 'line' as const,
    points: [
      { x, y: 0, node: `~${key}.0` },
      { x, y: 1, node: `~${key}.1` },
    ],
  });
  return {
    muscleGroups: [
      {
        id: 'g',
        color: { rgb: 0 },
        width: 1,
        alpha: 1,
        visible: false,
        zindex: 0,
        loc,
        muscles: [{ id: 'm', group: 'g', initTension: 0, spline: line(0, 'm'), loc }],
      },
    ],
    features: [
      {
        stroked: true,
        filled: false,
        mirrored: false,
        static: false,
        zindex: 0,
        fills: [],
        loc,
        segments: [
          {
            id: 's',
            color: { rgb: 0 },
            width: 1,
            alpha: 1,
            spline: line(5, 's'),
            muscles: [{ group: 'g', muscle: 'm', node: 1, weight: 1 }],
            loc,
          },
        ],
      },
    ],
    emotions: [
      {
        id: 'e',
        label: 'e',
        loc,
        influences: [
          {
            group: 'g',
            muscle: 'm',
            priority: 1,
            loc,
            mapping: { type: 'polynomial', x0: 0, terms: values.map((value, exponent) => ({ exponent, value })) },
          },
        ],
      },
    ],
    actions: [],
    expressions: [],
    overlays: [],
    underlays: [],
    files: file ? [file] : [],
  };
}

const attr = (s: string): string =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

interface Rng {
  (): number;
  int(n: number): number;
  pick<T>(list: readonly T[]): T;
}

/**
 * A random valid face in 1–3 files (seeded): muscle groups, features with every spline type,
 * shared and cross-file points, brushes, alpha mappings, fills with every drawing command,
 * emotions, actions, one-sided influences, expressions, overlays with the extensions, underlays;
 * themable and #RRGGBB colours; numbers in every notation the reader takes.
 */
function generateFace(seed: number): Source[] {
  const r = rng(seed) as Rng;
  const chance = (p: number): boolean => r() < p;
  const count = (max: number): number => r.int(max + 1);
  const num = (scale = 200): string =>
    r.pick<() => string>([
      () => String(r.int(2 * scale + 1) - scale),
      () => (r() * 2 * scale - scale).toFixed(1 + r.int(4)),
      () => `${chance(0.5) ? '-' : '+'}${r.int(9)}.${r.int(100)}0`,
      () => `.${1 + r.int(99)}`,
      () => `${1 + r.int(9)}e-${1 + r.int(6)}`,
      () => '-0',
    ])();
  const positive = (): string => String((1 + r.int(100)) / 20);
  const colour = (): string =>
    r.pick([
      `0x${r.int(0x1000000).toString(16)}`,
      `#${r.int(0x1000000).toString(16).padStart(6, '0')}`,
      `skin:0x${r.int(0x1000000).toString(16).toUpperCase()}`,
      'line-2:#0a0B0c',
    ]);
  const label = (): string =>
    r.pick(['', ` label="${attr(r.pick(['brow', 'Tom & Jerry', '<b>"bold"</b>', "it's", 'ünï']))}"`]);

  const groups = Array.from({ length: 1 + r.int(3) }, (_, g) => ({
    id: `g${g}`,
    muscles: Array.from({ length: 1 + r.int(3) }, (_, m) => `m${g}_${m}`),
  }));
  const muscles = groups.flatMap((g) => g.muscles.map((m) => [g.id, m] as const));
  const muscleRef = (attrName = 'muscle'): string => {
    const [g, m] = r.pick(muscles);
    return `group="${g}" ${attrName}="${m}"`;
  };
  const emotions = Array.from({ length: count(3) }, (_, i) => ({
    id: `e${i}`,
    label: chance(0.5) ? `feel&<"'${i}` : undefined,
  }));
  const actions = Array.from({ length: count(3) }, (_, i) => `AU${i + 1}`);
  const channels = [...emotions.map((e) => e.label ?? e.id), ...actions];

  const points: string[] = [];
  let n = 0;
  const point = (): string => {
    if (points.length && chance(0.25)) return `<point ref="${r.pick(points)}"/>`;
    if (!chance(0.3)) return `<point x="${num()}" y="${num()}"/>`;
    points.push(`p${++n}`);
    return `<point id="p${n}" x="${num()}" y="${num()}"/>`;
  };
  const spline = (): { xml: string; type: string } => {
    const [type, k] = r.pick([
      ['line', 2],
      ['quadraticbezier', 3],
      ['cubicbezier', 4],
      ['joiner', 4],
    ] as const);
    return {
      type,
      xml: `<spline${chance(0.2) ? ` id="sp${++n}"` : ''} type="${type}">${Array.from({ length: k }, point).join('')}</spline>`,
    };
  };
  const mapping = (): string =>
    r.pick<() => string>([
      () => `<mapping type="sine"><values x0="${num(1)}" x1="${num(1)}" y0="${num(1)}" y1="${num(1)}"/></mapping>`,
      () => `<mapping type="gauss"><values mean="${num(1)}" variance="${positive()}" value="${num(1)}"/></mapping>`,
      () =>
        `<mapping type="polynomial"><values${chance(0.7) ? ` x0="${num(1)}"` : ''}/>${Array.from({ length: count(3) }, () => `<param exponent="${r.int(4)}" value="${num(2)}"/>`).join('')}</mapping>`,
    ])();
  const influences = (): string =>
    Array.from(
      { length: count(4) },
      () =>
        `<addinfluence ${muscleRef()}${chance(0.5) ? ` priority="${positive()}"` : ''}${chance(0.4) ? ` side="${r.pick(['left', 'right'])}"` : ''}>${mapping()}</addinfluence>`,
    ).join('');
  const optional = (attrs: Record<string, () => string>): string =>
    Object.entries(attrs)
      .filter(() => chance(0.5))
      .map(([k, v]) => ` ${k}="${v()}"`)
      .join('');

  const segment = (): string => {
    const { xml, type } = spline();
    const nodes =
      type === 'joiner'
        ? [0, 1, 4, 5]
        : type === 'line'
          ? [0, 1]
          : type === 'quadraticbezier'
            ? [0, 1, 2]
            : [0, 1, 2, 3];
    const brush = chance(0.4)
      ? `<strokestyle type="brush"><values${optional({ startwidth: positive, maxwidth: positive, endwidth: positive, color: colour, alpha: () => num(1) })}/></strokestyle>`
      : '';
    const alpha = chance(0.3)
      ? `<alphamapping ${muscleRef('sourcemuscle')}${chance(0.3) ? ` keepsmall="${r.pick(['true', 'false'])}"` : ''}>${mapping()}</alphamapping>`
      : '';
    const adds = Array.from(
      { length: count(3) },
      () => `<addmuscle ${muscleRef()}${chance(0.7) ? ` nodenum="${r.pick(nodes)}"` : ''} weight="${num(2)}"/>`,
    ).join('');
    return `<segment id="s${++n}"${label()} color="${colour()}" width="${positive()}" alpha="${num(1)}">${xml}${brush}${alpha}${adds}</segment>`;
  };
  const draw = (): string =>
    r.pick<() => string>([
      () => `<beginFill color="${colour()}" alpha="${num(1)}"/>`,
      () => '<endFill/>',
      () => `<lineStyle thickness="${positive()}" color="${colour()}" alpha="${num(1)}"/>`,
      () => `<moveTo x="${num()}" y="${num()}"/>`,
      () => `<lineTo x="${num()}" y="${num()}"/>`,
      () => `<curveTo controlX="${num()}" controlY="${num()}" anchorX="${num()}" anchorY="${num()}"/>`,
      () => `<drawCircle x="${num()}" y="${num()}" radius="${positive()}"/>`,
      () => `<drawEllipse x="${num()}" y="${num()}" width="${positive()}" height="${positive()}"/>`,
      () => `<drawRect x="${num()}" y="${num()}" width="${positive()}" height="${positive()}"/>`,
    ])();
  // a fill takes several muscles (an extension), the same one twice included
  const fill = (): string =>
    `<fill><draw>${Array.from({ length: count(5) }, draw).join('')}</draw>${Array.from({ length: count(3) }, () => `<addmuscle ${muscleRef()} weight="${num(2)}"/>`).join('')}</fill>`;
  const bool = (): string => r.pick(['true', 'false']);
  const feature = (): string => {
    const parts = [
      ...Array.from({ length: 1 + r.int(3) }, () => segment),
      ...Array.from({ length: count(2) }, () => fill),
    ];
    const body = shuffle(parts, r)
      .map((make) => make())
      .join('\n    ');
    return `<feature${optional({ stroked: bool, filled: bool, mirrored: bool, static: bool, zindex: () => String(r.int(9) - 4) })}>\n    ${body}\n  </feature>`;
  };
  const expression = (i: number): string => {
    const keys = new Set<string>();
    for (let k = 1 + r.int(3); k > 0; k--) keys.add(`${r.pick(channels)}${r.pick(['', '.left', '.right'])}`);
    const set = [...keys]
      .map((key) => `${key}${r.pick([':', '='])}${r.pick(['0.5', '50%', '1', '.25', '0', '12.5%'])}`)
      .join(r.pick([' ', ', ', ';']));
    return `<expression id="x${i}"${label()} set="${attr(set)}"/>`;
  };

  const pieces: (() => string)[] = [
    ...groups.map(
      (g) => () =>
        `<musclegroup id="${g.id}" color="${colour()}" width="${positive()}" alpha="${num(1)}" visible="${bool()}"${chance(0.5) ? ` zindex="${r.int(30)}"` : ''}>${g.muscles
          .map(
            (m) =>
              `\n    <muscle id="${m}"${label()}${chance(0.4) ? ` inittension="${num(1)}"` : ''}>${spline().xml}</muscle>`,
          )
          .join('')}\n  </musclegroup>`,
    ),
    ...Array.from({ length: 1 + r.int(3) }, () => feature),
    ...emotions.map(
      (e) => () =>
        `<emotion id="${e.id}"${e.label === undefined ? '' : ` label="${attr(e.label)}"`}>${influences()}</emotion>`,
    ),
    ...actions.map((a) => () => `<action id="${a}"${label()}>${influences()}</action>`),
    ...(channels.length ? Array.from({ length: count(2) }, (_, i) => () => expression(i)) : []),
    ...Array.from(
      { length: count(2) },
      (_, i) => () =>
        `<overlay id="o${i}" url="${attr(r.pick(['hair/short', 'a%20b&c.png', 'x.svg?"q"']))}"${optional({ x: num, y: num, scale: positive, alpha: () => num(1), width: positive, height: positive, tint: colour })}/>`,
    ),
    ...(chance(0.3)
      ? [
          () =>
            `<underlays><underlaygroup id="${attr(r.pick(['front & side', 'guide <1>']))}" base_url="img/">${Array.from(
              { length: count(2) },
              (_, i) =>
                `<image id="i${i} &quot;q&quot;" url="f${i}.png"${optional({ dx: num, dy: num, alpha: () => num(1), scale: positive })}/>`,
            ).join('')}</underlaygroup></underlays>`,
        ]
      : []),
  ];
  // Files are filled in order, so a point ref always follows its point, possibly across files.
  const files: string[][] = [[]];
  const fileCount = 1 + r.int(3);
  for (const make of shuffle(pieces, r)) {
    if (files.length < fileCount && files[files.length - 1]!.length > 0 && chance(0.3)) files.push([]);
    files[files.length - 1]!.push(make());
    if (chance(0.2)) files[files.length - 1]!.push('<!-- a comment -->');
  }
  return files.map((body, i) => ({
    url: `gen/f${i + 1}.xml`,
    xml: `<?xml version="1.0"?>\n<facedata>\n  ${body.join('\n  ')}\n</facedata>\n`,
  }));
}

function shuffle<T>(list: T[], r: Rng): T[] {
  for (let i = list.length - 1; i > 0; i--) {
    const j = r.int(i + 1);
    [list[i], list[j]] = [list[j]!, list[i]!];
  }
  return list;
}
