// A crowd's face (crowd.add's): its options checked, and its API over its state and life,
// the same for every kind of crowd; the crowd hears of each change through CrowdFaceHooks.
import { getDefaultFace } from '../faces/default-face.js';
import { checkExaggeration } from '../core/check.js';
import { moodForFace } from '../core/mood.js';
import type { EmotionSet, Face } from '../core/types.js';
import type { CanvasBox } from '../render/canvas.js';
import { fail } from '../core/check.js';
import { fadeMs } from '../element/fade.js';
import { FaceState } from '../element/state.js';
import type { LifeOptions } from '../element/grimace-types.js';
import { FOLLOW_MS, checkLife, lifeSettings, readLookAt } from '../element/life/options.js';
import { eyeLine, eyesIn, gazeTowards } from '../core/gaze.js';
import { faceBoundsOf } from '../render/scene.js';
import { CrowdLife, type LifeCall, applyLifeCall } from './crowd-life.js';
import { type SpeechCall, toEpoch } from './crowd-speech.js';
import { readTimeline } from '../speech/timeline.js';
import type { CrowdCall, CrowdFace, CrowdFaceHooks, CrowdFaceOptions, CrowdSpeechOptions } from './crowd-types.js';
import { reducedMotion } from './crowd-page.js';

export function checkBox(fn: string, box: CanvasBox): CanvasBox {
  if (typeof box !== 'object' || box === null)
    throw new TypeError(`${fn}: the box must be an object { x, y, width, height }`);
  for (const k of ['x', 'y', 'width', 'height'] as const) {
    const v = box[k];
    if (typeof v !== 'number' || !Number.isFinite(v) || ((k === 'width' || k === 'height') && !(v > 0))) {
      throw new TypeError(
        `${fn}: ${k} must be a finite number${k === 'width' || k === 'height' ? ' above 0' : ''}; got ${String(v)}`,
      );
    }
  }
  return { x: box.x, y: box.y, width: box.width, height: box.height };
}

/** The box, face and state of a face given to crowd.add (checked: a TypeError names what is wrong). */
export function newCrowdFace(o: CrowdFaceOptions): { box: CanvasBox; face: Face; state: FaceState; life: CrowdLife } {
  if (typeof o !== 'object' || o === null)
    throw new TypeError('crowd.add(options): options must be an object with x, y, width and height');
  const box = checkBox('crowd.add(options)', o);
  const face = o.face ?? getDefaultFace();
  const state = new FaceState(face, o.emotions ?? {}, o.exaggeration ?? 1);
  checkExaggeration('new Grimace(container, options)', o.exaggeration ?? 1, 'options.exaggeration');
  return { box, face, state, life: new CrowdLife(state) };
}

/** The default seed of a crowd's n-th face. */
export const faceSeed = (n: number): string => `crowd face ${n}`;

const bounds = new WeakMap<Face, ReturnType<typeof faceBoundsOf>>();

/** What ends a crowd face's timeline number `seq` when the thread that plays it says it has ended. */
const speechEnds = new WeakMap<EventTarget, (seq: number) => void>();

/**
 * A crowd face's timeline `seq` has played (its promise resolves, `grimace-speechend`), unless another has replaced it.
 */
export function spoken(api: EventTarget, seq: number): void {
  speechEnds.get(api)?.(seq);
}

/** playVisemes's options, checked. */
function checkSpeechOptions(o: CrowdSpeechOptions): CrowdSpeechOptions {
  const fn = 'playVisemes(timeline, options)';
  if (o === null || typeof o !== 'object') fail(fn, 'options', 'an object like { at: 0.5 }', o);
  for (const k of Object.keys(o)) if (k !== 'at') fail(fn, `options.${k}`, 'at (a crowd face plays no audio)', k);
  if (o.at !== undefined && !(typeof o.at === 'number' && o.at >= 0 && o.at < Infinity))
    fail(fn, 'options.at', 'a time in seconds ≥ 0', o.at);
  return o;
}

/** A face's `grimace-blink` events, as Grimace's: one per blink begun, its time on the face's life clock (ms). */
export function blinked(api: EventTarget, times: readonly number[]): void {
  for (const time of times) api.dispatchEvent(new CustomEvent('grimace-blink', { detail: { time } }));
}

/** The life call for setLife's checked options (false: off), the engine's settings as reduced motion has them now. */
const lifeCall = (options: LifeOptions | false, seed: string, from?: number): LifeCall =>
  options === false
    ? { kind: 'life', settings: false }
    : {
        kind: 'life',
        settings: lifeSettings(options, seed, reducedMotion()),
        ...(options.at === undefined ? { from } : { at: options.at }),
      };

/** A crowd face's API over its state and life (the same for every kind of crowd); `hooks` tell the crowd. */
export function crowdFace(
  face: Face,
  state: FaceState,
  life: CrowdLife,
  seed: string,
  box: CanvasBox,
  hooks: CrowdFaceHooks,
): CrowdFace {
  const events = new EventTarget();
  const arrive = (progress: 'arrived' | 'fading', call: CrowdCall): void => {
    hooks.changed(call);
    if (progress === 'arrived')
      events.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: state.getEmotion() } }));
  };
  let removed = false;
  let options: LifeOptions | false = false;
  /** The direction from this face's eyes, where its box is drawn now, to a page point (core/gaze.ts's rule). */
  const towards = (px: number, py: number): [number, number] => {
    let b = bounds.get(face);
    if (!b) bounds.set(face, (b = faceBoundsOf(face)));
    const o = hooks.origin();
    return gazeTowards(
      eyesIn(
        b,
        { left: o.x + box.x, top: o.y + box.y, width: box.width, height: box.height },
        eyeLine(face, state.frame),
      ),
      px,
      py,
    );
  };
  const look = (x: number, y: number, ms: number): void => {
    const call: LifeCall = { kind: 'gaze', x, y, fadeMs: ms };
    applyLifeCall(life, call, performance.now());
    hooks.changed(call);
  };
  // Following the pointer: the eyes catch up in a short sweep, as the element's do; only a change is made (and sent).
  let following = false;
  const aim = (px: number, py: number): void => {
    const [x, y] = towards(px, py);
    const [tx, ty] = life.gaze;
    if (x !== tx || y !== ty) look(x, y, reducedMotion() ? 0 : FOLLOW_MS);
  };
  const follow = (on: boolean): void => {
    if (on === following || (on && removed)) return;
    following = on;
    hooks.follow(aim, on);
  };
  // The timelines played so far, and what resolves the one playing now.
  let speeches = 0;
  let ending: (() => void) | null = null;
  const endSpeech = (): void => {
    const resolve = ending;
    if (!resolve) return;
    ending = null;
    resolve();
    events.dispatchEvent(new CustomEvent('grimace-speechend', { detail: { source: 'timeline' } }));
  };
  const speak = (call: SpeechCall): void => {
    endSpeech();
    applyLifeCall(life, call, performance.now());
    hooks.changed(call);
  };
  speechEnds.set(events, (seq) => {
    if (seq !== speeches) return;
    life.speech?.done(seq);
    endSpeech();
  });
  // Reduced motion switched on or off: the same life, as that setting has it, its clock going on.
  life.remotion = () => {
    if (options === false || options.at !== undefined) return;
    const now = performance.now();
    const call = lifeCall(options, seed, life.elapsed(now));
    applyLifeCall(life, call, now);
    hooks.changed(call);
  };
  const api = Object.assign(events, {
    face,
    setEmotion(set: EmotionSet, fadeTime = 0) {
      const ms = fadeMs(fadeTime);
      arrive(state.setEmotion(set, ms, performance.now()), { kind: 'emotion', set: state.getEmotion(), fadeMs: ms });
    },
    getEmotion: () => state.getEmotion(),
    setMood(valence: number, arousal: number, fadeTime = 0) {
      api.setEmotion(moodForFace(face, valence, arousal), fadeTime);
    },
    setExaggeration(k: number, fadeTime = 0) {
      const ms = fadeMs(fadeTime);
      checkExaggeration('setExaggeration(exaggeration, fadeTime)', k, 'exaggeration');
      arrive(state.setExaggeration(k, ms, performance.now()), { kind: 'exaggeration', value: k, fadeMs: ms });
    },
    setLife(given: LifeOptions | false = {}) {
      options = given === false ? false : checkLife(given);
      const call = lifeCall(options, seed);
      applyLifeCall(life, call, performance.now());
      hooks.changed(call);
    },
    playVisemes(input: unknown, given: CrowdSpeechOptions = {}): Promise<void> {
      let timeline;
      try {
        const { at } = checkSpeechOptions(given);
        timeline = readTimeline(input, 'playVisemes(timeline)');
        speak({
          kind: 'speech',
          seq: ++speeches,
          timeline,
          epoch: toEpoch(performance.now()),
          ...(at === undefined ? {} : { at }),
        });
      } catch (e) {
        return Promise.reject(e);
      }
      if (timeline.length === 0) return Promise.resolve();
      events.dispatchEvent(new CustomEvent('grimace-speechstart', { detail: { source: 'timeline' } }));
      return new Promise<void>((resolve) => (ending = resolve));
    },
    stopSpeaking() {
      if (ending) speak({ kind: 'speech', seq: ++speeches, timeline: false });
    },
    lookAt(x: unknown, y?: unknown, fadeTime?: unknown) {
      const { gaze, ms } = readLookAt(x, y, fadeTime);
      follow(gaze === 'pointer');
      if (gaze === 'pointer') return;
      const [gx, gy] = Array.isArray(gaze) ? gaze : towards(gaze.x, gaze.y);
      look(gx, gy, ms);
    },
    setBox(next: CanvasBox) {
      box = checkBox('face.setBox(box)', next);
      hooks.moved(box);
    },
    remove() {
      if (removed) return;
      removed = true;
      endSpeech();
      follow(false);
      hooks.removed();
    },
  });
  // Getters as getters (Object.assign would copy their values once).
  return Object.defineProperties(api, {
    box: { get: () => box, enumerable: true },
    life: { get: () => life.settings, enumerable: true },
    gaze: { get: () => life.gaze, enumerable: true },
    speaking: { get: () => ending !== null, enumerable: true },
  }) as CrowdFace;
}
