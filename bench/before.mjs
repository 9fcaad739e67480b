// The same measurements for an earlier build, interleaved with this one in the same run, so a
// change can be held to "costs no more than before" on the machine at hand. The earlier commit
// is checked out into a temporary git worktree and built there (its own scripts/build.mjs).
//   node bench/run.mjs --before REV     (run.mjs uses BEFORE_SIDES when not given)
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchChromium } from '../scripts/chromium.mjs';
import { startStaticServer } from '../scripts/static-server.mjs';
import { summarize, timeRounds } from './stats.mjs';
import { syntheticFace } from './synthetic-face.mjs';

/** The last commit before faces were evaluated per side (issue 11). */
export const BEFORE_SIDES = 'a1871ba';

const PAGE = `<!doctype html><body style="margin:0"><div id="stage"></div><script type="module">import * as bench from '/bench/page.js'; window.bench = bench; window.__ready = true;</script></body>`;

/**
 * Builds `rev` beside `root` and measures both builds in alternating rounds: evaluateFrame of the
 * same synthetic face (Node); one live frame, JS only, and the crowds of 100 faces fading
 * (Chromium). Returns rows [label, before, after] of summaries, or throws when the commit cannot
 * be checked out or built.
 */
export async function compareBefore(root, rev) {
  const dir = mkdtempSync(join(tmpdir(), 'grimace-before-'));
  try {
    execFileSync('git', ['-C', root, 'worktree', 'add', '--detach', dir, rev], { stdio: 'pipe' });
    symlinkSync(join(root, 'node_modules'), join(dir, 'node_modules'));
    execFileSync(process.execPath, ['scripts/build.mjs'], { cwd: dir, stdio: 'pipe' });
    const libs = {
      before: await import(pathToFileURL(join(dir, 'dist/grimace-face.js')).href),
      after: await import(pathToFileURL(join(root, 'dist/grimace-face.js')).href),
    };
    const sweep = Array.from({ length: 64 }, (_, i) => ({ anger: i / 63, sadness: 1 - i / 63 }));
    const node = { before: [], after: [] };
    for (let r = 0; r < 6; r++) {
      for (const v of ['before', 'after']) {
        const lib = libs[v],
          face = lib.parseFacedata([syntheticFace()]),
          frame = lib.createFrame(face);
        node[v].push(
          timeRounds((k) => lib.evaluateFrame(face, sweep[k % 64], frame), { rounds: 3, iterations: 2000, unit: 'µs' })
            .median,
        );
      }
    }
    const servers = {
      before: await startStaticServer({ mounts: [['/', dir]] }),
      after: await startStaticServer({ mounts: [['/', root]] }),
    };
    const browser = await launchChromium();
    const live = { before: [], after: [] },
      crowd = { before: [], after: [] },
      workers = { before: [], after: [] };
    try {
      const pages = {};
      for (const v of ['before', 'after']) {
        servers[v].file('/bench/before.html', PAGE);
        const page = await browser.newPage({ viewport: { width: 1280, height: 960 } });
        await page.goto(`${servers[v].url}/bench/before.html`);
        await page.waitForFunction(() => window.__ready === true);
        pages[v] = page;
      }
      // Many short alternating rounds: this shared machine drifts by tens of percent within a minute.
      for (let r = 0; r < 12; r++) {
        for (const v of r % 2 ? ['after', 'before'] : ['before', 'after'])
          live[v].push(...(await pages[v].evaluate(() => window.bench.liveFrameJs(3, 200))));
      }
      // The crowds, 100 faces fading: one canvas (its main-thread time per frame, the first two frames dropped) and
      // two workers (the crowd's own repaints a second).
      // An older commit's bench page may have no crowd measures: then only the rows above are compared.
      const crowds = await pages.before.evaluate(
        () => typeof window.bench.manyKind === 'function' && typeof window.bench.workerCrowd === 'function',
      );
      for (let r = 0; crowds && r < 6; r++) {
        for (const v of r % 2 ? ['after', 'before'] : ['before', 'after']) {
          const t = await pages[v].evaluate(() => window.bench.manyKind('crowd', 100, 62));
          crowd[v].push(...t.costs.slice(2));
          workers[v].push(...(await pages[v].evaluate(() => window.bench.workerCrowd(100, 2, 3))).samples);
        }
      }
    } finally {
      await browser.close();
      await Promise.all(Object.values(servers).map((s) => s.close()));
    }
    const s = (samples, unit) => ({ unit, ...summarize(samples) });
    return [
      ['evaluateFrame synthetic: animation sweep', s(node.before, 'µs'), s(node.after, 'µs')],
      ['one live frame, JS only (built-in face, six primaries)', s(live.before, 'µs'), s(live.after, 'µs')],
      ...(crowd.before.length
        ? [
            ['crowd of 100, one canvas: main-thread time a frame', s(crowd.before, 'ms'), s(crowd.after, 'ms')],
            ['worker crowd of 100, two workers: repaints a second', s(workers.before, 'fps'), s(workers.after, 'fps')],
          ]
        : []),
    ];
  } finally {
    try {
      execFileSync('git', ['-C', root, 'worktree', 'remove', '--force', dir], { stdio: 'pipe' });
    } catch {
      rmSync(dir, { recursive: true, force: true });
    }
  }
}
