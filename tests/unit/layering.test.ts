// The source tree's layering: data flows one way (Facedata → core → renderers → views, element
// and crowds → entries), so a module may import from its own folder or from a folder below it,
// never from one above, and no files or folders import each other in a circle. The layers (and
// the parts of a folder kept apart) are declared once, here; a new folder must be placed in the
// table before it can be imported.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const SRC = join(ROOT, 'src');

/** Packages of this repository that use the library: they import its public entries by name, never a file of src/. */
const APPLICATIONS = ['study', 'jspsych'];

/** Each folder of src/ and its floor: a module imports only from its own floor or lower ones. */
const LAYERS: Readonly<Record<string, number>> = {
  facedata: 0,
  core: 1,
  faces: 2,
  render: 2,
  life: 2, // the life engine: DOM-free, it runs in workers
  speech: 2, // the speech engine (timelines, the mouth, English, audio): DOM-free, it runs in workers
  identity: 2, // identities: the parameter table, the short code, the seeded generator, applyIdentity; DOM-free
  element: 3,
  crowd: 4,
  '.': 5, // the entries: index.ts, bundle.ts, tools.ts
};

/** Parts of one folder that may not import another: the XML scanner knows nothing of the readers and the writer that use it. */
const APART: readonly (readonly [from: RegExp, to: RegExp])[] = [
  [/^facedata\/xml(\.ts$|\/)/, /^facedata\/(read(\.ts$|\/)|write\.ts$)/],
];

type Graph = ReadonlyMap<string, readonly string[]>;

function sourceFiles(dir: string, root = SRC, names = /\.ts$/): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((d) => {
    const path = join(dir, d.name);
    if (d.isDirectory())
      return d.name === 'node_modules' || d.name.startsWith('.') ? [] : sourceFiles(path, root, names);
    return names.test(d.name) ? [relative(root, path)] : [];
  });
}

// Static imports and re-exports, `import type` included, and dynamic import() of a literal.
const SPECIFIER = /(?:^|\n)\s*(?:import|export)\b[^'";]*?from\s*['"]([^'"]+)['"]|\bimport\(\s*['"]([^'"]+)['"]\s*\)/g;

/** The files of src/ each file imports (relative specifiers only: packages are outside the tree). */
function importGraph(): Graph {
  const graph = new Map<string, string[]>();
  for (const file of sourceFiles(SRC)) {
    const code = readFileSync(join(SRC, file), 'utf8');
    const targets: string[] = [];
    for (const m of code.matchAll(SPECIFIER)) {
      const spec = m[1] ?? m[2]!;
      if (!spec.startsWith('.')) continue;
      targets.push(relative(SRC, resolve(SRC, dirname(file), spec)).replace(/\.js$/, '.ts'));
    }
    graph.set(file, targets);
  }
  return graph;
}

/** The relative imports of `file` (a path from the repository root) that reach into src/. */
function libraryInsides(file: string, code: string): string[] {
  return [...code.matchAll(SPECIFIER)]
    .map((m) => m[1] ?? m[2]!)
    .filter((spec) => spec.startsWith('.') && !relative(SRC, resolve(ROOT, dirname(file), spec)).startsWith('..'))
    .map((spec) => `${file} → ${spec}`);
}

/** A file's folder, or the file itself where LAYERS places it on its own. */
const folderOf = (file: string): string => (file.includes('/') ? file.slice(0, file.indexOf('/')) : '.');

/** Imports that run up a floor, or into a folder the table does not place. */
function upwardImports(graph: Graph): string[] {
  const wrong: string[] = [];
  for (const [from, targets] of graph) {
    const floor = LAYERS[folderOf(from)];
    for (const to of targets) {
      const target = LAYERS[folderOf(to)];
      if (floor === undefined || target === undefined) wrong.push(`${from} → ${to}: a folder not in LAYERS`);
      else if (target > floor) wrong.push(`${from} → ${to}: ${folderOf(to)} is above ${folderOf(from)}`);
    }
  }
  return wrong;
}

/** Imports between parts of a folder that APART keeps apart. */
function crossings(graph: Graph): string[] {
  return [...graph].flatMap(([from, targets]) =>
    targets.filter((to) => APART.some(([a, b]) => a.test(from) && b.test(to))).map((to) => `${from} → ${to}`),
  );
}

/** The strongly connected components of more than one node, or a node importing itself (Tarjan). */
function circles(graph: Graph): string[][] {
  let next = 0;
  const index = new Map<string, number>(),
    low = new Map<string, number>(),
    stack: string[] = [],
    on = new Set<string>();
  const found: string[][] = [];
  const visit = (v: string): void => {
    index.set(v, next);
    low.set(v, next++);
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!index.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) !== index.get(v)) return;
    const scc: string[] = [];
    let w: string;
    do {
      w = stack.pop()!;
      on.delete(w);
      scc.push(w);
    } while (w !== v);
    if (scc.length > 1 || (graph.get(v) ?? []).includes(v)) found.push(scc.sort());
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return found;
}

/** The graph of folders: one edge per pair of folders that files import across. */
function folderGraph(graph: Graph): Graph {
  const folders = new Map<string, Set<string>>();
  for (const [from, targets] of graph) {
    const f = folderOf(from);
    const set = folders.get(f) ?? new Set<string>();
    folders.set(f, set);
    for (const to of targets) if (folderOf(to) !== f) set.add(folderOf(to));
  }
  return new Map([...folders].map(([k, v]) => [k, [...v]]));
}

describe('the source tree imports one way', () => {
  const graph = importGraph();

  it('reads the tree: every relative import names a file of src/', () => {
    const files = new Set(graph.keys());
    const missing = [...graph].flatMap(([from, targets]) =>
      targets.filter((t) => !files.has(t)).map((t) => `${from} → ${t}`),
    );
    expect(graph.size).toBeGreaterThan(40);
    expect(missing).toEqual([]);
  });

  it('has no import that runs up a floor', () => {
    expect(upwardImports(graph)).toEqual([]);
  });

  it('keeps apart the parts of a folder that must not know each other', () => {
    expect(crossings(graph)).toEqual([]);
  });

  it('has no circle of files', () => {
    expect(circles(graph)).toEqual([]);
  });

  it('has no circle of folders', () => {
    expect(circles(folderGraph(graph))).toEqual([]);
  });

  it('finds an upward import, a crossing, a circle of files and a circle of folders when there is one', () => {
    const bad: Graph = new Map([
      ['core/a.ts', ['render/b.ts']],
      ['render/b.ts', ['render/c.ts']],
      ['render/c.ts', ['render/b.ts', 'core/a.ts']],
    ]);
    expect(upwardImports(bad)).toEqual(['core/a.ts → render/b.ts: render is above core']);
    expect(circles(bad)).toEqual([['core/a.ts', 'render/b.ts', 'render/c.ts']]);
    expect(circles(folderGraph(bad))).toEqual([['core', 'render']]);
    expect(
      crossings(new Map([['facedata/xml/markup.ts', ['facedata/read/context.ts', 'facedata/errors.ts']]])),
    ).toEqual(['facedata/xml/markup.ts → facedata/read/context.ts']);
  });
});

describe('the applications import the library by its package name', () => {
  it('has no relative import from an application into src/', () => {
    const files = APPLICATIONS.flatMap((app) => sourceFiles(join(ROOT, app), ROOT, /\.(ts|mts|mjs|js)$/));
    expect(files.filter((f) => f.startsWith('study/src/')).length).toBeGreaterThan(20);
    expect(files.flatMap((f) => libraryInsides(f, readFileSync(join(ROOT, f), 'utf8')))).toEqual([]);
  });

  it('finds one when there is one', () => {
    const code =
      "import { getDefaultFace } from '../../../src/index.js';\nimport { x } from '../../lib/read-export.mjs';\nconst y = await import('../../../src/faces/rosa.js');\nimport 'grimace-face';\n";
    expect(libraryInsides('study/src/study/read.ts', code)).toEqual([
      'study/src/study/read.ts → ../../../src/index.js',
      'study/src/study/read.ts → ../../../src/faces/rosa.js',
    ]);
    expect(libraryInsides('study/tests/x.test.ts', "import { openPglite } from '../src/db/pglite.js';")).toEqual([]);
  });
});
