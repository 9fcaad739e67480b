// <grimace-face>: a thin element over the Grimace API, made from one table of its attributes
// (ATTRIBUTES below: each one's property, how the property reflects it, how it applies to the
// face). The observed attributes, the properties a page set before the upgrade, the accessors,
// the typings (scripts/attribute-types.mjs) and the custom-elements manifest all come from it.
//
//   <grimace-face emotions="joy:0.75 surprise:50%" fade="0.4" skin="tan"></grimace-face>
//
// `emotions` wins over `mood` when both are given; `facedata` wins over `identity`, which wins
// over `face`. Styling: --grimace-skin, --grimace-hair, --grimace-iris, --grimace-line; ::part(face). The element
// does nothing until connected; disconnected it holds still and listens to nothing, and once
// it has left the page its loads and captures in flight are dropped.
import { getDefaultFace } from '../faces/default-face.js';
import { BUILT_IN_FACES, builtInFaceIfLoaded, isBuiltInFace, type BuiltInFaceName } from '../faces/built-in-faces.js';
import type { EmotionSet, Face } from '../core/types.js';
import type {
  GrimaceFaceAttributeName as AttributeName,
  GrimaceFaceAttributeProperties,
} from './attribute-properties.js';
import type { Attribute, GrimaceFaceElementEventMap } from './element-types.js';
import { formatEmotions, parseExaggeration, parseFadeTime, parseMood } from './emotions-attr.js';
import { emotionsController } from './emotions-controller.js';
import { isAbort, oneOf } from './errors.js';
import { Grimace, type RendererKind, type ScaleMode } from './grimace.js';
import { parseScaleMode } from './placement.js';
import { styleInto } from './host-style.js';
import { reportAttribute } from './report.js';
import { skinRule, skinStyle, type Skin } from './skin.js';
import { canvasViewsLoaded } from './view-factory.js';

export { SKIN_TONES, type Skin, type SkinTone } from './skin.js';
export type { GrimaceFaceElementEventMap } from './element-types.js';

/** An identity load the element started: its text, its token, and the face it made once done. */
interface IdentityLoad {
  readonly text: string;
  readonly token: object;
  face?: Face;
}

// In Node (no DOM) the class still loads, over an empty base; it is only registered where
// customElements exists.
const Base: typeof HTMLElement =
  'HTMLElement' in globalThis ? globalThis.HTMLElement : (class {} as unknown as typeof HTMLElement);

/** Grimace's methods the element has as they are: each calls the element's Grimace. */
const FORWARDED = [
  'setExaggeration',
  'lookAt',
  'setLife',
  'speak',
  'stopSpeaking',
  'playVisemes',
  'lipSyncAudio',
  'getExaggeration',
  'getEmotion',
  'getGeometry',
  'refreshTheme',
  'draw',
  'restart',
  'capture',
  'getScale',
  'setMaxBounds',
  'getMaxBounds',
  'setPosition',
  'getPosition',
] as const satisfies readonly (keyof Grimace)[];

// The class has the attribute properties (their types generated from the table's tags), the
// forwarded methods, and listeners typed by its events.
export interface GrimaceFaceElement extends GrimaceFaceAttributeProperties, Pick<Grimace, (typeof FORWARDED)[number]> {
  addEventListener<K extends keyof GrimaceFaceElementEventMap>(
    type: K,
    listener: (this: GrimaceFaceElement, event: GrimaceFaceElementEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | AddEventListenerOptions,
  ): void;
  removeEventListener<K extends keyof GrimaceFaceElementEventMap>(
    type: K,
    listener: (this: GrimaceFaceElement, event: GrimaceFaceElementEventMap[K]) => unknown,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | EventListenerOptions,
  ): void;
}

/**
 * A face showing an emotion set, drawn as SVG in its shadow root, over the Grimace API.
 * @cssprop --grimace-skin - the skin colour
 * @cssprop --grimace-hair - the hair colour
 * @cssprop --grimace-iris - the iris colour
 * @cssprop --grimace-line - the ink lines
 * @csspart face - the <svg> the face is drawn in
 */
// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging
export class GrimaceFaceElement extends Base {
  #grimace: Grimace | undefined;
  /** The attribute values Grimace has been given (absent = the defaults it starts with). */
  readonly #applied = new Map<AttributeName, string | null>();
  /** A bad attribute value is reported once, when it is first checked. */
  readonly #reported = new Map<AttributeName, string | null>();
  readonly #emotions = emotionsController(this, (n, e) => reportAttribute(this, this.#reported, n, e));
  /** The `fade` attribute's last good value, in seconds. */
  #fade = 0;
  /** True while the first connection applies the attributes (the initial expression shows at once). */
  #initial = true;
  /** The load the `face` or `facedata` attribute started, while it is in flight. */
  #facedataLoad: object | undefined;
  /** The `face` attribute's last good value (a bad one set keeps it, as the face shown does). */
  #faceName = '';
  /** The identity load last started (its text and token) and the face it made, so one identity loads once. */
  #identity: IdentityLoad | undefined;
  #skin: Skin | null = null;
  #themeObserver: MutationObserver | null = null;

  /**
   * The attributes, in the order the first connection applies them (emotions last). Each
   * entry's doc is its property's; @get, @set and @jsx give the property's and JSX's types.
   */
  static readonly #attributes = {
    /**
     * A built-in face by name (BUILT_IN_FACES): "default" (absent), "rosa" or a named identity ("ada", …). The property
     * `faceName` is the name in use: the attribute's last good value; '' = "default". @get string @set string | null
     * @jsx BuiltInFaceName
     */
    face: {
      property: 'faceName',
      reflect: 'optional',
      get: (el) => el.#faceName,
      apply(el, value) {
        // checked here, so a bad name is reported as the `face` attribute's
        if (value !== null && value.trim() !== '' && !isBuiltInFace(value.trim())) {
          throw new TypeError(
            `face: ${JSON.stringify(value)} — not a built-in face; use one of ${BUILT_IN_FACES.join(', ')} (or facedata="…" for a face of your own)`,
          );
        }
        el.#faceName = value?.trim() ?? '';
        if ((el.getAttribute('facedata') ?? '').trim() === '') el.#loadFace(null);
      },
    },
    /**
     * Space-separated Facedata URLs; '' or null = the built-in face (the `face` attribute's). @get string @set string |
     * null @jsx string
     */
    facedata: { reflect: 'optional', apply: (el, value) => el.#loadFace(value) },
    /**
     * A person: the built-in face as createFace(identity) — "seed:ada", a named identity ("ada"), a parameter string
     * ("jaw:-0.2 hair:bun skin:#8d5524") or a short code ("~1…"); wins over `face`. A bad value fires `error` and keeps
     * the face shown. @get string @set string | null @jsx string
     */
    identity: {
      reflect: 'optional',
      apply(el) {
        if ((el.getAttribute('facedata') ?? '').trim() === '') el.#loadFace(null);
      },
    },
    /** Seconds a change of `emotions` takes (0–60; also "300ms"). @get number @jsx number | string */
    fade: {
      reflect: 'text',
      get(el) {
        const text = el.getAttribute('fade');
        try {
          return text === null ? 0 : parseFadeTime(text);
        } catch {
          return el.#fade; // the last good value, which is the one in use
        }
      },
      apply: (el, value) => void (el.#fade = value === null ? 0 : parseFadeTime(value)),
    },
    /** 'showAll' (default) or 'noScale'. @get ScaleMode */
    'scale-mode': {
      property: 'scaleMode',
      reflect: 'text',
      get(el) {
        try {
          return parseScaleMode(el.getAttribute('scale-mode'));
        } catch {
          return el.#grimace?.getScaleMode() ?? 'showAll';
        }
      },
      apply: (el, value) => el.#grimace!.setScaleMode(parseScaleMode(value)),
    },
    /** Shows muscles and nodes (the 2009 Facemap view). @get boolean */
    debug: {
      reflect: 'boolean',
      get: (el) => el.hasAttribute('debug'),
      apply: (el, value) => el.#grimace!.setDebug(value !== null),
    },
    /**
     * The skin in use: a named tone (see SKIN_TONES) or a colour (#rgb, #rrggbb), or null. A bad value set keeps the
     * one before. @get Skin | null @jsx Skin
     */
    skin: {
      reflect: 'optional',
      get: (el) => el.#skin,
      apply(el, value) {
        // Its own rule, written only for a good value: a bad one keeps the skin that shows.
        skinStyle(el.shadowRoot!).textContent = skinRule(value);
        el.#skin = value as Skin | null;
        el.#grimace!.refreshTheme();
      },
    },
    /** 0…2, 1 as defined (the default). @get number @jsx number | string */
    exaggeration: {
      reflect: 'text',
      again: true,
      get: (el) => el.#grimace?.getExaggeration() ?? 1,
      apply: (el, value, fade) => el.#grimace!.setExaggeration(value === null ? 1 : parseExaggeration(value), fade),
    },
    /**
     * 'svg' (default) or 'canvas': the picture drawn on a canvas, for pages with many faces (loaded on first use). @get
     * RendererKind
     */
    renderer: {
      reflect: 'text',
      get: (el) => (el.getAttribute('renderer') === 'canvas' ? 'canvas' : 'svg'),
      apply(el, value) {
        const kind = oneOf(
          'renderer',
          'renderer',
          value === null ? 'svg' : value.trim().toLowerCase(),
          'svg',
          'canvas',
        );
        el.#grimace!.setRenderer(kind).then(
          () => el.#watchTheme(kind === 'canvas'),
          (e: unknown) => reportAttribute(el, el.#reported, 'renderer', e),
        );
      },
    },
    /**
     * Where the eyes look: "x y", each −1…1 (x to the page's right, y up; e.g. "0.3 -0.2"), fading like `emotions`, or
     * "pointer" to follow the pointer; absent = straight ahead. @get string @set string | null @jsx string
     */
    gaze: {
      reflect: 'optional',
      apply: (el, value, fade) =>
        void el.#grimace!.lookAt(value ?? '', fade).catch((e: unknown) => reportAttribute(el, el.#reported, 'gaze', e)),
    },
    /**
     * Idle life on top of the expression (blinks, small gaze shifts, breathing; docs/life.md); the attribute's value,
     * if any, is its seed. @get boolean
     */
    alive: {
      reflect: 'boolean',
      get: (el) => el.hasAttribute('alive'),
      apply: (el, value) =>
        void el.#grimace!.setLife(value === null ? false : value.trim() === '' ? {} : { seed: value.trim() }),
    },
    /**
     * "valence arousal", each −1…1 (e.g. "0.6 -0.2"); used when `emotions` is absent or empty. @get string @set string
     * | null @jsx string
     */
    mood: {
      reflect: 'optional',
      again: true,
      apply(el, value, fade) {
        if (value !== null && value.trim() !== '') parseMood(value); // a bad mood is reported even while emotions wins
        if ((el.getAttribute('emotions') ?? '').trim() === '') el.#emotions.apply(el.#grimace!, fade, true);
      },
    },
    /**
     * The emotion set ("joy:0.75 surprise:0.5"); the property also takes an object, which it formats. @get string @set
     * string | EmotionSet
     */
    emotions: { reflect: 'set', again: true, apply: (el, _, fade) => el.#emotions.apply(el.#grimace!, fade, true) },
  } satisfies Record<AttributeName, Attribute<GrimaceFaceElement>>;

  // aria-label too: when the author's label is removed, the live one comes back at once.
  static readonly observedAttributes: readonly string[] = [...Object.keys(this.#attributes), 'aria-label'];

  /** The properties a page may have set before the upgrade: the Face, then the attributes' (emotions last). */
  static readonly #upgraded: readonly string[] = ['face'];

  static {
    // Members as a class's are: configurable, not enumerable.
    const define = (name: string, member: PropertyDescriptor): void =>
      void Object.defineProperty(this.prototype, name, { configurable: true, ...member });
    for (const [name, a] of Object.entries(this.#attributes as Record<string, Attribute<GrimaceFaceElement>>)) {
      const property = a.property ?? name;
      (this.#upgraded as string[]).push(property);
      define(property, {
        get(this: GrimaceFaceElement) {
          return a.get ? a.get(this) : (this.getAttribute(name) ?? '');
        },
        set(this: GrimaceFaceElement, v: unknown) {
          if (a.reflect === 'boolean') this.toggleAttribute(name, !!v);
          else if (a.reflect === 'optional' && (v === null || v === '')) this.removeAttribute(name);
          else
            this.setAttribute(
              name,
              a.reflect === 'set' && typeof v === 'object' && v !== null ? formatEmotions(v as EmotionSet) : String(v),
            );
        },
      });
    }
    for (const m of FORWARDED) {
      define(m, {
        writable: true,
        value(this: GrimaceFaceElement, ...args: unknown[]) {
          const grimace = this.#ensure();
          return (grimace[m] as (...args: unknown[]) => unknown).apply(grimace, args);
        },
      });
    }
  }

  constructor() {
    super();
    for (const name of Object.keys(GrimaceFaceElement.#attributes) as AttributeName[]) this.#applied.set(name, null);
    // A page may set properties before <grimace-face> is defined: they are own properties of
    // the element then, which would hide the setters for good. Hand them to the setters.
    for (const name of GrimaceFaceElement.#upgraded) {
      if (!Object.hasOwn(this, name)) continue;
      const value: unknown = (this as Record<string, unknown>)[name];
      delete (this as Record<string, unknown>)[name];
      (this as Record<string, unknown>)[name] = value;
    }
  }

  connectedCallback(): void {
    const grimace = this.#ensure();
    // The first connection applies every attribute, which may arrive at the expression in
    // several steps (exaggeration, then emotions): one emotionset says where it arrived, after
    // the loadcomplete of the face (Grimace says that in a microtask).
    const first = this.#initial;
    if (first) this.#emotions.hold();
    for (const name of Object.keys(GrimaceFaceElement.#attributes) as AttributeName[]) this.#sync(name);
    this.#initial = false;
    if (first) {
      const held = this.#emotions.release();
      // A face still loading says its own emotionset, after its loadcomplete.
      if (held && !this.#facedataLoad) queueMicrotask(() => super.dispatchEvent(held));
    }
    // The `emotions` attribute waited for a load that was dropped when the element left the page.
    this.#emotions.retry(grimace);
    grimace.resume();
  }

  disconnectedCallback(): void {
    this.#grimace?.suspend();
    // Once the element has really left the page (not when it is only moved: removed and put
    // back in the same task), the work in flight is dropped, so that a removed element holds
    // no fetches, responses or captures. A `facedata` load it drops loads again when the
    // element is connected again.
    queueMicrotask(() => {
      const grimace = this.#grimace;
      if (this.isConnected || !grimace) return;
      if (this.#facedataLoad) {
        this.#facedataLoad = undefined;
        this.#applied.delete('facedata'); // not loaded: connectedCallback loads it
      }
      grimace.abort('the element was removed from the page');
    });
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (name === 'aria-label') {
      if (value === null) this.#grimace?.updateLabel();
      return;
    }
    // Before the first connection (and while disconnected) changes wait for connectedCallback.
    if (!this.#grimace || !this.isConnected) return;
    const a: Attribute<GrimaceFaceElement> = GrimaceFaceElement.#attributes[name as AttributeName];
    if (old === value && a.again) this.#applied.delete(name as AttributeName);
    this.#sync(name as AttributeName);
  }

  override dispatchEvent(event: Event): boolean {
    return this.#emotions.dispatch(event, (e) => super.dispatchEvent(e));
  }

  // ── The Grimace API ────────────────────────────────────────────────────────────────────

  /** The Grimace instance behind the element. */
  get grimace(): Grimace {
    return this.#ensure();
  }
  get face(): Face {
    return this.#ensure().face;
  }
  /**
   * Shows a Face parsed by the page (e.g. parseFacedata of files the user picked); a string is
   * a built-in face's name and sets the `face` attribute (so frameworks that set properties,
   * such as React 19 with face="rosa", get the attribute's meaning).
   */
  set face(face: Face | BuiltInFaceName) {
    if (typeof face === 'string') this.faceName = face;
    else this.setFace(face);
  }
  setFace(face: Face): void {
    this.#ensure().setFace(face);
    this.#facedataLoad = undefined; // dropped, if in flight
    this.#emotions.retry(this.#grimace!); // a load it cut short held the attribute back
  }
  /** The emotion labels the face knows (Grimace's emotionLabels; the element's `emotions` is the attribute). */
  get emotionLabels(): readonly string[] {
    return this.#ensure().emotionLabels;
  }
  /** The face's action ids (FACS action units such as AU12). */
  get actions(): readonly string[] {
    return this.#ensure().actions;
  }
  /** The face's named expressions. */
  get expressions(): readonly string[] {
    return this.#ensure().expressions;
  }
  setMood(valence: number, arousal: number, fadeTime = 0): void {
    this.#ensure().setMood(valence, arousal, fadeTime);
    this.#emotions.api();
  }
  setEmotion(emotionSet: EmotionSet, fadeTime = 0): void {
    this.#ensure().setEmotion(emotionSet, fadeTime);
    this.#emotions.api();
  }
  /** The debug drawing on or off: the `debug` attribute. */
  setDebug(on: boolean): void {
    this.debug = on;
  }
  /** 'svg' or 'canvas': the `renderer` attribute. */
  setRenderer(kind: RendererKind): void {
    this.renderer = kind;
  }
  resetEmotion(fadeTime = 0): void {
    this.#ensure().resetEmotion(fadeTime);
    this.#emotions.api();
  }
  setRandomEmotion(fadeTime = 0): Record<string, number> {
    const set = this.#ensure().setRandomEmotion(fadeTime);
    this.#emotions.api();
    return set;
  }
  loadFacedata(urls: string | readonly string[], urlPrefix?: string): Promise<Face> {
    const loading = this.#ensure().loadFacedata(urls, urlPrefix);
    this.#facedataLoad = undefined; // superseded, if in flight
    return loading;
  }
  isReady(): boolean {
    return !!this.#grimace && this.#grimace.isReady();
  }
  setScaleMode(mode: ScaleMode): void {
    this.#ensure().setScaleMode(mode);
    this.#reflect('scale-mode', mode);
  }
  setScale(scale: number): void {
    this.#ensure().setScale(scale);
    this.#reflect('scale-mode', 'noScale');
  }

  // ── Internals ──────────────────────────────────────────────────────────────────────────

  #ensure(): Grimace {
    if (this.#grimace) return this.#grimace;
    const root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    styleInto(root);
    const grimace = (this.#grimace = new Grimace(root, {
      eventTarget: this,
      labelTarget: this,
      svgAttributes: { part: 'face' },
      // A face has loaded (or failed to): the attributes apply to it, before the event.
      onLoadEnd: (ok) => this.#emotions.loaded(grimace, ok),
    }));
    if (!this.isConnected) grimace.suspend();
    return grimace;
  }

  /**
   * A canvas face reads its colours from CSS: again when the element's style or class changes (the canvas module
   * watches).
   */
  #watchTheme(on: boolean): void {
    this.#themeObserver?.disconnect();
    this.#themeObserver = (on && canvasViewsLoaded()?.watchTheme(this, () => this.#grimace?.refreshTheme())) || null;
  }

  /** Sets an attribute to what the element already is, without applying it again. */
  #reflect(name: AttributeName, value: string): void {
    this.#applied.set(name, value);
    this.setAttribute(name, value);
  }

  #sync(name: AttributeName): void {
    const value = this.getAttribute(name);
    if (this.#applied.get(name) === value) return;
    this.#applied.set(name, value);
    if (this.#reported.get(name) !== value) this.#reported.delete(name); // a new value: its own report, if it is bad
    try {
      GrimaceFaceElement.#attributes[name].apply(this, value, this.#initial ? 0 : this.#fade);
    } catch (e) {
      reportAttribute(this, this.#reported, name, e);
    }
  }

  #loadFace(value: string | null): void {
    const grimace = this.#grimace!;
    const urls = (value ?? '').split(/\s+/).filter((u) => u !== ''); // one character class: linear
    const identity = urls.length === 0 ? (this.getAttribute('identity')?.trim() ?? '') : '';
    const given = this.getAttribute('face')?.trim() || 'default';
    // A name that is not one was reported when the attribute was set: the default shows.
    const name: BuiltInFaceName = isBuiltInFace(given) ? given : 'default';
    if (identity === '' && urls.length === 0 && name === 'default') {
      this.#facedataLoad = undefined;
      if (grimace.face !== getDefaultFace() || !grimace.isReady()) grimace.setFace(getDefaultFace());
      this.#emotions.retry(grimace);
      return;
    }
    if (identity === '' && urls.length === 0 && grimace.face === builtInFaceIfLoaded(name) && grimace.isReady()) return;
    const last = this.#identity;
    if (
      identity !== '' &&
      last?.text === identity &&
      (this.#facedataLoad === last.token || (grimace.face === last.face && grimace.isReady()))
    )
      return;
    const token = {};
    const ended = (): void => void (this.#facedataLoad === token && (this.#facedataLoad = undefined));
    const made: IdentityLoad | undefined = (this.#identity = identity ? { text: identity, token } : undefined);
    (urls.length
      ? grimace.loadFacedata(urls)
      : identity
        ? grimace.loadIdentity(identity)
        : grimace.loadBuiltInFace(name)
    ).then(
      (face) => {
        if (made) made.face = face;
        ended();
      },
      (e: unknown) => {
        ended();
        // Grimace has dispatched the error event; the console says what was wrong.
        if (!isAbort(e))
          console.warn(
            `<grimace-face> ${urls.length ? `facedata="${urls.join(' ')}"` : identity ? `identity="${identity}"` : `face="${name}"`}: ${e instanceof Error ? e.message : String(e)}`,
            e,
          );
      },
    );
    this.#facedataLoad = token;
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'grimace-face': GrimaceFaceElement;
  }
}
