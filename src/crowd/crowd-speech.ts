// One crowd face's speech, DOM-free (the page crowd, a worker crowd's page bands and its
// workers each run one per speaking face): a viseme timeline played on the crowd's clock from
// a given moment, or held at one time, sampled each frame by the speech engine's mouth into
// the face's viseme channels of its overlay (with life and gaze: the expression stays).
import { createMouth } from '../speech/mouth.js';
import type { Timeline } from '../speech/timeline.js';
import { VISEMES } from '../facedata/visemes.js';
import type { Overlay } from '../element/overlay.js';

/**
 * A face starts or stops speaking, as made (a worker crowd makes it again in its worker): the
 * timeline (read and checked already), its time 0 as an epoch time in ms (performance.timeOrigin
 * + now: the page's and a worker's clocks have different origins), or held at `at` seconds;
 * `seq` counts the face's timelines, so that the end of an old one is not taken for the new one's.
 */
export type SpeechCall =
  | {
      readonly kind: 'speech';
      readonly seq: number;
      readonly timeline: Timeline;
      readonly epoch: number;
      readonly at?: number;
    }
  | { readonly kind: 'speech'; readonly seq: number; readonly timeline: false };

/** The epoch time (ms) of `now` on this thread's clock, and back. */
export const toEpoch = (now: number): number => performance.timeOrigin + now;
const fromEpoch = (epoch: number): number => epoch - performance.timeOrigin;

/** A face's speech: `frame(now, overlay)` writes the mouth at `now` into the overlay's viseme channels. */
export class CrowdSpeech {
  readonly #mouth = createMouth();
  readonly #weights = new Float64Array(VISEMES.length);
  #timeline: Timeline | null = null;
  /** Where time 0 of the timeline is on this thread's clock (ms), and the held time (s; NaN: running). */
  #start = 0;
  #at = Number.NaN;
  /** When the mouth has closed after the last cue (s). */
  #end = 0;
  /** The call that started what plays now (null: silent), for a face that moves to another band. */
  call: SpeechCall | null = null;
  /** Set by a call: the next frame writes the overlay even if the clock is held. */
  stale = false;
  /** The seq of a timeline that ended in the last frame (0: none did). */
  ended = 0;

  /** Plays a call's timeline (from its epoch time, or held), or stops (`timeline: false`). */
  play(call: SpeechCall): void {
    this.stale = true;
    if (call.timeline === false || call.timeline.length === 0) {
      this.#timeline = null;
      this.call = null;
      return;
    }
    this.call = call;
    this.#timeline = call.timeline;
    this.#start = fromEpoch(call.epoch);
    this.#at = call.at ?? Number.NaN;
    this.#end = this.#mouth.end(call.timeline);
  }

  /** The timeline it plays ended (reported by the thread that ran it): it is silent now. */
  done(seq: number): void {
    if (this.call?.seq === seq) this.play({ kind: 'speech', seq, timeline: false });
  }

  /** Whether the next frame may differ: a call came, or a timeline plays on a running clock. */
  get moving(): boolean {
    return this.stale || (this.#timeline !== null && Number.isNaN(this.#at));
  }

  /** Writes the mouth at `now` (ms on this thread's clock) into `over`; all 0 when silent. */
  frame(now: number, over: Overlay): void {
    this.stale = false;
    this.ended = 0;
    const w = this.#weights;
    const timeline = this.#timeline;
    if (timeline) {
      const t = Number.isNaN(this.#at) ? (now - this.#start) / 1000 : this.#at;
      // Past its end the mouth is closed: the timeline has played, and the face shows its expression alone.
      if (Number.isNaN(this.#at) && t > this.#end) {
        this.ended = this.call!.seq;
        this.play({ kind: 'speech', seq: this.ended, timeline: false });
        w.fill(0);
      } else this.#mouth.sample(timeline, t, w);
    } else w.fill(0);
    over.setVisemes(w);
  }
}
