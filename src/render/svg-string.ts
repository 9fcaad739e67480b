// The string renderer: a complete standalone SVG document for a face and an emotion set
// (or a precomputed Frame). Works in Node with no DOM; same input → same bytes.
import type { EmotionSet, EvaluateOptions, Face, Frame } from '../core/types.js';
import { evaluateFrame } from '../core/evaluate.js';
import { themeMap } from './color.js';
import { formatNumber } from './path.js';
import { type Dyn, type DynValues, type Scene, type SceneElement, type SceneOptions, buildScene, createDynValues, evaluateDyn, viewBoxOf } from './scene.js';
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

/** Escapes text for XML attribute values and character data. */
export function escapeXml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => XML_ESCAPES[c]!);
}

const LENGTH = /^(?:\d+(?:\.\d+)?|\.\d+)(?:px|em|rem|%|pt|cm|mm|in|vw|vh)?$/;

function length(v: number | string | undefined, fallback: number, name: string): string {
  if (v === undefined) return formatNumber(fallback);
  if (typeof v === 'number' && Number.isFinite(v) && v > 0) return formatNumber(v);
  if (typeof v === 'string' && LENGTH.test(v)) return v;
  throw new TypeError(`${name} must be a positive number or a CSS length like '300px'; got ${JSON.stringify(v)}`);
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
  return renderSVGFrame(face, evaluateFrame(face, emotions, undefined, options), options);
}

/** The face for a precomputed frame (from evaluateFrame) as a standalone SVG document. */
export function renderSVGFrame(face: Face, frame: Frame, options: RenderOptions = {}): string {
  const themeValues = themeMap(options.theme, options.onWarning ?? (() => {}));
  return renderScene(buildDebugScene(face, { ...options, themeValues }), frame, options);
}

/** A built scene (with its debug drawing: buildDebugScene) for a frame as a standalone SVG document. */
export function renderScene(scene: Scene, frame: Frame, options: Pick<RenderOptions, 'width' | 'height' | 'debug' | 'title'> = {}): string {
  const b = scene.bounds;
  let out = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${viewBoxOf(b)}" width="${escapeXml(length(options.width, b.width, 'width'))}" height="${escapeXml(length(options.height, b.height, 'height'))}">`;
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
