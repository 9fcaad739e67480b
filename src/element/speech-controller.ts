// Speech for one Grimace (and so one <grimace-face>): speak (the browser's speech synthesis, or
// the text's timeline played silently), playVisemes (a timeline on the page's clock or on an
// audio element's) and lipSyncAudio (Web Audio). One speech at a time; each frame it writes the
// 15 viseme weights into the state's overlay (shared with gaze and life), so the expression
// stays and getEmotion() never shows the mouth's shapes. Loaded on first use, not with the
// light entry; it takes frames only while the mouth moves (docs/speech.md).
import { fail } from '../core/check.js';
import { isKnownName } from '../core/evaluate.js';
import { planSpeech } from '../speech/english.js';
import { createMouth } from '../speech/mouth.js';
import { readTimeline } from '../speech/timeline.js';
import { VISEMES, type Viseme } from '../facedata/visemes.js';
import { parseEmotions } from './emotions-attr.js';
import { fadeProgress } from './fade.js';
import { overlayOf, type Overlay } from './overlay.js';
import type { Part, PartHost } from './part.js';
import type { FaceState } from './state.js';
import { checkOptions, checkSpeak } from './speech/arguments.js';
import { listened } from './speech/listen.js';
import { onAudio, onPageClock, type Playing, type SpeechHooks } from './speech/playing.js';
import { chooseVoice, listVoices, voiced } from './speech/voice.js';

export interface SpeechController extends Part {
  /** Grimace's speak, its arguments checked here. */
  speak(text: unknown, options: unknown): Promise<void>;
  playVisemes(timeline: unknown, options: unknown): Promise<void>;
  lipSyncAudio(source: unknown): Promise<void>;
  /** Ends the speech playing, if any: its promise resolves, the mouth closes. */
  stop(): void;
}

/** How long the mouth takes to close when speech ends or is stopped, in ms. */
export const CLOSE_MS = 150;
/** How long a cue's expression (an emoji's) takes to fade in, in seconds. */
export const CUE_FADE_SECONDS = 0.3;

export function createSpeechController(host: PartHost): SpeechController {
  const mouth = createMouth();
  let state: FaceState | null = null;
  let overlay: Overlay | null = null;
  const weights = new Float64Array(VISEMES.length);
  const closing = new Float64Array(VISEMES.length);
  /** The mouth closing: since when (ms; NaN: from the next frame; −1: not closing). */
  let closeAt = -1;
  let current: Playing | null = null;
  let dominant: Viseme = 'sil';
  let lastTime = 0;
  let suspended = false;
  /**
   * Counts the calls that start or stop speech: a speak() still waiting for the voices list is superseded by any later
   * one.
   */
  let calls = 0;

  function drive(now: number): boolean {
    const s = host.shown.state;
    if (s !== state) {
      state = s;
      overlay = overlayOf(s); // a new face: its overlay (shared with gaze and life), the same speech
    }
    let moving = false;
    const p = current;
    if (p) {
      const t = p.frame(now, weights);
      if (t < 0) end(p);
      else {
        while (p.next < p.cues.length && p.cues[p.next]!.time <= t) cue(p.cues[p.next++]!.emotions);
        lastTime = t;
        say(dominantOf(weights), t);
        moving = p.running();
      }
    }
    if (current === null && closeAt !== -1) {
      if (Number.isNaN(closeAt)) closeAt = now;
      const k = 1 - fadeProgress(now, closeAt, CLOSE_MS);
      for (let i = 0; i < weights.length; i++) weights[i] = closing[i]! * k;
      if (k > 0) moving = true;
      else closeAt = -1;
    }
    overlay!.setVisemes(weights);
    return moving;
  }

  /** The grimace-viseme event, when the dominant viseme changes. */
  function say(viseme: Viseme, time: number): void {
    if (viseme === dominant) return;
    dominant = viseme;
    host.emit('grimace-viseme', { viseme, time });
  }

  /** An emoji's expression (only the names this face knows). */
  function cue(emotions: string): void {
    const face = host.shown.state.face;
    const set = parseEmotions(emotions);
    for (const name of Object.keys(set)) if (!isKnownName(face, name)) delete set[name];
    host.api.setEmotion(set, CUE_FADE_SECONDS);
  }

  /** Starts `p`, ending the speech before it. */
  function begin(p: Playing): void {
    if (current) end(current);
    current = p;
    closeAt = -1;
    if (p.started) host.emit('grimace-speechstart', { source: p.kind });
    p.suspend(suspended);
    host.wake();
  }

  /** A voice (or its silent stand-in) has started: speechstart, and frames. */
  function started(p: Playing): void {
    if (p.started || current !== p) return;
    p.started = true;
    host.emit('grimace-speechstart', { source: p.kind });
    host.wake();
  }

  /** Ends `p` if it is playing: it lets go, the mouth closes smoothly, speechend, its promise resolves. */
  function end(p: Playing): void {
    if (current !== p) return;
    current = null;
    p.release();
    closing.set(weights);
    closeAt = Number.NaN;
    host.wake();
    say('sil', lastTime);
    if (p.started) host.emit('grimace-speechend', { source: p.kind });
    p.done();
  }

  /** A promise and the Playing made with its resolver. */
  const hooks: SpeechHooks = { mouth, wake: () => host.wake(), started, end, playing: (p) => current === p };

  function play(make: (done: () => void) => Playing): Promise<void> {
    return new Promise<void>((resolve) => begin(make(resolve)));
  }

  return {
    drive,
    async speak(text, options) {
      const { voice, rate } = checkSpeak(text, options);
      const plan = planSpeech(text as string, { rate });
      const synth = typeof speechSynthesis === 'object' && speechSynthesis !== null ? speechSynthesis : null;
      const ticket = ++calls;
      const voices = synth ? await listVoices(synth) : [];
      if (ticket !== calls) return; // stopped, or another speech began, while the voices were listed
      if (!synth || voices.length === 0)
        return play((done) => onPageClock(mouth, plan.timeline, 'silent', done, plan.cues));
      return play((done) => voiced(hooks, plan, synth, chooseVoice(voices, voice), rate, done));
    },
    async playVisemes(timeline, options) {
      const WHO = 'playVisemes(timeline, options)';
      const o = checkOptions(WHO, options, ['audio']) as { audio?: unknown };
      if (o.audio !== undefined && !(typeof HTMLMediaElement === 'function' && o.audio instanceof HTMLMediaElement))
        fail(WHO, 'options.audio', 'an HTMLMediaElement (an <audio> or <video>)', o.audio);
      const read = readTimeline(timeline, WHO);
      calls++;
      const audio = o.audio as HTMLMediaElement | undefined;
      return play((done) => (audio ? onAudio(hooks, read, audio, done) : onPageClock(mouth, read, 'timeline', done)));
    },
    async lipSyncAudio(source) {
      if (source === false) {
        if (current?.kind === 'audio') {
          calls++;
          end(current);
        }
        return;
      }
      const isMedia = typeof HTMLMediaElement === 'function' && source instanceof HTMLMediaElement;
      const isStream = typeof MediaStream === 'function' && source instanceof MediaStream;
      if (!isMedia && !isStream)
        fail('lipSyncAudio(source)', 'source', 'an HTMLMediaElement, a MediaStream or false', source);
      if (typeof AudioContext !== 'function')
        throw new TypeError('lipSyncAudio(source): this browser has no Web Audio (AudioContext)');
      // Resolves once the mouth follows the sound; the speech itself ends with false or stopSpeaking().
      const p = listened(hooks, source as HTMLMediaElement | MediaStream, () => {});
      calls++;
      begin(p);
    },
    stop() {
      calls++;
      if (current) end(current);
    },
    suspend(on) {
      if (on === suspended) return; // Grimace says so before every call, too
      suspended = on;
      current?.suspend(on);
    },
    destroy() {
      calls++;
      if (current) end(current);
    },
  };
}

/** The weight that leads ('sil' when the mouth is all but shut). */
function dominantOf(w: Float64Array): Viseme {
  let best = 0;
  for (let i = 1; i < w.length; i++) if (w[i]! > w[best]!) best = i;
  return w[best]! < 0.05 ? 'sil' : VISEMES[best]!;
}
