// The messages between a worker crowd (crowd-workers.ts) and each of its workers
// (crowd-worker.ts). A worker owns one canvas (a band of the crowd) and runs and draws the
// faces the page gives it: the page checks and makes each change of a face (setEmotion, …),
// answers getEmotion, and sends the change on; the worker fades and says when a face arrived.
// Life runs in the worker (its own engine and clock per face): the page sends only its changes
// and whether the crowd is shown, never a frame's values; a timeline is sent once, when it starts.
import type { Face } from '../core/types.js';
import type { CanvasBox } from '../render/canvas.js';
import type { CrowdCall } from './crowd-types.js';
import type { LifeSettings } from '../life/life.js';
import type { SpeechCall } from './crowd-speech.js';

/** A face of a band: its box in CSS pixels of the band's canvas, its theme, and its state to start from. */
export interface BandFace {
  readonly id: number;
  readonly faceId: number;
  readonly box: CanvasBox;
  readonly theme: Readonly<Record<string, string>>;
  readonly emotions: Readonly<Record<string, number>>;
  readonly exaggeration: number;
  /** Its life (false: none), with its clock's time so far, and the gaze it looks at. */
  readonly life: LifeSettings | false;
  readonly lifeMs: number;
  readonly lifeFrozen: boolean;
  readonly gaze: readonly [number, number];
  /** The timeline it plays (its clock's start as an epoch time), or null. */
  readonly speech: SpeechCall | null;
}

export type ToWorker =
  /** The band's canvas and its frame cache's budget (false: no cache). */
  | {
      readonly type: 'init';
      readonly canvas: OffscreenCanvas;
      readonly cacheBytes: number | false;
      readonly paused: boolean;
    }
  /** The crowd went off screen or the page was hidden (life's clocks stop), or it is shown again. */
  | { readonly type: 'pause'; readonly paused: boolean }
  /** A face definition (a structured clone of a compiled Face), sent once before its first use. */
  | { readonly type: 'face'; readonly faceId: number; readonly face: Face }
  /** The band's size in device pixels and its faces; faces not listed leave. */
  | {
      readonly type: 'layout';
      readonly width: number;
      readonly height: number;
      readonly ratio: number;
      readonly faces: readonly BandFace[];
    }
  /**
   * A change of a face's state (`seq` counts the face's fading changes, so an old fade's arrival is not reported as the
   * new one's; a life call leaves it).
   */
  | { readonly type: 'call'; readonly id: number; readonly seq: number; readonly call: CrowdCall }
  /** The answer to an image request: the picture as a bitmap, with its natural size. */
  | {
      readonly type: 'image';
      readonly request: number;
      readonly image: { readonly bitmap: ImageBitmap; readonly width: number; readonly height: number } | null;
    };

export type FromWorker =
  /**
   * The canvas was repainted: faces drawn from the frame cache, and drawn in full; faces whose fades ended ([id, seq]);
   * blinks begun ([id, time on its life clock]).
   */
  | {
      readonly type: 'painted';
      readonly cached: number;
      readonly drawn: number;
      readonly arrived: readonly (readonly [number, number])[];
      readonly blinks: readonly (readonly [number, number])[];
    }
  /** An overlay image the worker cannot decode itself (an SVG): the page loads it. */
  /** Timelines that have played to their end ([id, seq]). */
  | { readonly type: 'spoken'; readonly faces: readonly (readonly [number, number])[] }
  | { readonly type: 'image'; readonly request: number; readonly href: string; readonly fallback: string | undefined }
  | { readonly type: 'warning'; readonly message: string };
