// npm run bench: prints what grimace-face costs on this machine, and writes bench/results.json.
import { readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { formatRow, timeRounds } from './stats.mjs';
import { syntheticFace } from './synthetic-face.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const lib = await import(join(root, 'dist/grimace-face.js'));
const results = { machine: { cpus: os.cpus().length, model: os.cpus()[0]?.model, node: process.version, date: new Date().toISOString() }, node: {} };
const rows = [];
const record = (key, name, r) => { results.node[key] = r; rows.push(formatRow(name, r)); };

// Parse + compile.
const builtinFiles = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files
  .map((f) => ({ xml: readFileSync(join(root, 'facedata', f), 'utf8'), url: f }));
const synthetic = syntheticFace();
record('parseBuiltin', `parse + compile built-in face XML (${(builtinFiles.reduce((n, f) => n + f.xml.length, 0) / 1024).toFixed(0)} KB)`,
  timeRounds(() => lib.parseFacedata(builtinFiles), { rounds: 20 }));
record('parseSynthetic', `parse + compile synthetic face XML (${(synthetic.length / 1024).toFixed(0)} KB)`,
  timeRounds(() => lib.parseFacedata([synthetic]), { rounds: 20 }));
record('compileBuiltin', 'compile built-in face (from its bundled definition)',
  timeRounds(() => lib.compileFace(lib.getDefaultFace().definition), { rounds: 20, iterations: 20 }));

// evaluate: the JSON-returning call, and the allocation-free frame path a live face uses.
for (const [label, face] of [['built-in', lib.getDefaultFace()], ['synthetic', lib.parseFacedata([synthetic])]]) {
  const single = { joy: 0.75 }, blend = { joy: 0.75, surprise: 0.5 };
  const sweep = Array.from({ length: 64 }, (_, i) => ({ anger: i / 63, sadness: 1 - i / 63 }));
  const frame = lib.createFrame(face);
  const opts = { rounds: 15, iterations: 2000, unit: 'µs' };
  record(`evaluate_${label}_single`, `evaluate ${label}: one emotion (JSON geometry)`, timeRounds(() => lib.evaluate(face, single), opts));
  record(`evaluate_${label}_blend`, `evaluate ${label}: two-emotion blend (JSON geometry)`, timeRounds(() => lib.evaluate(face, blend), opts));
  record(`frame_${label}_single`, `evaluateFrame ${label}: one emotion (frame)`, timeRounds(() => lib.evaluateFrame(face, single, frame), opts));
  record(`frame_${label}_sweep`, `evaluateFrame ${label}: animation sweep (frame)`, timeRounds((k) => lib.evaluateFrame(face, sweep[k % 64], frame), opts));
}

console.log(`grimace-face benchmark — ${results.machine.cpus} × ${results.machine.model}, Node ${process.version}`);
console.log(`${'Node'.padEnd(58)} ${'median'.padStart(8)} ${'p95'.padStart(8)}   ${'min–max'.padStart(15)}`);
for (const r of rows) console.log(r);
writeFileSync(join(root, 'bench/results.json'), JSON.stringify(results, null, 2) + '\n');
console.log('\nwritten: bench/results.json');
