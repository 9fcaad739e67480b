// The examples of the README and docs/*.md as tests (see tests/readme-blocks.ts for the markers): Node blocks run
// against the built package and their `// →` values are checked, typed blocks are type-checked
// as a consumer's file, npm commands exist, the source layout names real paths, and every
// export of the package is in docs/api.md's list. The page blocks run in tests/browser/readme.test.ts.
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHECK_SOURCE, ROOT, blockName, checkCount, checkedScript, docBlocks } from '../readme-blocks.js';

const blocks = docBlocks();
let dir: string;

beforeAll(() => {
  if (!existsSync(join(ROOT, 'dist/esm/index.js')))
    throw new Error('dist/ is missing: run `npm run build` first (npm test does)');
  dir = mkdtempSync(join(tmpdir(), 'grimace-readme-'));
  mkdirSync(join(dir, 'node_modules/@types'), { recursive: true });
  symlinkSync(ROOT, join(dir, 'node_modules/grimace-face'));
  for (const dep of ['@types/react', '@types/node', 'csstype', 'react', 'undici-types']) {
    if (existsSync(join(ROOT, 'node_modules', dep)))
      symlinkSync(join(ROOT, 'node_modules', dep), join(dir, 'node_modules', dep));
  }
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'readme', private: true, type: 'module' }));
  // Files the examples read and write, as a reader of the README would have them.
  cpSync(join(ROOT, 'facedata'), join(dir, 'facedata'), { recursive: true });
});

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('code blocks of the README and docs/', () => {
  it('every js, ts and tsx block says how it is tested', () => {
    expect(blocks.filter((b) => b.mode === 'unmarked').map(blockName)).toEqual([]);
    expect(blocks.filter((b) => b.mode === 'node').length).toBeGreaterThan(2);
  });

  for (const block of blocks.filter((b) => b.mode === 'node')) {
    it(`${blockName(block)}: runs in Node and gives what it says`, () => {
      const script = `${CHECK_SOURCE}\n${checkedScript(block)}\nconsole.log('__RESULTS' + JSON.stringify(__results));`;
      const file = join(dir, `block-${blockName(block).replace(/\W/g, '-')}.mjs`);
      writeFileSync(file, script);
      const out = execFileSync(process.execPath, [file], { cwd: dir, encoding: 'utf8' });
      const results = JSON.parse(out.slice(out.lastIndexOf('__RESULTS') + 9));
      expect(results.filter((r: { ok: boolean }) => !r.ok)).toEqual([]);
      expect(results).toHaveLength(checkCount(block));
    });
  }

  const typed = blocks.filter((b) => b.mode === 'types');
  it.skipIf(typed.length === 0)("the typed blocks type-check as a consumer's files", () => {
    const project = join(dir, 'types');
    mkdirSync(project, { recursive: true });
    const names = typed.map((b) => {
      const name = `block-${blockName(b).replace(/\W/g, '-')}.${b.lang === 'tsx' ? 'tsx' : 'ts'}`;
      // Each block is a module of its own; a bare script gets an export so its names stay local.
      writeFileSync(join(project, name), `${b.code}\nexport {};\n`);
      return name;
    });
    writeFileSync(
      join(project, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          strict: true,
          noEmit: true,
          target: 'ES2022',
          module: 'ESNext',
          moduleResolution: 'bundler',
          jsx: 'react-jsx',
          lib: ['ES2022', 'DOM', 'DOM.Iterable'],
          types: [],
          noUnusedLocals: false,
        },
        include: names,
      }),
    );
    let out = '';
    try {
      execFileSync(process.execPath, [join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', project], {
        cwd: project,
        encoding: 'utf8',
      });
    } catch (e) {
      out = String((e as { stdout?: string }).stdout);
    }
    expect(out).toBe('');
  });

  it('the npm commands it gives exist', () => {
    const scripts = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).scripts as Record<string, string>;
    const missing: string[] = [];
    for (const b of blocks.filter((x) => x.mode === 'scripts')) {
      for (const m of b.code.matchAll(/\bnpm (?:run ([\w:-]+)|(start|test))\b/g)) {
        const name = m[1] ?? m[2]!;
        if (!Object.hasOwn(scripts, name)) missing.push(`${blockName(b)}: npm run ${name}`);
      }
    }
    expect(missing).toEqual([]);
  });

  it('the layout of the source names paths that exist', () => {
    const layout = blocks.find((b) => b.mode === 'paths');
    expect(layout).toBeDefined();
    const paths = [...layout!.code.matchAll(/^\s*(\S+\/\S*|\S+\.\w+)\s/gm)].map((m) => m[1]!);
    expect(paths.length).toBeGreaterThan(10);
    expect(paths.filter((p) => !existsSync(join(ROOT, p)))).toEqual([]);
  });
});

describe('every export is documented', () => {
  it('each name the two entries export is in the export list of docs/api.md', async () => {
    const api = readFileSync(join(ROOT, 'docs/api.md'), 'utf8');
    const list = /## Every export\n([\s\S]*?)\n#/.exec(api)?.[1] ?? '';
    expect(list).not.toBe('');
    const names = new Set([
      ...Object.keys(await import(join(ROOT, 'dist/esm/index.js'))),
      ...Object.keys(await import(join(ROOT, 'dist/esm/element/entry.js'))),
    ]);
    expect([...names].filter((n) => !list.includes('`' + n)).sort()).toEqual([]);
  });
});
