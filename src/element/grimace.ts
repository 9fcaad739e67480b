// The Grimace API: a face drawn into a container, with the 2009 component's methods. A façade over its parts: what
// it shows (shown.ts: the state, the view, its placement and label), its place in the animation loop (frame-loop.ts),
// the parts loaded on first use (parts.ts: gaze and life, speech), the loader (loader.ts), the captures (captures.ts)
// and the typed events (events.ts). Nothing here runs at import time, so the module loads in Node.
import { checkExaggeration, fail } from '../core/check.js';
import { getDefaultFace } from '../faces/default-face.js';
import { getBuiltInFace, type BuiltInFaceName } from '../faces/built-in-faces.js';
import { createFace } from '../faces/create-face.js';
import type { Identity } from '../identity/apply.js';
import { toGeometry } from '../core/evaluate.js';
import { moodForFace } from '../core/mood.js';
import type { EmotionSet, Face, Geometry } from '../core/types.js';
import type { Bounds } from '../render/scene.js';
import { createCaptures, type Captures } from './captures.js';
import { asError, finiteNumber, oneOf } from './errors.js';
import { TypedEvents } from './events.js';
import { fadeMs } from './fade.js';
import { createFrameLoop, type FrameLoop } from './frame-loop.js';
import type {
  CaptureFormat,
  CaptureOptions,
  GrimaceApi,
  GrimaceEventMap,
  GrimaceOptions,
  LifeOptions,
  PagePoint,
  PlayVisemesOptions,
  RendererKind,
  SpeakOptions,
  TimelineInput,
} from './grimace-types.js';
import { createLoader, facedataLoad, madeLoad, type Got, type Loader } from './loader.js';
import { createParts, type Parts } from './parts.js';
import { checkScaleMode, placed, scaledBounds, shownScale, type ScaleMode } from './placement.js';
import { randomEmotion } from './random-emotion.js';
import { createShown, type Shown } from './shown.js';
import { carried, FaceState } from './state.js';

export type * from './grimace-types.js';
export { CAPTURE_TIMEOUT_MS } from './captures.js';
export { asError, isAbort } from './errors.js';

let instances = 0;

const DESTROYED = 'the face was destroyed';

/**
 * The 2009 component's API (GrimaceApi, with each member's doc) over any container: shows a face, sets its emotions
 * with fades, loads Facedata, captures pictures, and dispatches `loadcomplete`, `emotionset`, `capturecomplete` and
 * `error`. The `<grimace-face>` element is built on it.
 */
export class Grimace extends TypedEvents<GrimaceEventMap> implements GrimaceApi {
  readonly container: Element | ShadowRoot;
  readonly #options: GrimaceOptions;
  readonly #loader: Loader;
  readonly #captures: Captures;
  readonly #shown: Shown;
  readonly #parts: Parts;
  readonly #loop: FrameLoop;
  #destroyed = false;

  constructor(container: Element | ShadowRoot, options: GrimaceOptions = {}) {
    super(options.eventTarget ?? new EventTarget());
    if (!container || typeof (container as Node).appendChild !== 'function') {
      throw new TypeError('new Grimace(container): the container must be an element');
    }
    this.container = container;
    this.#options = options;
    const place = placed(checkScaleMode(options.scaleMode ?? 'showAll', 'scaleMode'));
    const k = options.exaggeration ?? 1;
    const state = new FaceState(options.face ?? getDefaultFace(), options.emotions ?? {}, k);
    checkExaggeration('new Grimace(container, options)', k, 'options.exaggeration');
    const id = `grimace${++instances}`;
    const shown = (this.#shown = createShown(container, options, state, place, id));
    const emit: typeof this.emit = (type, detail) => this.emit(type, detail);
    this.#loader = createLoader(options, emit);
    this.#captures = createCaptures(emit);
    const box = container instanceof Element ? container : (container as ShadowRoot).host;
    this.#parts = createParts({ shown, box, wake: () => this.#loop.wake(), emit, api: this }, id);
    this.#loop = createFrameLoop(shown, this.#parts, emit);
    if (options.renderer !== undefined && options.renderer !== 'svg') {
      this.setRenderer(options.renderer).catch((e: unknown) => emit('error', asError(e)));
    }
    // The first face has loaded too: said once listeners added in this task can hear it,
    // unless a load or another face has come first (that one says so when it is shown).
    queueMicrotask(() => {
      if (shown.state === state && !this.#loader.busy && !this.#destroyed)
        this.emit('loadcomplete', { face: state.face, urls: [] });
    });
  }

  get face(): Face {
    return this.#shown.state.face;
  }
  get emotionLabels(): readonly string[] {
    return this.face.emotions;
  }
  get emotions(): readonly string[] {
    return this.face.emotions;
  }
  get actions(): readonly string[] {
    return this.face.actions;
  }
  get expressions(): readonly string[] {
    return this.face.expressions;
  }

  get svg(): SVGSVGElement | null {
    return this.#shown.canvas ? null : (this.element as SVGSVGElement);
  }
  get element(): SVGSVGElement | HTMLCanvasElement {
    return this.#shown.view.element;
  }
  getRenderer(): RendererKind {
    return this.#shown.canvas ? 'canvas' : 'svg';
  }

  async setRenderer(kind: RendererKind): Promise<void> {
    oneOf('setRenderer', 'renderer', kind, 'svg', 'canvas');
    await this.#shown.setRenderer(kind, () => this.#destroyed || this.#swap(this.#shown.state));
  }

  refreshTheme(): void {
    this.#shown.view.refreshTheme();
  }

  loadFacedata(urls: string | readonly string[], urlPrefix?: string): Promise<Face> {
    return this.#load(facedataLoad(urls, urlPrefix, this.#options.fetch));
  }
  loadBuiltInFace(name: BuiltInFaceName): Promise<Face> {
    return this.#load(madeLoad(() => getBuiltInFace(name)));
  }
  loadIdentity(identity: Identity | string): Promise<Face> {
    return this.#load(madeLoad(() => createFace(identity)));
  }

  #load(get: (signal: AbortSignal) => Promise<Got>): Promise<Face> {
    const show = (face: Face): void => this.#swap(carried(this.#shown.state, face));
    return this.#loader.run(get, show, this.#destroyed && DESTROYED);
  }

  setFace(face: Face): void {
    const state = carried(this.#shown.state, face);
    const view = this.#shown.build(state);
    this.#loader.drop(this.#destroyed && DESTROYED);
    this.#swap(state, view);
    this.emit('loadcomplete', { face, urls: [] });
  }

  isReady(): boolean {
    return !this.#destroyed && !this.#loader.busy;
  }

  setEmotion(emotionSet: EmotionSet, fadeTime = 0): void {
    const ms = fadeMs(fadeTime);
    this.#loop.arrive(this.#shown.state.setEmotion(emotionSet, ms, performance.now()));
  }

  setMood(valence: number, arousal: number, fadeTime = 0): void {
    this.setEmotion(moodForFace(this.face, valence, arousal), fadeTime);
  }

  setExaggeration(exaggeration: number, fadeTime = 0): void {
    const ms = fadeMs(fadeTime);
    checkExaggeration('setExaggeration(exaggeration, fadeTime)', exaggeration, 'exaggeration');
    this.#loop.arrive(this.#shown.state.setExaggeration(exaggeration, ms, performance.now()));
  }

  // The parts check their arguments where their code is: a bad argument rejects.
  lookAt(x: number | PagePoint | string, y?: number, fadeTime?: number): Promise<void> {
    return this.#parts.life((c) => c.lookAt(x, y, fadeTime));
  }
  setLife(options: LifeOptions | false = {}): Promise<void> {
    return this.#parts.life((c) => c.setLife(options), options === false);
  }
  speak(text: string, options?: SpeakOptions): Promise<void> {
    return this.#parts.speech((c) => c.speak(text, options));
  }
  stopSpeaking(): void {
    void this.#parts.speech((c) => c.stop(), true);
  }
  playVisemes(timeline: TimelineInput, options?: PlayVisemesOptions): Promise<void> {
    return this.#parts.speech((c) => c.playVisemes(timeline, options));
  }
  lipSyncAudio(source: HTMLMediaElement | MediaStream | false): Promise<void> {
    return this.#parts.speech((c) => c.lipSyncAudio(source), source === false);
  }

  getExaggeration(): number {
    return this.#shown.state.exaggeration;
  }
  getEmotion(): Record<string, number> {
    return this.#shown.state.getEmotion();
  }
  getGeometry(): Geometry {
    return toGeometry(this.face, this.#shown.state.frame);
  }

  resetEmotion(fadeTime = 0): void {
    this.setEmotion({}, fadeTime);
  }

  setRandomEmotion(fadeTime = 0): Record<string, number> {
    const set = randomEmotion(this.face.emotions, this.#options.random ?? Math.random);
    this.setEmotion(set, fadeTime);
    return set;
  }

  draw(): void {
    this.#shown.layout();
    this.#shown.view.update(this.#shown.state.frame);
  }

  restart(): void {
    this.#swap(new FaceState(this.face, {}, this.getExaggeration()), undefined, true);
  }

  get debug(): boolean {
    return this.#shown.debug;
  }
  setDebug(on: boolean): void {
    this.#shown.view.setDebug((this.#shown.debug = !!on));
  }

  setScaleMode(mode: ScaleMode): void {
    this.#shown.layout({ mode: checkScaleMode(mode, 'setScaleMode') });
  }
  getScaleMode(): ScaleMode {
    return this.#shown.place.mode;
  }

  setScale(scale: number): void {
    if (!(finiteNumber('setScale', 'the scale', scale) > 0)) fail('setScale', 'the scale', '> 0', scale);
    this.#shown.layout({ scale, mode: 'noScale' });
  }
  getScale(): number {
    const el = this.element;
    return shownScale(this.#shown.place, this.#shown.view.bounds, () => {
      const box = { width: el.clientWidth, height: el.clientHeight };
      return box.width || box.height ? box : el.getBoundingClientRect();
    });
  }

  setMaxBounds(width: number, height: number): void {
    for (const [n, v] of Object.entries({ width, height })) {
      if (typeof v !== 'number' || !(v > 0)) fail('setMaxBounds', n, 'a number > 0 (or Infinity)', v);
    }
    this.#shown.layout({ maxWidth: width, maxHeight: height });
  }
  getMaxBounds(scaled = false): Bounds {
    const b = this.#shown.view.bounds;
    return scaled ? scaledBounds(b, this.getScale()) : { ...b };
  }

  setPosition(x: number, y: number): void {
    this.#shown.layout({ x: finiteNumber('setPosition', 'x', x), y: finiteNumber('setPosition', 'y', y) });
  }
  getPosition(): { x: number; y: number } {
    const { place } = this.#shown;
    return { x: place.x, y: place.y };
  }

  capture(format: CaptureFormat = 'png', options: CaptureOptions = {}): Promise<Blob> {
    return this.#captures.run(() => {
      const { state, debug } = this.#shown;
      const el = this.element;
      const box = el.getBoundingClientRect?.();
      const shown = box && box.width > 0 && box.height > 0 ? box : this.getMaxBounds(true);
      return { face: state.face, frame: state.frame, svg: el, debug, format, options, shown };
    }, this.#destroyed);
  }

  get animating(): boolean {
    return this.#loop.animating;
  }
  suspend(): void {
    this.#loop.suspend(true);
  }
  resume(): void {
    if (this.#destroyed) return;
    this.#shown.view.connected();
    this.#loop.suspend(false);
  }

  abort(why = 'aborted'): void {
    this.#loader.drop(why);
    this.#captures.abort(why);
  }

  destroy(): void {
    if (this.#destroyed) return;
    this.suspend();
    this.#destroyed = true;
    this.#parts.destroy();
    this.abort(DESTROYED);
    const { view } = this.#shown;
    view.destroy();
    view.element.remove();
  }

  updateLabel(): void {
    this.#shown.label();
  }

  /** Shows `state` in `view` (default: a new one), through the loop's rules. */
  #swap(state: FaceState, view = this.#shown.build(state), quiet?: boolean): void {
    if (this.#destroyed) view.destroy();
    else this.#loop.swap(state, view, quiet);
  }
}
