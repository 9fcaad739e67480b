// npm run fuzz -- --runs N --seed S: mutates the built-in face's files and checks that every
// outcome is a clean success or a located FacedataError (see scripts/fuzz/engine.mjs).
//
// Each case runs in a worker thread with a time limit (--timeout ms: a hang) and a heap limit
// (--memory MB: an unbounded allocation); a worker that hangs or dies is replaced. Failures are
// printed with their seed and saved under fuzz-failures/<seed>/ (files.json + the mutated
// files, and with --minimize a shrunk copy in fuzz-failures/<seed>/min/) for replaying:
//   npm run fuzz -- --replay fuzz-failures/<seed>      (also takes tests/fixtures/fuzz/<case>)
import { availableParallelism } from 'node:os';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { Worker } from 'node:worker_threads';
import { caseFor, checkCase, judge, minimize } from './fuzz/engine.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({
  options: {
    runs: { type: 'string', default: '500' },
    seed: { type: 'string', default: String(Date.now() % 1e6) },
    replay: { type: 'string' },
    timeout: { type: 'string', default: '10000' },
    slow: { type: 'string', default: '2000' },
    memory: { type: 'string', default: '512' },
    workers: { type: 'string', default: String(Math.max(1, Math.min(4, availableParallelism() - 1))) },
    minimize: { type: 'boolean', default: false },
    out: { type: 'string', default: join(root, 'fuzz-failures') },
    // Another build of the library (a path), e.g. to check the fuzzer itself.
    lib: { type: 'string', default: join(root, 'dist/grimace-face.js') },
  },
});
const libUrl = pathToFileURL(values.lib).href;
const timeoutMs = Number(values.timeout),
  slowMs = Number(values.slow),
  memoryMb = Number(values.memory);

/** A worker that checks one case at a time; run() resolves with { result, ms } or { failure }. */
function startWorker() {
  const worker = new Worker(new URL('./fuzz/worker.mjs', import.meta.url), {
    workerData: { lib: libUrl },
    resourceLimits: {
      maxOldGenerationSizeMb: memoryMb,
      maxYoungGenerationSizeMb: Math.min(64, memoryMb / 4),
      stackSizeMb: 4,
    },
  });
  let pending = null;
  let dead = null;
  const ready = new Promise((resolve, reject) => {
    worker.once('message', (m) => (m.ready ? resolve() : reject(new Error('worker: unexpected first message'))));
    worker.once('error', reject);
  });
  const settle = (value) => {
    if (!pending) return;
    clearTimeout(pending.timer);
    const { resolve } = pending;
    pending = null;
    resolve(value);
  };
  worker.on('message', (m) => {
    if (!m.ready) settle({ result: m.result, ms: m.ms });
  });
  worker.on('error', (e) => {
    dead = e;
    const oom = e?.code === 'ERR_WORKER_OUT_OF_MEMORY';
    settle({
      failure: oom
        ? `unbounded allocation: the case used more than the ${memoryMb} MB heap limit`
        : `the worker died: ${e?.stack ?? e}`,
    });
  });
  worker.on('exit', (code) => {
    dead ??= new Error(`exit ${code}`);
    settle({ failure: `the worker exited (code ${code}) during the case` });
  });
  return {
    ready,
    get dead() {
      return dead;
    },
    run(sources) {
      return new Promise((resolve) => {
        const timer = setTimeout(() => {
          settle({ failure: `hang: no result within ${timeoutMs} ms` });
          dead = new Error('terminated after a hang');
          worker.terminate();
        }, timeoutMs);
        pending = { resolve, timer };
        worker.postMessage({ sources });
      });
    },
    close: () => worker.terminate(),
  };
}

/** Checks a case in a worker; a dead worker is replaced. Returns the failure reason or { outcome }. */
async function checkInWorker(slot, sources) {
  if (!slot.w || slot.w.dead) {
    slot.w = startWorker();
    await slot.w.ready;
  }
  const r = await slot.w.run(sources);
  if (r.failure) return { failure: r.failure, ms: timeoutMs };
  const reason = judge(r.result, r.ms, slowMs);
  return reason ? { failure: reason, ms: r.ms } : { outcome: r.result.outcome, ms: r.ms };
}

function readCase(dir) {
  const files = JSON.parse(readFileSync(join(dir, 'files.json'), 'utf8'));
  return files.map((url) => ({ url, xml: readFileSync(join(dir, url), 'utf8') }));
}

function saveCase(dir, sources, note) {
  mkdirSync(dir, { recursive: true });
  for (const s of sources) writeFileSync(join(dir, s.url), s.xml);
  writeFileSync(join(dir, 'files.json'), JSON.stringify(sources.map((s) => s.url)));
  if (note) writeFileSync(join(dir, 'failure.txt'), note + '\n');
  // The saved case must be the case: the files read back byte for byte.
  const back = readCase(dir);
  if (back.some((s, i) => s.xml !== sources[i].xml)) console.log(`  warning: ${dir} does not read back identically`);
}

if (values.replay) {
  const slot = {};
  const sources = readCase(values.replay);
  const r = await checkInWorker(slot, sources);
  await slot.w?.close();
  console.log(r.failure ? `FAIL: ${r.failure}` : `ok: ${r.outcome} (${r.ms.toFixed(0)} ms)`);
  process.exit(r.failure ? 1 : 0);
}

const { files } = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8'));
const builtin = files.map((f) => ({ url: f, xml: readFileSync(join(root, 'facedata', f), 'utf8') }));
const runs = Number(values.runs),
  seed = Number(values.seed);
const t0 = performance.now();
const counts = { accepted: 0, rejected: 0 };
const failures = [];
let slowest = 0,
  next = 0,
  done = 0;
const slots = Array.from({ length: Number(values.workers) }, () => ({}));
await Promise.all(
  slots.map(async (slot) => {
    while (next < runs) {
      const caseSeed = seed + next++;
      let mutated;
      try {
        mutated = caseFor(builtin, caseSeed);
      } catch (e) {
        // A bug in the fuzzer itself: report it and go on with the other cases.
        console.log(`FUZZER BUG seed ${caseSeed}: a mutation threw ${e?.stack ?? e}`);
        failures.push({ seed: caseSeed, reason: 'the mutation threw', sources: [], dir: '' });
        continue;
      }
      const { sources, applied } = mutated;
      const r = await checkInWorker(slot, sources);
      slowest = Math.max(slowest, r.ms);
      if (r.failure) {
        const dir = join(values.out, String(caseSeed));
        saveCase(dir, sources, `seed ${caseSeed} (${applied.join('; ')}): ${r.failure}`);
        console.log(
          `FAIL seed ${caseSeed} (${applied.join('; ')}): ${r.failure}\n  saved: ${dir}  replay: npm run fuzz -- --replay ${dir}`,
        );
        failures.push({ seed: caseSeed, reason: r.failure, sources, dir });
      } else counts[r.outcome]++;
      if (++done % 1000 === 0) console.log(`… ${done} cases, ${failures.length} failures`);
    }
  }),
);
await Promise.all(slots.map((s) => s.w?.close()));

if (values.minimize && failures.length) {
  const lib = await import(libUrl);
  for (const f of failures) {
    if (!f.dir || /^hang|^unbounded|^the worker/.test(f.reason)) continue; // in-process would hang or die
    const small = minimize(lib, f.sources, f.reason);
    const again = checkCase(lib, small);
    saveCase(join(f.dir, 'min'), small, `seed ${f.seed}, minimised: ${again.failure}`);
    console.log(
      `  seed ${f.seed} minimised to ${small.map((s) => `${s.url} (${s.xml.length} chars)`).join(', ')}: ${join(f.dir, 'min')}`,
    );
  }
}
console.log(
  `${runs} cases from seed ${seed} in ${((performance.now() - t0) / 1000).toFixed(1)} s (${slots.length} workers): ${counts.accepted} accepted, ${counts.rejected} rejected with a FacedataError, ${failures.length} failures (slowest case ${slowest.toFixed(0)} ms)`,
);
process.exit(failures.length ? 1 : 0);
