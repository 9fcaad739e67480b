// Builds the plugin: (1) each module as its own ES module in dist/ (for bundlers; jspsych and
// grimace-face stay imports), (2) dist/index.global.js, one file for a page without a bundler
// (it reads jsPsych from the global jsPsychModule, as jsPsych's own plugins do), (3) .d.ts types.
// `node scripts/build.mjs --no-types` skips (3), for tests that need only the code.
import { build } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { readdirSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = join(dirname(fileURLToPath(import.meta.url)), '..');

/** An esbuild plugin: `import … from 'jspsych'` reads the global jsPsychModule. */
const jsPsychGlobal = {
  name: 'jspsych-global',
  setup(b) {
    b.onResolve({ filter: /^jspsych$/ }, () => ({ path: 'jspsych', namespace: 'jspsych-global' }));
    b.onLoad({ filter: /.*/, namespace: 'jspsych-global' }, () => ({
      contents:
        "if (typeof jsPsychModule === 'undefined') throw new Error('@grimace-face/jspsych: load jsPsych (its dist/index.browser.min.js) before this plugin');\nexport const ParameterType = jsPsychModule.ParameterType;",
      loader: 'js',
    }));
  },
};

export async function buildPlugin({ types = true } = {}) {
  const t0 = performance.now();
  rmSync(join(here, 'dist'), { recursive: true, force: true });
  const common = { target: 'es2022', legalComments: 'none', logLevel: 'warning' };
  const sources = readdirSync(join(here, 'src'))
    .filter((f) => f.endsWith('.ts') && f !== 'global.ts')
    .map((f) => join(here, 'src', f));
  await build({ ...common, entryPoints: sources, outdir: join(here, 'dist'), format: 'esm', bundle: false });
  await build({
    ...common,
    entryPoints: [join(here, 'src/global.ts')],
    outfile: join(here, 'dist/index.global.js'),
    format: 'iife',
    bundle: true,
    plugins: [jsPsychGlobal],
  });
  if (types) {
    const tsc = createRequire(import.meta.url).resolve('typescript/bin/tsc');
    execFileSync(process.execPath, [tsc, '-p', join(here, 'tsconfig.json')], { stdio: 'inherit' });
  }
  return performance.now() - t0;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const ms = await buildPlugin({ types: !process.argv.includes('--no-types') });
  console.log(`built @grimace-face/jspsych in ${Math.round(ms)} ms`);
}
