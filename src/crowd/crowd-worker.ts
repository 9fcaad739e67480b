// A crowd's worker (see crowd-workers.ts): it owns one canvas, a band of the crowd, and runs
// and draws the page's faces on it with the canvas renderer in its own animation frames, so
// that the fades, the drawing and its raster run on a thread of their own and the page's
// thread stays free. The page sends each change of a face; the worker fades it (FaceState, as
// the page would) and repaints once per frame at most. It runs each face's life itself (its own
// engine and clock, stopped while the page says the crowd is not shown), and samples the
// timelines its faces speak (sent once) each frame.
import { registerFace } from '../core/check.js';
import type { Face } from '../core/types.js';
import { type CanvasRenderer, type OverlayImage, createCanvasRenderer } from '../render/canvas.js';
import { FrameCache } from '../render/frame-cache.js';
import type { FromWorker, ToWorker } from './crowd-protocol.js';
import { FaceState } from '../element/state.js';
import { CrowdLife, applyLifeCall, isOverlayCall } from './crowd-life.js';
import { MOVING, REPAINT, type LoopFace, type StepEvents, drawFace, stepFace } from './crowd-loop.js';

interface WorkerScope {
  onmessage: ((e: MessageEvent<ToWorker>) => void) | null;
  postMessage(message: FromWorker): void;
  requestAnimationFrame?: (callback: (now: number) => void) => number;
}
const scope = globalThis as unknown as WorkerScope;

let ctx: OffscreenCanvasRenderingContext2D | null = null;
let canvas: OffscreenCanvas | null = null;
let cache: FrameCache | false = false;
let ratio = 1;
const faces = new Map<number, Face>();
/** The band's faces; `moved`: its picture is new this frame (drawn without the frame cache). */
interface Member extends LoopFace {
  readonly id: number;
  readonly renderer: CanvasRenderer;
  seq: number;
}
const members = new Map<number, Member>();
const requests = new Map<number, (image: OverlayImage | null) => void>();
let requestCount = 0;
let dirty = false,
  scheduled = false,
  paused = false;

/** Overlay images by URL: asked of the page once, shared by every face of the worker. */
const images = new Map<string, Promise<OverlayImage | null>>();
const loadImage = (href: string, fallback: string | undefined): Promise<OverlayImage | null> => {
  const key = href + '\n' + (fallback ?? '');
  let image = images.get(key);
  if (!image) {
    image = new Promise((resolve) => {
      const request = ++requestCount;
      requests.set(request, resolve);
      scope.postMessage({ type: 'image', request, href, fallback });
    });
    images.set(key, image);
  }
  return image;
};
const warn = (message: string): void => scope.postMessage({ type: 'warning', message });
const frameLater =
  scope.requestAnimationFrame?.bind(scope) ??
  ((f: (now: number) => void) => setTimeout(() => f(performance.now()), 16));

function changed(): void {
  dirty = true;
  schedule();
}
function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  frameLater(paint);
}

/** The band's faces' events of one frame, for the page. */
const arrived: [number, number][] = [];
const blinks: [number, number][] = [];
const said: [number, number][] = [];
const events: StepEvents<Member> = {
  blinked: (m, times) => {
    for (const time of times) blinks.push([m.id, time]);
  },
  spoken: (m, seq) => said.push([m.id, seq]),
  arrived: (m) => arrived.push([m.id, m.seq]),
};

function paint(now: number): void {
  scheduled = false;
  arrived.length = blinks.length = said.length = 0;
  let flags = 0;
  for (const m of members.values()) flags |= stepFace(m, now, ratio, events);
  if (flags & MOVING) schedule(); // the next frame too (it repaints only if a face changed)
  if (said.length) scope.postMessage({ type: 'spoken', faces: said });
  if (!(dirty || flags & REPAINT) || !ctx || !canvas) return;
  dirty = false;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const counts = { cached: 0, drawn: 0 };
  for (const m of members.values()) drawFace(ctx, m.renderer, m, m.box, ratio, counts);
  scope.postMessage({ type: 'painted', ...counts, arrived, blinks });
}

scope.onmessage = ({ data }) => {
  switch (data.type) {
    case 'init':
      canvas = data.canvas;
      ctx = canvas.getContext('2d');
      // The page draws the band itself then (its worker error handler).
      if (!ctx) throw new Error('no 2D context for an OffscreenCanvas in this worker');
      cache = data.cacheBytes === false ? false : new FrameCache(data.cacheBytes);
      paused = data.paused;
      break;
    case 'pause': {
      paused = data.paused;
      const now = performance.now();
      for (const m of members.values()) m.life.setPaused(paused, now);
      changed();
      break;
    }
    case 'face':
      // A structured clone of a face the page compiled: the same numbers, so it is one.
      registerFace(data.face);
      faces.set(data.faceId, data.face);
      break;
    case 'layout': {
      if (canvas && (canvas.width !== data.width || canvas.height !== data.height)) {
        canvas.width = data.width;
        canvas.height = data.height;
      }
      ratio = data.ratio;
      const listed = new Set<number>();
      for (const f of data.faces) {
        listed.add(f.id);
        const m = members.get(f.id);
        if (m) {
          m.box = f.box;
          m.renderer.setTheme(f.theme);
          continue;
        }
        const face = faces.get(f.faceId)!;
        const renderer = createCanvasRenderer(face, {
          theme: f.theme,
          cache,
          onChange: changed,
          onWarning: warn,
          loadImage,
        });
        const state = new FaceState(face, f.emotions, f.exaggeration);
        const life = new CrowdLife(state);
        const now = performance.now();
        life.setPaused(paused, now);
        if (f.life) life.setLife(f.life, now, f.lifeMs, f.lifeFrozen);
        if (f.gaze[0] !== 0 || f.gaze[1] !== 0) life.lookAt(f.gaze[0], f.gaze[1], 0, now);
        if (f.speech) life.speak(f.speech);
        members.set(f.id, { id: f.id, state, life, renderer, box: f.box, seq: 0, moved: false });
      }
      for (const [id, m] of members)
        if (!listed.has(id)) {
          m.renderer.destroy();
          members.delete(id);
        }
      changed();
      break;
    }
    case 'call': {
      const m = members.get(data.id);
      if (!m) break;
      const { call } = data;
      if (isOverlayCall(call)) {
        applyLifeCall(m.life, call, performance.now());
        changed();
        break;
      }
      m.seq = data.seq;
      // The page has checked the change (the same rules): it cannot throw here.
      if (call.kind === 'emotion') m.state.setEmotion(call.set, call.fadeMs, performance.now());
      else m.state.setExaggeration(call.value, call.fadeMs, performance.now());
      changed();
      break;
    }
    case 'image': {
      const resolve = requests.get(data.request);
      requests.delete(data.request);
      resolve?.(data.image && { source: data.image.bitmap, width: data.image.width, height: data.image.height });
      break;
    }
  }
};
