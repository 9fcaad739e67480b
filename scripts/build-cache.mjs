// When a build may be skipped: a stamp file holds a hash of the build's inputs (each file's path
// and content, and the tools' versions); a build whose stamp matches, and whose outputs are all
// there, is up to date. Content, not timestamps: a checkout, a copy or `touch` changes times
// but not what the build would make.
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';

/** Every file under `paths` (files or directories, relative to `root`), sorted, except `skip`'s. */
export function inputFiles(root, paths, skip = () => false) {
  const out = [];
  const walk = (path) => {
    if (!existsSync(path) || skip(relative(root, path).split(sep).join('/'))) return;
    if (statSync(path).isDirectory()) for (const name of readdirSync(path).sort()) walk(join(path, name));
    else out.push(path);
  };
  for (const p of paths) walk(join(root, p));
  return out;
}

/** A hash of the files' paths and contents and of `extra` (tool versions, options). */
export function hashInputs(root, files, extra = '') {
  const hash = createHash('sha256').update(extra);
  for (const file of files) hash.update(`\0${relative(root, file).split(sep).join('/')}\0`).update(readFileSync(file));
  return hash.digest('hex');
}

/** The installed version of a package, for the hash (an upgrade of esbuild rebuilds). */
export function versionOf(root, pkg) {
  try {
    return JSON.parse(readFileSync(join(root, 'node_modules', pkg, 'package.json'), 'utf8')).version;
  } catch {
    return 'missing';
  }
}

/** True when `stamp` holds `hash` and every one of `outputs` exists. */
export function isFresh(stamp, hash, outputs) {
  if (!existsSync(stamp) || !outputs.every((o) => existsSync(o))) return false;
  return readFileSync(stamp, 'utf8').trim() === hash;
}

export function writeStamp(stamp, hash) {
  mkdirSync(dirname(stamp), { recursive: true });
  writeFileSync(stamp, hash + '\n');
}

/** What `npm run build` reads: the sources (src/faces/generated is made from facedata/), the face data, the build scripts, the tools. */
const PACKAGE_INPUTS = [
  'src',
  'facedata',
  'tsconfig.json',
  'package.json',
  'scripts/build.mjs',
  'scripts/build-config.mjs',
  'scripts/build-cache.mjs',
  'scripts/default-face.mjs',
  'scripts/custom-elements.mjs',
  'scripts/attribute-types.mjs',
];
/** What it writes; a missing one means building again. */
const PACKAGE_OUTPUTS = [
  'dist/esm/index.js',
  'dist/grimace-face.js',
  'dist/grimace-face.element.js',
  'dist/types/index.d.ts',
  'src/faces/generated/default-face.ts',
  'custom-elements.json',
];

/** The package build's stamp file, the hash of its inputs now, and whether dist/ already matches them. */
export function packageBuildState(root) {
  const files = inputFiles(root, PACKAGE_INPUTS, (p) => p === 'src/faces/generated');
  const hash = hashInputs(
    root,
    files,
    ['esbuild', 'terser', 'typescript'].map((p) => `${p}@${versionOf(root, p)}`).join(' ') +
      ` node@${process.versions.node.split('.')[0]}`,
  );
  // Beside the other build caches, not in dist/ (which is packed).
  const stamp = join(root, 'node_modules/.cache/grimace/package-build.hash');
  return {
    stamp,
    hash,
    fresh: isFresh(
      stamp,
      hash,
      PACKAGE_OUTPUTS.map((o) => join(root, o)),
    ),
  };
}
