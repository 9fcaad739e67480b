#!/usr/bin/env node
// A blind check's pictures: renders a set of expressions of a built-in face to PNG files
// numbered in a shuffled order (01.png, 02.png, ...), with nothing in a name or in the files
// that says what they show, and writes the key (number -> emotions) to a file kept elsewhere.
// Give a helper only the folder; compare their answers with the key afterwards.
//
//   node scripts/blind.mjs --set blends|small|tiny|expressions|visemes|people --face default|rosa --out DIR --key FILE.json [--size PX]
//
// Sets: blends  the 15 pairs of the six primaries, both at 0.75 (300 px wide by default);
//       small   the six primaries at 0.5 and at 1 (12 pictures, 64 px);
//       tiny    the six primaries at 1 (32 px);
//       expressions  contempt and every named expression of the face at 1 (300 px);
//       visemes the mouth shapes aa, oh, ou, PP, FF, E and sil at 1 (300 px; issue 25's blind check);
//       people  24 primaries across 6 generated people (randomFace of random seeds), each person
//               four of the six at 1, each primary on four people (300 px; issue 26's blind check).
// The faces are drawn at that many CSS pixels, one device pixel each (the hardest case), on
// white, for that size (renderSVG's pixelWidth, as the element draws itself). Uses dist/grimace-face.js: run `npm run build` first.
import { existsSync, mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { randomInt } from 'node:crypto';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchChromium } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const PRIMARIES = ['joy', 'surprise', 'anger', 'fear', 'disgust', 'sadness'];
const SETS = {
  blends: {
    size: 300,
    sets: PRIMARIES.flatMap((a, i) => PRIMARIES.slice(i + 1).map((b) => ({ [a]: 0.75, [b]: 0.75 }))),
  },
  small: { size: 64, sets: PRIMARIES.flatMap((e) => [{ [e]: 0.5 }, { [e]: 1 }]) },
  tiny: { size: 32, sets: PRIMARIES.map((e) => ({ [e]: 1 })) },
  expressions: {
    size: 300,
    sets: (face) => [...face.emotions.filter((e) => e === 'contempt'), ...face.expressions].map((x) => ({ [x]: 1 })),
  },
  visemes: { size: 300, sets: ['aa', 'oh', 'ou', 'PP', 'FF', 'E', 'sil'].map((v) => ({ [v]: 1 })) },
  people: {
    size: 300,
    sets: () => PEOPLE.flatMap((seed, i) => [0, 1, 2, 3].map((k) => ({ seed, set: { [PRIMARIES[(i + k) % 6]]: 1 } }))),
  },
};
/** The people set's seeds: random, so a helper cannot know the faces from an earlier round. */
const PEOPLE = Array.from({ length: 6 }, () => `blind ${randomInt(1e9)}`);

function usage(message) {
  if (message) console.error(`blind: ${message}`);
  console.error(
    'usage: node scripts/blind.mjs --set blends|small|tiny|expressions|visemes|people --face default|rosa --out DIR --key FILE.json [--size PX]',
  );
  process.exit(message ? 2 : 0);
}
const opts = { set: null, face: 'default', out: null, key: null, size: null };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; i++) {
  const a = argv[i],
    v = argv[i + 1];
  if (a === '--help' || a === '-h') usage();
  else if (['--set', '--face', '--out', '--key', '--size'].includes(a)) {
    if (v === undefined) usage(`${a} needs a value`);
    opts[a.slice(2)] = v;
    i++;
  } else usage(`unknown argument ${JSON.stringify(a)}`);
}
if (!(opts.set in SETS)) usage(`--set must be one of ${Object.keys(SETS).join(', ')}`);
if (!opts.out || !opts.key) usage('--out and --key are both needed');
const out = resolve(opts.out),
  keyFile = resolve(opts.key);
if (!relative(out, keyFile).startsWith('..')) usage('the key must not be inside the folder the helper gets');
if (existsSync(out) && readdirSync(out).length)
  usage(`${out} is not empty: a helper's folder holds one round's pictures only`);
const size = opts.size === null ? SETS[opts.set].size : Number(opts.size);
if (!(size >= 16 && size <= 1000)) usage('--size must be a number of pixels from 16 to 1000');

const modulePath = join(root, 'dist/grimace-face.js');
if (!existsSync(modulePath)) usage('dist/grimace-face.js is missing: run `npm run build` first');
const { getBuiltInFace, BUILT_IN_FACES, randomFace, renderSVG } = await import(pathToFileURL(modulePath).href);
if (!BUILT_IN_FACES.includes(opts.face)) usage(`--face must be one of ${BUILT_IN_FACES.join(', ')}`);
const face = await getBuiltInFace(opts.face);

// Fisher-Yates with a cryptographic source: the order must not be guessable from the set's.
const { sets } = SETS[opts.set];
const order = (typeof sets === 'function' ? sets(face) : sets).slice();
for (let i = order.length - 1; i > 0; i--) {
  const j = randomInt(i + 1);
  [order[i], order[j]] = [order[j], order[i]];
}
const digits = String(order.length).length < 2 ? 2 : String(order.length).length;
const height = Math.round(size * 1.2);

mkdirSync(out, { recursive: true });
mkdirSync(dirname(keyFile), { recursive: true });
const key = { face: opts.face, set: opts.set, size, pictures: {} };
const browser = await launchChromium();
try {
  const page = await browser.newPage({
    viewport: { width: Math.max(size, 100), height: Math.max(height, 100) },
    deviceScaleFactor: 1,
  });
  for (const [i, set] of order.entries()) {
    const name = String(i + 1).padStart(digits, '0');
    // A picture of the people set names its person: { seed, set }.
    const [shown, emotions] = set.seed ? [await randomFace(set.seed), set.set] : [face, set];
    const svg = renderSVG(shown, emotions, { idPrefix: 'f', pixelWidth: size });
    await page.setContent(
      `<!doctype html><html><head><style>html,body{margin:0;background:#fff}` +
        `#f{width:${size}px;height:${height}px}#f svg{width:100%;height:100%;display:block}</style></head>` +
        `<body><div id="f">${svg}</div></body></html>`,
      { waitUntil: 'load' },
    );
    await page.locator('#f').screenshot({ path: join(out, `${name}.png`) });
    key.pictures[name] = set;
  }
} finally {
  await browser.close();
}
writeFileSync(keyFile, JSON.stringify(key, null, 2) + '\n');
console.log(`blind: ${order.length} pictures in ${out}; the key in ${keyFile}`);
