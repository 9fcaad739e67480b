// fetchSources with a fake fetch: URL resolution, order, and failures as FacedataErrors.
import { describe, expect, it } from 'vitest';
import { FacedataError, fetchSources, applyUrlPrefix } from '../../src/facedata/index.js';

type FakeResponse = { ok: boolean; status: number; statusText: string; text: () => Promise<string> };

function fakeFetch(files: Record<string, string>, requested: string[] = []) {
  return async (url: string): Promise<FakeResponse> => {
    requested.push(url);
    if (url.includes('offline')) throw new TypeError('fetch failed');
    const body = files[url];
    return body === undefined
      ? { ok: false, status: 404, statusText: 'Not Found', text: async () => 'not here' }
      : { ok: true, status: 200, statusText: 'OK', text: async () => body };
  };
}

async function rejection(promise: Promise<unknown>): Promise<FacedataError> {
  try {
    await promise;
  } catch (e) {
    if (e instanceof FacedataError) return e;
    throw e;
  }
  throw new Error('expected a FacedataError');
}

describe('fetchSources', () => {
  it('resolves each URL against the prefix and returns the files in order', async () => {
    const requested: string[] = [];
    const fetch = fakeFetch({
      'https://example.com/faces/muscles.xml': '<facedata/>',
      'https://example.com/faces/extra/features.xml': '<facedata><feature/></facedata>',
    }, requested);
    const sources = await fetchSources(['muscles.xml', 'extra/features.xml'], { urlPrefix: 'https://example.com/faces/', fetch });
    expect(sources).toEqual([
      { xml: '<facedata/>', url: 'https://example.com/faces/muscles.xml' },
      { xml: '<facedata><feature/></facedata>', url: 'https://example.com/faces/extra/features.xml' },
    ]);
    expect(requested).toEqual(['https://example.com/faces/muscles.xml', 'https://example.com/faces/extra/features.xml']);
  });

  it('uses URLs as given without a prefix', async () => {
    const sources = await fetchSources(['face.xml'], { fetch: fakeFetch({ 'face.xml': '<facedata/>' }) });
    expect(sources).toEqual([{ xml: '<facedata/>', url: 'face.xml' }]);
  });

  it('names the URL and HTTP status of a failed response', async () => {
    const error = await rejection(fetchSources(['missing.xml'], { urlPrefix: 'https://example.com/f/', fetch: fakeFetch({}) }));
    expect(error.errors).toEqual([{
      file: 'https://example.com/f/missing.xml', line: 0, column: 0, element: '',
      message: 'could not be fetched: HTTP 404 Not Found',
    }]);
    expect(error.message).toBe('https://example.com/f/missing.xml: could not be fetched: HTTP 404 Not Found');
  });

  it('names the URL of a network failure', async () => {
    const error = await rejection(fetchSources(['offline.xml'], { fetch: fakeFetch({}) }));
    expect(error.message).toBe('offline.xml: could not be fetched: fetch failed');
    expect(error.errors[0]?.line).toBe(0);
  });
});

describe('applyUrlPrefix', () => {
  it('resolves like a browser against an absolute prefix', () => {
    expect(applyUrlPrefix('a.xml', 'https://example.com/faces/')).toBe('https://example.com/faces/a.xml');
    expect(applyUrlPrefix('../a.xml', 'https://example.com/faces/x/')).toBe('https://example.com/faces/a.xml');
    expect(applyUrlPrefix('/a.xml', 'https://example.com/faces/')).toBe('https://example.com/a.xml');
    expect(applyUrlPrefix('https://other.org/a.xml', 'https://example.com/faces/')).toBe('https://other.org/a.xml');
  });

  it('prepends a relative prefix, and leaves absolute URLs alone', () => {
    expect(applyUrlPrefix('a.xml', 'facedata/')).toBe('facedata/a.xml');
    expect(applyUrlPrefix('https://other.org/a.xml', 'facedata/')).toBe('https://other.org/a.xml');
    expect(applyUrlPrefix('/a.xml', 'facedata/')).toBe('/a.xml');
    expect(applyUrlPrefix('a.xml', '')).toBe('a.xml');
  });
});
