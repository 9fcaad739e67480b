#!/usr/bin/env node
// Contact sheets of a face, rendered to PNG with Chromium, for looking at expressions by eye.
//
//   node scripts/sheet.mjs [--debug] [--face a.xml b.xml ... | --built-in NAME] [--only a,b] [--blends a+b,...] [--out DIR] [--size PX]
//
// Writes into DIR (default: sheets/ in the repository, which git ignores):
//   emotions.png  neutral, then each of the face's emotions at 0.25, 0.5, 0.75 and 1 (a row each)
//   pairs.png     every pair of two emotions, both at 0.75
//   mixes.png     every pair as an uneven mix, 1 + 0.35 and 0.35 + 1
//   small.png     neutral and every emotion at 0.5, 0.75 and 1, at 64 px (avatar size)
//   blends.png    (a face with the six primaries) each of their 15 pairs: the first alone at 0.75,
//                 the pair at 0.5, the pair at 0.75, the second alone at 0.75
//   ladder.png    (a face with the six primaries) neutral and each primary at 1, at 32, 48, 64,
//                 96 and 300 px, drawn at those sizes (one CSS pixel a device pixel)
//   actions.png   (a face with actions) every action at 1: both sides, .left, .right, a row each
//   expressions.png (a face with expressions) neutral, contempt at 0.5 and 1 (if the face has
//                 it), each named expression at 1
//   mood.png      (a face with the six basic emotions) the mood wheel: moodToEmotions at 12
//                 angles, at radius 1 and 0.5, neutral in the centre, the quadrants named
//   gaze.png      (a face with the gaze actions AU61-AU64) gaze directions on a 5 x 5 grid over
//                 -1..1 (x to the page's right, y up: the nine directions and those between),
//                 plain and with joy; for the default face, every built-in face that has gaze
//   visemes.png   (a face with visemes) every viseme at 1, a row each: plain, with joy 0.75 and
//                 with anger 0.75; for the default face, every built-in face that has visemes
// --debug draws the renderer's debug layer (muscles, nodes) and adds "-debug" to the names.
// --face renders another face: its Facedata files, in load order (overlay images are read from
// next to the files). --built-in NAME renders a built-in face (getBuiltInFace: "default",
// "rosa"); its sheets go to sheets/NAME/ unless --out says otherwise. Without either, the
// default face. --only blends,ladder renders only the sheets named; --blends joy+disgust,...
// keeps only those pairs on the blends sheet.
// Uses dist/grimace-face.js: run `npm run build` first (`npm run sheet` does).
import { readFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve, extname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchChromium } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const HOST = 'http://grimace-sheet.invalid';

function usage(message) {
  if (message) console.error(`sheet: ${message}`);
  console.error(
    'usage: node scripts/sheet.mjs [--debug] [--face a.xml b.xml ... | --built-in NAME] [--only a,b] [--blends a+b,...] [--out DIR] [--size PX]',
  );
  process.exit(message ? 2 : 0);
}

function parseArgs(argv) {
  const opts = { debug: false, face: [], builtIn: null, only: null, blends: null, out: null, size: 200 };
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
    } else if (a === '--built-in') {
      if (!argv[i + 1]) usage('--built-in needs the name of a built-in face');
      opts.builtIn = argv[++i];
    } else if (a === '--only') {
      if (!argv[i + 1]) usage('--only needs sheet names, separated by commas');
      opts.only = argv[++i].split(',').filter(Boolean);
    } else if (a === '--blends') {
      if (!argv[i + 1]) usage('--blends needs pairs like joy+disgust, separated by commas');
      opts.blends = argv[++i]
        .split(',')
        .filter(Boolean)
        .map((p) => p.split('+').sort().join('+'));
    } else if (a === '--face') {
      while (argv[i + 1] && !argv[i + 1].startsWith('--')) opts.face.push(resolve(argv[++i]));
      if (opts.face.length === 0) usage('--face needs one or more Facedata files');
    } else usage(`unknown argument ${JSON.stringify(a)}`);
  }
  if (opts.builtIn && opts.face.length) usage('give --face or --built-in, not both');
  opts.out ??= join(root, 'sheets', opts.builtIn && opts.builtIn !== 'default' ? opts.builtIn : '');
  return opts;
}

const opts = parseArgs(process.argv.slice(2));
const modulePath = join(root, 'dist/grimace-face.js');
if (!existsSync(modulePath)) usage('dist/grimace-face.js is missing: run `npm run build` first');
const { parseFacedata, getDefaultFace, getBuiltInFace, BUILT_IN_FACES, renderSVG, moodToEmotions } = await import(
  pathToFileURL(modulePath).href
);
if (opts.builtIn && !BUILT_IN_FACES.includes(opts.builtIn))
  usage(`--built-in: no built-in face ${JSON.stringify(opts.builtIn)} (there are ${BUILT_IN_FACES.join(', ')})`);

// The face. Files given with --face get http URLs on a private host, which the page serves from
// disk, so overlays given relative to their Facedata file load like they would on a web page.
let face;
try {
  face = opts.face.length
    ? parseFacedata(
        opts.face.map((file) => ({
          xml: readFileSync(file, 'utf8'),
          url: HOST + '/fs' + pathToFileURL(file).pathname,
        })),
      )
    : opts.builtIn
      ? await getBuiltInFace(opts.builtIn)
      : getDefaultFace();
} catch (e) {
  console.error(e.message);
  process.exit(1);
}
const emotions = [...face.emotions];
const actions = [...(face.actions ?? [])];
const expressions = [...(face.expressions ?? [])];
if (emotions.length === 0 && actions.length === 0) usage('the face defines no emotions and no actions');

const escape = (s) => s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
const label = (set) => {
  const parts = Object.entries(set).map(([e, v]) => `${e} ${v}`);
  return parts.length ? parts.join(' + ') : 'neutral';
};
let cellId = 0;
function cell(set, size, caption = label(set), style = '', of = face) {
  // drawn for its size, as a page would (one CSS pixel a device pixel)
  const svg = renderSVG(of, set, {
    debug: opts.debug,
    idPrefix: `c${cellId++}`,
    pixelWidth: size,
    onWarning: (m) => console.warn(`sheet: ${m}`),
  });
  return (
    `<figure style="width:${size}px${style}"><div class="face" style="height:${Math.round(size * 1.2)}px">${svg}</div>` +
    `<figcaption${size < 100 ? ' class="small"' : ''}>${escape(caption)}</figcaption></figure>`
  );
}
function grid(rows, size, title) {
  const body = rows.map((row) => `<div class="row">${row.map((set) => cell(set, size)).join('')}</div>`).join('');
  return `<section><h1>${escape(title)}</h1>${body}</section>`;
}
/** Rows with a caption of their own: [{ caption, cells: [[set, caption?], ...] }]. */
function table(rows, size, title) {
  const body = rows
    .map(
      (r) =>
        `<div class="row"><div class="rowcap">${r.caption}</div>${r.cells.map(([set, cap]) => cell(set, size, cap)).join('')}</div>`,
    )
    .join('');
  return `<section><h1>${escape(title)}</h1>${body}</section>`;
}
/** An expression's set as text, from the definition. */
function expressionText(name) {
  const def = face.definition.expressions?.find((x) => (x.label ?? x.id) === name || x.id === name);
  return def ? def.set.map((e) => `${e.channel}${e.side ? '.' + e.side : ''}:${+e.value.toFixed(3)}`).join(' ') : '';
}
/**
 * The mood wheel: moodToEmotions(valence, arousal) at 12 angles (0° = pleasant, 90° = aroused),
 * at radius 1 and 0.5, with the neutral face in the centre and the four quadrants named.
 */
function moodWheel(size) {
  const h = Math.round(size * 1.2) + 34; // a cell's height with its two-line caption
  const inner = Math.ceil((h * 1.1) / (2 * Math.sin(Math.PI / 12))); // neighbours on the inner ring do not overlap
  const outer = 2 * inner,
    half = outer + Math.ceil(h / 2) + 50;
  const round = (set) => Object.fromEntries(Object.entries(set).map(([k, v]) => [k, +v.toFixed(2)]));
  const at = (x, y, set, caption) =>
    cell(
      set,
      size,
      caption,
      `;position:absolute;left:${Math.round(half + x - size / 2)}px;top:${Math.round(half - y - h / 2)}px;height:${h}px;box-sizing:border-box`,
    );
  let body =
    `<div style="position:absolute;left:0;top:${half}px;width:${2 * half}px;border-top:1px solid #ccc"></div>` +
    `<div style="position:absolute;top:0;left:${half}px;height:${2 * half}px;border-left:1px solid #ccc"></div>` +
    `<div class="axis" style="right:4px;top:${half + h / 2 + 4}px">pleasant (valence +1) &rarr;</div>` +
    `<div class="axis" style="left:4px;top:${half + h / 2 + 4}px">&larr; unpleasant (valence &minus;1)</div>` +
    `<div class="axis" style="left:${half + 6}px;top:4px">&uarr; aroused (arousal +1)</div>` +
    `<div class="axis" style="left:${half + 6}px;bottom:4px">&darr; calm (arousal &minus;1)</div>`;
  const quads = [
    ['excited, elated', 'pleasant, aroused', 2 * half - 230, 24],
    ['tense, distressed', 'unpleasant, aroused', 16, 24],
    ['sad, depressed', 'unpleasant, calm', 16, 2 * half - 60],
    ['calm, content', 'pleasant, calm', 2 * half - 230, 2 * half - 60],
  ];
  for (const [name, sub, x, y] of quads)
    body += `<div class="quad" style="left:${x}px;top:${y}px"><b>${name}</b><br>${sub}</div>`;
  body += at(0, 0, {}, 'neutral');
  for (const r of [0.5, 1]) {
    for (let k = 0; k < 12; k++) {
      const deg = k * 30,
        a = (deg * Math.PI) / 180;
      const set = round(moodToEmotions(r * Math.cos(a), r * Math.sin(a)));
      const px = r === 1 ? outer : inner;
      body += at(
        px * Math.cos(a),
        px * Math.sin(a),
        set,
        `${deg}°, r ${r}\n${Object.entries(set)
          .map(([e, v]) => `${e} ${v}`)
          .join(' ')}`,
      );
    }
  }
  return (
    `<section class="mood"><h1>mood wheel: moodToEmotions(valence, arousal) at 12 angles, radius 1 (outer) and 0.5 (inner)</h1>` +
    `<div style="position:relative;width:${2 * half}px;height:${2 * half}px">${body}</div></section>`
  );
}

const pairs = [];
for (let i = 0; i < emotions.length; i++)
  for (let j = i + 1; j < emotions.length; j++) pairs.push([emotions[i], emotions[j]]);
const chunk = (list, n) => Array.from({ length: Math.ceil(list.length / n) }, (_, k) => list.slice(k * n, k * n + n));

const sheets = {
  emotions: grid(
    [[{}], ...emotions.map((e) => [0.25, 0.5, 0.75, 1].map((v) => ({ [e]: v })))],
    opts.size,
    'neutral; each emotion at 0.25, 0.5, 0.75, 1',
  ),
  pairs: grid(
    chunk(
      pairs.map(([a, b]) => ({ [a]: 0.75, [b]: 0.75 })),
      5,
    ),
    opts.size,
    'pairs at 0.75',
  ),
  mixes: grid(
    chunk(
      pairs.flatMap(([a, b]) => [
        { [a]: 1, [b]: 0.35 },
        { [a]: 0.35, [b]: 1 },
      ]),
      6,
    ),
    opts.size,
    'uneven mixes: 1 + 0.35',
  ),
  small: grid(
    [[{}], ...[0.5, 0.75, 1].map((v) => emotions.map((e) => ({ [e]: v })))],
    64,
    'at 64 px: neutral; every emotion at 0.5, 0.75, 1',
  ),
};
if (emotions.length === 0) for (const k of ['emotions', 'pairs', 'mixes', 'small']) delete sheets[k];
if (actions.length) {
  const labelOf = (id) => face.definition.actions?.find((a) => a.id === id)?.label ?? '';
  sheets.actions = table(
    actions.map((a) => ({
      caption: `<b>${escape(a)}</b><br>${escape(labelOf(a))}`,
      cells: [
        [{ [a]: 1 }, `${a} 1 (both sides)`],
        [{ [`${a}.left`]: 1 }, `${a}.left 1`],
        [{ [`${a}.right`]: 1 }, `${a}.right 1`],
      ],
    })),
    opts.size,
    "every action at 1: both sides, .left (the face's own left: the viewer's right), .right",
  );
}
if (expressions.length || emotions.includes('contempt')) {
  const first = [[{}, 'neutral']];
  if (emotions.includes('contempt')) first.push([{ contempt: 0.5 }, 'contempt 0.5'], [{ contempt: 1 }, 'contempt 1']);
  const rows = [{ caption: 'neutral, contempt', cells: first }];
  for (const row of chunk(expressions, 4)) {
    rows.push({ caption: '', cells: row.map((x) => [{ [x]: 1 }, `${x} 1: ${expressionText(x)}`]) });
  }
  sheets.expressions = table(rows, opts.size, 'neutral, contempt at 0.5 and 1, each named expression at 1');
}
const PRIMARIES = ['joy', 'surprise', 'anger', 'fear', 'disgust', 'sadness'];
if (PRIMARIES.every((e) => emotions.includes(e))) {
  if (typeof moodToEmotions === 'function') sheets.mood = moodWheel(Math.min(opts.size, 120));
  const primaryPairs = pairs.filter(
    ([a, b]) =>
      PRIMARIES.includes(a) && PRIMARIES.includes(b) && (!opts.blends || opts.blends.includes([a, b].sort().join('+'))),
  );
  sheets.blends = table(
    primaryPairs.map(([a, b]) => ({
      caption: `<b>${a} + ${b}</b>`,
      cells: [[{ [a]: 0.75 }], [{ [a]: 0.5, [b]: 0.5 }], [{ [a]: 0.75, [b]: 0.75 }], [{ [b]: 0.75 }]],
    })),
    opts.size,
    'the 15 pairs of the six primaries: the first alone, the pair at 0.5 and at 0.75, the second alone',
  );
  const LADDER = [32, 48, 64, 96, 300];
  const rung = (set) => LADDER.map((px) => cell(set, px, `${px}px`, ';align-self:flex-end')).join('');
  sheets.ladder =
    `<section><h1>size ladder: neutral and each primary at 1, at ${LADDER.join(', ')} px</h1>` +
    [[{}, 'neutral'], ...PRIMARIES.map((e) => [{ [e]: 1 }, `${e} 1`])]
      .map(([set, cap]) => `<div class="row"><div class="rowcap">${cap}</div>${rung(set)}</div>`)
      .join('') +
    '</section>';
}
const GAZE = ['AU61', 'AU62', 'AU63', 'AU64'];
/** A gaze direction as actions: x > 0 (the page's right) is AU61, the face's own left; y > 0 is AU63, up. */
const gazeSet = (x, y) =>
  Object.fromEntries(
    [
      ['AU61', x],
      ['AU62', -x],
      ['AU63', y],
      ['AU64', -y],
    ].filter(([, v]) => v > 0),
  );
if (GAZE.every((a) => actions.includes(a))) {
  const faces = [['', face]];
  if (!opts.face.length && (!opts.builtIn || opts.builtIn === 'default')) {
    for (const name of BUILT_IN_FACES) if (name !== 'default') faces.push([name, await getBuiltInFace(name)]);
  }
  const steps = [-1, -0.5, 0, 0.5, 1],
    size = Math.min(opts.size, 150);
  const block = (of, name, base) => {
    const rows = [...steps]
      .reverse()
      .map(
        (y) =>
          `<div class="row">${steps.map((x) => cell({ ...base, ...gazeSet(x, y) }, size, `${x}, ${y}`, '', of)).join('')}</div>`,
      )
      .join('');
    return `<div class="block"><h2>${escape(name)}${base.joy ? ', joy 0.75' : ', plain'}</h2>${rows}</div>`;
  };
  const blocks = faces
    .filter(([, f]) => GAZE.every((a) => f.actions.includes(a)))
    .map(
      ([name, f]) =>
        `<div class="row">${block(f, name || 'this face', {})}${f.emotions.includes('joy') ? block(f, name || 'this face', { joy: 0.75 }) : ''}</div>`,
    )
    .join('');
  sheets.gaze = `<section><h1>gaze: x, y from -1 to 1 (x to the page's right: AU61, left: AU62; y up: AU63, down: AU64)</h1>${blocks}</section>`;
}
if (face.visemes?.length) {
  const faces = [['', face]];
  if (!opts.face.length && (!opts.builtIn || opts.builtIn === 'default')) {
    for (const name of BUILT_IN_FACES) if (name !== 'default') faces.push([name, await getBuiltInFace(name)]);
  }
  const withVisemes = faces.filter(([, f]) => f.visemes?.length);
  const moods = [
    [{}, ''],
    [{ joy: 0.75 }, ' + joy 0.75'],
    [{ anger: 0.75 }, ' + anger 0.75'],
  ];
  const rows = [{}, ...face.visemes.map((v) => ({ [v]: 1 }))].map((set) => {
    const name = Object.keys(set)[0] ?? 'no viseme';
    const cells = withVisemes.flatMap(([fname, f]) =>
      moods
        .filter(([m]) => Object.keys(m).every((e) => f.emotions.includes(e)))
        .map(([m, cap]) => cell({ ...set, ...m }, 150, `${fname || 'this face'}: ${name}${cap}`, '', f)),
    );
    return `<div class="row"><div class="rowcap"><b>${escape(name)}</b></div>${cells.join('')}</div>`;
  });
  sheets.visemes = `<section><h1>visemes at 1: plain, with joy 0.75, with anger 0.75 (${withVisemes.map(([n]) => n || 'this face').join(', ')})</h1>${rows.join('')}</section>`;
}
if (opts.only) {
  const unknown = opts.only.filter((n) => !(n in sheets));
  if (unknown.length)
    usage(`--only: no sheet ${unknown.join(', ')} for this face (there are ${Object.keys(sheets).join(', ')})`);
  for (const k of Object.keys(sheets)) if (!opts.only.includes(k)) delete sheets[k];
}

const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  // Serve the --face files' directories (overlay images); the 2009 convention of URLs without an
  // extension is handled by the renderer (.svg), with .png as this server's fallback.
  await page.route(HOST + '/**', async (route) => {
    const url = new URL(route.request().url());
    if (url.pathname === '/sheet.html')
      return route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html>' });
    let file = decodeURIComponent(url.pathname.replace(/^\/fs/, ''));
    if (!existsSync(file) && extname(file) === '.svg' && existsSync(file.slice(0, -4) + '.png'))
      file = file.slice(0, -4) + '.png';
    if (!existsSync(file)) return route.fulfill({ status: 404, body: 'not found' });
    const type =
      {
        '.svg': 'image/svg+xml',
        '.png': 'image/png',
        '.jpg': 'image/jpeg',
        '.jpeg': 'image/jpeg',
        '.gif': 'image/gif',
        '.webp': 'image/webp',
      }[extname(file).toLowerCase()] ?? 'application/octet-stream';
    return route.fulfill({ status: 200, contentType: type, body: readFileSync(file) });
  });
  await page.goto(HOST + '/sheet.html');
  mkdirSync(opts.out, { recursive: true });
  const style = `body{margin:0;background:#fff;font:13px system-ui,sans-serif;color:#222}
    section{display:inline-block;padding:8px}h1{font-size:14px;margin:0 0 6px}
    .row{display:flex;gap:6px;margin-bottom:6px}figure{margin:0;border:1px solid #ddd;background:#fff}
    .face svg{width:100%;height:100%;display:block}figcaption{text-align:center;padding:2px 0 4px}
    figcaption.small{font-size:9px;white-space:nowrap;overflow:hidden}
    .rowcap{width:130px;flex:none;font-size:13px;padding-top:40px}
    .block{margin-right:14px}h2{font-size:13px;margin:4px 0}
    .axis{position:absolute;font-size:12px;color:#666}.mood figcaption{font-size:10px;white-space:pre;line-height:1.25}.quad{position:absolute;font-size:15px;width:214px;color:#444}`;
  for (const [name, html] of Object.entries(sheets)) {
    await page.setContent(`<!doctype html><html><head><style>${style}</style></head><body>${html}</body></html>`, {
      waitUntil: 'load',
    });
    await page.evaluate(() => document.fonts.ready);
    const file = join(opts.out, `${name}${opts.debug ? '-debug' : ''}.png`);
    await page.locator('section').screenshot({ path: file });
    console.log(file);
  }
} finally {
  await browser.close();
}
