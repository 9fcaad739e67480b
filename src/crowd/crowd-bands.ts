// A worker crowd's bands (createWorkerCrowd, crowd-workers.ts): each draws its faces into a
// canvas of its own, in a worker (crowd-worker.ts, through transferControlToOffscreen) or, where
// a browser cannot or its worker fails, on the page's thread. Both answer one Band interface, so
// the crowd places faces in bands without knowing where they are drawn.
import type { Face } from '../core/types.js';
import { type CanvasBox, type CanvasRenderer, createCanvasRenderer, pageImage } from '../render/canvas.js';
import type { FrameCache } from '../render/frame-cache.js';
import type { FaceState } from '../element/state.js';
import type { BandFace, FromWorker, ToWorker } from './crowd-protocol.js';
import type { CrowdCall, CrowdFace } from './crowd-types.js';
import { blinked, spoken } from './crowd-face.js';
import type { CrowdLife } from './crowd-life.js';
import { type LoopFace, drawFace } from './crowd-loop.js';

/** A crowd face as the worker crowd keeps it. */
export interface Member extends LoopFace {
  readonly id: number;
  readonly api: CrowdFace;
  /** The face's state on the page: it checks each change and answers getEmotion; a page band draws it. */
  readonly state: FaceState;
  /** Its life on the page: run by a page band, kept (settings, clock, gaze) for a worker band's. */
  readonly life: CrowdLife;
  /** A page band's face whose picture is new this frame (drawn without the frame cache). */
  moved: boolean;
  readonly face: Face;
  box: CanvasBox;
  readonly own: Readonly<Record<string, string>> | undefined;
  theme: Readonly<Record<string, string>>;
  band: Band | null;
  /** Changes so far; the seq of a fade whose end a worker has yet to report (0: none). */
  seq: number;
  awaiting: number;
  /** Changes made before the face had a band (with their seq), and the state they started from. */
  queued: { readonly seq: number; readonly call: CrowdCall }[];
  readonly start: { readonly emotions: Readonly<Record<string, number>>; readonly exaggeration: number };
}

/** Where a band's faces are drawn: a worker, or the page's thread. */
export interface Band {
  readonly canvas: HTMLCanvasElement;
  readonly inWorker: boolean;
  members: readonly Member[];
  frames: number;
  cached: number;
  drawn: number;
  /** The band's pixel size and faces (boxes relative to the band, in CSS pixels). */
  layout(width: number, height: number, ratio: number, faces: readonly BandFace[], members: readonly Member[]): void;
  /** Change `seq` of one of its faces (already made in the face's state on the page). */
  call(member: Member, call: CrowdCall, seq: number): void;
  /** Draws again (a page band; a worker band draws by itself). */
  paint(): void;
  /** Life's clocks stop (the crowd is not shown) or run again (a worker band's; the page's run in the tick). */
  pause(paused: boolean): void;
  destroy(): void;
}

/** What a band needs of its crowd. */
export interface BandHost {
  /** The frame cache of page bands, and each worker's budget in bytes (bitmaps cannot be shared). */
  readonly cache: FrameCache | false;
  readonly cacheBytes: number | false;
  readonly paused: boolean;
  readonly destroyed: boolean;
  /** A canvas for the band, in the crowd's element. */
  newCanvas(): HTMLCanvasElement;
  /** A page band's face changed: it is drawn in the next frame. */
  changed(member: Member): void;
  /** A face of the crowd by id; undefined for one that has left. */
  member(id: number): Member | undefined;
  /** A face's fade has ended (its emotionset event). */
  arrived(member: Member): void;
  /** A worker band failed: a page band takes its faces, from their last layout. */
  failed(band: Band, last: LayoutArgs | null): void;
}

/** A band's last layout: its pixel size, ratio, faces and members. */
export type LayoutArgs = Parameters<Band['layout']>;

const faceIds = new WeakMap<Face, number>();
let faceCount = 0;
export const faceId = (face: Face): number => faceIds.get(face) ?? (faceIds.set(face, ++faceCount), faceCount);

/** A band drawn on the page's thread, into a canvas of the page; the page's ticker runs its fades. */
export function pageBand(host: BandHost): Band {
  const canvas = host.newCanvas();
  const ctx = canvas.getContext('2d')!;
  const renderers = new Map<number, CanvasRenderer>();
  let faces: readonly BandFace[] = [],
    r = 1;
  const band: Band = {
    canvas,
    inWorker: false,
    members: [],
    frames: 0,
    cached: 0,
    drawn: 0,
    layout(width, height, ratio, list, own) {
      if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
      }
      r = ratio;
      faces = list;
      band.members = own;
      const listed = new Set(list.map((f) => f.id));
      for (const [id, renderer] of renderers)
        if (!listed.has(id)) {
          renderer.destroy();
          renderers.delete(id);
        }
      for (const m of own) {
        const renderer = renderers.get(m.id);
        if (renderer) renderer.setTheme(m.theme);
        else
          renderers.set(
            m.id,
            createCanvasRenderer(m.face, {
              theme: m.theme,
              cache: host.cache,
              onChange: () => band.paint(),
              onWarning: (w) => console.warn(`grimace-face crowd: ${w}`),
            }),
          );
      }
      band.paint();
    },
    call(member) {
      host.changed(member);
    },
    pause() {},
    paint() {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      band.frames++;
      faces.forEach((f, i) => drawFace(ctx, renderers.get(f.id)!, band.members[i]!, f.box, r, band));
    },
    destroy() {
      for (const renderer of renderers.values()) renderer.destroy();
      canvas.remove();
    },
  };
  return band;
}

/** A band drawn by a worker of its own, which also runs its faces' fades; if the worker fails, by the page. */
export function workerBand(host: BandHost): Band {
  // Written out whole so that bundlers (Vite, webpack) find the worker and bundle it; the
  // one-file build names its copy grimace-face.crowd-worker.js (scripts/build.mjs). May throw (a page's CSP).
  const worker = new Worker(new URL('./crowd-worker.js', import.meta.url), { type: 'module' });
  const canvas = host.newCanvas();
  const known = new Set<number>();
  const post = (message: ToWorker, transfer: Transferable[] = []): void => worker.postMessage(message, transfer);
  try {
    const offscreen = canvas.transferControlToOffscreen();
    post({ type: 'init', canvas: offscreen, cacheBytes: host.cacheBytes, paused: host.paused }, [offscreen]);
  } catch (e) {
    worker.terminate();
    canvas.remove();
    throw e;
  }
  let last: LayoutArgs | null = null;
  const band: Band = {
    canvas,
    inWorker: true,
    members: [],
    frames: 0,
    cached: 0,
    drawn: 0,
    layout(width, height, ratio, list, own) {
      last = [width, height, ratio, list, own];
      band.members = own;
      for (const m of own) {
        const id = faceId(m.face);
        if (!known.has(id)) {
          known.add(id);
          post({ type: 'face', faceId: id, face: m.face });
        }
      }
      post({ type: 'layout', width, height, ratio, faces: list });
    },
    call(member, call, seq) {
      post({ type: 'call', id: member.id, seq, call });
    },
    pause(p) {
      post({ type: 'pause', paused: p });
    },
    paint() {},
    destroy() {
      worker.terminate();
      canvas.remove();
    },
  };
  worker.onmessage = ({ data }: MessageEvent<FromWorker>) => {
    if (host.destroyed) return;
    if (data.type === 'painted') {
      band.frames++;
      band.cached += data.cached;
      band.drawn += data.drawn;
      for (const [id, seq] of data.arrived) {
        const m = host.member(id); // not a face that has left
        if (m && m.band === band && m.awaiting === seq) host.arrived(m);
      }
      for (const [id, time] of data.blinks) {
        const m = host.member(id);
        if (m && m.band === band) blinked(m.api, [time]);
      }
    } else if (data.type === 'spoken') {
      for (const [id, seq] of data.faces) {
        const m = host.member(id);
        if (m && m.band === band) spoken(m.api, seq);
      }
    } else if (data.type === 'warning') console.warn(`grimace-face crowd: ${data.message}`);
    else if (data.type === 'image')
      void overlayBitmap(data.href, data.fallback).then((image) =>
        post({ type: 'image', request: data.request, image }, image ? [image.bitmap] : []),
      );
  };
  worker.onerror = (e) => {
    e.preventDefault();
    if (host.destroyed) return;
    console.warn(
      `grimace-face crowd: a worker failed (${e.message || 'it did not load'}); its faces are drawn on the page's thread`,
    );
    host.failed(band, last);
  };
  return band;
}

/** An overlay image for a worker: loaded by the page, rasterised once at twice its natural size. */
async function overlayBitmap(
  href: string,
  fallback: string | undefined,
): Promise<{ bitmap: ImageBitmap; width: number; height: number } | null> {
  const img = await pageImage(href, fallback);
  if (!img || !(img.naturalWidth > 0 && img.naturalHeight > 0)) return null;
  const { naturalWidth: width, naturalHeight: height } = img;
  const s = Math.min(2, 4096 / Math.max(width, height));
  const canvas = new OffscreenCanvas(Math.max(1, Math.round(width * s)), Math.max(1, Math.round(height * s)));
  canvas.getContext('2d')!.drawImage(img, 0, 0, canvas.width, canvas.height);
  return { bitmap: canvas.transferToImageBitmap(), width, height };
}
