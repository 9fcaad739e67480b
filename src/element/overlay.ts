// The overlay: channel values on top of a FaceState's target (gaze, life and speech), applied at once
// with no fade, and not part of getEmotion(). Its effect is a difference of tensions added to
// what the face shows, arrived or fading: tensions(target + overlay) − tensions(target), both
// at the target's exaggeration capped at 1, so a blink closes the lids whatever the expression
// and joy's smile stays through it. One tensions computation per frame in which it changed;
// nothing allocated per frame. One per state, shared (overlayOf): a blink during speech and
// speech during joy both show. Loaded with gaze, life and speech, not with the light entry.
import { applyFrame, tensionsOf } from '../core/evaluate.js';
import type { Face, Frame } from '../core/types.js';
import type { FaceState, OverlayHook } from './state.js';
import { VISEMES } from '../facedata/visemes.js';

/** The FACS eye-turn actions, in setGaze's order: eyes left (x > 0), right, up (y > 0), down. */
export const GAZE_CHANNELS = ['AU61', 'AU62', 'AU63', 'AU64'] as const;

/**
 * The states' overlays, kept on globalThis under a registered symbol because the life and speech
 * files each bundle this module, and both must find the same one (as core/check.ts's registry).
 */
const KEY = Symbol.for('grimace-face/overlays/1');
const overlays: WeakMap<FaceState, Overlay> = ((globalThis as unknown as Record<symbol, WeakMap<FaceState, Overlay>>)[
  KEY
] ??= new WeakMap());

/**
 * The state's overlay, made and attached on first use: the one gaze, life and speech all write into (each its own
 * channels).
 */
export function overlayOf(state: FaceState): Overlay {
  let o = overlays.get(state);
  if (!o) overlays.set(state, (o = new Overlay(state)));
  return o;
}

export class Overlay implements OverlayHook {
  readonly face: Face;
  readonly plain: Float64Array;
  changed = true;
  /** Per channel and side: the overlay's values, the target's (scaled), and their sum. */
  readonly #values: Float64Array;
  readonly #target: Float64Array;
  readonly #sum: Float64Array;
  /** Tensions of the target alone, and the overlay's difference to them. */
  readonly #base: Float64Array;
  readonly #delta: Float64Array;

  /** An overlay on `state`'s face, attached to it (its values all 0 until set). */
  constructor(state: FaceState) {
    const face = (this.face = state.face);
    const c = face.channels.length * 2,
      m = face.muscles.length * 2;
    this.plain = new Float64Array(m);
    this.#values = new Float64Array(c);
    this.#target = new Float64Array(c);
    this.#sum = new Float64Array(c);
    this.#base = new Float64Array(m);
    this.#delta = new Float64Array(m);
    state.attach(this);
  }

  /** The index of one of the face's channels (an emotion or an action, e.g. 'AU45'), or −1 when the face has none. */
  channel(name: string): number {
    return this.face.channelIndex.get(name) ?? -1;
  }

  /**
   * Sets a channel's value (both sides; clamped to 0…1, NaN as 0); a channel of −1 is ignored. Applied by the state's
   * next step.
   */
  set(channel: number, value: number): void {
    if (channel < 0) return;
    const v = value > 0 ? (value < 1 ? value : 1) : 0;
    if (this.#values[channel] === v) return;
    this.#values[channel] = this.#values[this.face.channels.length + channel] = v;
    this.changed = true;
  }

  get(channel: number): number {
    return channel < 0 ? 0 : this.#values[channel]!;
  }

  /**
   * The eyes' direction (docs/life.md): x −1 (the page's left) … 1 (its right), y −1 (down) … 1
   * (up), each clamped, as AU61 (eyes left: x > 0, the face's own left), AU62, AU63 and AU64.
   * A face without these channels has no gaze.
   */
  setGaze(x: number, y: number): void {
    const g = (this.#gaze ??= GAZE_CHANNELS.map((n) => this.channel(n)));
    this.set(g[0]!, x);
    this.set(g[1]!, -x);
    this.set(g[2]!, y);
    this.set(g[3]!, -y);
  }
  #gaze: number[] | undefined;

  /**
   * The mouth of speech (docs/speech.md): one weight per viseme, in VISEMES order; a face without a viseme's channel
   * ignores it.
   */
  setVisemes(weights: ArrayLike<number>): void {
    const v = (this.#visemes ??= VISEMES.map((n) => this.channel(n)));
    for (let i = 0; i < v.length; i++) this.set(v[i]!, weights[i]!);
  }
  #visemes: number[] | undefined;

  /** Every value back to 0: the face shows exactly its target again. */
  clear(): void {
    if (!this.#values.some((v) => v !== 0)) return;
    this.#values.fill(0);
    this.changed = true;
  }

  rebase(values: Float64Array, exaggeration: number): void {
    const target = this.#target;
    for (let i = 0; i < values.length; i++) {
      const u = exaggeration * values[i]!;
      target[i] = u < 1 ? u : 1;
    }
    tensionsOf(this.face, target, this.#base, 1);
    this.changed = true;
  }

  compose(frame: Frame): void {
    const delta = this.#delta,
      plain = this.plain,
      tensions = frame.tensions;
    if (this.changed) {
      const values = this.#values,
        target = this.#target,
        sum = this.#sum,
        base = this.#base;
      let any = false;
      for (let i = 0; i < sum.length; i++) {
        const v = target[i]! + values[i]!;
        sum[i] = v < 1 ? v : 1;
        if (values[i] !== 0) any = true;
      }
      if (any) {
        tensionsOf(this.face, sum, delta, 1);
        for (let i = 0; i < delta.length; i++) delta[i] = delta[i]! - base[i]!;
      } else delta.fill(0);
      this.changed = false;
    }
    for (let i = 0; i < tensions.length; i++) tensions[i] = plain[i]! + delta[i]!;
    applyFrame(this.face, frame);
  }
}
