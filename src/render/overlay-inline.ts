// Inline overlays: an overlay given as an SVG data: URL (the built-in face's hair) drawn as
// SVG markup in the document instead of an <image>, for tools that cannot draw an SVG inside an
// <image> (ImageMagick's own renderer, some PDF converters) — the string renderer's
// `overlays: 'inline'` option. Only the string renderer loads this file.
//
// The markup is input, so it is read and rewritten here, in this one place, under one rule that
// keeps the inline form at least as safe as the <image> form (where the browser draws the SVG as
// an isolated image: no script, nothing loaded, nothing reaching the page):
// - It is read by the Facedata reader's scanner (facedata/xml.ts: linear time, the same limits,
//   no entity but the five predefined ones, nothing fetched). Text content never reaches the tree.
// - What is kept is an allowlist: shapes, groups, paint servers, clip paths, masks, filters (not
//   feImage), symbol and use; each with an allowlist of geometry and presentation attributes.
//   Everything else is left out with its subtree (script, style, foreignObject, image, a,
//   animation, text, unknown elements) and said in one warning; so is every attribute not on
//   the list (event handlers, class, namespaced attributes).
// - A value is kept only if it is made of plain characters (letters, digits, space and
//   `# % . , + - _ ( )`: no quote, backslash, colon, semicolon or markup character), its
//   functions are colour and transform functions, and its url()s are local references
//   (`url(#id)`) to an element kept here. `style` keeps only presentation properties, each value
//   under the same rule. `href` is only `#id`, to a kept element; a <use> may not point at
//   anything that holds a <use> (no reference cycles, no exponential fan-out).
// - Every id gets the overlay's own prefix (`<idPrefix>-overlay<k>-`), and every reference is
//   rewritten with it, so ids stay unique in the page and nothing points outside the overlay.
import { ProblemList, formatProblem } from '../facedata/errors.js';
import { parseXml, type XmlElement } from '../facedata/xml.js';
import type { Attr } from './color.js';
import { formatNumber } from './path.js';
import type { OverlayPlan } from './plan.js';
import { type SceneElement, el } from './svg-element.js';
import { isImageDataUrl } from './url.js';

/** An overlay's markup, ready to go into a nested <svg>. */
export interface InlineOverlay {
  /** The overlay's own size: its root's width and height (user units or px), else its viewBox's. */
  readonly width?: number;
  readonly height?: number;
  /** The root's viewBox; when it has none but a size, "0 0 width height" (as a browser draws such an image). */
  readonly viewBox?: string;
  /** The root's attributes to keep (preserveAspectRatio, presentation attributes), checked. */
  readonly attrs: readonly Attr[];
  readonly children: readonly SceneElement[];
}

/**
 * An overlay drawn inline: its element (a nested <svg>) and the region a tint's filter covers (a
 * group's bounding box is only its shapes', so the filter is given the overlay's rectangle, in face
 * units before its scale); undefined: it stays an image; null: it is not drawn. svg-scene.ts calls
 * it only for the string renderer's 'inline' mode.
 */
export type OverlayInliner = (
  overlay: OverlayPlan,
  href: string,
  idPrefix: string,
  warn: (message: string) => void,
) => { readonly svg: SceneElement; readonly region: readonly Attr[] } | null | undefined;

// ---------------------------------------------------------------------------------------------
// The rule: what an inline overlay may hold.

const CONTAINERS = [
  'svg',
  'g',
  'defs',
  'symbol',
  'use',
  'clipPath',
  'mask',
  'pattern',
  'linearGradient',
  'radialGradient',
  'stop',
];
const SHAPES = ['path', 'rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon'];
const FILTERS = [
  'filter',
  'feBlend',
  'feColorMatrix',
  'feComponentTransfer',
  'feComposite',
  'feConvolveMatrix',
  'feDiffuseLighting',
  'feDisplacementMap',
  'feDistantLight',
  'feDropShadow',
  'feFlood',
  'feFuncA',
  'feFuncB',
  'feFuncG',
  'feFuncR',
  'feGaussianBlur',
  'feMerge',
  'feMergeNode',
  'feMorphology',
  'feOffset',
  'fePointLight',
  'feSpecularLighting',
  'feSpotLight',
  'feTile',
  'feTurbulence',
];
const ELEMENTS: ReadonlySet<string> = new Set([...CONTAINERS, ...SHAPES, ...FILTERS]);
/** Documentation, not drawing: left out without a word. */
const QUIET_ELEMENTS: ReadonlySet<string> = new Set(['title', 'desc', 'metadata']);

/** Presentation properties: allowed as attributes and in `style`. */
const PRESENTATION: ReadonlySet<string> = new Set([
  'fill',
  'fill-opacity',
  'fill-rule',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-linecap',
  'stroke-linejoin',
  'stroke-miterlimit',
  'stroke-dasharray',
  'stroke-dashoffset',
  'opacity',
  'clip-path',
  'clip-rule',
  'mask',
  'filter',
  'stop-color',
  'stop-opacity',
  'color',
  'display',
  'visibility',
  'vector-effect',
  'paint-order',
  'shape-rendering',
  'color-interpolation',
  'color-interpolation-filters',
  'flood-color',
  'flood-opacity',
  'lighting-color',
  'overflow',
  'mix-blend-mode',
  'isolation',
]);
/** Geometry and filter attributes (the rest of what may be written on a kept element). */
const GEOMETRY: ReadonlySet<string> = new Set([
  'd',
  'x',
  'y',
  'width',
  'height',
  'rx',
  'ry',
  'cx',
  'cy',
  'r',
  'fx',
  'fy',
  'fr',
  'x1',
  'y1',
  'x2',
  'y2',
  'points',
  'viewBox',
  'preserveAspectRatio',
  'transform',
  'pathLength',
  'offset',
  'gradientUnits',
  'gradientTransform',
  'spreadMethod',
  'patternUnits',
  'patternContentUnits',
  'patternTransform',
  'clipPathUnits',
  'maskUnits',
  'maskContentUnits',
  'filterUnits',
  'primitiveUnits',
  'in',
  'in2',
  'result',
  'stdDeviation',
  'dx',
  'dy',
  'operator',
  'k1',
  'k2',
  'k3',
  'k4',
  'mode',
  'type',
  'values',
  'tableValues',
  'slope',
  'intercept',
  'amplitude',
  'exponent',
  'baseFrequency',
  'numOctaves',
  'seed',
  'stitchTiles',
  'scale',
  'xChannelSelector',
  'yChannelSelector',
  'radius',
  'order',
  'kernelMatrix',
  'divisor',
  'bias',
  'targetX',
  'targetY',
  'edgeMode',
  'preserveAlpha',
  'surfaceScale',
  'diffuseConstant',
  'specularConstant',
  'specularExponent',
  'kernelUnitLength',
  'azimuth',
  'elevation',
  'z',
  'pointsAtX',
  'pointsAtY',
  'pointsAtZ',
  'limitingConeAngle',
]);
/** Attributes left out without a word: namespace declarations and document metadata. */
const isQuietAttribute = (name: string): boolean =>
  name === 'xmlns' || name.startsWith('xmlns:') || name === 'version' || name === 'baseProfile' || name === 'xml:space';
/** Functions a value may call (url() only as a local reference). */
const FUNCTIONS: ReadonlySet<string> = new Set([
  'url',
  'rgb',
  'rgba',
  'hsl',
  'hsla',
  'matrix',
  'translate',
  'scale',
  'rotate',
  'skewx',
  'skewy',
]);

// One character class, anchored: linear.
const PLAIN_VALUE = /^[A-Za-z0-9#%.,+\-_ ()]*$/;
// One letter class, then one repeated class, anchored: linear.
const ID = /^[A-Za-z_][A-Za-z0-9_.-]*$/;
// A literal, a class that cannot hold '#', '#', a name class that holds no space or ')', a
// space class, ')': each part ends where the next one's first character is, so a failing match
// gives nothing back: linear.
const LOCAL_URL = /url\( *#([A-Za-z_][A-Za-z0-9_.-]*) *\)/g;
const LOCAL_HREF = /^#([A-Za-z_][A-Za-z0-9_.-]*)$/;

/** What the walk knows: the prefix, the kept ids (true: the element holds a <use>), what was left out. */
interface Context {
  readonly prefix: string;
  readonly ids: ReadonlyMap<string, boolean>;
  readonly dropped: Set<string>;
}

/**
 * A value under the rule, with its local references prefixed; undefined when it breaks the
 * rule (then the attribute or declaration is left out).
 */
function checkValue(value: string, ctx: Context): string | undefined {
  if (!PLAIN_VALUE.test(value)) return undefined;
  // Function names: the letters and '-' right before each '('. One forward pass: linear.
  let start = -1,
    urls = 0;
  for (let i = 0; i < value.length; i++) {
    const c = value.charCodeAt(i);
    const letter = (c >= 0x41 && c <= 0x5a) || (c >= 0x61 && c <= 0x7a) || c === 0x2d;
    if (letter) {
      if (start < 0) start = i;
      continue;
    }
    if (c === 0x28 /* ( */) {
      const name = start < 0 ? '' : value.slice(start, i).toLowerCase();
      if (!FUNCTIONS.has(name)) return undefined;
      if (name === 'url') urls++;
    }
    start = -1;
  }
  if (urls === 0) return value;
  let ok = true,
    found = 0;
  const out = value.replace(LOCAL_URL, (_, id: string) => {
    found++;
    if (!ctx.ids.has(id)) ok = false;
    return `url(#${ctx.prefix}${id})`;
  });
  return ok && found === urls ? out : undefined;
}

/** The `style` declarations under the rule (presentation properties only), or undefined when none is left. */
function checkStyle(style: string, ctx: Context): string | undefined {
  const kept: string[] = [];
  for (const decl of style.split(';')) {
    const colon = decl.indexOf(':');
    if (colon < 0) continue;
    const prop = decl.slice(0, colon).trim().toLowerCase();
    const value = PRESENTATION.has(prop) ? checkValue(decl.slice(colon + 1).trim(), ctx) : undefined;
    if (value === undefined) ctx.dropped.add(`style ${prop}`);
    else kept.push(`${prop}:${value}`);
  }
  return kept.length ? kept.join(';') : undefined;
}

/** An element's attributes under the rule; `skip` names attributes the caller handles. */
function checkAttrs(e: XmlElement, ctx: Context, skip?: ReadonlySet<string>): Attr[] {
  const out: Attr[] = [];
  for (const [raw, value] of e.attrs) {
    const name = raw === 'xlink:href' ? 'href' : raw;
    if (skip?.has(name)) continue;
    // href and xlink:href both given: href counts (as in SVG 2), written once.
    if (raw === 'xlink:href' && e.attrs.has('href')) {
      ctx.dropped.add(raw);
      continue;
    }
    let kept: string | undefined;
    if (name === 'id') kept = ID.test(value) ? ctx.prefix + value : undefined;
    else if (name === 'href') {
      const id = LOCAL_HREF.exec(value)?.[1];
      // A <use> may not point at something that holds a <use>: no cycles, no fan-out.
      kept =
        id !== undefined && ctx.ids.has(id) && !(e.name === 'use' && ctx.ids.get(id))
          ? `#${ctx.prefix}${id}`
          : undefined;
    } else if (name === 'style') kept = checkStyle(value, ctx);
    else if (PRESENTATION.has(name) || GEOMETRY.has(name)) kept = checkValue(value, ctx);
    else if (isQuietAttribute(name)) continue;
    if (kept === undefined) {
      if (name !== 'style') ctx.dropped.add(raw);
    } else out.push([name, kept]);
  }
  return out;
}

const isKept = (e: XmlElement): boolean => ELEMENTS.has(e.name);

/** The ids of kept elements, each with whether its subtree holds a <use>; returns whether `e`'s does. */
function collectIds(e: XmlElement, ids: Map<string, boolean>): boolean {
  let use = e.name === 'use';
  for (const c of e.children) if (isKept(c) && collectIds(c, ids)) use = true;
  const id = e.attrs.get('id');
  if (id !== undefined && ID.test(id) && !ids.has(id)) ids.set(id, use);
  return use;
}

function children(e: XmlElement, ctx: Context): SceneElement[] {
  const out: SceneElement[] = [];
  for (const c of e.children) {
    if (isKept(c)) out.push(el(c.name, checkAttrs(c, ctx), children(c, ctx)));
    else if (!QUIET_ELEMENTS.has(c.name)) ctx.dropped.add(`<${c.name}>`);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reading the markup.

/**
 * The SVG text of a data:image/svg+xml URL (percent-encoded or base64, UTF-8), or undefined
 * for any other URL (raster data: URLs and URLs to load stay images).
 */
export function svgDataText(url: string): string | { readonly error: string } | undefined {
  if (!isImageDataUrl(url)) return undefined;
  const comma = url.indexOf(',');
  if (comma < 0) return { error: 'it has no data (no ",")' };
  const params = url.slice(5, comma).split(';');
  if (params[0]!.toLowerCase() !== 'image/svg+xml') return undefined;
  const base64 = params.slice(1).some((p) => p.toLowerCase() === 'base64');
  const charset = params
    .find((p) => p.toLowerCase().startsWith('charset='))
    ?.slice(8)
    .toLowerCase();
  if (charset !== undefined && charset !== 'utf-8' && charset !== 'us-ascii')
    return { error: `its charset ${JSON.stringify(charset)} is not read (only UTF-8)` };
  // As in a browser, a '#' ends the data (what follows is a fragment).
  const hash = url.indexOf('#', comma);
  const body = url.slice(comma + 1, hash < 0 ? url.length : hash);
  try {
    if (!base64) return decodeURIComponent(body);
    const bytes = Uint8Array.from(atob(body), (c) => c.charCodeAt(0));
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return { error: `its data is not ${base64 ? 'base64' : 'percent-encoded'} UTF-8` };
  }
}

/**
 * Where the root element starts: after white space, the XML declaration, comments, processing
 * instructions and a DOCTYPE without an internal subset; -1 for anything else. Forward only:
 * linear. (The Facedata scanner reads from there on, inside a <facedata> element of our own: it
 * is the one XML reader, and it wants that root.)
 */
function rootStart(text: string): number {
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  for (;;) {
    while (i < text.length && ' \t\r\n'.includes(text[i]!)) i++;
    if (text.startsWith('<?', i)) i = after(text, '?>', i + 2);
    else if (text.startsWith('<!--', i)) i = after(text, '-->', i + 4);
    else if (text.startsWith('<!DOCTYPE', i)) {
      let q = '';
      for (i += 9; i < text.length; i++) {
        const c = text[i]!;
        if (q) {
          if (c === q) q = '';
        } else if (c === '"' || c === "'") q = c;
        else if (c === '[')
          return -1; // an internal subset: declarations we do not read
        else if (c === '>') break;
      }
      i = i < text.length ? i + 1 : -1;
    } else return text.startsWith('<', i) ? i : -1;
    if (i < 0) return -1;
  }
}

function after(text: string, end: string, from: number): number {
  const at = text.indexOf(end, from);
  return at < 0 ? -1 : at + end.length;
}

/** A length as a number of user units ('380', '380px'), else undefined. */
function userUnits(v: string | undefined): number | undefined {
  if (v === undefined) return undefined;
  const n = Number(v.endsWith('px') ? v.slice(0, -2) : v);
  return v !== '' && Number.isFinite(n) && n > 0 ? n : undefined;
}

/** The four numbers of a viewBox, or undefined. */
function viewBoxNumbers(v: string | undefined): number[] | undefined {
  if (v === undefined) return undefined;
  const n = v.trim().split(/[ ,]+/).map(Number); // one class, one split: linear
  return n.length === 4 && n.every(Number.isFinite) && n[2]! > 0 && n[3]! > 0 ? n : undefined;
}

const ROOT_HANDLED: ReadonlySet<string> = new Set(['x', 'y', 'width', 'height', 'viewBox']);

/**
 * The inline form of an overlay at `href` (an SVG data: URL), its ids prefixed with `idPrefix`; undefined for other
 * URLs.
 */
export function inlineOverlay(
  href: string,
  idPrefix: string,
  warn: (message: string) => void,
): InlineOverlay | { readonly error: string } | undefined {
  const text = svgDataText(href);
  if (text === undefined) {
    // Raster data: URLs draw in any tool; a URL to load cannot be inlined by a synchronous renderer.
    if (!/^data:/i.test(href)) warn('only data: URLs can be inlined (renderSVG loads nothing); drawn as an image');
    return undefined;
  }
  if (typeof text !== 'string') return text;
  const start = rootStart(text);
  if (start < 0)
    return { error: 'its markup does not start with an <svg> element (or has a DOCTYPE with declarations)' };
  const problems = new ProblemList();
  const wrapper = parseXml(`<facedata>${text.slice(start)}</facedata>`, 'the overlay', problems);
  const roots = wrapper?.children ?? [];
  if (!wrapper) return { error: `its markup is not well-formed: ${formatProblem(problems.kept[0]!)}` };
  if (roots.length !== 1 || roots[0]!.name !== 'svg') return { error: 'its markup is not one <svg> element' };
  const root = roots[0]!;
  // What the reader left out and went on: said, except text (an inline overlay draws none, and
  // <title>, <style> and <text> hold it).
  const skipped = problems.kept.filter((p) => !p.message.startsWith('contains text'));
  if (skipped.length)
    warn(
      `left out of the inline markup: ${skipped
        .slice(0, 3)
        .map((p) => `<${p.element}> ${p.message}`)
        .join('; ')}${skipped.length > 3 ? ` and ${skipped.length - 3} more` : ''}`,
    );
  const ids = new Map<string, boolean>();
  collectIds(root, ids);
  const ctx: Context = { prefix: idPrefix, ids, dropped: new Set() };
  const attrs = checkAttrs(root, ctx, ROOT_HANDLED);
  const kids = children(root, ctx);
  if (ctx.dropped.size) {
    const list = [...ctx.dropped];
    warn(
      `left out of the inline markup (not allowed there): ${list.slice(0, 10).join(', ')}${list.length > 10 ? ` and ${list.length - 10} more` : ''}`,
    );
  }
  const vb = viewBoxNumbers(root.attrs.get('viewBox'));
  const width = userUnits(root.attrs.get('width')) ?? vb?.[2];
  const height = userUnits(root.attrs.get('height')) ?? vb?.[3];
  const viewBox = vb
    ? vb.join(' ')
    : width !== undefined && height !== undefined
      ? `0 0 ${width} ${height}`
      : undefined;
  return { width, height, viewBox, attrs, children: kids };
}

/**
 * An overlay's inline form: a nested <svg> of the overlay's size (its width and height in the
 * Facedata, else its own; one of them given: the other in its aspect ratio) holding its markup.
 * undefined: the overlay stays an image (not SVG data, or its size is unknown: said); null: it
 * is not drawn (markup that cannot be read, as an image of it would show nothing; said).
 */
export const inlineOverlayElement: OverlayInliner = (o, href, idPrefix, warn) => {
  const markup = inlineOverlay(href, idPrefix, warn);
  if (!markup) return undefined;
  if ('error' in markup) {
    warn(`${markup.error}; not drawn`);
    return null;
  }
  const ratio = markup.width !== undefined && markup.height !== undefined ? markup.width / markup.height : undefined;
  const gw = o.width,
    gh = o.height;
  const width = gw ?? (gh !== undefined && ratio !== undefined ? gh * ratio : markup.width);
  const height = gh ?? (gw !== undefined && ratio !== undefined ? gw / ratio : markup.height);
  if (width === undefined || height === undefined) {
    warn('its size is unknown (no width and height in the Facedata or in its <svg>); drawn as an image');
    return undefined;
  }
  const size: Attr[] = [
    ['width', formatNumber(width)],
    ['height', formatNumber(height)],
  ];
  const attrs = markup.viewBox === undefined ? size : [...size, ['viewBox', markup.viewBox] as const];
  return {
    svg: el('svg', [...attrs, ...markup.attrs], [...markup.children]),
    region: [['filterUnits', 'userSpaceOnUse'], ['x', '0'], ['y', '0'], ...size],
  };
};
