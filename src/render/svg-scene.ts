// The SVG scene: the drawing plan (plan.ts) as an element tree for both SVG renderers, and the
// per-frame values of its dynamic parts (evaluateDyn). The string renderer serialises it once;
// the live renderer creates its elements once and writes only what changed.
//
// Markup decisions (the plan decides what is drawn):
// - A filled feature's outline is a <clipPath>; its fills sit in
//   <g clip-path><g transform="translate(dx,dy)">…</g></g>, so the clip does not move.
// - Each segment is one <path> holding its half and (in a mirrored feature) its mirror half; a
//   mirror half apart (segmentHalves) is a <path> of its own right after it, made lazily.
// - A tint is an SVG filter in <defs>; an inline overlay (the string renderer's 'inline' mode) is
//   a nested <svg> of checked markup (overlay-inline.ts).
// - The debug drawing (muscles, tension dots, nodes) is scene-debug.ts's: the live renderer
//   loads it only when a page asks for it (or the face has a visible muscle group).
import type { Face, Frame } from '../core/types.js';
import type { Color } from '../facedata/types.js';
import { type Attr, type ColorMode, type Paint, type PaintContext, paint, paintAttrs } from './color.js';
import { fillShapes } from './fill.js';
import type { OverlayInliner } from './overlay-inline.js';
import { SVGPathBuilder, formatNumber } from './path.js';
import { type SegmentPlan, facePlan } from './plan.js';
import { type Bounds, MIRROR_APART, segmentHalves, writeFeatureOutline, writeSegment } from './scene.js';
import { type Dyn, type DynValues, type SceneElement, createDynValues, el } from './svg-element.js';

export interface SceneOptions {
  /** 'resolved' (default) writes fixed colours; 'css' writes themable ones as var(--grimace-*). */
  readonly colorMode?: ColorMode;
  /**
   * Values for themable colour slots, already validated (compileTheme: the string renderer's
   * `theme` option; the live renderer themes through CSS instead).
   */
  readonly themeValues?: ReadonlyMap<string, string>;
  /**
   * Prefix of the scene's ids: clip paths, filters, an inline overlay's own (letters, digits, '-', '_'; default 'g';
   * renderSVG's default is one per call).
   */
  readonly idPrefix?: string;
  /** Receives what was left out: unsafe overlay URLs, bad theme values. */
  readonly onWarning?: (message: string) => void;
  /** A segment's paint, when not the plan's own (the string renderer's pixelWidth: plan-size.ts). */
  readonly paintOf?: (segment: SegmentPlan) => Paint;
}

export interface Scene {
  readonly face: Face;
  readonly bounds: Bounds;
  /** The children of the <svg> element, in order (the debug drawing is added by scene-debug.ts). */
  readonly elements: readonly SceneElement[];
  /** How colours are written (the debug drawing paints with it too). */
  readonly ctx: PaintContext;
}

// One letter class, then one repeated class, anchored at both ends: linear.
export const ID_PREFIX = /^[A-Za-z_][A-Za-z0-9_-]*$/;

/** The viewBox attribute for the bounds (both SVG renderers write the same). */
export function viewBoxOf(b: Bounds): string {
  return `${formatNumber(b.x)} ${formatNumber(b.y)} ${formatNumber(b.width)} ${formatNumber(b.height)}`;
}

// ---------------------------------------------------------------------------------------------
// Dynamic values.

const builder = new SVGPathBuilder();

/** An opacity attribute: none when fully opaque. */
function opacityText(o: number): string | null {
  const opacity = formatNumber(o > 1 ? 1 : o, 3);
  return opacity === '1' ? null : opacity;
}

/**
 * Computes the dynamic attributes of `dyn` for `frame` into `out` (debug kinds: evaluateDebugDyn in scene-debug.ts).
 */
export function evaluateDyn(face: Face, frame: Frame, dyn: Dyn, out: DynValues = createDynValues()): DynValues {
  out.visible = true;
  out.d = out.opacity = out.transform = null;
  switch (dyn.kind) {
    case 'segment':
    case 'mirror': {
      const apart = dyn.kind === 'mirror';
      const mirrored = apart || dyn.mirrored;
      const halves = segmentHalves(frame, dyn.segment, mirrored);
      if (!(halves & (apart ? MIRROR_APART : 1))) {
        out.visible = false;
        break;
      }
      out.opacity = opacityText((apart ? frame.mirrorOpacities : frame.opacities)[dyn.segment]!);
      builder.reset();
      writeSegment(builder, face, frame, dyn.segment, dyn.brush, mirrored, halves, apart);
      out.d = builder.toString();
      break;
    }
    case 'outline':
      builder.reset();
      writeFeatureOutline(builder, face, dyn.feature, frame, dyn.mirrored);
      out.d = builder.toString();
      break;
    case 'fill':
      out.transform =
        'translate(' +
        formatNumber(frame.fillOffsets[2 * dyn.fill]!) +
        ',' +
        formatNumber(frame.fillOffsets[2 * dyn.fill + 1]!) +
        ')';
      break;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Building the scene.

/**
 * The scene of a face: built once per face and options, drawn for any number of frames.
 * `inline` (the string renderer's `overlays: 'inline'`, overlay-inline.ts) draws SVG overlays
 * as markup instead of images; the live renderer never passes it, so it never loads that code.
 */
export function buildScene(face: Face, options: SceneOptions = {}, inline?: OverlayInliner): Scene {
  const prefix = options.idPrefix ?? 'g';
  if (typeof prefix !== 'string' || !ID_PREFIX.test(prefix))
    throw new TypeError(
      `idPrefix must start with a letter or '_' and hold only letters, digits, '-' and '_'; got ${JSON.stringify(prefix)}`,
    );
  const ctx: PaintContext = { mode: options.colorMode ?? 'resolved', theme: options.themeValues ?? new Map() };
  const plan = facePlan(face);
  const defs: SceneElement[] = [];

  const features = plan.features.map((f) => {
    const children: SceneElement[] = [];
    if (f.fills.length > 0) {
      const fills = f.fills.map((fill) =>
        el(
          'g',
          [['data-fill', String(fill.fill)]],
          fillShapes(fill.commands, () => new SVGPathBuilder()).map((sh) =>
            el('path', [...paintAttrs(sh.paint, ctx), ['d', sh.path.toString()]]),
          ),
          { dyn: { kind: 'fill', fill: fill.fill } },
        ),
      );
      const attrs: Attr[] = [['class', 'grimace-fills']];
      if (f.clipped) {
        const id = `${prefix}-clip-${f.feature}`;
        children.push(
          el(
            'clipPath',
            [['id', id]],
            [el('path', [], [], { dyn: { kind: 'outline', feature: f.feature, mirrored: f.mirrored } })],
          ),
        );
        attrs.push(['clip-path', `url(#${id})`]);
      }
      children.push(el('g', attrs, fills));
    }
    for (const s of f.segments) {
      const attrs: Attr[] = [
        ['class', s.brush ? 'grimace-segment grimace-brush' : 'grimace-segment'],
        ['data-segment', s.id],
        ...paintAttrs(options.paintOf?.(s) ?? s.paint, ctx),
      ];
      children.push(
        el('path', attrs, [], { dyn: { kind: 'segment', segment: s.segment, brush: s.brush, mirrored: f.mirrored } }),
      );
      if (f.mirrored)
        children.push(
          el('path', [...attrs, ['data-half', 'mirror']], [], {
            dyn: { kind: 'mirror', segment: s.segment, brush: s.brush },
            lazy: true,
          }),
        );
    }
    return el(
      'g',
      [
        ['class', 'grimace-feature'],
        ['data-feature', String(f.feature)],
      ],
      children,
    );
  });

  let tints = 0;
  const overlays: SceneElement[] = [];
  plan.overlays.forEach((o, k) => {
    const src = o.source;
    const warn = (m: string): void => options.onWarning?.(`overlay "${o.id}": ${m}`);
    if ('error' in src) {
      warn(`${src.error}; not drawn`);
      return;
    }
    const drawn = inline?.(o, src.href, `${prefix}-overlay${k}-`, warn);
    if (drawn === null) return;
    // Placed, faded and tinted the same way, as an image or as inline markup.
    const attrs: Attr[] = [
      ['class', 'grimace-overlay'],
      ['data-overlay', o.id],
    ];
    if (!drawn) {
      attrs.push(['href', src.href]);
      // An URL written without extension is tried as .svg, then as this (live renderer, capture).
      if (src.fallback !== undefined) attrs.push(['data-fallback', src.fallback]);
      if (o.width !== undefined) attrs.push(['width', formatNumber(o.width)]);
      if (o.height !== undefined) attrs.push(['height', formatNumber(o.height)]);
    }
    attrs.push([
      'transform',
      `translate(${formatNumber(o.x)},${formatNumber(o.y)}) scale(${formatNumber(o.scale, 4)})`,
    ]);
    if (o.alpha < 1) attrs.push(['opacity', formatNumber(o.alpha, 3)]);
    if (o.tint) {
      const id = `${prefix}-tint-${tints++}`;
      // An image's bounding box is its rectangle; the inline form gives its own (drawn.region).
      defs.push(tintFilter(id, o.tint, ctx, drawn?.region));
      attrs.push(['filter', `url(#${id})`]);
    }
    overlays.push(drawn ? el('g', attrs, [drawn.svg]) : el('image', attrs, [], { source: src }));
  });

  const elements: SceneElement[] = [];
  if (defs.length) elements.push(el('defs', [], defs));
  elements.push(el('g', [['class', 'grimace-features']], features));
  if (overlays.length) elements.push(el('g', [['class', 'grimace-overlays']], overlays));
  return { face, bounds: plan.bounds, elements, ctx };
}

/**
 * Multiplies an image by a colour, keeping its alpha: the flood colour times the source,
 * channel by channel on premultiplied values (arithmetic k1 = 1), so the result is
 * (S·C, α). The colour is themable (flood-color accepts var() in a style declaration).
 */
function tintFilter(
  id: string,
  color: Color,
  ctx: PaintContext,
  region: readonly Attr[] = [
    ['x', '0'],
    ['y', '0'],
    ['width', '1'],
    ['height', '1'],
  ],
): SceneElement {
  return el(
    'filter',
    [['id', id], ...region, ['color-interpolation-filters', 'sRGB']],
    [
      el('feFlood', [paint('flood-color', color, ctx), ['result', 'tint']]),
      el('feComposite', [
        ['in', 'SourceGraphic'],
        ['in2', 'tint'],
        ['operator', 'arithmetic'],
        ['k1', '1'],
        ['k2', '0'],
        ['k3', '0'],
        ['k4', '0'],
      ]),
    ],
  );
}
