// The reader's cost grows linearly with its input, whatever the input. For each stage
// (the XML scan, which checks the limits and builds the element tree in one pass; readFacedata as
// a whole; attribute value parsing) inputs built to hurt are read at ×1, ×2, ×4 … ×64 of a base
// size, and the time at ×64 must stay within 2.5 times 8 × the time at ×8: linear is about 8,
// quadratic about 64. The time is the process's CPU time, not the clock's: other processes on
// the two cores (the other test files, a browser) then do not count, and the best of a few runs
// is taken.
// A single run over BUDGET_MS of CPU time ends a shape at once: a quadratic scan would otherwise
// run for minutes at ×64 (the scan this replaced took ~6 s for an 80,000-character name). CPU
// time, so that a busy machine, which stretches the clock's time, does not end a linear one.
import { describe, expect, it } from 'vitest';
import { FacedataError } from '../../src/facedata/errors.js';
import { readFacedata } from '../../src/facedata/read.js';
import { parseColor, parseNumber, trimXmlSpace } from '../../src/facedata/values.js';
import { decodeReferences, parseXml } from '../../src/facedata/xml.js';

const SCALES = [1, 2, 4, 8, 16, 32, 64] as const;
const REPEAT = 3;
/** The largest linear run takes tens of milliseconds of CPU time; a run of over a second is not linear. */
const BUDGET_MS = 1000;
/** Linear is ~8; quadratic ~64. */
const MAX_RATIO = 8 * 2.5;
/**
 * Timing shares two cores with whatever else runs (other test files, a browser): a shape that
 * fails is measured again, twice at most. A stage that is not linear fails every time.
 */
const TIMED = { retry: 2 } as const;

type Shape = readonly [name: string, make: (k: number) => string];

/** CPU time of this process in ms (all its threads: the collector's work counts, waiting does not). */
function cpuMs(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/**
 * Best CPU time (ms) at each scale, or the scale at which one run went over the budget. The scales
 * go up one by one, so that a quadratic stage is caught at a small one; ×8 is timed again after
 * ×64, so that both run with the heap that ×64 grew (a first collection of the old generation
 * would otherwise fall between them and count as growth).
 */
function measure(
  make: (k: number) => string,
  run: (input: string) => void,
): { times: Map<number, number>; overAt?: number; overMs?: number } {
  const times = new Map<number, number>();
  for (const k of [...SCALES, 8]) {
    const input = make(k);
    let best = Infinity;
    for (let r = 0; r < (k === 8 || k === 64 ? REPEAT : 1); r++) {
      const cpu = cpuMs();
      run(input);
      const ms = cpuMs() - cpu;
      if (ms > BUDGET_MS) return { times, overAt: k, overMs: ms };
      best = Math.min(best, ms);
    }
    times.set(k, best); // the second ×8 replaces the first
  }
  return { times };
}

function expectLinear(make: (k: number) => string, run: (input: string) => void): void {
  const { times, overAt, overMs } = measure(make, run);
  const shown = [...times].map(([k, ms]) => `×${k} ${ms.toFixed(2)} ms`).join(', ');
  if (process.env.COMPLEXITY_LOG)
    console.log(`${expect.getState().currentTestName}: ${shown}; ratio ${(times.get(64)! / times.get(8)!).toFixed(1)}`);
  expect(overAt, `one run at ×${overAt} took ${overMs?.toFixed(0)} ms of CPU time (${shown})`).toBeUndefined();
  const ratio = times.get(64)! / Math.max(times.get(8)!, 0.01);
  expect(ratio, `×64 / ×8 = ${ratio.toFixed(1)} (${shown})`).toBeLessThan(MAX_RATIO);
}

const xmlStage = (input: string): void => void parseXml(input, 'x.xml');
const readStage = (input: string): void => {
  try {
    readFacedata([input]);
  } catch (e) {
    if (!(e instanceof FacedataError)) throw e;
  }
};

const rep = (s: string, n: number): string => s.repeat(Math.max(1, Math.round(n)));

// Each base size keeps ×64 under the file's limits (5,000,000 characters, 50,000 elements),
// except where going over a limit is the point.
const HOSTILE: readonly Shape[] = [
  // Runs of one character.
  ['"<" run', (k) => rep('<', 16_000 * k)],
  ['"<" run inside the root', (k) => '<facedata>' + rep('<', 16_000 * k)],
  ['"a" run (text)', (k) => '<facedata>' + rep('a', 16_000 * k) + '</facedata>'],
  ['spaces', (k) => '<facedata>' + rep(' ', 16_000 * k) + '</facedata>'],
  ['"&" run in text', (k) => '<facedata>' + rep('&', 16_000 * k) + '</facedata>'],
  ['double quotes after =', (k) => '<facedata x=' + rep('"', 16_000 * k)],
  ['single quotes in a value', (k) => "<facedata><a b='x" + rep('"', 16_000 * k)],
  // Long names: an unfinished tag, an end tag, an attribute name, a whole element.
  ['long tag name, no ">"', (k) => '<facedata><' + rep('a', 16_000 * k)],
  ['long end-tag name', (k) => '<facedata></' + rep('a', 16_000 * k)],
  ['long attribute name', (k) => '<facedata><a ' + rep('b', 16_000 * k)],
  ['long name, closed', (k) => '<facedata><' + rep('a', 16_000 * k) + '/></facedata>'],
  ['whitespace inside a tag', (k) => '<facedata><a' + rep(' ', 16_000 * k)],
  ['"=" run inside a tag', (k) => '<facedata><a b' + rep('=', 16_000 * k)],
  // Unclosed constructs.
  ['unclosed comment', (k) => '<facedata><!--' + rep('-a', 8_000 * k)],
  ['unclosed CDATA', (k) => '<facedata><![CDATA[' + rep(']', 16_000 * k)],
  ['unclosed processing instruction', (k) => '<facedata><?pi ' + rep('?', 16_000 * k)],
  ['unclosed attribute value', (k) => '<facedata><a b="' + rep('x', 16_000 * k)],
  ['unclosed tags', (k) => '<facedata>' + rep('<a', 8_000 * k)],
  ['unclosed DOCTYPE', (k) => '<!DOCTYPE facedata [' + rep('<!ELEMENT a ANY>', 1_000 * k)],
  ['"[" run in a DOCTYPE', (k) => '<!DOCTYPE facedata ' + rep('[', 16_000 * k)],
  ['unknown "<!" constructs', (k) => '<facedata>' + rep('<![x', 4_000 * k)],
  // Structure: at and over the limits.
  ['end tags that close nothing', (k) => '<facedata>' + rep('</a>', 4_000 * k)],
  ['nesting over the limit', (k) => rep('<a>', 8_000 * k)],
  ['many attributes in one tag', (k) => '<facedata' + rep(' a="1"', 3_000 * k) + '/>'],
  ['repeated attribute', (k) => '<facedata><a' + rep(' b="1"', 3_000 * k)],
  ['the <![x ]]> bypass', (k) => '<facedata><![xxxxxx ]]>' + rep('<feature/>', 1_500 * k) + '</facedata>'],
  ['the <!x/> bypass', (k) => '<facedata><!x/>' + rep('<feature/>', 1_500 * k) + '</facedata>'],
];

// Files that pass the scan, so that the tree and the reader do all their work.
const WELL_FORMED: readonly Shape[] = [
  ['many elements', (k) => '<facedata>' + rep('<feature/>', 700 * k) + '</facedata>'],
  [
    'nesting at the limit, wide',
    (k) => '<facedata>' + rep('<a>', 30) + rep('<b/>', 700 * k) + rep('</a>', 30) + '</facedata>',
  ],
  [
    'many attributes on many elements',
    (k) =>
      `<facedata>${rep(`<feature${Array.from({ length: 100 }, (_, i) => ` a${i}="${i}"`).join('')}/>`, 7 * k)}</facedata>`,
  ],
  [
    'long attribute values',
    (k) => `<facedata>${rep(`<emotion id="e" label="${'x'.repeat(9_999)}"/>`, 2 * k)}</facedata>`,
  ],
  [
    'references in attribute values',
    (k) => `<facedata>${rep(`<emotion id="e" label="${'&amp;&#65;&#x42;'.repeat(600)}"/>`, 2 * k)}</facedata>`,
  ],
  ['comments and PIs', (k) => `<facedata>${rep('<!-- a - b --><?pi x?>', 1_000 * k)}</facedata>`],
  [
    'many undefined muscles',
    (k) =>
      `<facedata><feature><segment id="s" color="0x0" width="1" alpha="1"><spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>${rep('<addmuscle group="g" muscle="m" weight="1"/>', 200 * k)}</segment></feature></facedata>`,
  ],
  [
    'many dangling point refs',
    (k) =>
      `<facedata><feature>${rep('<segment id="s" color="0x0" width="1" alpha="1"><spline type="line"><point ref="p"/><point x="q" y="0"/></spline></segment>', 50 * k)}</feature></facedata>`,
  ],
  ['long ids, all the same', (k) => `<facedata>${rep(`<emotion id="${'e'.repeat(5_000)}"/>`, 2 * k)}</facedata>`],
  [
    'many morph moves to nowhere',
    (k) =>
      `<facedata><morph id="m">${rep('<move segment="s" node="0" dx="1"/><move muscle="x" dx="1"/><move fill="f" grow="1"/><tension muscle="y" value="1"/>', 60 * k)}</morph></facedata>`,
  ],
  [
    'many default styles of one kind, all the same id',
    (k) =>
      `<facedata>${rep('<style kind="hair" id="h" default="true"><overlay id="o" url="a.svg"/></style>', 100 * k)}</facedata>`,
  ],
];

describe('the well-formed shapes', () => {
  it('pass the scan, so that the tree and the reader are measured too', () => {
    for (const [name, make] of WELL_FORMED) expect(parseXml(make(64), 'x.xml'), name).toBeDefined();
  });
});

describe('the XML scan (parseXml) is linear', () => {
  for (const [name, make] of [...HOSTILE, ...WELL_FORMED]) it(name, TIMED, () => expectLinear(make, xmlStage));
});

describe('readFacedata as a whole is linear', () => {
  for (const [name, make] of [...HOSTILE.filter((_, i) => i % 3 === 0), ...WELL_FORMED])
    it(name, TIMED, () => expectLinear(make, readStage));
});

describe('attribute value parsing is linear', () => {
  // Values are at most LIMITS.attributeLength (10,000) characters: ×64 of 150. Each is parsed
  // many times over, so that a run lasts long enough to time.
  const TIMES = 1000;
  const many =
    (f: (text: string) => unknown) =>
    (input: string): void => {
      for (let i = 0; i < TIMES; i++) f(input);
    };
  const VALUES: readonly [string, (k: number) => string, (text: string) => unknown][] = [
    ['digits', (k) => rep('1', 150 * k), parseNumber],
    ['digits, then a letter', (k) => rep('1', 150 * k) + 'x', parseNumber],
    ['a long exponent, unfinished', (k) => '1e' + rep('1', 150 * k) + 'e', parseNumber],
    ['dots', (k) => rep('.', 150 * k), parseNumber],
    ['a theme name without its colour', (k) => rep('a', 150 * k), parseColor],
    ['a theme name, then colons', (k) => 'a' + rep(':', 150 * k), parseColor],
    ['hex digits', (k) => '0x' + rep('f', 150 * k), parseColor],
    ['spaces around a word', (k) => rep(' ', 75 * k) + 'a' + rep(' ', 75 * k), trimXmlSpace],
    ['spaces inside', (k) => 'a' + rep(' ', 150 * k) + 'a', trimXmlSpace],
    ['"&" run', (k) => rep('&', 150 * k), decodeReferences],
    ['"&" run, then ";"', (k) => rep('&', 150 * k) + ';', decodeReferences],
    ['references', (k) => rep('&amp;', 30 * k), decodeReferences],
    ['long entity name', (k) => '&' + rep('a', 150 * k) + ';', decodeReferences],
  ];
  for (const [name, make, parse] of VALUES) it(name, TIMED, () => expectLinear(make, many(parse)));
});
