#!/usr/bin/env node
// Makes the second built-in face, "rosa", WITH THE FACE EDITOR (demo/editor.html), so the
// session can be repeated and reviewed: it serves the demo, opens the editor in Chromium,
// opens the built-in face and, like a person would, selects each node (in the outline) and
// types its new coordinates into the inspector, changes brush widths and colours in the
// inspector, moves the muscles whose features moved (translated with them, so they keep
// moving their features the same way), replaces the hair overlay's image with
// art/rosa-hair.svg ("Replace image…" in the overlay's inspector), and finally clicks "Save as
// split" and keeps the downloaded files in facedata/faces/rosa/ (with an index.json in the
// order the editor saved them).
//
//   node scripts/make-face-2.mjs [--out DIR]
//
// Every change is in EDITS below: the face is the first one with these changes, nothing else.
// The left half is edited (x < 0); mirrored features draw the right half from it.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from './chromium.mjs';
import { startServer } from './serve.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const out = args.includes('--out') ? args[args.indexOf('--out') + 1] : join(root, 'facedata/faces/rosa');

/** Nodes: [segment, point index, x, y]. A node shared by two segments is moved once. */
const NODES = [
  // head: a narrower, softer oval with a smaller, rounder chin
  ['head_crown', 1, -100, -238],
  ['head_crown', 2, -156, -150],
  ['head_crown', 3, -155, -30],
  ['head_crown', 0, 0, -238],
  ['head_cheek', 1, -157, 40],
  ['head_cheek', 2, -145, 100],
  ['head_cheek', 3, -116, 150],
  ['head_jaw', 1, -90, 200],
  ['head_jaw', 2, -52, 236],
  ['head_jaw', 3, 0, 236],
  // eyes: wider almond eyes with the outer corner lifted
  ['lid_upper', 0, -101, -4],
  ['lid_upper', 1, -89, -25],
  ['lid_upper', 2, -46, -25],
  ['lid_lower', 1, -45, 20],
  ['lid_lower', 2, -87, 18],
  // brows: higher, thinner, arched
  ['brow_line', 0, -32, -55],
  ['brow_line', 1, -52, -71],
  ['brow_line', 2, -84, -74],
  ['brow_line', 3, -108, -58],
  // nose: smaller and narrower
  ['nose_tip', 0, 0, 93],
  ['nose_tip', 1, -6, 93],
  ['nose_tip', 2, -11, 92],
  ['nose_tip', 3, -15, 88],
  ['nose_wing', 1, -24, 85],
  ['nose_wing', 2, -26, 73],
  ['nose_wing', 3, -17, 69],
  ['nose_side', 0, -11, 46],
  ['nose_side', 1, -12, 57],
  ['nose_side', 2, -15, 64],
  // mouth: narrower, with a fuller lower lip
  ['lip_upper', 1, -14, 148],
  ['lip_upper', 2, -34, 148],
  ['lip_upper', 3, -44, 146],
  ['lip_lower', 1, -34, 148],
  ['lip_lower', 2, -14, 148],
  ['lip_lower_edge', 0, 0, 174],
  ['lip_lower_edge', 1, -9, 174],
  ['lip_lower_edge', 2, -19, 172.5],
  ['lip_lower_edge', 3, -27, 166],
  // the wrinkles beside the mouth follow the narrower mouth
  ['wr_corner_dimple', 0, -48, 139],
  ['wr_corner_dimple', 1, -53.5, 146],
  ['wr_corner_dimple', 2, -49, 153],
  ['wr_nasolabial', 2, -53, 108],
  ['wr_nasolabial', 3, -54, 130],
];

/** Muscles moved with their features: [muscle, dx, dy] (every point translated). */
const MUSCLES = [
  ['frontalis_medial', 0, -7],
  ['frontalis_lateral', 0, -10],
  ['procerus', 0, -7],
  ['corrugator', 0, -7],
  ['zygomaticus_major', 6, 0],
  ['risorius', 6, 0],
  ['depressor_anguli_oris', 6, 0],
  ['orbicularis_oris', 6, 0],
  ['buccinator', 6, 0],
  ['platysma', 6, 0],
  ['incisivus_labii', 6, 0],
];

/** Muscle points moved on their own: [muscle, point, x, y]. */
const MUSCLE_POINTS = [];

/** Segment fields in the inspector: [segment, label, value]. */
const SEGMENT_FIELDS = [
  // lashes: the upper lid's brush starts thick at the outer corner
  ['lid_upper', 'start width', '7'],
  // the taller eye: the lid closer (orbicularis oculi, pars palpebralis) moves the upper lid's
  // control points further, so that a closed eye (AU43, a blink) still lands where it did
  ['lid_upper', '4: weight', '0.9'],
  ['lid_upper', '5: weight', '1'],
  ['lid_upper', 'max width', '6.5'],
  ['lid_upper', 'width', '4'],
  // thinner brows
  ['brow_line', 'width', '5'],
  ['brow_line', 'start width', '5.5'],
  ['brow_line', 'max width', '7'],
  ['brow_line', 'end width', '1.2'],
  // a slightly fuller line for the lower lip
  ['lip_lower_edge', 'max width', '3'],
];

/** Fill colours (feature with segment, label, value): hazel-green eyes as the fallback iris colour. */
const FILL_FIELDS = [['lid_upper', '5. beginFill color', '#5f8a4e']];

const HAIR = join(root, 'art/rosa-hair.svg');
/** The overlay: where the new hair goes and its fallback colour (the theme slot stays "hair"). */
// width and height: the image's size in face units, so the face's bounds take the long hair in
const OVERLAY_FIELDS = [
  ['x', '-230'],
  ['y', '-286'],
  ['width', '460'],
  ['height', '548'],
  ['tint', '#8a4a2b'],
];

const server = await startServer({ port: 0 });
const browser = await launchChromium();
try {
  const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1440, height: 1000 } });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(m.text());
  });
  await page.goto(`${server.url}editor.html`);
  await page.waitForSelector('html[data-ready="true"]');
  // start from OUR built-in face, whatever the browser's storage held
  page.once('dialog', (d) => d.accept());
  // The open is a fetch: wait for its definition, or the edits below could be made to the face
  // shown before and then replaced by it.
  const shown = await page.evaluateHandle(() => window.editor.definition);
  await page.click('#open-builtin');
  await page.waitForFunction((before) => window.editor.definition !== before, shown);
  await page.waitForFunction(() => document.documentElement.dataset.dirty === 'false');

  const inspector = page.locator('#inspector');
  const select = async (selection) => {
    await page.locator(`#outline button[data-select='${JSON.stringify(selection)}']`).dispatchEvent('click');
    await page.waitForFunction((s) => JSON.stringify(window.editor.selection) === s, JSON.stringify(selection));
    await frames(); // the inspector shows the new selection's form
  };
  const frames = () =>
    page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
  const field = async (label, value) => {
    const input = inspector.getByLabel(label, { exact: true });
    await input.fill(String(value));
    await input.dispatchEvent('change');
    const invalid = await input.getAttribute('aria-invalid');
    if (invalid === 'true') throw new Error(`${label} = ${value}: ${await input.getAttribute('title')}`);
    await frames();
  };
  /** The outline's selection for a node: its key and address as the outline lists them. */
  const nodeSelection = (segment, point) =>
    page.evaluate(
      ([seg, p]) => {
        const b = [...document.querySelectorAll('#outline button[data-select]')]
          .map((x) => JSON.parse(x.dataset.select))
          .filter((s) => s.kind === 'node' && s.address.startsWith(`${seg}:`));
        const s = window.editor.definition.features.flatMap((f) => f.segments).find((x) => x.id === seg);
        const key = s.spline.points[p].node;
        return b.find((x) => x.key === key) ?? null;
      },
      [segment, point],
    );

  for (const [segment, point, x, y] of NODES) {
    const sel = await nodeSelection(segment, point);
    if (!sel) throw new Error(`no node ${segment} ${point} in the outline`);
    await select(sel);
    await field('x', x);
    await field('y', y);
  }
  for (const [muscle, dx, dy] of MUSCLES) {
    await select({ kind: 'muscle', muscle });
    const points = await page.evaluate(
      (m) =>
        window.editor.definition.muscleGroups
          .flatMap((g) => g.muscles)
          .find((x) => x.id === m)
          .spline.points.map((p) => [p.x, p.y]),
      muscle,
    );
    for (const [i, [x, y]] of points.entries()) {
      await field(`point ${i} x`, x + dx);
      await field(`point ${i} y`, y + dy);
    }
  }
  for (const [muscle, point, x, y] of MUSCLE_POINTS) {
    await select({ kind: 'muscle', muscle });
    await field(`point ${point} x`, x);
    await field(`point ${point} y`, y);
  }
  for (const [segment, label, value] of SEGMENT_FIELDS) {
    await select({ kind: 'segment', id: segment });
    await field(label, value);
  }
  for (const [segment, label, value] of FILL_FIELDS) {
    const feature = await page.evaluate(
      (id) => window.editor.definition.features.findIndex((f) => f.segments.some((s) => s.id === id)),
      segment,
    );
    await select({ kind: 'feature', feature });
    await field(label, value);
  }
  await select({ kind: 'overlay', index: 0 });
  await page.setInputFiles('#overlay-file-0', HAIR);
  await page.waitForFunction(() => window.editor.definition.overlays[0].url.startsWith('data:image/svg+xml'));
  for (const [label, value] of OVERLAY_FIELDS) await field(label, value);

  // the editor's own checks (the geometry rules, in its worker) must be quiet before saving
  await page.waitForTimeout(1500);
  const checks = await page.locator('#checks').innerText();
  console.log(`editor checks: ${checks.replace(/\s+/g, ' ').trim().slice(0, 400)}`);

  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.click('#save-split');
  const names = await page.evaluate(() => window.editor.names);
  const expected = names.length + 1; // the Facedata files and the hair image
  for (let t = 0; downloads.length < expected && t < 100; t++) await page.waitForTimeout(100);
  if (downloads.length < expected) throw new Error(`expected ${expected} downloads, got ${downloads.length}`);
  mkdirSync(out, { recursive: true });
  for (const d of downloads) {
    const name = d.suggestedFilename();
    writeFileSync(join(out, name), readFileSync(await d.path()));
    console.log(`saved ${join(out, name)}`);
  }
  writeFileSync(join(out, 'index.json'), JSON.stringify({ files: names }) + '\n');
  if (problems.length) throw new Error(`the editor reported: ${problems.join('; ')}`);
} finally {
  await browser.close();
  await server.close();
}
