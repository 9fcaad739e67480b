// Where the element bundle's bytes go: its source modules grouped by stage, with their
// minified size (esbuild's metafile) and their share of the gzip size. A module's gzip share
// is not a file of its own (gzip finds repeats across modules), so it is measured by removal:
// gzip of the bundle minus gzip of the bundle without that group's code. The shares add up
// to about the whole; what they show is which stage to look at.
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';
import { common, lazyFiles } from '../scripts/build-config.mjs';

const GROUPS = [
  ['built-in face data (generated, incl. the hair SVG)', /^src\/faces\/generated\//],
  [
    'built-in face decoder and the format tables',
    /^src\/faces\/(default-face|built-in-faces|create-face)\.ts$|^src\/core\/compact-format\.ts$|^src\/facedata\/types\.ts$/,
  ],
  ['core (compile, evaluate, mappings, splines)', /^src\/core\//],
  ['render (scene, live renderer, brush, fills, paths)', /^src\/render\//],
  [
    'Grimace API (grimace and its parts: state, view, loop, loads, events, fades)',
    /^src\/element\/(grimace|state|fade|ticker|render-adapter|shown|frame-loop|parts|part|events|loader|captures|placement|label|view-factory|random-emotion)\.ts$/,
  ],
  ['<grimace-face> element and attribute parsing', /^src\/element\/|^src\/facedata\/emotion-syntax\.ts$/],
  ['Facedata rules the core shares (names, limits, the image-URL rule)', /^src\/facedata\//],
];

/** Rows [label, minified bytes, gzip share] for the element entry, built as the build does (esbuild stage). */
export async function elementBreakdown(root) {
  const options = {
    ...common,
    write: false,
    absWorkingDir: root,
    entryPoints: ['src/element/entry.ts'],
    outfile: 'out.js',
    plugins: [lazyFiles],
  };
  const minified = await build({ ...options, minify: true, metafile: true });
  const inputs = Object.values(minified.metafile.outputs)[0].inputs;
  // The same bundle with identifiers and syntax minified but its `// src/…` module comments
  // kept, so each module's code can be cut out for the removal measure.
  const text = (await build({ ...options, minifyIdentifiers: true, minifySyntax: true })).outputFiles[0].text;
  const parts = text.split(/^(?=\/\/ src\/)/m).map((p) => ({ path: /^\/\/ (\S+)/.exec(p)?.[1] ?? '', code: p }));
  const gz = (s) => gzipSync(s, { level: 9 }).length;
  const whole = gz(text);
  const scale = gz(minified.outputFiles[0].text) / whole; // whitespace-minified vs not
  const groupOf = (path) => {
    const g = GROUPS.findIndex(([, re]) => re.test(path));
    if (g < 0) throw new Error(`size breakdown: ${path} is in no stage; add it to GROUPS`);
    return g;
  };
  return GROUPS.map(([label], g) => {
    const bytes = Object.entries(inputs)
      .filter(([p]) => groupOf(p) === g)
      .reduce((n, [, v]) => n + v.bytesInOutput, 0);
    const without = parts
      .filter((p) => groupOf(p.path) !== g)
      .map((p) => p.code)
      .join('');
    return [label, bytes, Math.round((whole - gz(without)) * scale)];
  });
}
