#!/usr/bin/env node
// The editor's full geometry check (checkGeometryRules: every channel at six levels with the
// jump sweep, pairs of emotions, gaze, visemes over expressions), at exaggeration 1 and 2, over
// generated faces: the part of issue 26's "valid faces" that is too slow for `npm test`
// (tests/unit/identity-faces.test.ts checks the poses of every face and every channel of
// every 25th). About 1.5 s a face.
//
//   node scripts/check-identities.mjs [--seeds N] [--from K]     (after npm run build)
//
// Checks the faces of seeds "rules K" … "rules K+N-1" (default 1,000 from 0, the suite's
// seeds) and the named identities; prints each violation and exits 1 if there was one.
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const lib = await import(pathToFileURL(join(root, 'dist/esm/index.js')).href);
const tools = await import(pathToFileURL(join(root, 'dist/esm/tools.js')).href);
const arg = (name, fallback) =>
  process.argv.includes(name) ? Number(process.argv[process.argv.indexOf(name) + 1]) : fallback;
const count = arg('--seeds', 1000),
  from = arg('--from', 0);

const faces = [
  ...Object.keys(lib.NAMED_IDENTITIES).map((name) => [name, () => lib.createFace(name)]),
  ...Array.from({ length: count }, (_, i) => [`seed:rules ${from + i}`, () => lib.randomFace(`rules ${from + i}`)]),
];
const t0 = performance.now();
let bad = 0;
for (const [i, [name, make]] of faces.entries()) {
  const violations = tools.checkGeometryRules(await make(), { exaggerations: [1, 2] });
  for (const v of violations) console.log(`${name}: ${v.channel} at ${v.intensity}: ${v.message}`);
  if (violations.length) bad++;
  if ((i + 1) % 50 === 0)
    console.error(
      `${i + 1} of ${faces.length} faces checked, ${bad} with violations (${((performance.now() - t0) / 1000).toFixed(0)} s)`,
    );
}
console.error(
  `${faces.length} faces checked in ${((performance.now() - t0) / 1000).toFixed(0)} s: ${bad} with violations`,
);
process.exit(bad ? 1 : 0);
