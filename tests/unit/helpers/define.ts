// Hand-built face definitions for core tests, so they don't depend on the XML reader.
import type { FaceDefinition, MappingDef, SegmentDef, SplineType } from '../../../src/facedata/types.js';

export const loc = { file: 'test', line: 1, column: 1 };
export const black = { rgb: 0 };

export const pts = (...xyk: [number, number, string?][]) =>
  xyk.map(([x, y, node], i) => ({ x, y, node: node ?? `~anon${counter++}.${i}` }));
let counter = 0;

export function segment(
  id: string,
  type: SplineType,
  points: ReturnType<typeof pts>,
  extra: Partial<SegmentDef> = {},
): SegmentDef {
  return { id, color: black, width: 1, alpha: 1, spline: { type, points }, muscles: [], loc, ...extra };
}

export const linear = (y0: number, y1: number): MappingDef => ({
  type: 'polynomial',
  x0: 0,
  terms: [
    { exponent: 0, value: y0 },
    { exponent: 1, value: y1 - y0 },
  ],
});

export function face(parts: Partial<FaceDefinition>): FaceDefinition {
  return {
    muscleGroups: [],
    features: [],
    emotions: [],
    actions: [],
    expressions: [],
    overlays: [],
    underlays: [],
    files: ['test'],
    ...parts,
  };
}

/** A muscle group "g" of line muscles: id → [x0, y0, x1, y1, initTension?]. */
export function lineMuscles(spec: Record<string, [number, number, number, number, number?]>) {
  return {
    id: 'g',
    color: black,
    width: 1,
    alpha: 1,
    visible: false,
    zindex: 0,
    loc,
    muscles: Object.entries(spec).map(([id, [x0, y0, x1, y1, init]]) => ({
      id,
      group: 'g',
      initTension: init ?? 0,
      loc,
      spline: { type: 'line' as const, points: pts([x0, y0], [x1, y1]) },
    })),
  };
}
