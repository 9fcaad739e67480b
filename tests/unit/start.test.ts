// Starting in seconds: `npm start`, `npm run dev` and `npm pack` build only what changed, by the
// content of the inputs (scripts/build-cache.mjs), and `npm pack --json` prints only its JSON.
// The servers run in a copy of the checkout, so that their builds never rewrite files the
// other test files are serving. Times are printed, not asserted (a busy machine is slow, not
// wrong): what is asserted is that nothing is rebuilt that need not be, and that a change
// reaches the open page.
import { spawn, execFileSync, type ChildProcess } from 'node:child_process';
import {
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  symlinkSync,
  utimesSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { hashInputs, inputFiles, isFresh, packageBuildState, writeStamp } from '../../scripts/build-cache.mjs';

const ROOT = join(import.meta.dirname, '../..');

describe('the build cache', () => {
  it('hashes content, not timestamps: touching a file changes nothing, editing it does', () => {
    const dir = mkdtempSync(join(tmpdir(), 'grimace-cache-'));
    try {
      mkdirSync(join(dir, 'src/faces/generated'), { recursive: true });
      writeFileSync(join(dir, 'src/a.ts'), 'export const a = 1;\n');
      writeFileSync(join(dir, 'src/faces/generated/g.ts'), 'made from the others\n');
      const hash = (): string =>
        hashInputs(
          dir,
          inputFiles(dir, ['src'], (p: string) => p === 'src/faces/generated'),
        );
      const first = hash();
      utimesSync(join(dir, 'src/a.ts'), new Date(2030, 0, 1), new Date(2030, 0, 1));
      writeFileSync(join(dir, 'src/faces/generated/g.ts'), 'made again\n'); // skipped: an output, not an input
      expect(hash()).toBe(first);
      writeFileSync(join(dir, 'src/a.ts'), 'export const a = 2;\n');
      expect(hash()).not.toBe(first);
      // A stamp holds the hash; fresh only while it matches and the outputs are there.
      const stamp = join(dir, 'cache/stamp');
      writeStamp(stamp, hash());
      expect(isFresh(stamp, hash(), [join(dir, 'src/a.ts')])).toBe(true);
      expect(isFresh(stamp, first, [join(dir, 'src/a.ts')])).toBe(false);
      expect(isFresh(stamp, hash(), [join(dir, 'dist/missing.js')])).toBe(false);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it("the checkout's dist/ is up to date (the suite brought it there once, before the test files)", () => {
    expect(packageBuildState(ROOT).fresh).toBe(true);
  });
});

describe('npm pack --json', () => {
  it('prints only the JSON (the build, run first, speaks on stderr)', () => {
    const out = execFileSync('npm', ['pack', '--json', '--dry-run'], {
      cwd: ROOT,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    const [packed] = JSON.parse(out);
    expect(packed.name).toBe('grimace-face');
    expect(packed.files.map((f: { path: string }) => f.path)).toContain('dist/grimace-face.js');
  });
});

/** A copy of the checkout (node_modules linked, its build caches copied), fresh as the checkout is. */
function copyCheckout(): string {
  const dir = mkdtempSync(join(tmpdir(), 'grimace-start-'));
  for (const name of [
    'src',
    'demo',
    'scripts',
    'facedata',
    'dtd',
    'dist',
    'types',
    'package.json',
    'tsconfig.json',
    'custom-elements.json',
  ]) {
    if (existsSync(join(ROOT, name))) cpSync(join(ROOT, name), join(dir, name), { recursive: true });
  }
  mkdirSync(join(dir, 'node_modules'));
  for (const name of readdirSync(join(ROOT, 'node_modules'))) {
    if (name !== '.cache') symlinkSync(join(ROOT, 'node_modules', name), join(dir, 'node_modules', name));
  }
  cpSync(join(ROOT, 'node_modules/.cache/grimace'), join(dir, 'node_modules/.cache/grimace'), { recursive: true });
  return dir;
}

interface Started {
  readonly child: ChildProcess;
  readonly url: string;
  /** ms from the spawn to the first page served. */
  readonly ms: number;
  output(): string;
}

/** Starts `node scripts/serve.mjs [args]` in `dir` on a free port; resolves when it serves the demo. */
async function serve(dir: string, args: string[] = []): Promise<Started> {
  const t0 = performance.now();
  const child = spawn(process.execPath, [join(dir, 'scripts/serve.mjs'), ...args], {
    cwd: dir,
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  child.stdout!.on('data', (d) => {
    out += d;
  });
  child.stderr!.on('data', (d) => {
    out += d;
  });
  const url = await new Promise<string>((resolve, reject) => {
    const check = (): void => {
      const m = /ready in \d+ ms: (http:\/\/\S+)/.exec(out);
      if (m) resolve(m[1]!);
    };
    child.stdout!.on('data', check);
    child.on('exit', (code) => reject(new Error(`serve.mjs ended (${code}) before serving:\n${out}`)));
  });
  expect((await fetch(url)).status).toBe(200);
  return { child, url, ms: performance.now() - t0, output: () => out };
}

function stop(s: Started | undefined): Promise<void> {
  if (!s || s.child.exitCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    s.child.once('exit', () => resolve());
    s.child.kill('SIGTERM');
  });
}

describe('npm start and npm run dev', () => {
  let dir = '';
  let running: Started | undefined;
  beforeAll(() => {
    dir = copyCheckout();
  });
  afterAll(async () => {
    await stop(running);
    rmSync(dir, { recursive: true, force: true });
  });

  it('npm start with an up-to-date dist/ serves without building it or the demo again', async () => {
    const before = statSync(join(dir, 'dist/grimace-face.js')).mtimeMs;
    running = await serve(dir);
    console.log(`npm start served after ${Math.round(running.ms)} ms (dist/ up to date)`);
    expect(running.output()).toMatch(/dist\/ is up to date/);
    expect(running.output()).not.toMatch(/built dist\//);
    expect(statSync(join(dir, 'dist/grimace-face.js')).mtimeMs).toBe(before);
    await stop(running);
  });

  it('npm run dev rebuilds the demo on a change and tells the open page to reload', async () => {
    running = await serve(dir, ['--dev']);
    // The pages carry the reload script.
    expect(await (await fetch(running.url)).text()).toContain('/__dev/events');
    const events = await fetch(`${running.url}__dev/events`);
    const reader = events.body!.getReader();
    const decoder = new TextDecoder();
    let stream = '';
    const next = async (pattern: RegExp): Promise<void> => {
      while (!pattern.test(stream)) {
        const { value, done } = await reader.read();
        if (done) throw new Error(`the event stream ended: ${stream}`);
        stream += decoder.decode(value);
      }
    };
    await next(/: connected/);
    const t0 = performance.now();
    writeFileSync(
      join(dir, 'demo/demo.ts'),
      readFileSync(join(dir, 'demo/demo.ts'), 'utf8') + '\n(globalThis as { devEdit?: number }).devEdit = 42;\n',
    );
    await next(/event: reload/);
    console.log(
      `npm run dev: the page was told to reload ${Math.round(performance.now() - t0)} ms after the change (${/demo rebuilt in \d+ ms/.exec(running.output())?.[0] ?? 'no rebuild reported'})`,
    );
    expect(await (await fetch(`${running.url}build/demo.js`)).text()).toContain('devEdit = 42');
    expect(running.output()).toMatch(/demo rebuilt in \d+ ms, pages reloading/);
    await reader.cancel();
  });
});

describe('without Chromium', () => {
  it('the run stops before any test with one message that says how to install it', () => {
    let out = '',
      code = 0;
    try {
      execFileSync(
        process.execPath,
        [join(ROOT, 'node_modules/vitest/vitest.mjs'), 'run', '--project', 'full', 'tests/browser/live-sides.test.ts'],
        {
          cwd: ROOT,
          encoding: 'utf8',
          stdio: ['ignore', 'pipe', 'pipe'],
          env: { ...process.env, CHROMIUM_PATH: '/nonexistent/chromium', GRIMACE_CHROMIUM_ENDPOINT: '' },
        },
      );
    } catch (e) {
      const err = e as { status: number; stdout: string; stderr: string };
      code = err.status;
      out = err.stdout + err.stderr;
    }
    expect(code).toBe(1);
    expect(out.match(/npm test needs Chromium/g)).toHaveLength(1);
    expect(out).toContain('CHROMIUM_PATH is /nonexistent/chromium, which does not exist');
    expect(out).toContain('npm run test:quick');
    expect(out).not.toMatch(/✓|×|FAIL/);
  });
});
