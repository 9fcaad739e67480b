// A part of Grimace loaded on first use (gaze and life: life-controller.ts; speech:
// speech-controller.ts): what it asks of its Grimace, and what Grimace asks of it. Types only.
import type { EmotionSet } from '../core/types.js';
import type { FaceView } from '../render/view.js';
import type { FaceState } from './state.js';
import type { Emit } from './events.js';
import type { GrimaceEventMap } from './grimace-types.js';

/** What a part is given: what the face shows, the loop, the events, the expression. */
export interface PartHost {
  /**
   * What the face shows now: its state (a new face brings a new one, with an overlay of its own) and its view (the
   * picture, an <svg> or a <canvas>, and the face's bounds in face units as the picture shows them).
   */
  readonly shown: { readonly state: FaceState; readonly view: Pick<FaceView, 'element' | 'bounds'> };
  /** What is on screen or not: the element (or the container). */
  readonly box: Element;
  /** Puts the face in the animation loop (unless it is suspended). */
  wake(): void;
  readonly emit: Emit<GrimaceEventMap>;
  /** The Grimace itself, for its public methods (speech's emoji cues call setEmotion). */
  readonly api: { setEmotion(set: EmotionSet, fadeTime?: number): void };
}

/** What Grimace does with a part: drives it each frame, suspends it with the face, destroys it with the face. */
export interface Part {
  /** Per animation frame, before the state steps: writes the overlay; true while something still moves. */
  drive(now: number): boolean;
  /** The face is suspended (its element left the page) or resumed. */
  suspend(on: boolean): void;
  destroy(): void;
}
