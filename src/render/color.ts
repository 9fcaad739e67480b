// Colours as SVG paint: `#rrggbb`, or for themable colours in 'css' mode a CSS custom property
// with the colour as fallback. Custom properties do not work in presentation attributes, so
// those go into a `style` declaration. Everything written here comes from a safe grammar.
import type { Color } from '../facedata/types.js';
import { formatNumber } from './path.js';

/**
 * 'resolved': every colour a fixed value (standalone documents, PNG export).
 * 'css': themable colours as `var(--grimace-<theme>, <colour>)`, so CSS on the page themes them.
 */
export type ColorMode = 'resolved' | 'css';

export type Attr = readonly [name: string, value: string];

export interface PaintContext {
  readonly mode: ColorMode;
  /** Validated theme values by theme name. */
  readonly theme: ReadonlyMap<string, string>;
}

// One letter, then one repeated class, anchored at both ends: linear.
const THEME_NAME = /^[a-z][a-z0-9-]*$/;
// Anchored alternatives that differ in their first character ('#', a function name, a name);
// the only unbounded repetition is one class that cannot hold ')', so a failing match gives
// it back once: linear (and isSafeCssColor tests at most 100 characters). Whitespace is
// space, tab, newline or carriage return only: a theme value is refused (reported and left
// out, like any value outside this grammar) rather than cleaned, and the other whitespace
// \s would take (form feed, vertical tab, U+2028, …) is not CSS's or cannot be written into XML.
const SAFE_COLOR =
  /^(?:#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})|(?:rgba?|hsla?)\([0-9a-z.,% \t\n\r/+-]*\)|[a-z]{1,40})$/i;

// The CSS colour keywords (CSS Color 4), so a word that is not a colour is refused, not written.
// Made on first use: a Set made at load time would stay in every bundle, whether used or not.
let named: Set<string> | undefined;
const namedColors = (): Set<string> =>
  (named ??= new Set(
    'aliceblue antiquewhite aqua aquamarine azure beige bisque black blanchedalmond blue blueviolet brown burlywood cadetblue chartreuse chocolate coral cornflowerblue cornsilk crimson cyan darkblue darkcyan darkgoldenrod darkgray darkgreen darkgrey darkkhaki darkmagenta darkolivegreen darkorange darkorchid darkred darksalmon darkseagreen darkslateblue darkslategray darkslategrey darkturquoise darkviolet deeppink deepskyblue dimgray dimgrey dodgerblue firebrick floralwhite forestgreen fuchsia gainsboro ghostwhite gold goldenrod gray green greenyellow grey honeydew hotpink indianred indigo ivory khaki lavender lavenderblush lawngreen lemonchiffon lightblue lightcoral lightcyan lightgoldenrodyellow lightgray lightgreen lightgrey lightpink lightsalmon lightseagreen lightskyblue lightslategray lightslategrey lightsteelblue lightyellow lime limegreen linen magenta maroon mediumaquamarine mediumblue mediumorchid mediumpurple mediumseagreen mediumslateblue mediumspringgreen mediumturquoise mediumvioletred midnightblue mintcream mistyrose moccasin navajowhite navy oldlace olive olivedrab orange orangered orchid palegoldenrod palegreen paleturquoise palevioletred papayawhip peachpuff peru pink plum powderblue purple rebeccapurple red rosybrown royalblue saddlebrown salmon sandybrown seagreen seashell sienna silver skyblue slateblue slategray slategrey snow springgreen steelblue tan teal thistle tomato turquoise violet wheat white whitesmoke yellow yellowgreen transparent'.split(
      ' ',
    ),
  ));

/**
 * True for CSS colours from the safe grammar: #hex, rgb()/rgba()/hsl()/hsla() with plain numbers, or a colour keyword.
 */
export function isSafeCssColor(v: unknown): v is string {
  if (typeof v !== 'string' || v.length > 100 || !SAFE_COLOR.test(v)) return false;
  return /^[a-z]+$/i.test(v) ? namedColors().has(v.toLowerCase()) : true;
}

export function isThemeName(v: string): boolean {
  return THEME_NAME.test(v);
}

/** A colour's 0xRRGGBB as CSS `#rrggbb`. */
export function hexColor(rgb: number): string {
  const v = Number.isInteger(rgb) && rgb >= 0 ? rgb & 0xffffff : 0;
  return '#' + v.toString(16).padStart(6, '0');
}

/**
 * Validates a `theme` option ({ skin: '#f1c27d', … }). Bad names or values are left out and
 * reported through `warn`, never written.
 */
export function themeMap(
  theme: Readonly<Record<string, string>> | undefined,
  warn: (m: string) => void,
  slots?: ReadonlyMap<string, unknown>,
): Map<string, string> {
  const out = new Map<string, string>();
  if (!theme) return out;
  for (const name of Object.keys(theme).sort()) {
    const value = theme[name];
    if (!isThemeName(name))
      warn(`theme: ignoring the slot name ${JSON.stringify(name)} (lowercase letters, digits and '-' only)`);
    else if (slots && !slots.has(name))
      warn(`theme: ignoring "${name}": the face has no such slot (it has ${[...slots.keys()].join(', ') || 'none'})`);
    else if (!isSafeCssColor(value))
      warn(`theme: ignoring the value of "${name}": not a plain CSS colour (#hex, rgb(), hsl() or a colour name)`);
    else out.set(name, value.toLowerCase());
  }
  return out;
}

/**
 * Theme colours for one face, checked against its slots (face.themeSlots), with a key that
 * names them: two themes with the same key give the same picture. `warnings` says what was
 * left out, for the caller to report.
 */
export interface Theme {
  readonly values: ReadonlyMap<string, string>;
  readonly key: string;
  readonly warnings: readonly string[];
}

/** A `theme` option ({ skin: '#f1c27d' }) compiled for a face with these slots. */
export function compileTheme(
  theme: Readonly<Record<string, string>> | undefined,
  slots?: ReadonlyMap<string, unknown>,
): Theme {
  const warnings: string[] = [];
  const values = themeMap(theme, (m) => warnings.push(m), slots);
  return { values, key: [...values].map(([k, v]) => `${k}=${v}`).join(','), warnings };
}

/** The colour's value: its theme slot's colour where the theme gives one, else its own. */
export function resolveColor(color: Color, theme: ReadonlyMap<string, string>): string {
  return (color.theme !== undefined && isThemeName(color.theme) && theme.get(color.theme)) || hexColor(color.rgb);
}

/** The colour as a value for `prop` (fill, stroke, flood-color): an attribute, or a style declaration. */
export function paint(prop: 'fill' | 'stroke' | 'flood-color', color: Color, ctx: PaintContext): Attr {
  const value = resolveColor(color, ctx.theme);
  if (color.theme !== undefined && isThemeName(color.theme) && ctx.mode === 'css')
    return ['style', `${prop}:var(--grimace-${color.theme}, ${value})`];
  return [prop, value];
}

/**
 * How a path is painted, in the words of Flash's drawing API (beginFill, lineStyle): the one
 * description both media read (SVG writes it as attributes, a canvas sets it on its context).
 */
export interface Paint {
  /** Not filled when absent. */
  readonly fill?: { readonly color: Color; readonly alpha: number };
  /** Not stroked when absent; a thickness of 0 or less is a hairline of one screen pixel. */
  readonly stroke?: { readonly color: Color; readonly alpha: number; readonly thickness: number };
  /** Fill by the even-odd rule (Flash's fills), not non-zero. */
  readonly evenOdd?: boolean;
}

/** A paint as SVG presentation attributes (its style declarations joined into one, last). */
export function paintAttrs(p: Paint, ctx: PaintContext): Attr[] {
  const out: Attr[] = [];
  const { fill, stroke } = p;
  if (fill) {
    out.push(paint('fill', fill.color, ctx));
    if (fill.alpha < 1) out.push(['fill-opacity', formatNumber(Math.max(0, fill.alpha), 3)]);
    if (p.evenOdd) out.push(['fill-rule', 'evenodd']);
  } else out.push(['fill', 'none']);
  if (stroke) {
    out.push(paint('stroke', stroke.color, ctx));
    if (stroke.alpha < 1) out.push(['stroke-opacity', formatNumber(Math.max(0, stroke.alpha), 3)]);
    lineAttrs(stroke.thickness, out);
  }
  return mergeStyles(out);
}

/** A stroke's width, caps and joins as attributes (a hairline: one pixel, whatever the scale). */
export function lineAttrs(width: number, out: Attr[]): void {
  if (width > 0) out.push(['stroke-width', formatNumber(width)]);
  else out.push(['stroke-width', '1'], ['vector-effect', 'non-scaling-stroke']);
  out.push(['stroke-linecap', 'round'], ['stroke-linejoin', 'round']);
}

/** Joins several `style` attributes into one (declarations in order). */
export function mergeStyles(attrs: Attr[]): Attr[] {
  const styles = attrs.filter((a) => a[0] === 'style');
  if (styles.length < 2) return attrs;
  const rest = attrs.filter((a) => a[0] !== 'style');
  rest.push(['style', styles.map((s) => s[1]).join(';')]);
  return rest;
}

/**
 * The themable colour slots a face definition uses (colours like `skin:0xF1C27D`), each with
 * the first colour given for it, in the order found. Source locations are not looked into.
 */
export function themeColors(definition: unknown): Map<string, number> {
  const found = new Map<string, number>();
  const walk = (v: unknown): void => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (v !== null && typeof v === 'object') {
      const o = v as Record<string, unknown>;
      if (typeof o.rgb === 'number' && typeof o.theme === 'string') {
        if (!found.has(o.theme)) found.set(o.theme, o.rgb);
      } else for (const k of Object.keys(o)) if (k !== 'loc') walk(o[k]);
    }
  };
  walk(definition);
  return found;
}
