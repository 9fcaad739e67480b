// fetchSources with a fake fetch: URL resolution, order, failures as FacedataErrors, timeout and abort.
import { createServer, type IncomingMessage } from 'node:http';
import type { AddressInfo } from 'node:net';
import { afterEach, describe, expect, it, vi } from 'vitest';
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
    const fetch = fakeFetch(
      {
        'https://example.com/faces/muscles.xml': '<facedata/>',
        'https://example.com/faces/extra/features.xml': '<facedata><feature/></facedata>',
      },
      requested,
    );
    const sources = await fetchSources(['muscles.xml', 'extra/features.xml'], {
      urlPrefix: 'https://example.com/faces/',
      fetch,
    });
    expect(sources).toEqual([
      { xml: '<facedata/>', url: 'https://example.com/faces/muscles.xml' },
      { xml: '<facedata><feature/></facedata>', url: 'https://example.com/faces/extra/features.xml' },
    ]);
    expect(requested).toEqual([
      'https://example.com/faces/muscles.xml',
      'https://example.com/faces/extra/features.xml',
    ]);
  });

  it('uses URLs as given without a prefix', async () => {
    const sources = await fetchSources(['face.xml'], { fetch: fakeFetch({ 'face.xml': '<facedata/>' }) });
    expect(sources).toEqual([{ xml: '<facedata/>', url: 'face.xml' }]);
  });

  it('names the URL and HTTP status of a failed response', async () => {
    const error = await rejection(
      fetchSources(['missing.xml'], { urlPrefix: 'https://example.com/f/', fetch: fakeFetch({}) }),
    );
    expect(error.errors).toEqual([
      {
        file: 'https://example.com/f/missing.xml',
        line: 0,
        column: 0,
        element: '',
        message: 'could not be fetched: HTTP 404 Not Found',
      },
    ]);
    expect(error.message).toBe('https://example.com/f/missing.xml: could not be fetched: HTTP 404 Not Found');
  });

  it('names the URL of a network failure', async () => {
    const error = await rejection(fetchSources(['offline.xml'], { fetch: fakeFetch({}) }));
    expect(error.message).toBe('offline.xml: could not be fetched: fetch failed');
    expect(error.errors[0]?.line).toBe(0);
  });
});

type Init = { signal?: AbortSignal };
const never = <T>(): Promise<T> => new Promise<T>(() => {});

/** A fetch that answers `answers[url]` (or never), recording the signal each request got. */
function signalFetch(
  answers: Record<string, () => FakeResponse | Promise<FakeResponse>>,
  signals: Record<string, AbortSignal | undefined> = {},
) {
  return (url: string, init?: Init): Promise<FakeResponse> => {
    signals[url] = init?.signal;
    const answer = answers[url];
    return answer ? Promise.resolve(answer()) : never();
  };
}

const ok = (body: string): FakeResponse => ({ ok: true, status: 200, statusText: 'OK', text: async () => body });

async function abortRejection(promise: Promise<unknown>): Promise<unknown> {
  try {
    await promise;
  } catch (e) {
    return e;
  }
  throw new Error('expected a rejection');
}

describe('fetchSources: timeout', () => {
  afterEach(() => {
    vi.useRealTimers();
  });

  it('rejects with a FacedataError naming the URL when the fetch never answers, and aborts the fetch', async () => {
    const signals: Record<string, AbortSignal | undefined> = {};
    const error = await rejection(
      fetchSources(['slow.xml'], { urlPrefix: 'https://example.com/', fetch: signalFetch({}, signals), timeout: 30 }),
    );
    expect(error.errors).toEqual([
      {
        file: 'https://example.com/slow.xml',
        line: 0,
        column: 0,
        element: '',
        message: 'could not be fetched: no complete answer within 0.03 s',
      },
    ]);
    expect(signals['https://example.com/slow.xml']?.aborted).toBe(true);
  });

  it('names only the files still pending', async () => {
    const fetch = signalFetch({ 'done.xml': () => ok('<facedata/>') });
    const error = await rejection(fetchSources(['done.xml', 'a.xml', 'b.xml'], { fetch, timeout: 30 }));
    expect(error.errors.map((p) => p.file)).toEqual(['a.xml', 'b.xml']);
    expect(error.message).toBe('a.xml: could not be fetched: no complete answer within 0.03 s (and 1 more)');
  });

  it('times out a body stream that never ends', async () => {
    const body = new ReadableStream<Uint8Array>({ start: (c) => c.enqueue(new TextEncoder().encode('<facedata>')) });
    const fetch = signalFetch({ 'face.xml': () => ({ ...ok(''), text: never, body: body as never }) });
    const error = await rejection(fetchSources(['face.xml'], { fetch, timeout: 30 }));
    expect(error.message).toBe('face.xml: could not be fetched: no complete answer within 0.03 s');
  });

  it('times out a text() that never resolves', async () => {
    const signals: Record<string, AbortSignal | undefined> = {};
    const fetch = signalFetch({ 'face.xml': () => ({ ...ok(''), text: never }) }, signals);
    const error = await rejection(fetchSources(['face.xml'], { fetch, timeout: 30 }));
    expect(error.errors[0]).toMatchObject({ file: 'face.xml', line: 0 });
    expect(signals['face.xml']?.aborted).toBe(true);
  });

  it('defaults to 30 s for the whole load', async () => {
    vi.useFakeTimers();
    let settled = false;
    const load = fetchSources(['slow.xml'], { fetch: signalFetch({}) });
    load
      .catch(() => {})
      .finally(() => {
        settled = true;
      });
    await vi.advanceTimersByTimeAsync(29_999);
    expect(settled).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect((await rejection(load)).message).toBe('slow.xml: could not be fetched: no complete answer within 30 s');
  });

  it.each([0, Infinity])('has no timeout with timeout: %s', async (timeout) => {
    vi.useFakeTimers();
    const controller = new AbortController();
    let settled = false;
    const load = fetchSources(['slow.xml'], { fetch: signalFetch({}), timeout, signal: controller.signal });
    load
      .catch(() => {})
      .finally(() => {
        settled = true;
      });
    expect(vi.getTimerCount()).toBe(0);
    await vi.advanceTimersByTimeAsync(10 ** 9);
    expect(settled).toBe(false);
    controller.abort();
    expect((await abortRejection(load)) as Error).toMatchObject({ name: 'AbortError' });
  });

  it.each([-1, NaN, -Infinity, '100'])(
    'rejects timeout: %s with a TypeError naming the option, before fetching',
    async (timeout) => {
      const requested: string[] = [];
      const load = fetchSources(['a.xml'], {
        fetch: fakeFetch({ 'a.xml': '<facedata/>' }, requested),
        timeout: timeout as number,
      });
      await expect(load).rejects.toThrow(TypeError);
      await expect(load).rejects.toThrow(/timeout/);
      expect(requested).toEqual([]);
    },
  );

  it('leaves no timer behind when a load succeeds or fails', async () => {
    vi.useFakeTimers();
    const fetch = fakeFetch({ 'a.xml': '<facedata/>' });
    expect(await fetchSources(['a.xml'], { fetch, timeout: 60_000 })).toEqual([{ xml: '<facedata/>', url: 'a.xml' }]);
    expect(vi.getTimerCount()).toBe(0);
    await rejection(fetchSources(['missing.xml'], { fetch, timeout: 60_000 }));
    expect(vi.getTimerCount()).toBe(0);
  });

  it('cancels a real fetch from a server that never answers or never finishes the body', async () => {
    let closed: Promise<void>[] = [];
    const server = createServer((request: IncomingMessage, response) => {
      closed.push(new Promise((resolve) => request.socket.once('close', () => resolve())));
      if (request.url === '/body.xml') {
        response.writeHead(200, { 'content-type': 'application/xml' });
        response.write('<facedata>');
      }
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    try {
      const { port } = server.address() as AddressInfo;
      // On a loaded machine the timeout can end a load before the server has seen its
      // requests, which tests nothing: then again with a longer one.
      for (const timeout of [300, 1500, 5000, 30_000]) {
        closed = [];
        const error = await rejection(
          fetchSources(['silent.xml', 'body.xml'], { urlPrefix: `http://127.0.0.1:${port}/`, timeout }),
        );
        expect(error.errors.map((p) => p.message)).toEqual(
          Array(2).fill(`could not be fetched: no complete answer within ${timeout / 1000} s`),
        );
        if (closed.length === 2) break;
      }
      expect(closed).toHaveLength(2);
      await Promise.all(closed); // the client closed both connections (the test times out otherwise)
    } finally {
      server.closeAllConnections();
      server.close();
    }
  });
});

describe('fetchSources: signal', () => {
  it('rejects at once with an already-aborted signal, without fetching', async () => {
    const requested: string[] = [];
    const controller = new AbortController();
    controller.abort();
    const error = await abortRejection(
      fetchSources(['a.xml'], { fetch: fakeFetch({ 'a.xml': '<facedata/>' }, requested), signal: controller.signal }),
    );
    expect(error).toBe(controller.signal.reason);
    expect(error).toMatchObject({ name: 'AbortError' });
    expect(requested).toEqual([]);
  });

  it("rejects with the signal's AbortError when aborted during a fetch, and aborts the fetch", async () => {
    const signals: Record<string, AbortSignal | undefined> = {};
    const controller = new AbortController();
    const load = fetchSources(['a.xml'], { fetch: signalFetch({}, signals), signal: controller.signal });
    await new Promise((resolve) => setTimeout(resolve, 5));
    const reason = Object.assign(new Error('superseded'), { name: 'AbortError' });
    controller.abort(reason);
    expect(await abortRejection(load)).toBe(reason);
    expect(signals['a.xml']?.aborted).toBe(true);
  });

  it('rejects with a DOMException AbortError, not a FacedataError, for another reason, also during the body', async () => {
    const controller = new AbortController();
    const load = fetchSources(['a.xml'], {
      fetch: signalFetch({ 'a.xml': () => ({ ...ok(''), text: never }) }),
      signal: controller.signal,
    });
    await new Promise((resolve) => setTimeout(resolve, 5));
    controller.abort(new Error('some other reason'));
    const error = await abortRejection(load);
    expect(error).toBeInstanceOf(DOMException);
    expect(error).not.toBeInstanceOf(FacedataError);
    expect((error as DOMException).name).toBe('AbortError');
  });

  it("stops following the caller's signal once the load has ended", async () => {
    const signals: Record<string, AbortSignal | undefined> = {};
    const controller = new AbortController();
    await fetchSources(['a.xml'], {
      fetch: signalFetch({ 'a.xml': () => ok('<facedata/>') }, signals),
      signal: controller.signal,
    });
    controller.abort();
    expect(signals['a.xml']).toBeInstanceOf(AbortSignal);
    expect(signals['a.xml']?.aborted).toBe(false);
  });

  it('aborts the other fetches when one file fails', async () => {
    const signals: Record<string, AbortSignal | undefined> = {};
    const fetch = signalFetch(
      { 'missing.xml': () => ({ ok: false, status: 404, statusText: 'Not Found', text: async () => '' }) },
      signals,
    );
    const error = await rejection(fetchSources(['slow.xml', 'missing.xml'], { fetch }));
    expect(error.message).toBe('missing.xml: could not be fetched: HTTP 404 Not Found');
    expect(signals['slow.xml']?.aborted).toBe(true);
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
