// Showing one stimulus, and the kit's timing and recording rules (a jsPsych plugin or any other
// page that shows grimace-face stimuli can follow the same ones):
//
// 1. The face is loaded and drawn before it is shown: the element is made hidden, its face (a
//    built-in one by name, a person by the identity's short code, or Facedata files) loads, the expression (or, for a fade, neutral)
//    is set, and only then is it made visible. No other face is ever drawn in its place.
// 2. The page is scrolled so that the whole face is in view before it is shown.
// 3. A trial's parts, each timed from animation frames: the inter-trial interval (blank,
//    `iti` ms), the fixation cross (`fixation` ms), the face, and for a timed exposure the face
//    hidden after `exposure` ms and a mask for `mask` ms.
// 4. The response-time clock starts at the first frame on which the face is visible: the
//    timestamp of the requestAnimationFrame callback in which it is made visible (the frame
//    that paints it). A fade starts on that same frame; the RT counts from its start.
// 5. A timed exposure ends on the first frame whose time is within half a frame of `exposure`:
//    the frames painted with the face (exposureFrames) and the time from its first frame to the
//    first frame without it (exposureMs) are recorded: what was achieved, not what was asked.
// 6. Recorded with the answer (display.ts): the face's box in CSS and device pixels, the
//    viewport, the device pixel ratio, whether the whole face was in view on that frame, and
//    the fade actually played (0 under prefers-reduced-motion, where the library skips fades).
// 7. The face carries a neutral label ("face 3 of 41"), never the library's live label (which
//    names the emotions), and the expression is set through the API from unlabelled values:
//    nothing in the DOM names the emotion, its intensity or the stimulus.
import type { Display } from '../study/display.js';

/** A trial's face as the server sends it. */
export interface StimulusSpec {
  readonly face:
    { readonly builtin: string } | { readonly facedata: readonly string[] } | { readonly identity: string };
  /** Values per channel and side in the face's channel order (faces.ts's trialValues). */
  readonly values: readonly number[];
  readonly exaggeration: number;
  readonly size: number;
  readonly fade: number;
  readonly timing: {
    readonly iti: number;
    readonly fixation: number;
    readonly exposure?: number;
    readonly mask: number;
  };
}

/** The face element's API as this module uses it. */
interface FaceElement extends HTMLElement {
  readonly face: { readonly channels: readonly string[] };
  setEmotion(set: Record<string, number>, fadeTime?: number): void;
  setExaggeration?(x: number, fadeTime?: number): void;
  readonly grimace: { setExaggeration(x: number, fadeTime?: number): void; isReady(): boolean };
}

export interface ShownStimulus {
  readonly element: HTMLElement;
  /** The RT clock's zero (performance.now() time base). */
  readonly shownAt: number;
  /** The display record as it is now (a timed exposure's frames keep counting until it ends). */
  display(): Display;
  /** Resolves when the trial's timed parts are over (the mask gone): at once without an exposure. */
  readonly ended: Promise<void>;
}

const nextFrame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));

/** The emotion set the values mean on a face with these channels (sides where they differ). */
export function setFromValues(channels: readonly string[], values: readonly number[]): Record<string, number> {
  const c = channels.length;
  if (values.length !== 2 * c)
    throw new Error(`the trial's face has ${values.length / 2} channels, the loaded one ${c}`);
  const set: Record<string, number> = {};
  for (let i = 0; i < c; i++) {
    const l = values[i]!,
      r = values[c + i]!;
    if (l === r) {
      if (l > 0) set[channels[i]!] = l;
    } else {
      set[`${channels[i]}.left`] = l;
      set[`${channels[i]}.right`] = r;
    }
  }
  return set;
}

function reducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/** Makes the face element for a trial, hidden in `box`, and resolves once its face is loaded. */
async function loadFace(box: HTMLElement, spec: StimulusSpec, label: string): Promise<FaceElement> {
  const el = document.createElement('grimace-face') as FaceElement;
  el.setAttribute('role', 'img');
  el.setAttribute('aria-label', label);
  el.style.setProperty('--face-size', `${spec.size}px`);
  box.style.visibility = 'hidden';
  const needsLoad = !('builtin' in spec.face) || spec.face.builtin !== 'default';
  const loaded = needsLoad
    ? new Promise<void>((resolve, reject) => {
        el.addEventListener('loadcomplete', () => resolve(), { once: true });
        el.addEventListener(
          'error',
          (ev) =>
            reject(
              new Error(
                `the face did not load: ${(ev as unknown as CustomEvent<Error>).detail?.message ?? 'unknown error'}`,
              ),
            ),
          { once: true },
        );
      })
    : Promise.resolve();
  if ('facedata' in spec.face) el.setAttribute('facedata', spec.face.facedata.join(' '));
  else if ('identity' in spec.face) el.setAttribute('identity', spec.face.identity);
  else if (spec.face.builtin !== 'default') el.setAttribute('face', spec.face.builtin);
  box.replaceChildren(el);
  await loaded;
  return el;
}

/**
 * Shows a trial's face in `box` by the rules above and resolves when it is visible, with the
 * RT clock's zero and the display record.
 */
/** Resolves on the first animation frame at least `ms` after now. */
async function waitFrames(ms: number): Promise<number> {
  const start = await nextFrame();
  let t = start;
  while (t - start < ms - 8) t = await nextFrame();
  return t;
}

export async function showStimulus(
  box: HTMLElement,
  spec: StimulusSpec,
  label: string,
  fixationText = '+',
): Promise<ShownStimulus> {
  const { timing } = spec;
  const el = await loadFace(box, spec, label);
  const set = setFromValues(el.face.channels, spec.values);
  const fadePlayed = spec.fade > 0 && !reducedMotion() ? spec.fade : 0;
  if (spec.exaggeration !== 1) el.grimace.setExaggeration(spec.exaggeration, 0);
  el.setEmotion(fadePlayed > 0 ? {} : set, 0);
  // Drawn (hidden) on one frame, then scrolled to.
  await nextFrame();
  const top = box.getBoundingClientRect().top + scrollY;
  scrollTo({ top: Math.max(0, top - 8), behavior: 'instant' as ScrollBehavior });
  if (timing.iti > 0) await waitFrames(timing.iti);
  const cover = (cls: string, text = ''): HTMLElement => {
    const c = document.createElement('div');
    c.className = cls;
    c.setAttribute('aria-hidden', 'true');
    c.textContent = text;
    box.append(c);
    return c;
  };
  if (timing.fixation > 0) {
    const cross = cover('fixation', fixationText);
    box.style.visibility = 'visible';
    el.style.visibility = 'hidden';
    await waitFrames(timing.fixation);
    cross.remove();
  }
  // The frame that shows the face: the RT clock's zero.
  const shownAt = await new Promise<number>((resolve) => {
    requestAnimationFrame((t) => {
      box.style.visibility = 'visible';
      el.style.visibility = 'visible';
      if (fadePlayed > 0) el.setEmotion(set, fadePlayed);
      resolve(t);
    });
  });
  const r = el.getBoundingClientRect();
  const dpr = devicePixelRatio || 1;
  const base: Display = {
    faceCss: [Math.round(r.width * 100) / 100, Math.round(r.height * 100) / 100],
    faceDevice: [Math.round(r.width * dpr), Math.round(r.height * dpr)],
    viewport: [innerWidth, innerHeight],
    dpr,
    inView: r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth,
    fadePlayed,
  };
  let frames = 1;
  let exposureMs: number | undefined;
  let ended: Promise<void> = Promise.resolve();
  const exposure = timing.exposure;
  if (exposure !== undefined) {
    ended = (async () => {
      let last = shownAt;
      let frame = 1000 / 60;
      for (;;) {
        const t = await nextFrame();
        frame = Math.min(50, Math.max(4, 0.8 * frame + 0.2 * (t - last)));
        last = t;
        if (t - shownAt + frame / 2 >= exposure) {
          // This frame paints without the face.
          el.style.visibility = 'hidden';
          exposureMs = Math.round((t - shownAt) * 10) / 10;
          break;
        }
        frames++;
      }
      if (timing.mask > 0) {
        const mask = cover('mask');
        await waitFrames(timing.mask);
        mask.remove();
      }
    })();
  }
  return {
    element: el,
    shownAt,
    display: () =>
      exposure === undefined
        ? base
        : { ...base, exposureFrames: frames, ...(exposureMs !== undefined && { exposureMs }) },
    ended,
  };
}
