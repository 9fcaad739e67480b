// speak()'s voice: the browser's speech synthesis, the mouth following the words it reaches.
import type { SpeechPlan } from '../../speech/english.js';
import { onPageClock, type Playing, type SpeechHooks } from './playing.js';

/** How long speak() waits for the browser's voices to be listed (Chrome lists them late), in ms. */
export const VOICES_WAIT_MS = 1000;
/** How long speak() waits for the voice to start; then the mouth plays the text silently, in ms. */
export const START_WAIT_MS = 3000;
/** A voice that has not ended after twice the planned duration and this long (ms) is given up: the promise resolves. */
export const END_SLACK_MS = 3000;

/**
 * The text spoken by `synth` (a voice from its list), the plan's timeline re-anchored at each
 * word the voice reaches (its boundary events' charIndex). A voice that fails or has not
 * started within START_WAIT_MS gives way to the timeline played silently; one that has not ended
 * END_SLACK_MS after twice the planned duration is given up.
 */
export function voiced(
  hooks: SpeechHooks,
  plan: SpeechPlan,
  synth: SpeechSynthesis,
  voice: SpeechSynthesisVoice | undefined,
  rate: number,
  done: () => void,
): Playing {
  const { mouth } = hooks;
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
      () => (since < 0 ? fallBack() : hooks.end(p)),
      since < 0 ? START_WAIT_MS : 2 * duration * 1000 + END_SLACK_MS,
    );
  };
  const fallBack = (): void => {
    if (!hooks.playing(p)) return;
    u.onstart = u.onboundary = u.onend = u.onerror = null;
    synth.cancel();
    clearTimeout(timer);
    silent = onPageClock(mouth, timeline, 'silent', done);
    p.kind = 'silent';
    hooks.started(p);
  };
  u.onstart = () => {
    if (since >= 0) return;
    since = performance.now();
    guard();
    hooks.started(p);
  };
  u.onboundary = (e) => {
    // The word the voice has reached: the last one starting at or before its charIndex.
    let i = -1;
    while (i + 1 < words.length && words[i + 1]!.charIndex <= e.charIndex) i++;
    if (i < 0) return;
    at = words[i]!.start;
    hold = i + 1 < words.length ? words[i + 1]!.start : Infinity; // the next word waits for its boundary
    since = performance.now();
    hooks.wake();
  };
  let over = false; // the voice ended by itself: nothing to cancel
  u.onend = () => {
    over = true;
    hooks.end(p);
  };
  // An error before the start (Chrome's "not-allowed" without a user gesture) is no voice: the mouth says it
  // silently.
  u.onerror = () => {
    over = true;
    if (since < 0) fallBack();
    else hooks.end(p);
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

/** The browser's voices; Chrome lists them only after `voiceschanged`: waited for up to VOICES_WAIT_MS. */
export function listVoices(synth: SpeechSynthesis): Promise<SpeechSynthesisVoice[]> {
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
export function chooseVoice(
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
