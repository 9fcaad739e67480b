// Build: (1) compile the built-in face from facedata/ into src/faces/generated/default-face.ts,
// (2) every module as its own file in dist/esm/ (what the package exports: bundlers tree-shake
// it and split the lazily loaded parts), (3) the one-file builds for a page without a bundler:
// src/bundle.ts into dist/grimace-face.js and the light entry src/element/entry.ts into
// dist/grimace-face.element.js (+ its lazily loaded files), (4) custom-elements.json from the
// element's source, (5) .d.ts types into dist/types. Skipped when dist/ was built from the same
// inputs (scripts/build-cache.mjs); `--force` builds anyway. Everything it says goes to stderr,
// so that `npm pack --json` (which runs it first) prints only its JSON.
import { build } from 'esbuild';
import { minify } from 'terser';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';
import { common, lazy, lazyFiles } from './build-config.mjs';
import { writeDefaultFace } from './default-face.mjs';
import { writeCustomElementsManifest } from './custom-elements.mjs';
import { writeAttributeTypings } from './attribute-types.mjs';
import { packageBuildState, writeStamp } from './build-cache.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const t0 = performance.now();

// Generated from the element's attribute table before the inputs are hashed (it is one of them).
writeAttributeTypings(root);
const state = packageBuildState(root);
if (state.fresh && !process.argv.includes('--force')) {
  console.error('dist/ is up to date: no source changed since it was built (`npm run build -- --force` rebuilds)');
  process.exit(0);
}

await writeDefaultFace(root);

/** An esbuild plugin: in the one-file build, the worker crowd starts the worker's one-file build. */
const workerFile = {
  name: 'crowd-worker-file',
  setup(b) {
    b.onLoad({ filter: /crowd-bands\.ts$/ }, (a) => {
      const source = readFileSync(a.path, 'utf8');
      if (!source.includes("new URL('./crowd-worker.js', import.meta.url)"))
        throw new Error('build: crowd-bands.ts no longer starts ./crowd-worker.js as the build expects');
      return {
        contents: source.replace(
          "new URL('./crowd-worker.js', import.meta.url)",
          "new URL('./grimace-face.crowd-worker.js', import.meta.url)",
        ),
        loader: 'ts',
      };
    });
  },
};
rmSync(join(root, 'dist'), { recursive: true, force: true });
mkdirSync(join(root, 'dist'), { recursive: true });
// The package's modules, one file each, so that importing a few functions costs only those.
await build({
  ...common,
  bundle: false,
  entryPoints: sourceFiles(join(root, 'src')),
  outbase: join(root, 'src'),
  outdir: join(root, 'dist/esm'),
});
// The full module: everything in one self-contained file (dynamic imports are inlined), and the
// worker a worker crowd starts, self-contained too, next to it (under its one-file name).
await build({
  ...common,
  entryPoints: [join(root, 'src/bundle.ts')],
  outfile: join(root, 'dist/grimace-face.js'),
  plugins: [workerFile],
});
await build({
  ...common,
  minify: true,
  entryPoints: [join(root, 'src/crowd/crowd-worker.ts')],
  outfile: join(root, 'dist/grimace-face.crowd-worker.js'),
});

// The light entry: the element with the built-in face, minified, and its lazily loaded files.
const light = { ...common, minify: true };
await build({
  ...light,
  entryPoints: [join(root, 'src/element/entry.ts')],
  outfile: join(root, 'dist/grimace-face.element.js'),
  plugins: [lazyFiles],
});
await shrink(join(root, 'dist/grimace-face.element.js'));
for (const [source, file] of Object.values(lazy)) {
  await build({ ...light, entryPoints: [join(root, source)], outfile: join(root, 'dist', file) });
  await shrink(join(root, 'dist', file));
}
function sourceFiles(dir) {
  return readdirSync(dir, { recursive: true })
    .filter((f) => f.endsWith('.ts') && !f.endsWith('.d.ts') && f !== 'bundle.ts')
    .map((f) => join(dir, f));
}

/**
 * A second pass with terser over esbuild's minified output: its compressor (three passes) and
 * mangler find what esbuild's single pass leaves, about 0.6 KB gzip of the element bundle.
 * esbuild stays the bundler (fast, TypeScript); terser only rewrites the finished file.
 */
async function shrink(file) {
  const { code } = await minify(readFileSync(file, 'utf8'), {
    module: true,
    ecma: 2020,
    compress: { passes: 3 },
    mangle: true,
  });
  writeFileSync(file, code);
}

writeCustomElementsManifest(root);
execFileSync(
  process.execPath,
  [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.json'), '--emitDeclarationOnly'],
  { stdio: ['ignore', 2, 2] },
);
writeStamp(state.stamp, state.hash);
console.error(
  `built dist/grimace-face.js and dist/grimace-face.element.js in ${Math.round(performance.now() - t0)} ms`,
);
