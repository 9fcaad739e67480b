// Typed events over an EventTarget: listeners typed by an event map, and `emit` for the owner and its parts. Every
// event carries its data in `detail`; all but `error` bubble out of a shadow root (a face's own error never reaches
// `window`).

/** A map of event names to their events. */
export type EventMap<M> = { readonly [K in keyof M]: CustomEvent };

/** What says an event of map `M` (TypedEvents' emit, handed to the owner's parts). */
export type Emit<M extends EventMap<M>> = <K extends keyof M & string>(type: K, detail: M[K]['detail']) => void;

type Listener = EventListenerOrEventListenerObject | null;

/** A base for a class whose events are those of map `M`, dispatched on `target`. */
export class TypedEvents<M extends EventMap<M>> {
  readonly #target: EventTarget;

  constructor(target: EventTarget) {
    this.#target = target;
  }

  addEventListener<K extends keyof M & string>(
    type: K,
    listener: (event: M[K]) => void,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(type: string, listener: Listener, options?: boolean | AddEventListenerOptions): void;
  addEventListener(
    type: string,
    listener: Listener | ((event: M[keyof M]) => void),
    options?: boolean | AddEventListenerOptions,
  ): void {
    this.#target.addEventListener(type, listener as Listener, options);
  }

  removeEventListener<K extends keyof M & string>(
    type: K,
    listener: (event: M[K]) => void,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(type: string, listener: Listener, options?: boolean | EventListenerOptions): void;
  removeEventListener(
    type: string,
    listener: Listener | ((event: M[keyof M]) => void),
    options?: boolean | EventListenerOptions,
  ): void {
    this.#target.removeEventListener(type, listener as Listener, options);
  }

  /** @internal Dispatches an event of the map (for the owner and its parts). */
  protected emit<K extends keyof M & string>(type: K, detail: M[K]['detail']): void {
    const spreads = type !== 'error';
    this.#target.dispatchEvent(new CustomEvent(type, { detail, bubbles: spreads, composed: spreads }));
  }
}
