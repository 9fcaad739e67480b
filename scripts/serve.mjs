// `npm start`: brings the package (scripts/build.mjs) and the demo pages (demo/demo.ts, demo/crowd.ts, demo/talk.ts, demo/people.ts and the
// face editor, demo/editor/main.ts, bundled with the project's own sources into demo/build/) up
// to date, each only when one of its inputs changed (scripts/build-cache.mjs), then serves demo/,
// dist/ and facedata/ on 127.0.0.1 (the editor at /editor.html) and rebuilds demo/build/ on
// change. `npm run dev` (--dev) also reloads the open pages after each rebuild. PORT picks the
// port; without it the first free one from 8080 up is used.
//
// Tests import startServer({ port: 0 }) and get { url, close } back.
import { build, context } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { hashInputs, packageBuildState, versionOf } from './build-cache.mjs';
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
    talk: join(root, 'demo/talk.ts'), // demo/talk.html: a face that talks
    people: join(root, 'demo/people.ts'), // demo/people.html: 48 people, each a link to the demo
    // the worker crowd's worker, next to crowd.js (createWorkerCrowd starts ./crowd-worker.js)
    'crowd-worker': join(root, 'src/crowd/crowd-worker.ts'),
    editor: join(root, 'demo/editor/main.ts'),
    'editor-checks': join(root, 'demo/editor/checks-worker.ts'),
  },
  outdir: join(root, 'demo/build'),
  absWorkingDir: root,
  metafile: true,
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  sourcemap: true,
  legalComments: 'none',
  logLevel: 'warning',
};

// The demo bundle's stamp: the files esbuild read for it (from its metafile) with their hashes,
// and the options and esbuild's version. All the same, and the outputs there: nothing to build.
const DEMO_STAMP = join(root, 'node_modules/.cache/grimace/demo-build.json');
const demoKey = () => `esbuild@${versionOf(root, 'esbuild')} ${JSON.stringify(demoBuildOptions)}`;

function demoIsFresh() {
  if (!existsSync(DEMO_STAMP)) return false;
  try {
    const stamp = JSON.parse(readFileSync(DEMO_STAMP, 'utf8'));
    if (stamp.key !== demoKey() || !stamp.outputs.every((o) => existsSync(join(root, o)))) return false;
    return Object.entries(stamp.inputs).every(
      ([file, hash]) => existsSync(join(root, file)) && hashInputs(root, [join(root, file)]) === hash,
    );
  } catch {
    return false;
  }
}

function writeDemoStamp(metafile) {
  const inputs = Object.fromEntries(
    Object.keys(metafile.inputs)
      .filter((f) => !f.includes(':'))
      .map((f) => [f, hashInputs(root, [join(root, f)])]),
  );
  mkdirSync(dirname(DEMO_STAMP), { recursive: true });
  writeFileSync(DEMO_STAMP, JSON.stringify({ key: demoKey(), outputs: Object.keys(metafile.outputs), inputs }));
}

/**
 * Brings what the page needs up to date. `full` also brings the package (dist/ and its types)
 * up to date, as `npm run build` does; otherwise only the built-in face module is made when the
 * package is not current. Either way the demo bundle is built only when an input changed.
 */
export async function buildDemo({ full = false } = {}) {
  const fresh = packageBuildState(root).fresh;
  if (full && fresh) {
    console.error('dist/ is up to date: no source changed since it was built');
  } else if (full) {
    execFileSync(process.execPath, [join(root, 'scripts/build.mjs')], {
      stdio: ['ignore', 'inherit', 'inherit'],
      cwd: root,
    });
  } else {
    await writeDefaultFace(root);
  }
  if (demoIsFresh()) return;
  const result = await build(demoBuildOptions);
  writeDemoStamp(result.metafile);
}

/** What a dev page runs: reload when the server says the bundle was rebuilt. */
const RELOAD_SCRIPT = `<script type="module">new EventSource('/__dev/events').addEventListener('reload', () => location.reload());</script>`;

/**
 * Serves the demo. Options: port (0 = any free port), host, build ('full' | 'demo' | false),
 * watch (rebuild demo/build/ on change), reload (implies watch: pages reload after a rebuild;
 * `onRebuild(ms, errors)` is told of each rebuild).
 */
export async function startServer({
  port = 0,
  host = '127.0.0.1',
  build: mode = 'demo',
  watch = false,
  reload = false,
  onRebuild,
} = {}) {
  if (mode) await buildDemo({ full: mode === 'full' });
  const clients = new Set();
  const routes = reload
    ? {
        '/__dev/events': (req, res) => {
          res.writeHead(200, {
            'Content-Type': 'text/event-stream',
            'Cache-Control': 'no-store',
            Connection: 'keep-alive',
          });
          res.write(': connected\n\n');
          clients.add(res);
          req.on('close', () => clients.delete(res));
        },
      }
    : {};
  const html = reload
    ? (text) => (text.includes('</body>') ? text.replace('</body>', `${RELOAD_SCRIPT}</body>`) : text + RELOAD_SCRIPT)
    : undefined;
  // The port first: a busy one (main() then tries the next) must not leave a watcher behind.
  const server = await startStaticServer({ mounts: MOUNTS, port, host, index: true, routes, html });
  let ctx;
  if (watch || reload) {
    // The watcher's first build only confirms what is there: no page reloads for it, and the
    // server is ready once it is done, so that every later change is a rebuild.
    let started = 0,
      builds = 0,
      firstDone;
    const first = new Promise((resolve) => {
      firstDone = resolve;
    });
    const report = {
      name: 'rebuilt',
      setup(b) {
        b.onStart(() => {
          started = performance.now();
        });
        b.onEnd((result) => {
          if (result.metafile) writeDemoStamp(result.metafile);
          if (builds++ === 0) return firstDone();
          onRebuild?.(performance.now() - started, result.errors);
          if (result.errors.length === 0) for (const res of clients) res.write('event: reload\ndata: {}\n\n');
        });
      },
    };
    ctx = await context({ ...demoBuildOptions, plugins: [report] });
    await ctx.watch();
    await first;
  }
  return {
    url: `${server.url}/`,
    port: server.port,
    async close() {
      await ctx?.dispose();
      for (const res of clients) res.end();
      await server.close();
    },
  };
}

async function main() {
  const t0 = performance.now();
  const fixed = process.env.PORT !== undefined && process.env.PORT !== '';
  const dev = process.argv.includes('--dev');
  await buildDemo({ full: true });
  let server;
  const onRebuild = (ms, errors) => {
    console.log(
      errors.length
        ? `demo rebuild failed (${errors.length} error${errors.length === 1 ? '' : 's'}): the pages keep the last good build`
        : `demo rebuilt in ${Math.round(ms)} ms${dev ? ', pages reloading' : ''}`,
    );
  };
  for (let port = fixed ? Number(process.env.PORT) : 8080; ; port++) {
    try {
      server = await startServer({ port, build: false, watch: true, reload: dev, onRebuild });
      break;
    } catch (e) {
      if (fixed || e?.code !== 'EADDRINUSE' || port > 8180) throw e;
    }
  }
  console.log(`grimace-face demo ready in ${Math.round(performance.now() - t0)} ms: ${server.url}`);
  console.log(`the face editor: ${server.url}editor.html`);
  console.log(
    dev
      ? '(demo/ is rebuilt on change and open pages reload; Ctrl+C stops)'
      : '(demo/ is rebuilt on change; Ctrl+C stops)',
  );
  const stop = () => server.close().then(() => process.exit(0));
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
  // npm does not pass every way of stopping it on (a kill of npm itself): when the process that
  // started this one is gone, stop too, rather than keep the port.
  const parent = process.ppid;
  setInterval(() => {
    if (process.ppid !== parent) stop();
  }, 1000).unref();
}

if (process.argv[1] && fileURLToPath(import.meta.url) === normalize(process.argv[1])) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}
