// The string renderer: a complete standalone SVG document for a face and an emotion set
// (or a precomputed Frame). Works in Node with no DOM; same input → same bytes.
import type { EmotionSet, EvaluateOptions, Face, Frame } from '../core/types.js';
import { checkEvaluateOptions, evaluateInto, newFrame } from '../core/evaluate.js';
import { UNWRITABLE, checkFace, checkField, checkFrame, fail, isBoolean, isFunction, isObject, isString } from '../core/check.js';
import { themeMap } from './color.js';
import { formatNumber } from './path.js';
import { type Dyn, type DynValues, type Scene, type SceneElement, type SceneOptions, ID_PREFIX, buildScene, createDynValues, evaluateDyn, viewBoxOf } from './scene.js';
import { debugElement, evaluateDebugDyn, isDebugDyn } from './scene-debug.js';

export interface RenderOptions extends Omit<SceneOptions, 'themeValues'>, EvaluateOptions {
  /** Values for themable colour slots, e.g. { skin: '#e0ac69' }: plain CSS colours only (others are reported and left out). */
  readonly theme?: Readonly<Record<string, string>>;
  /** The document's width/height attributes (user units or CSS lengths like '300px'); default: the viewBox size. */
  readonly width?: number | string;
  readonly height?: number | string;
  /** Draw every muscle, its tension and the feature nodes on top. */
  readonly debug?: boolean;
  /** A <title> for the document (escaped). */
  readonly title?: string;
}

const XML_ESCAPES: Record<string, string> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' };
// The five markup characters, or one character XML cannot carry at all (core/check.ts
// UNWRITABLE: not even as a character reference), which is dropped. One character class per
// alternative, no quantifier: linear.
const ESCAPED = new RegExp(`[&<>"']|${UNWRITABLE.source}`, 'gu');

/**
 * Escapes text for XML attribute values and character data, and drops what XML cannot hold
 * (control characters, lone surrogates, U+FFFE/U+FFFF), so the document is always well-formed.
 * Names (ids) with such characters are refused before they get here (compileFace); what is
 * dropped here is text: the title.
 */
export function escapeXml(s: string): string {
  return s.replace(ESCAPED, (c) => XML_ESCAPES[c] ?? '');
}

// Digits, an optional fraction, an optional unit; anchored at both ends. The only repetition
// is \d+ and the character after a run of digits decides the branch ('.', a unit letter or the
// end), so a failing match gives back at most one run of digits once: linear.
const LENGTH = /^(?:\d+(?:\.\d+)?|\.\d+)(?:px|em|rem|%|pt|cm|mm|in|vw|vh)?$/;
const isLength = (v: unknown): boolean => (typeof v === 'number' && Number.isFinite(v) && v > 0) || (typeof v === 'string' && LENGTH.test(v));
const LENGTH_RULE = "a positive number or a CSS length like '300px'";

function length(v: number | string | undefined, fallback: number, name: string): string {
  if (v === undefined) return formatNumber(fallback);
  if (!isLength(v)) fail('renderScene(scene, frame, options)', `options.${name}`, LENGTH_RULE, v);
  return typeof v === 'number' ? formatNumber(v) : v;
}

const isColorMode = (v: unknown): boolean => v === 'resolved' || v === 'css';
const isIdPrefix = (v: unknown): boolean => typeof v === 'string' && ID_PREFIX.test(v);

/** The render options, checked: fields of the right types (theme values are checked by themeMap, which reports and drops bad ones). */
function checkRenderOptions(fn: string, options: RenderOptions | undefined): number {
  const k = checkEvaluateOptions(fn, options);
  const o = options as Readonly<Record<string, unknown>> | undefined;
  checkField(fn, o, 'width', isLength, LENGTH_RULE);
  checkField(fn, o, 'height', isLength, LENGTH_RULE);
  checkField(fn, o, 'title', isString, 'a string');
  checkField(fn, o, 'debug', isBoolean, 'true or false');
  checkField(fn, o, 'theme', isObject, "an object of colours like { skin: '#c08a5b' }");
  checkField(fn, o, 'colorMode', isColorMode, "'resolved' or 'css'");
  checkField(fn, o, 'idPrefix', isIdPrefix, "a string that starts with a letter or '_' and holds only letters, digits, '-' and '_'");
  checkField(fn, o, 'onWarning', isFunction, 'a function (message: string) => void');
  return k;
}

/** The scene with its debug drawing (last, on top of everything). */
export function buildDebugScene(face: Face, options: SceneOptions = {}): Scene {
  const scene = buildScene(face, options);
  return { ...scene, elements: [...scene.elements, debugElement(scene)] };
}

/** evaluateDyn for every kind of Dyn, the debug ones included. */
export function evaluateAnyDyn(face: Face, frame: Frame, dyn: Dyn, out: DynValues = createDynValues()): DynValues {
  return isDebugDyn(dyn) ? evaluateDebugDyn(face, frame, dyn, out) : evaluateDyn(face, frame, dyn, out);
}

/** The face for an emotion set as a standalone SVG document. */
export function renderSVG(face: Face, emotions: EmotionSet = {}, options: RenderOptions = {}): string {
  const fn = 'renderSVG(face, emotionSet, options)';
  checkFace(fn, face);
  const k = checkRenderOptions(fn, options);
  return render(face, evaluateInto(face, emotions, newFrame(face), k, fn), options);
}

/** The face for a precomputed frame (from evaluateFrame) as a standalone SVG document. */
export function renderSVGFrame(face: Face, frame: Frame, options: RenderOptions = {}): string {
  const fn = 'renderSVGFrame(face, frame, options)';
  checkFace(fn, face);
  checkFrame(fn, face, frame);
  checkRenderOptions(fn, options);
  return render(face, frame, options);
}

function render(face: Face, frame: Frame, options: RenderOptions): string {
  const themeValues = themeMap(options.theme, options.onWarning ?? (() => {}));
  return renderScene(buildDebugScene(face, { ...options, themeValues }), frame, options);
}

/** A built scene (with its debug drawing: buildDebugScene) for a frame as a standalone SVG document. */
export function renderScene(scene: Scene, frame: Frame, options: Pick<RenderOptions, 'width' | 'height' | 'debug' | 'title'> = {}): string {
  const b = scene.bounds;
  let out = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${viewBoxOf(b)}" width="${escapeXml(length(options.width, b.width, 'width'))}" height="${escapeXml(length(options.height, b.height, 'height'))}">`;
  // The title is text: what XML cannot carry is dropped (escapeXml), the rest written as given.
  if (options.title !== undefined) out += `<title>${escapeXml(String(options.title))}</title>`;
  const values = createDynValues();
  const debug = !!options.debug;
  const write = (e: SceneElement): void => {
    if (e.debugOnly && !debug) return;
    let attrs = '';
    for (const [k, v] of e.attrs) attrs += ` ${k}="${escapeXml(v)}"`;
    if (e.dyn) {
      evaluateAnyDyn(scene.face, frame, e.dyn, values);
      if (!values.visible) return;
      if (values.d !== null) attrs += ` d="${values.d}"`;
      if (values.opacity !== null) attrs += ` opacity="${values.opacity}"`;
      if (values.transform !== null) attrs += ` transform="${values.transform}"`;
    }
    if (e.children.length === 0) {
      out += `<${e.tag}${attrs}/>`;
      return;
    }
    out += `<${e.tag}${attrs}>`;
    for (const c of e.children) write(c);
    out += `</${e.tag}>`;
  };
  for (const e of scene.elements) write(e);
  return out + '</svg>';
}
