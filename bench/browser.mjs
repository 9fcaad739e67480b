// The Chromium half of `npm run bench`: Debian's Chromium through playwright-core, pages served
// by the project's static server (scripts/static-server.mjs), the measurements themselves in
// bench/page.js. Chromium runs with --disable-gpu, so everything is rastered in software.
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { launchChromium } from '../scripts/chromium.mjs';
import { startStaticServer } from '../scripts/static-server.mjs';
import { summarize } from './stats.mjs';

const PAGE = `<!doctype html><html><head><meta charset="utf-8"><style>body{margin:0;background:#fff}</style>
<script type="module">import * as bench from '/bench/page.js'; window.bench = bench; window.__ready = true;</script>
</head><body><div id="stage"></div></body></html>`;

/** Samples → summary with a unit. */
const stats = (samples, unit) => ({ unit, ...summarize(samples) });
/** Frames per second from frame intervals (ms): per round of `per` frames. */
const fpsRounds = (intervals, per) => {
  per = Math.max(1, Math.min(per, Math.floor(intervals.length / 5))); // at least 5 rounds when frames are few
  const out = [];
  for (let i = 0; i + per <= intervals.length; i += per)
    out.push(1000 / (intervals.slice(i, i + per).reduce((a, b) => a + b, 0) / per));
  return out;
};

/**
 * Runs the browser measurements; returns { results, rows } where rows are [key, label, summary].
 * With `profileDir`, also writes a CPU profile and a trace of 100 animating faces there.
 */
/** A fresh page of the benchmark, once its faces are ready. */
async function openBenchPage(browser, server) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 960 } });
  page.on('pageerror', (e) => {
    throw e;
  });
  await page.goto(server.url + '/bench/index.html');
  await page.waitForFunction(() => window.__ready === true);
  return page;
}

export async function runBrowser(root, { profileDir } = {}) {
  const server = await startStaticServer({ mounts: [['/', root]] });
  server.file('/bench/index.html', PAGE);
  const browser = await launchChromium(['--enable-precise-memory-info']);
  const rows = [];
  const results = { chromium: browser.version(), raster: 'software (--disable-gpu)' };
  const record = (key, label, summary) => {
    results[key] = summary;
    rows.push([key, label, summary]);
  };
  try {
    const open = () => openBenchPage(browser, server);

    // One live frame, JavaScript only.
    let page = await open();
    // Symmetric and asymmetric (the sweep's two emotions on opposite sides) in interleaved rounds.
    const js = [],
      jsSides = [];
    for (let round = 0; round < 3; round++) {
      js.push(...(await page.evaluate(() => window.bench.liveFrameJs(5, 200))));
      jsSides.push(...(await page.evaluate(() => window.bench.liveFrameJs(5, 200, true))));
    }
    record('liveFrameJs', 'one live frame, JS only (setEmotion + attribute writes)', stats(js, 'µs'));
    record('liveFrameJsSides', 'one live frame, JS only, the two sides different', stats(jsSides, 'µs'));
    results.liveFrameSidesRatio = results.liveFrameJsSides.median / results.liveFrameJs.median;

    // A full frame of one animating face vs the floor (same SVG, precomputed d strings).
    const ROUND = 30;
    const one = await page.evaluate((n) => window.bench.oneFace(n), 15 * ROUND + 1);
    const perRound = (costs) => {
      const out = [];
      for (let i = 0; i + ROUND <= costs.length; i += ROUND)
        out.push(costs.slice(i, i + ROUND).reduce((a, b) => a + b, 0) / ROUND);
      return out;
    };
    const ours = stats(perRound(one.ours.costs.slice(2)), 'ms');
    const floor = stats(perRound(one.floor.costs.slice(2)), 'ms');
    record('fullFrameOneFace', `full frame, one fading face (main thread: JS+style+layout+paint)`, ours);
    record('fullFrameFloor', `floor: ${one.dWrites} precomputed d strings into the same SVG`, floor);
    results.fullFrameRatio = ours.median / floor.median;
    const floorFrames = stats(perRound(one.floorFrames.costs.slice(2)), 'ms');
    record(
      'fullFrameFloorFrames',
      `floor, same pictures: ${one.attributeWrites} precomputed attributes (d, opacity, display)`,
      floorFrames,
    );
    results.fullFrameRatioFrames = ours.median / floorFrames.median;
    results.oneFaceElements = { svgElements: one.elements, paths: one.paths, dWritesPerFrame: one.dWrites };
    record('fpsOneFaceAlone', 'fps, the one fading face', stats(fpsRounds(one.ours.intervals.slice(2), ROUND), 'fps'));
    await page.close();

    // Many faces at once.
    for (const count of [1, 10, 50]) {
      page = await open();
      const t = await page.evaluate((n) => window.bench.manyFaces(...n), [count, 10 * ROUND + 2]);
      record(
        `fps_${count}`,
        `fps, ${count} face${count > 1 ? 's' : ''} fading at once (96 px)`,
        stats(fpsRounds(t.intervals.slice(2), ROUND), 'fps'),
      );
      record(
        `frameCost_${count}`,
        `  main-thread time per frame, ${count} face${count > 1 ? 's' : ''}`,
        stats(t.costs.slice(2), 'ms'),
      );
      await page.close();
    }
    // 100 faces and the two floors at 100 (100 copies of the SVG given precomputed `d` strings,
    // or every changing attribute), in interleaved rounds, so that the machine's drift between
    // runs (other virtual machines on the same cores) falls on all three alike.
    const kinds = [
      [
        '',
        'fps, 100 faces fading at once (96 px)',
        'main-thread time per frame, 100 faces',
        (n) => window.bench.manyFaces(100, n),
      ],
      [
        'Floor',
        'floor: fps, 100 SVG copies given precomputed d strings',
        'main-thread time per frame, floor at 100',
        (n) => window.bench.manyFloor(100, n, 'd'),
      ],
      [
        'FloorFrames',
        'floor, same pictures: fps, 100 SVG copies given precomputed attributes',
        'main-thread time per frame, same-pictures floor at 100',
        (n) => window.bench.manyFloor(100, n, 'frames'),
      ],
      // The same faces and fades drawn on canvases: 100 elements with renderer="canvas", and one crowd canvas (createCrowd).
      [
        'Canvas',
        'fps, 100 faces fading, renderer="canvas" elements',
        'main-thread time per frame, 100 canvas elements',
        (n) => window.bench.manyKind('canvas', 100, n),
      ],
      [
        'Crowd',
        'fps, 100 faces fading, one crowd canvas',
        'main-thread time per frame, crowd of 100',
        (n) => window.bench.manyKind('crowd', 100, n),
      ],
      // The crowd's floor: its pictures recorded once per sweep state, then only replayed.
      [
        'CrowdFloor',
        'crowd floor: fps, the same pictures precomputed and replayed',
        'main-thread time per frame, crowd floor',
        (n) => window.bench.crowdFloor(100, n),
      ],
      // The worker crowd (createWorkerCrowd), one and two workers: a sample is one second of the
      // crowd's own repaints (stats.frames, the band that repainted least), not the page's
      // animation frames, which go on while the workers draw; no main-thread cost (it is idle).
      [
        'CrowdWorker',
        'fps, 100 faces fading, worker crowd, one worker',
        null,
        () => window.bench.workerCrowd(100, 1, 5),
      ],
      [
        'CrowdWorkers2',
        'fps, 100 faces fading, worker crowd, two workers',
        null,
        () => window.bench.workerCrowd(100, 2, 5),
      ],
    ];
    const fps100 = kinds.map(() => []),
      cost100 = kinds.map(() => []);
    for (let round = 0; round < 3; round++) {
      for (const [k, [key, , costLabel, run]] of kinds.entries()) {
        page = await open();
        const t = await page.evaluate(run, 4 * ROUND + 2);
        if (costLabel === null) {
          const workers = key === 'CrowdWorker' ? 1 : 2;
          if (t.inWorkers !== workers)
            throw new Error(`bench: the worker crowd drew ${t.inWorkers} of ${workers} bands in workers`);
          fps100[k].push(...t.samples);
        } else {
          fps100[k].push(...fpsRounds(t.intervals.slice(2), ROUND));
          cost100[k].push(...t.costs.slice(2));
        }
        await page.close();
      }
    }
    for (const [k, [key, fpsLabel, costLabel]] of kinds.entries()) {
      record(`fps${key}_100`, fpsLabel, stats(fps100[k], 'fps'));
      if (costLabel !== null) record(`frameCost${key}_100`, `  ${costLabel}`, stats(cost100[k], 'ms'));
    }
    results.fpsCrowdWorkers2Ratio = results.fpsCrowdWorkers2_100.median / results.fpsCrowd_100.median;
    results.fps100Ratio = results.fps_100.median / results.fpsFloorFrames_100.median;
    results.fpsCrowdRatio = results.fpsCrowd_100.median / results.fps_100.median;
    results.fpsCanvasRatio = results.fpsCanvas_100.median / results.fps_100.median;
    results.fpsCrowdFloorRatio = results.fpsCrowd_100.median / results.fpsCrowdFloor_100.median;

    // 100 faces on one crowd canvas cycling through the 21 presets (no fade: each face jumps to
    // its next preset every PRESET_EVERY frames, out of phase), with the shared frame cache and
    // without one, in interleaved rounds; the cache's hit rate over the measured frames.
    const PRESET_EVERY = 10;
    results.presetsEvery = PRESET_EVERY;
    const presetKinds = [
      ['CrowdPresets', true],
      ['CrowdPresetsNoCache', false],
    ];
    const presetFps = presetKinds.map(() => []),
      presetCost = presetKinds.map(() => []),
      presetRates = presetKinds.map(() => []);
    for (let round = 0; round < 3; round++) {
      for (const [k, [, cache]] of presetKinds.entries()) {
        page = await open();
        const t = await page.evaluate(
          ([n, every, cache]) => window.bench.crowdPresets(100, n, every, cache),
          [4 * ROUND + 2, PRESET_EVERY, cache],
        );
        presetFps[k].push(...fpsRounds(t.intervals.slice(2), ROUND));
        presetCost[k].push(...t.costs.slice(2));
        presetRates[k].push(t);
        await page.close();
      }
    }
    record(
      'fpsCrowdPresets_100',
      `fps, 100 faces cycling 21 presets (every ${PRESET_EVERY} frames), crowd + cache`,
      stats(presetFps[0], 'fps'),
    );
    record(
      'frameCostCrowdPresets_100',
      '  main-thread time per frame, presets with the cache',
      stats(presetCost[0], 'ms'),
    );
    record(
      'fpsCrowdPresetsNoCache_100',
      `fps, the same presets, crowd without a frame cache`,
      stats(presetFps[1], 'fps'),
    );
    record(
      'frameCostCrowdPresetsNoCache_100',
      '  main-thread time per frame, presets without a cache',
      stats(presetCost[1], 'ms'),
    );
    const sum = (list, key) => list.reduce((a, t) => a + t[key], 0);
    const r0 = presetRates[0];
    results.presetsCache = {
      crowdHitRate: sum(r0, 'facesCached') / (sum(r0, 'facesCached') + sum(r0, 'facesDrawn')),
      cacheHitRate: sum(r0, 'cacheHits') / (sum(r0, 'cacheHits') + sum(r0, 'cacheMisses')),
      facesCached: sum(r0, 'facesCached'),
      facesDrawn: sum(r0, 'facesDrawn'),
      repaints: sum(r0, 'repaints'),
      entries: Math.max(...r0.map((t) => t.cacheEntries)),
      bytes: Math.max(...r0.map((t) => t.cacheBytes)),
      evictions: sum(r0, 'cacheEvictions'),
    };
    results.presetsCacheRatio = results.fpsCrowdPresets_100.median / results.fpsCrowdPresetsNoCache_100.median;

    // One face, a full frame: the canvas renderer against the SVG renderer, interleaved rounds.
    const oneKinds = [
      ['Svg', 'svg'],
      ['Canvas', 'canvas'],
    ];
    const oneCosts = oneKinds.map(() => []);
    for (let round = 0; round < 3; round++) {
      for (const [k, [, renderer]] of oneKinds.entries()) {
        page = await open();
        const t = await page.evaluate(([r, n]) => window.bench.oneFaceKind(r, n), [renderer, 5 * ROUND + 2]);
        oneCosts[k].push(...perRound(t.costs.slice(2)));
        await page.close();
      }
    }
    record('fullFrameOneFaceSvg', 'full frame, one fading face (300 px), SVG renderer', stats(oneCosts[0], 'ms'));
    record('fullFrameOneFaceCanvas', 'full frame, one fading face (300 px), canvas renderer', stats(oneCosts[1], 'ms'));
    results.fullFrameCanvasRatio = results.fullFrameOneFaceCanvas.median / results.fullFrameOneFaceSvg.median;
    // Where the main thread's time goes, for each of the three.
    for (const [name, start] of [
      ['mainThread_100', () => window.bench.startFaces(100)],
      ['mainThreadFloor_100', () => window.bench.startFloor(100, 'd')],
      ['mainThreadFloorFrames_100', () => window.bench.startFloor(100, 'frames')],
      ['mainThreadCrowd_100', () => window.bench.startCrowd(100)],
    ]) {
      page = await open();
      results[name] = await breakdown(browser, page, name === 'mainThread_100' ? profileDir : undefined, start);
      await page.close();
    }

    // Memory per face: JS heap and DOM nodes for 100 faces, after GC.
    page = await open();
    results.memory = await memoryPerFace(page, 100, 5);
    await page.close();
  } finally {
    await browser.close();
    await server.close();
  }
  return { results, rows };
}

async function memoryPerFace(page, count, rounds) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const metrics = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    const { metrics } = await cdp.send('Performance.getMetrics');
    return Object.fromEntries(metrics.map((m) => [m.name, m.value]));
  };
  const heap = [],
    nodes = [];
  for (let r = 0; r < rounds; r++) {
    const before = await metrics();
    await page.evaluate((n) => window.bench.createFaces(n), count);
    const after = await metrics();
    heap.push((after.JSHeapUsedSize - before.JSHeapUsedSize) / count / 1024);
    nodes.push((after.Nodes - before.Nodes) / count);
    await page.evaluate(() => window.bench.clear());
  }
  return { faces: count, jsHeapKB: stats(heap, 'KB'), domNodes: stats(nodes, 'nodes') };
}

/**
 * Where the main thread's time goes with 100 faces fading: a trace of ~2 s, summed by event
 * (script, style, layout, paint…), per frame. With profileDir, also a CPU profile of the same.
 */
async function breakdown(browser, page, profileDir, start) {
  await page.evaluate(start);
  const cdp = await page.context().newCDPSession(page);
  if (profileDir) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.start');
  }
  await browser.startTracing(page, { categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] });
  const t = await page.evaluate(() => window.bench.frameTiming(40));
  const trace = JSON.parse((await browser.stopTracing()).toString());
  await page.evaluate(() => window.bench.stopFaces());
  if (profileDir) {
    const { profile } = await cdp.send('Profiler.stop');
    mkdirSync(profileDir, { recursive: true });
    writeFileSync(join(profileDir, 'chromium-100-faces.cpuprofile'), JSON.stringify(profile));
    writeFileSync(join(profileDir, 'chromium-100-faces.trace.json'), JSON.stringify(trace));
  }
  const events = trace.traceEvents ?? trace;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const names = {
    FunctionCall: 'script',
    FireAnimationFrame: 'script',
    EvaluateScript: 'script',
    UpdateLayoutTree: 'style',
    Layout: 'layout',
    PrePaint: 'prepaint',
    Paint: 'paint',
    Layerize: 'layerize',
    UpdateLayer: 'paint',
    Commit: 'commit',
  };
  const sums = {};
  // Top-level events only (nested events are already in their parent's duration).
  let end = -1;
  for (const e of events
    .filter((e) => e.ph === 'X' && e.pid === main?.pid && e.tid === main?.tid && names[e.name])
    .sort((a, b) => a.ts - b.ts)) {
    if (e.ts < end) continue;
    end = e.ts + e.dur;
    sums[names[e.name]] = (sums[names[e.name]] ?? 0) + e.dur / 1000;
  }
  const frames = t.costs.length;
  const order = ['script', 'style', 'layout', 'prepaint', 'paint', 'layerize', 'commit'];
  return Object.fromEntries(order.filter((k) => k in sums).map((k) => [k, +(sums[k] / frames).toFixed(2)]));
}

/**
 * The motions measured against fading, each in a Chromium of its own: idle life (issue 24) and
 * speech (issue 25). `motion` is bench/page.js's name for it, `key` the results' prefix, `Mode`
 * the keys' name for it, `as` how a label says it, `bar` the issue's bar for its ratio, `worker`
 * the modes the worker crowd is measured in.
 */
export const MOTION_KINDS = {
  living: {
    issue: 24,
    motion: 'life',
    key: 'living',
    Mode: 'Life',
    as: 'living',
    bar: '',
    worker: ['life', 'fade', 'both'],
  },
  talking: {
    issue: 25,
    motion: 'speak',
    key: 'speaking',
    Mode: 'Speak',
    as: 'speaking',
    bar: ' (bar: 1.3)',
    worker: ['speak', 'fade'],
  },
};

/**
 * One motion (a key of MOTION_KINDS) against fading, in interleaved rounds: one <grimace-face>
 * (300 px) fading, moving and both, full frame; 100 faces on one crowd canvas, the same three,
 * main-thread time per frame and face and the share of frames that repainted; and 100 faces in
 * a worker crowd (two workers), its repaints a second and the page's frames meanwhile.
 * Returns { results, rows, ratios }: rows as runBrowser's, ratios [after key, label, value].
 */
export async function runMotionBrowser(root, kind) {
  const k = MOTION_KINDS[kind];
  const server = await startStaticServer({ mounts: [['/', root]] });
  server.file('/bench/index.html', PAGE);
  const browser = await launchChromium([]);
  const rows = [],
    ratios = [];
  const results = { chromium: browser.version() };
  const record = (key, label, summary) => {
    results[key] = summary;
    rows.push([key, label, summary]);
  };
  const ratio = (after, name, label, top, bottom) => {
    results[name] = results[top].median / results[bottom].median;
    ratios.push([after, label, results[name]]);
  };
  // [key part, page.js mode, label for one face, for a crowd]
  const modes = [
    ['Fade', 'fade', 'fading', 'fading: main-thread time'],
    [k.Mode, k.motion, `${k.as} (held expression)`, `${k.as} (held expressions):`],
    [`${k.Mode}Fade`, 'both', `${k.as} and fading`, `${k.as} and fading:`],
  ];
  const rounds = async (run) => {
    const out = modes.map(() => []);
    for (let round = 0; round < 3; round++) {
      for (const [i, [, mode]] of modes.entries()) {
        const page = await openBenchPage(browser, server);
        out[i].push(await page.evaluate(run, [k.motion, mode]));
        await page.close();
      }
    }
    return out;
  };
  try {
    // One element: rounds of 30 frames.
    const one = (await rounds(([motion, mode]) => window.bench.oneFaceMoving(motion, mode, 4 * 30 + 2))).map((ts) =>
      ts.flatMap((t) => {
        const c = t.costs.slice(2),
          means = [];
        for (let i = 0; i + 30 <= c.length; i += 30) means.push(c.slice(i, i + 30).reduce((a, b) => a + b, 0) / 30);
        return means;
      }),
    );
    modes.forEach(([M, , label], i) =>
      record(`${k.key}One${M}`, `one face (300 px): full frame, ${label}`, stats(one[i], 'ms')),
    );
    ratio(
      `${k.key}One${k.Mode}`,
      `${k.key}OneRatio`,
      `  ratio: ${k.as} / fading, per frame${k.bar}`,
      `${k.key}One${k.Mode}`,
      `${k.key}OneFade`,
    );
    ratio(
      `${k.key}One${k.Mode}Fade`,
      `${k.key}OneFadeRatio`,
      `  ratio: ${k.as} and fading / fading, per frame`,
      `${k.key}One${k.Mode}Fade`,
      `${k.key}OneFade`,
    );

    const crowd = await rounds(([motion, mode]) => window.bench.crowdMoving(motion, 100, 122, mode));
    modes.forEach(([M, , , label], i) =>
      record(
        `${k.key}Crowd${M}_100`,
        `crowd of 100 ${label} per frame, per face`,
        stats(
          crowd[i].flatMap((t) => t.costs.slice(2).map((c) => (c * 1000) / 100)),
          'µs',
        ),
      ),
    );
    const share = (i) =>
      crowd[i].reduce((a, t) => a + t.repaints, 0) / crowd[i].reduce((a, t) => a + t.costs.length - 2, 0);
    results[`${k.key}RepaintShare`] = { fade: share(0), [k.motion]: share(1), both: share(2) };
    ratio(
      `${k.key}Crowd${k.Mode}_100`,
      `${k.key}Ratio`,
      `  ratio: ${k.as} / fading, per frame${k.bar}`,
      `${k.key}Crowd${k.Mode}_100`,
      `${k.key}CrowdFade_100`,
    );
    ratio(
      `${k.key}Crowd${k.Mode}Fade_100`,
      `${k.key}FadeRatio`,
      `  ratio: ${k.as} and fading / fading, per frame`,
      `${k.key}Crowd${k.Mode}Fade_100`,
      `${k.key}CrowdFade_100`,
    );

    // The worker crowd, its modes interleaved.
    const named = Object.fromEntries(modes.map(([M, mode, label]) => [mode, [M === 'Fade' ? 'Fade' : M, label]]));
    const fps = k.worker.map(() => []),
      pageFps = k.worker.map(() => []);
    for (let round = 0; round < 3; round++) {
      for (const [i, mode] of k.worker.entries()) {
        const page = await openBenchPage(browser, server);
        const t = await page.evaluate(
          ([motion, m]) => window.bench.workerCrowdMoving(motion, 100, 2, 5, m),
          [k.motion, mode],
        );
        if (t.inWorkers !== 2) throw new Error(`bench: the worker crowd drew ${t.inWorkers} of 2 bands in workers`);
        fps[i].push(...t.samples);
        pageFps[i].push(...t.pageFps);
        await page.close();
      }
    }
    k.worker.forEach((mode, i) => {
      const [M, label] = named[mode];
      record(
        `fpsWorker${M}_100`,
        `fps, 100 ${label.replace(' (held expression)', '')} faces, worker crowd (two workers)`,
        stats(fps[i], 'fps'),
      );
      if (mode !== 'fade')
        record(`fpsWorker${M}Page_100`, "  the page's own frames meanwhile", stats(pageFps[i], 'fps'));
    });
    const last = rows.at(-1)[0];
    ratio(
      last,
      'fpsWorkerRatio',
      `  ratio: ${k.as} / fading, worker fps`,
      `fpsWorker${k.Mode}_100`,
      'fpsWorkerFade_100',
    );
    if (k.worker.includes('both'))
      ratio(
        last,
        'fpsWorkerBothRatio',
        `  ratio: ${k.as} and fading / fading, worker fps`,
        `fpsWorker${k.Mode}Fade_100`,
        'fpsWorkerFade_100',
      );
  } finally {
    await browser.close();
    await server.close();
  }
  return { results, rows, ratios };
}
