// npm run bench: prints what grimace-face costs on this machine, and writes bench/results.json.
// Node (parse, compile, evaluate), sizes of the built modules, then Chromium (bench/browser.mjs,
// and the face editor's drag, bench/editor.mjs).
//   node bench/run.mjs            everything
//   node bench/run.mjs --node     the Node part only
//   node bench/run.mjs --life     the Node part and the living faces (issue 24) only
//   node bench/run.mjs --talk     the Node part and the talking faces (issue 25) only
//   node bench/run.mjs --identity the Node part only, with generated faces (issue 26) in it
//   node bench/run.mjs --profile  also CPU profiles (Node: evaluate; Chromium: 100 faces) in bench/profiles/
//   node bench/run.mjs --compare  the Node part and the comparison with --before only (the crowds are in it)
//   node bench/run.mjs --before REV  compare with the build of REV (default: the last commit before
//                                    faces were evaluated per side; --before none skips it)
import { existsSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import os from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import { transform } from 'esbuild';
import { formatRow, timeRounds, timeRoundsAsync } from './stats.mjs';
import { syntheticFace } from './synthetic-face.mjs';
import { elementBreakdown } from './size-breakdown.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const args = new Set(argv);
if (args.has('--identity')) args.add('--node'); // generated faces are in the Node part
const compareOnly = args.has('--compare');
const beforeRev = argv.includes('--before') ? argv[argv.indexOf('--before') + 1] : undefined;
const profileDir = args.has('--profile') ? join(root, 'bench/profiles') : undefined;
const lib = await import(pathToFileURL(join(root, 'dist/grimace-face.js')).href);
const results = {
  machine: {
    cpus: os.cpus().length,
    model: os.cpus()[0]?.model,
    memoryGB: Math.round(os.totalmem() / 2 ** 30),
    node: process.version,
    date: new Date().toISOString(),
  },
  node: {},
  size: {},
};
const sections = [];
const section = (title) => {
  const rows = [];
  sections.push({ title, rows });
  return rows;
};

// ── Node ──────────────────────────────────────────────────────────────────────────────────
const nodeRows = section('Node');
const record = (key, name, r) => {
  results.node[key] = r;
  nodeRows.push(formatRow(name, r));
};

const builtinFiles = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files.map((f) => ({
  xml: readFileSync(join(root, 'facedata', f), 'utf8'),
  url: f,
}));
const synthetic = syntheticFace();
record(
  'parseBuiltin',
  `parse + compile built-in face XML (${(builtinFiles.reduce((n, f) => n + f.xml.length, 0) / 1024).toFixed(0)} KB)`,
  timeRounds(() => lib.parseFacedata(builtinFiles), { rounds: 20 }),
);
record(
  'parseSynthetic',
  `parse + compile synthetic face XML (${(synthetic.length / 1024).toFixed(0)} KB)`,
  timeRounds(() => lib.parseFacedata([synthetic]), { rounds: 20 }),
);
record(
  'compileBuiltin',
  'compile built-in face (from its bundled definition)',
  timeRounds(() => lib.compileFace(lib.getDefaultFace().definition), { rounds: 20, iterations: 20 }),
);
// A generated face (issue 26: at most 5 ms): what createFace does once its module has loaded,
// the identity applied to the built-in definition and compiled, a new seed each call.
const identities = Array.from({ length: 400 }, (_, i) => lib.identityFromSeed(`bench ${i}`));
await lib.createFace(identities[0]); // the generator's module loaded
record(
  'compileIdentity',
  'createFace: a generated face made (bar: 5 ms)',
  await timeRoundsAsync((k) => lib.createFace(identities[k % identities.length]), { rounds: 20, iterations: 10 }),
);

// evaluate: the JSON-returning call, and the allocation-free frame path a live face uses.
const single = { joy: 0.75 },
  blend = { joy: 0.75, surprise: 0.5 };
const sweep = Array.from({ length: 64 }, (_, i) => ({ anger: i / 63, sadness: 1 - i / 63 }));
// The same sweep with the two emotions on opposite sides of the face: both halves evaluated.
const sweepSides = sweep.map(({ anger, sadness }) => ({ 'anger.left': anger, 'sadness.right': sadness }));
for (const [label, face] of [
  ['built-in', lib.getDefaultFace()],
  ['synthetic', lib.parseFacedata([synthetic])],
]) {
  const frame = lib.createFrame(face);
  const opts = { rounds: 15, iterations: 2000, unit: 'µs' };
  record(
    `evaluate_${label}_single`,
    `evaluate ${label}: one emotion (JSON geometry)`,
    timeRounds(() => lib.evaluate(face, single), opts),
  );
  record(
    `evaluate_${label}_blend`,
    `evaluate ${label}: two-emotion blend (JSON geometry)`,
    timeRounds(() => lib.evaluate(face, blend), opts),
  );
  record(
    `evaluate_${label}_sweep`,
    `evaluate ${label}: animation sweep (JSON geometry)`,
    timeRounds((k) => lib.evaluate(face, sweep[k % 64]), opts),
  );
  record(
    `frame_${label}_single`,
    `evaluateFrame ${label}: one emotion (frame)`,
    timeRounds(() => lib.evaluateFrame(face, single, frame), opts),
  );
  record(
    `frame_${label}_sweep`,
    `evaluateFrame ${label}: animation sweep (frame)`,
    timeRounds((k) => lib.evaluateFrame(face, sweep[k % 64], frame), opts),
  );
  record(
    `frame_${label}_sweepSides`,
    `evaluateFrame ${label}: the sweep, sides different`,
    timeRounds((k) => lib.evaluateFrame(face, sweepSides[k % 64], frame), opts),
  );
  results.node[`frame_${label}_sidesRatio`] =
    results.node[`frame_${label}_sweepSides`].median / results.node[`frame_${label}_sweep`].median;
  nodeRows.push(
    `${'  ratio: sides different / symmetric'.padEnd(58)} ${results.node[`frame_${label}_sidesRatio`].toFixed(2).padStart(8)} ×`,
  );
}
if (profileDir) {
  // The same calls under the V8 CPU profiler (what `node --cpu-prof` records), for a look at where evaluate spends its time.
  const { Session } = await import('node:inspector/promises');
  const session = new Session();
  session.connect();
  await session.post('Profiler.enable');
  await session.post('Profiler.setSamplingInterval', { interval: 50 });
  await session.post('Profiler.start');
  const face = lib.getDefaultFace();
  for (let k = 0; k < 50000; k++) lib.evaluate(face, sweep[k % 64]);
  const { profile } = await session.post('Profiler.stop');
  mkdirSync(profileDir, { recursive: true });
  writeFileSync(join(profileDir, 'node-evaluate.cpuprofile'), JSON.stringify(profile));
  session.disconnect();
}

// ── Sizes ─────────────────────────────────────────────────────────────────────────────────
const sizeRows = section('Size (bytes)');
const gzip = (buf) => gzipSync(buf, { level: 9 }).length;
for (const [key, file, what] of [
  ['full', 'dist/grimace-face.js', 'the full module'],
  ['element', 'dist/grimace-face.element.js', 'element + built-in face'],
]) {
  const path = join(root, file);
  if (!existsSync(path)) continue;
  const code = readFileSync(path, 'utf8');
  // The full module is published readable; what a page would ship is it minified. The element
  // bundle is built minified (esbuild, then terser): measured as it is.
  const min =
    key === 'full'
      ? (await transform(code, { minify: true, format: 'esm', target: 'es2022', legalComments: 'none' })).code
      : code;
  results.size[key] = { file, bytes: Buffer.byteLength(code), minified: Buffer.byteLength(min), gzip: gzip(min) };
  sizeRows.push(
    `${`${file}: ${what}`.padEnd(58)} ${'raw ' + results.size[key].bytes}  min ${results.size[key].minified}  gzip ${results.size[key].gzip}`,
  );
}
for (const [key, file] of [
  ['reader', 'dist/grimace-face.reader.js'],
  ['capture', 'dist/grimace-face.capture.js'],
  ['debug', 'dist/grimace-face.debug.js'],
  ['canvas', 'dist/grimace-face.canvas.js'],
  ['identity', 'dist/grimace-face.identity.js'],
]) {
  const path = join(root, file);
  if (!existsSync(path)) continue;
  const code = readFileSync(path);
  results.size[key] = { file, minified: code.length, gzip: gzip(code) };
  sizeRows.push(
    `${`${file}: loaded on demand by the element entry`.padEnd(58)} min ${code.length}  gzip ${gzip(code)}`,
  );
}
{
  // The worker a worker crowd starts (beside the full module).
  const file = 'dist/grimace-face.crowd-worker.js',
    path = join(root, file);
  if (existsSync(path)) {
    const code = readFileSync(path);
    results.size.crowdWorker = { file, minified: code.length, gzip: gzip(code) };
    sizeRows.push(`${`${file}: a worker crowd's worker`.padEnd(58)} min ${code.length}  gzip ${gzip(code)}`);
  }
}

// Where the element bundle's gzip bytes go (before the terser pass, which takes ~3 % off all of it).
sizeRows.push('  dist/grimace-face.element.js by stage:                    min    gzip share');
results.size.elementBreakdown = [];
for (const [label, min, share] of await elementBreakdown(root)) {
  results.size.elementBreakdown.push({ stage: label, minified: min, gzipShare: share });
  sizeRows.push(`    ${label.padEnd(54)} ${String(min).padStart(6)}  ${String(share).padStart(6)}`);
}

// ── Chromium ──────────────────────────────────────────────────────────────────────────────
if (!args.has('--node') && !args.has('--life') && !args.has('--talk') && !compareOnly) {
  const { runBrowser } = await import('./browser.mjs');
  const { results: browser, rows } = await runBrowser(root, { profileDir });
  results.browser = browser;
  const browserRows = section(`Chromium ${browser.chromium} (headless, ${browser.raster}, viewport 1280×960)`);
  for (const [key, label, r] of rows) {
    browserRows.push(formatRow(label, r));
    if (key === 'liveFrameJsSides')
      browserRows.push(
        `${'  ratio: sides different / symmetric'.padEnd(58)} ${browser.liveFrameSidesRatio.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'fullFrameFloor')
      browserRows.push(
        `${'  ratio: our full frame / floor'.padEnd(58)} ${browser.fullFrameRatio.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'fullFrameFloorFrames')
      browserRows.push(
        `${'  ratio: our full frame / same-pictures floor'.padEnd(58)} ${browser.fullFrameRatioFrames.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'frameCostFloorFrames_100')
      browserRows.push(
        `${'  ratio at 100: our fps / same-pictures floor fps'.padEnd(58)} ${browser.fps100Ratio.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'frameCostCrowd_100') {
      browserRows.push(
        `${'  ratio at 100: crowd fps / SVG fps'.padEnd(58)} ${browser.fpsCrowdRatio.toFixed(2).padStart(8)} ×`,
      );
      browserRows.push(
        `${'  ratio at 100: canvas elements fps / SVG fps'.padEnd(58)} ${browser.fpsCanvasRatio.toFixed(2).padStart(8)} ×`,
      );
    }
    if (key === 'frameCostCrowdFloor_100')
      browserRows.push(
        `${'  ratio at 100: crowd fps / crowd floor fps'.padEnd(58)} ${browser.fpsCrowdFloorRatio.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'frameCostCrowdPresetsNoCache_100') {
      const c = browser.presetsCache;
      browserRows.push(
        `${'  presets: faces drawn from the frame cache'.padEnd(58)} ${(c.crowdHitRate * 100).toFixed(1).padStart(8)} %   (${c.facesCached} of ${c.facesCached + c.facesDrawn})`,
      );
      browserRows.push(
        `${'  presets: frame cache lookups that hit'.padEnd(58)} ${(c.cacheHitRate * 100).toFixed(1).padStart(8)} %   (${c.entries} pictures, ${(c.bytes / 2 ** 20).toFixed(1)} MB)`,
      );
      browserRows.push(
        `${'  ratio: presets fps with the cache / without'.padEnd(58)} ${browser.presetsCacheRatio.toFixed(2).padStart(8)} ×`,
      );
    }
    if (key === 'fpsCrowdWorkers2_100')
      browserRows.push(
        `${'  ratio at 100: worker crowd (two) fps / crowd fps'.padEnd(58)} ${browser.fpsCrowdWorkers2Ratio.toFixed(2).padStart(8)} ×`,
      );
    if (key === 'fullFrameOneFaceCanvas')
      browserRows.push(
        `${'  ratio: canvas full frame / SVG full frame'.padEnd(58)} ${browser.fullFrameCanvasRatio.toFixed(2).padStart(8)} ×`,
      );
  }
  const trace = (label, mt) =>
    browserRows.push(
      `${label.padEnd(58)} ${Object.entries(mt)
        .map(([k, v]) => `${k} ${v}`)
        .join(', ')} ms`,
    );
  trace('  100 faces, main thread per frame (trace):', browser.mainThread_100);
  trace('  floor at 100, main thread per frame (trace):', browser.mainThreadFloor_100);
  trace('  same-pictures floor at 100, per frame (trace):', browser.mainThreadFloorFrames_100);
  trace('  crowd of 100, main thread per frame (trace):', browser.mainThreadCrowd_100);
  const m = browser.memory;
  browserRows.push(formatRow(`memory per face (JS heap after GC, ${m.faces} faces)`, m.jsHeapKB));
  browserRows.push(formatRow(`DOM nodes per face`, m.domNodes));
  // The face editor (demo/editor.html): a node dragged along a path, the preview strip on.
  const { benchEditor } = await import('./editor.mjs');
  for (const [key, label, r] of await benchEditor()) {
    browser[key] = r;
    browserRows.push(formatRow(label, r));
  }
}

// Living and talking faces: one face and a crowd of 100 moving against fading, and 100 in a worker crowd.
for (const [kind, skip] of [
  ['living', '--talk'],
  ['talking', '--life'],
]) {
  if (args.has('--node') || args.has(skip) || compareOnly) continue;
  const { MOTION_KINDS, runMotionBrowser } = await import('./browser.mjs');
  const { key, motion, as, issue } = MOTION_KINDS[kind];
  const { results: r, rows, ratios } = await runMotionBrowser(root, kind);
  results[kind] = r;
  const out = section(`Chromium ${r.chromium}: ${kind} faces (issue ${issue})`);
  const share = (v) => `${(v * 100).toFixed(0)} %`;
  for (const [rowKey, label, summary] of rows) {
    out.push(formatRow(label, summary));
    for (const [after, ratioLabel, v] of ratios)
      if (after === rowKey) out.push(`${ratioLabel.padEnd(58)} ${v.toFixed(2).padStart(8)} ×`);
    if (rowKey === rows.filter(([k2]) => k2.startsWith(`${key}Crowd`)).at(-1)?.[0]) {
      const s = r[`${key}RepaintShare`];
      out.push(
        `${`  frames with a repaint: fading / ${as} / both`.padEnd(58)} ${share(s.fade)} / ${share(s[motion])} / ${share(s.both)}`,
      );
    }
  }
}

// ── Before and after ──────────────────────────────────────────────────────────────────────
if (!args.has('--node') && !args.has('--life') && !args.has('--talk') && beforeRev !== 'none') {
  const { BEFORE_SIDES, compareBefore } = await import('./before.mjs');
  const rev = beforeRev ?? BEFORE_SIDES;
  const rows = section(`This build against ${rev} (interleaved rounds, same run)`);
  try {
    results.before = { rev, rows: [] };
    for (const [label, before, after] of await compareBefore(root, rev)) {
      results.before.rows.push({ label, before, after, ratio: after.median / before.median });
      rows.push(formatRow(`before: ${label}`, before));
      rows.push(formatRow(`now:    ${label}`, after));
      rows.push(`${'  ratio: now / before'.padEnd(58)} ${(after.median / before.median).toFixed(2).padStart(8)} ×`);
    }
  } catch (e) {
    rows.push(
      `  not measured: ${rev} could not be checked out or built here (${String(e?.message ?? e).split('\n')[0]})`,
    );
  }
}

console.log(
  `grimace-face benchmark — ${results.machine.cpus} × ${results.machine.model}, ${results.machine.memoryGB} GB, Node ${process.version}`,
);
for (const { title, rows } of sections) {
  console.log(
    `\n${title.padEnd(58)} ${title.startsWith('Size') ? '' : `${'median'.padStart(8)} ${'p95'.padStart(8)}   ${'min–max'.padStart(15)}`}`,
  );
  for (const r of rows) console.log(r);
}
writeFileSync(join(root, 'bench/results.json'), JSON.stringify(results, null, 2) + '\n');
console.log('\nwritten: bench/results.json' + (profileDir ? ', bench/profiles/' : ''));
