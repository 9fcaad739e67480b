// Gaze and idle life for one Grimace (and so one <grimace-face>): where the eyes look (lookAt,
// following the pointer) and the life engine's blinks, gaze shifts and breathing, written
// into an overlay on the face's state each frame. Loaded on first use (lookAt, setLife, the
// `gaze` and `alive` attributes), not with the light entry. It costs nothing while there is
// nothing to do: no frames, and its listeners and observer only while life or pointer
// following is on. Life pauses off screen and in a hidden page, and under
// prefers-reduced-motion keeps only slower blinks (docs/life.md).
import { BLINK, createLife, type Life, type LifeSample, type LifeSettings } from '../life/life.js';
import { eyeLine, eyesIn, gazeTowards } from '../core/gaze.js';
import { fail } from '../core/check.js';
import { NUMBER, clip } from '../facedata/emotion-syntax.js';
import { overlayOf, type Overlay } from './overlay.js';
import type { FaceState } from './state.js';
import type { LifeOptions, PagePoint } from './grimace-types.js';
import type { Part, PartHost } from './part.js';
import { fadeMs, fadeProgress } from './fade.js';

/** What the controller needs of its Grimace. */
export type LifeHost = Omit<PartHost, 'api'>;

export interface LifeController extends Part {
  /**
   * Grimace's lookAt, its arguments checked here: (x, y, fadeTime), (point, fadeTime), ('pointer') or (the `gaze`
   * attribute's text, fadeTime).
   */
  lookAt(x: unknown, y: unknown, fadeTime: unknown): void;
  setLife(options: LifeOptions | false): void;
}

/** How far breathing moves the face, up and down, as a share of its height. */
export const BREATH_SHARE = 0.004;
/** How long the eyes take to catch up with the pointer (a short sweep, like a saccade's), in ms. */
export const FOLLOW_MS = 90;
const WHO = 'setLife(options)';

const reducedMotion = (): boolean =>
  typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

export function createLifeController(host: LifeHost, defaultSeed: string): LifeController {
  let state: FaceState | null = null;
  let overlay: Overlay | null = null;
  let blinkChannel = -1; // the overlay's AU45 (−1: the face has none)
  // The gaze: a fade from → to, eased out (like the fades of expressions).
  let fromX = 0,
    fromY = 0,
    toX = 0,
    toY = 0,
    start = 0,
    duration = 0,
    restart = false;
  let curX = 0,
    curY = 0;
  // Pointer following: the last pointer position, waiting for the next frame.
  let following = false,
    pointerX = 0,
    pointerY = 0,
    pointerNew = false;
  // Life: the engine, its clock (ms of life shown; it stands still while paused), the last frame's time.
  let life: Life | null = null;
  let clock = 0,
    frozen = false,
    last = -1,
    onScreen = true,
    reduced = false;
  let options: LifeOptions = {};
  const sample: LifeSample = { blink: 0, gazeX: 0, gazeY: 0, breathe: 0 };
  let observer: IntersectionObserver | null = null;
  let motion: MediaQueryList | null = null;
  let breath = '';
  let suspended = false;

  const onPointer = (e: PointerEvent): void => {
    pointerX = e.clientX;
    pointerY = e.clientY;
    pointerNew = true;
    host.wake();
  };
  const onVisibility = (): void => {
    last = -1; // the clock does not count the time hidden
    host.wake();
  };
  const onMotion = (): void => {
    configure();
    host.wake();
  };

  function configure(): void {
    reduced = reducedMotion();
    life = createLife(lifeSettings(options, defaultSeed, reduced));
  }

  function listen(): void {
    const on = life !== null && !suspended;
    if (on && !observer && typeof IntersectionObserver === 'function') {
      observer = new IntersectionObserver((entries) => {
        onScreen = entries[entries.length - 1]!.isIntersecting;
        last = -1;
        if (onScreen) host.wake();
      });
      observer.observe(host.box);
    } else if (!on && observer) {
      observer.disconnect();
      observer = null;
      onScreen = true;
    }
    if (on && !motion && typeof matchMedia === 'function') {
      motion = matchMedia('(prefers-reduced-motion: reduce)');
      motion.addEventListener('change', onMotion);
    } else if (!on && motion) {
      motion.removeEventListener('change', onMotion);
      motion = null;
    }
    if (typeof document === 'undefined') return;
    document[on ? 'addEventListener' : 'removeEventListener']('visibilitychange', onVisibility);
    document[following && !suspended ? 'addEventListener' : 'removeEventListener'](
      'pointermove',
      onPointer as EventListener,
    );
  }

  function aim(x: number, y: number, ms: number, now: number): void {
    fromX = curX;
    fromY = curY;
    toX = x;
    toY = y;
    duration = ms;
    start = now;
    restart = true; // the fade starts at the next frame's time
    host.wake();
  }

  /** The direction from the eyes to a point of the page (core/gaze.ts's rule). */
  function towards(px: number, py: number): [number, number] {
    return gazeTowards(
      eyesIn(
        host.shown.view.bounds,
        host.shown.view.element.getBoundingClientRect(),
        eyeLine(state!.face, state!.frame),
      ),
      px,
      py,
    );
  }

  function drive(now: number): boolean {
    const s = host.shown.state;
    if (s !== state) {
      state = s;
      overlay = overlayOf(s); // a new face: its overlay (shared with speech), the same gaze and life
      blinkChannel = overlay.channel('AU45');
    }
    if (restart) {
      start = now;
      restart = false;
    }
    if (pointerNew && following) {
      pointerNew = false;
      const [x, y] = towards(pointerX, pointerY);
      fromX = curX;
      fromY = curY;
      toX = x;
      toY = y;
      start = now;
      duration = reduced ? 0 : FOLLOW_MS;
    }
    const e = fadeProgress(now, start, duration);
    curX = fromX + (toX - fromX) * e;
    curY = fromY + (toY - fromY) * e;
    let moving = e < 1;
    let gx = curX,
      gy = curY;
    if (life) {
      const running = onScreen && !frozen && !(typeof document !== 'undefined' && document.hidden);
      if (running) {
        const from = clock;
        if (last >= 0) clock += Math.min(now - last, 250); // a long gap (a stalled page) is not lived through
        last = now;
        if (life.settings.blink)
          for (const time of life.blinksBetween(from, clock)) host.emit('grimace-blink', { time });
        moving = true;
      } else last = -1;
      life.sample(clock, sample);
      gx += sample.gazeX;
      gy += sample.gazeY;
      overlay!.set(blinkChannel, sample.blink);
      breathe(sample.breathe * BREATH_SHARE);
    }
    overlay!.setGaze(gx, gy);
    return moving;
  }

  /**
   * Breathing moves the whole picture a little: the CSS translate property, in % of its own height (no redraw, no
   * layout).
   */
  function breathe(share: number): void {
    const el = host.shown.view.element as HTMLElement;
    const text = share === 0 ? '' : `0 ${(-share * 100).toFixed(3)}%`;
    if (text === breath && el.style.translate === text) return;
    breath = text;
    el.style.translate = text;
  }

  return {
    drive,
    lookAt(x, y, fadeTime) {
      const { gaze, ms } = readLookAt(x, y, fadeTime);
      following = gaze === 'pointer';
      listen();
      if (gaze === 'pointer') return void host.wake();
      if (!state) drive(0); // the overlay, and where the face's eyes are
      const [gx, gy] = Array.isArray(gaze) ? gaze : towards(gaze.x, gaze.y);
      aim(gx, gy, ms, 0);
    },
    setLife(o) {
      if (o === false) {
        life = null;
        overlay?.set(blinkChannel, 0);
        breathe(0);
      } else {
        options = checkLife(o);
        clock = o.at ?? 0;
        frozen = o.at !== undefined;
        last = -1;
        configure();
      }
      listen();
      host.wake();
    },
    suspend(on) {
      suspended = on;
      last = -1;
      listen();
    },
    destroy() {
      life = null;
      following = false;
      listen();
    },
  };
}

/**
 * The engine's settings for setLife's options (each part on unless false), under reduced motion slower blinks only (the
 * crowds use it too).
 */
export function lifeSettings(options: LifeOptions, defaultSeed: string, reduced: boolean): LifeSettings {
  const { blink = true, gaze = true, breathe = true, seed = defaultSeed } = options;
  return reduced
    ? { blink, gaze: false, breathe: false, seed, blinkRate: BLINK.ratePerMinute / 2 }
    : { blink, gaze, breathe, seed };
}

/**
 * The `gaze` attribute (and lookAt's text): "x y" (each −1…1, x to the page's right, y up), "pointer", or '' (straight
 * ahead).
 */
export function parseGaze(text: string): [number, number] | 'pointer' {
  const t = text.trim();
  if (t.toLowerCase() === 'pointer') return 'pointer';
  if (t === '') return [0, 0];
  const nums = t.split(/[\s,]+/).map((p) => (NUMBER.test(p) ? Number(p) : NaN));
  if (nums.length !== 2 || !nums.every((v) => v >= -1 && v <= 1)) {
    throw new TypeError(
      `gaze: ${JSON.stringify(clip(t))} — a gaze is two numbers from -1 to 1, x (to the page's right) then y (up), like "0.3 -0.2", or "pointer"`,
    );
  }
  return nums as [number, number];
}

/**
 * lookAt's arguments, checked (Grimace's and a crowd face's): a direction, a point of the page or 'pointer', and the
 * fade in ms.
 */
export function readLookAt(
  x: unknown,
  y: unknown,
  fadeTime: unknown,
): { gaze: [number, number] | PagePoint | 'pointer'; ms: number } {
  const [gaze, seconds] =
    typeof x === 'string'
      ? [parseGaze(x), y]
      : typeof x === 'object' && x !== null
        ? [checkPoint(x), y]
        : [checkDirection(x, y), fadeTime];
  return { gaze, ms: fadeMs(seconds ?? 0) };
}

function checkPoint(p: object): PagePoint {
  const { x, y } = p as PagePoint;
  if (!Number.isFinite(x) || !Number.isFinite(y))
    fail('lookAt(point, fadeTime)', 'point', 'an { x, y } of finite client coordinates', p);
  return { x, y };
}

export function checkDirection(x: unknown, y: unknown): [number, number] {
  for (const [n, v] of [
    ['x', x],
    ['y', y],
  ] as const)
    if (typeof v !== 'number' || !(v >= -1 && v <= 1)) fail('lookAt(x, y, fadeTime)', n, 'a number from -1 to 1', v);
  return [x as number, y as number];
}

/** The options, checked: booleans, a seed (string or number), a time ≥ 0. */
export function checkLife(o: LifeOptions): LifeOptions {
  if (o === null || typeof o !== 'object')
    fail(WHO, 'options', 'an object like { blink: true, seed: "a" }, or false', o);
  for (const k of Object.keys(o))
    if (!['blink', 'gaze', 'breathe', 'seed', 'at'].includes(k))
      fail(WHO, `options.${k}`, 'one of blink, gaze, breathe, seed, at', k);
  for (const k of ['blink', 'gaze', 'breathe'] as const)
    if (o[k] !== undefined && typeof o[k] !== 'boolean') fail(WHO, `options.${k}`, 'true or false', o[k]);
  if (o.seed !== undefined && typeof o.seed !== 'string' && !(typeof o.seed === 'number' && Number.isFinite(o.seed)))
    fail(WHO, 'options.seed', 'a string or a finite number', o.seed);
  if (o.at !== undefined && !(typeof o.at === 'number' && o.at >= 0 && o.at < Infinity))
    fail(WHO, 'options.at', 'a time in ms ≥ 0', o.at);
  return { ...o };
}
