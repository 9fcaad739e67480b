// Runs a TypeScript entry of the kit in Node 20 (which cannot run .ts): bundles it with
// esbuild into study/.build/ (its packages stay imports, resolved from study/), then imports
// it. The file name is the bundle's hash, written by rename, so runs at once never collide.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const studyDir = join(dirname(fileURLToPath(import.meta.url)), '..');

/**
 * The kit uses the library's build: the element bundle for the pages, and the package entry that
 * `grimace-face` resolves to (a workspace link to the repository, whose exports point at dist/).
 */
function checkBuild() {
  const repo = join(studyDir, '..');
  const missing = ['dist/grimace-face.element.js', 'dist/esm/index.js'].filter((f) => !existsSync(join(repo, f)));
  if (missing.length) {
    console.error(
      `missing ${missing.join(' and ')}: run \`npm run build\` at the repository root first (\`npm run study\` does)`,
    );
    process.exit(1);
  }
}

export async function runTs(entry) {
  checkBuild();
  const out = await build({
    entryPoints: [join(studyDir, entry)],
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    packages: 'external',
    write: false,
    logLevel: 'warning',
  });
  const code = out.outputFiles[0].text;
  const dir = join(studyDir, '.build');
  const file = join(dir, `${createHash('sha256').update(code).digest('hex').slice(0, 16)}.mjs`);
  if (!existsSync(file)) {
    mkdirSync(dir, { recursive: true });
    const tmp = `${file}.${process.pid}.tmp`;
    writeFileSync(tmp, code);
    renameSync(tmp, file);
    // Old bundles (of code since changed) go after an hour; a run still using one has loaded it.
    for (const f of readdirSync(dir)) {
      const path = join(dir, f);
      if (path !== file && Date.now() - statSync(path).mtimeMs > 3_600_000) rmSync(path, { force: true });
    }
  }
  return import(pathToFileURL(file).href);
}
