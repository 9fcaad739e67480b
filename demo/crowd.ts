// The crowd page (crowd.html): 100 faces animating at once, each through its own sequence of
// expressions, drawn on one crowd canvas (createCrowd), by a crowd in workers
// (createWorkerCrowd), as 100 <grimace-face renderer="canvas"> elements or as 100 SVG
// elements; the frame rate and the frame cache's hit rate on screen, and a life switch (each
// face blinks and looks around on its own). Bundled by scripts/serve.mjs like demo.ts.
import {
  createCrowd,
  createWorkerCrowd,
  type Crowd,
  defineGrimaceFace,
  type EmotionSet,
  sharedFrameCache,
  type WorkerCrowd,
} from '../src/index.js';

defineGrimaceFace();

const COUNT = 100;
/** The widest a face gets (CSS px); its box is 6:5 tall, as in the benchmark (96 × 115). */
const MAX_WIDTH = 96;
type Renderer = 'workers' | 'crowd' | 'canvas' | 'svg';
type Motion = 'fade' | 'presets';

const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`crowd demo: ${selector} is missing from crowd.html`);
  return el;
};
const facesEl = $('#faces');
const fpsEl = $('#fps');
const hitEl = $('#hit-rate');
const pauseButton = $<HTMLButtonElement>('#pause');
const lifeInput = $<HTMLInputElement>('#life');

// ---------------------------------------------------------------- expressions

const PRIMARIES = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
/** The 21 presets of the demo's grid: the six primaries, and each pair of them at 100 %. */
const PRESETS: EmotionSet[] = [
  ...PRIMARIES.map((a) => ({ [a]: 1 })),
  ...PRIMARIES.flatMap((a, i) => PRIMARIES.slice(i + 1).map((b) => ({ [a]: 1, [b]: 1 }))),
];

/** A small seeded random generator (mulberry32): each face its own repeatable sequence. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The next expression of a face: one or two primaries (or contempt) at 30–100 %, sometimes neutral. */
function nextExpression(rand: () => number): EmotionSet {
  const pool = [...PRIMARIES, 'contempt'];
  const r = rand();
  if (r < 0.08) return {};
  const a = pool[Math.floor(rand() * pool.length)]!;
  const set: Record<string, number> = { [a]: 0.3 + 0.7 * rand() };
  if (r > 0.55) {
    const b = pool[Math.floor(rand() * pool.length)]!;
    if (b !== a) set[b] = 0.3 + 0.7 * rand();
  }
  return set;
}

// ---------------------------------------------------------------- the faces

/** What the page animates: a crowd face or an element, both with setEmotion and `emotionset`. */
interface Animated extends EventTarget {
  setEmotion(set: EmotionSet, fadeTime?: number): unknown;
  /** A crowd face's life (an element's is set by its `alive` attribute). */
  setLife?(life?: object | false): unknown;
}

interface Shown {
  readonly renderer: Renderer;
  readonly faces: readonly Animated[];
  readonly crowd?: Crowd;
  /** A worker crowd repaints by itself: its own frame count, not the page's. */
  readonly workerCrowd?: WorkerCrowd;
  /** Places the faces for the grid's width. */
  layout(grid: Grid): void;
  destroy(): void;
}

interface Grid {
  readonly cols: number;
  readonly rows: number;
  readonly w: number;
  readonly h: number;
  /** The left edge of the first column (the grid is centred). */
  readonly x0: number;
}

function gridFor(width: number): Grid {
  const cols = Math.max(3, Math.ceil(width / MAX_WIDTH));
  const w = Math.max(1, Math.floor(width / cols));
  return { cols, rows: Math.ceil(COUNT / cols), w, h: Math.round(w * 1.2), x0: Math.floor((width - cols * w) / 2) };
}

/** A crowd's faces in the grid's boxes, row by row. */
function placeInGrid(
  faces: readonly { setBox(box: { x: number; y: number; width: number; height: number }): void }[],
  g: Grid,
): void {
  faces.forEach((f, i) =>
    f.setBox({ x: g.x0 + (i % g.cols) * g.w, y: Math.floor(i / g.cols) * g.h, width: g.w, height: g.h }),
  );
}

function showCrowd(): Shown {
  const canvas = document.createElement('canvas');
  canvas.setAttribute('aria-hidden', 'true');
  facesEl.append(canvas);
  const crowd = createCrowd(canvas);
  const faces = Array.from({ length: COUNT }, () => crowd.add({ x: 0, y: 0, width: 1, height: 1 }));
  return {
    renderer: 'crowd',
    faces,
    crowd,
    layout(g) {
      canvas.style.height = `${g.rows * g.h}px`;
      placeInGrid(faces, g);
    },
    destroy() {
      crowd.destroy();
      canvas.remove();
    },
  };
}

function showWorkers(): Shown {
  const host = document.createElement('div');
  host.className = 'worker-crowd';
  host.setAttribute('aria-hidden', 'true');
  facesEl.append(host);
  const crowd = createWorkerCrowd(host);
  const faces = Array.from({ length: COUNT }, () => crowd.add({ x: 0, y: 0, width: 1, height: 1 }));
  return {
    renderer: 'workers',
    faces,
    workerCrowd: crowd,
    layout(g) {
      host.style.height = `${g.rows * g.h}px`;
      placeInGrid(faces, g);
    },
    destroy() {
      crowd.destroy();
      host.remove();
    },
  };
}

function showElements(renderer: 'canvas' | 'svg'): Shown {
  facesEl.classList.add('elements');
  const faces = Array.from({ length: COUNT }, () => {
    const el = document.createElement('grimace-face');
    if (renderer === 'canvas') el.setAttribute('renderer', 'canvas');
    el.setAttribute('aria-hidden', 'true');
    return el;
  });
  facesEl.append(...faces);
  return {
    renderer,
    faces,
    layout() {}, // CSS lays them out from --cols and --face-w
    destroy() {
      for (const el of faces) el.remove();
      facesEl.classList.remove('elements');
    },
  };
}

// ---------------------------------------------------------------- motion

let shown: Shown | undefined;
let motion: Motion = 'fade';
let alive = false;
let paused = matchMedia('(prefers-reduced-motion: reduce)').matches;
/** Bumped on every restart: listeners of an earlier round do nothing. */
let round = 0;
/** Per face: its random sequence, and (presets) when it changes next. */
let rands: (() => number)[] = [];
let nextAt: number[] = [];

function start(): void {
  const mine = ++round;
  rands = Array.from({ length: COUNT }, (_, i) => random(i * 7919 + 1));
  nextAt = Array.from({ length: COUNT }, (_, i) => performance.now() + (i % 20) * 60);
  shown!.faces.forEach((face, i) => {
    face.setEmotion(motion === 'presets' ? PRESETS[i % PRESETS.length]! : nextExpression(rands[i]!), 0);
    // Fading: each arrival starts the face's next fade (0.5–1.2 s).
    face.addEventListener('emotionset', () => {
      if (mine !== round || paused || motion !== 'fade') return;
      face.setEmotion(nextExpression(rands[i]!), 0.5 + 0.7 * rands[i]!());
    });
  });
  if (motion === 'fade' && !paused) kick();
}

/** Starts every face's next fade (after a pause, or on switching to fading). */
function kick(): void {
  if (!shown) return;
  shown.faces.forEach((face, i) => face.setEmotion(nextExpression(rands[i]!), 0.5 + 0.7 * rands[i]!()));
}

/** Presets: faces whose time has come jump to another preset (no fade), each every 0.6–2 s. */
function stepPresets(now: number): void {
  if (motion !== 'presets' || paused || !shown) return;
  shown.faces.forEach((face, i) => {
    if (now < nextAt[i]!) return;
    const rand = rands[i]!;
    face.setEmotion(PRESETS[Math.floor(rand() * PRESETS.length)]!, 0);
    nextAt[i] = now + 600 + 1400 * rand();
  });
}

// ---------------------------------------------------------------- the page's state

let lastWidth = -1;
function layout(): void {
  const width = facesEl.clientWidth;
  if (width === lastWidth || !shown) return;
  lastWidth = width;
  const g = gridFor(width);
  facesEl.style.setProperty('--cols', String(g.cols));
  facesEl.style.setProperty('--face-w', `${g.w}px`);
  facesEl.style.setProperty('--face-h', `${g.h}px`);
  shown.layout(g);
}
new ResizeObserver(layout).observe(facesEl);

function show(renderer: Renderer): void {
  shown?.destroy();
  shown = renderer === 'workers' ? showWorkers() : renderer === 'crowd' ? showCrowd() : showElements(renderer);
  facesEl.dataset.renderer = renderer;
  facesEl.setAttribute('role', 'img');
  const how = { workers: 'in workers', crowd: 'on one canvas', canvas: 'as canvas elements', svg: 'as SVG elements' }[
    renderer
  ];
  facesEl.setAttribute('aria-label', `${COUNT} animated faces, drawn ${how}`);
  lastWidth = -1;
  layout();
  start();
  applyLife();
  resetMeter();
}

function setMotion(next: Motion): void {
  motion = next;
  start();
  resetMeter();
}

/** Life on every face, or off: a crowd face's setLife (its own seed), an element's `alive`. */
function applyLife(): void {
  for (const face of shown?.faces ?? []) {
    if (face instanceof Element) face.toggleAttribute('alive', alive);
    else face.setLife?.(alive ? {} : false);
  }
}

function setLife(next: boolean): void {
  alive = lifeInput.checked = next;
  applyLife();
}

function setPaused(next: boolean): void {
  paused = next;
  pauseButton.textContent = paused ? 'Play' : 'Pause';
  pauseButton.setAttribute('aria-pressed', String(paused));
  if (!paused && motion === 'fade') kick();
}

/** The URL says what is shown (?renderer=svg&motion=presets&life=on), for links and tests. */
function writeQuery(): void {
  const q = new URLSearchParams();
  if (shown && shown.renderer !== 'crowd') q.set('renderer', shown.renderer);
  if (motion !== 'fade') q.set('motion', motion);
  if (alive) q.set('life', 'on');
  const s = q.toString();
  history.replaceState(null, '', s ? `?${s}` : location.pathname);
}

for (const input of document.querySelectorAll<HTMLInputElement>('input[name="renderer"]')) {
  input.addEventListener('change', () => {
    if (!input.checked) return;
    show(input.value as Renderer);
    writeQuery();
  });
}
for (const input of document.querySelectorAll<HTMLInputElement>('input[name="motion"]')) {
  input.addEventListener('change', () => {
    if (!input.checked) return;
    setMotion(input.value as Motion);
    writeQuery();
  });
}
pauseButton.addEventListener('click', () => setPaused(!paused));
lifeInput.addEventListener('change', () => {
  setLife(lifeInput.checked);
  writeQuery();
});

// ---------------------------------------------------------------- the meter

/** Frame times (rAF timestamps) of the last second. */
let times: number[] = [];
let shownAt = 0;
let cacheAt = { hits: 0, misses: 0, t: 0 };
/** A worker crowd's repaints, a second ago and now. */
let repaints: { frames: number; t: number }[] = [];

function resetMeter(): void {
  times = [];
  repaints = [];
  sharedFrameCache.resetStats();
  cacheAt = { hits: 0, misses: 0, t: performance.now() };
  fpsEl.textContent = '–';
  hitEl.textContent = '–';
}

function meter(now: number): void {
  times.push(now);
  while (times.length > 2 && now - times[0]! > 1000) times.shift();
  stepPresets(now);
  const workers = shown?.workerCrowd;
  if (workers) {
    repaints.push({ frames: workers.stats.frames, t: now });
    while (repaints.length > 2 && now - repaints[0]!.t > 1000) repaints.shift();
  }
  if (now - shownAt >= 250 && times.length > 2) {
    shownAt = now;
    // A worker crowd: its own repaints (the page's frames go on while the workers draw).
    const fps = workers
      ? repaints.length > 1
        ? ((repaints.at(-1)!.frames - repaints[0]!.frames) * 1000) / (now - repaints[0]!.t)
        : 0
      : ((times.length - 1) * 1000) / (now - times[0]!);
    fpsEl.textContent = fps.toFixed(fps < 10 ? 1 : 0);
  }
  // The frame cache over the last second or so: for a crowd, the share of faces drawn from it
  // (a worker crowd's caches are its workers'); for elements, of the lookups that found a picture.
  if (now - cacheAt.t >= 1000) {
    const crowd = workers ?? shown?.crowd;
    const { hits, misses } = crowd ? { hits: crowd.stats.cached, misses: crowd.stats.drawn } : sharedFrameCache.stats;
    const dh = hits - cacheAt.hits,
      dm = misses - cacheAt.misses;
    hitEl.textContent =
      shown?.renderer === 'svg' ? 'n/a' : dh + dm > 0 ? `${Math.round((dh / (dh + dm)) * 100)} %` : '–';
    cacheAt = { hits, misses, t: now };
  }
  requestAnimationFrame(meter);
}

// ---------------------------------------------------------------- start

const query = new URLSearchParams(location.search);
const first = (['workers', 'crowd', 'canvas', 'svg'] as const).find((r) => r === query.get('renderer')) ?? 'crowd';
motion = query.get('motion') === 'presets' ? 'presets' : 'fade';
alive = lifeInput.checked = query.get('life') === 'on';
for (const input of document.querySelectorAll<HTMLInputElement>('input[name="renderer"]'))
  input.checked = input.value === first;
for (const input of document.querySelectorAll<HTMLInputElement>('input[name="motion"]'))
  input.checked = input.value === motion;
setPaused(paused);
show(first);
requestAnimationFrame(meter);
document.documentElement.dataset.ready = 'true';
