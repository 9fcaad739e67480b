// What a speech source (the page's clock, an audio element's, a voice, Web Audio) gives the
// speech controller, a Playing that writes the mouth's weights each frame, and what the
// controller gives a source (SpeechHooks). The two clocks are here; the voice is voice.ts, the
// sound listened to, listen.ts.
import type { Mouth } from '../../speech/mouth.js';
import type { Timeline } from '../../speech/timeline.js';
import type { SpeechSource } from '../grimace-types.js';

/** A frame gap longer than this (a stalled or hidden page) is not lived through by the page clock, in ms. */
export const MAX_STEP_MS = 250;

/** A speech playing: its clock, its cues, what it holds. */
export interface Playing {
  kind: SpeechSource;
  /** speechstart has been said (a voice says it when it starts). */
  started: boolean;
  /** Emoji cues: an expression at a time (seconds). */
  readonly cues: readonly { readonly time: number; readonly emotions: string }[];
  next: number;
  /** Writes the weights at `now` into `out`: the speech's time in seconds, or −1 once it is over. */
  frame(now: number, out: Float64Array): number;
  /** Whether it needs the next frame (false while a voice has not started, or its audio is paused). */
  running(): boolean;
  suspend(on: boolean): void;
  /** Lets go of what it holds (the voice, listeners, audio nodes). */
  release(): void;
  /** Resolves its promise. */
  readonly done: () => void;
}

/** What the controller gives a speech source. */
export interface SpeechHooks {
  /** The controller's mouth sampler. */
  readonly mouth: Mouth;
  /** Asks for frames (a voice reached a word, the audio plays). */
  wake(): void;
  /** A voice has started: speechstart, and frames. */
  started(p: Playing): void;
  /** Ends `p` if it is playing (it ended, failed or was given up). */
  end(p: Playing): void;
  /** Whether `p` is the speech playing. */
  playing(p: Playing): boolean;
}

/** The page's clock for a speech, from its start: seconds shown, standing still while the face is suspended. */
export function pageClock(): { tick(now: number): number; pause(): void } {
  let last = -1,
    ms = 0;
  return {
    tick(now) {
      if (last >= 0) ms += Math.min(Math.max(now - last, 0), MAX_STEP_MS);
      last = now;
      return ms / 1000;
    },
    pause: () => void (last = -1),
  };
}

/** A timeline played on the page's clock, from 0 until the mouth has closed after its last cue. */
export function onPageClock(
  mouth: Mouth,
  timeline: Timeline,
  kind: SpeechSource,
  done: () => void,
  cues: Playing['cues'] = [],
): Playing {
  const clock = pageClock();
  const endTime = mouth.end(timeline);
  return {
    kind,
    started: true,
    cues,
    next: 0,
    done,
    frame(now, out) {
      const t = clock.tick(now);
      if (t > endTime) return -1;
      mouth.sample(timeline, t, out);
      return t;
    },
    running: () => true,
    suspend: (on) => on && clock.pause(),
    release() {},
  };
}

/** A timeline on an audio element's clock: it follows plays, pauses and seeks, and ends with the audio. */
export function onAudio(hooks: SpeechHooks, timeline: Timeline, audio: HTMLMediaElement, done: () => void): Playing {
  const { mouth } = hooks;
  const wake = (): void => hooks.wake();
  const over = (): void => hooks.end(p);
  const woken = ['play', 'playing', 'seeking', 'seeked', 'timeupdate', 'ratechange'];
  const ends = ['ended', 'emptied'];
  for (const type of woken) audio.addEventListener(type, wake);
  for (const type of ends) audio.addEventListener(type, over);
  const p: Playing = {
    kind: 'timeline',
    started: true,
    cues: [],
    next: 0,
    done,
    frame(_now, out) {
      const t = audio.currentTime;
      mouth.sample(timeline, t, out);
      return t;
    },
    running: () => !audio.paused,
    suspend() {},
    release() {
      for (const type of woken) audio.removeEventListener(type, wake);
      for (const type of ends) audio.removeEventListener(type, over);
    },
  };
  return p;
}
