// Writes the golden renders (tests/golden/, recipe in tests/golden/cases.mjs) from this repo's
// build: `npm run build && node scripts/golden.mjs`. Regenerate only after an intended change to
// the drawing; tests/unit/golden.test.ts checks src/ against them byte for byte.
//
// The 2009 example (../shared/reference/, CC BY-NC-SA) is rendered but only hashed: its renders are
// never written. Where it is absent, reference-2009.json is left as it is.
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { goldenSuites, render, sha256 } from '../tests/golden/cases.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = join(root, 'dist/grimace-face.js');
if (!existsSync(dist)) {
  console.error(`golden: ${relative(process.cwd(), dist) || dist} not found; run npm run build first`);
  process.exit(1);
}
const lib = await import(pathToFileURL(dist).href);
const out = join(root, 'tests/golden');
const { suites, reference } = goldenSuites(lib, root);

// Start the SVG directories afresh, so a case that left the recipe leaves no file behind.
rmSync(join(out, 'default'), { recursive: true, force: true });
rmSync(join(out, 'fixtures'), { recursive: true, force: true });

let files = 0;
for (const s of suites) {
  const dir = join(out, s.dir);
  mkdirSync(dir, { recursive: true });
  const face = s.face();
  for (const k of s.cases) {
    writeFileSync(join(dir, `${k.name}.svg`), render(lib, face, k));
    files++;
  }
}
console.log(`golden: wrote ${files} SVG files under ${relative(root, out)}/`);

if (!existsSync(reference.path)) {
  console.warn(`golden: ${reference.path} not found; left ${relative(root, out)}/reference-2009.json as it was`);
} else {
  let face;
  try {
    face = reference.face();
  } catch (e) {
    console.error(`golden: the current reader cannot parse ${reference.path}: ${e.message}`);
    for (const p of e.errors ?? []) console.error(`  ${p.file}:${p.line}:${p.column}: ${p.message}`);
    process.exit(1);
  }
  const hashes = {};
  for (const k of reference.cases(face)) hashes[k.name] = sha256(render(lib, face, k));
  writeFileSync(join(out, 'reference-2009.json'), `${JSON.stringify(hashes, null, 2)}\n`);
  console.log(`golden: wrote ${Object.keys(hashes).length} hashes to ${relative(root, out)}/reference-2009.json`);
}
