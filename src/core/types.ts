// The compiled face and what evaluating it gives. A Face is immutable after compileFace and
// holds everything evaluation and rendering need in types of its own (the definition it was
// compiled from stays beside it for tools, but no stage below reads it). All per-evaluation
// numbers live in a Frame (flat typed arrays), so a live renderer can reuse one Frame per face
// and allocate nothing per animation frame.
//
// Sides: every channel (emotion, action or viseme) has a value per side of the face, and every muscle
// a tension per side. The face's own left is x > 0 (the viewer's right), its right x < 0. A
// node takes the tensions of the side it rests on; a node on the midline (x = 0) moves by the
// mean of both sides, and a muscle on the midline (a jaw) has the mean of both as its tension. A mirrored feature is
// evaluated twice, once per half: the core writes
// its mirror half already reflected (x → −x), so renderers draw what they are given.
import type { Color, DrawCommand, MappingDef, OverlayDef, SplineType } from '../facedata/types.js';

// The emotion set belongs to the layer below, which reads its text form.
export type { EmotionSet } from '../facedata/emotion-syntax.js';

/** Side codes: 0 the face's left (x > 0), 1 its right (x < 0), 2 the midline (both, averaged). */
export const LEFT = 0,
  RIGHT = 1,
  MIDLINE = 2;

/** An influence as evaluation uses it: a channel's index, the sides it acts on, its priority and mapping. */
export interface CompiledInfluence {
  /** Index into face.channels. */
  readonly channel: number;
  /** Bit 1: acts on the face's left side, bit 2: on its right (3: both). */
  readonly sides: number;
  readonly priority: number;
  readonly mapping: MappingDef;
}

/** A muscle compiled for evaluation: its spline as numbers, its point at rest, its side and its influences. */
export interface CompiledMuscle {
  readonly id: string;
  readonly group: string;
  readonly initTension: number;
  /** A joiner muscle is compiled to the cubic it draws, so this is never 'joiner'. */
  readonly type: Exclude<SplineType, 'joiner'>;
  /** The muscle spline's control points, x,y interleaved. */
  readonly points: Float64Array;
  /** The muscle's point at initTension: nodes move by (point at tension − this). */
  readonly rest: Float64Array;
  /** The side the spline is drawn on (LEFT, RIGHT or MIDLINE), from its rest point. */
  readonly side: number;
  readonly influences: readonly CompiledInfluence[];
  /** Some influence acts on one side only. */
  readonly oneSided: boolean;
  /**
   * The lowest and highest tension any of the muscle's influences gives it alone over 0…1 (and
   * its rest): how far exaggeration past full intensity may take it.
   */
  readonly range: readonly [number, number];
}

/** A muscle group, for the debug drawing. */
export interface CompiledGroup {
  readonly id: string;
  readonly color: Color;
  readonly width: number;
  readonly alpha: number;
  readonly visible: boolean;
  /** Indices into face.muscles. */
  readonly muscles: readonly number[];
}

/** A segment's brush as the renderers draw it. */
export interface CompiledBrush {
  readonly startWidth: number;
  readonly maxWidth: number;
  readonly endWidth: number;
  readonly color: Color;
}

/** A segment compiled for evaluation and drawing: its nodes as indices, its look, and what sets its opacity. */
export interface CompiledSegment {
  readonly id: string;
  readonly feature: number; // index into face.features
  readonly type: SplineType;
  /** Node indices in nodenum order: 2, 3, 4, or 6 for a joiner (A, R0, R1, R2, R3, B). */
  readonly nodes: Int32Array;
  readonly color: Color;
  readonly width: number;
  /** Drawn as a filled, tapering outline instead of a line. */
  readonly brush?: CompiledBrush;
  /** Muscle index of the alpha mapping's source, or -1 (opacity is then constant). */
  readonly alphaMuscle: number;
  readonly alphaMapping?: MappingDef;
  /** A wrinkle that names an expression: the size rule draws it on small faces (plan-size.ts). */
  readonly keepSmall?: boolean;
  /** Opacity when there is no alpha mapping. */
  readonly baseOpacity: number;
  /** The side the segment (its defined half, in a mirrored feature) lies on: whose tensions set its opacity. */
  readonly side: number;
}

/**
 * A fill compiled for drawing: its commands, its feature, and the muscles (indices) that move it, with their weights.
 */
export interface CompiledFill {
  readonly commands: readonly DrawCommand[];
  readonly feature: number;
  /** Indices into face.muscles; empty: the fill does not move. */
  readonly muscles: Int32Array;
  /** One per muscle: the fill moves by the sum of weight × displacement. */
  readonly weights: Float64Array;
}

/** A feature compiled for drawing: how it is drawn and its segments and fills as indices. */
export interface CompiledFeature {
  /** Document order (files in order, then position in file). */
  readonly index: number;
  readonly stroked: boolean;
  readonly filled: boolean;
  /** Drawn twice: as defined and reflected at x = 0 (the frame has both halves). */
  readonly mirrored: boolean;
  readonly zindex: number;
  readonly segments: readonly number[]; // indices into face.segments, in order
  readonly fills: readonly number[]; // indices into face.fills, in order
}

/** An overlay as the definition has it, less its source location. */
export type CompiledOverlay = Omit<OverlayDef, 'loc'>;

/**
 * A compiled face. Only compileFace makes one (parseFacedata, loadFacedata and getDefaultFace
 * call it): the public functions refuse any other object with a TypeError, a copy of a Face
 * included (core/check.ts).
 */
export interface Face {
  /**
   * The definition the face was compiled from, for tools (editors, writers); evaluation and rendering do not read it.
   */
  readonly definition: import('../facedata/types.js').FaceDefinition;
  /** The emotion labels the face defines, in document order. */
  readonly emotions: readonly string[];
  /** The action ids (FACS action units such as AU12), in document order. */
  readonly actions: readonly string[];
  /** The viseme ids (mouth shapes of speech: aa, oh, PP…), in document order; none for a face without them. */
  readonly visemes: readonly string[];
  /** Every channel: the emotions, then the actions, then the visemes. Values and influences index this list. */
  readonly channels: readonly string[];
  readonly channelIndex: ReadonlyMap<string, number>;
  /** The named expressions, in document order. */
  readonly expressions: readonly string[];
  /** Per expression: its values at intensity 1, laid out like emotionValues' result. */
  readonly expressionValues: ReadonlyMap<string, Float64Array>;
  readonly muscles: readonly CompiledMuscle[];
  readonly groups: readonly CompiledGroup[];
  readonly nodeCount: number;
  /** Initial node positions, x,y interleaved. */
  readonly initialNodes: Float64Array;
  readonly segments: readonly CompiledSegment[];
  readonly fills: readonly CompiledFill[];
  /** In document order; `drawOrder` lists them by zindex (stable). */
  readonly features: readonly CompiledFeature[];
  readonly drawOrder: readonly number[];
  readonly overlays: readonly CompiledOverlay[];
  readonly muscleIndex: ReadonlyMap<string, number>;
  /**
   * The themable colour slots the face's colours use (`skin:0xF1C27D`), each with the first colour given for it, in the
   * order found.
   */
  readonly themeSlots: ReadonlyMap<string, number>;
}

/** The evaluated numbers of one face state. Reused across evaluations by live renderers. */
export interface Frame {
  /** Per muscle and side: [0, M) the face's left side, [M, 2M) its right (M muscles). */
  readonly tensions: Float64Array;
  /** x,y per node; in a mirrored feature, the half as defined. */
  readonly nodes: Float64Array;
  /** x,y per node of a mirrored feature: its other half, reflected (x → −x), ready to draw. Unused for other nodes. */
  readonly mirrorNodes: Float64Array;
  /** Per segment, in [0, 1]. */
  readonly opacities: Float64Array;
  /** Per segment of a mirrored feature: the other half's opacity. */
  readonly mirrorOpacities: Float64Array;
  readonly fillOffsets: Float64Array; // x,y per fill
  /** Both sides have the same tensions: every mirror half is the exact reflection of its half. */
  symmetric: boolean;
}

/** A point, `[x, y]`, in face units. */
export type Vec2 = [number, number];

/** One muscle in `evaluate`'s geometry: its tension and its point (and the other side's, when they differ). */
export interface MuscleGeometry {
  /** The tension on the side the muscle is drawn on (on the midline: the mean of both sides). */
  readonly tension: number;
  readonly point: Vec2;
  /** Only when the sides differ: the other side's tension, and its point reflected (x → −x). */
  readonly mirror?: { readonly tension: number; readonly point: Vec2 };
}

/** One segment in `evaluate`'s geometry: its nodes and opacity (and the other half's, when they differ). */
export interface SegmentGeometry {
  /** Every node as [x, y], in nodenum order (in a mirrored feature: the half as defined). */
  readonly points: Vec2[];
  readonly opacity: number;
  /** Only for a mirrored feature whose halves differ: the other half, reflected (x → −x). */
  readonly mirror?: { readonly points: Vec2[]; readonly opacity: number };
}

/** The evaluated face as plain JSON. */
export interface Geometry {
  readonly muscles: Record<string, MuscleGeometry>;
  readonly segments: Record<string, SegmentGeometry>;
  /** In face.fills order (features in document order, fills in order). */
  readonly fills: { readonly offset: Vec2 }[];
}

/** Options of `evaluate` and `evaluateFrame`. */
export interface EvaluateOptions {
  /**
   * Makes the expression k times as strong: every value times k, as far as 1 (the face as
   * drawn at that intensity); past 1, each muscle's offset from rest is scaled on, up to where
   * the channels that pull it take it over their whole range, for an expression led by one channel
   * (a blend whose second channel is at half or more is already the face's strongest). 1 = as
   * defined, 0 = neutral, 1.5 a caricature of the same expression. 0…2, default 1.
   */
  readonly exaggeration?: number;
}
