// The crowds' public types (createCrowd's and createWorkerCrowd's faces, options and counts),
// and what a crowd and its faces tell each other.
import type { CanvasBox } from '../render/canvas.js';
import type { FrameCache } from '../render/frame-cache.js';
import type { EmotionSet, Face } from '../core/types.js';
import type { LifeOptions, PagePoint, TimelineInput } from '../element/grimace-types.js';
import type { LifeSettings } from '../life/life.js';
import type { LifeCall } from './crowd-life.js';
import type { SpeechCall } from './crowd-speech.js';

/** Options of `crowd.add`: the face, what it shows first, its box in the canvas, and its colours. */
export interface CrowdFaceOptions {
  /** The face (default: the built-in face). */
  readonly face?: Face;
  readonly emotions?: EmotionSet;
  readonly exaggeration?: number;
  /** Where in the canvas, in CSS pixels: the face is fitted into this box, centred. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  /** Colours for this face's themable slots; others come from the canvas's CSS (--grimace-*). */
  readonly theme?: Readonly<Record<string, string>>;
}

/** Options of a crowd face's `playVisemes`. */
export interface CrowdSpeechOptions {
  /** Holds the mouth at this time of the timeline (seconds, as the cues' times) instead of playing it. */
  readonly at?: number;
}

/**
 * One face of a crowd: Grimace's emotion methods, its box, life and gaze, speech, an
 * `emotionset` event when a fade arrives, a `grimace-blink` event when a blink of its life
 * begins, and `grimace-speechstart` and `grimace-speechend` around each timeline it plays
 * (`detail.source`: 'timeline', as the element's).
 */
export interface CrowdFace extends EventTarget {
  readonly face: Face;
  readonly box: CanvasBox;
  setEmotion(set: EmotionSet, fadeTime?: number): void;
  getEmotion(): Record<string, number>;
  setMood(valence: number, arousal: number, fadeTime?: number): void;
  setExaggeration(exaggeration: number, fadeTime?: number): void;
  /**
   * Idle life on top of what the face shows, with Grimace's options: blinks, small gaze shifts
   * and breathing, each on unless set false, repeatable for a seed (default: the face's own, so
   * faces do not blink together), held at `at` ms if given; false ends it. Its clock runs only
   * while the crowd is on screen and the page shown; under prefers-reduced-motion, slower blinks only.
   */
  setLife(options?: LifeOptions | false): void;
  /** The life set (with its seed), or false. */
  readonly life: LifeSettings | false;
  /**
   * Plays a viseme timeline on the crowd's clock, from now: a plain `[{ time, viseme }]` list
   * (seconds), Azure Speech viseme events or Amazon Polly speech marks (docs/speech.md), drawn
   * on top of the expression; with `at`, holds the mouth at that time. Resolves when the
   * timeline has played and the mouth closed, or when it is stopped or replaced (or the face
   * removed, the crowd destroyed). A bad timeline rejects (a TypeError or RangeError naming
   * the entry) and changes nothing.
   */
  playVisemes(timeline: TimelineInput, options?: CrowdSpeechOptions): Promise<void>;
  /** Ends the timeline playing (its promise resolves); the mouth shows the expression again. */
  stopSpeaking(): void;
  /** Whether a timeline is playing (or held). */
  readonly speaking: boolean;
  /** Turns the eyes: x from −1 (the page's left) to 1, y from −1 (down) to 1, fading over fadeTime seconds. */
  lookAt(x: number, y: number, fadeTime?: number): void;
  /**
   * Turns the eyes towards a point of the page (client coordinates, like a PointerEvent's
   * clientX and clientY), from where this face's eyes are drawn, by Grimace's rule; or, with
   * 'pointer', follows the pointer over the page until the next lookAt. A string is also read
   * as the `gaze` attribute is ("0.3 -0.2").
   */
  lookAt(point: PagePoint | 'pointer' | string, fadeTime?: number): void;
  /** Where the eyes are turned to, or fading to (lookAt's direction; life's small shifts come on top). */
  readonly gaze: readonly [number, number];
  /** Moves or resizes the face's box (CSS pixels). */
  setBox(box: CanvasBox): void;
  /** Takes the face out of the crowd. */
  remove(): void;
}

/** Options of `createCrowd` (and of `createWorkerCrowd`). */
export interface CrowdOptions {
  /** The frame cache (default: the page's shared one); false: none. */
  readonly cache?: FrameCache | false;
  /** Device pixels per CSS pixel (default: the display's, followed when it changes). */
  readonly pixelRatio?: number;
}

/** What `crowd.stats` counts: repaints of the canvas, and faces drawn from the frame cache or in full. */
export interface CrowdStats {
  /** Canvas repaints so far. */
  readonly frames: number;
  /** Faces drawn from the frame cache, and drawn in full. */
  readonly cached: number;
  readonly drawn: number;
}

/** Many faces on one canvas, made by `createCrowd`, drawn in the page's one animation loop. */
export interface Crowd {
  readonly canvas: HTMLCanvasElement;
  readonly faces: readonly CrowdFace[];
  add(options: CrowdFaceOptions): CrowdFace;
  /** Reads the canvas's CSS colours (--grimace-*) again and repaints. */
  refreshTheme(): void;
  readonly stats: CrowdStats;
  /** Stops drawing, empties the crowd and releases the canvas. */
  destroy(): void;
}

/** A change of a crowd face's state, as made (a worker crowd makes it again in its worker). */
export type CrowdCall =
  | { readonly kind: 'emotion'; readonly set: Readonly<Record<string, number>>; readonly fadeMs: number }
  | { readonly kind: 'exaggeration'; readonly value: number; readonly fadeMs: number }
  | LifeCall
  | SpeechCall;

/** What a crowd does when one of its faces changes, moves or leaves, and where it is on the page. */
export interface CrowdFaceHooks {
  changed(call: CrowdCall): void;
  moved(box: CanvasBox): void;
  removed(): void;
  /** Where the crowd's (0, 0) is on the page now, in client coordinates (its boxes are drawn from there). */
  origin(): { readonly x: number; readonly y: number };
  /** The face follows the pointer (`aim` is called with each pointer position) or no longer does. */
  follow(aim: (px: number, py: number) => void, on: boolean): void;
}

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
