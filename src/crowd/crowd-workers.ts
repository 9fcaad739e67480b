// A crowd drawn in workers: createWorkerCrowd(element) splits its faces into bands (by
// position, top to bottom), one canvas per band inside `element`, each drawn by a worker of
// its own (crowd-bands.ts; crowd-worker.ts runs in it) through transferControlToOffscreen. A band's fades, drawing and
// software raster then run on its worker's thread. The page keeps what has to be answered at
// once (each change checked, getEmotion, the events, the CSS theme) and what workers cannot do
// (decode the SVG overlays), and sends each change on; each face's life runs where the face is
// drawn (the page keeps a copy of its settings and clock, for a face that moves between bands),
// and so does its speech (a timeline is sent once, and sampled where the face is drawn).
// Where a browser cannot draw in workers, or a worker fails, the band is drawn on the page's
// thread instead, with the same pictures.
import type { CanvasBox } from '../render/canvas.js';
import { type FrameCache, sharedFrameCache } from '../render/frame-cache.js';
import { displayRatio } from '../element/canvas-box.js';
import type { BandFace } from './crowd-protocol.js';
import type { CrowdFace, CrowdFaceOptions, CrowdOptions, CrowdStats } from './crowd-types.js';
import { type PageWatch, checkCrowdOptions, contentOrigin, countLabel, crowdTheme, watchPage } from './crowd-page.js';
import { blinked, crowdFace, faceSeed, newCrowdFace, spoken } from './crowd-face.js';
import { isOverlayCall } from './crowd-life.js';
import { REPAINT, type StepEvents, stepFace } from './crowd-loop.js';
import { type Band, type BandHost, type LayoutArgs, type Member, faceId, pageBand, workerBand } from './crowd-bands.js';
import type { FaceState } from '../element/state.js';
import { sharedTicker, type TickerClient } from '../element/ticker.js';

/** Options of `createWorkerCrowd`: those of `createCrowd`, and how many workers draw. */
export interface WorkerCrowdOptions extends CrowdOptions {
  /** How many workers (bands) draw the faces: 1 to 8; default 2. */
  readonly workers?: number;
}

/**
 * Many faces drawn in workers, made by `createWorkerCrowd`: a canvas per band of faces, each drawn by a worker of its
 * own.
 */
export interface WorkerCrowd {
  /** The element the crowd's canvases are in (it is given position: relative when static). */
  readonly element: HTMLElement;
  /** One canvas per band, top to bottom. */
  readonly canvases: readonly HTMLCanvasElement[];
  /** How many bands are drawn in workers now (fewer than asked where a worker could not be used). */
  readonly workers: number;
  readonly faces: readonly CrowdFace[];
  add(options: CrowdFaceOptions): CrowdFace;
  refreshTheme(): void;
  readonly stats: WorkerCrowdStats;
  destroy(): void;
}

/** `frames`: the repaints of the band with faces that has repainted least; `cached`, `drawn`: all bands'. */
export interface WorkerCrowdStats extends CrowdStats {
  /** Each band's own counts, top to bottom (a band repaints only while one of its faces moves). */
  readonly bands: readonly CrowdStats[];
}

/** Ends a state's fade where it was going (the page's copy of a face a worker fades). */
const settle = (state: FaceState): void => void state.step(Infinity);

/** Whether this browser can draw a canvas in a module worker. */
const canUseWorkers = (): boolean =>
  typeof Worker === 'function' &&
  typeof OffscreenCanvas === 'function' &&
  typeof HTMLCanvasElement.prototype.transferControlToOffscreen === 'function';

/**
 * Draws many faces in workers, off the page's thread: splits them into bands by position and hands each band's canvas
 * (put inside `element`) to a worker of its own. A band whose worker cannot start or fails is drawn on the page's
 * thread.
 */
export function createWorkerCrowd(element: HTMLElement, options: WorkerCrowdOptions = {}): WorkerCrowd {
  if (!element || typeof element.appendChild !== 'function' || element instanceof HTMLCanvasElement) {
    throw new TypeError(
      'createWorkerCrowd(element, options): element must be an element to hold the canvases (not a <canvas>: use createCrowd for one canvas)',
    );
  }
  checkCrowdOptions('createWorkerCrowd(element, options)', options);
  const count = options.workers ?? 2;
  if (!Number.isInteger(count) || count < 1 || count > 8)
    throw new TypeError(
      `createWorkerCrowd(element, options): workers must be a whole number from 1 to 8; got ${String(count)}`,
    );
  const cache: FrameCache | false = options.cache ?? sharedFrameCache;
  // Each worker has a frame cache of its own (bitmaps cannot be shared): the budget is split.
  const cacheBytes = cache === false ? false : Math.floor(cache.maxBytes / count);
  const ratio = (): number => options.pixelRatio ?? displayRatio(element);
  if (getComputedStyle(element).position === 'static') element.style.position = 'relative';
  const labelCount = countLabel(element);

  const members: Member[] = [];
  const byId = new Map<number, Member>();
  /** Faces of page bands whose frames changed since those bands last painted. */
  const pending = new Set<Member>();
  let ids = 0;
  let placed = false,
    destroyed = false;
  /** Set once the bands exist (it may pause them at once); until then the crowd is not paused. */
  let page: PageWatch | undefined;
  let shownRatio = 0;
  const host: BandHost = {
    cache,
    cacheBytes,
    get paused() {
      return page?.paused ?? false;
    },
    get destroyed() {
      return destroyed;
    },
    newCanvas() {
      const canvas = element.ownerDocument.createElement('canvas');
      canvas.setAttribute('aria-hidden', 'true');
      canvas.style.cssText = 'position:absolute;left:0;top:0;width:0;height:0';
      element.appendChild(canvas);
      return canvas;
    },
    changed(member) {
      pending.add(member);
      wake();
    },
    member: (id) => byId.get(id),
    arrived,
    failed: replace,
  };
  const useWorkers = canUseWorkers();
  const bands: Band[] = Array.from({ length: count }, () => {
    if (useWorkers) {
      try {
        return workerBand(host);
      } catch (e) {
        console.warn(
          `grimace-face crowd: no worker (${e instanceof Error ? e.message : String(e)}); the faces are drawn on the page's thread`,
        );
      }
    }
    return pageBand(host);
  });

  /** A fade has ended: the face's emotionset event. */
  function arrived(m: Member): void {
    m.awaiting = 0;
    m.api.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: m.state.getEmotion() } }));
  }

  /** Puts a page band in place of a failed worker band, with the same faces. */
  function replace(failed: Band, last: LayoutArgs | null): void {
    const i = bands.indexOf(failed);
    if (i < 0 || destroyed) return;
    const next = pageBand(host);
    next.canvas.style.cssText = failed.canvas.style.cssText;
    failed.destroy();
    bands[i] = next;
    for (const m of failed.members) {
      m.band = next;
      m.life.stale = true; // its overlay, from the page's copy of its life
    }
    if (last) next.layout(...last);
    // Their states on the page are at their targets: a fade the worker had not finished has arrived.
    for (const m of failed.members) if (m.awaiting && byId.has(m.id)) arrived(m);
    wake();
  }

  /** Splits the faces into bands by position (top to bottom) and sizes each band's canvas to its faces. */
  function place(): void {
    placed = true;
    const now = performance.now();
    const r = (shownRatio = ratio());
    bandPlacement(members, bands.length, r).forEach(({ own, px0, py0, width, height }, k) => {
      const band = bands[k]!;
      Object.assign(band.canvas.style, {
        left: `${px0 / r}px`,
        top: `${py0 / r}px`,
        width: `${width / r}px`,
        height: `${height / r}px`,
      });
      const joining: Member[] = [];
      const faces = own.map((m): BandFace => {
        // A face new to this band starts where it was added (then its queued changes), or at its target.
        const fresh = m.band === null;
        if (m.band !== band) joining.push(m);
        const start = fresh ? m.start : { emotions: m.state.getEmotion(), exaggeration: m.state.exaggeration };
        // Its life goes on where it was (the page's copy of its clock); a gaze fade is at its end.
        const life = {
          life: m.life.settings,
          lifeMs: m.life.elapsed(now),
          lifeFrozen: m.life.frozen,
          gaze: m.life.gaze,
          speech: m.life.speech?.call ?? null,
        };
        return {
          id: m.id,
          faceId: faceId(m.face),
          box: { x: m.box.x - px0 / r, y: m.box.y - py0 / r, width: m.box.width, height: m.box.height },
          theme: m.theme,
          ...start,
          ...life,
        };
      });
      band.layout(width, height, r, faces, own);
      for (const m of joining) {
        const from = m.band;
        m.band = band;
        if (!band.inWorker) m.life.stale = true;
        if (from) {
          // Moved mid-fade: it is shown at its target now.
          if (from.inWorker ? m.awaiting !== 0 : m.state.isFading) {
            settle(m.state);
            arrived(m);
          }
        } else if (band.inWorker) {
          // Placed for the first time: the worker makes the changes made so far, from the start.
          settle(m.state);
          for (const q of m.queued) band.call(m, q.call, q.seq);
        } else m.awaiting = 0; // the page's ticker steps its state, changes and all
        m.queued.length = 0;
      }
    });
  }

  const events: StepEvents<Member> = {
    blinked: (m, times) => blinked(m.api, times),
    spoken: (m, seq) => spoken(m.api, seq),
    arrived,
  };
  const client: TickerClient = {
    tick: (now) => {
      if (destroyed) return false;
      if (!placed || ratio() !== shownRatio) place();
      // The page steps only the faces it draws; workers run their own. (A copy: an event's
      // listener may add or remove faces.)
      for (const m of [...members])
        if (m.band?.inWorker === false && stepFace(m, now, shownRatio, events) & REPAINT) pending.add(m);
      for (const band of bands) if (!band.inWorker && band.members.some((m) => pending.has(m))) band.paint();
      pending.clear();
      // On while the page has fades to step, or faces to place (a listener may have started either).
      return !placed || members.some((m) => m.band?.inWorker === false && (m.state.isFading || m.life.moving));
    },
  };
  /** Something changed: `layout` when faces came, left, moved or changed colours. */
  const wake = (layout = false): void => {
    if (layout) placed = false;
    if (!destroyed) sharedTicker().add(client);
  };

  // A zoom or a move to another display changes the pixel ratio: the bands are sized again.
  let resolution: MediaQueryList | null = null;
  const onResolution = (): void => {
    resolution?.removeEventListener('change', onResolution);
    watchResolution();
    wake(true);
  };
  const watchResolution = (): void => {
    const view = element.ownerDocument.defaultView;
    if (options.pixelRatio !== undefined || !view?.matchMedia) return;
    resolution = view.matchMedia(`(resolution: ${view.devicePixelRatio}dppx)`);
    resolution.addEventListener('change', onResolution);
  };
  watchResolution();

  // Paused, the workers' clocks stop too.
  page = watchPage(
    element,
    () => members,
    (paused) => {
      for (const band of bands) band.pause(paused);
      wake();
    },
  );

  const label = (): void => labelCount(members.length);

  return {
    element,
    get canvases() {
      return bands.map((b) => b.canvas);
    },
    get workers() {
      return bands.filter((b) => b.inWorker).length;
    },
    get faces() {
      return members.map((m) => m.api);
    },
    add(o) {
      if (destroyed) throw new Error('crowd.add: the crowd was destroyed');
      const { box, face, state, life } = newCrowdFace(o);
      life.setPaused(host.paused, performance.now());
      const id = ++ids;
      const api = crowdFace(face, state, life, faceSeed(id), box, {
        changed(call) {
          if (isOverlayCall(call)) {
            // Made in the page's copy already; a band not yet placed gets it with the face.
            member.band?.call(member, call, member.seq);
            return;
          }
          const seq = ++member.seq;
          member.awaiting = 0;
          if (member.band?.inWorker === false) {
            member.band.call(member, call, seq);
            return;
          }
          if (state.isFading) member.awaiting = seq;
          if (!member.band) {
            member.queued.push({ seq, call }); // for a worker band, once placed
            return;
          }
          // A fade: its worker says when it ends, and the page's copy of the state goes to its
          // target at once (it is not drawn; a page band taking the face over shows the target).
          settle(state);
          member.band.call(member, call, seq);
        },
        moved(next) {
          member.box = next;
          wake(true);
        },
        origin: () => contentOrigin(element),
        follow: (aim, on) => page?.follow(aim, on),
        removed() {
          const i = members.indexOf(member);
          if (i < 0) return;
          members.splice(i, 1);
          byId.delete(member.id);
          label();
          wake(true);
        },
      });
      const member: Member = {
        id,
        api,
        state,
        life,
        moved: false,
        face,
        box,
        own: o.theme,
        theme: crowdTheme(element, face, o.theme),
        band: null,
        seq: 0,
        awaiting: 0,
        queued: [],
        start: { emotions: state.getEmotion(), exaggeration: state.exaggeration },
      };
      members.push(member);
      byId.set(member.id, member);
      label();
      wake(true);
      return api;
    },
    refreshTheme() {
      for (const m of members) m.theme = crowdTheme(element, m.face, m.own);
      wake(true);
    },
    get stats() {
      const drawing = bands.filter((b) => b.members.length > 0);
      return {
        bands: bands.map((b) => ({ frames: b.frames, cached: b.cached, drawn: b.drawn })),
        frames: drawing.length ? Math.min(...drawing.map((b) => b.frames)) : 0,
        cached: bands.reduce((a, b) => a + b.cached, 0),
        drawn: bands.reduce((a, b) => a + b.drawn, 0),
      };
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      for (const m of members) m.api.stopSpeaking(); // their timelines' promises resolve
      sharedTicker().remove(client);
      resolution?.removeEventListener('change', onResolution);
      page?.destroy();
      for (const band of bands) band.destroy();
      members.length = 0;
      byId.clear();
    },
  };
}

/** One band's place: its faces (top to bottom), its canvas's corner and size in device pixels. */
export interface BandPlace<M> {
  readonly own: readonly M[];
  readonly px0: number;
  readonly py0: number;
  readonly width: number;
  readonly height: number;
}

/**
 * Where `n` bands go at pixel ratio `r`: the faces sorted by position, cut by bandCuts, each band the bounds of its
 * boxes on whole device pixels (so its pixels are the page's).
 */
export function bandPlacement<M extends { readonly box: CanvasBox }>(
  faces: readonly M[],
  n: number,
  r: number,
): BandPlace<M>[] {
  const sorted = [...faces].sort((a, b) => a.box.y - b.box.y || a.box.x - b.box.x);
  const cuts = bandCuts(
    sorted.map((m) => m.box.y),
    n,
  );
  return Array.from({ length: n }, (_, k) => {
    const own = sorted.slice(cuts[k], cuts[k + 1]);
    let x0 = Infinity,
      y0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity;
    for (const m of own) {
      x0 = Math.min(x0, m.box.x);
      y0 = Math.min(y0, m.box.y);
      x1 = Math.max(x1, m.box.x + m.box.width);
      y1 = Math.max(y1, m.box.y + m.box.height);
    }
    if (own.length === 0) x0 = y0 = x1 = y1 = 0;
    const px0 = Math.floor(x0 * r),
      py0 = Math.floor(y0 * r);
    return { own, px0, py0, width: Math.max(1, Math.ceil(x1 * r) - px0), height: Math.max(1, Math.ceil(y1 * r) - py0) };
  });
}

/**
 * Where `ys` (sorted) is cut into `n` bands of about equal counts: at the nearest change of y
 * within half a band of the even cut, so that a grid's rows are not split between two canvases.
 */
export function bandCuts(ys: readonly number[], n: number): number[] {
  const cuts = [0];
  const per = ys.length / n;
  for (let k = 1; k < n; k++) {
    const even = Math.round(k * per);
    let cut = even;
    for (let d = 0; d <= per / 2; d++) {
      if (even - d > cuts[k - 1]! && ys[even - d] !== ys[even - d - 1]) {
        cut = even - d;
        break;
      }
      if (even + d < ys.length && even + d > cuts[k - 1]! && ys[even + d] !== ys[even + d - 1]) {
        cut = even + d;
        break;
      }
    }
    cuts.push(Math.max(cuts[k - 1]!, Math.min(ys.length, cut)));
  }
  cuts.push(ys.length);
  return cuts;
}
