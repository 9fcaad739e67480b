// The package as a consumer gets it: `npm pack` of this checkout, unpacked into a project of its
// own, then used from Node, from TypeScript (three module resolutions, React's JSX and a
// generic one) and from esbuild. Needs the build (`npm test` runs it first).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'esbuild';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const ROOT = join(import.meta.dirname, '../..');
const TSC = join(ROOT, 'node_modules/typescript/bin/tsc');
let dir: string;
let files: string[];

beforeAll(() => {
  if (!existsSync(join(ROOT, 'dist/esm/index.js')))
    throw new Error('dist/ is missing: run `npm run build` first (npm test does)');
  dir = mkdtempSync(join(tmpdir(), 'grimace-consumer-'));
  // --ignore-scripts: the build has run; prepack would only build again.
  const [packed] = JSON.parse(
    execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', dir], {
      cwd: ROOT,
      encoding: 'utf8',
    }),
  );
  files = packed.files.map((f: { path: string }) => f.path).sort();
  const target = join(dir, 'node_modules/grimace-face');
  mkdirSync(target, { recursive: true });
  execFileSync('tar', ['-xzf', join(dir, packed.filename), '-C', target, '--strip-components=1']);
  // What a React app has installed beside it (types only; the runtime test is in the browser).
  for (const dep of ['@types/react', 'csstype', 'preact']) {
    mkdirSync(join(dir, 'node_modules', dirname(dep)), { recursive: true });
    symlinkSync(join(ROOT, 'node_modules', dep), join(dir, 'node_modules', dep));
  }
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
}, 120_000);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

function dirname(path: string): string {
  return path.includes('/') ? path.slice(0, path.lastIndexOf('/')) : '.';
}

describe('npm pack', () => {
  it('has what a consumer needs, and nothing of the repository besides', () => {
    for (const f of [
      'LICENSE',
      'README.md',
      'package.json',
      'custom-elements.json',
      'dist/esm/index.js',
      'dist/esm/element/entry.js',
      'dist/types/index.d.ts',
      'dist/types/element/entry.d.ts',
      'dist/grimace-face.js',
      'dist/grimace-face.element.js',
      'dist/grimace-face.reader.js',
      'dist/grimace-face.canvas.js',
      'dist/grimace-face.crowd-worker.js',
      'dist/esm/crowd/crowd-worker.js',
      'types/react.d.ts',
      'types/jsx.d.ts',
      'types/preact.d.ts',
      'dtd/facedata.dtd',
      'facedata/index.json',
      'facedata/emotions.xml',
    ]) {
      expect(files).toContain(f);
    }
    expect(files.filter((f) => /^(src|tests|study|demo|bench|scripts|node_modules)\//.test(f))).toEqual([]);
  });

  it('docs/package.md lists every top-level entry of the package', () => {
    const page = readFileSync(join(ROOT, 'docs/package.md'), 'utf8');
    const section = /## What the package contains\n([\s\S]*?)(?:\n#|$)/.exec(page)?.[1] ?? '';
    expect(section).not.toBe('');
    const tops = [...new Set(files.map((f) => (f.includes('/') ? f.slice(0, f.indexOf('/') + 1) : f)))];
    for (const top of tops) expect(section, top).toContain('`' + top);
  });

  it('lists only runtime dependencies that run from node_modules (none)', () => {
    const pkg = JSON.parse(readFileSync(join(dir, 'node_modules/grimace-face/package.json'), 'utf8'));
    expect(pkg.dependencies ?? {}).toEqual({});
    expect(pkg.sideEffects).toEqual(expect.arrayContaining(['./dist/esm/element/entry.js']));
    expect(pkg.customElements).toBe('custom-elements.json');
  });
});

describe('from Node', () => {
  it('CommonJS code can require it (Node 20.19 and later load an ES module through require)', () => {
    const out = execFileSync(
      process.execPath,
      [
        '-e',
        `const { evaluate, getDefaultFace } = require('grimace-face'); console.log(Object.keys(evaluate(getDefaultFace(), { joy: 1 }).segments).length > 10)`,
      ],
      { cwd: dir, encoding: 'utf8', env: { ...process.env, NODE_NO_WARNINGS: '1' } },
    );
    expect(out.trim()).toBe('true');
  });

  it('imports, evaluates, renders, and registers nothing', () => {
    const script = `import { evaluate, getDefaultFace, renderSVG } from 'grimace-face';
      const g = evaluate(getDefaultFace(), { joy: 1 });
      console.log(JSON.stringify({ segments: Object.keys(g.segments).length > 10, svg: renderSVG(getDefaultFace(), { joy: 1 }).startsWith('<svg'), ce: typeof customElements, dtd: true }));`;
    const out = execFileSync(process.execPath, ['--input-type=module', '-e', script], { cwd: dir, encoding: 'utf8' });
    expect(JSON.parse(out)).toEqual({ segments: true, svg: true, ce: 'undefined', dtd: true });
    expect(existsSync(join(dir, 'node_modules/grimace-face/dtd/facedata.dtd'))).toBe(true);
    const resolved = execFileSync(
      process.execPath,
      [
        '--input-type=module',
        '-e',
        `console.log(import.meta.resolve('grimace-face/dtd/facedata.dtd'), import.meta.resolve('grimace-face/custom-elements.json'))`,
      ],
      { cwd: dir, encoding: 'utf8' },
    );
    expect(resolved).toMatch(/dtd\/facedata\.dtd .*custom-elements\.json/);
  });
});

const CONSUMER_TS = `import { evaluate, getDefaultFace, type EmotionSet } from 'grimace-face';
import { Grimace, defineGrimaceFace, type GrimaceFaceElement } from 'grimace-face/element';

defineGrimaceFace();
const set: EmotionSet = { joy: 0.75 };
evaluate(getDefaultFace(), set);
const el: GrimaceFaceElement = document.querySelector('grimace-face')!;
el.addEventListener('emotionset', (e) => { const emotions: Record<string, number> = e.detail.emotions; return emotions; });
el.addEventListener('error', (e) => { const message: string = e.detail.message; return message; });
el.addEventListener('loadcomplete', (e) => e.detail.urls.length);
el.addEventListener('click', (e) => e.clientX); // the platform's events keep their types
el.skin = 'tan';
el.skin = '#a0522d';
// @ts-expect-error: not a skin tone
el.skin = 'purple';
// @ts-expect-error: emotionset's detail has no blob
el.addEventListener('emotionset', (e) => e.detail.blob);
const g = new Grimace(document.body);
g.addEventListener('capturecomplete', (e) => e.detail.blob.size);
void el.capture('png', { pixelRatio: 2 });
`;

const REACT_TSX = `import type {} from 'grimace-face/react';
import type { GrimaceFaceElement } from 'grimace-face/element';
import { useRef } from 'react';

export function App() {
  const ref = useRef<GrimaceFaceElement>(null);
  return <grimace-face ref={ref} emotions={{ joy: 0.5 }} fade={0.4} skin="tan" aria-label="Sam" style={{ width: 120 }}
    onemotionset={(e) => console.log(e.detail.emotions)} onerror={(e) => console.log(e.detail.message)} />;
}
// @ts-expect-error: not a skin tone
export const bad = <grimace-face skin="purple" />;
`;

const GENERIC_TSX = `import type {} from 'grimace-face/jsx';
declare function h(tag: string, props: unknown, ...children: unknown[]): unknown;
export const face = <grimace-face emotions="joy:0.5" mood="0.2 0.1" onloadcomplete={(e) => e.detail.face} />;
// @ts-expect-error: fade is a number or a string
export const bad = <grimace-face fade={[1]} />;
`;

function tsc(name: string, compilerOptions: Record<string, unknown>, sources: Record<string, string>): string {
  const project = join(dir, name);
  mkdirSync(project, { recursive: true });
  for (const [file, text] of Object.entries(sources)) writeFileSync(join(project, file), text);
  writeFileSync(
    join(project, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        strict: true,
        noEmit: true,
        target: 'ES2022',
        lib: ['ES2022', 'DOM', 'DOM.Iterable'],
        skipLibCheck: false,
        types: [],
        ...compilerOptions,
      },
      include: Object.keys(sources),
    }),
  );
  try {
    return execFileSync(process.execPath, [TSC, '-p', project], { cwd: project, encoding: 'utf8' });
  } catch (e) {
    return String((e as { stdout?: string }).stdout ?? e);
  }
}

const PREACT_TSX = `import type {} from 'grimace-face/preact';
export const face = <grimace-face emotions="joy:0.5" onloadcomplete={(e) => e.detail.face} />;
// @ts-expect-error: fade is a number or a string
export const bad = <grimace-face fade={[1]} />;
`;

describe('from TypeScript', () => {
  it.each([
    ['bundler', { module: 'ESNext', moduleResolution: 'bundler' }],
    ['nodenext', { module: 'NodeNext', moduleResolution: 'nodenext' }],
    ["node10 (TypeScript's default for CommonJS)", { module: 'CommonJS' }],
  ])('types the element, its events and skins with moduleResolution %s', (name, options) => {
    expect(tsc('ts-' + name.split(' ')[0], options, { 'consumer.ts': CONSUMER_TS })).toBe('');
  });

  it('types <grimace-face> in React 19 TSX: attributes, ref, event props', () => {
    expect(
      tsc('ts-react', { module: 'ESNext', moduleResolution: 'bundler', jsx: 'react-jsx' }, { 'app.tsx': REACT_TSX }),
    ).toBe('');
  });

  it('types <grimace-face> in a JSX with the global namespace', () => {
    expect(
      tsc(
        'ts-jsx',
        { module: 'ESNext', moduleResolution: 'bundler', jsx: 'react', jsxFactory: 'h' },
        { 'generic.tsx': GENERIC_TSX },
      ),
    ).toBe('');
  });

  it('types <grimace-face> in Preact TSX (its own JSX namespace)', () => {
    expect(
      tsc(
        'ts-preact',
        { module: 'ESNext', moduleResolution: 'bundler', jsx: 'react-jsx', jsxImportSource: 'preact' },
        { 'app.tsx': PREACT_TSX },
      ),
    ).toBe('');
  });

  it('the checks can fail: a wrong event detail is an error', () => {
    const out = tsc(
      'ts-fails',
      { module: 'ESNext', moduleResolution: 'bundler' },
      {
        'wrong.ts': `import type { GrimaceFaceElement } from 'grimace-face';\ndeclare const el: GrimaceFaceElement;\nel.addEventListener('emotionset', (e) => e.detail.blob);\n`,
      },
    );
    expect(out).toMatch(/error TS2339: Property 'blob' does not exist/);
  });
});

describe('from esbuild', () => {
  const bundle = async (code: string, options: Record<string, unknown> = {}) => {
    const entry = join(dir, `entry-${Math.random().toString(36).slice(2)}.js`);
    writeFileSync(entry, code);
    const out = await build({
      entryPoints: [entry],
      bundle: true,
      format: 'esm',
      minify: true,
      write: false,
      outdir: join(dir, 'out'),
      absWorkingDir: dir,
      logLevel: 'silent',
      ...options,
    });
    return out.outputFiles;
  };

  it('importing the core costs only the core, and registers nothing', async () => {
    const [core] = await bundle(
      `import { evaluate, getDefaultFace } from 'grimace-face'; console.log(evaluate(getDefaultFace(), { joy: 1 }));`,
    );
    const [all] = await bundle(`import * as G from 'grimace-face'; console.log(G);`);
    expect(core!.text).not.toContain('customElements');
    expect(core!.text).not.toContain('<svg');
    expect(gzipSync(core!.contents).length).toBeLessThan(gzipSync(all!.contents).length * 0.45);
  });

  it('a tree-shaken bundle keeps every option of what it imports (inline overlays of renderSVG)', async () => {
    const [out] = await bundle(
      `import { renderSVG, getDefaultFace } from 'grimace-face'; console.log(renderSVG(getDefaultFace(), { joy: 1 }, { overlays: 'inline' }));`,
      { platform: 'node' },
    );
    const file = join(dir, 'inline-bundle.mjs');
    writeFileSync(file, out!.text);
    const svg = execFileSync(process.execPath, [file], { encoding: 'utf8' });
    expect(svg).toMatch(/^<svg/);
    expect(svg).not.toContain('<image');
    expect(svg.split('<svg').length - 1).toBeGreaterThan(1); // the hair, inline as a nested <svg>
  });

  it('with --splitting, the light entry loads the Facedata reader only on demand (plain --bundle inlines it, as documented)', async () => {
    const code = `import 'grimace-face/element';`;
    const split = await bundle(code, { splitting: true });
    const entry = split.find((f) => f.path.endsWith('.js') && /entry-/.test(f.path))!;
    // What the entry loads at once: itself and the chunks it imports statically.
    const staticFiles = new Set([entry.path]);
    for (const m of entry.text.matchAll(/from"\.\/([\w.-]+\.js)"|import"\.\/([\w.-]+\.js)"/g))
      staticFiles.add(join(dir, 'out', m[1] ?? m[2]!));
    const first = split
      .filter((f) => staticFiles.has(f.path))
      .map((f) => f.text)
      .join('\n');
    const reader = 'a Facedata file has a <facedata> element';
    expect(split.some((f) => f.text.includes(reader))).toBe(true);
    expect(first).not.toContain(reader);
    expect(first).toContain('customElements');
    const [inlined] = await bundle(code);
    expect(inlined!.text).toContain(reader);
  });
});
