// A bounded, seeded fuzz run over the built-in face's files (the full fuzzer is `npm run fuzz`),
// the cases earlier runs found, kept as regression fixtures in tests/fixtures/fuzz/, and the
// fuzzer itself: the CLI catches hangs, runaway allocation and exceptions, and what it saves replays.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error: plain ES module shared with scripts/fuzz.mjs
import { caseFor, checkCase, fuzz, minimize } from '../../scripts/fuzz/engine.mjs';
// @ts-expect-error: plain ES module shared with scripts/fuzz.mjs
import { rng } from '../../scripts/fuzz/mutate.mjs';
import * as lib from '../../src/index.js';

const root = join(__dirname, '../..');
type Source = { url: string; xml: string };
const read = (dir: string, files: string[]): Source[] =>
  files.map((url) => ({ url, xml: readFileSync(join(dir, url), 'utf8') }));
const builtin = read(join(root, 'facedata'), JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files);

describe('fuzzing the loader, core and renderer', () => {
  it('turns 300 mutated faces into clean faces or located FacedataErrors', () => {
    // No time limit per case here: on a busy machine the clock says nothing about the code (a
    // hang still ends at the test's timeout; `npm run fuzz` runs each case under a time limit).
    const r = fuzz(lib, builtin, { runs: 300, seed: 20261212, maxCaseMs: Infinity });
    const report = r.failures.map(
      (f: { seed: number; applied: string[]; reason: string }) =>
        `seed ${f.seed} (${f.applied.join('; ')}): ${f.reason}`,
    );
    expect(report).toEqual([]);
    // The run exercised both paths: some mutants still load, some are rejected.
    expect(r.accepted).toBeGreaterThan(0);
    expect(r.rejected).toBeGreaterThan(0);
  }, 600_000);

  const fixtures = join(root, 'tests/fixtures/fuzz');
  const cases = existsSync(fixtures)
    ? readdirSync(fixtures).filter((d) => existsSync(join(fixtures, d, 'files.json')))
    : [];
  it.each(cases)('regression case %s stays handled', (name) => {
    const dir = join(fixtures, name);
    const result = checkCase(lib, read(dir, JSON.parse(readFileSync(join(dir, 'files.json'), 'utf8'))));
    expect(result.failure).toBeUndefined();
  });
});

describe('fuzzing the attribute grammars (emotions, fade)', () => {
  const PIECES = [
    'joy',
    'anger',
    'x',
    '__proto__',
    'constructor',
    ':',
    '=',
    '%',
    '0',
    '1',
    '0.5',
    '.5',
    '1e-3',
    '1e999',
    '-',
    '+',
    'NaN',
    'Infinity',
    ' ',
    ',',
    ';',
    '\t',
    '\n',
    '\u00a0',
    '日本',
    '<b>',
    '"',
    "'",
    '&',
    's',
    'ms',
    '1e308',
    '0x1',
    '',
    '100%',
    '50%',
  ];

  it('5000 random texts: a plain set of finite values in [0, 1], or an EmotionsSyntaxError; never anything else', () => {
    const r = rng(20261213);
    const bad: string[] = [];
    for (let i = 0; i < 5000; i++) {
      let text = '';
      for (let k = r.int(12); k > 0; k--) text += r.pick(PIECES);
      try {
        const set = lib.parseEmotions(text);
        if (Object.getPrototypeOf(set) !== Object.prototype) bad.push(`${JSON.stringify(text)}: not a plain object`);
        for (const [name, v] of Object.entries(set)) {
          if (!(typeof v === 'number' && v >= 0 && v <= 1)) bad.push(`${JSON.stringify(text)}: ${name} = ${v}`);
          if (name === '' || /[\s,;:=%]/.test(name) || name === '__proto__')
            bad.push(`${JSON.stringify(text)}: name ${JSON.stringify(name)}`);
        }
        // What formats parses back to the same set.
        expect(lib.parseEmotions(lib.formatEmotions(set))).toEqual(
          Object.fromEntries(Object.entries(set).filter(([, v]) => v > 0)),
        );
      } catch (e) {
        if (!(e instanceof lib.EmotionsSyntaxError))
          bad.push(`${JSON.stringify(text)}: threw ${(e as Error)?.name}: ${(e as Error)?.message}`);
      }
      try {
        const seconds = lib.parseFadeTime(text);
        if (!(Number.isFinite(seconds) && seconds >= 0)) bad.push(`fade ${JSON.stringify(text)}: ${seconds}`);
      } catch (e) {
        if (!(e instanceof TypeError)) bad.push(`fade ${JSON.stringify(text)}: threw ${(e as Error)?.name}`);
      }
    }
    expect(bad).toEqual([]);
  });
});

describe('the fuzzer', () => {
  const tmp = mkdtempSync(join(tmpdir(), 'grimace-fuzz-'));
  afterAll(() => rmSync(tmp, { recursive: true, force: true }));
  // A stand-in library: hangs, allocates without bound or throws a TypeError on cue.
  const fake = join(tmp, 'lib.mjs');
  writeFileSync(
    fake,
    `export class FacedataError extends Error {}
export function parseFacedata(sources) {
  const all = sources.map((s) => s.xml).join('');
  if (all.includes('HANG')) for (;;);
  if (all.includes('GROW')) { const a = []; for (;;) a.push(new Array(1e5).fill(1.5)); }
  throw new TypeError('not a real library');
}
export const evaluate = () => ({}), renderSVG = () => '<svg/>';
`,
  );
  const cli = (...args: string[]): { code: number; out: string } => {
    try {
      return {
        code: 0,
        out: execFileSync(process.execPath, [join(root, 'scripts/fuzz.mjs'), '--lib', fake, ...args], {
          encoding: 'utf8',
          stdio: 'pipe',
        }),
      };
    } catch (e) {
      const err = e as { status: number; stdout: string };
      return { code: err.status, out: err.stdout };
    }
  };
  const caseDir = (name: string, xml: string): string => {
    const dir = join(tmp, name);
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, 'files.json'), '["a.xml"]');
    writeFileSync(join(dir, 'a.xml'), xml);
    return dir;
  };

  it('reports a hang and an unbounded allocation as failures, in a worker with limits', () => {
    const hang = cli('--replay', caseDir('hang', '<facedata><!-- HANG --></facedata>'), '--timeout', '1000');
    expect(hang).toEqual({ code: 1, out: 'FAIL: hang: no result within 1000 ms\n' });
    const grow = cli('--replay', caseDir('grow', '<facedata><!-- GROW --></facedata>'), '--memory', '64');
    expect(grow).toEqual({
      code: 1,
      out: 'FAIL: unbounded allocation: the case used more than the 64 MB heap limit\n',
    });
  });

  it('saves each failing case so that it replays, byte for byte', () => {
    const out = join(tmp, 'failures');
    const run = cli('--runs', '3', '--seed', '41', '--workers', '1', '--out', out);
    expect(run.code).toBe(1);
    expect(run.out).toMatch(/FAIL seed 41 \(.*\): threw TypeError: not a real library/);
    expect(run.out).toContain('3 failures');
    for (const seed of [41, 42, 43]) {
      const dir = join(out, String(seed));
      const saved = read(dir, JSON.parse(readFileSync(join(dir, 'files.json'), 'utf8')));
      expect(saved).toEqual(caseFor(builtin, seed).sources);
      expect(cli('--replay', dir)).toEqual({ code: 1, out: 'FAIL: threw TypeError: not a real library\n' });
    }
  }); // (six Node processes: the suite's outer bound, not a shorter one)

  it('judges the rendered SVG: non-finite numbers, script and malformed markup fail; names that look like numbers do not', () => {
    const face = [{ url: 'a.xml', xml: readFileSync(join(root, 'tests/fixtures/minimal.xml'), 'utf8') }];
    const rendering = (svg: string) => checkCase({ ...lib, renderSVG: () => svg }, face);
    expect(rendering('<svg><path data-segment="Infinity" class="NaN" d="M0 0"/></svg>')).toEqual({
      outcome: 'accepted',
    });
    expect(rendering('<svg><path d="M0 NaN"/></svg>').failure).toMatch(/^SVG contains NaN/);
    expect(rendering('<svg><g transform="scale(Infinity)"/></svg>').failure).toMatch(/^SVG contains Infinity/);
    expect(rendering('<svg><script>alert(1)</script></svg>').failure).toMatch(/script/);
    expect(rendering('<svg><path onload="x"/></svg>').failure).toMatch(/event handler/);
    expect(rendering('<svg><path style="fill:url(http://x)"/></svg>').failure).toMatch(/url\(\)/);
    expect(rendering('<svg><path d="M0 0"></svg>').failure).toMatch(/not well-formed/);
  });

  it('minimises a failing case to the part that fails', () => {
    // A face whose overlay URL is not refused by a (deliberately) broken check would fail; here
    // the failure is a thrown TypeError for any face containing a <segment>.
    const picky = {
      ...lib,
      parseFacedata: (s: Source[]) => {
        if (s.some((x) => x.xml.includes('<segment'))) throw new TypeError('segment');
        return lib.parseFacedata(s);
      },
    };
    const small = minimize(picky, builtin, 'threw TypeError: segment');
    expect(small).toHaveLength(1);
    expect(small[0]!.xml.length).toBeLessThan(300);
    expect(checkCase(picky, small).failure).toBe('threw TypeError: segment');
  });
});
