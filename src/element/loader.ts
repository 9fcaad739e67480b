// A face's loads (loadFacedata, loadBuiltInFace, loadIdentity): one in flight at most. A later one, setFace or destroy
// drops it: its fetches are cancelled and its promise rejects with an AbortError. A load that ends says so: the
// options' onLoadEnd, then `loadcomplete` or `error`.
import { compileFace } from '../core/compile.js';
import type { Face } from '../core/types.js';
import { asError, abortError, isAbort } from './errors.js';
import type { Emit } from './events.js';
import type { GrimaceEventMap, GrimaceOptions } from './grimace-types.js';

/** What a load gets: the face, and the URLs it was read from ([] for a face made here). */
export type Got = [face: Face, urls: string[]];

export interface Loader {
  /** Whether a load is in flight. */
  readonly busy: boolean;
  /**
   * Runs a load, dropping the one in flight: `get` fetches (and may be dropped), then, once the load has ended, `show`
   * shows the face it got. A failure (of either) that is not an abort is said before the promise rejects; a dropped
   * load rejects with the drop's AbortError. `dropped`: there is nothing to load into (the face was destroyed).
   */
  run(get: (signal: AbortSignal) => Promise<Got>, show: (face: Face) => void, dropped: string | false): Promise<Face>;
  /** Drops the load in flight, if any (`why`: superseded by a later call). */
  drop(why?: string | false): void;
}

export function createLoader(options: GrimaceOptions, emit: Emit<GrimaceEventMap>): Loader {
  let current: AbortController | undefined;
  const end = (controller: AbortController): void => {
    if (current === controller) current = undefined;
  };
  const loader: Loader = {
    get busy() {
      return current !== undefined;
    },
    async run(get, show, dropped) {
      loader.drop();
      const controller = (current = new AbortController());
      const { signal } = controller;
      if (dropped) loader.drop(dropped);
      try {
        signal.throwIfAborted();
        const [face, urls] = await get(signal);
        signal.throwIfAborted(); // dropped while it fetched: it shows nothing
        end(controller);
        show(face);
        options.onLoadEnd?.(true);
        emit('loadcomplete', { face, urls });
        return face;
      } catch (e) {
        if (!signal.aborted) {
          end(controller);
          options.onLoadEnd?.(false);
          emit('error', asError(e));
        } else if (!isAbort(e)) {
          throw signal.reason; // it failed after being dropped: say only that
        }
        throw e;
      }
    },
    drop(why) {
      current?.abort(abortError(`loadFacedata: ${why || 'superseded by a later call'}`));
      current = undefined;
    },
  };
  return loader;
}

/** A load of the Facedata files at `urls` (the reader loads with the first one), compiled. */
export const facedataLoad =
  (urls: unknown, urlPrefix: string | undefined, fetch: GrimaceOptions['fetch']) =>
  async (signal: AbortSignal): Promise<Got> => {
    // The Facedata reader (fetching, the XML parser, the URLs' check) loads with the first loadFacedata.
    const { facedataUrls, fetchFacedata } = await import('./facedata-reader.js');
    const given = facedataUrls(urls);
    signal.throwIfAborted();
    return [compileFace(await fetchFacedata(given, { urlPrefix, fetch, signal })), given];
  };

/** A load of a face made here (a built-in face, an identity). */
export const madeLoad = (make: () => Promise<Face>) => async (): Promise<Got> => [await make(), []];
