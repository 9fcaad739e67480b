// Fetching Facedata files. Kept apart from reading so that reading stays synchronous and pure.

import { FacedataError } from './errors.js';
import { LIMITS } from './xml.js';

/** What the loader uses of a fetch Response; with a `body` stream, an oversized file is not read to the end. */
export type LoadResponse = Pick<Response, 'ok' | 'status' | 'statusText' | 'text'> &
  Partial<Pick<Response, 'body' | 'headers'>>;

/** How fetchSources and loadFacedata fetch a face's files. */
export interface LoadOptions {
  /** Prepended to (resolved against) every URL: a directory, ending in '/'. */
  readonly urlPrefix?: string;
  /** Defaults to globalThis.fetch. Gets a signal that aborts when the load times out, is aborted, or fails. */
  readonly fetch?: (url: string, init?: { signal?: AbortSignal }) => Promise<LoadResponse>;
  /** Milliseconds for the whole load, all files (default 30000; 0 or Infinity: no limit). */
  readonly timeout?: number;
  /** Aborting it rejects the load with an AbortError (not a FacedataError) and aborts the fetches. */
  readonly signal?: AbortSignal;
}

/**
 * Fetches the files in order; a failure, or no complete answer within `timeout`, is a
 * FacedataError naming the URL(s) (line 0). An aborted `signal` rejects with an AbortError.
 */
export async function fetchSources(
  urls: readonly string[],
  { urlPrefix, fetch = globalThis.fetch, timeout = 30_000, signal }: LoadOptions = {},
): Promise<{ xml: string; url: string }[]> {
  if (typeof timeout !== 'number' || !(timeout >= 0)) {
    throw new TypeError(
      `fetchSources: the timeout option must be a number of milliseconds ≥ 0 (0 or Infinity: none), not ${String(timeout)}`,
    );
  }
  if (signal?.aborted) throw abortError(signal);
  const resolved = urls.map((url) => applyUrlPrefix(url, urlPrefix));
  const done = resolved.map(() => false);
  const problem = (file: string, message: string) => ({ file, line: 0, column: 0, element: '', message });

  // One signal for the timer, the caller's signal and a failed file; racing it also ends a load
  // whose custom fetch ignores the signal.
  const controller = new AbortController();
  const aborted = new Promise<never>((_, reject) => {
    controller.signal.addEventListener('abort', () => reject(controller.signal.reason), { once: true });
  });
  aborted.catch(() => {}); // only the race below reports it
  const onAbort = (): void => controller.abort(abortError(signal!));
  signal?.addEventListener('abort', onAbort, { once: true });
  const timedOut = (): FacedataError =>
    new FacedataError(
      resolved
        .filter((_, i) => !done[i])
        .map((url) => problem(url, `could not be fetched: no complete answer within ${timeout / 1000} s`)),
    );
  // Capped because setTimeout fires at once beyond 2^31 - 1 ms (about 25 days).
  const timer =
    timeout > 0 && timeout !== Infinity
      ? setTimeout(() => controller.abort(timedOut()), Math.min(timeout, 2 ** 31 - 1))
      : undefined;

  const files = Promise.all(
    resolved.map(async (url, i) => {
      const fail = (message: string): FacedataError => new FacedataError([problem(url, message)]);
      let response;
      try {
        response = await fetch(url, { signal: controller.signal });
      } catch (e) {
        throw fail(`could not be fetched: ${e instanceof Error ? e.message : String(e)}`);
      }
      if (!response.ok) {
        throw fail(
          `could not be fetched: HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`,
        );
      }
      try {
        const xml = await readText(response, fail);
        done[i] = true;
        return { xml, url };
      } catch (e) {
        if (e instanceof FacedataError) throw e;
        throw fail(`could not be read: ${e instanceof Error ? e.message : String(e)}`); // e.g. the connection dropped
      }
    }),
  );
  try {
    return await Promise.race([files, aborted]);
  } catch (e) {
    controller.abort(); // one failed file ends the load: stop fetching the others
    throw e;
  } finally {
    clearTimeout(timer);
    signal?.removeEventListener('abort', onAbort);
  }
}

/** The caller's reason when it is an AbortError, so callers can tell an abort from a failure. */
function abortError(signal: AbortSignal): Error {
  const reason: unknown = signal.reason;
  return reason instanceof Error && reason.name === 'AbortError'
    ? reason
    : new DOMException('The Facedata load was aborted', 'AbortError');
}

/**
 * The body as text, refusing files over LIMITS.sourceLength characters without reading them
 * whole: by Content-Length when given, and outside a page also by stopping the stream (a
 * hostile server may send without end). In a page the body is read with text(): Chromium
 * reports a fetch whose body a script streamed to the end as failed (net::ERR_ABORTED), often.
 * Decodes UTF-8, as Response.text() does.
 */
async function readText(response: LoadResponse, fail: (message: string) => FacedataError): Promise<string> {
  const limit = LIMITS.sourceLength;
  const tooLong = `is longer than ${limit} characters (the limit); not read further`;
  const bytes = Number(response.headers?.get('content-length') ?? NaN);
  // UTF-8 takes at most 4 bytes per character (counted in UTF-16 units, as the limit is).
  if (bytes > 4 * limit) throw fail(tooLong);
  const body = response.body;
  if (
    !body ||
    typeof body.getReader !== 'function' ||
    typeof TextDecoder !== 'function' ||
    typeof document !== 'undefined'
  )
    return response.text();
  const reader = body.getReader();
  const decoder = new TextDecoder();
  let text = '';
  for (;;) {
    const { done, value } = await reader.read();
    text += done ? decoder.decode() : decoder.decode(value, { stream: true });
    if (text.length > limit) {
      reader.cancel().catch(() => {});
      throw fail(tooLong);
    }
    if (done) return text;
  }
}

/**
 * urlPrefix + url, resolved as a browser would (render/url.ts resolveUrl, by contrast, resolves
 * against a file's URL). Without an absolute prefix (in Node, a relative one) the prefix is
 * simply prepended, so 'facedata/' + 'eyes.xml' stays 'facedata/eyes.xml'.
 */
export function applyUrlPrefix(url: string, prefix: string | undefined): string {
  if (prefix === undefined || prefix === '') return url;
  try {
    return new URL(url, prefix).href;
  } catch {
    // Safe: both branches anchored, one class under one quantifier, ended by ":" (not in it): linear.
    return /^[a-z][a-z0-9+.-]*:|^\//i.test(url) ? url : prefix + url;
  }
}
