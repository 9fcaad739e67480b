#!/usr/bin/env node
// Contact sheets of a face, rendered to PNG with Chromium, for looking at expressions by eye.
//
//   node scripts/sheet.mjs [--debug] [--face a.xml b.xml ...] [--out DIR] [--size PX]
//
// Writes into DIR (default: sheets/ in the repository, which git ignores):
//   emotions.png  neutral, then each of the face's emotions at 0.25, 0.5, 0.75 and 1 (a row each)
//   pairs.png     every pair of two emotions, both at 0.75
//   mixes.png     every pair as an uneven mix, 1 + 0.35 and 0.35 + 1
//   small.png     neutral and every emotion at 0.5, 0.75 and 1, at 64 px (avatar size)
// --debug draws the renderer's debug layer (muscles, nodes) and adds "-debug" to the names.
// --face renders another face: its Facedata files, in load order (overlay images are read from
// next to the files). Without it, the built-in face (getDefaultFace) is used.
// Uses dist/grimace-face.js: run `npm run build` first (`npm run sheet` does).
import { readFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve, extname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchChromium } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const HOST = 'http://grimace-sheet.invalid';

function usage(message) {
  if (message) console.error(`sheet: ${message}`);
  console.error('usage: node scripts/sheet.mjs [--debug] [--face a.xml b.xml ...] [--out DIR] [--size PX]');
  process.exit(message ? 2 : 0);
}

function parseArgs(argv) {
  const opts = { debug: false, face: [], out: join(root, 'sheets'), size: 200 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--debug') opts.debug = true;
    else if (a === '--help' || a === '-h') usage();
    else if (a === '--out') {
      if (!argv[i + 1]) usage('--out needs a directory');
      opts.out = resolve(argv[++i]);
    } else if (a === '--size') {
      opts.size = Number(argv[++i]);
      if (!(opts.size >= 64 && opts.size <= 1000)) usage('--size must be a number of pixels from 64 to 1000');
    } else if (a === '--face') {
      while (argv[i + 1] && !argv[i + 1].startsWith('--')) opts.face.push(resolve(argv[++i]));
      if (opts.face.length === 0) usage('--face needs one or more Facedata files');
    } else usage(`unknown argument ${JSON.stringify(a)}`);
  }
  return opts;
}

const opts = parseArgs(process.argv.slice(2));
const modulePath = join(root, 'dist/grimace-face.js');
if (!existsSync(modulePath)) usage('dist/grimace-face.js is missing: run `npm run build` first');
const { parseFacedata, getDefaultFace, renderSVG } = await import(pathToFileURL(modulePath).href);

// The face. Files given with --face get http URLs on a private host, which the page serves from
// disk, so overlays given relative to their Facedata file load like they would on a web page.
let face;
try {
  face = opts.face.length
    ? parseFacedata(opts.face.map((file) => ({ xml: readFileSync(file, 'utf8'), url: HOST + '/fs' + pathToFileURL(file).pathname })))
    : getDefaultFace();
} catch (e) {
  console.error(e.message);
  process.exit(1);
}
const emotions = [...face.emotions];
if (emotions.length === 0) usage('the face defines no emotions');

const escape = (s) => s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
const label = (set) => {
  const parts = Object.entries(set).map(([e, v]) => `${e} ${v}`);
  return parts.length ? parts.join(' + ') : 'neutral';
};
let cellId = 0;
function cell(set, size) {
  const svg = renderSVG(face, set, { debug: opts.debug, idPrefix: `c${cellId++}`, onWarning: (m) => console.warn(`sheet: ${m}`) });
  return `<figure style="width:${size}px"><div class="face" style="height:${Math.round(size * 1.2)}px">${svg}</div>` +
    `<figcaption${size < 100 ? ' class="small"' : ''}>${escape(label(set))}</figcaption></figure>`;
}
function grid(rows, size, title) {
  const body = rows.map((row) => `<div class="row">${row.map((set) => cell(set, size)).join('')}</div>`).join('');
  return `<section><h1>${escape(title)}</h1>${body}</section>`;
}

const pairs = [];
for (let i = 0; i < emotions.length; i++) for (let j = i + 1; j < emotions.length; j++) pairs.push([emotions[i], emotions[j]]);
const chunk = (list, n) => Array.from({ length: Math.ceil(list.length / n) }, (_, k) => list.slice(k * n, k * n + n));

const sheets = {
  emotions: grid([[{}], ...emotions.map((e) => [0.25, 0.5, 0.75, 1].map((v) => ({ [e]: v })))], opts.size, 'neutral; each emotion at 0.25, 0.5, 0.75, 1'),
  pairs: grid(chunk(pairs.map(([a, b]) => ({ [a]: 0.75, [b]: 0.75 })), 5), opts.size, 'pairs at 0.75'),
  mixes: grid(chunk(pairs.flatMap(([a, b]) => [{ [a]: 1, [b]: 0.35 }, { [a]: 0.35, [b]: 1 }]), 6), opts.size, 'uneven mixes: 1 + 0.35'),
  small: grid([[{}], ...[0.5, 0.75, 1].map((v) => emotions.map((e) => ({ [e]: v })))], 64, 'at 64 px: neutral; every emotion at 0.5, 0.75, 1'),
};

const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  // Serve the --face files' directories (overlay images); the 2009 convention of URLs without an
  // extension is handled by the renderer (.svg), with .png as this server's fallback.
  await page.route(HOST + '/**', async (route) => {
    const url = new URL(route.request().url());
    if (url.pathname === '/sheet.html') return route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html>' });
    let file = decodeURIComponent(url.pathname.replace(/^\/fs/, ''));
    if (!existsSync(file) && extname(file) === '.svg' && existsSync(file.slice(0, -4) + '.png')) file = file.slice(0, -4) + '.png';
    if (!existsSync(file)) return route.fulfill({ status: 404, body: 'not found' });
    const type = { '.svg': 'image/svg+xml', '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.gif': 'image/gif', '.webp': 'image/webp' }[extname(file).toLowerCase()] ?? 'application/octet-stream';
    return route.fulfill({ status: 200, contentType: type, body: readFileSync(file) });
  });
  await page.goto(HOST + '/sheet.html');
  mkdirSync(opts.out, { recursive: true });
  const style = `body{margin:0;background:#fff;font:13px system-ui,sans-serif;color:#222}
    section{display:inline-block;padding:8px}h1{font-size:14px;margin:0 0 6px}
    .row{display:flex;gap:6px;margin-bottom:6px}figure{margin:0;border:1px solid #ddd;background:#fff}
    .face svg{width:100%;height:100%;display:block}figcaption{text-align:center;padding:2px 0 4px}
    figcaption.small{font-size:9px;white-space:nowrap;overflow:hidden}`;
  for (const [name, html] of Object.entries(sheets)) {
    await page.setContent(`<!doctype html><html><head><style>${style}</style></head><body>${html}</body></html>`, { waitUntil: 'load' });
    await page.evaluate(() => document.fonts.ready);
    const file = join(opts.out, `${name}${opts.debug ? '-debug' : ''}.png`);
    await page.locator('section').screenshot({ path: file });
    console.log(file);
  }
} finally {
  await browser.close();
}
