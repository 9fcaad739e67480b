// Fetching Facedata files. Kept apart from reading so that reading stays synchronous and pure.

import { FacedataError } from './errors.js';

export interface LoadOptions {
  /** Prepended to (resolved against) every URL: a directory, ending in '/'. */
  readonly urlPrefix?: string;
  /** Defaults to globalThis.fetch. */
  readonly fetch?: (url: string) => Promise<Pick<Response, 'ok' | 'status' | 'statusText' | 'text'>>;
}

/** Fetches the files in order; a failure is a FacedataError naming the URL (line 0). */
export async function fetchSources(
  urls: readonly string[],
  { urlPrefix, fetch = globalThis.fetch }: LoadOptions = {},
): Promise<{ xml: string; url: string }[]> {
  const resolved = urls.map((url) => resolveUrl(url, urlPrefix));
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
    return { xml: await response.text(), url };
  }));
}

/**
 * Resolves like a browser would. Without an absolute base (in Node, a relative prefix) the
 * prefix is simply prepended, so 'facedata/' + 'eyes.xml' stays 'facedata/eyes.xml'.
 */
export function resolveUrl(url: string, prefix: string | undefined): string {
  if (prefix === undefined || prefix === '') return url;
  try {
    return new URL(url, prefix).href;
  } catch {
    return /^[a-z][a-z0-9+.-]*:|^\//i.test(url) ? url : prefix + url;
  }
}
