// `npm start`: builds the package (scripts/build.mjs) and the demo page (demo/demo.ts bundled
// with the project's own sources into demo/build/), then serves demo/, dist/ and facedata/ on
// 127.0.0.1. PORT picks the port; without it the first free one from 8080 up is used.
//
// Tests import startServer({ port: 0 }) and get { url, close } back.
import { build, context } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { dirname, extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { writeDefaultFace } from './default-face.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.dtd': 'application/xml-dtd; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};

/** URL prefix → directory. The first match wins; everything else comes from demo/. */
const MOUNTS = [
  ['/dist/', join(root, 'dist')],
  ['/facedata/', join(root, 'facedata')],
  ['/dtd/', join(root, 'dtd')],
  ['/', join(root, 'demo')],
];

const demoBuildOptions = {
  entryPoints: [join(root, 'demo/demo.ts')],
  outfile: join(root, 'demo/build/demo.js'),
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
  let ctx;
  if (watch) {
    ctx = await context(demoBuildOptions);
    await ctx.watch();
  }
  const server = createServer((req, res) => serveFile(req, res));
  const actualPort = await listen(server, port, host);
  const url = `http://${host}:${actualPort}/`;
  return {
    url,
    port: actualPort,
    async close() {
      await ctx?.dispose();
      server.closeAllConnections?.();
      await new Promise((resolve) => server.close(() => resolve()));
    },
  };
}

function listen(server, port, host) {
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      resolve(server.address().port);
    });
  });
}

function serveFile(req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { Allow: 'GET, HEAD' }).end();
    return;
  }
  let path;
  try {
    path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
  } catch {
    res.writeHead(400).end('bad request');
    return;
  }
  if (path.endsWith('/')) path += 'index.html';
  const file = resolveFile(path);
  if (!file) {
    res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end(`not found: ${path}\n`);
    return;
  }
  res.writeHead(200, {
    'Content-Type': TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
    'Content-Length': statSync(file).size,
    'Cache-Control': 'no-store',
  });
  if (req.method === 'HEAD') res.end();
  else createReadStream(file).pipe(res);
}

/** Maps a URL path to a file inside one of the mounts, never outside them. */
function resolveFile(path) {
  for (const [prefix, dir] of MOUNTS) {
    if (!path.startsWith(prefix)) continue;
    const file = normalize(join(dir, path.slice(prefix.length)));
    if (file !== dir && !file.startsWith(dir + sep)) return undefined;
    if (existsSync(file) && statSync(file).isFile()) return file;
    if (prefix !== '/') return undefined;
  }
  return undefined;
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
  console.log('(demo/ is rebuilt on change; Ctrl+C stops)');
  const stop = () => server.close().then(() => process.exit(0));
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === normalize(process.argv[1])) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}
