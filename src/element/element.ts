// <grimace-face>: a thin element over the Grimace API, made from one table of its attributes
// (attributes.ts: each one's property, how the property reflects it, how it applies to the face;
// attribute-members.ts makes the accessors from it). The face source (face-source.ts) and the
// emotions controller (emotions-controller.ts) are its parts.
//
//   <grimace-face emotions="joy:0.75 surprise:50%" fade="0.4" skin="tan"></grimace-face>
//
// `emotions` wins over `mood` when both are given; `facedata` wins over `identity`, which wins
// over `face`. Styling: --grimace-skin, --grimace-hair, --grimace-iris, --grimace-line; ::part(face). The element
// does nothing until connected; disconnected it holds still and listens to nothing, and once
// it has left the page its loads and captures in flight are dropped.
import type { EmotionSet, Face } from '../core/types.js';
import type { BuiltInFaceName } from '../faces/built-in-faces.js';
import type {
  GrimaceFaceAttributeName as AttributeName,
  GrimaceFaceAttributeProperties,
} from './attribute-properties.js';
import { faceSource } from './face-source.js';
import { Grimace, type RendererKind, type ScaleMode } from './grimace.js';
import { emotionsController } from './emotions-controller.js';
import type { Attribute, AttributeHost, GrimaceFaceElementEventMap } from './element-types.js';
import { styleInto } from './host-style.js';
import { defineMembers, upgradeProperties, type FORWARDED } from './attribute-members.js';
import { reportAttribute } from './report.js';
import { ATTRIBUTE_NAMES as NAMES, ATTRIBUTES } from './attributes.js';

export { SKIN_TONES, type Skin, type SkinTone } from './skin.js';
export type { GrimaceFaceElementEventMap } from './element-types.js';

// In Node (no DOM) the class still loads, over an empty base; it is only registered where
// customElements exists.
const Base: typeof HTMLElement =
  'HTMLElement' in globalThis ? globalThis.HTMLElement : (class {} as unknown as typeof HTMLElement);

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
  /** The table's attributes and aria-label (defined with the members). */
  declare static readonly observedAttributes: readonly string[];
  /** Made on first use (connection, or a call of the API), with the shadow root it draws in. */
  #grimace: Grimace | undefined;
  /** The attribute values Grimace has been given (absent = the defaults it starts with). */
  readonly #applied = new Map<AttributeName, string | null>(NAMES.map((name) => [name, null]));
  /** A bad attribute value is reported once, when it is first checked. */
  readonly #reported = new Map<AttributeName, string | null>();
  /** True while the first connection applies the attributes (the initial expression shows at once). */
  #initial = true;
  /** Says a bad attribute value once (report.ts), for the table and the emotions controller. */
  readonly #report = (name: AttributeName, e: unknown): void => reportAttribute(this, this.#reported, name, e);
  /** When `emotions` and `mood` apply, and which emotionset events are held meanwhile. */
  readonly #emotions = emotionsController(this, this.#report);
  /** Which face `facedata`, `identity` and `face` show, and its load. */
  readonly #source = faceSource(this, this.#emotions);
  /** The parts the attribute table applies values to. */
  readonly #host: AttributeHost = {
    el: this,
    source: this.#source,
    emotions: this.#emotions,
    fade: 0,
    skin: null,
    report: this.#report,
  };

  // The accessors, the forwarded methods and the observed attributes, from the table.
  static {
    defineMembers(
      this,
      (el) => el.#host,
      (el) => el.#grimace,
      (el) => el.#ensure(),
    );
  }

  constructor() {
    super();
    upgradeProperties(this as object as Record<string, unknown>);
  }

  connectedCallback(): void {
    const grimace = this.#ensure();
    // The first connection applies every attribute, which may arrive at the expression in
    // several steps (exaggeration, then emotions): one emotionset says where it arrived, after
    // the loadcomplete of the face (Grimace says that in a microtask).
    const first = this.#initial;
    if (first) this.#emotions.hold();
    for (const name of NAMES) this.#sync(name);
    this.#initial = false;
    if (first) {
      const held = this.#emotions.release();
      // A face still loading says its own emotionset, after its loadcomplete.
      if (held && !this.#source.loading()) queueMicrotask(() => super.dispatchEvent(held));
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
      if (this.#source.drop()) this.#applied.delete('facedata'); // not loaded: connectedCallback loads it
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
    const a: Attribute = ATTRIBUTES[name as AttributeName];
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
    this.#source.drop(); // dropped, if in flight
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
    this.setEmotion({}, fadeTime);
  }
  setRandomEmotion(fadeTime = 0): Record<string, number> {
    const set = this.#ensure().setRandomEmotion(fadeTime);
    this.#emotions.api();
    return set;
  }
  loadFacedata(urls: string | readonly string[], urlPrefix?: string): Promise<Face> {
    const loading = this.#ensure().loadFacedata(urls, urlPrefix);
    this.#source.drop(); // superseded, if in flight
    return loading;
  }
  isReady(): boolean {
    return !!this.#grimace?.isReady();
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
      (ATTRIBUTES[name] as Attribute).apply(this.#host, value, this.#initial ? 0 : this.#host.fade, this.#grimace!);
    } catch (e) {
      this.#report(name, e);
    }
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'grimace-face': GrimaceFaceElement;
  }
}
