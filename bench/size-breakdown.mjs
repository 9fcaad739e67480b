// Where the element bundle's bytes go: its source modules grouped by stage, with their
// minified size (esbuild's metafile) and their share of the gzip size. A module's gzip share
// is not a file of its own (gzip finds repeats across modules), so it is measured by removal:
// gzip of the bundle minus gzip of the bundle without that group's code. The shares add up
// to about the whole; what they show is which stage to look at.
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';

const GROUPS = [
  ['built-in face data (generated, incl. the hair SVG)', /^src\/generated\//],
  ['built-in face decoder', /^src\/core\/(default-face|compact-format)\.ts$/],
  ['core (compile, evaluate, mappings, splines)', /^src\/core\//],
  ['render (scene, live renderer, brush, fills, paths)', /^src\/render\//],
  ['Grimace API (grimace, state, fade, ticker)', /^src\/element\/(grimace|state|fade|ticker|render-adapter)\.ts$/],
  ['<grimace-face> element and attribute parsing', /^src\/element\//],
];

/** Rows [label, minified bytes, gzip share] for the element entry, built as the build does (esbuild stage). */
export async function elementBreakdown(root) {
  const lazyExternal = {
    name: 'lazy-external',
    setup(b) {
      b.onResolve({ filter: /^\.\/(facedata-reader|capture|scene-debug)\.js$/ }, (a) => (a.kind === 'dynamic-import' ? { path: a.path, external: true } : undefined));
    },
  };
  const common = { bundle: true, format: 'esm', platform: 'neutral', target: 'es2022', mainFields: ['module', 'main'], legalComments: 'none', write: false, absWorkingDir: root, entryPoints: ['src/element/entry.ts'], outfile: 'out.js', plugins: [lazyExternal] };
  const minified = await build({ ...common, minify: true, metafile: true });
  const inputs = Object.values(minified.metafile.outputs)[0].inputs;
  // The same bundle with identifiers and syntax minified but its `// src/…` module comments
  // kept, so each module's code can be cut out for the removal measure.
  const text = (await build({ ...common, minifyIdentifiers: true, minifySyntax: true })).outputFiles[0].text;
  const parts = text.split(/^(?=\/\/ src\/)/m).map((p) => ({ path: /^\/\/ (\S+)/.exec(p)?.[1] ?? '', code: p }));
  const gz = (s) => gzipSync(s, { level: 9 }).length;
  const whole = gz(text);
  const scale = gz(minified.outputFiles[0].text) / whole; // whitespace-minified vs not
  const groupOf = (path) => GROUPS.findIndex(([, re]) => re.test(path));
  return GROUPS.map(([label], g) => {
    const bytes = Object.entries(inputs).filter(([p]) => groupOf(p) === g).reduce((n, [, v]) => n + v.bytesInOutput, 0);
    const without = parts.filter((p) => groupOf(p.path) !== g).map((p) => p.code).join('');
    return [label, bytes, Math.round((whole - gz(without)) * scale)];
  });
}
