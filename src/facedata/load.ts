// Fetching Facedata files. Kept apart from reading so that reading stays synchronous and pure.

import { FacedataError } from './errors.js';
import { LIMITS } from './xml.js';

/** What the loader uses of a fetch Response; with a `body` stream, an oversized file is not read to the end. */
export type LoadResponse = Pick<Response, 'ok' | 'status' | 'statusText' | 'text'> & Partial<Pick<Response, 'body' | 'headers'>>;

export interface LoadOptions {
  /** Prepended to (resolved against) every URL: a directory, ending in '/'. */
  readonly urlPrefix?: string;
  /** Defaults to globalThis.fetch. */
  readonly fetch?: (url: string) => Promise<LoadResponse>;
}

/** Fetches the files in order; a failure is a FacedataError naming the URL (line 0). */
export async function fetchSources(
  urls: readonly string[],
  { urlPrefix, fetch = globalThis.fetch }: LoadOptions = {},
): Promise<{ xml: string; url: string }[]> {
  const resolved = urls.map((url) => applyUrlPrefix(url, urlPrefix));
  return Promise.all(resolved.map(async (url) => {
    const fail = (message: string): FacedataError =>
      new FacedataError([{ file: url, line: 0, column: 0, element: '', message }]);
    let response;
    try {
      response = await fetch(url);
    } catch (e) {
      throw fail(`could not be fetched: ${e instanceof Error ? e.message : String(e)}`);
    }
    if (!response.ok) {
      throw fail(`could not be fetched: HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`);
    }
    try {
      return { xml: await readText(response, fail), url };
    } catch (e) {
      if (e instanceof FacedataError) throw e;
      throw fail(`could not be read: ${e instanceof Error ? e.message : String(e)}`); // e.g. the connection dropped
    }
  }));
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
  if (!body || typeof body.getReader !== 'function' || typeof TextDecoder !== 'function' || typeof document !== 'undefined') return response.text();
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
    return /^[a-z][a-z0-9+.-]*:|^\//i.test(url) ? url : prefix + url;
  }
}
