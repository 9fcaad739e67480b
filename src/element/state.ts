// The state of one shown face, with no DOM: the face, its target (an emotion set and an
// exaggeration), the frame being drawn and the fade towards the target. Grimace adds drawing,
// layout, events and the ticker. Times are milliseconds: callers convert seconds once, at
// their edge (fade.ts fadeMs).
//
// One rule keeps it consistent: the frame is only ever written here, from tensions — either
// the target's (exactly computeTensions' numbers, so an arrived face is evaluate()'s
// geometry) or a fade's interpolation between where the face was and the target. The face is
// checked where it was compiled; per frame only the unchecked engine runs.
//
// An overlay (overlay.ts: gaze, life and speech, loaded with them) adds channel values on top of the
// target's, outside getEmotion(); the state hands it the plain tensions and the target.
import {
  applyFrame,
  isKnownName,
  newFrame,
  normalizeSet,
  readSet,
  tensionsOf,
  valuesBuffer,
} from '../core/evaluate.js';
import type { EmotionSet, Face, Frame } from '../core/types.js';
import { FADE_TIME_RULE, MAX_FADE_SECONDS, TensionFade } from './fade.js';

/** What a call did: the face is at its target now ('arrived') or fading towards it. */
export type Progress = 'arrived' | 'fading';

export class FaceState {
  face: Face;
  frame: Frame;
  /** The target: the emotion set as given (a copy; checked), with the exaggeration. */
  #set: EmotionSet;
  #exaggeration: number;
  readonly #fade: TensionFade;
  #fading = false;
  /** The overlay (gaze and life), once one is attached. */
  #over: OverlayHook | null = null;

  /** `exaggeration` is checked by the caller (0…2), as for setExaggeration. */
  constructor(face: Face, set: EmotionSet = {}, exaggeration = 1) {
    this.face = face;
    this.#set = target(face, set);
    this.#exaggeration = exaggeration;
    this.frame = newFrame(face);
    this.#fade = new TensionFade(face.muscles.length * 2);
    this.#retarget(0, 0);
  }

  get isFading(): boolean {
    return this.#fading;
  }

  get exaggeration(): number {
    return this.#exaggeration;
  }

  /**
   * Sets the target. Validates first (a TypeError for unknown names, non-numbers, NaN, null;
   * nothing changes then). With fadeMs > 0 the face fades from where it is at `now`.
   */
  setEmotion(set: EmotionSet, fadeMs: number, now: number): Progress {
    const given = target(this.face, set); // throws before anything changes
    checkFade(fadeMs);
    this.#set = given;
    return this.#retarget(fadeMs, now);
  }

  /** Sets the exaggeration (checked by the caller: 0…2), fading like setEmotion. */
  setExaggeration(exaggeration: number, fadeMs: number, now: number): Progress {
    checkFade(fadeMs);
    this.#exaggeration = exaggeration;
    return this.#retarget(fadeMs, now);
  }

  /**
   * Advances a fade to `now`, and applies an overlay that changed. 'arrived' once, when the fade
   * ends; 'fading' while it runs; 'overlay' when only the overlay changed; undefined when nothing did.
   */
  step(now: number): Progress | 'overlay' | undefined {
    const over = this.#over;
    if (!this.#fading) {
      if (!over?.changed) return undefined;
      over.compose(this.frame);
      return 'overlay';
    }
    const done = this.#fade.step(now, over ? over.plain : this.frame.tensions);
    if (over) over.compose(this.frame);
    else applyFrame(this.face, this.frame);
    if (done) this.#fading = false;
    return done ? 'arrived' : 'fading';
  }

  /** Puts an overlay (overlay.ts: gaze, life and speech) on the face, applied from the next step. */
  attach(over: OverlayHook): void {
    over.plain.set(this.frame.tensions);
    over.rebase(readSet(this.face, this.#set, valuesBuffer(this.face), ''), this.#exaggeration);
    this.#over = over;
  }

  /** The emotion set as it was set (values clamped; entries at 0 left out, except side keys). */
  getEmotion(): Record<string, number> {
    return normalizeSet(this.#set);
  }

  /** Computes the target's tensions: into the fade's end (fadeMs > 0), or into the frame at once. */
  #retarget(fadeMs: number, now: number): Progress {
    const { face } = this;
    const over = this.#over;
    const fading = fadeMs > 0;
    if (fading && this.#fading) this.step(now); // a new fade starts from where the face is now
    const plain = over ? over.plain : this.frame.tensions;
    const out = fading ? this.#fade.to : plain;
    const values = readSet(face, this.#set, valuesBuffer(face), '');
    tensionsOf(face, values, out, this.#exaggeration);
    over?.rebase(values, this.#exaggeration);
    this.#fading = fading;
    if (fading) this.#fade.begin(plain, out, now, fadeMs);
    if (over) over.compose(this.frame);
    else if (!fading) applyFrame(face, this.frame);
    return fading ? 'fading' : 'arrived';
  }
}

/**
 * What FaceState asks of an overlay (overlay.ts): its own copy of the plain tensions (the target's or the fade's), a
 * flag, and two steps.
 */
export interface OverlayHook {
  readonly plain: Float64Array;
  /** The overlay's values changed since the last compose. */
  readonly changed: boolean;
  /** The target changed: its channel values (per side) at its exaggeration. */
  rebase(values: Float64Array, exaggeration: number): void;
  /** Writes the frame: the plain tensions plus the overlay's difference. */
  compose(frame: Frame): void;
}
/** The set, checked against the face (a TypeError names what is wrong), as a copy. */
function target(face: Face, set: EmotionSet): EmotionSet {
  readSet(face, set, valuesBuffer(face), '');
  return { ...set };
}

/** The fade rule (fade.ts isFadeTime), in milliseconds. */
function checkFade(fadeMs: number): void {
  if (typeof fadeMs !== 'number' || !(fadeMs >= 0 && fadeMs <= MAX_FADE_SECONDS * 1000))
    throw new TypeError(`fadeTime: ${String(fadeMs)} ms — ${FADE_TIME_RULE}`);
}

/** A state for `face` with the emotions it knows of `state`'s, and its exaggeration. */
export function carried(state: FaceState, face: Face): FaceState {
  const set = state.getEmotion();
  const known: Record<string, number> = {};
  for (const name of Object.keys(set)) if (isKnownName(face, name)) known[name] = set[name]!;
  return new FaceState(face, known, state.exaggeration);
}
