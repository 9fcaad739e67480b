// Hand-written FaceDefinitions for the renderer tests (the Facedata parser is tested elsewhere).
import { compileFace } from '../../src/core/compile.js';
import type { Face } from '../../src/core/types.js';
import type {
  BrushDef,
  Color,
  DrawCommand,
  EmotionDef,
  FaceDefinition,
  FeatureDef,
  FillDef,
  MappingDef,
  MuscleGroupDef,
  NodeMuscleDef,
  OverlayDef,
  PointDef,
  SegmentDef,
  SplineType,
} from '../../src/facedata/types.js';

const loc = { file: '#1', line: 1, column: 1 };
let anon = 0;

/** A point; `node` names it (shared with other points of the same name), else it is anonymous. */
export const P = (x: number, y: number, node?: string): PointDef => ({ x, y, node: node ?? `#p${anon++}` });

export const rgb = (v: number, theme?: string): Color => (theme === undefined ? { rgb: v } : { rgb: v, theme });

export function segment(id: string, type: SplineType, points: PointDef[], more: Partial<SegmentDef> = {}): SegmentDef {
  return { id, color: rgb(0x333333), width: 2, alpha: 1, spline: { type, points }, muscles: [], loc, ...more };
}

export function brush(
  startWidth: number,
  maxWidth: number,
  endWidth: number,
  color = rgb(0x222222),
  alpha = 1,
): BrushDef {
  return { startWidth, maxWidth, endWidth, color, alpha };
}

export function feature(segments: SegmentDef[], more: Partial<FeatureDef> = {}): FeatureDef {
  return { stroked: true, filled: false, mirrored: false, static: false, zindex: 0, segments, fills: [], loc, ...more };
}

export function fill(commands: DrawCommand[], ...muscles: FillDef['muscles']): FillDef {
  return { commands, muscles, loc };
}

export function group(
  id: string,
  muscles: { id: string; type: SplineType; points: PointDef[]; initTension?: number }[],
  more: Partial<MuscleGroupDef> = {},
): MuscleGroupDef {
  return {
    id,
    color: rgb(0xff0000),
    width: 1,
    alpha: 1,
    visible: false,
    zindex: 0,
    loc,
    ...more,
    muscles: muscles.map((m) => ({
      id: m.id,
      group: id,
      initTension: m.initTension ?? 0,
      spline: { type: m.type, points: m.points },
      loc,
    })),
  };
}

export const sineMap = (x0: number, x1: number, y0: number, y1: number): MappingDef => ({
  type: 'sine',
  x0,
  x1,
  y0,
  y1,
});

export function emotion(
  label: string,
  influences: { group: string; muscle: string; mapping: MappingDef; priority?: number }[],
): EmotionDef {
  return {
    id: label,
    label,
    influences: influences.map((i) => ({
      group: i.group,
      muscle: i.muscle,
      priority: i.priority ?? 1,
      mapping: i.mapping,
      loc,
    })),
    loc,
  };
}

export const addMuscle = (group: string, muscle: string, node?: number, weight = 1): NodeMuscleDef =>
  node === undefined ? { group, muscle, weight } : { group, muscle, node, weight };

export function overlay(id: string, url: string, more: Partial<OverlayDef> = {}): OverlayDef {
  return { id, url, x: 0, y: 0, scale: 1, alpha: 1, loc, ...more };
}

export function definition(parts: Partial<FaceDefinition>): FaceDefinition {
  return {
    muscleGroups: [],
    features: [],
    emotions: [],
    actions: [],
    expressions: [],
    overlays: [],
    underlays: [],
    files: ['#1'],
    ...parts,
  };
}

export const face = (parts: Partial<FaceDefinition>): Face => compileFace(definition(parts));

/**
 * A small but complete test face: a mirrored filled head with a skin fill, mirrored eyes whose
 * iris fill moves with a muscle and whose lids close, brush brows, a mouth joiner, and a
 * wrinkle that fades in with joy.
 */
export function testFace(extra: Partial<FaceDefinition> = {}): Face {
  return face({
    muscleGroups: [
      group(
        'feature',
        [
          { id: 'm_lid', type: 'line', points: [P(0, 0), P(0, 12)] },
          { id: 'm_iris', type: 'line', points: [P(0, 0), P(8, 0)] },
          { id: 'm_mouth', type: 'line', points: [P(0, 0), P(0, -20)] },
          { id: 'm_brow', type: 'line', points: [P(0, 0), P(0, -10)] },
        ],
        { color: rgb(0x00aaff), width: 1.5, alpha: 0.8 },
      ),
    ],
    features: [
      feature(
        [
          segment('head_top', 'cubicbezier', [P(0, -130, 'top'), P(60, -130), P(100, -90), P(100, -10, 'cheek')], {
            width: 3,
          }),
          segment('head_bottom', 'cubicbezier', [P(100, -10, 'cheek'), P(100, 80), P(50, 130), P(0, 130, 'chin')], {
            width: 3,
          }),
        ],
        {
          filled: true,
          mirrored: true,
          zindex: 0,
          fills: [
            fill([
              { op: 'beginFill', color: rgb(0xf1c27d, 'skin'), alpha: 1 },
              { op: 'drawRect', x: -200, y: -200, width: 400, height: 400 },
              { op: 'endFill' },
            ]),
          ],
        },
      ),
      feature(
        [
          segment('upperlid', 'cubicbezier', [P(65, -20, 'eye_r'), P(55, -45), P(25, -45), P(15, -20, 'eye_l')], {
            brush: brush(1, 4, 2),
            muscles: [addMuscle('feature', 'm_lid', 1), addMuscle('feature', 'm_lid', 2)],
          }),
          segment('lowerlid', 'cubicbezier', [P(15, -20, 'eye_l'), P(25, 0), P(55, 0), P(65, -20, 'eye_r')], {
            width: 1.5,
          }),
        ],
        {
          filled: true,
          mirrored: true,
          zindex: 1,
          fills: [
            fill(
              [
                { op: 'beginFill', color: rgb(0xffffff), alpha: 1 },
                { op: 'drawRect', x: -100, y: -60, width: 200, height: 80 },
                { op: 'endFill' },
                { op: 'beginFill', color: rgb(0x3a7bd5, 'eyes'), alpha: 1 },
                { op: 'drawCircle', x: 40, y: -22, radius: 11 },
                { op: 'endFill' },
                { op: 'beginFill', color: rgb(0x3a7bd5, 'eyes'), alpha: 1 },
                { op: 'drawCircle', x: -40, y: -22, radius: 11 },
                { op: 'endFill' },
                { op: 'lineStyle', thickness: 1, color: rgb(0), alpha: 1 },
                { op: 'beginFill', color: rgb(0), alpha: 1 },
                { op: 'drawEllipse', x: 36, y: -26, width: 8, height: 8 },
                { op: 'endFill' },
                { op: 'beginFill', color: rgb(0), alpha: 1 },
                { op: 'drawEllipse', x: -44, y: -26, width: 8, height: 8 },
                { op: 'endFill' },
              ],
              { group: 'feature', muscle: 'm_iris', weight: 1 },
            ),
          ],
        },
      ),
      feature(
        [
          segment('brow', 'quadraticbezier', [P(12, -55), P(40, -72), P(72, -58)], {
            brush: brush(2, 7, 0.5),
            muscles: [addMuscle('feature', 'm_brow')],
          }),
        ],
        { mirrored: true, zindex: 2 },
      ),
      feature(
        [
          segment('mouth', 'joiner', [P(-60, 40), P(-40, 70, 'mouth_l'), P(40, 70, 'mouth_r'), P(60, 40)], {
            brush: brush(1.5, 5, 1.5, rgb(0x8a3324)),
            muscles: [addMuscle('feature', 'm_mouth', 1), addMuscle('feature', 'm_mouth', 4)],
          }),
          segment('wrinkle', 'line', [P(58, 55), P(68, 75)], {
            width: 1.5,
            alphaMapping: { group: 'feature', muscle: 'm_mouth', mapping: sineMap(0.2, 0.8, 0, 1) },
          }),
        ],
        { mirrored: false, zindex: 2 },
      ),
    ],
    emotions: [
      emotion('joy', [{ group: 'feature', muscle: 'm_mouth', mapping: sineMap(0, 1, 0, 1) }]),
      emotion('sleepy', [{ group: 'feature', muscle: 'm_lid', mapping: sineMap(0, 1, 0, 1) }]),
      emotion('look', [{ group: 'feature', muscle: 'm_iris', mapping: sineMap(0, 1, 0, 1) }]),
      emotion('angry', [{ group: 'feature', muscle: 'm_brow', mapping: sineMap(0, 1, 0, -1) }]),
    ],
    ...extra,
  });
}
