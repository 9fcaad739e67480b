// A face's place in the page's one animation loop (ticker.ts): it is in the loop while a fade runs or a part (gaze,
// life, speech) moves, and out of it when both are done or the face is suspended. A tick drives the parts, steps the
// state, updates the view and says `emotionset` when a fade arrives.
import type { Emit } from './events.js';
import type { GrimaceEventMap } from './grimace-types.js';
import type { Parts } from './parts.js';
import type { Shown } from './shown.js';
import type { FaceState, Progress } from './state.js';
import { sharedTicker, type TickerClient } from './ticker.js';
import type { FaceView } from '../render/view.js';

export interface FrameLoop {
  /** In the loop now. */
  readonly animating: boolean;
  /** Joins the loop, unless the face is suspended. */
  wake(): void;
  /** A call has set the target (`progress`): the face shows it at once, or fades towards it in the loop. */
  arrive(progress: Progress): void;
  /**
   * Shows `state` in `view` (shown.swap). A fade in flight goes on in a new view of the same state, and arrives at
   * once in a new state (`emotionset`), unless `quiet`.
   */
  swap(state: FaceState, view: FaceView, quiet?: boolean): void;
  /** Suspends the face (out of the loop, its parts paused) or resumes it (in the loop if something moves). */
  suspend(on: boolean): void;
}

export function createFrameLoop(shown: Shown, parts: Parts, emit: Emit<GrimaceEventMap>): FrameLoop {
  const ticker = sharedTicker();
  let suspended = false;
  const arrived = (): void => emit('emotionset', { emotions: shown.state.getEmotion() });
  const join = (): unknown => suspended || ticker.add(client);
  const client: TickerClient = {
    tick(now) {
      const living = parts.drive(now);
      const progress = shown.state.step(now);
      if (progress !== undefined) shown.view.update(shown.state.frame, progress === 'fading' || living);
      if (progress === 'arrived') arrived();
      // A listener may have started the next fade (chained animations): stay in the loop then.
      return progress === 'fading' || ((living || shown.state.isFading) && !suspended);
    },
  };
  return {
    get animating() {
      return ticker.has(client);
    },
    wake: join,
    arrive(progress) {
      shown.label();
      if (progress === 'arrived') {
        ticker.remove(client);
        shown.view.update(shown.state.frame);
        arrived();
      } else join();
    },
    swap(state, view, quiet) {
      const wasFading = !quiet && ticker.has(client);
      ticker.remove(client);
      shown.swap(state, view);
      if (parts.any) join(); // the new face gets the gaze, life and speech
      if (!wasFading) return;
      if (state.isFading && !suspended) ticker.add(client);
      else arrived();
    },
    suspend(on) {
      suspended = on;
      parts.suspend(on);
      if (on) ticker.remove(client);
      else if (shown.state.isFading || parts.any) ticker.add(client);
    },
  };
}
