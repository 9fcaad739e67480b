// The face definition: Facedata XML parsed, validated and merged into plain typed data.
// Every ref is resolved (a point carries the coordinates of the point it names) and every
// default is filled in, so later stages never look at XML again.

/** Where an element came from, for error messages. `file` is the URL or `#n` (1-based). */
export interface SourceLocation {
  readonly file: string;
  readonly line: number;
  readonly column: number;
}

/**
 * A colour: 24-bit RGB, optionally themable. A themable colour (`skin:0xF1C27D` in Facedata,
 * a grimace-face extension) names a slot that page authors override with the CSS custom
 * property `--grimace-<theme>`; `rgb` is its fallback.
 */
export interface Color {
  readonly rgb: number;
  readonly theme?: string;
}

/**
 * A spline's `type` attribute: a line, a quadratic or cubic Bézier, or a joiner (a cubic whose inner control points are
 * derived so it continues its neighbours smoothly).
 */
export type SplineType = 'line' | 'quadraticbezier' | 'cubicbezier' | 'joiner';

/** Points per spline type as written in the file. */
export const POINT_COUNT: Readonly<Record<SplineType, number>> = {
  line: 2,
  quadraticbezier: 3,
  cubicbezier: 4,
  joiner: 4,
};

/** The drawing commands of a <fill>'s <draw>, each with its attributes in order. */
export const DRAW_COMMANDS: Readonly<Record<string, readonly string[]>> = {
  beginFill: ['color', 'alpha'],
  endFill: [],
  lineStyle: ['thickness', 'color', 'alpha'],
  moveTo: ['x', 'y'],
  lineTo: ['x', 'y'],
  curveTo: ['controlX', 'controlY', 'anchorX', 'anchorY'],
  drawCircle: ['x', 'y', 'radius'],
  drawEllipse: ['x', 'y', 'width', 'height'],
  drawRect: ['x', 'y', 'width', 'height'],
};

/**
 * A spline point. `node` identifies the node it is: the point's own `id`, the `ref` it names,
 * or a generated key for an anonymous point. Two points with the same `node` are one node.
 */
export interface PointDef {
  readonly x: number;
  readonly y: number;
  readonly node: string;
}

/** A `<spline>`: its type and its points, each a node. */
export interface SplineDef {
  readonly id?: string;
  readonly type: SplineType;
  readonly points: readonly PointDef[];
}

/**
 * How a channel's value (or a muscle's tension, for an alpha mapping) becomes a number: a `sine`, `gauss` or
 * `polynomial` mapping, with its parameters.
 */
export type MappingDef =
  | { readonly type: 'sine'; readonly x0: number; readonly x1: number; readonly y0: number; readonly y1: number }
  | { readonly type: 'gauss'; readonly mean: number; readonly variance: number; readonly value: number }
  | {
      readonly type: 'polynomial';
      readonly x0: number;
      readonly terms: readonly { readonly exponent: number; readonly value: number }[];
    };

/** A `<muscle>`: the spline its point travels along as its tension goes from 0 to 1, and its tension at rest. */
export interface MuscleDef {
  readonly id: string;
  readonly group: string;
  readonly label?: string;
  readonly initTension: number;
  readonly spline: SplineDef;
  readonly loc: SourceLocation;
}

/** A `<musclegroup>`: its muscles, and how the debug drawing shows them. */
export interface MuscleGroupDef {
  readonly id: string;
  readonly color: Color;
  readonly width: number;
  readonly alpha: number;
  readonly visible: boolean;
  readonly zindex: number;
  readonly muscles: readonly MuscleDef[];
  readonly loc: SourceLocation;
}

/** A muscle moving one node of a segment (or, with `node` undefined, every node). */
export interface NodeMuscleDef {
  readonly group: string;
  readonly muscle: string;
  /** nodenum: index into the segment's nodes (0–5 for a joiner); undefined = all nodes. */
  readonly node?: number;
  readonly weight: number;
}

/** A segment's `<brush>`: a stroke whose width swells from `startWidth` to `maxWidth` and tapers to `endWidth`. */
export interface BrushDef {
  readonly startWidth: number;
  readonly maxWidth: number;
  readonly endWidth: number;
  readonly color: Color;
  readonly alpha: number;
}

/** A segment's `<alphamapping>`: its opacity as a function of one muscle's tension (how wrinkles fade in). */
export interface AlphaMappingDef {
  readonly group: string;
  readonly muscle: string;
  readonly mapping: MappingDef;
  /**
   * `keepsmall="true"`: the wrinkle that names an expression, drawn at least a device pixel wide on small faces instead
   * of fading there.
   */
  readonly keepSmall?: boolean;
}

/**
 * A `<segment>`: one spline of a feature, with its colour, width, optional brush and alpha mapping, and the muscles
 * that move its nodes.
 */
export interface SegmentDef {
  readonly id: string;
  readonly label?: string;
  readonly color: Color;
  readonly width: number;
  readonly alpha: number;
  readonly spline: SplineDef;
  readonly brush?: BrushDef;
  readonly alphaMapping?: AlphaMappingDef;
  readonly muscles: readonly NodeMuscleDef[];
  readonly loc: SourceLocation;
}

/** One drawing command of a fill's `<draw>`, in the Flash drawing API's terms. */
export type DrawCommand =
  | { readonly op: 'beginFill'; readonly color: Color; readonly alpha: number }
  | { readonly op: 'endFill' }
  | { readonly op: 'lineStyle'; readonly thickness: number; readonly color: Color; readonly alpha: number }
  | { readonly op: 'moveTo'; readonly x: number; readonly y: number }
  | { readonly op: 'lineTo'; readonly x: number; readonly y: number }
  | {
      readonly op: 'curveTo';
      readonly controlX: number;
      readonly controlY: number;
      readonly anchorX: number;
      readonly anchorY: number;
    }
  | { readonly op: 'drawCircle'; readonly x: number; readonly y: number; readonly radius: number }
  /** x, y: the top-left corner of the ellipse's bounding box (as in Flash). */
  | {
      readonly op: 'drawEllipse';
      readonly x: number;
      readonly y: number;
      readonly width: number;
      readonly height: number;
    }
  | {
      readonly op: 'drawRect';
      readonly x: number;
      readonly y: number;
      readonly width: number;
      readonly height: number;
    };

/** A muscle that moves a whole fill, by its displacement times weight. */
export interface FillMuscleDef {
  readonly group: string;
  readonly muscle: string;
  readonly weight: number;
}

/**
 * A `<fill>`: a shape drawn with `DrawCommand`s, clipped to its feature's outline, moved as a
 * whole by its muscles (their displacements summed; a 2009 file gives at most one).
 */
export interface FillDef {
  /** Extension: the fill's id, which a morph's `<move fill>` names. */
  readonly id?: string;
  readonly commands: readonly DrawCommand[];
  /** The muscles that move the whole fill, in document order; empty: the fill stays put. */
  readonly muscles: readonly FillMuscleDef[];
  readonly loc: SourceLocation;
}

/**
 * A `<feature>`: segments and fills drawn together, with how they are drawn (stroked, filled, mirrored, static) and
 * their place in the drawing order.
 */
export interface FeatureDef {
  readonly stroked: boolean;
  readonly filled: boolean;
  readonly mirrored: boolean;
  readonly static: boolean;
  readonly zindex: number;
  readonly segments: readonly SegmentDef[];
  readonly fills: readonly FillDef[];
  readonly loc: SourceLocation;
}

/** The face's own sides (as in FACS): its left is the viewer's right. */
export type Side = 'left' | 'right';

/** An `<addinfluence>`: how much a channel moves one muscle (its mapping), with the priority that decides blends. */
export interface InfluenceDef {
  readonly group: string;
  readonly muscle: string;
  readonly priority: number;
  readonly mapping: MappingDef;
  /** Extension: the influence acts on this side only (absent: both). */
  readonly side?: Side;
  readonly loc: SourceLocation;
}

/** An `<emotion>`: a channel named by its label, and the muscles it moves. */
export interface EmotionDef {
  readonly id: string;
  /** The name page authors use (joy, surprise, …); the id when the file gives no label. */
  readonly label: string;
  /** One per muscle and side: a later influence on the same muscle and side replaced the earlier one. */
  readonly influences: readonly InfluenceDef[];
  readonly loc: SourceLocation;
}

/**
 * Extension: an action (a FACS action unit such as AU12). A channel like an emotion, named by
 * its id; the label describes it ("lip corner puller").
 */
export interface ActionDef {
  readonly id: string;
  readonly label?: string;
  readonly influences: readonly InfluenceDef[];
  readonly loc: SourceLocation;
}

/**
 * Extension: a viseme, a mouth shape of speech (one of the 15 of src/facedata/visemes.ts: sil,
 * PP, aa, oh…). A channel like an action, named by its id; speech drives it, pages may set it.
 */
export interface VisemeDef {
  readonly id: string;
  readonly label?: string;
  readonly influences: readonly InfluenceDef[];
  readonly loc: SourceLocation;
}

/** One entry of an expression's set: a channel (emotion label or action id), on both sides or one. */
export interface ChannelValueDef {
  readonly channel: string;
  readonly side?: Side;
  readonly value: number;
}

/** Extension: a named expression, a set of channels (`set="AU1.left:0.4 AU14.right:0.5"`). */
export interface ExpressionDef {
  readonly id: string;
  readonly label?: string;
  readonly set: readonly ChannelValueDef[];
  readonly loc: SourceLocation;
}

/**
 * An `<overlay>`: an image drawn over the face (such as the hair), with its place, scale, opacity and optional tint.
 */
export interface OverlayDef {
  readonly id: string;
  /** As written in the file (2009 files omit the extension). */
  readonly url: string;
  /** The file's own URL, to resolve `url` against; undefined for sources given as strings. */
  readonly baseUrl?: string;
  readonly x: number;
  readonly y: number;
  readonly scale: number;
  readonly alpha: number;
  /** Extension: the image's size in face units before `scale` (else its natural size). */
  readonly width?: number;
  readonly height?: number;
  /** Extension: multiply the image by this colour (themable), so light-gray art takes it on. */
  readonly tint?: Color;
  readonly loc: SourceLocation;
}

/** An image under the face (read for completeness; 2009 faces used them as tracing guides). */
export interface UnderlayImageDef {
  readonly id: string;
  readonly url: string;
  readonly dx: number;
  readonly dy: number;
  readonly alpha: number;
  readonly scale: number;
}

/** An `<underlaygroup>`: images under the face, read but not drawn. */
export interface UnderlayGroupDef {
  readonly id: string;
  readonly baseUrl: string;
  readonly images: readonly UnderlayImageDef[];
  readonly loc: SourceLocation;
}

/**
 * Extension: one move of a morph target, the displacement at value 1 (a morph at value v adds
 * v times it). `node`: a segment's node, by its nodenum as in <addmuscle> (a node shared by
 * several segments moves once, everywhere). `muscle`: one point of a muscle's spline (as
 * written in the file), or every point. `fill`: every command's point, by (dx, dy) where its x
 * is below 0 and by (−dx, dy) where above (the mirror rule for fills), its radii, widths and
 * heights scaled by 1 + v × grow about their centre. `overlay`: its corner and size.
 * `tension`: a muscle's tension at rest, raised by value.
 */
export type MorphMoveDef =
  | { readonly kind: 'node'; readonly segment: string; readonly node: number; readonly dx: number; readonly dy: number }
  | {
      readonly kind: 'muscle';
      readonly muscle: string;
      readonly point?: number;
      readonly dx: number;
      readonly dy: number;
    }
  | { readonly kind: 'fill'; readonly fill: string; readonly dx: number; readonly dy: number; readonly grow: number }
  | {
      readonly kind: 'overlay';
      readonly overlay: string;
      readonly dx: number;
      readonly dy: number;
      readonly dwidth: number;
      readonly dheight: number;
    }
  | { readonly kind: 'tension'; readonly muscle: string; readonly value: number };

/**
 * Extension: a `<morph>`, a morph target: a continuous identity parameter from min to max (0: the face as drawn), its
 * moves linear in its value.
 */
export interface MorphDef {
  readonly id: string;
  readonly label?: string;
  readonly min: number;
  readonly max: number;
  readonly moves: readonly MorphMoveDef[];
  readonly loc: SourceLocation;
}

/**
 * Extension: a `<style>`, a discrete choice of identity: features and overlays drawn only when
 * chosen (or, for the one default style of its kind, unless another is chosen). A face without
 * a chosen style of a kind draws none of that kind.
 */
export interface StyleDef {
  /** A lower-case name, such as hair, beard, glasses. */
  readonly kind: string;
  readonly id: string;
  readonly label?: string;
  readonly isDefault: boolean;
  readonly features: readonly FeatureDef[];
  readonly overlays: readonly OverlayDef[];
  readonly loc: SourceLocation;
}

/** Everything the files define, as one face, in document order (files in the order given). */
export interface FaceDefinition {
  readonly muscleGroups: readonly MuscleGroupDef[];
  readonly features: readonly FeatureDef[];
  readonly emotions: readonly EmotionDef[];
  readonly actions: readonly ActionDef[];
  /** Extension: the visemes, in document order; a face without them (a 2009 file) has none (left out or empty). */
  readonly visemes?: readonly VisemeDef[];
  readonly expressions: readonly ExpressionDef[];
  readonly overlays: readonly OverlayDef[];
  readonly underlays: readonly UnderlayGroupDef[];
  /** Extension: the morph targets (identity parameters), in document order; absent: none. */
  readonly morphs?: readonly MorphDef[];
  /** Extension: the styles (discrete identity choices), in document order; absent: none. */
  readonly styles?: readonly StyleDef[];
  /** The sources' names (URL or `#n`), in order. */
  readonly files: readonly string[];
}
