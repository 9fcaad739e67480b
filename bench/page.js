// The in-page half of the browser benchmark (loaded by bench/browser.mjs as a module; it
// drives these functions through page.evaluate). Each function returns raw samples; the
// statistics are done in Node with bench/stats.mjs.
import * as G from '/dist/grimace-face.js';

/** 64 emotion sets sweeping through blends of the six primaries: a face that keeps moving, both sides alike (contempt is one-sided). */
const names = G.getDefaultFace().emotions.filter((n) => n !== 'contempt');
export const SWEEP = Array.from({ length: 64 }, (_, k) => {
  const a = names[k % names.length],
    b = names[(k * 5 + 1) % names.length];
  const u = (k % 16) / 15;
  return a === b ? { [a]: u } : { [a]: 1 - u * 0.75, [b]: 0.25 + u * 0.75 };
});

/** The same sweep with its two emotions on opposite sides of the face: every frame asymmetric. */
export const SWEEP_SIDES = SWEEP.map((set) =>
  Object.fromEntries(Object.entries(set).map(([k, v], i) => [`${k}.${i === 0 ? 'left' : 'right'}`, v])),
);

/**
 * Frame timing over `frames` animation frames. In each frame, `work(n)` runs in the frame's
 * first requestAnimationFrame callback, which also posts a MessageChannel message: that
 * message is delivered only after the frame's remaining callbacks (the faces' shared ticker),
 * style, layout, paint and commit, so `cost` is the frame's main-thread time. `interval` is
 * the time between consecutive frames (rAF timestamps): the frame rate the page gets.
 * Our callback stays first because it is requested before any face starts animating and then
 * re-requests itself first thing in each frame. Stops after `maxMs` even if fewer frames ran.
 */
export function frameTiming(frames, work = () => {}, maxMs = 10000) {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    const costs = [],
      intervals = [];
    let n = 0,
      start = 0,
      last = 0,
      done = false;
    const end = performance.now() + maxMs; // a slow page gets fewer frames, not a longer wait
    channel.port1.onmessage = () => {
      costs.push(performance.now() - start);
      if (done) {
        channel.port1.close();
        resolve({ costs, intervals });
      }
    };
    const tick = (timestamp) => {
      start = performance.now();
      done = ++n >= frames || start > end;
      if (!done) requestAnimationFrame(tick);
      if (last) intervals.push(timestamp - last);
      last = timestamp;
      work(n);
      channel.port2.postMessage(0);
    };
    requestAnimationFrame(tick);
  });
}

const nextFrame = () => new Promise((r) => requestAnimationFrame(() => r()));

/** A stage of `count` faces (`size` px wide, 6:5 tall) in a grid, all in the viewport. */
export async function stage(count, { size = 96, element = true } = {}) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  root.style.cssText = 'display:flex;flex-wrap:wrap;gap:0;align-content:flex-start';
  const faces = [];
  for (let i = 0; i < count; i++) {
    const el = document.createElement(element ? 'grimace-face' : 'div');
    el.style.cssText = `width:${size}px;height:${Math.round(size * 1.2)}px;display:inline-block`;
    root.appendChild(el);
    faces.push(element ? el : new G.Grimace(el));
  }
  await nextFrame();
  await nextFrame();
  return faces;
}

/** JS only: `iterations` calls of setEmotion (no fade) on one face, which evaluates and writes the changed attributes. */
export async function liveFrameJs(rounds, iterations, sides = false) {
  const [g] = await stage(1, { size: 300, element: false });
  const sweep = sides ? SWEEP_SIDES : SWEEP;
  const samples = [];
  for (let r = -2; r < rounds; r++) {
    const t0 = performance.now();
    for (let k = 0; k < iterations; k++) g.setEmotion(sweep[k % 64]);
    if (r >= 0) samples.push(((performance.now() - t0) / iterations) * 1000);
    await nextFrame(); // let the page render between rounds (style, layout and paint are not in this figure)
  }
  return samples;
}

/** Keeps every face fading: each arrival starts a fade to the next sweep state. Returns stop(). */
function animate(faces, fadeSeconds) {
  let on = true;
  faces.forEach((el, i) => {
    let k = (i * 7) % 64;
    const next = () => {
      if (on) el.setEmotion(SWEEP[(k = (k + 1) % 64)], fadeSeconds);
    };
    el.addEventListener('emotionset', next);
    next();
  });
  return () => {
    on = false;
  };
}

/**
 * The `d` of every path of a face's <svg> in each sweep state, and which paths change: every
 * path our renderer writes during the sweep, wrinkles too (at rest they have no `d` yet).
 * A hidden path keeps the `d` it had, so the floor writes it too (more work than ours).
 */
function sweepPaths(el, svg) {
  const paths = [...svg.querySelectorAll('path')];
  const precomputed = SWEEP.map((set) => {
    el.setEmotion(set);
    return paths.map((p) => p.getAttribute('d') ?? '');
  });
  // A path with no d yet takes the first one it gets, so the floor never writes an empty d.
  paths.forEach((_, i) => {
    const first = precomputed.find((ds) => ds[i] !== '')?.[i] ?? '';
    for (const ds of precomputed) {
      if (ds[i] !== '') break;
      ds[i] = first;
    }
  });
  const changing = paths.map((_, i) => precomputed.some((ds) => ds[i] !== precomputed[0][i]));
  return { paths, precomputed, changing };
}

/** The attributes the live renderer changes from frame to frame. */
const DYNAMIC = ['d', 'opacity', 'display', 'transform'];

/**
 * The whole frame, not only the `d` strings: every dynamic attribute of every element of a
 * face's <svg> in each sweep state (null: absent), for the (element, attribute) pairs that
 * change during the sweep. Written into a copy of the SVG, it shows the same pictures as our
 * renderer (wrinkles fading in, shown and hidden), with no evaluation, fading or diffing.
 */
function sweepFrames(el, svg) {
  const els = [...svg.querySelectorAll('*')];
  const states = SWEEP.map((set) => {
    el.setEmotion(set);
    return els.flatMap((e) => DYNAMIC.map((a) => e.getAttribute(a)));
  });
  const changing = states[0].map((_, j) => states.some((st) => st[j] !== states[0][j]));
  const pairs = changing.flatMap((c, j) => (c ? [[Math.floor(j / DYNAMIC.length), DYNAMIC[j % DYNAMIC.length]]] : []));
  return { pairs, states: states.map((st) => st.filter((_, j) => changing[j])) };
}

/** Writes sweep state `values` into the targets ([element, attribute] pairs) of a copy. */
function writeFrame(targets, values) {
  for (let i = 0; i < targets.length; i++) {
    const [e, a] = targets[i],
      v = values[i];
    if (v === null) e.removeAttribute(a);
    else e.setAttribute(a, v);
  }
}

/** A plain element of the face's size holding a copy of its <svg>, in the face's place. */
function replaceWithCopy(el) {
  const holder = document.createElement('div');
  holder.style.cssText = el.style.cssText;
  const copy = el.shadowRoot.querySelector('svg').cloneNode(true);
  holder.appendChild(copy);
  el.replaceWith(holder);
  return copy;
}

/**
 * One animating face (300 px wide): frames of a continuous fade through the shared ticker,
 * then the floor: the same number of `d` attributes written per frame into a copy of the same
 * SVG (same elements), from strings precomputed for the sweep, with no evaluation at all.
 */
export async function oneFace(frames) {
  const [el] = await stage(1, { size: 300 });
  const svg = el.shadowRoot.querySelector('svg');
  // The path elements our renderer writes per frame, and their `d` for each sweep state.
  const { paths, precomputed, changing } = sweepPaths(el, svg);
  const whole = sweepFrames(el, svg);
  el.setEmotion({});
  await nextFrame();

  let stop = () => {};
  const ours = await frameTiming(frames, (n) => {
    if (n === 1) stop = animate([el], 0.5);
  });
  stop();
  await nextFrame();

  // The floor: the same <svg> (cloned into a plain element of the same size), our renderer gone.
  const copy = replaceWithCopy(el);
  const holder = copy.parentNode;
  const copyPaths = [...copy.querySelectorAll('path')];
  const targets = copyPaths.filter((_, i) => changing[i]);
  const strings = precomputed.map((ds) => ds.filter((_, i) => changing[i]));
  await nextFrame();
  const floor = await frameTiming(frames, (n) => {
    const ds = strings[n % 64];
    for (let i = 0; i < targets.length; i++) targets[i].setAttribute('d', ds[i]);
  });
  await nextFrame();

  // The floor of the same pictures: every attribute that changes, precomputed, into a fresh copy.
  const copy2 = svg.cloneNode(true);
  holder.replaceChildren(copy2);
  const els = [...copy2.querySelectorAll('*')];
  const frameTargets = whole.pairs.map(([i, a]) => [els[i], a]);
  await nextFrame();
  const floorFrames = await frameTiming(frames, (n) => writeFrame(frameTargets, whole.states[n % 64]));
  return {
    ours,
    floor,
    floorFrames,
    dWrites: targets.length,
    attributeWrites: frameTargets.length,
    paths: paths.length,
    elements: svg.querySelectorAll('*').length,
  };
}

/** `count` faces fading at once: frame intervals and main-thread frame costs. */
export async function manyFaces(count, frames) {
  const faces = await stage(count);
  let stop = () => {};
  const timing = await frameTiming(frames, (n) => {
    if (n === 1) stop = animate(faces, 0.5);
  });
  stop();
  return timing;
}

/**
 * The floor for `count` faces: the same stage, each face replaced by a plain element holding a
 * copy of its <svg> (same elements, same size), and per frame the values our renderer would
 * write, precomputed for the sweep (each face at its own point of it): the page's cost of
 * showing that many changing SVGs, with no evaluation, fading or diffing at all. `what`: 'd',
 * the `d` strings only (the floor; wrinkles stay hidden as at rest), or 'frames', every
 * changing attribute (the same pictures as ours).
 */
async function floorStage(count, what = 'd') {
  const faces = await stage(count);
  const svg = faces[0].shadowRoot.querySelector('svg');
  let write;
  if (what === 'd') {
    const { precomputed, changing } = sweepPaths(faces[0], svg);
    const strings = precomputed.map((ds) => ds.filter((_, i) => changing[i]));
    faces[0].setEmotion({});
    const targets = faces.map((el) => [...replaceWithCopy(el).querySelectorAll('path')].filter((_, i) => changing[i]));
    write = (n) => {
      for (let f = 0; f < targets.length; f++) {
        const ds = strings[(n + f * 7) % 64],
          t = targets[f];
        for (let i = 0; i < t.length; i++) t[i].setAttribute('d', ds[i]);
      }
    };
  } else {
    const { pairs, states } = sweepFrames(faces[0], svg);
    faces[0].setEmotion({});
    const targets = faces.map((el) => {
      const els = [...replaceWithCopy(el).querySelectorAll('*')];
      return pairs.map(([i, a]) => [els[i], a]);
    });
    write = (n) => {
      for (let f = 0; f < targets.length; f++) writeFrame(targets[f], states[(n + f * 7) % 64]);
    };
  }
  await nextFrame();
  return write;
}
export async function manyFloor(count, frames, what) {
  return frameTiming(frames, await floorStage(count, what));
}
/** The floor running until stopFaces() (for a trace). */
export async function startFloor(count, what) {
  const write = await floorStage(count, what);
  let on = true,
    n = 0;
  const loop = () => {
    if (!on) return;
    write(++n);
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  window.__stop = () => {
    on = false;
  };
  await nextFrame();
}

/** Starts `count` faces fading (for a trace or profile of the main thread); returns when they all move. */
export async function startFaces(count) {
  window.__stop = animate(await stage(count), 0.5);
  await nextFrame();
}
export function stopFaces() {
  window.__stop?.();
}

/** Creates `count` faces (built-in face, not animating) for the memory figure; removes them with clear(). */
export async function createFaces(count) {
  await stage(count);
}
export async function clear() {
  document.getElementById('stage').replaceChildren();
  await nextFrame();
}

// ── The canvas renderer and the crowd (issue 15) ─────────────────────────────────────────────

/** Columns of the stage's grid at 96 px in the 1280 px viewport (as the flex stage wraps). */
const COLUMNS = Math.max(1, Math.floor(1280 / 96));
const FACE_W = 96,
  FACE_H = Math.round(96 * 1.2);
const wait = (ms) => new Promise((r) => setTimeout(r, ms));

/** `count` elements drawn on canvases (renderer="canvas"), in the stage's grid, once their canvases are up. */
async function canvasStage(count) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  root.style.cssText = 'display:flex;flex-wrap:wrap;gap:0;align-content:flex-start';
  const faces = [];
  for (let i = 0; i < count; i++) {
    const el = document.createElement('grimace-face');
    el.setAttribute('renderer', 'canvas');
    el.style.cssText = `width:${FACE_W}px;height:${FACE_H}px;display:inline-block`;
    root.appendChild(el);
    faces.push(el);
  }
  // The canvas renderer loads on first use; then the hair overlay (an image) loads.
  const start = performance.now();
  while (!faces.every((el) => el.shadowRoot?.querySelector('canvas')) && performance.now() - start < 5000)
    await nextFrame();
  await wait(300);
  await nextFrame();
  return faces;
}

/** One canvas with `count` faces on it (createCrowd), in the same places as the stage's grid. */
async function crowdStage(count, options = {}) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  root.style.cssText = '';
  const canvas = document.createElement('canvas');
  const rows = Math.ceil(count / COLUMNS);
  canvas.style.cssText = `display:block;width:${COLUMNS * FACE_W}px;height:${rows * FACE_H}px`;
  root.appendChild(canvas);
  const crowd = G.createCrowd(canvas, options);
  const faces = [];
  for (let i = 0; i < count; i++)
    faces.push(
      crowd.add({ x: (i % COLUMNS) * FACE_W, y: Math.floor(i / COLUMNS) * FACE_H, width: FACE_W, height: FACE_H }),
    );
  await wait(300); // the hair overlay's image
  await nextFrame();
  await nextFrame();
  window.__crowd = crowd;
  return { crowd, faces };
}

/** `count` faces in a worker crowd (createWorkerCrowd) with `workers` bands, in the stage's grid. */
async function workerCrowdStage(count, workers, options = {}) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  root.style.cssText = '';
  const host = document.createElement('div');
  const rows = Math.ceil(count / COLUMNS);
  host.style.cssText = `width:${COLUMNS * FACE_W}px;height:${rows * FACE_H}px`;
  root.appendChild(host);
  const crowd = G.createWorkerCrowd(host, { workers, ...options });
  const faces = [];
  for (let i = 0; i < count; i++)
    faces.push(
      crowd.add({ x: (i % COLUMNS) * FACE_W, y: Math.floor(i / COLUMNS) * FACE_H, width: FACE_W, height: FACE_H }),
    );
  await wait(500); // the workers start; the hair overlay's image
  await nextFrame();
  return { crowd, faces };
}

/**
 * `count` faces fading in a worker crowd for `seconds`: its fps is the crowd's own repaints
 * (stats.frames: the band that repainted least), not the page's animation frames, which run on
 * while the workers draw. One sample per second.
 */
export async function workerCrowd(count, workers, seconds, options = {}) {
  const { crowd, faces } = await workerCrowdStage(count, workers, options);
  const stop = animate(faces, 0.5);
  await wait(1000);
  const samples = [];
  let last = crowd.stats,
    t = performance.now();
  for (let s = 0; s < seconds; s++) {
    await wait(1000);
    const now = crowd.stats,
      tn = performance.now();
    samples.push(((now.frames - last.frames) * 1000) / (tn - t));
    last = now;
    t = tn;
  }
  stop();
  const inWorkers = crowd.workers;
  crowd.destroy();
  return { samples, inWorkers };
}

/** Hit rates over a measured stretch: the crowd's faces drawn from the cache, and the shared cache's own lookups. */
function hitRates(crowdBefore, crowdAfter) {
  const c = G.sharedFrameCache.stats;
  const out = {
    cacheHits: c.hits,
    cacheMisses: c.misses,
    cacheHitRate: c.hits + c.misses ? c.hits / (c.hits + c.misses) : 0,
    cacheEntries: c.entries,
    cacheBytes: c.bytes,
    cacheEvictions: c.evictions,
  };
  if (crowdBefore && crowdAfter) {
    const cached = crowdAfter.cached - crowdBefore.cached,
      drawn = crowdAfter.drawn - crowdBefore.drawn;
    Object.assign(out, {
      facesCached: cached,
      facesDrawn: drawn,
      crowdHitRate: cached + drawn ? cached / (cached + drawn) : 0,
      repaints: crowdAfter.frames - crowdBefore.frames,
    });
  }
  return out;
}

/** `count` faces fading at once, each through its own part of the sweep, drawn as `kind`: 'svg' | 'canvas' (elements) | 'crowd' (one canvas). */
export async function manyKind(kind, count, frames, crowdOptions = {}) {
  let faces, crowd;
  if (kind === 'svg') faces = await stage(count);
  else if (kind === 'canvas') faces = await canvasStage(count);
  else ({ crowd, faces } = await crowdStage(count, crowdOptions));
  let stop = () => {},
    before;
  const timing = await frameTiming(frames, (n) => {
    if (n === 1) stop = animate(faces, 0.5);
    if (n === 3) {
      G.sharedFrameCache.resetStats();
      before = crowd?.stats;
    } // the frames measured (the first two are dropped)
  });
  stop();
  const rates = hitRates(before, crowd?.stats);
  crowd?.destroy();
  return { ...timing, ...rates };
}

/**
 * The crowd's floor: the same canvas, the same 100 boxes and the same sweep, but each face's
 * picture for each of the 64 sweep states recorded once from the canvas renderer (its paths as
 * Path2D objects in pixels, its layer bitmaps as they are) and only replayed per frame: the
 * browser's own cost of drawing those pictures, with no evaluation, fading or path writing.
 */
async function crowdFloorStage(count) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  root.style.cssText = '';
  const canvas = document.createElement('canvas');
  const rows = Math.ceil(count / COLUMNS);
  const width = COLUMNS * FACE_W,
    height = rows * FACE_H;
  canvas.style.cssText = `display:block;width:${width}px;height:${height}px`;
  root.appendChild(canvas);
  const ratio = devicePixelRatio || 1;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const face = G.getDefaultFace();
  const renderer = G.createCanvasRenderer(face, { cache: false });
  await wait(300); // the hair overlay's image
  const box = { x: 0, y: 0, width: FACE_W, height: FACE_H };
  const states = SWEEP.map((set) => recordDrawing((ctx) => renderer.draw(ctx, G.evaluateFrame(face, set), box, ratio)));
  const ctx = canvas.getContext('2d');
  await nextFrame();
  return (n) => {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    for (let f = 0; f < count; f++)
      replayDrawing(
        ctx,
        states[(n + f * 7) % 64],
        (f % COLUMNS) * FACE_W * ratio,
        Math.floor(f / COLUMNS) * FACE_H * ratio,
      );
  };
}
export async function crowdFloor(count, frames) {
  return frameTiming(frames, await crowdFloorStage(count));
}

/**
 * What `draw(ctx)` does to a 2D context, as a list of operations in pixels: a stand-in context
 * that keeps the transform and turns each path into a Path2D (the calls the canvas renderer makes).
 */
function recordDrawing(draw) {
  const ops = [];
  let m = new DOMMatrix(),
    saved = [],
    path = new Path2D();
  const state = {
    globalAlpha: 1,
    fillStyle: '#000',
    strokeStyle: '#000',
    lineWidth: 1,
    lineCap: 'butt',
    lineJoin: 'miter',
    globalCompositeOperation: 'source-over',
  };
  const pt = (x, y) => {
    const p = m.transformPoint({ x, y });
    return [p.x, p.y];
  };
  const paint = () => ({ ...state });
  const ctx = {
    ...state,
    setTransform(a, b, c, d, e, f) {
      m = new DOMMatrix([a, b, c, d, e, f]);
    },
    translate(x, y) {
      m = m.translate(x, y);
    },
    scale(x, y) {
      m = m.scale(x, y);
    },
    save() {
      saved.push([m, { ...this }]);
      ops.push({ op: 'save' });
    },
    restore() {
      const [sm, st] = saved.pop();
      m = sm;
      Object.assign(this, st);
      ops.push({ op: 'restore' });
    },
    beginPath() {
      path = new Path2D();
    },
    moveTo(x, y) {
      path.moveTo(...pt(x, y));
    },
    lineTo(x, y) {
      path.lineTo(...pt(x, y));
    },
    quadraticCurveTo(a, b, x, y) {
      path.quadraticCurveTo(...pt(a, b), ...pt(x, y));
    },
    bezierCurveTo(a, b, c, d, x, y) {
      path.bezierCurveTo(...pt(a, b), ...pt(c, d), ...pt(x, y));
    },
    closePath() {
      path.closePath();
    },
    // A Path2D argument is in the current transform's units: kept with that transform.
    fill(p, rule) {
      const own = p instanceof Path2D;
      ops.push({
        op: 'fill',
        path: own ? p : path,
        m: own ? m : null,
        rule: own ? rule : p,
        paint: { ...paint(), ...this },
      });
    },
    // The current path is kept in pixels, so its line width is scaled to pixels too.
    stroke(p) {
      const own = p instanceof Path2D;
      const scale = own ? 1 : Math.sqrt(Math.abs(m.a * m.d - m.b * m.c));
      ops.push({
        op: 'stroke',
        path: own ? p : path,
        m: own ? m : null,
        paint: { ...paint(), ...this, lineWidth: this.lineWidth * scale },
      });
    },
    clip() {
      ops.push({ op: 'clip', path });
    },
    drawImage(img, ...args) {
      ops.push({ op: 'image', img, args, m, paint: { ...paint(), ...this } });
    },
    fillRect(...args) {
      ops.push({ op: 'rect', args, m, paint: { ...paint(), ...this } });
    },
  };
  draw(ctx);
  return ops;
}

function replayDrawing(ctx, ops, dx, dy) {
  const at = (m) => ctx.setTransform(m.a, m.b, m.c, m.d, m.e + dx, m.f + dy);
  const style = (p) => {
    ctx.globalAlpha = p.globalAlpha;
    ctx.fillStyle = p.fillStyle;
    ctx.strokeStyle = p.strokeStyle;
    ctx.lineWidth = p.lineWidth;
    ctx.lineCap = p.lineCap;
    ctx.lineJoin = p.lineJoin;
  };
  for (const o of ops) {
    if (o.op === 'save') ctx.save();
    else if (o.op === 'restore') ctx.restore();
    else if (o.op === 'clip') {
      ctx.setTransform(1, 0, 0, 1, dx, dy);
      ctx.clip(o.path);
    } else if (o.op === 'fill') {
      if (o.m) at(o.m);
      else ctx.setTransform(1, 0, 0, 1, dx, dy);
      style(o.paint);
      ctx.fill(o.path, o.rule ?? 'nonzero');
    } else if (o.op === 'stroke') {
      if (o.m) at(o.m);
      else ctx.setTransform(1, 0, 0, 1, dx, dy);
      style(o.paint);
      ctx.stroke(o.path);
    } else if (o.op === 'image') {
      at(o.m);
      ctx.globalAlpha = o.paint.globalAlpha;
      ctx.drawImage(o.img, ...o.args);
    } else if (o.op === 'rect') {
      at(o.m);
      style(o.paint);
      ctx.fillRect(...o.args);
    }
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
}

/** The 21 presets: the six primaries at 1, and the 15 pairs of them, both at 1 (as the demo's grid). */
const PRIMARIES = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
export const PRESETS = [
  ...PRIMARIES.map((a) => ({ [a]: 1 })),
  ...PRIMARIES.flatMap((a, i) => PRIMARIES.slice(i + 1).map((b) => ({ [a]: 1, [b]: 1 }))),
];

/**
 * `count` faces on one crowd canvas cycling through the 21 presets: each face jumps (no fade) to
 * its next preset every `every` frames, the faces out of phase (face f changes on frames where
 * (n + f) % every is 0, so count / every faces change each frame), each in its own order.
 * `cache`: the shared frame cache, or false for none (every face replayed every repaint).
 */
export async function crowdPresets(count, frames, every, cache = true) {
  G.sharedFrameCache.clear();
  const { crowd, faces } = await crowdStage(count, cache ? {} : { cache: false });
  faces.forEach((f, i) => f.setEmotion(PRESETS[(i * 5) % PRESETS.length], 0));
  await nextFrame();
  let before;
  const timing = await frameTiming(frames, (n) => {
    if (n === 3) {
      G.sharedFrameCache.resetStats();
      before = crowd.stats;
    }
    for (let f = 0; f < faces.length; f++) {
      if ((n + f) % every !== 0) continue;
      const step = (n + f) / every;
      faces[f].setEmotion(PRESETS[(f * 5 + step * [1, 2, 4, 5][f % 4]) % PRESETS.length], 0); // steps prime to 21: every preset in turn
    }
  });
  const rates = hitRates(before, crowd.stats);
  crowd.destroy();
  return { ...timing, ...rates };
}

/** One face (300 px wide) fading continuously, drawn by `renderer` ('svg' | 'canvas'): per-frame main-thread costs. */
export async function oneFaceKind(renderer, frames) {
  const root = document.getElementById('stage');
  root.replaceChildren();
  const el = document.createElement('grimace-face');
  if (renderer === 'canvas') el.setAttribute('renderer', 'canvas');
  el.style.cssText = 'width:300px;height:360px;display:inline-block';
  root.appendChild(el);
  const start = performance.now();
  while (!el.shadowRoot?.querySelector(renderer === 'canvas' ? 'canvas' : 'svg') && performance.now() - start < 5000)
    await nextFrame();
  await wait(300);
  await nextFrame();
  let stop = () => {};
  const timing = await frameTiming(frames, (n) => {
    if (n === 1) stop = animate([el], 0.5);
  });
  stop();
  return timing;
}

/** Starts `count` crowd faces fading (for a trace). */
export async function startCrowd(count) {
  const { crowd, faces } = await crowdStage(count);
  const stop = animate(faces, 0.5);
  window.__stop = () => {
    stop();
    crowd.destroy();
  };
  await nextFrame();
}

// ── Living faces (issue 24) ──────────────────────────────────────────────────────────────────

// ── Living and talking faces (issues 24 and 25) ──────────────────────────────────────────────

/**
 * What sets faces moving, by motion: `life` (setLife: blinks, glances, breathing) and `speak`
 * (playVisemes: a long timeline of 15 visemes a second, each face its own). `crowd` starts a
 * crowd face (i-th, for `seconds`); `one` starts an element and returns what stops it.
 */
const MOTIONS = {
  life: {
    crowd: (f) => f.setLife(),
    one: async (el) => {
      await el.setLife();
      return () => el.setLife(false);
    },
  },
  speak: {
    crowd: (f, i, seconds) => void f.playVisemes(speechTimeline(seconds, i)),
    one: async (el) => {
      // The speech controller loads on first use: measured once the face speaks.
      const started = new Promise((r) => el.addEventListener('grimace-speechstart', r, { once: true }));
      const speaking = el.playVisemes(speechTimeline(120));
      await Promise.race([started, wait(5000)]);
      return () => {
        el.stopSpeaking();
        return speaking;
      };
    },
  },
};

/**
 * `count` faces on one crowd canvas, each holding its own expression (from the sweep) and moving
 * (`motion`: a key of MOTIONS), or fading through the sweep as the other figures, or both:
 * main-thread time per frame, and the canvas's repaints over the frames measured.
 * `mode`: 'fade', the motion's name, or 'both'.
 */
export async function crowdMoving(motion, count, frames, mode) {
  const { crowd, faces } = await crowdStage(count);
  faces.forEach((f, i) => f.setEmotion(SWEEP[(i * 7) % 64], 0));
  if (mode !== 'fade') faces.forEach((f, i) => MOTIONS[motion].crowd(f, i, 120));
  let stop = () => {},
    before = 0;
  const timing = await frameTiming(frames, (n) => {
    if (n === 1 && mode !== motion) stop = animate(faces, 0.5);
    if (n === 3) before = crowd.stats.frames; // the frames measured (the first two are dropped)
  });
  stop();
  const repaints = crowd.stats.frames - before;
  crowd.destroy();
  return { ...timing, repaints };
}

/**
 * `count` moving faces in a worker crowd for `seconds` (`motion` and `mode` as crowdMoving): one
 * sample a second of the crowd's own repaints (the band that repainted least), and of the page's
 * frames in the same second, for how many of them had something to draw.
 */
export async function workerCrowdMoving(motion, count, workers, seconds, mode) {
  const { crowd, faces } = await workerCrowdStage(count, workers);
  faces.forEach((f, i) => f.setEmotion(SWEEP[(i * 7) % 64], 0));
  if (mode !== 'fade') faces.forEach((f, i) => MOTIONS[motion].crowd(f, i, seconds + 30));
  const stop = mode === motion ? () => {} : animate(faces, 0.5);
  let pageFrames = 0,
    on = true;
  const tick = () => {
    if (!on) return;
    pageFrames++;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  await wait(1000);
  const samples = [],
    pageFps = [];
  let last = crowd.stats,
    lastPage = pageFrames,
    t = performance.now();
  for (let s = 0; s < seconds; s++) {
    await wait(1000);
    const now = crowd.stats,
      tn = performance.now();
    samples.push(((now.frames - last.frames) * 1000) / (tn - t));
    pageFps.push(((pageFrames - lastPage) * 1000) / (tn - t));
    last = now;
    lastPage = pageFrames;
    t = tn;
  }
  on = false;
  stop();
  const inWorkers = crowd.workers;
  crowd.destroy();
  return { samples, pageFps, inWorkers };
}

/**
 * One <grimace-face> (300 px), its frames' main-thread time: fading through the sweep, or
 * holding its expression and moving (`motion` as crowdMoving), or both.
 */
export async function oneFaceMoving(motion, mode, frames) {
  const [el] = await stage(1, { size: 300 });
  el.setEmotion(SWEEP[5], 0);
  const end = mode === 'fade' ? () => {} : await MOTIONS[motion].one(el);
  await nextFrame();
  let stop = () => {};
  const timing = await frameTiming(frames, (n) => {
    if (n === 1 && mode !== motion) stop = animate([el], 0.5);
  });
  stop();
  await end();
  return timing;
}

/** The 15 visemes, in the order of the speech engine (src/facedata/visemes.ts). */
const VISEME_NAMES = ['sil', 'PP', 'FF', 'TH', 'DD', 'kk', 'CH', 'SS', 'nn', 'RR', 'aa', 'E', 'ih', 'oh', 'ou'];

/**
 * A plain timeline of `seconds` at speech's fastest, 15 visemes a second, each face (`n`) its
 * own order through the 14 mouth shapes, with a short silence every 20 cues (between words).
 */
export function speechTimeline(seconds, n = 0) {
  const cues = [];
  for (let k = 0; k < seconds * 15; k++) {
    const viseme = k % 20 === 19 ? 'sil' : VISEME_NAMES[1 + ((k * 5 + n * 3) % 14)];
    cues.push({ time: k / 15, viseme });
  }
  return cues;
}
