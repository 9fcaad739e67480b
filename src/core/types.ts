// The compiled face and what evaluating it gives. A Face is immutable after compileFace; all
// per-evaluation numbers live in a Frame (flat typed arrays) so a live renderer can reuse one
// Frame per face and allocate nothing per animation frame.
import type { FaceDefinition, FeatureDef, FillDef, MappingDef, SegmentDef, SplineType } from '../facedata/types.js';

/** An emotion set: emotion label → intensity in [0, 1] (values are clamped). */
export type EmotionSet = Readonly<Record<string, number>>;

export interface CompiledInfluence {
  readonly emotion: number; // index into face.emotions
  readonly priority: number;
  readonly mapping: MappingDef;
}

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
  readonly influences: readonly CompiledInfluence[];
}

export interface CompiledSegment {
  readonly id: string;
  readonly def: SegmentDef;
  readonly feature: number; // index into face.features
  readonly type: SplineType;
  /** Node indices in nodenum order: 2, 3, 4, or 6 for a joiner (A, R0, R1, R2, R3, B). */
  readonly nodes: Int32Array;
  /** Muscle index of the alpha mapping's source, or -1 (opacity is then constant). */
  readonly alphaMuscle: number;
  /** Opacity when there is no alpha mapping. */
  readonly baseOpacity: number;
}

export interface CompiledFill {
  readonly def: FillDef;
  readonly feature: number;
  readonly muscle: number; // -1: the fill does not move
  readonly weight: number;
}

export interface CompiledFeature {
  readonly def: FeatureDef;
  /** Document order (files in order, then position in file). */
  readonly index: number;
  readonly segments: readonly number[]; // indices into face.segments, in order
  readonly fills: readonly number[]; // indices into face.fills, in order
}

export interface Face {
  readonly definition: FaceDefinition;
  /** The emotion labels the face defines, in document order. */
  readonly emotions: readonly string[];
  readonly muscles: readonly CompiledMuscle[];
  readonly nodeCount: number;
  /** Initial node positions, x,y interleaved. */
  readonly initialNodes: Float64Array;
  readonly segments: readonly CompiledSegment[];
  readonly fills: readonly CompiledFill[];
  /** In document order; `drawOrder` lists them by zindex (stable). */
  readonly features: readonly CompiledFeature[];
  readonly drawOrder: readonly number[];
  readonly muscleIndex: ReadonlyMap<string, number>;
  readonly emotionIndex: ReadonlyMap<string, number>;
}

/** The evaluated numbers of one face state. Reused across evaluations by live renderers. */
export interface Frame {
  readonly tensions: Float64Array; // per muscle
  readonly nodes: Float64Array; // x,y per node
  readonly opacities: Float64Array; // per segment, in [0, 1]
  readonly fillOffsets: Float64Array; // x,y per fill
}

export type Vec2 = [number, number];

/** The evaluated face as plain JSON. */
export interface Geometry {
  readonly muscles: Record<string, { readonly tension: number; readonly point: Vec2 }>;
  readonly segments: Record<string, { readonly points: Vec2[]; readonly opacity: number }>;
  /** In face.fills order (features in document order, fills in order). */
  readonly fills: { readonly offset: Vec2 }[];
}
