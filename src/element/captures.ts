// A face's captures in flight. Each has CAPTURE_TIMEOUT_MS in all; abort() drops them. The
// capture code itself (capture.ts) loads on the first capture, not with the element. A capture
// that ends says so: `capturecomplete` or `error`.
import type { CaptureRequest } from './capture.js';
import { abortError, asError, isAbort } from './errors.js';
import type { Emit } from './events.js';
import type { CaptureFormat, GrimaceEventMap } from './grimace-types.js';

/** How long a capture() may take in all (overlay fetches, the capture code, decoding): 10 s. */
export const CAPTURE_TIMEOUT_MS = 10_000;

/** What a capture takes from the face, at its start. */
export type CaptureSnapshot = Omit<CaptureRequest, 'signal' | 'waiting'>;

export interface Captures {
  /**
   * Captures what `snapshot` gives (taken now, however long the capture code takes to arrive),
   * and says `capturecomplete` before the promise resolves. A failure that is not an abort is
   * said (`error`) before it rejects; `dropped`: the face was destroyed (an AbortError).
   */
  run(snapshot: () => CaptureSnapshot, dropped: boolean): Promise<Blob>;
  /** Drops the captures in flight: they reject with an AbortError whose message ends in `why`. */
  abort(why: string): void;
}

export function createCaptures(emit: Emit<GrimaceEventMap>): Captures {
  /** Aborting one cancels its overlay fetches and rejects its promise. */
  const inFlight = new Set<AbortController>();
  return {
    async run(snapshot, dropped) {
      const controller = new AbortController();
      const { signal } = controller;
      if (dropped) controller.abort(abortError('capture: the face was destroyed'));
      /** What the capture is waiting for now ("the overlay image <url>"), for the timeout's message. */
      const waiting = new Set<string>();
      const timer = setTimeout(() => {
        const what = waiting.size ? [...waiting].join(', ') : 'the capture to finish';
        const message = `capture: not done within ${CAPTURE_TIMEOUT_MS / 1000} s, still waiting for ${what}`;
        controller.abort(new DOMException(message, 'TimeoutError')); // an Error, as AbortSignal.timeout's
      }, CAPTURE_TIMEOUT_MS);
      inFlight.add(controller);
      try {
        signal.throwIfAborted();
        const request: CaptureRequest = { ...snapshot(), signal, waiting };
        waiting.add('the capture code');
        // The capture code may not arrive: the abort (the timeout among them) rejects without it.
        const aborted = new Promise<never>((_, reject) =>
          signal.addEventListener('abort', () => reject(signal.reason), { once: true }),
        );
        const { captureFile } = await Promise.race([import('./capture.js'), aborted]);
        waiting.delete('the capture code');
        const blob = await captureFile(request);
        signal.throwIfAborted();
        emit('capturecomplete', { format: request.format as CaptureFormat, blob }); // checked by captureFile
        return blob;
      } catch (e) {
        // Once aborted, the abort's reason is the outcome (whatever the work failed with after it).
        const error: unknown = signal.aborted ? signal.reason : e;
        if (!isAbort(error)) emit('error', asError(error));
        throw error;
      } finally {
        clearTimeout(timer);
        inFlight.delete(controller);
      }
    },
    abort(why) {
      for (const c of [...inFlight]) c.abort(abortError(`capture: ${why}`));
      inFlight.clear();
    },
  };
}
