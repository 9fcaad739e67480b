// The string renderer: a complete standalone SVG document for a face and an emotion set
// (or a precomputed Frame). Works in Node with no DOM; same input and idPrefix → same bytes.
import type { EmotionSet, EvaluateOptions, Face, Frame } from '../core/types.js';
import { checkEvaluateOptions } from '../core/evaluate.js';
import {
  UNWRITABLE,
  checkFace,
  checkField,
  checkFrame,
  fail,
  isBoolean,
  isFunction,
  isObject,
  isString,
} from '../core/check.js';
import { compileTheme } from './color.js';
import type { OverlayInliner } from './overlay-inline.js';
import { formatNumber } from './path.js';
import { sizedPaints } from './plan-size.js';
import type { Bounds } from './scene.js';
import { type Dyn, type DynValues, type SceneElement, createDynValues } from './svg-element.js';
import { type Scene, type SceneOptions, ID_PREFIX, buildScene, evaluateDyn, viewBoxOf } from './svg-scene.js';
import { debugElement, evaluateDebugDyn, isDebugDyn } from './scene-debug.js';

/** Options of `renderSVG` and `renderSVGFrame` (all optional). */
export interface RenderOptions extends Omit<SceneOptions, 'themeValues' | 'idPrefix'>, EvaluateOptions {
  /**
   * Values for themable colour slots, e.g. { skin: '#e0ac69' }: plain CSS colours only (others are reported and left
   * out).
   */
  readonly theme?: Readonly<Record<string, string>>;
  /**
   * The document's width/height attributes (user units or CSS lengths like '300px'). Both
   * given: as given (the face is centred in that box). One alone: the other follows the face's
   * aspect ratio, in the same unit (a percentage alone: the other is left out, for the page to
   * size from the viewBox). Neither: the viewBox size.
   */
  readonly width?: number | string;
  readonly height?: number | string;
  /**
   * Prefix of the document's ids (clip paths, filters, an inline overlay's own ids): letters,
   * digits, '-' and '_', starting with a letter or '_'. Default: a new one per call
   * ('grimace-svg1', 'grimace-svg2', …), so documents inlined in one page never share an id;
   * give one for output that is the same bytes on every call.
   */
  readonly idPrefix?: string;
  /**
   * How overlays (the hair) are drawn: 'image' (default) as <image> elements; 'inline' as SVG
   * markup in the document, for tools that cannot draw an SVG inside an <image> (ImageMagick,
   * some PDF converters). Only overlays that are SVG data: URLs can be inlined (the built-in
   * face's are); the others stay images. The markup is checked (overlay-inline.ts): what is
   * not on its allowlist is left out and reported through onWarning.
   */
  readonly overlays?: 'image' | 'inline';
  /** Draw every muscle, its tension and the feature nodes on top. */
  readonly debug?: boolean;
  /** A <title> for the document (escaped). */
  readonly title?: string;
  /**
   * The width in device pixels the document will be shown at (a 64 px avatar on a 2× display:
   * 128): lines that would be thinner than a device pixel there are drawn wider (plan-size.ts).
   */
  readonly pixelWidth?: number;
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
const LENGTH = /^(\d+(?:\.\d+)?|\.\d+)(px|em|rem|%|pt|cm|mm|in|vw|vh)?$/;
const isLength = (v: unknown): boolean =>
  (typeof v === 'number' && Number.isFinite(v) && v > 0) || (typeof v === 'string' && LENGTH.test(v));
const LENGTH_RULE = "a positive number or a CSS length like '300px'";

/**
 * The document's width and height attributes, the one rule for them: both given, as given; one
 * given, the other in the bounds' aspect ratio, in its unit (undefined for a percentage alone,
 * which is of the other axis); neither, the bounds' size.
 */
export function documentSize(
  b: Bounds,
  width?: number | string,
  height?: number | string,
): { readonly width?: string; readonly height?: string } {
  const fn = 'renderScene(scene, frame, options)';
  for (const [name, v] of [
    ['width', width],
    ['height', height],
  ] as const) {
    if (v !== undefined && !isLength(v)) fail(fn, `options.${name}`, LENGTH_RULE, v);
  }
  const text = (v: number | string): string => (typeof v === 'number' ? formatNumber(v) : v);
  /** `v` times `k`, in v's unit; undefined for a percentage. */
  const scaled = (v: number | string, k: number): string | undefined => {
    if (typeof v === 'number') return formatNumber(v * k);
    const [, n, unit = ''] = LENGTH.exec(v)!; // its number and its unit
    return unit === '%' ? undefined : formatNumber(Number(n) * k) + unit;
  };
  if (width !== undefined && height !== undefined) return { width: text(width), height: text(height) };
  if (width !== undefined) return { width: text(width), height: scaled(width, b.height / b.width) };
  if (height !== undefined) return { width: scaled(height, b.width / b.height), height: text(height) };
  return { width: formatNumber(b.width), height: formatNumber(b.height) };
}

const isColorMode = (v: unknown): boolean => v === 'resolved' || v === 'css';
const isOverlayMode = (v: unknown): boolean => v === 'image' || v === 'inline';
const isPositive = (v: unknown): boolean => typeof v === 'number' && Number.isFinite(v) && v > 0;
const isIdPrefix = (v: unknown): boolean => typeof v === 'string' && ID_PREFIX.test(v);

/**
 * The render options, checked: fields of the right types (theme values are checked by compileTheme, which reports and
 * drops bad ones).
 */
export function checkRenderOptions(fn: string, options: RenderOptions | undefined): number {
  const k = checkEvaluateOptions(fn, options);
  const o = options as Readonly<Record<string, unknown>> | undefined;
  checkField(fn, o, 'width', isLength, LENGTH_RULE);
  checkField(fn, o, 'height', isLength, LENGTH_RULE);
  checkField(fn, o, 'title', isString, 'a string');
  checkField(fn, o, 'debug', isBoolean, 'true or false');
  checkField(fn, o, 'theme', isObject, "an object of colours like { skin: '#c08a5b' }");
  checkField(fn, o, 'colorMode', isColorMode, "'resolved' or 'css'");
  checkField(
    fn,
    o,
    'idPrefix',
    isIdPrefix,
    "a string that starts with a letter or '_' and holds only letters, digits, '-' and '_'",
  );
  checkField(fn, o, 'onWarning', isFunction, 'a function (message: string) => void');
  checkField(fn, o, 'overlays', isOverlayMode, "'image' or 'inline'");
  checkField(fn, o, 'pixelWidth', isPositive, 'a positive number of device pixels');
  return k;
}

/** The scene with its debug drawing (last, on top of everything). */
export function buildDebugScene(
  face: Face,
  options: SceneOptions = {},
  inline?: Parameters<typeof buildScene>[2],
): Scene {
  const scene = buildScene(face, options, inline);
  return { ...scene, elements: [...scene.elements, debugElement(scene)] };
}

/** evaluateDyn for every kind of Dyn, the debug ones included. */
export function evaluateAnyDyn(face: Face, frame: Frame, dyn: Dyn, out: DynValues = createDynValues()): DynValues {
  return isDebugDyn(dyn) ? evaluateDebugDyn(face, frame, dyn, out) : evaluateDyn(face, frame, dyn, out);
}

/** Documents rendered without an idPrefix, for the next default prefix. */
let documents = 0;

/**
 * A frame as a standalone SVG document, its options checked by the caller (checkRenderOptions).
 * `inline` draws SVG overlays as markup (`overlays: 'inline'`); without it they are images.
 * renderSVG passes it (render-svg.ts); the element's capture file does not, so it does not
 * carry the markup reader (about 8 KB gzip).
 */
export function renderFrameDocument(face: Face, frame: Frame, options: RenderOptions, inline?: OverlayInliner): string {
  const warn = options.onWarning ?? (() => {});
  const theme = compileTheme(options.theme, face.themeSlots);
  for (const w of theme.warnings) warn(w);
  const themeValues = theme.values;
  const idPrefix = options.idPrefix ?? `grimace-svg${++documents}`;
  const paintOf = options.pixelWidth ? sizedPaints(face, options.pixelWidth) : undefined;
  return renderScene(
    buildDebugScene(
      face,
      { ...options, themeValues, idPrefix, paintOf },
      options.overlays === 'inline' ? inline : undefined,
    ),
    frame,
    options,
  );
}

/** A built scene (with its debug drawing: buildDebugScene) for a frame as a standalone SVG document. */
export function renderScene(
  scene: Scene,
  frame: Frame,
  options: Pick<RenderOptions, 'width' | 'height' | 'debug' | 'title'> = {},
): string {
  const b = scene.bounds;
  const size = documentSize(b, options.width, options.height);
  let out = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${viewBoxOf(b)}"`;
  if (size.width !== undefined) out += ` width="${escapeXml(size.width)}"`;
  if (size.height !== undefined) out += ` height="${escapeXml(size.height)}"`;
  out += '>';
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
