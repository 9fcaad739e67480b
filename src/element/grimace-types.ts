// The Grimace API's types: its methods' contract (GrimaceApi, with their docs), its options,
// its events and their details. Types only (nothing here reaches a bundle); grimace.ts
// re-exports them.
import type { EmotionSet, Face, Geometry } from '../core/types.js';
import type { BuiltInFaceName } from '../faces/built-in-faces.js';
import type { Identity } from '../identity/apply.js';
import type { Bounds } from '../render/scene.js';
import type { LoadOptions } from '../facedata/load.js';
import type { ScaleMode } from './placement.js';
import type { Viseme } from '../facedata/visemes.js';

export type { ScaleMode };
/** What draws a face: the SVG renderer (the default) or the canvas renderer (loaded on first use). */
export type RendererKind = 'svg' | 'canvas';
/** What `capture` makes: an SVG or a PNG `Blob`. */
export type CaptureFormat = 'svg' | 'png';
/** The names of the events `Grimace` and the element dispatch. */
export type GrimaceEventType = keyof GrimaceEventMap;

/** Options of `new Grimace(container, options)`. */
export interface GrimaceOptions {
  /** The face to show first (default: the built-in face). */
  readonly face?: Face;
  /** The emotion set to show first. */
  readonly emotions?: EmotionSet;
  /** Scales every movement from neutral: 1 as defined (default), 0 neutral, up to 2 (a caricature). */
  readonly exaggeration?: number;
  readonly scaleMode?: ScaleMode;
  /** Draw muscles and nodes as the 2009 Facemap tool did. */
  readonly debug?: boolean;
  /** 'svg' (default) or 'canvas' (loaded on first use; the SVG shows until it has): see setRenderer. */
  readonly renderer?: RendererKind;
  /** Where events are dispatched (default: an EventTarget of this instance). */
  readonly eventTarget?: EventTarget;
  /** The element that gets role="img" and the aria-label (default: the <svg>; null: none). */
  readonly labelTarget?: Element | null;
  /** Extra attributes for the <svg> (the element gives it part="face"). */
  readonly svgAttributes?: Readonly<Record<string, string>>;
  /** For loadFacedata (default: globalThis.fetch). */
  readonly fetch?: LoadOptions['fetch'];
  /** For setRandomEmotion (default: Math.random). */
  readonly random?: () => number;
  /** Called when the latest loadFacedata has ended (true: its face is shown), before its event. */
  readonly onLoadEnd?: (ok: boolean) => void;
}

/**
 * The `detail` of `loadcomplete`: the face now shown, and the URLs it was loaded from (`[]` for a built-in face or one
 * given to `setFace`).
 */
export interface LoadCompleteDetail {
  readonly face: Face;
  readonly urls: readonly string[];
}
/** The `detail` of `emotionset`: the emotion set the face has arrived at. */
export interface EmotionSetDetail {
  readonly emotions: Record<string, number>;
}
/** The `detail` of `capturecomplete`: the format asked for and the picture. */
export interface CaptureCompleteDetail {
  readonly format: CaptureFormat;
  readonly blob: Blob;
}

/**
 * The events of Grimace and of <grimace-face>, by name. `error` carries the Error in `detail`
 * (a FacedataError for a face that did not load, a TypeError for a bad value) and, like an
 * element's own error event in the platform, does not bubble; the others bubble and are composed.
 */
export interface GrimaceEventMap {
  /** A face is shown: the first one, one loaded, or one given to setFace (`urls` is [] then). */
  loadcomplete: CustomEvent<LoadCompleteDetail>;
  /** The face has arrived at a new emotion set (after its fade). */
  emotionset: CustomEvent<EmotionSetDetail>;
  /** capture() is done. */
  capturecomplete: CustomEvent<CaptureCompleteDetail>;
  /** Bad input or a face that failed to load: the face stays as it was. Does not bubble. */
  error: CustomEvent<Error>;
  /** A living face (setLife, the `alive` attribute) begins a blink. */
  'grimace-blink': CustomEvent<BlinkDetail>;
  /** The face starts speaking (speak, playVisemes, lipSyncAudio): `detail.source` says how. */
  'grimace-speechstart': CustomEvent<SpeechDetail>;
  /** The face has stopped speaking: the speech ended, was stopped, or another began. */
  'grimace-speechend': CustomEvent<SpeechDetail>;
  /** The mouth's dominant viseme changed: the viseme and the speech's time (seconds). */
  'grimace-viseme': CustomEvent<VisemeDetail>;
}

/**
 * How a face speaks: a voice (speak with speech synthesis), a timeline played silently (speak without a voice), a
 * timeline (playVisemes) or audio (lipSyncAudio).
 */
export type SpeechSource = 'voice' | 'silent' | 'timeline' | 'audio';

/** The `detail` of `grimace-speechstart` and `grimace-speechend`. */
export interface SpeechDetail {
  readonly source: SpeechSource;
}

/**
 * The `detail` of `grimace-viseme`: the mouth shape that now weighs most ('sil' when it closes), at `time` seconds into
 * the speech.
 */
export interface VisemeDetail {
  readonly viseme: Viseme;
  readonly time: number;
}

/** speak()'s options. */
export interface SpeakOptions {
  /** A voice of speechSynthesis.getVoices(), or its name or language ("en-GB"); default: the browser's for English. */
  readonly voice?: SpeechSynthesisVoice | string;
  /** The speaking rate, 0.1 to 10 (1: normal), for the voice and the mouth alike. */
  readonly rate?: number;
}

/** playVisemes()'s options. */
export interface PlayVisemesOptions {
  /**
   * The audio the timeline belongs to: the mouth follows its clock (playing, paused, seeking), and the play ends with
   * it.
   */
  readonly audio?: HTMLMediaElement;
}

/**
 * A viseme timeline as playVisemes reads it: `[{ time, viseme }]` (seconds, our names), Azure Speech viseme events (`[{
 * visemeId, audioOffset }]`) or Amazon Polly speech marks (JSON lines, or parsed).
 */
export type TimelineInput = readonly object[] | string;

/** A blink's start on the face's life clock: ms of life shown since setLife (paused time not counted). */
export interface BlinkDetail {
  readonly time: number;
}

/** setLife's options (docs/life.md); each part is on unless set to false. */
export interface LifeOptions {
  /** Spontaneous blinks (default true). */
  readonly blink?: boolean;
  /** Small gaze shifts: fixations and saccades (default true). */
  readonly gaze?: boolean;
  /** A slight breathing movement (default true). */
  readonly breathe?: boolean;
  /** The same seed gives the same life (default: one of this face's own). */
  readonly seed?: string | number;
  /** Shows life at this time (ms since it started) and holds it there: for captures and tests. */
  readonly at?: number;
}

/** A point of the page, in client coordinates (like a PointerEvent's clientX and clientY). */
export interface PagePoint {
  readonly x: number;
  readonly y: number;
}

/**
 * capture()'s options: the size in CSS pixels (default: the face's box as shown) and the PNG's pixels per CSS pixel.
 */
export interface CaptureOptions {
  readonly width?: number;
  readonly height?: number;
  /** PNG only: 2 gives a picture sharp on a 2× display (default 1). */
  readonly pixelRatio?: number;
}

/** What Grimace does, member by member: the class (grimace.ts) implements it, and its docs are these. */
export interface GrimaceApi {
  /** The face shown (immutable; see core/types). */
  readonly face: Face;
  /** The emotion labels the face knows, in document order. */
  readonly emotionLabels: readonly string[];
  /** @deprecated The same as emotionLabels (`emotions` names an emotion set elsewhere). */
  readonly emotions: readonly string[];
  /** The face's action ids (FACS action units such as AU12), in document order. */
  readonly actions: readonly string[];
  /** The face's named expressions, in document order. */
  readonly expressions: readonly string[];
  /**
   * The <svg> the face is drawn into (a new one after each loadFacedata or restart); null while it is drawn on a
   * canvas.
   */
  readonly svg: SVGSVGElement | null;
  /** The <svg> or <canvas> the face is drawn into. */
  readonly element: SVGSVGElement | HTMLCanvasElement;
  /** Which renderer draws the face now. */
  getRenderer(): RendererKind;
  /**
   * Draws the face with the SVG renderer (the default: exact, styleable, printable) or on a
   * canvas (for many faces: see createCrowd). The canvas renderer loads on first use; until
   * it has, the SVG stays. The debug drawing is the SVG renderer's only. Extension.
   */
  setRenderer(kind: RendererKind): Promise<void>;
  /** Reads the page's --grimace-* colours again, for a face on a canvas (an SVG face follows CSS by itself). */
  refreshTheme(): void;
  /**
   * Loads Facedata files (resolved against urlPrefix) and shows that face, keeping the
   * emotions it knows. Fires `loadcomplete`. On failure (network, HTTP status, XML, model)
   * the previous face and emotions stay, `error` fires once and the promise rejects with the
   * error (a FacedataError naming file and line), also when the files have not arrived within
   * 30 s. A later call (or setFace, destroy) supersedes an earlier one: its fetches are
   * cancelled, and its promise rejects with an AbortError and fires nothing.
   */
  loadFacedata(urls: string | readonly string[], urlPrefix?: string): Promise<Face>;
  /**
   * Shows a built-in face by name (BUILT_IN_FACES), keeping the emotions it knows, like
   * loadFacedata: its module loads on first use, then `loadcomplete` fires ({ face, urls: [] });
   * an unknown name fires `error` and rejects with a TypeError; a later load supersedes it.
   */
  loadBuiltInFace(name: BuiltInFaceName): Promise<Face>;
  /**
   * Shows the built-in face as the person an identity describes (createFace: "seed:ada", a
   * named identity, a parameter string or an Identity), like loadBuiltInFace; the generator
   * loads on first use. A bad identity fires `error` and rejects; what shows stays. Extension.
   */
  loadIdentity(identity: Identity | string): Promise<Face>;
  /**
   * Shows a compiled face (e.g. getDefaultFace()), keeping the emotions it knows, and fires
   * `loadcomplete` ({ face, urls: [] }). A load in flight is dropped. Extension.
   */
  setFace(face: Face): void;
  /** True when a face is shown and no loadFacedata is in flight. */
  isReady(): boolean;
  /**
   * Sets the expression: values are clamped to [0, 1], emotions left out go to 0. With
   * fadeTime (seconds) the face morphs there, eased out, from wherever it is now. Fires
   * `emotionset` once the face has arrived (at once when fadeTime is 0). Invalid input
   * (unknown names, NaN, strings, null) throws a TypeError and changes nothing. With
   * prefers-reduced-motion: reduce, fades are instant.
   */
  setEmotion(emotionSet: EmotionSet, fadeTime?: number): void;
  /**
   * Sets the expression from a mood on the circumplex (valence, arousal: −1…1; see
   * moodToEmotions), fading like setEmotion. Emotions the face does not define are left out.
   */
  setMood(valence: number, arousal: number, fadeTime?: number): void;
  /** Scales every movement from neutral (0…2; 1 as defined), fading there like setEmotion. Extension. */
  setExaggeration(exaggeration: number, fadeTime?: number): void;
  /**
   * Turns the eyes: x from −1 (the page's left) to 1 (its right), y from −1 (down) to 1 (up),
   * fading in fadeTime seconds; a point of the page (client coordinates) looks from the face's
   * eyes towards it; 'pointer' follows the pointer over the page; other text is read as the
   * `gaze` attribute ("0.3 -0.2"). A face without the gaze channels (AU61–AU64) does not move
   * its eyes. The gaze code loads on the first call: the promise resolves once the eyes have
   * their new target, and rejects with a TypeError for a bad argument.
   */
  lookAt(x: number, y: number, fadeTime?: number): Promise<void>;
  lookAt(point: PagePoint | 'pointer' | string, fadeTime?: number): Promise<void>;
  /**
   * Idle life on top of whatever the face shows (blinks, gaze shifts, breathing), or off with false. Loads on first
   * use.
   */
  setLife(options?: LifeOptions | false): Promise<void>;
  /**
   * Says `text` with the browser's speech synthesis, the mouth following the voice (the text's
   * timeline, re-anchored at each word the voice reaches); emoji set the expression at their
   * word and are not spoken. Without speech synthesis or a voice, the mouth plays the timeline
   * silently at `rate`. Resolves when the speech ends (or is stopped); rejects with a TypeError
   * or RangeError for a bad argument, changing nothing. One speech at a time: it stops the one
   * before. The speech code loads on first use (docs/speech.md).
   */
  speak(text: string, options?: SpeakOptions): Promise<void>;
  /**
   * Ends the speech (speak, playVisemes, lipSyncAudio): the voice is cancelled, the mouth closes smoothly, the promise
   * resolves.
   */
  stopSpeaking(): void;
  /**
   * Plays a viseme timeline (TimelineInput: a speech service's, or our own) on the page's clock,
   * or on `options.audio`'s (following its pauses and seeks, ending with it). Resolves at the
   * end; a bad timeline rejects with an error naming the entry and changes nothing.
   */
  playVisemes(timeline: TimelineInput, options?: PlayVisemesOptions): Promise<void>;
  /**
   * Moves the mouth with the sound of a media element or a stream (Web Audio): it opens with
   * loudness, rounder or wider with the spectrum. Resolves once the mouth follows the sound;
   * false (or stopSpeaking) stops it and releases the audio nodes.
   */
  lipSyncAudio(source: HTMLMediaElement | MediaStream | false): Promise<void>;
  /** The exaggeration set last (1: as defined). */
  getExaggeration(): number;
  /** The emotion set as it was set: values clamped, entries at 0 left out (side keys kept, they switch a side off). */
  getEmotion(): Record<string, number>;
  /** The face as drawn now (mid-fade too), as plain JSON; once arrived it equals evaluate(face, getEmotion()). */
  getGeometry(): Geometry;
  /** Back to the neutral face. */
  resetEmotion(fadeTime?: number): void;
  /** One or two of the face's emotions at random intensities (0.25–1); returns the set. */
  setRandomEmotion(fadeTime?: number): Record<string, number>;
  /** Draws the current frame again (and re-applies the placement). */
  draw(): void;
  /** Starts over: no fade, the neutral face, the SVG built anew. */
  restart(): void;
  /** Whether the debug drawing is shown. */
  readonly debug: boolean;
  /** Shows muscles and nodes (the 2009 Facemap view). Extension. */
  setDebug(on: boolean): void;
  /** 'showAll' (default): the face fits into the container and follows its size. 'noScale': drawn at getScale(). */
  setScaleMode(mode: ScaleMode): void;
  /** The scale mode in use. */
  getScaleMode(): ScaleMode;
  /** Sets the scale (CSS px per face unit) and selects 'noScale' mode, where it applies. */
  setScale(scale: number): void;
  /** The scale the face is drawn at now (CSS px per face unit). */
  getScale(): number;
  /** In 'showAll' mode the face fits into at most width × height CSS px (Infinity: no limit). */
  setMaxBounds(width: number, height: number): void;
  /**
   * The face's bounds (the same for every expression): in face units, or with `scaled` in CSS px at the current scale.
   */
  getMaxBounds(scaled?: boolean): Bounds;
  /** Moves the face by x, y CSS px from where its scale mode puts it. */
  setPosition(x: number, y: number): void;
  /** How far the face is moved, in CSS px. */
  getPosition(): { x: number; y: number };
  /**
   * The face as it is now, as a standalone SVG file or a PNG. Its size is the face's box as it
   * is shown (for the element, the element's size; the face fits it as on the page), or
   * `options.width` / `options.height` (one alone keeps the box's proportions); a PNG has
   * `options.pixelRatio` (default 1) pixels per CSS pixel. Theme colours are resolved to the
   * values the page's CSS gives them, overlays are inlined. Fires `capturecomplete` ({ format, blob }).
   *
   * A capture has CAPTURE_TIMEOUT_MS (10 s) in all: when its overlay images (or the capture
   * code, or the PNG's decoding) have not arrived by then, it rejects with an Error (name
   * 'TimeoutError') saying what it was still waiting for, e.g. the overlay's URL, and fires
   * `error` once. destroy() and abort() (the element calls it when it leaves the page) drop the
   * captures in flight: their fetches are cancelled and they reject with an AbortError, firing
   * nothing; so does a capture of a destroyed face.
   */
  capture(format?: CaptureFormat, options?: CaptureOptions): Promise<Blob>;
  /** Whether the face is in the page's animation loop now. */
  readonly animating: boolean;
  /** Stops animating (a fade in progress is held and resumes, on time, with resume()). */
  suspend(): void;
  /**
   * Animates again after suspend(); the view watches its size again (the element calls it when put back in the page).
   */
  resume(): void;
  /**
   * Drops the work in flight, and nothing else: a loadFacedata and the captures reject with an
   * AbortError (its message ends in `why`) and fire nothing, their fetches cancelled; the face
   * shown stays. The element calls it when it leaves the page. Extension.
   */
  abort(why?: string): void;
  /** Removes the face from the container and stops everything; loads and captures in flight are dropped. */
  destroy(): void;
  /**
   * Writes the live label (role="img", an aria-label describing the expression) now, unless
   * the page gave the label target one of its own. The element calls it when the author's
   * label is removed. Extension.
   */
  updateLabel(): void;
}
