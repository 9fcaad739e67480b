// The canvas renderer's frame cache: pictures of whole faces, keyed by what decides them (the
// face data and theme, the pixel size, and the muscle tensions quantised to 1/4096 — a step of
// a few hundredths of a pixel, which nobody can see), shared by every face on the page, least
// recently used first out, within a memory budget. A frame is kept only when it is asked for a
// second time, so faces in the middle of a fade (a new frame every time) never fill it.

type Bitmap = HTMLCanvasElement | OffscreenCanvas;

/**
 * What `FrameCache.stats` reports: lookups that hit and missed, the pictures kept and their bytes, the budget, and the
 * pictures dropped for it.
 */
export interface FrameCacheStats {
  readonly hits: number;
  readonly misses: number;
  readonly entries: number;
  /** Bytes of the pictures kept (4 per pixel). */
  readonly bytes: number;
  readonly maxBytes: number;
  readonly evictions: number;
}

/** Steps per unit of tension in a key. */
const QUANTUM = 4096;
/** Keys remembered as seen once, waiting for a second request. */
const SEEN_LIMIT = 4096;

/**
 * Pictures of whole faces that canvas faces share, drawn once and copied when a face shows the same frame again;
 * `sharedFrameCache` is the page's one.
 */
export class FrameCache {
  #maxBytes: number;
  #bytes = 0;
  #hits = 0;
  #misses = 0;
  #evictions = 0;
  readonly #entries = new Map<string, { readonly bitmap: Bitmap; readonly bytes: number }>();
  readonly #seen = new Set<string>();

  /** `maxBytes`: the memory the pictures may take (default 64 MB: about 160 faces of 200 × 240 CSS pixels at 2×). */
  constructor(maxBytes = 64 * 1024 * 1024) {
    this.#maxBytes = checkBytes(maxBytes);
  }

  get maxBytes(): number {
    return this.#maxBytes;
  }
  set maxBytes(bytes: number) {
    this.#maxBytes = checkBytes(bytes);
    this.#evict();
  }

  /** The key of a picture: face data and theme (`program`), pixel size and scale, tensions. */
  key(program: string, width: number, height: number, scale: number, tensions: Float64Array): string {
    let key = `${program}|${width}x${height}@${Math.round(scale * 1e4)}|`;
    for (let i = 0; i < tensions.length; i++) key += Math.round(tensions[i]! * QUANTUM) + ',';
    return key;
  }

  get(key: string): Bitmap | undefined {
    const entry = this.#entries.get(key);
    if (!entry) {
      this.#misses++;
      return undefined;
    }
    this.#hits++;
    this.#entries.delete(key); // most recently used: last
    this.#entries.set(key, entry);
    return entry.bitmap;
  }

  /** Whether a picture for `key` should be kept: true on its second request. */
  admit(key: string): boolean {
    if (this.#seen.delete(key)) return true;
    this.#seen.add(key);
    if (this.#seen.size > SEEN_LIMIT) this.#seen.delete(this.#seen.values().next().value!);
    return false;
  }

  set(key: string, bitmap: Bitmap, bytes: number): void {
    if (bytes > this.#maxBytes) return;
    const old = this.#entries.get(key);
    if (old) this.#drop(key, old);
    this.#entries.set(key, { bitmap, bytes });
    this.#bytes += bytes;
    this.#evict();
  }

  clear(): void {
    for (const [key, entry] of [...this.#entries]) this.#drop(key, entry);
    this.#seen.clear();
  }

  /** Counts since the last resetStats(). */
  get stats(): FrameCacheStats {
    return {
      hits: this.#hits,
      misses: this.#misses,
      entries: this.#entries.size,
      bytes: this.#bytes,
      maxBytes: this.#maxBytes,
      evictions: this.#evictions,
    };
  }

  resetStats(): void {
    this.#hits = this.#misses = this.#evictions = 0;
  }

  #evict(): void {
    for (const [key, entry] of this.#entries) {
      if (this.#bytes <= this.#maxBytes) break;
      this.#drop(key, entry);
      this.#evictions++;
    }
  }

  #drop(key: string, entry: { readonly bitmap: Bitmap; readonly bytes: number }): void {
    this.#entries.delete(key);
    this.#bytes -= entry.bytes;
    // Free the pixels now rather than at the next garbage collection.
    entry.bitmap.width = 0;
    entry.bitmap.height = 0;
  }
}

function checkBytes(bytes: number): number {
  if (typeof bytes !== 'number' || !(bytes >= 0) || !Number.isFinite(bytes))
    throw new TypeError(`FrameCache: maxBytes must be a number of bytes, 0 or more; got ${String(bytes)}`);
  return bytes;
}

/** The frame cache every canvas face and crowd on the page shares. */
export const sharedFrameCache = new FrameCache();
