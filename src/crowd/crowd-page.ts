// What a crowd needs of its page, for either kind of crowd: its canvas options checked, its
// label and colours, where it is, the pointer, reduced motion, the pixel ratio and whether it is shown.
import type { Face } from '../core/types.js';
import { fail } from '../core/check.js';
import { FrameCache } from '../render/frame-cache.js';
import { cssTheme } from '../element/css-theme.js';
import type { CrowdOptions } from './crowd-types.js';
import type { CrowdLife } from './crowd-life.js';

/** The most device pixels per CSS pixel a crowd draws at, as capture allows. */
export const MAX_CROWD_PIXEL_RATIO = 8;

/**
 * A crowd's options that decide its canvases, checked at the call: `pixelRatio` a number above 0
 * and at most 8, or undefined (the display's); `cache` a FrameCache, false, or undefined.
 */
export function checkCrowdOptions(fn: string, options: CrowdOptions): void {
  if (typeof options !== 'object' || options === null) fail(fn, 'options', 'an object', options);
  const { pixelRatio, cache } = options as { pixelRatio?: unknown; cache?: unknown };
  if (
    pixelRatio !== undefined &&
    !(typeof pixelRatio === 'number' && pixelRatio > 0 && pixelRatio <= MAX_CROWD_PIXEL_RATIO)
  ) {
    fail(
      fn,
      'pixelRatio',
      `a number above 0 and at most ${MAX_CROWD_PIXEL_RATIO} (device pixels per CSS pixel)`,
      pixelRatio,
    );
  }
  if (cache !== undefined && cache !== false && !(cache instanceof FrameCache))
    fail(fn, 'cache', 'a FrameCache (new FrameCache(maxBytes)), or false for none', cache);
}

/**
 * Gives a crowd's `host` role="img" (unless it has a role) and returns what labels it with the
 * count of its faces (unless the page gave it a label of its own).
 */
export function countLabel(host: Element): (count: number) => void {
  const own = host.hasAttribute('aria-label');
  if (!host.hasAttribute('role')) host.setAttribute('role', 'img');
  return (count) => {
    if (!own) host.setAttribute('aria-label', count === 1 ? '1 face' : `${count} faces`);
  };
}

/** A crowd face's colours: its host's --grimace-* CSS (once the host is in a page), then its own. */
export function crowdTheme(
  host: Element,
  face: Face,
  own: Readonly<Record<string, string>> | undefined,
): Record<string, string> {
  return { ...(host.isConnected ? cssTheme(host, face) : {}), ...own };
}

/** Where an element's content starts on the page: inside its border (a crowd's boxes are drawn from there). */
export function contentOrigin(el: Element): { x: number; y: number } {
  const r = el.getBoundingClientRect();
  return { x: r.left + el.clientLeft, y: r.top + el.clientTop };
}

/**
 * The faces of one crowd that follow the pointer: one pointermove listener on `doc`, there only
 * while some face follows. Returns what adds or takes away a face's aim, and what ends it all.
 */
export function pointerFollowers(doc: Document): {
  follow(aim: (px: number, py: number) => void, on: boolean): void;
  destroy(): void;
} {
  const aims = new Set<(px: number, py: number) => void>();
  let ended = false;
  const onMove = (e: PointerEvent): void => {
    for (const aim of aims) aim(e.clientX, e.clientY);
  };
  const listen = (): void =>
    doc[aims.size > 0 ? 'addEventListener' : 'removeEventListener']('pointermove', onMove as EventListener);
  return {
    follow(aim, on) {
      if (on && !ended) aims.add(aim);
      else aims.delete(aim);
      listen();
    },
    destroy() {
      ended = true; // a face of a destroyed crowd follows nothing
      aims.clear();
      listen();
    },
  };
}

const REDUCED = '(prefers-reduced-motion: reduce)';
export const reducedMotion = (): boolean => typeof matchMedia === 'function' && matchMedia(REDUCED).matches;

/** Calls `onChange` when prefers-reduced-motion changes; returns what stops watching. */
export function watchMotion(onChange: () => void): () => void {
  if (typeof matchMedia !== 'function') return () => {};
  const query = matchMedia(REDUCED);
  query.addEventListener('change', onChange);
  return () => query.removeEventListener('change', onChange);
}

/**
 * Watches whether `el` is shown: on screen (an IntersectionObserver) in a page that is not
 * hidden. Calls `onChange` when that changes (at once if the page is hidden now); returns
 * what stops watching.
 */
export function watchShown(el: Element, onChange: (shown: boolean) => void): () => void {
  const doc = el.ownerDocument;
  let onScreen = true,
    shown = true;
  const update = (): void => {
    const now = onScreen && doc.visibilityState !== 'hidden';
    if (now === shown) return;
    shown = now;
    onChange(shown);
  };
  const io =
    typeof IntersectionObserver === 'function'
      ? new IntersectionObserver((entries) => {
          onScreen = entries[entries.length - 1]!.isIntersecting;
          update();
        })
      : null;
  io?.observe(el);
  doc.addEventListener('visibilitychange', update);
  update();
  return () => {
    io?.disconnect();
    doc.removeEventListener('visibilitychange', update);
  };
}

/**
 * Calls `onChange` when the display's pixel ratio changes (a zoom, or a move to another display); returns what stops
 * watching.
 */
export function watchResolution(el: Element, onChange: () => void): () => void {
  let query: MediaQueryList | null = null;
  const changed = (): void => {
    query?.removeEventListener('change', changed);
    watch();
    onChange();
  };
  const watch = (): void => {
    const view = el.ownerDocument.defaultView;
    if (!view?.matchMedia) return;
    query = view.matchMedia(`(resolution: ${view.devicePixelRatio}dppx)`);
    query.addEventListener('change', changed);
  };
  watch();
  return () => query?.removeEventListener('change', changed);
}

/**
 * A crowd's watch on its page (watchPage): whether it is paused now, what its faces follow the pointer with, and what
 * ends the watch.
 */
export interface PageWatch {
  readonly paused: boolean;
  readonly follow: ReturnType<typeof pointerFollowers>['follow'];
  destroy(): void;
}

/**
 * What every crowd watches on its page, for `host` and its `faces`: reduced motion (their life
 * follows it), the pointer (for faces that follow it), and whether the crowd is shown (life
 * pauses off screen and in a hidden page: each face's clock stops, then `onPause` tells the crowd).
 */
export function watchPage(
  host: Element,
  faces: () => Iterable<{ readonly life: CrowdLife }>,
  onPause: (paused: boolean) => void,
): PageWatch {
  let paused = false;
  const unmotion = watchMotion(() => {
    for (const m of faces()) m.life.remotion();
  });
  const followers = pointerFollowers(host.ownerDocument);
  const unwatch = watchShown(host, (shown) => {
    paused = !shown;
    const now = performance.now();
    for (const m of faces()) m.life.setPaused(paused, now);
    onPause(paused);
  });
  return {
    get paused() {
      return paused;
    },
    follow: followers.follow,
    destroy() {
      unwatch();
      unmotion();
      followers.destroy();
    },
  };
}
