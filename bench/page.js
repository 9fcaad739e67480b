// The in-page half of the browser benchmark (loaded by bench/browser.mjs as a module; it
// drives these functions through page.evaluate). Each function returns raw samples; the
// statistics are done in Node with bench/stats.mjs.
import * as G from '/dist/grimace-face.js';

/** 64 emotion sets sweeping through blends of the six primaries: a face that keeps moving, both sides alike (contempt is one-sided). */
const names = G.getDefaultFace().emotions.filter((n) => n !== 'contempt');
export const SWEEP = Array.from({ length: 64 }, (_, k) => {
  const a = names[k % names.length], b = names[(k * 5 + 1) % names.length];
  const u = (k % 16) / 15;
  return a === b ? { [a]: u } : { [a]: 1 - u * 0.75, [b]: 0.25 + u * 0.75 };
});

/** The same sweep with its two emotions on opposite sides of the face: every frame asymmetric. */
export const SWEEP_SIDES = SWEEP.map((set) => Object.fromEntries(Object.entries(set).map(([k, v], i) => [`${k}.${i === 0 ? 'left' : 'right'}`, v])));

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
    const costs = [], intervals = [];
    let n = 0, start = 0, last = 0, done = false;
    const end = performance.now() + maxMs; // a slow page gets fewer frames, not a longer wait
    channel.port1.onmessage = () => {
      costs.push(performance.now() - start);
      if (done) { channel.port1.close(); resolve({ costs, intervals }); }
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
    const next = () => { if (on) el.setEmotion(SWEEP[(k = (k + 1) % 64)], fadeSeconds); };
    el.addEventListener('emotionset', next);
    next();
  });
  return () => { on = false; };
}

/**
 * The `d` of every path of a face's <svg> in each sweep state, and which paths change: every
 * path our renderer writes during the sweep, wrinkles too (at rest they have no `d` yet).
 * A hidden path keeps the `d` it had, so the floor writes it too (more work than ours).
 */
function sweepPaths(el, svg) {
  const paths = [...svg.querySelectorAll('path')];
  const precomputed = SWEEP.map((set) => { el.setEmotion(set); return paths.map((p) => p.getAttribute('d') ?? ''); });
  // A path with no d yet takes the first one it gets, so the floor never writes an empty d.
  paths.forEach((_, i) => {
    const first = precomputed.find((ds) => ds[i] !== '')?.[i] ?? '';
    for (const ds of precomputed) { if (ds[i] !== '') break; ds[i] = first; }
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
  const states = SWEEP.map((set) => { el.setEmotion(set); return els.flatMap((e) => DYNAMIC.map((a) => e.getAttribute(a))); });
  const changing = states[0].map((_, j) => states.some((st) => st[j] !== states[0][j]));
  const pairs = changing.flatMap((c, j) => (c ? [[Math.floor(j / DYNAMIC.length), DYNAMIC[j % DYNAMIC.length]]] : []));
  return { pairs, states: states.map((st) => st.filter((_, j) => changing[j])) };
}

/** Writes sweep state `values` into the targets ([element, attribute] pairs) of a copy. */
function writeFrame(targets, values) {
  for (let i = 0; i < targets.length; i++) {
    const [e, a] = targets[i], v = values[i];
    if (v === null) e.removeAttribute(a); else e.setAttribute(a, v);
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
  const ours = await frameTiming(frames, (n) => { if (n === 1) stop = animate([el], 0.5); });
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
  return { ours, floor, floorFrames, dWrites: targets.length, attributeWrites: frameTargets.length, paths: paths.length, elements: svg.querySelectorAll('*').length };
}

/** `count` faces fading at once: frame intervals and main-thread frame costs. */
export async function manyFaces(count, frames) {
  const faces = await stage(count);
  let stop = () => {};
  const timing = await frameTiming(frames, (n) => { if (n === 1) stop = animate(faces, 0.5); });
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
        const ds = strings[(n + f * 7) % 64], t = targets[f];
        for (let i = 0; i < t.length; i++) t[i].setAttribute('d', ds[i]);
      }
    };
  } else {
    const { pairs, states } = sweepFrames(faces[0], svg);
    faces[0].setEmotion({});
    const targets = faces.map((el) => { const els = [...replaceWithCopy(el).querySelectorAll('*')]; return pairs.map(([i, a]) => [els[i], a]); });
    write = (n) => { for (let f = 0; f < targets.length; f++) writeFrame(targets[f], states[(n + f * 7) % 64]); };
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
  let on = true, n = 0;
  const loop = () => { if (!on) return; write(++n); requestAnimationFrame(loop); };
  requestAnimationFrame(loop);
  window.__stop = () => { on = false; };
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
