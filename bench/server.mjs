// A tiny static server on 127.0.0.1 (random port) for the browser benchmark: serves the
// repository root (so /dist/… and /facedata/…), plus pages held in memory. The same idea as
// tests/browser/harness.ts, in plain JavaScript so `node bench/run.mjs` needs no TypeScript.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, sep } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.svg': 'image/svg+xml',
};

export async function startServer(root) {
  const memory = new Map();
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const mem = memory.get(path);
    const file = normalize(join(root, path));
    if (mem === undefined && (!file.startsWith(root + sep) || !existsSync(file) || !statSync(file).isFile())) {
      res.writeHead(404, { 'content-type': 'text/plain' });
      res.end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
    if (mem !== undefined) res.end(mem);
    else createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    url: `http://127.0.0.1:${server.address().port}`,
    /** Serves `body` at `path` from memory. */
    file: (path, body) => memory.set(path, body),
    close: () => new Promise((resolve) => { server.closeAllConnections(); server.close(() => resolve()); }),
  };
}
