// Gaze and idle life for one Grimace (and so one <grimace-face>): where the eyes look (lookAt,
// following the pointer) and the life engine's blinks, gaze shifts and breathing, written
// into an overlay on the face's state each frame. Loaded on first use (lookAt, setLife, the
// `gaze` and `alive` attributes), not with the light entry. It costs nothing while there is
// nothing to do: no frames, and its listeners and observer only while life or pointer
// following is on. Life pauses off screen and in a hidden page, and under
// prefers-reduced-motion keeps only slower blinks (docs/life.md).
import { createLife, type Life, type LifeSample } from '../life/life.js';
import { eyeLine, eyesIn, gazeTowards } from '../core/gaze.js';
import { overlayOf, type Overlay } from './overlay.js';
import type { FaceState } from './state.js';
import type { LifeOptions } from './grimace-types.js';
import type { Part, PartHost } from './part.js';
import { fadeProgress } from './fade.js';
import { BREATH_SHARE, FOLLOW_MS, checkLife, lifeSettings, readLookAt } from './life/options.js';
import { reducedMotion, watchLife } from './life/watch.js';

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
  let breath = '';
  let suspended = false;

  const watch = watchLife(host.box, {
    screen(on) {
      onScreen = on;
      last = -1;
      if (on) host.wake();
    },
    visibility() {
      last = -1; // the clock does not count the time hidden
      host.wake();
    },
    motion() {
      configure();
      host.wake();
    },
    pointer(x, y) {
      pointerX = x;
      pointerY = y;
      pointerNew = true;
      host.wake();
    },
  });

  function configure(): void {
    reduced = reducedMotion();
    life = createLife(lifeSettings(options, defaultSeed, reduced));
  }

  /** Listens to the page only while there is life or the pointer to follow. */
  function listen(): void {
    const on = life !== null && !suspended;
    watch.set(on, following && !suspended);
    if (!on) onScreen = true;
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
