// The state of one shown face, with no DOM: the face, its target emotion set, the frame being
// drawn and the fade towards the target. Grimace adds drawing, layout, events and the ticker.
//
// One rule keeps it consistent: the frame is only ever written here, from tensions — either
// the target's (exactly computeTensions' numbers, so an arrived face is evaluate()'s
// geometry) or a fade's interpolation between where the face was and the target.
import { applyTensions, computeTensions, createFrame, emotionValues } from '../core/evaluate.js';
import type { EmotionSet, Face, Frame } from '../core/types.js';
import { TensionFade } from './fade.js';

/** What a call did: the face is at its target now ('arrived') or fading towards it. */
export type Progress = 'arrived' | 'fading';

export class FaceState {
  face: Face;
  frame: Frame;
  /** Target emotion values, one per face emotion. */
  #values: Float64Array;
  /** Target tensions (computeTensions of `values`). */
  #target: Float64Array;
  #fade: TensionFade;
  #fading = false;

  constructor(face: Face, set: EmotionSet = {}) {
    this.face = face;
    this.#values = emotionValues(face, set);
    this.#target = computeTensions(face, this.#values, new Float64Array(face.muscles.length));
    this.frame = createFrame(face);
    this.#fade = new TensionFade(face.muscles.length);
    this.#jump();
  }

  get isFading(): boolean {
    return this.#fading;
  }

  /**
   * Sets the target. Validates first (a TypeError for unknown names, non-numbers, NaN, null;
   * nothing changes then). With fadeMs > 0 the face fades from where it is at `now`.
   */
  setEmotion(set: EmotionSet, fadeMs: number, now: number): Progress {
    const values = emotionValues(this.face, set); // throws before anything changes
    if (!(fadeMs >= 0)) throw new TypeError(`fadeTime must be a number of seconds ≥ 0; got ${String(fadeMs)}`);
    this.#values = values;
    computeTensions(this.face, values, this.#target);
    if (fadeMs > 0 && Number.isFinite(fadeMs)) {
      if (this.#fading) this.step(now); // a new fade starts from where the face is now
      this.#fade.begin(this.frame.tensions, this.#target, now, fadeMs);
      this.#fading = true;
      return 'fading';
    }
    this.#jump();
    return 'arrived';
  }

  /** Advances a fade to `now`. 'arrived' once, when the fade ends; undefined when nothing is fading. */
  step(now: number): Progress | undefined {
    if (!this.#fading) return undefined;
    const done = this.#fade.step(now, this.frame.tensions);
    applyTensions(this.face, this.frame);
    if (done) this.#fading = false;
    return done ? 'arrived' : 'fading';
  }

  /** The active emotions (value > 0), in the face's order. */
  getEmotion(): Record<string, number> {
    const out: Record<string, number> = {};
    this.face.emotions.forEach((name, i) => {
      const v = this.#values[i]!;
      if (v > 0) out[name] = v;
    });
    return out;
  }

  #jump(): void {
    this.#fading = false;
    this.frame.tensions.set(this.#target);
    applyTensions(this.face, this.frame);
  }
}
