// The Grimace API: a face drawn into a container, with the 2009 component's methods. A façade
// over its parts: the state (state.ts), the view (view-factory.ts), the placement
// (placement.ts), the label (label.ts), the loader (loader.ts), the captures (captures.ts) and
// the parts loaded on first use (part.ts: gaze and life, speech); it adds the shared animation
// loop and the events. Nothing here runs at import time, so the
// module loads in Node.
import { checkExaggeration, fail } from '../core/check.js';
import { compileFace } from '../core/compile.js';
import { getDefaultFace } from '../faces/default-face.js';
import { getBuiltInFace, type BuiltInFaceName } from '../faces/built-in-faces.js';
import { createFace } from '../faces/create-face.js';
import type { Identity } from '../identity/apply.js';
import { toGeometry } from '../core/evaluate.js';
import { moodForFace } from '../core/mood.js';
import type { EmotionSet, Face, Geometry } from '../core/types.js';
import type { Bounds } from '../render/scene.js';
import type { FaceView } from '../render/view.js';
import { createCaptures } from './captures.js';
import { asError, finiteNumber, oneOf } from './errors.js';
import { fadeMs } from './fade.js';
import type {
  CaptureFormat,
  CaptureOptions,
  GrimaceApi,
  GrimaceEventMap,
  GrimaceEventType,
  GrimaceOptions,
  LifeOptions,
  PagePoint,
  PlayVisemesOptions,
  RendererKind,
  SpeakOptions,
  TimelineInput,
} from './grimace-types.js';
import type { LifeController } from './life-controller.js';
import type { Part, PartHost } from './part.js';
import type { SpeechController } from './speech-controller.js';
import { writeLabel } from './label.js';
import { createLoader } from './loader.js';
import {
  checkScaleMode,
  placed,
  placementStyle,
  scaledBounds,
  shownScale,
  type Placement,
  type ScaleMode,
} from './placement.js';
import { randomEmotion } from './random-emotion.js';
import { carried, FaceState, type Progress } from './state.js';
import { sharedTicker, type TickerClient } from './ticker.js';
import { drawnView, loadCanvasViews, type CanvasViews } from './view-factory.js';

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
export class Grimace implements GrimaceApi {
  readonly container: Element | ShadowRoot;
  readonly #options: GrimaceOptions;
  readonly #events: EventTarget;
  readonly #loader = createLoader();
  readonly #captures = createCaptures();
  /** The aria-label written last: any other is the page's own. */
  #label: string | null = null;
  readonly #client: TickerClient = { tick: (now) => this.#tick(now) };
  readonly #idBase = `grimace${++instances}`;
  #builds = 0;
  #state: FaceState;
  #view: FaceView;
  /** The canvas view's module while the face is drawn on a canvas. */
  #canvas: CanvasViews | null = null;
  /** The renderer asked for last (setRenderer may still be loading it). */
  #wanted: RendererKind = 'svg';
  #place: Placement;
  #debug: boolean;
  #suspended = false;
  #destroyed = false;
  /**
   * Gaze and life (life-controller.ts), loaded by the first lookAt or setLife; speech (speech-controller.ts), by the
   * first speak, playVisemes or lipSyncAudio.
   */
  #life: Promise<LifeController> | undefined;
  #speech: Promise<SpeechController> | undefined;
  /** The parts loaded, driven each frame before the state steps. */
  readonly #parts: Part[] = [];

  constructor(container: Element | ShadowRoot, options: GrimaceOptions = {}) {
    if (!container || typeof (container as Node).appendChild !== 'function') {
      throw new TypeError('new Grimace(container): the container must be an element');
    }
    this.container = container;
    this.#options = options;
    this.#events = options.eventTarget ?? new EventTarget();
    this.#place = placed(checkScaleMode(options.scaleMode ?? 'showAll', 'scaleMode'));
    this.#debug = options.debug ?? false;
    const k = options.exaggeration ?? 1;
    this.#state = new FaceState(options.face ?? getDefaultFace(), options.emotions ?? {}, k);
    checkExaggeration('new Grimace(container, options)', k, 'options.exaggeration');
    this.#view = this.#build(this.#state);
    container.appendChild(this.#view.element);
    this.#updateLabel();
    if (options.renderer !== undefined && options.renderer !== 'svg') {
      this.setRenderer(options.renderer).catch((e: unknown) => this.#emit('error', asError(e)));
    }
    // The first face has loaded too: said once listeners added in this task can hear it,
    // unless a load or another face has come first (that one says so when it is shown).
    const first = this.#state;
    queueMicrotask(() => {
      if (this.#state === first && !this.#loader.busy && !this.#destroyed)
        this.#emit('loadcomplete', { face: first.face, urls: [] });
    });
  }

  get face(): Face {
    return this.#state.face;
  }

  get emotionLabels(): readonly string[] {
    return this.#state.face.emotions;
  }

  get emotions(): readonly string[] {
    return this.emotionLabels;
  }

  get actions(): readonly string[] {
    return this.#state.face.actions;
  }

  get expressions(): readonly string[] {
    return this.#state.face.expressions;
  }

  get svg(): SVGSVGElement | null {
    return this.#canvas ? null : (this.#view.element as SVGSVGElement);
  }

  get element(): SVGSVGElement | HTMLCanvasElement {
    return this.#view.element;
  }

  getRenderer(): RendererKind {
    return this.#canvas ? 'canvas' : 'svg';
  }

  async setRenderer(kind: RendererKind): Promise<void> {
    oneOf('setRenderer', 'renderer', kind, 'svg', 'canvas');
    this.#wanted = kind;
    if (kind === 'canvas' && !this.#canvas) {
      const module = await loadCanvasViews();
      if (this.#wanted !== 'canvas' || this.#destroyed) return;
      this.#canvas = module;
    } else if (kind === 'svg' && this.#canvas) {
      this.#canvas = null;
    } else return;
    this.#swap(this.#state, this.#build(this.#state));
  }

  refreshTheme(): void {
    this.#view.refreshTheme();
  }

  async loadFacedata(urls: string | readonly string[], urlPrefix?: string): Promise<Face> {
    return this.#load(async (signal) => {
      // The Facedata reader (fetching, the XML parser, the URLs' check) loads with the first loadFacedata, not with the
      // element.
      const { facedataUrls, fetchFacedata } = await import('./facedata-reader.js');
      const given = facedataUrls(urls);
      signal.throwIfAborted();
      const definition = await fetchFacedata(given, { urlPrefix, fetch: this.#options.fetch, signal });
      signal.throwIfAborted();
      return [compileFace(definition), given];
    });
  }

  async loadBuiltInFace(name: BuiltInFaceName): Promise<Face> {
    return this.#loadMade(() => getBuiltInFace(name));
  }

  async loadIdentity(identity: Identity | string): Promise<Face> {
    return this.#loadMade(() => createFace(identity));
  }

  /** A load of a face made here (a built-in face, an identity): no URLs. */
  #loadMade(make: () => Promise<Face>): Promise<Face> {
    return this.#load(async (signal) => {
      const face = await make();
      signal.throwIfAborted();
      return [face, []];
    });
  }

  /**
   * A load (loadFacedata, loadBuiltInFace, loadIdentity): `get` makes the face and its URLs; the rest is the same for
   * both.
   */
  async #load(get: (signal: AbortSignal) => Promise<[Face, string[]]>): Promise<Face> {
    const { onLoadEnd } = this.#options;
    return this.#loader.run(
      get,
      ([face, urls]) => {
        const state = carried(this.#state, face);
        this.#swap(state, this.#build(state));
        onLoadEnd?.(true);
        this.#emit('loadcomplete', { face, urls });
        return face;
      },
      (e) => {
        onLoadEnd?.(false);
        this.#emit('error', asError(e));
      },
      this.#destroyed && DESTROYED,
    );
  }

  setFace(face: Face): void {
    const state = carried(this.#state, face);
    const view = this.#build(state);
    this.#loader.drop(this.#destroyed ? DESTROYED : 'superseded by a later call');
    this.#swap(state, view);
    this.#emit('loadcomplete', { face, urls: [] });
  }

  isReady(): boolean {
    return !this.#destroyed && !this.#loader.busy;
  }

  setEmotion(emotionSet: EmotionSet, fadeTime = 0): void {
    const ms = fadeMs(fadeTime);
    this.#arrive(this.#state.setEmotion(emotionSet, ms, performance.now()));
  }

  setMood(valence: number, arousal: number, fadeTime = 0): void {
    this.setEmotion(moodForFace(this.#state.face, valence, arousal), fadeTime);
  }

  setExaggeration(exaggeration: number, fadeTime = 0): void {
    const ms = fadeMs(fadeTime);
    checkExaggeration('setExaggeration(exaggeration, fadeTime)', exaggeration, 'exaggeration');
    this.#arrive(this.#state.setExaggeration(exaggeration, ms, performance.now()));
  }

  lookAt(x: number | PagePoint | string, y?: number, fadeTime?: number): Promise<void> {
    // Checked where the gaze code is (life-controller.ts): a bad argument rejects.
    return this.#with(this.#lifePart(), (c) => c.lookAt(x, y, fadeTime));
  }

  setLife(options: LifeOptions | false = {}): Promise<void> {
    if (options === false && !this.#life) return Promise.resolve(); // nothing to turn off: nothing to load
    return this.#with(this.#lifePart(), (c) => c.setLife(options));
  }

  speak(text: string, options?: SpeakOptions): Promise<void> {
    // Checked where the speech code is (speech-controller.ts), as lookAt's arguments are.
    return this.#with(this.#speechPart(), (c) => c.speak(text, options));
  }

  stopSpeaking(): void {
    void this.#speech?.then((c) => c.stop());
  }

  playVisemes(timeline: TimelineInput, options?: PlayVisemesOptions): Promise<void> {
    return this.#with(this.#speechPart(), (c) => c.playVisemes(timeline, options));
  }

  lipSyncAudio(source: HTMLMediaElement | MediaStream | false): Promise<void> {
    if (source === false && !this.#speech) return Promise.resolve();
    return this.#with(this.#speechPart(), (c) => c.lipSyncAudio(source));
  }

  #lifePart(): Promise<LifeController> {
    return (this.#life ??= this.#loadPart(import('./life-controller.js').then((m) => m.createLifeController)));
  }

  #speechPart(): Promise<SpeechController> {
    return (this.#speech ??= this.#loadPart(import('./speech-controller.js').then((m) => m.createSpeechController)));
  }

  /** A part, once its module has loaded: made over this face, and driven with the others. */
  async #loadPart<C extends Part>(module: Promise<(host: PartHost, seed: string) => C>): Promise<C> {
    const c = (await module)(
      {
        state: () => this.#state,
        picture: () => this.#view.element,
        bounds: () => this.#view.bounds,
        box: this.container instanceof Element ? this.container : (this.container as ShadowRoot).host,
        wake: () => this.#suspended || this.#destroyed || sharedTicker().add(this.#client),
        emit: (type, detail) => this.#emit(type, detail),
        api: this,
      },
      this.#idBase,
    );
    this.#parts.push(c);
    return c;
  }

  async #with<C extends Part>(part: Promise<C>, use: (c: C) => unknown): Promise<void> {
    const c = await part;
    if (this.#destroyed) return;
    c.suspend(this.#suspended);
    await use(c);
  }

  getExaggeration(): number {
    return this.#state.exaggeration;
  }

  getEmotion(): Record<string, number> {
    return this.#state.getEmotion();
  }

  getGeometry(): Geometry {
    return toGeometry(this.#state.face, this.#state.frame);
  }

  resetEmotion(fadeTime = 0): void {
    this.setEmotion({}, fadeTime);
  }

  setRandomEmotion(fadeTime = 0): Record<string, number> {
    const set = randomEmotion(this.#state.face.emotions, this.#options.random ?? Math.random);
    this.setEmotion(set, fadeTime);
    return set;
  }

  draw(): void {
    this.#layout();
    this.#view.update(this.#state.frame);
  }

  restart(): void {
    sharedTicker().remove(this.#client);
    const state = new FaceState(this.#state.face, {}, this.#state.exaggeration);
    this.#swap(state, this.#build(state));
  }

  get debug(): boolean {
    return this.#debug;
  }

  setDebug(on: boolean): void {
    this.#debug = !!on;
    this.#view.setDebug(this.#debug);
  }

  setScaleMode(mode: ScaleMode): void {
    this.#layout({ mode: checkScaleMode(mode, 'setScaleMode') });
  }

  getScaleMode(): ScaleMode {
    return this.#place.mode;
  }

  setScale(scale: number): void {
    if (!(finiteNumber('setScale', 'the scale', scale) > 0)) fail('setScale', 'the scale', '> 0', scale);
    this.#layout({ scale, mode: 'noScale' });
  }

  getScale(): number {
    const el = this.#view.element;
    return shownScale(this.#place, this.#view.bounds, () => {
      const box = { width: el.clientWidth, height: el.clientHeight };
      return box.width || box.height ? box : el.getBoundingClientRect();
    });
  }

  setMaxBounds(width: number, height: number): void {
    for (const [n, v] of [
      ['width', width],
      ['height', height],
    ] as const) {
      if (typeof v !== 'number' || !(v > 0)) fail('setMaxBounds', n, 'a number > 0 (or Infinity)', v);
    }
    this.#layout({ maxWidth: width, maxHeight: height });
  }

  getMaxBounds(scaled = false): Bounds {
    const b = this.#view.bounds;
    if (!scaled) return { ...b };
    return scaledBounds(b, this.getScale());
  }

  setPosition(x: number, y: number): void {
    this.#layout({ x: finiteNumber('setPosition', 'x', x), y: finiteNumber('setPosition', 'y', y) });
  }

  getPosition(): { x: number; y: number } {
    return { x: this.#place.x, y: this.#place.y };
  }

  capture(format: CaptureFormat = 'png', options: CaptureOptions = {}): Promise<Blob> {
    return this.#captures.run(
      () => {
        const el = this.#view.element;
        const box = el.getBoundingClientRect?.();
        const shown = box && box.width > 0 && box.height > 0 ? box : this.getMaxBounds(true);
        return {
          face: this.#state.face,
          frame: this.#state.frame,
          svg: el,
          debug: this.#debug,
          format,
          options,
          shown,
        };
      },
      (blob) => this.#emit('capturecomplete', { format, blob }),
      (e) => this.#emit('error', asError(e)),
      this.#destroyed,
    );
  }

  addEventListener<K extends GrimaceEventType>(
    type: K,
    listener: (event: GrimaceEventMap[K]) => void,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | AddEventListenerOptions,
  ): void {
    this.#events.addEventListener(type, listener, options);
  }

  removeEventListener<K extends GrimaceEventType>(
    type: K,
    listener: (event: GrimaceEventMap[K]) => void,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | EventListenerOptions,
  ): void {
    this.#events.removeEventListener(type, listener, options);
  }

  get animating(): boolean {
    return sharedTicker().has(this.#client);
  }

  suspend(): void {
    this.#suspended = true;
    sharedTicker().remove(this.#client);
    for (const c of this.#parts) c.suspend(true);
  }

  resume(): void {
    if (this.#destroyed) return;
    this.#suspended = false;
    this.#view.connected();
    for (const c of this.#parts) c.suspend(false);
    if (this.#state.isFading || this.#parts.length) sharedTicker().add(this.#client);
  }

  abort(why = 'aborted'): void {
    this.#loader.drop(why);
    this.#captures.abort(why);
  }

  destroy(): void {
    if (this.#destroyed) return;
    this.suspend();
    this.#destroyed = true;
    for (const c of this.#parts) c.destroy();
    this.abort(DESTROYED);
    this.#view.destroy();
    this.#view.element.remove();
  }

  updateLabel(): void {
    this.#updateLabel();
  }

  #tick(now: number): boolean {
    let living = false;
    for (const c of this.#parts) living = c.drive(now) || living;
    const progress = this.#state.step(now);
    if (progress !== undefined) this.#view.update(this.#state.frame, progress === 'fading' || living);
    if (progress === 'arrived') this.#emit('emotionset', { emotions: this.getEmotion() });
    // A listener may have started the next fade (chained animations): stay in the loop then.
    return progress === 'fading' || ((living || this.#state.isFading) && !this.#suspended);
  }

  #arrive(progress: Progress): void {
    this.#updateLabel();
    if (progress === 'arrived') {
      sharedTicker().remove(this.#client);
      this.#view.update(this.#state.frame);
      this.#emit('emotionset', { emotions: this.getEmotion() });
    } else if (!this.#suspended) {
      sharedTicker().add(this.#client);
    }
  }

  #emit<K extends GrimaceEventType>(type: K, detail: GrimaceEventMap[K]['detail']): void {
    const spreads = type !== 'error';
    this.#events.dispatchEvent(new CustomEvent(type, { detail, bubbles: spreads, composed: spreads }));
  }

  /** A view of the state, drawn and placed, not yet in the page. Throws for a face that cannot be drawn. */
  #build(state: FaceState): FaceView {
    const doc = (this.container as Node).ownerDocument ?? document;
    const idPrefix = `${this.#idBase}-${++this.#builds}-`;
    const view = drawnView(
      doc,
      state.face,
      state.frame,
      { canvas: this.#canvas, debug: this.#debug, idPrefix },
      this.#options,
    );
    this.#layout({}, view);
    return view;
  }

  #swap(state: FaceState, view: FaceView): void {
    if (this.#destroyed) {
      view.destroy();
      return;
    }
    const old = this.#view;
    const wasFading = this.animating;
    sharedTicker().remove(this.#client);
    this.#state = state;
    this.#view = view;
    if (old.element.parentNode) old.element.replaceWith(view.element);
    else this.container.appendChild(view.element);
    old.destroy();
    this.#updateLabel();
    // the new face gets the gaze, life and speech
    if (this.#parts.length && !this.#suspended) sharedTicker().add(this.#client);
    if (!wasFading) return;
    // The same state in a new drawing (setRenderer) fades on; a fade cut short by a new face
    // still arrives: the new face shows its target at once.
    if (state.isFading && !this.#suspended) sharedTicker().add(this.#client);
    else this.#emit('emotionset', { emotions: this.getEmotion() });
  }

  /** Changes the placement by `change` and applies it to the view's element. */
  #layout(change: Partial<Placement> = {}, view = this.#view): void {
    this.#place = { ...this.#place, ...change };
    if (!this.#canvas) view.element.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    Object.assign(view.element.style, placementStyle(this.#place, view.bounds));
  }

  #updateLabel(): void {
    const { labelTarget } = this.#options;
    this.#label = writeLabel(
      labelTarget === undefined ? this.#view.element : labelTarget,
      this.#label,
      this.getEmotion(),
    );
  }
}
