// Speech for one Grimace (and so one <grimace-face>): speak (the browser's speech synthesis, or
// the text's timeline played silently), playVisemes (a timeline on the page's clock or on an
// audio element's) and lipSyncAudio (Web Audio). One speech at a time; each frame it writes the
// 15 viseme weights into the state's overlay (shared with gaze and life), so the expression
// stays and getEmotion() never shows the mouth's shapes. Loaded on first use, not with the
// light entry; it takes frames only while the mouth moves (docs/speech.md).
import { describe, fail } from '../core/check.js';
import { isKnownName } from '../core/evaluate.js';
import { createAudioMouth } from '../speech/audio.js';
import { planSpeech, type SpeechPlan } from '../speech/english.js';
import { createMouth } from '../speech/mouth.js';
import { readTimeline, type Timeline } from '../speech/timeline.js';
import { VISEMES, type Viseme } from '../facedata/visemes.js';
import { parseEmotions } from './emotions-attr.js';
import { fadeProgress } from './fade.js';
import { overlayOf, type Overlay } from './overlay.js';
import type { Part, PartHost } from './part.js';
import type { FaceState } from './state.js';
import type { SpeechSource } from './grimace-types.js';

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
/** How long speak() waits for the browser's voices to be listed (Chrome lists them late), in ms. */
export const VOICES_WAIT_MS = 1000;
/** How long speak() waits for the voice to start; then the mouth plays the text silently, in ms. */
export const START_WAIT_MS = 3000;
/** A voice that has not ended after twice the planned duration and this long (ms) is given up: the promise resolves. */
export const END_SLACK_MS = 3000;
/** A frame gap longer than this (a stalled or hidden page) is not lived through by the page clock, in ms. */
const MAX_STEP_MS = 250;

/** A speech playing: its clock, its cues, what it holds. */
interface Playing {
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

  /** The page's clock for a speech, from its start: seconds shown, standing still while the face is suspended. */
  function pageClock(): { tick(now: number): number; pause(): void } {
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
  function onPageClock(timeline: Timeline, kind: SpeechSource, done: () => void, cues: Playing['cues'] = []): Playing {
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
  function onAudio(timeline: Timeline, audio: HTMLMediaElement, done: () => void): Playing {
    const wake = (): void => host.wake();
    const over = (): void => end(p);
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

  /**
   * The text spoken by `synth` (a voice from its list), the plan's timeline re-anchored at each
   * word the voice reaches (its boundary events' charIndex). A voice that fails or has not
   * started within START_WAIT_MS gives way to the timeline played silently; one that has not ended
   * END_SLACK_MS after twice the planned duration is given up.
   */
  function voiced(
    plan: SpeechPlan,
    synth: SpeechSynthesis,
    voice: SpeechSynthesisVoice | undefined,
    rate: number,
    done: () => void,
  ): Playing {
    const { words, timeline } = plan;
    const duration = Math.max(0, mouth.end(timeline)); // an empty timeline ends at −∞
    const u = new SpeechSynthesisUtterance(plan.spoken);
    u.rate = rate;
    if (voice) {
      u.voice = voice;
      u.lang = voice.lang;
    }
    // The clock: the plan's time `at` was reached at `since` (a performance.now() time; −1: not started).
    let at = 0,
      since = -1,
      hold = Infinity;
    let silent: Playing | null = null;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const guard = (): void => {
      clearTimeout(timer);
      timer = setTimeout(
        () => (since < 0 ? fallBack() : end(p)),
        since < 0 ? START_WAIT_MS : 2 * duration * 1000 + END_SLACK_MS,
      );
    };
    const fallBack = (): void => {
      if (current !== p) return;
      u.onstart = u.onboundary = u.onend = u.onerror = null;
      synth.cancel();
      clearTimeout(timer);
      silent = onPageClock(timeline, 'silent', done);
      p.kind = 'silent';
      started(p);
    };
    u.onstart = () => {
      if (since >= 0) return;
      since = performance.now();
      guard();
      started(p);
    };
    u.onboundary = (e) => {
      // The word the voice has reached: the last one starting at or before its charIndex.
      let i = -1;
      while (i + 1 < words.length && words[i + 1]!.charIndex <= e.charIndex) i++;
      if (i < 0) return;
      at = words[i]!.start;
      hold = i + 1 < words.length ? words[i + 1]!.start : Infinity; // the next word waits for its boundary
      since = performance.now();
      host.wake();
    };
    let over = false; // the voice ended by itself: nothing to cancel
    u.onend = () => {
      over = true;
      end(p);
    };
    // An error before the start (Chrome's "not-allowed" without a user gesture) is no voice: the mouth says it
    // silently.
    u.onerror = () => {
      over = true;
      if (since < 0) fallBack();
      else end(p);
    };
    const p: Playing = {
      kind: 'voice',
      started: false,
      cues: plan.cues,
      next: 0,
      done,
      frame(now, out) {
        if (silent) return silent.frame(now, out);
        if (since < 0) {
          out.fill(0);
          return 0;
        }
        const t = Math.min(at + Math.max(now - since, 0) / 1000, hold, duration);
        mouth.sample(timeline, t, out);
        return t;
      },
      running: () => silent !== null || since >= 0,
      suspend(on) {
        if (silent) return silent.suspend(on);
        // The voice pauses with the face (its element left the page), and so does its guard.
        if (on) {
          clearTimeout(timer);
          synth.pause();
        } else {
          synth.resume();
          guard();
        }
      },
      release() {
        clearTimeout(timer);
        if (silent) return;
        u.onstart = u.onboundary = u.onend = u.onerror = null;
        if (!over) synth.cancel();
      },
    };
    synth.speak(u);
    guard();
    return p;
  }

  /** Audio through Web Audio into the audio mouth: loudness and spectrum, per frame. */
  function listened(source: HTMLMediaElement | MediaStream, done: () => void): Playing {
    const ctx = (context ??= new AudioContext());
    void ctx.resume().catch(() => {});
    const media = source instanceof MediaStream ? null : source;
    const stream = media ? null : (source as MediaStream);
    let node: AudioNode;
    if (media) {
      // A media element is routed through one source node for good (the platform allows one):
      // it stays connected to the speakers after lip sync stops.
      node = mediaNodes.get(media) ?? ctx.createMediaElementSource(media);
      if (!mediaNodes.has(media)) {
        mediaNodes.set(media, node);
        node.connect(ctx.destination);
      }
    } else node = ctx.createMediaStreamSource(stream!); // not to the speakers: a microphone would echo
    const analyser = ctx.createAnalyser();
    analyser.fftSize = 1024;
    analyser.smoothingTimeConstant = 0; // the audio mouth smooths on its own
    node.connect(analyser);
    const spectrum = new Float32Array(analyser.frequencyBinCount);
    const audioMouth = createAudioMouth();
    const wake = (): void => host.wake();
    media?.addEventListener('play', wake);
    let last = -1,
      time = 0;
    return {
      kind: 'audio',
      started: true,
      cues: [],
      next: 0,
      done,
      frame(now, out) {
        if (stream && !stream.active) return -1; // every track has ended: so has the speech
        const dt = last < 0 ? 0 : Math.min(Math.max(now - last, 0), MAX_STEP_MS) / 1000;
        last = now;
        time += dt;
        analyser.getFloatFrequencyData(spectrum);
        audioMouth.update(spectrum, ctx.sampleRate, dt, out);
        return time;
      },
      running: () => !media?.paused,
      suspend: () => void (last = -1),
      release() {
        media?.removeEventListener('play', wake);
        if (media) node.disconnect(analyser);
        else node.disconnect();
      },
    };
  }

  /** A promise and the Playing made with its resolver. */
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
      if (!synth || voices.length === 0) return play((done) => onPageClock(plan.timeline, 'silent', done, plan.cues));
      return play((done) => voiced(plan, synth, chooseVoice(voices, voice), rate, done));
    },
    async playVisemes(timeline, options) {
      const WHO = 'playVisemes(timeline, options)';
      const o = checkOptions(WHO, options, ['audio']) as { audio?: unknown };
      if (o.audio !== undefined && !(typeof HTMLMediaElement === 'function' && o.audio instanceof HTMLMediaElement))
        fail(WHO, 'options.audio', 'an HTMLMediaElement (an <audio> or <video>)', o.audio);
      const read = readTimeline(timeline, WHO);
      calls++;
      const audio = o.audio as HTMLMediaElement | undefined;
      return play((done) => (audio ? onAudio(read, audio, done) : onPageClock(read, 'timeline', done)));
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
      const p = listened(source as HTMLMediaElement | MediaStream, () => {});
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

/** One AudioContext for the page's lip sync, and each media element's one source node. */
let context: AudioContext | undefined;
const mediaNodes = new WeakMap<HTMLMediaElement, AudioNode>();

/** The weight that leads ('sil' when the mouth is all but shut). */
function dominantOf(w: Float64Array): Viseme {
  let best = 0;
  for (let i = 1; i < w.length; i++) if (w[i]! > w[best]!) best = i;
  return w[best]! < 0.05 ? 'sil' : VISEMES[best]!;
}

/** The browser's voices; Chrome lists them only after `voiceschanged`: waited for up to VOICES_WAIT_MS. */
function listVoices(synth: SpeechSynthesis): Promise<SpeechSynthesisVoice[]> {
  const now = synth.getVoices();
  if (now.length > 0 || typeof synth.addEventListener !== 'function') return Promise.resolve(now);
  return new Promise((resolve) => {
    const done = (): void => {
      clearTimeout(timer);
      synth.removeEventListener('voiceschanged', done);
      resolve(synth.getVoices());
    };
    const timer = setTimeout(done, VOICES_WAIT_MS);
    synth.addEventListener('voiceschanged', done);
  });
}

/**
 * The voice asked for: a voice of the list (or one like it, by name), a name, or a language ("en-GB", "en"); else the
 * default English voice, else the browser's.
 */
function chooseVoice(
  voices: readonly SpeechSynthesisVoice[],
  want: SpeechSynthesisVoice | string | undefined,
): SpeechSynthesisVoice | undefined {
  const name = typeof want === 'string' ? want.trim() : want?.name;
  const lang = (v: SpeechSynthesisVoice): string => v.lang.toLowerCase();
  const asked = name?.toLowerCase();
  return (
    (name !== undefined &&
      (voices.find((v) => v.name === name) ??
        voices.find((v) => lang(v) === asked) ??
        voices.find((v) => lang(v).startsWith(`${asked}-`)))) ||
    voices.find((v) => v.default && lang(v).startsWith('en')) ||
    voices.find((v) => lang(v).startsWith('en')) ||
    undefined
  );
}

function checkOptions(who: string, options: unknown, keys: readonly string[]): Record<string, unknown> {
  if (options === undefined) return {};
  if (options === null || typeof options !== 'object')
    fail(who, 'options', `an object with ${keys.join(', ')}`, options);
  for (const k of Object.keys(options))
    if (!keys.includes(k)) fail(who, `options.${k}`, `one of ${keys.join(', ')}`, k);
  return options as Record<string, unknown>;
}

/** speak()'s arguments, checked: a string, a voice (a SpeechSynthesisVoice or a name), a rate of 0.1 to 10. */
function checkSpeak(
  text: unknown,
  options: unknown,
): { voice: SpeechSynthesisVoice | string | undefined; rate: number } {
  const WHO = 'speak(text, options)';
  if (typeof text !== 'string') fail(WHO, 'text', 'a string', text);
  const { voice, rate = 1 } = checkOptions(WHO, options, ['voice', 'rate']);
  if (
    voice !== undefined &&
    typeof voice !== 'string' &&
    !(typeof voice === 'object' && voice !== null && typeof (voice as SpeechSynthesisVoice).name === 'string')
  ) {
    fail(WHO, 'options.voice', 'a voice of speechSynthesis.getVoices(), or its name or language', voice);
  }
  if (typeof rate !== 'number') fail(WHO, 'options.rate', 'a number from 0.1 to 10', rate);
  if (!(rate >= 0.1 && rate <= 10))
    throw new RangeError(`${WHO}: options.rate must be from 0.1 to 10; got ${describe(rate)}`);
  return { voice: voice as SpeechSynthesisVoice | string | undefined, rate };
}
