// `npm start`: builds the package (scripts/build.mjs) and the demo pages (demo/demo.ts, demo/crowd.ts and the
// face editor, demo/editor/main.ts, bundled with the project's own sources into demo/build/),
// then serves demo/, dist/ and facedata/ on 127.0.0.1 (the editor at /editor.html). PORT picks the port; without it the first free one from 8080 up is used.
//
// Tests import startServer({ port: 0 }) and get { url, close } back.
import { build, context } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeDefaultFace } from './default-face.mjs';
import { startStaticServer } from './static-server.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

/** URL prefix → directory. The first match wins; everything else comes from demo/. */
const MOUNTS = [
  ['/dist/', join(root, 'dist')],
  ['/facedata/', join(root, 'facedata')],
  ['/dtd/', join(root, 'dtd')],
  ['/', join(root, 'demo')],
];

// The demo page, the face editor (demo/editor.html) and the editor's checks worker.
const demoBuildOptions = {
  entryPoints: {
    demo: join(root, 'demo/demo.ts'),
    crowd: join(root, 'demo/crowd.ts'), // demo/crowd.html: 100 faces at once
    // the worker crowd's worker, next to crowd.js (createWorkerCrowd starts ./crowd-worker.js)
    'crowd-worker': join(root, 'src/element/crowd-worker.ts'),
    editor: join(root, 'demo/editor/main.ts'),
    'editor-checks': join(root, 'demo/editor/checks-worker.ts'),
  },
  outdir: join(root, 'demo/build'),
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  sourcemap: true,
  legalComments: 'none',
  logLevel: 'warning',
};

/**
 * Builds what the page needs. `full` also runs the package build (dist/ and its types), as
 * `npm run build` does; otherwise only the built-in face module and the demo bundle are made.
 */
export async function buildDemo({ full = false } = {}) {
  if (full) {
    execFileSync(process.execPath, [join(root, 'scripts/build.mjs')], { stdio: 'inherit', cwd: root });
  } else {
    await writeDefaultFace(root);
  }
  await build(demoBuildOptions);
}

/** Serves the demo. Options: port (0 = any free port), host, build ('full' | 'demo' | false), watch. */
export async function startServer({ port = 0, host = '127.0.0.1', build: mode = 'demo', watch = false } = {}) {
  if (mode) await buildDemo({ full: mode === 'full' });
  // The port first: a busy one (main() then tries the next) must not leave a watcher behind.
  const server = await startStaticServer({ mounts: MOUNTS, port, host, index: true });
  let ctx;
  if (watch) {
    ctx = await context(demoBuildOptions);
    await ctx.watch();
  }
  return {
    url: `${server.url}/`,
    port: server.port,
    async close() {
      await ctx?.dispose();
      await server.close();
    },
  };
}

async function main() {
  const t0 = performance.now();
  const fixed = process.env.PORT !== undefined && process.env.PORT !== '';
  await buildDemo({ full: true });
  let server;
  for (let port = fixed ? Number(process.env.PORT) : 8080; ; port++) {
    try {
      server = await startServer({ port, build: false, watch: true });
      break;
    } catch (e) {
      if (fixed || e?.code !== 'EADDRINUSE' || port > 8180) throw e;
    }
  }
  console.log(`grimace-face demo ready in ${Math.round(performance.now() - t0)} ms: ${server.url}`);
  console.log(`the face editor: ${server.url}editor.html`);
  console.log('(demo/ is rebuilt on change; Ctrl+C stops)');
  const stop = () => server.close().then(() => process.exit(0));
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
  // npm does not pass every way of stopping it on (a kill of npm itself): when the process that
  // started this one is gone, stop too, rather than keep the port.
  const parent = process.ppid;
  setInterval(() => { if (process.ppid !== parent) stop(); }, 1000).unref();
}

if (process.argv[1] && fileURLToPath(import.meta.url) === normalize(process.argv[1])) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}
