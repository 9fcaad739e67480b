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
//
// The crowd is a façade over its parts: the faces (crowd-registry.ts, crowd-member.ts), the
// bands (crowd-band-set.ts, placed by crowd-placement.ts), the frame loop (crowd-band-loop.ts)
// and the page watch (crowd-page.ts).
import { sharedFrameCache } from '../render/frame-cache.js';
import { displayRatio } from '../element/canvas-box.js';
import type { WorkerCrowd, WorkerCrowdOptions } from './crowd-types.js';
import { type PageWatch, checkCrowdOptions, countLabel, crowdTheme, watchPage, watchResolution } from './crowd-page.js';
import type { Member } from './crowd-bands.js';
import { faceRegistry } from './crowd-registry.js';
import { type MemberHost, newMember } from './crowd-member.js';
import { bandSet } from './crowd-band-set.js';
import { bandLoop } from './crowd-band-loop.js';

export type { WorkerCrowd, WorkerCrowdOptions, WorkerCrowdStats } from './crowd-types.js';

/**
 * Draws many faces in workers, off the page's thread: splits them into bands by position and hands each band's canvas
 * (put inside `element`) to a worker of its own. A band whose worker cannot start or fails is drawn on the page's
 * thread.
 */
export function createWorkerCrowd(element: HTMLElement, options: WorkerCrowdOptions = {}): WorkerCrowd {
  const count = checkWorkerCrowd(element, options);
  const ratio = (): number => options.pixelRatio ?? displayRatio(element);
  if (getComputedStyle(element).position === 'static') element.style.position = 'relative';
  const faces = faceRegistry<Member>();
  const labelCount = countLabel(element);
  const label = (): void => labelCount(faces.list.length);
  let destroyed = false;
  /** Set once the bands exist (it may pause them at once); until then the crowd is not paused. */
  let page: PageWatch | undefined;
  const bands = bandSet(count, {
    element,
    cache: options.cache ?? sharedFrameCache,
    get paused() {
      return page?.paused ?? false;
    },
    member: faces.get,
    changed: (m) => loop.changed(m),
    wake: () => loop.wake(),
  });
  const loop = bandLoop(bands, () => faces.list, ratio);
  const unwatchResolution =
    options.pixelRatio === undefined ? watchResolution(element, () => loop.wake(true)) : () => {};
  // Paused, the workers' clocks stop too.
  page = watchPage(
    element,
    () => faces.list,
    (paused) => {
      bands.pause(paused);
      loop.wake();
    },
  );
  const host: MemberHost = {
    element,
    get paused() {
      return page?.paused ?? false;
    },
    nextId: faces.nextId,
    moved: () => loop.wake(true),
    follow: (aim, on) => page?.follow(aim, on),
    removed(m) {
      if (!faces.remove(m)) return;
      label();
      loop.wake(true);
    },
  };

  return {
    element,
    get canvases() {
      return bands.list.map((b) => b.canvas);
    },
    get workers() {
      return bands.list.filter((b) => b.inWorker).length;
    },
    get faces() {
      return faces.list.map((m) => m.api);
    },
    add(o) {
      if (destroyed) throw new Error('crowd.add: the crowd was destroyed');
      const member = newMember(o, host);
      faces.add(member);
      label();
      loop.wake(true);
      return member.api;
    },
    refreshTheme() {
      for (const m of faces.list) m.theme = crowdTheme(element, m.face, m.own);
      loop.wake(true);
    },
    get stats() {
      return bands.stats;
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      loop.destroy();
      for (const m of faces.list) m.api.stopSpeaking(); // their timelines' promises resolve
      unwatchResolution();
      page.destroy();
      bands.destroy();
      faces.clear();
    },
  };
}

/** Checks createWorkerCrowd's arguments (a TypeError names what is wrong); returns how many workers draw. */
function checkWorkerCrowd(element: HTMLElement, options: WorkerCrowdOptions): number {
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
  return count;
}
