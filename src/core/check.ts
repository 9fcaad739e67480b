// Argument checks for the public functions, in one place, so every one of them refuses wrong
// arguments the same way: a TypeError that names the function, the argument, what it expected
// and what it got —
//   renderSVG(face, emotionSet, options): face must be a Face from parseFacedata, compileFace or getDefaultFace; got
// null
// A message is built only when a check fails: the checks themselves allocate nothing, so
// computeTensions and applyTensions can run them every animation frame.
import type { Face, Frame } from './types.js';

/**
 * The compiled faces (a face is one only if compileFace made it) and the face each frame was
 * made for. Kept on globalThis under a registered symbol, because the light entry's lazily
 * loaded files (capture, debug drawing) each carry their own copy of this module and must
 * recognise the faces the element compiled. The `/1` is the compiled layout: a copy of the
 * package that compiles faces differently must use another key.
 */
interface Registry {
  readonly faces: WeakSet<object>;
  readonly frames: WeakMap<object, object>;
}
const KEY = Symbol.for('grimace-face/compiled/1');
const registry: Registry = ((): Registry => {
  const g = globalThis as unknown as Record<symbol, Registry | undefined>;
  const found = g[KEY];
  if (found) return found;
  const made: Registry = { faces: new WeakSet(), frames: new WeakMap() };
  Object.defineProperty(globalThis, KEY, { value: made });
  return made;
})();

/** Records a face compileFace made: only such faces pass checkFace. */
export function registerFace(face: Face): void {
  registry.faces.add(face);
}

/** Records the face a frame was made for (createFrame), so a frame of another face is refused. */
export function registerFrame(frame: Frame, face: Face): void {
  registry.frames.set(frame, face);
}

export const FACE = 'a Face from parseFacedata, compileFace or getDefaultFace';

/** Throws the TypeError: `fn: what must be expected; got …`. */
export function fail(fn: string, what: string, expected: string, got: unknown, gotText: string = describe(got)): never {
  throw new TypeError(`${fn}: ${what} must be ${expected}; got ${gotText}`);
}

/** A value as a message shows it: short, and never the whole of a huge string. */
export function describe(v: unknown): string {
  switch (typeof v) {
    case 'string':
      return JSON.stringify(v.length > 40 ? v.slice(0, 40) + '…' : v);
    case 'number':
    case 'boolean':
    case 'undefined':
      return String(v);
    case 'bigint':
      return `${v}n`;
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
  }
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of length ${v.length}`;
  if (ArrayBuffer.isView(v) && 'length' in v)
    return `${article(v.constructor.name)} of length ${(v as unknown as ArrayLike<unknown>).length}`;
  let name: unknown;
  try {
    name = (Object.getPrototypeOf(v) as { constructor?: { name?: unknown } } | null)?.constructor?.name;
  } catch {
    // a Proxy or a getter that throws: the message still says what it got
  }
  return typeof name === 'string' && name !== '' && name !== 'Object' ? article(name) : 'an object';
}

// One anchored character class, one character: constant time.
const article = (name: string): string => `${/^[AEIOU]/i.test(name) ? 'an' : 'a'} ${name}`;

/** What a value that is not a compiled face is, for the face checks' messages. */
function notAFace(v: unknown): string {
  if (v === null || typeof v !== 'object') return describe(v);
  try {
    const o = v as Record<string, unknown>;
    if (Array.isArray(o.muscleGroups) && Array.isArray(o.features))
      return 'a FaceDefinition (compileFace(definition) makes a Face of it)';
    if ('channels' in o && 'muscles' in o)
      return 'an object shaped like a Face that compileFace did not make (a copy, or made by hand)';
  } catch {
    // a Proxy or a getter that throws
  }
  return describe(v);
}

export function isFace(v: unknown): v is Face {
  return registry.faces.has(v as object);
}

/** A face compileFace made (WeakSet.has of a primitive is false, so any value can be passed). */
export function checkFace(fn: string, face: unknown, what = 'face'): asserts face is Face {
  if (!registry.faces.has(face as object)) fail(fn, what, FACE, face, notAFace(face));
}

/** A Float64Array of exactly `length` entries. */
export function checkArray(
  fn: string,
  what: string,
  v: unknown,
  length: number,
  expected: string,
): asserts v is Float64Array {
  if (!(v instanceof Float64Array) || v.length !== length)
    fail(fn, what, `a Float64Array of ${length} entries (${expected})`, v);
}

/** A frame's arrays and their lengths for a face, in one table: createFrame makes them, checkFrame checks them. */
export const FRAME_ARRAYS: readonly (readonly [Exclude<keyof Frame, 'symmetric'>, (face: Face) => number])[] = [
  ['tensions', (f) => 2 * f.muscles.length],
  ['nodes', (f) => 2 * f.nodeCount],
  ['mirrorNodes', (f) => 2 * f.nodeCount],
  ['opacities', (f) => f.segments.length],
  ['mirrorOpacities', (f) => f.segments.length],
  ['fillOffsets', (f) => 2 * f.fills.length],
];

/** A frame made for `face`: by createFrame(face), or one with arrays of the face's sizes. */
export function checkFrame(fn: string, face: Face, frame: unknown, what = 'frame'): asserts frame is Frame {
  const expected = 'a Frame of this face, from createFrame(face) or evaluateFrame(face, …)';
  if (frame === null || typeof frame !== 'object') fail(fn, what, expected, frame);
  const owner = registry.frames.get(frame);
  if (owner !== undefined && owner !== face) fail(fn, what, expected, frame, 'a Frame made for another face');
  let wrong = '';
  for (let i = 0; i < FRAME_ARRAYS.length; i++) {
    const k = FRAME_ARRAYS[i]![0],
      n = FRAME_ARRAYS[i]![1](face),
      a = (frame as Frame)[k];
    if (!(a instanceof Float64Array) || a.length !== n)
      wrong += `${wrong && '; '}${k} is ${describe(a)}, this face needs ${n} entries`;
  }
  if (wrong) fail(fn, what, expected, frame, `a frame of another size or shape (${wrong})`);
}

/** An options object: undefined (the defaults) or an object that is not an array. */
export function checkOptions(fn: string, options: unknown, what = 'options'): asserts options is object | undefined {
  if (options !== undefined && (options === null || typeof options !== 'object' || Array.isArray(options))) {
    fail(fn, what, 'an object (or left out)', options);
  }
}

/** The exaggeration: a number from 0 to 2. */
export function checkExaggeration(fn: string, k: unknown, what = 'options.exaggeration'): asserts k is number {
  if (typeof k !== 'number' || !(k >= 0 && k <= 2)) fail(fn, what, 'a number from 0 to 2', k);
}

/** An optional field of an options object: absent (undefined), or passing `ok`. */
export function checkField(
  fn: string,
  options: object | undefined,
  field: string,
  ok: (v: unknown) => boolean,
  expected: string,
): void {
  const v = (options as Readonly<Record<string, unknown>> | undefined)?.[field];
  if (v !== undefined && !ok(v)) fail(fn, `options.${field}`, expected, v);
}

export const isString = (v: unknown): boolean => typeof v === 'string';
export const isBoolean = (v: unknown): boolean => typeof v === 'boolean';
export const isFunction = (v: unknown): boolean => typeof v === 'function';
export const isObject = (v: unknown): boolean => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * Characters XML 1.0 cannot carry, not even as a character reference (C0 controls other than
 * tab, newline and carriage return; U+FFFE, U+FFFF; a lone surrogate), and the other control
 * characters (DEL, C1), which no name or text of a face needs. `u`: a surrogate pair is one
 * code point and does not match; a lone surrogate does. One character class, no quantifier:
 * linear.
 */
export const UNWRITABLE = /[\u0000-\u0008\u000b\u000c\u000e-\u001f\u007f-\u009f\ud800-\udfff\ufffe\uffff]/u;
/**
 * UNWRITABLE and tab, newline, carriage return: what a name (an id, written as an attribute) may not hold. One
 * character class: linear.
 */
export const CONTROL = /[\u0000-\u001f\u007f-\u009f\ud800-\udfff\ufffe\uffff]/u;

/** The `urls` and `options` of loadFacedata (both entries). */
export function checkLoadArguments(fn: string, urls: unknown, options: unknown): void {
  if (!Array.isArray(urls) || urls.length === 0) fail(fn, 'urls', 'a non-empty array of URL strings', urls);
  for (let i = 0; i < urls.length; i++) {
    const u: unknown = urls[i];
    if (typeof u !== 'string' || u === '') fail(fn, `urls[${i}]`, 'a non-empty string (a URL)', u);
  }
  checkOptions(fn, options);
  checkField(fn, options, 'urlPrefix', isString, 'a string (a URL or directory to resolve the URLs against)');
  checkField(fn, options, 'fetch', isFunction, 'a function like globalThis.fetch');
  checkField(fn, options, 'timeout', isTimeout, 'a number of milliseconds ≥ 0 (0 or Infinity: no limit)');
  checkField(fn, options, 'signal', isSignal, 'an AbortSignal');
}

const isTimeout = (v: unknown): boolean => typeof v === 'number' && v >= 0;
/** An AbortSignal, or one from another realm or a polyfill: what the loader uses of it. */
const isSignal = (v: unknown): boolean => {
  const s = v as Partial<AbortSignal> | null;
  return (
    typeof s === 'object' &&
    s !== null &&
    typeof s.aborted === 'boolean' &&
    typeof s.addEventListener === 'function' &&
    typeof s.removeEventListener === 'function'
  );
};
