// Many faces on one canvas: createCrowd(canvas) draws any number of faces, each in a box of
// its own, with the canvas renderer and its shared frame cache, in the page's one animation
// loop. Each face has the emotion API of Grimace (setEmotion with fades, setMood,
// setExaggeration, getEmotion) and an `emotionset` event, and life and gaze of its own
// (setLife, lookAt, a `blink` event), which pause while the canvas is off screen or the page
// hidden, and speech (playVisemes: a timeline played on the crowd's clock); the canvas has role="img" and a label that says how many faces it shows (a page can
// give its own).
import { getDefaultFace } from '../faces/default-face.js';
import { checkExaggeration } from '../core/check.js';
import { moodForFace } from '../core/mood.js';
import type { EmotionSet, Face } from '../core/types.js';
import { type CanvasBox, type CanvasRenderer, createCanvasRenderer } from '../render/canvas.js';
import { fail } from '../core/check.js';
import { FrameCache, sharedFrameCache } from '../render/frame-cache.js';
import { clearToBox, displayRatio } from '../element/canvas-box.js';
import { cssTheme } from '../element/css-theme.js';
import { fadeMs } from '../element/fade.js';
import { FaceState } from '../element/state.js';
import { sharedTicker, type TickerClient } from '../element/ticker.js';
import type { LifeSettings } from '../life/life.js';
import type { LifeOptions, TimelineInput } from '../element/grimace-types.js';
import { FOLLOW_MS, checkLife, lifeSettings, readLookAt } from '../element/life-controller.js';
import type { PagePoint } from '../element/grimace-types.js';
import { eyeLine, eyesIn, gazeTowards } from '../core/gaze.js';
import { faceBoundsOf } from '../render/scene.js';
import { CrowdLife, type LifeCall, applyLifeCall } from './crowd-life.js';
import { MOVING, REPAINT, type StepEvents, drawFace, stepFace } from './crowd-loop.js';
import { type SpeechCall, toEpoch } from './crowd-speech.js';
import { readTimeline } from '../speech/timeline.js';

/** Options of `crowd.add`: the face, what it shows first, its box in the canvas, and its colours. */
export interface CrowdFaceOptions {
  /** The face (default: the built-in face). */
  readonly face?: Face;
  readonly emotions?: EmotionSet;
  readonly exaggeration?: number;
  /** Where in the canvas, in CSS pixels: the face is fitted into this box, centred. */
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  /** Colours for this face's themable slots; others come from the canvas's CSS (--grimace-*). */
  readonly theme?: Readonly<Record<string, string>>;
}

/** Options of a crowd face's `playVisemes`. */
export interface CrowdSpeechOptions {
  /** Holds the mouth at this time of the timeline (seconds, as the cues' times) instead of playing it. */
  readonly at?: number;
}

/**
 * One face of a crowd: Grimace's emotion methods, its box, life and gaze, speech, an
 * `emotionset` event when a fade arrives, a `grimace-blink` event when a blink of its life
 * begins, and `grimace-speechstart` and `grimace-speechend` around each timeline it plays
 * (`detail.source`: 'timeline', as the element's).
 */
export interface CrowdFace extends EventTarget {
  readonly face: Face;
  readonly box: CanvasBox;
  setEmotion(set: EmotionSet, fadeTime?: number): void;
  getEmotion(): Record<string, number>;
  setMood(valence: number, arousal: number, fadeTime?: number): void;
  setExaggeration(exaggeration: number, fadeTime?: number): void;
  /**
   * Idle life on top of what the face shows, with Grimace's options: blinks, small gaze shifts
   * and breathing, each on unless set false, repeatable for a seed (default: the face's own, so
   * faces do not blink together), held at `at` ms if given; false ends it. Its clock runs only
   * while the crowd is on screen and the page shown; under prefers-reduced-motion, slower blinks only.
   */
  setLife(options?: LifeOptions | false): void;
  /** The life set (with its seed), or false. */
  readonly life: LifeSettings | false;
  /**
   * Plays a viseme timeline on the crowd's clock, from now: a plain `[{ time, viseme }]` list
   * (seconds), Azure Speech viseme events or Amazon Polly speech marks (docs/speech.md), drawn
   * on top of the expression; with `at`, holds the mouth at that time. Resolves when the
   * timeline has played and the mouth closed, or when it is stopped or replaced (or the face
   * removed, the crowd destroyed). A bad timeline rejects (a TypeError or RangeError naming
   * the entry) and changes nothing.
   */
  playVisemes(timeline: TimelineInput, options?: CrowdSpeechOptions): Promise<void>;
  /** Ends the timeline playing (its promise resolves); the mouth shows the expression again. */
  stopSpeaking(): void;
  /** Whether a timeline is playing (or held). */
  readonly speaking: boolean;
  /** Turns the eyes: x from −1 (the page's left) to 1, y from −1 (down) to 1, fading over fadeTime seconds. */
  lookAt(x: number, y: number, fadeTime?: number): void;
  /**
   * Turns the eyes towards a point of the page (client coordinates, like a PointerEvent's
   * clientX and clientY), from where this face's eyes are drawn, by Grimace's rule; or, with
   * 'pointer', follows the pointer over the page until the next lookAt. A string is also read
   * as the `gaze` attribute is ("0.3 -0.2").
   */
  lookAt(point: PagePoint | 'pointer' | string, fadeTime?: number): void;
  /** Where the eyes are turned to, or fading to (lookAt's direction; life's small shifts come on top). */
  readonly gaze: readonly [number, number];
  /** Moves or resizes the face's box (CSS pixels). */
  setBox(box: CanvasBox): void;
  /** Takes the face out of the crowd. */
  remove(): void;
}

/** Options of `createCrowd` (and of `createWorkerCrowd`). */
export interface CrowdOptions {
  /** The frame cache (default: the page's shared one); false: none. */
  readonly cache?: FrameCache | false;
  /** Device pixels per CSS pixel (default: the display's, followed when it changes). */
  readonly pixelRatio?: number;
}

/** What `crowd.stats` counts: repaints of the canvas, and faces drawn from the frame cache or in full. */
export interface CrowdStats {
  /** Canvas repaints so far. */
  readonly frames: number;
  /** Faces drawn from the frame cache, and drawn in full. */
  readonly cached: number;
  readonly drawn: number;
}

/** Many faces on one canvas, made by `createCrowd`, drawn in the page's one animation loop. */
export interface Crowd {
  readonly canvas: HTMLCanvasElement;
  readonly faces: readonly CrowdFace[];
  add(options: CrowdFaceOptions): CrowdFace;
  /** Reads the canvas's CSS colours (--grimace-*) again and repaints. */
  refreshTheme(): void;
  readonly stats: CrowdStats;
  /** Stops drawing, empties the crowd and releases the canvas. */
  destroy(): void;
}

/** The most device pixels per CSS pixel a crowd draws at, as capture allows. */
export const MAX_CROWD_PIXEL_RATIO = 8;

/**
 * A crowd's options that decide its canvases, checked at the call: `pixelRatio` a number above 0
 * and at most 8, or undefined (the display's); `cache` a FrameCache, false, or undefined.
 */
export function checkCrowdOptions(fn: string, options: CrowdOptions): void {
  if (typeof options !== 'object' || options === null) fail(fn, 'options', 'an object', options);
  const { pixelRatio, cache } = options as { pixelRatio?: unknown; cache?: unknown };
  if (pixelRatio !== undefined && !(typeof pixelRatio === 'number' && pixelRatio > 0 && pixelRatio <= MAX_CROWD_PIXEL_RATIO)) {
    fail(fn, 'pixelRatio', `a number above 0 and at most ${MAX_CROWD_PIXEL_RATIO} (device pixels per CSS pixel)`, pixelRatio);
  }
  if (cache !== undefined && cache !== false && !(cache instanceof FrameCache)) fail(fn, 'cache', 'a FrameCache (new FrameCache(maxBytes)), or false for none', cache);
}

export function checkBox(fn: string, box: CanvasBox): CanvasBox {
  if (typeof box !== 'object' || box === null) throw new TypeError(`${fn}: the box must be an object { x, y, width, height }`);
  for (const k of ['x', 'y', 'width', 'height'] as const) {
    const v = box[k];
    if (typeof v !== 'number' || !Number.isFinite(v) || ((k === 'width' || k === 'height') && !(v > 0))) {
      throw new TypeError(`${fn}: ${k} must be a finite number${k === 'width' || k === 'height' ? ' above 0' : ''}; got ${String(v)}`);
    }
  }
  return { x: box.x, y: box.y, width: box.width, height: box.height };
}

/**
 * Gives a crowd's `host` role="img" (unless it has a role) and returns what labels it with the
 * count of its faces (unless the page gave it a label of its own).
 */
export function countLabel(host: Element): (count: number) => void {
  const own = host.hasAttribute('aria-label');
  if (!host.hasAttribute('role')) host.setAttribute('role', 'img');
  return (count) => {
    if (!own) host.setAttribute('aria-label', count === 1 ? '1 face' : `${count} faces`);
  };
}

/** A crowd face's colours: its host's --grimace-* CSS (once the host is in a page), then its own. */
export function crowdTheme(host: Element, face: Face, own: Readonly<Record<string, string>> | undefined): Record<string, string> {
  return { ...(host.isConnected ? cssTheme(host, face) : {}), ...own };
}

/** The box, face and state of a face given to crowd.add (checked: a TypeError names what is wrong). */
export function newCrowdFace(o: CrowdFaceOptions): { box: CanvasBox; face: Face; state: FaceState; life: CrowdLife } {
  if (typeof o !== 'object' || o === null) throw new TypeError('crowd.add(options): options must be an object with x, y, width and height');
  const box = checkBox('crowd.add(options)', o);
  const face = o.face ?? getDefaultFace();
  const state = new FaceState(face, o.emotions ?? {}, o.exaggeration ?? 1);
  checkExaggeration('new Grimace(container, options)', o.exaggeration ?? 1, 'options.exaggeration');
  return { box, face, state, life: new CrowdLife(state) };
}

/** A change of a crowd face's state, as made (a worker crowd makes it again in its worker). */
export type CrowdCall =
  | { readonly kind: 'emotion'; readonly set: Readonly<Record<string, number>>; readonly fadeMs: number }
  | { readonly kind: 'exaggeration'; readonly value: number; readonly fadeMs: number }
  | LifeCall
  | SpeechCall;

/** The default seed of a crowd's n-th face. */
export const faceSeed = (n: number): string => `crowd face ${n}`;

/** What a crowd does when one of its faces changes, moves or leaves, and where it is on the page. */
export interface CrowdFaceHooks {
  changed(call: CrowdCall): void;
  moved(box: CanvasBox): void;
  removed(): void;
  /** Where the crowd's (0, 0) is on the page now, in client coordinates (its boxes are drawn from there). */
  origin(): { readonly x: number; readonly y: number };
  /** The face follows the pointer (`aim` is called with each pointer position) or no longer does. */
  follow(aim: (px: number, py: number) => void, on: boolean): void;
}

/** Where an element's content starts on the page: inside its border (a crowd's boxes are drawn from there). */
export function contentOrigin(el: Element): { x: number; y: number } {
  const r = el.getBoundingClientRect();
  return { x: r.left + el.clientLeft, y: r.top + el.clientTop };
}

/**
 * The faces of one crowd that follow the pointer: one pointermove listener on `doc`, there only
 * while some face follows. Returns what adds or takes away a face's aim, and what ends it all.
 */
export function pointerFollowers(doc: Document): { follow(aim: (px: number, py: number) => void, on: boolean): void; destroy(): void } {
  const aims = new Set<(px: number, py: number) => void>();
  let ended = false;
  const onMove = (e: PointerEvent): void => { for (const aim of aims) aim(e.clientX, e.clientY); };
  const listen = (): void => doc[aims.size > 0 ? 'addEventListener' : 'removeEventListener']('pointermove', onMove as EventListener);
  return {
    follow(aim, on) {
      if (on && !ended) aims.add(aim);
      else aims.delete(aim);
      listen();
    },
    destroy() {
      ended = true; // a face of a destroyed crowd follows nothing
      aims.clear();
      listen();
    },
  };
}

const bounds = new WeakMap<Face, ReturnType<typeof faceBoundsOf>>();

/** What ends a crowd face's timeline number `seq` when the thread that plays it says it has ended. */
const speechEnds = new WeakMap<EventTarget, (seq: number) => void>();

/** A crowd face's timeline `seq` has played (its promise resolves, `grimace-speechend`), unless another has replaced it. */
export function spoken(api: EventTarget, seq: number): void {
  speechEnds.get(api)?.(seq);
}

/** playVisemes's options, checked. */
function checkSpeechOptions(o: CrowdSpeechOptions): CrowdSpeechOptions {
  const fn = 'playVisemes(timeline, options)';
  if (o === null || typeof o !== 'object') fail(fn, 'options', 'an object like { at: 0.5 }', o);
  for (const k of Object.keys(o)) if (k !== 'at') fail(fn, `options.${k}`, 'at (a crowd face plays no audio)', k);
  if (o.at !== undefined && !(typeof o.at === 'number' && o.at >= 0 && o.at < Infinity)) fail(fn, 'options.at', 'a time in seconds ≥ 0', o.at);
  return o;
}

/** A face's `grimace-blink` events, as Grimace's: one per blink begun, its time on the face's life clock (ms). */
export function blinked(api: EventTarget, times: readonly number[]): void {
  for (const time of times) api.dispatchEvent(new CustomEvent('grimace-blink', { detail: { time } }));
}

const REDUCED = '(prefers-reduced-motion: reduce)';
const reducedMotion = (): boolean => typeof matchMedia === 'function' && matchMedia(REDUCED).matches;

/** The life call for setLife's checked options (false: off), the engine's settings as reduced motion has them now. */
const lifeCall = (options: LifeOptions | false, seed: string, from?: number): LifeCall => options === false ? { kind: 'life', settings: false }
  : { kind: 'life', settings: lifeSettings(options, seed, reducedMotion()), ...(options.at === undefined ? { from } : { at: options.at }) };

/** Calls `onChange` when prefers-reduced-motion changes; returns what stops watching. */
export function watchMotion(onChange: () => void): () => void {
  if (typeof matchMedia !== 'function') return () => {};
  const query = matchMedia(REDUCED);
  query.addEventListener('change', onChange);
  return () => query.removeEventListener('change', onChange);
}

/**
 * Watches whether `el` is shown: on screen (an IntersectionObserver) in a page that is not
 * hidden. Calls `onChange` when that changes (at once if the page is hidden now); returns
 * what stops watching.
 */
export function watchShown(el: Element, onChange: (shown: boolean) => void): () => void {
  const doc = el.ownerDocument;
  let onScreen = true, shown = true;
  const update = (): void => {
    const now = onScreen && doc.visibilityState !== 'hidden';
    if (now === shown) return;
    shown = now;
    onChange(shown);
  };
  const io = typeof IntersectionObserver === 'function'
    ? new IntersectionObserver((entries) => {
      onScreen = entries[entries.length - 1]!.isIntersecting;
      update();
    })
    : null;
  io?.observe(el);
  doc.addEventListener('visibilitychange', update);
  update();
  return () => {
    io?.disconnect();
    doc.removeEventListener('visibilitychange', update);
  };
}

/** A crowd face's API over its state and life (the same for every kind of crowd); `hooks` tell the crowd. */
export function crowdFace(face: Face, state: FaceState, life: CrowdLife, seed: string, box: CanvasBox, hooks: CrowdFaceHooks): CrowdFace {
  const events = new EventTarget();
  const arrive = (progress: 'arrived' | 'fading', call: CrowdCall): void => {
    hooks.changed(call);
    if (progress === 'arrived') events.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: state.getEmotion() } }));
  };
  let removed = false;
  let options: LifeOptions | false = false;
  /** The direction from this face's eyes, where its box is drawn now, to a page point (core/gaze.ts's rule). */
  const towards = (px: number, py: number): [number, number] => {
    let b = bounds.get(face);
    if (!b) bounds.set(face, (b = faceBoundsOf(face)));
    const o = hooks.origin();
    return gazeTowards(eyesIn(b, { left: o.x + box.x, top: o.y + box.y, width: box.width, height: box.height }, eyeLine(face, state.frame)), px, py);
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
        speak({ kind: 'speech', seq: ++speeches, timeline, epoch: toEpoch(performance.now()), ...(at === undefined ? {} : { at }) });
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

/** A crowd drawn on `canvas` (its CSS size is the drawing's size; the pixels follow it). */
export function createCrowd(canvas: HTMLCanvasElement, options: CrowdOptions = {}): Crowd {
  if (!canvas || typeof canvas.getContext !== 'function') throw new TypeError('createCrowd(canvas, options): canvas must be a <canvas> element');
  checkCrowdOptions('createCrowd(canvas, options)', options);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('createCrowd: no 2D canvas context');
  const cache = options.cache ?? sharedFrameCache;
  const members: Member[] = [];
  let dirty = true;
  let destroyed = false, paused = false;
  const counts = { frames: 0, cached: 0, drawn: 0 };
  let added = 0;
  const ratio = (): number => options.pixelRatio ?? displayRatio(canvas);
  const labelCount = countLabel(canvas);
  const label = (): void => labelCount(members.length);

  interface Member {
    readonly api: CrowdFace;
    readonly state: FaceState;
    readonly life: CrowdLife;
    readonly renderer: CanvasRenderer;
    box: CanvasBox;
    readonly theme: Readonly<Record<string, string>> | undefined;
    /** Its picture is new this frame (a fade's step, or its life moved): drawn without the frame cache. */
    moved: boolean;
  }

  const events: StepEvents<Member> = {
    blinked: (m, times) => blinked(m.api, times),
    spoken: (m, seq) => spoken(m.api, seq),
    arrived: (m) => m.api.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: m.state.getEmotion() } })),
  };
  const client: TickerClient = {
    tick: (now) => {
      if (destroyed) return false;
      let flags = 0;
      const pr = ratio();
      for (const m of members) flags |= stepFace(m, now, pr, events);
      const painted = dirty || (flags & REPAINT) !== 0;
      if (painted) paint();
      // After a repaint, one more frame in the loop: a face set without a fade in the next
      // frame (by a requestAnimationFrame callback that runs before this loop) is painted in
      // that frame, not one frame later (leaving and re-joining the loop painted every other frame).
      return painted || (flags & MOVING) !== 0 || members.some((m) => m.state.isFading || m.life.moving);
    },
  };
  const wake = (): void => {
    dirty = true;
    if (!destroyed) sharedTicker().add(client);
  };

  function paint(): void {
    dirty = false;
    const pr = ratio();
    clearToBox(canvas, pr);
    counts.frames++;
    for (const m of members) drawFace(ctx!, m.renderer, m, m.box, pr, counts);
  }

  const resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => wake()) : null;
  resize?.observe(canvas);
  const unmotion = watchMotion(() => { for (const m of members) m.life.remotion(); });
  const followers = pointerFollowers(canvas.ownerDocument);
  // Life pauses off screen and in a hidden page (its clocks stop; the crowd leaves the loop).
  const unwatch = watchShown(canvas, (shown) => {
    paused = !shown;
    const now = performance.now();
    for (const m of members) m.life.setPaused(paused, now);
    wake();
  });

  const crowd: Crowd = {
    canvas,
    get faces() {
      return members.map((m) => m.api);
    },
    add(o) {
      if (destroyed) throw new Error('crowd.add: the crowd was destroyed');
      const { box, face, state, life } = newCrowdFace(o);
      life.setPaused(paused, performance.now());
      const renderer = createCanvasRenderer(face, { cache, theme: crowdTheme(canvas, face, o.theme), onChange: wake, onWarning: (m) => console.warn(`grimace-face crowd: ${m}`) });
      const api = crowdFace(face, state, life, faceSeed(++added), box, {
        changed: () => wake(),
        moved(next) {
          member.box = next;
          wake();
        },
        origin: () => contentOrigin(canvas),
        follow: followers.follow,
        removed() {
          const i = members.indexOf(member);
          if (i < 0) return;
          members.splice(i, 1);
          renderer.destroy();
          label();
          wake();
        },
      });
      const member: Member = { api, state, life, renderer, box, theme: o.theme, moved: false };
      members.push(member);
      label();
      wake();
      return api;
    },
    refreshTheme() {
      for (const m of members) m.renderer.setTheme(crowdTheme(canvas, m.state.face, m.theme));
      wake();
    },
    get stats() {
      return { ...counts };
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      for (const m of members) m.api.stopSpeaking(); // their timelines' promises resolve
      sharedTicker().remove(client);
      resize?.disconnect();
      unwatch();
      unmotion();
      followers.destroy();
      for (const m of members) m.renderer.destroy();
      members.length = 0;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, canvas.width, canvas.height);
    },
  };
  return crowd;
}
