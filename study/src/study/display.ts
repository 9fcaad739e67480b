// How a trial was shown, as the page measured it and sends with the answer: the face's size in
// CSS and device pixels, the viewport, the device pixel ratio, where the face was at the start
// (whole in view or not), the fade actually played (0 under reduced motion) and, for a timed
// exposure, the frames it was on screen. The timing rules themselves are in
// src/client/stimulus.ts; this is the record's shape and its check, shared with the server.

export interface Display {
  /** The face's box in CSS pixels, [width, height]. */
  readonly faceCss: readonly [number, number];
  /** The same box in device pixels (CSS × devicePixelRatio, rounded). */
  readonly faceDevice: readonly [number, number];
  /** The viewport in CSS pixels, [width, height]. */
  readonly viewport: readonly [number, number];
  readonly dpr: number;
  /** True when the whole face was inside the viewport on the first frame it was shown. */
  readonly inView: boolean;
  /** Seconds of fade played: the study's fade, or 0 when the browser asked for reduced motion. */
  readonly fadePlayed: number;
  /** Timed exposure only: animation frames on which the face was drawn. */
  readonly exposureFrames?: number;
  /** Timed exposure only: milliseconds from the first frame drawn to the first frame without it. */
  readonly exposureMs?: number;
}

const isNum = (x: unknown, min: number, max: number): x is number =>
  typeof x === 'number' && Number.isFinite(x) && x >= min && x <= max;
const pair = (x: unknown, max: number): x is [number, number] =>
  Array.isArray(x) && x.length === 2 && x.every((v) => isNum(v, 0, max));

/** The display record, or a message saying what is wrong with it. */
export function checkDisplay(raw: unknown): Display | string {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return 'display must be an object';
  const d = raw as Record<string, unknown>;
  const allowed = ['faceCss', 'faceDevice', 'viewport', 'dpr', 'inView', 'fadePlayed', 'exposureFrames', 'exposureMs'];
  const extra = Object.keys(d).find((k) => !allowed.includes(k));
  if (extra !== undefined) return `display: unknown field ${JSON.stringify(extra.slice(0, 40))}`;
  if (!pair(d.faceCss, 100_000) || !pair(d.faceDevice, 1_000_000) || !pair(d.viewport, 100_000))
    return 'display: faceCss, faceDevice and viewport are [width, height] in pixels';
  if (!isNum(d.dpr, 0.01, 100)) return 'display: dpr must be a number';
  if (typeof d.inView !== 'boolean') return 'display: inView must be true or false';
  if (!isNum(d.fadePlayed, 0, 10)) return 'display: fadePlayed must be seconds, 0 to 10';
  if (d.exposureFrames !== undefined && !(Number.isInteger(d.exposureFrames) && isNum(d.exposureFrames, 0, 100_000)))
    return 'display: exposureFrames must be a whole number';
  if (d.exposureMs !== undefined && !isNum(d.exposureMs, 0, 86_400_000))
    return 'display: exposureMs must be milliseconds';
  const out: Display = {
    faceCss: d.faceCss,
    faceDevice: d.faceDevice,
    viewport: d.viewport,
    dpr: d.dpr,
    inView: d.inView,
    fadePlayed: d.fadePlayed,
    ...(d.exposureFrames !== undefined && { exposureFrames: d.exposureFrames as number }),
    ...(d.exposureMs !== undefined && { exposureMs: d.exposureMs as number }),
  };
  return out;
}
