#!/usr/bin/env node
// Contact sheets of generated people (randomFace), rendered to PNG with Chromium, for looking at
// identities by eye: who the seeds make, and whether every person's expressions read.
//
//   node scripts/people-sheet.mjs [--out DIR] [--seed PREFIX] [--count N] [--size PX]
//
// Writes into DIR (default: sheets/, which git ignores):
//   people.png           N people (default 48), neutral, each captioned with its seed and short code
//   people-emotions.png  the first 6 of them, a row each: neutral and the six primaries at 1
// The seeds are PREFIX 1, PREFIX 2, … (default "person"). Uses dist/grimace-face.js: run
// `npm run build` first.
import { existsSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launchChromium, option } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const out = resolve(option(args, '--out', join(root, 'sheets')));
const prefix = option(args, '--seed', 'person');
const count = Number(option(args, '--count', '48'));
const size = Number(option(args, '--size', '120'));
if (!(Number.isInteger(count) && count >= 6 && count <= 200))
  throw new Error('people-sheet: --count must be a whole number from 6 to 200');
if (!(size >= 48 && size <= 400)) throw new Error('people-sheet: --size must be a number of pixels from 48 to 400');
const modulePath = join(root, 'dist/grimace-face.js');
if (!existsSync(modulePath))
  throw new Error('people-sheet: dist/grimace-face.js is missing: run `npm run build` first');
const G = await import(pathToFileURL(modulePath).href);

const PRIMARIES = ['joy', 'surprise', 'anger', 'fear', 'disgust', 'sadness'];
const seeds = Array.from({ length: count }, (_, i) => `${prefix} ${i + 1}`);
const faces = await Promise.all(seeds.map((s) => G.randomFace(s)));
const codes = seeds.map((s) => G.formatIdentity(G.identityFromSeed(s)));

let n = 0;
const cell = (face, set, caption) =>
  `<figure><div class="f">${G.renderSVG(face, set, { idPrefix: `p${n++}`, pixelWidth: size })}</div><figcaption>${caption}</figcaption></figure>`;
const style = `body{margin:0;background:#fff;font:11px system-ui,sans-serif;color:#333}section{display:inline-block;padding:10px}
h1{font-size:14px;margin:0 0 8px}.grid{display:grid;gap:6px}figure{margin:0;text-align:center}
.f{width:${size}px;height:${Math.round(size * 1.2)}px}.f svg{width:100%;height:100%;display:block}figcaption{max-width:${size}px;overflow-wrap:anywhere}`;
const sheets = {
  people: `<h1>${count} people (randomFace("${prefix} 1" … "${prefix} ${count}")), neutral</h1><div class="grid" style="grid-template-columns:repeat(8,auto)">${faces.map((f, i) => cell(f, {}, `${seeds[i]}<br>${codes[i]}`)).join('')}</div>`,
  'people-emotions': `<h1>6 people × neutral and the six primaries at 1</h1><div class="grid" style="grid-template-columns:repeat(7,auto)">${faces
    .slice(0, 6)
    .flatMap((f, i) =>
      [{}, ...PRIMARIES.map((e) => ({ [e]: 1 }))].map((set) =>
        cell(f, set, `${seeds[i]} · ${Object.keys(set)[0] ?? 'neutral'}`),
      ),
    )
    .join('')}</div>`,
};

mkdirSync(out, { recursive: true });
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 800 }, deviceScaleFactor: 1 });
  for (const [name, html] of Object.entries(sheets)) {
    await page.setContent(
      `<!doctype html><html><head><style>${style}</style></head><body><section>${html}</section></body></html>`,
      { waitUntil: 'load' },
    );
    const file = join(out, `${name}.png`);
    await page.locator('section').screenshot({ path: file });
    console.log(`people-sheet: ${file}`);
  }
} finally {
  await browser.close();
}
