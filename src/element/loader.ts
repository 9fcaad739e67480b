// A face's loads (loadFacedata, loadBuiltInFace): one in flight at most. A later one, setFace
// or destroy drops it: its fetches are cancelled and its promise rejects with an AbortError.
import { abortError, isAbort } from './errors.js';

export interface Loader {
  /** Whether a load is in flight. */
  readonly busy: boolean;
  /**
   * Runs a load, dropping the one in flight: `get` fetches (and may be dropped), then, once the
   * load has ended, `show` shows what it got. A failure (of either) that is not an abort goes
   * to `failed` before the promise rejects; a dropped load rejects with the drop's AbortError.
   * `dropped`: there is nothing to load into (the face was destroyed).
   */
  run<T, R>(
    get: (signal: AbortSignal) => Promise<T>,
    show: (got: T) => R,
    failed: (e: unknown) => void,
    dropped: string | false,
  ): Promise<R>;
  /** Drops the load in flight, if any. */
  drop(why: string): void;
}

export function createLoader(): Loader {
  let current: AbortController | undefined;
  const end = (controller: AbortController): void => {
    if (current === controller) current = undefined;
  };
  const loader: Loader = {
    get busy() {
      return current !== undefined;
    },
    async run(get, show, failed, dropped) {
      loader.drop('superseded by a later call');
      const controller = (current = new AbortController());
      const { signal } = controller;
      if (dropped) loader.drop(dropped);
      try {
        signal.throwIfAborted();
        const got = await get(signal);
        end(controller);
        return show(got);
      } catch (e) {
        if (!signal.aborted) {
          end(controller);
          failed(e);
        } else if (!isAbort(e)) {
          throw signal.reason; // it failed after being dropped: say only that
        }
        throw e;
      }
    },
    drop(why) {
      current?.abort(abortError(`loadFacedata: ${why}`));
      current = undefined;
    },
  };
  return loader;
}
