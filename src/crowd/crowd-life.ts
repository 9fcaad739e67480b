// One crowd face's life and gaze, DOM-free: the page crowd, a worker crowd's page bands and
// its workers each run one per face they draw. It holds the face's life engine (its own seed)
// and its own clock, which runs only while the crowd is shown, and the gaze the face was told
// to look at, fading there; each frame it turns them into channel values on top of the face's
// target (FaceState's overlay), so a blink during joy keeps the smile. A speaking face's mouth
// (crowd-speech.ts) is written into the same overlay in the same frame.
import { createLife, type Life, type LifeSample, type LifeSettings } from '../life/life.js';
import { BREATH_SHARE } from '../element/life/options.js';
import { type Overlay, overlayOf } from '../element/overlay.js';
import { fadeProgress } from '../element/fade.js';
import type { CanvasBox } from '../render/canvas.js';
import type { FaceState } from '../element/state.js';
import { CrowdSpeech, type SpeechCall } from './crowd-speech.js';

/**
 * A change of a face's life or gaze, as made (a worker crowd makes it again in its worker); no `emotionset` follows.
 */
export type LifeCall =
  /** Life on (the engine's settings, its clock from `from` ms or 0, or held at `at` ms) or off. */
  | { readonly kind: 'life'; readonly settings: LifeSettings | false; readonly at?: number; readonly from?: number }
  | { readonly kind: 'gaze'; readonly x: number; readonly y: number; readonly fadeMs: number };

export const isLifeCall = (call: { readonly kind: string }): call is LifeCall =>
  call.kind === 'life' || call.kind === 'gaze';

/** A change made on top of the face's target (life, gaze or speech): no fade, no `emotionset`. */
export const isOverlayCall = (call: { readonly kind: string }): call is LifeCall | SpeechCall =>
  isLifeCall(call) || call.kind === 'speech';

/** Makes a life, gaze or speech call in a face's life. */
export function applyLifeCall(life: CrowdLife, call: LifeCall | SpeechCall, now: number): void {
  if (call.kind === 'speech') life.speak(call);
  else if (call.kind === 'life') life.setLife(call.settings, now, call.at ?? call.from ?? 0, call.at !== undefined);
  else life.lookAt(call.x, call.y, call.fadeMs, now);
}

/** A face's life and gaze over its state: `frame(now)` writes them into an overlay on the state. */
export class CrowdLife {
  readonly #state: FaceState;
  /** The overlay, from the first life or gaze call (most faces never have one). */
  #over: Overlay | null = null;
  /** The overlay's blink channel (AU45; −1: the face has none). */
  #blink = -1;
  /** Set by a change (life, gaze): the next frame writes the overlay even if nothing moves. */
  stale = false;
  /** Makes the face's life again for a change of prefers-reduced-motion (its crowd face sets it, on the page). */
  remotion: () => void = () => {};
  #life: Life | null = null;
  /** The face's speech, from its first timeline (most faces never speak). */
  #speech: CrowdSpeech | null = null;
  /** Life's time before the running stretch, and when the stretch began (NaN: not running). */
  #elapsed = 0;
  #since = Number.NaN;
  #paused = false;
  /** Life held at one time (setLife's `at`). */
  #frozen = false;
  /** The gaze the face looks at (lookAt), fading from (x0, y0) to (x1, y1). */
  #x0 = 0;
  #y0 = 0;
  #x1 = 0;
  #y1 = 0;
  #start = 0;
  #ms = 0;
  /** The last frame showed the gaze at its target (a fade's last frame is its end). */
  #landed = true;
  /** Life's time at the last step (for the blinks since then). */
  #last = 0;
  readonly sample: LifeSample = { blink: 0, gazeX: 0, gazeY: 0, breathe: 0 };
  /** The life-clock times of the blinks that began in the last frame (for `grimace-blink`). */
  readonly blinks: number[] = [];
  /** The eyes' direction this frame: the face's gaze plus life's. */
  gazeX = 0;
  gazeY = 0;

  constructor(state: FaceState) {
    this.#state = state;
  }

  /** Marks a change for the next frame, and puts the overlay on the face at the first. */
  #changed(): void {
    this.stale = true;
    if (this.#over) return;
    const over = (this.#over = overlayOf(this.#state));
    this.#blink = over.channel('AU45');
  }

  get settings(): LifeSettings | false {
    return this.#life?.settings ?? false;
  }

  /** The face's own gaze, where it is fading to. */
  get gaze(): readonly [number, number] {
    return [this.#x1, this.#y1];
  }

  /** Whether the next frame may differ: something changed, the gaze fades, life runs or the face speaks. */
  get moving(): boolean {
    return (
      this.stale ||
      !this.#landed ||
      (this.#life !== null && !this.#paused && !this.#frozen) ||
      (this.#speech?.moving ?? false)
    );
  }

  /**
   * The face's speech (null until it first speaks): its call, and the seq of a timeline that ended in the last frame.
   */
  get speech(): CrowdSpeech | null {
    return this.#speech;
  }

  /** Plays a timeline or stops speaking (the call's clock is not paused with life's: a timeline may go with sound). */
  speak(call: SpeechCall): void {
    (this.#speech ??= new CrowdSpeech()).play(call);
    this.#changed();
  }

  /** Whether life is held at one time (setLife's `at`). */
  get frozen(): boolean {
    return this.#frozen;
  }

  /**
   * How far breathing lifts the face now, in CSS pixels for a box `height` tall, on whole device
   * pixels: the picture moves, but stays the one drawn before (the frame cache's), and a small
   * face at 1× hardly breathes.
   */
  lift(height: number, ratio: number): number {
    return Math.round(this.sample.breathe * BREATH_SHARE * height * ratio) / ratio + 0; // + 0: no −0
  }

  /** Whether breathing has moved the face from where it was last drawn (boxFor). */
  lifted(height: number, ratio: number): boolean {
    return this.lift(height, ratio) !== this.#drawn;
  }

  /**
   * The box to draw in: `box` lifted by breathing now (`box` itself at rest, else the same object until the lift or the
   * box changes).
   */
  boxFor(box: CanvasBox, ratio: number): CanvasBox {
    const dy = (this.#drawn = this.lift(box.height, ratio));
    if (dy === 0) return box;
    if (this.#lifted && this.#from === box && this.#dy === dy) return this.#lifted;
    this.#from = box;
    this.#dy = dy;
    return (this.#lifted = { x: box.x, y: box.y - dy, width: box.width, height: box.height });
  }
  #from: CanvasBox | null = null;
  #dy = 0;
  #drawn = 0;
  #lifted: CanvasBox | null = null;

  /** Life's own time at `now` (ms): it runs only while life is on and not paused. */
  elapsed(now: number): number {
    return this.#elapsed + (Number.isNaN(this.#since) ? 0 : now - this.#since);
  }

  /** Life on (its clock starting at `elapsedMs`, or held there) or off. */
  setLife(settings: LifeSettings | false, now: number, elapsedMs = 0, frozen = false): void {
    this.#life = settings ? createLife(settings) : null;
    this.#elapsed = this.#last = elapsedMs;
    this.#frozen = frozen;
    this.#since = this.#life && !this.#paused && !frozen ? now : Number.NaN;
    this.#changed();
  }

  /** Pauses life's clock (the crowd is off screen or the page hidden), or runs it again. */
  setPaused(paused: boolean, now: number): void {
    if (paused === this.#paused) return;
    this.#elapsed = this.elapsed(now);
    this.#paused = paused;
    this.#since = this.#life && !paused && !this.#frozen ? now : Number.NaN;
  }

  /** Turns the eyes towards (x, y), fading over fadeMs from where they are at `now`. */
  lookAt(x: number, y: number, fadeMs: number, now: number): void {
    const [cx, cy] = this.#own(now);
    this.#x0 = cx;
    this.#y0 = cy;
    this.#x1 = x;
    this.#y1 = y;
    this.#start = now;
    this.#ms = fadeMs;
    this.#changed();
  }

  #own(now: number): [number, number] {
    const e = fadeProgress(now, this.#start, this.#ms);
    return [this.#x0 + (this.#x1 - this.#x0) * e, this.#y0 + (this.#y1 - this.#y0) * e];
  }

  /**
   * The frame at `now`, written into the state's overlay (the state's next step applies it):
   * life's sample (zeros when off) and the eyes' direction, clamped to −1…1. Returns how many
   * blinks began since the last frame (their times in `blinks`).
   */
  frame(now: number): number {
    this.stale = false;
    const s = this.sample;
    this.blinks.length = 0;
    if (this.#life) {
      const t = this.elapsed(now);
      this.#life.sample(t, s);
      // Only near a blink (or after a long frame that may have skipped one): no array per frame.
      if (this.#life.settings.blink && t > this.#last && (s.blink > 0 || t - this.#last > 80))
        this.blinks.push(...this.#life.blinksBetween(this.#last, t));
      this.#last = t;
    } else s.blink = s.gazeX = s.gazeY = s.breathe = 0;
    const e = fadeProgress(now, this.#start, this.#ms);
    this.#landed = e === 1;
    const x = (this.gazeX = clamp(this.#x0 + (this.#x1 - this.#x0) * e + s.gazeX));
    const y = (this.gazeY = clamp(this.#y0 + (this.#y1 - this.#y0) * e + s.gazeY));
    // x > 0 (the page's right) is the face's own left, AU61; y > 0 (up) AU63 (Overlay.setGaze).
    const over = this.#over;
    if (over) {
      over.set(this.#blink, s.blink);
      over.setGaze(x, y);
      this.#speech?.frame(now, over);
    }
    return this.blinks.length;
  }
}

const clamp = (v: number): number => (v > 1 ? 1 : v < -1 ? -1 : v);
