// One requestAnimationFrame loop shared by every face on the page. A face with something to
// animate adds itself; its tick returns false when it is done and it leaves the loop. With no
// faces in it the loop stops (no frame is requested).

export interface TickerClient {
  /** Called once per animation frame with the frame's timestamp (ms); false = done, leave the loop. */
  tick(now: number): boolean;
}

export interface Ticker {
  add(client: TickerClient): void;
  remove(client: TickerClient): void;
  has(client: TickerClient): boolean;
}

type RequestFrame = (cb: (now: number) => void) => number;
type CancelFrame = (handle: number) => void;

/** A ticker over the given frame functions (tests pass fakes; the page's is `ticker`). */
export function createTicker(
  request: RequestFrame = (cb) => globalThis.requestAnimationFrame(cb),
  cancel: CancelFrame = (h) => globalThis.cancelAnimationFrame(h),
  onError: (e: unknown) => void = (e) =>
    queueMicrotask(() => {
      throw e;
    }),
): Ticker {
  const clients = new Set<TickerClient>();
  let handle = 0;
  let requested = false;
  /** Inside the loop, add/remove leave the next frame request to the end of the loop. */
  let looping = false;

  const loop = (now: number): void => {
    looping = true;
    // Set iteration visits clients added during the loop and skips removed ones.
    for (const c of clients) {
      let keep = false;
      try {
        keep = c.tick(now);
      } catch (e) {
        onError(e); // one face's bug must not stop the others
      }
      if (!keep) clients.delete(c);
    }
    looping = false;
    // Exactly one request per frame: a face that starts a fade during the loop (from an event
    // listener) must not request a second loop, or every frame would run all faces twice, then
    // three times… (the 100-face benchmark showed it).
    requested = clients.size > 0;
    if (requested) handle = request(loop);
  };

  return {
    add(client) {
      clients.add(client);
      if (!requested && !looping) {
        requested = true;
        handle = request(loop);
      }
    },
    remove(client) {
      clients.delete(client);
      if (clients.size === 0 && requested && !looping) {
        requested = false;
        cancel(handle);
      }
    },
    has: (client) => clients.has(client),
  };
}

let shared: Ticker | undefined;

/** The page's ticker, created on first use (importing this module touches no DOM). */
export function sharedTicker(): Ticker {
  return (shared ??= createTicker());
}
