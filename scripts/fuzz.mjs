// npm run fuzz -- --runs N --seed S: mutates the built-in face's files and checks that every
// outcome is a clean success or a located FacedataError. Failures are printed with their seed
// and saved under fuzz-failures/<seed>/ so they can be replayed (--replay DIR).
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { checkCase, fuzz } from './fuzz/engine.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({ options: { runs: { type: 'string', default: '500' }, seed: { type: 'string', default: String(Date.now() % 1e6) }, replay: { type: 'string' } } });
const lib = await import(pathToFileURL(join(root, 'dist/grimace-face.js')).href);

if (values.replay) {
  const dir = values.replay;
  const files = JSON.parse(readFileSync(join(dir, 'files.json'), 'utf8'));
  const sources = files.map((url) => ({ url, xml: readFileSync(join(dir, url), 'utf8') }));
  const result = checkCase(lib, sources);
  console.log(result.failure ? `FAIL: ${result.failure}` : `ok: ${result.outcome}`);
  process.exit(result.failure ? 1 : 0);
}

const { files } = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8'));
const sources = files.map((f) => ({ url: f, xml: readFileSync(join(root, 'facedata', f), 'utf8') }));
const runs = Number(values.runs), seed = Number(values.seed);
const t0 = performance.now();
const r = fuzz(lib, sources, { runs, seed });
for (const f of r.failures) {
  const dir = join(root, 'fuzz-failures', String(f.seed));
  mkdirSync(dir, { recursive: true });
  for (const s of f.sources) writeFileSync(join(dir, s.url), s.xml);
  writeFileSync(join(dir, 'files.json'), JSON.stringify(f.sources.map((s) => s.url)));
  console.log(`FAIL seed ${f.seed} (${f.applied.join('; ')}): ${f.reason}\n  saved: ${dir}  replay: npm run fuzz -- --replay ${dir}`);
}
console.log(`${r.runs} cases from seed ${seed} in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${r.accepted} accepted, ${r.rejected} rejected with a FacedataError, ${r.failures.length} failures (slowest case ${r.slowest.toFixed(0)} ms)`);
process.exit(r.failures.length ? 1 : 0);
