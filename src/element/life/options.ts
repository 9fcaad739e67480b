// What gaze and life's options and arguments mean, checked where they come in: setLife's options
// as the engine's settings, lookAt's arguments and the `gaze` attribute. DOM-free; the crowds use
// them too.
import { BLINK, type LifeSettings } from '../../life/life.js';
import { fail } from '../../core/check.js';
import { NUMBER, clip } from '../../facedata/emotion-syntax.js';
import type { LifeOptions, PagePoint } from '../grimace-types.js';
import { fadeMs } from '../fade.js';

/** How far breathing moves the face, up and down, as a share of its height. */
export const BREATH_SHARE = 0.004;
/** How long the eyes take to catch up with the pointer (a short sweep, like a saccade's), in ms. */
export const FOLLOW_MS = 90;
const WHO = 'setLife(options)';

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
function parseGaze(text: string): [number, number] | 'pointer' {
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

function checkDirection(x: unknown, y: unknown): [number, number] {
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
