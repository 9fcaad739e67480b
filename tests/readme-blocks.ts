// The code blocks of the README and of every page under docs/, for the tests that run them
// (tests/unit/readme.test.ts in Node, tests/browser/readme.test.ts in Chromium), so that an
// example cannot drift from the code wherever it is written.
//
// Each ```js, ```ts or ```tsx block has a marker on the line before it saying how it is tested:
//   <!-- test: node -->      run as an ES module in Node, with the built package as `grimace-face`
//   <!-- test: browser -->   run in a page with a <grimace-face> element as `el` and the package
//   <!-- test: types -->     type-checked as a consumer's file (React's JSX types are there)
//   <!-- test: skip (why) --> not run, for a reason written there
// ```html and ```css blocks are shown in a page; ```sh blocks name npm scripts that must exist;
// ```xml and ```json blocks are only shown.
// A line `code // → value` checks that the expression `code` (or the variable a `const` line
// declares) equals `value`, a JavaScript literal in which `…` ends a number or a string that
// the actual value starts with, or a list that the actual list starts with; ' — ' starts a
// comment. Every such line must run: a block whose checks were skipped fails.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

export const ROOT = join(import.meta.dirname, '..');

export interface Block {
  /** The page it is in, relative to the repository: `README.md`, `docs/node.md`, … */
  readonly file: string;
  readonly lang: string;
  readonly mode: string;
  readonly code: string;
  /** 1-based line of the opening fence. */
  readonly line: number;
}

/** The pages whose blocks are tested: the README, then every page under docs/. */
export function docPages(): string[] {
  const pages = readdirSync(join(ROOT, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .sort();
  return ['README.md', ...pages.map((f) => `docs/${f}`)];
}

/** Every block of every page of docPages(), in order. */
export function docBlocks(): Block[] {
  return docPages().flatMap((file) => readmeBlocks(readFileSync(join(ROOT, file), 'utf8'), file));
}

/** Where a block is, for test names: `docs/node.md:5`. */
export const blockName = (block: Block): string => `${block.file}:${block.line}`;

export function readmeBlocks(text = readFileSync(join(ROOT, 'README.md'), 'utf8'), file = 'README.md'): Block[] {
  const lines = text.split('\n');
  const blocks: Block[] = [];
  for (let i = 0; i < lines.length; i++) {
    const open = /^```(\w*)\s*$/.exec(lines[i]!);
    if (!open) continue;
    let end = i + 1;
    while (end < lines.length && !/^```\s*$/.test(lines[end]!)) end++;
    const marker = /^<!-- test: (\w+)/.exec(lines[i - 1] ?? '');
    const lang = open[1]!;
    blocks.push({
      file,
      lang,
      mode: marker?.[1] ?? defaultMode(lang),
      code: lines.slice(i + 1, end).join('\n'),
      line: i + 1,
    });
    i = end;
  }
  return blocks;
}

function defaultMode(lang: string): string {
  if (lang === 'html' || lang === 'css') return 'browser';
  if (lang === 'sh') return 'scripts';
  if (lang === '') return 'skip';
  if (lang === 'xml' || lang === 'json') return 'shown';
  return 'unmarked';
}

/**
 * The block as a script that checks its `// →` lines: each becomes a call of __check(actual,
 * expected, line) after the statement. `imports` rewrites the import lines (for a page).
 */
export function checkedScript(block: Block, imports: (line: string) => string = (l) => l): string {
  return block.code
    .split('\n')
    .map((text, k) => {
      const line = block.line + 1 + k;
      if (/^\s*import\b/.test(text)) return imports(text);
      const m = /^(\s*)(.*?);?\s*\/\/ → (.*)$/.exec(text);
      if (!m) return text;
      const [, indent, code, expected] = m;
      const declared = /^(?:const|let|var)\s+(\w+)\s*=/.exec(code!);
      const statement = declared ? `${code};` : '';
      const actual = declared ? declared[1] : `(${code})`;
      // What follows ' — ' is commentary.
      return `${indent}${statement}__check(${actual}, ${JSON.stringify(expected!.split(' — ')[0]!.trim())}, ${line});`;
    })
    .join('\n');
}

/** The source of __check and its matcher, to put in front of a checked script (Node or page). */
export const CHECK_SOURCE = String.raw`
const __results = [];
function __pattern(text) {
  const js = text
    .replace(/, …\]/g, ', __REST]')
    .replace(/'([^'\\]*)…'/g, (_, s) => '__STR(' + JSON.stringify(s) + ')')
    .replace(/(-?\d+(?:\.\d+)?)…/g, (_, n) => '__NUM(' + JSON.stringify(n) + ')');
  return new Function('__REST', '__STR', '__NUM', 'return (' + js + ');')(
    { rest: true }, (s) => ({ prefix: s }), (n) => ({ number: n }));
}
function __match(actual, want) {
  if (want && typeof want === 'object' && 'prefix' in want) return typeof actual === 'string' && actual.startsWith(want.prefix);
  if (want && typeof want === 'object' && 'number' in want) return typeof actual === 'number' && String(actual).startsWith(want.number);
  if (Array.isArray(want)) {
    if (!Array.isArray(actual)) return false;
    const rest = want.length > 0 && want[want.length - 1] && want[want.length - 1].rest === true;
    const items = rest ? want.slice(0, -1) : want;
    if (rest ? actual.length < items.length : actual.length !== items.length) return false;
    return items.every((w, i) => __match(actual[i], w));
  }
  if (want && typeof want === 'object') {
    if (!actual || typeof actual !== 'object') return false;
    const keys = Object.keys(want);
    if (keys.length !== Object.keys(actual).length) return false;
    return keys.every((k) => __match(actual[k], want[k]));
  }
  return Object.is(actual, want);
}
function __check(actual, expected, line) {
  let ok = false;
  try { ok = __match(actual, __pattern(expected)); } catch (e) { expected += ' (unreadable: ' + e.message + ')'; }
  __results.push({ line, ok, expected, actual: (() => { try { return JSON.stringify(actual); } catch { return String(actual); } })() });
}
`;

/** How many `// →` checks the block has (each must have run). */
export function checkCount(block: Block): number {
  return block.code.split('\n').filter((l) => /\/\/ → /.test(l)).length;
}
