// A worker crowd's bands, top to bottom: made (in workers where the browser can, else on the
// page's thread), placed over the faces, paused, counted, and a failed worker's band replaced
// by a page band with the same faces.
import type { FrameCache } from '../render/frame-cache.js';
import type { CrowdStats, WorkerCrowdStats } from './crowd-types.js';
import { type Band, type BandHost, type LayoutArgs, type Member, pageBand, workerBand } from './crowd-bands.js';
import { arrived, bandFace, join } from './crowd-member.js';
import { bandPlacement, bandRect, boxInBand, workerCacheBytes } from './crowd-placement.js';

/** What the bands need of their crowd. */
export interface BandSetHost {
  /** The element the bands' canvases go in. */
  readonly element: HTMLElement;
  /** The frame cache (each worker gets a share of its budget); false: none. */
  readonly cache: FrameCache | false;
  readonly paused: boolean;
  /** A face of the crowd by id; undefined for one that has left. */
  member(id: number): Member | undefined;
  /** A page band's face changed: it is drawn in the next frame. */
  changed(member: Member): void;
  /** Something is to be drawn in the next frame. */
  wake(): void;
}

/** The bands of a worker crowd, top to bottom. */
export interface BandSet {
  readonly list: readonly Band[];
  /** Sizes and places each band's canvas over its share of `members` (ratio `r`; life clocks read at `now`). */
  place(members: readonly Member[], r: number, now: number): void;
  /** Paints the page bands that draw one of `changed`. */
  paint(changed: ReadonlySet<Member>): void;
  pause(paused: boolean): void;
  readonly stats: WorkerCrowdStats;
  destroy(): void;
}

/** Whether this browser can draw a canvas in a module worker. */
const canUseWorkers = (): boolean =>
  typeof Worker === 'function' &&
  typeof OffscreenCanvas === 'function' &&
  typeof HTMLCanvasElement.prototype.transferControlToOffscreen === 'function';

/** `count` bands, each in a worker of its own where one can start, else on the page's thread. */
export function bandSet(count: number, crowd: BandSetHost): BandSet {
  const { element, cache } = crowd;
  let destroyed = false;
  const host: BandHost = {
    cache,
    cacheBytes: workerCacheBytes(cache === false ? false : cache.maxBytes, count),
    get paused() {
      return crowd.paused;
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
    changed: (member) => crowd.changed(member),
    member: (id) => crowd.member(id),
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
    for (const m of failed.members) if (m.awaiting && crowd.member(m.id)) arrived(m);
    crowd.wake();
  }

  return {
    list: bands,
    place(members, r, now) {
      bandPlacement(members, bands.length, r).forEach((place, k) => {
        const band = bands[k]!;
        const rect = bandRect(place, r);
        Object.assign(band.canvas.style, {
          left: `${rect.x}px`,
          top: `${rect.y}px`,
          width: `${rect.width}px`,
          height: `${rect.height}px`,
        });
        const joining = place.own.filter((m) => m.band !== band);
        const faces = place.own.map((m) => bandFace(m, boxInBand(m.box, place, r), now));
        band.layout(place.width, place.height, r, faces, place.own);
        for (const m of joining) join(m, band);
      });
    },
    paint(changed) {
      for (const band of bands) if (!band.inWorker && band.members.some((m) => changed.has(m))) band.paint();
    },
    pause(paused) {
      for (const band of bands) band.pause(paused);
    },
    get stats() {
      return bandStats(bands);
    },
    destroy() {
      destroyed = true;
      for (const band of bands) band.destroy();
    },
  };
}

/**
 * A worker crowd's counts from its bands': `frames` those of the band with faces that repainted least, `cached` and
 * `drawn` summed.
 */
export function bandStats(bands: readonly (CrowdStats & { readonly members: readonly unknown[] })[]): WorkerCrowdStats {
  const drawing = bands.filter((b) => b.members.length > 0);
  return {
    bands: bands.map((b) => ({ frames: b.frames, cached: b.cached, drawn: b.drawn })),
    frames: drawing.length ? Math.min(...drawing.map((b) => b.frames)) : 0,
    cached: bands.reduce((a, b) => a + b.cached, 0),
    drawn: bands.reduce((a, b) => a + b.drawn, 0),
  };
}
