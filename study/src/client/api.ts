// Requests from the pages. A request that cannot reach the server, or that the server could
// not do (5xx, 408, 429), is tried again with growing waits until it gets an answer; a
// refusal (other 4xx) is final and carries the server's message.

export class ApiError extends Error {
  override readonly name = 'ApiError';
  constructor(
    readonly status: number,
    message: string,
  ) {
    super(message);
  }
}

export interface RetryOptions {
  /** Told before each wait: seconds until the next try, and why (`status` 0: no connection). */
  readonly onWait?: (seconds: number, reason: string, status: number) => void;
  readonly headers?: Record<string, string>;
  /** Give up (throw) after this many tries; default: never. */
  readonly tries?: number;
}

const sleep = (ms: number): Promise<void> => new Promise((r) => setTimeout(r, ms));

export async function request<T>(
  method: string,
  url: string,
  body?: unknown,
  options: RetryOptions = {},
): Promise<{ status: number; data: T }> {
  for (let attempt = 0; ; attempt++) {
    let reason: string;
    let status = 0;
    try {
      const res = await fetch(url, {
        method,
        headers: { ...(body !== undefined && { 'Content-Type': 'application/json' }), ...options.headers },
        ...(body !== undefined && { body: JSON.stringify(body) }),
        signal: AbortSignal.timeout(15_000),
        cache: 'no-store',
      });
      const text = await res.text();
      const data = text && (res.headers.get('content-type') ?? '').includes('json') ? JSON.parse(text) : text;
      if (res.ok) return { status: res.status, data: data as T };
      const message =
        (data && typeof data === 'object' && 'error' in data ? String(data.error) : '') || `HTTP ${res.status}`;
      if (res.status < 500 && res.status !== 408 && res.status !== 429) throw new ApiError(res.status, message);
      reason = `the server answered ${res.status}`;
      status = res.status;
    } catch (e) {
      if (e instanceof ApiError) throw e;
      reason = 'no connection to the server';
    }
    if (options.tries !== undefined && attempt + 1 >= options.tries) throw new ApiError(0, reason);
    const ms = Math.min(500 * 2 ** attempt, 8000);
    options.onWait?.(ms / 1000, reason, status);
    await sleep(ms);
  }
}
