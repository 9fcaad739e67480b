// The small static HTTP server behind `npm start`, the browser tests and the benchmark: files
// from mounted directories (never outside them), plus files held in memory, on 127.0.0.1.
import { createReadStream, existsSync, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, sep } from 'node:path';

export const TYPES = {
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

const typeOf = (path) => TYPES[extname(path).toLowerCase()] ?? 'application/octet-stream';

/**
 * Starts serving. `mounts`: [URL prefix, directory] pairs, the first match wins (a miss under
 * '/' is a 404; under another prefix too). `index`: a path ending in '/' serves its index.html.
 * `routes`: path → (req, res) handler, ahead of everything (the dev server's event stream).
 * `html`: rewrites each HTML file served (the dev server adds its reload script).
 * Resolves to { url (no trailing slash), port, file(path, body, type?), close() }; rejects
 * when the port cannot be had (EADDRINUSE).
 */
export async function startStaticServer({ mounts, port = 0, host = '127.0.0.1', index = false, routes = {}, html }) {
  const memory = new Map();
  const resolveFile = (path) => {
    for (const [prefix, dir] of mounts) {
      if (!path.startsWith(prefix)) continue;
      const file = normalize(join(dir, path.slice(prefix.length)));
      if (file !== dir && !file.startsWith(dir + sep)) return undefined;
      if (existsSync(file) && statSync(file).isFile()) return file;
      if (prefix !== '/') return undefined;
    }
    return undefined;
  };
  const server = createServer((req, res) => {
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
    if (Object.hasOwn(routes, path)) {
      routes[path](req, res);
      return;
    }
    const mem = memory.get(path);
    if (mem) {
      res.writeHead(200, { 'Content-Type': mem.type, 'Cache-Control': 'no-store' });
      res.end(req.method === 'HEAD' ? undefined : mem.body);
      return;
    }
    if (index && path.endsWith('/')) path += 'index.html';
    const file = resolveFile(path);
    if (!file) {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end(`not found: ${path}\n`);
      return;
    }
    if (html && typeOf(file).startsWith('text/html')) {
      const body = Buffer.from(html(readFileSync(file, 'utf8')));
      res.writeHead(200, { 'Content-Type': typeOf(file), 'Content-Length': body.length, 'Cache-Control': 'no-store' });
      res.end(req.method === 'HEAD' ? undefined : body);
      return;
    }
    res.writeHead(200, {
      'Content-Type': typeOf(file),
      'Content-Length': statSync(file).size,
      'Cache-Control': 'no-store',
    });
    if (req.method === 'HEAD') res.end();
    else createReadStream(file).pipe(res);
  });
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      resolve();
    });
  });
  const actual = server.address().port;
  return {
    url: `http://${host}:${actual}`,
    port: actual,
    /** Serves `body` at `path` from memory, ahead of the files. */
    file(path, body, type = TYPES[extname(path).toLowerCase()] ?? 'text/plain; charset=utf-8') {
      memory.set(path, { body, type });
    },
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}
