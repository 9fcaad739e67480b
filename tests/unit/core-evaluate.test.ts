import { describe, expect, it } from 'vitest';
import { compileFace } from '../../src/core/compile.js';
import { evaluate } from '../../src/core/evaluate.js';
import type { FeatureDef } from '../../src/facedata/types.js';
import { face, lineMuscles, linear, loc, pts, segment } from './helpers/define.js';

const feature = (parts: Partial<FeatureDef>): FeatureDef => ({
  stroked: true,
  filled: false,
  mirrored: false,
  static: false,
  zindex: 0,
  segments: [],
  fills: [],
  loc,
  ...parts,
});

// Muscle "up" moves straight up by 10 over its range; "right" moves right by 20, resting at 0.5.
const muscles = lineMuscles({ up: [0, 0, 0, -10], right: [0, 0, 20, 0, 0.5] });

describe('tensions', () => {
  const def = face({
    muscleGroups: [muscles],
    emotions: [
      {
        id: 'e1',
        label: 'joy',
        loc,
        influences: [{ group: 'g', muscle: 'up', priority: 1, mapping: linear(0, 1), loc }],
      },
      {
        id: 'e2',
        label: 'fear',
        loc,
        influences: [{ group: 'g', muscle: 'up', priority: 3, mapping: linear(0, -1), loc }],
      },
    ],
  });
  const f = compileFace(def);

  it('stays at initTension with no active emotion', () => {
    const g = evaluate(f, {});
    expect(g.muscles.up!.tension).toBe(0);
    expect(g.muscles.right!.tension).toBe(0.5);
    expect(g.muscles.right!.point).toEqual([10, 0]);
  });

  it('is the mapping of a single emotion', () => {
    expect(evaluate(f, { joy: 0.4 }).muscles.up!.tension).toBeCloseTo(0.4, 12);
  });

  it('blends by value × priority', () => {
    // joy 0.5 → y = 0.5, weight 0.5·1; fear 0.5 → y = −0.5, weight 0.5·3
    // t = (0.5·0.5 + 1.5·(−0.5)) / (0.5 + 1.5) = (0.25 − 0.75) / 2 = −0.25
    expect(evaluate(f, { joy: 0.5, fear: 0.5 }).muscles.up!.tension).toBeCloseTo(-0.25, 12);
  });

  it('clamps emotion values to [0, 1]', () => {
    expect(evaluate(f, { joy: 7 }).muscles.up!.tension).toBeCloseTo(1, 12);
    expect(evaluate(f, { joy: -2 }).muscles.up!.tension).toBe(0);
  });

  it('rejects unknown names and non-numbers with the known emotions listed', () => {
    expect(() => evaluate(f, { anger: 1 })).toThrow(TypeError);
    expect(() => evaluate(f, { anger: 1 })).toThrow(/Unknown emotion "anger".*joy, fear/);
    expect(() => evaluate(f, { joy: Number.NaN })).toThrow(/finite number.*joy, fear/);
    expect(() => evaluate(f, { joy: '0.5' as unknown as number })).toThrow(TypeError);
    expect(() => evaluate(f, null as unknown as {})).toThrow(TypeError);
  });

  it('lists the emotions by label', () => {
    expect(f.emotions).toEqual(['joy', 'fear']);
  });
});

describe('nodes', () => {
  const def = face({
    muscleGroups: [muscles],
    emotions: [
      {
        id: 'e',
        label: 'joy',
        loc,
        influences: [
          { group: 'g', muscle: 'up', priority: 1, mapping: linear(0, 1), loc },
          { group: 'g', muscle: 'right', priority: 1, mapping: linear(0, 0.5), loc }, // 0.5 + 0.5 = 1 at joy 1
        ],
      },
    ],
    features: [
      feature({
        segments: [
          // Node "shared" is the end of a and the start of b: one node.
          segment('a', 'line', pts([0, 0], [10, 0, 'shared']), {
            muscles: [
              { group: 'g', muscle: 'up', node: 1, weight: 0.5 },
              { group: 'g', muscle: 'up', node: 1, weight: 2 }, // replaces 0.5
            ],
          }),
          segment('b', 'quadraticbezier', pts([10, 0, 'shared'], [15, 5], [20, 0]), {
            muscles: [
              { group: 'g', muscle: 'right', node: 2, weight: 1 },
              { group: 'g', muscle: 'up', weight: 1 }, // no nodenum: every node
            ],
          }),
        ],
      }),
    ],
  });
  const f = compileFace(def);

  it('start where the file puts them', () => {
    const g = evaluate(f, {});
    expect(g.segments.a!.points).toEqual([
      [0, 0],
      [10, 0],
    ]);
    expect(g.segments.b!.points).toEqual([
      [10, 0],
      [15, 5],
      [20, 0],
    ]);
  });

  it('move by Σ w·(M(tension) − M(initTension)), shared by every segment naming them', () => {
    const g = evaluate(f, { joy: 1 });
    // up at t = 1 moves (0, −10). Node "shared": declared weight 2 in a (replacing 0.5),
    // weight 1 via b's all-nodes addmuscle, which replaces 2 again: the last declaration wins.
    expect(g.segments.a!.points[1]).toEqual([10, -10]);
    expect(g.segments.b!.points[0]).toEqual([10, -10]);
    // b's end: up (0, −10) plus right from its initTension 0.5 to 0.5 + 0.5: (20·1 − 20·0.5, 0) = (10, 0)
    expect(g.segments.b!.points[2]).toEqual([30, -10]);
    // a's start has no muscle
    expect(g.segments.a!.points[0]).toEqual([0, 0]);
  });

  it('does not change the face: same input, same output', () => {
    const once = JSON.stringify(evaluate(f, { joy: 0.3 }));
    evaluate(f, { joy: 1 });
    expect(JSON.stringify(evaluate(f, { joy: 0.3 }))).toBe(once);
    expect(JSON.parse(once)).toEqual(evaluate(f, { joy: 0.3 }));
  });
});

describe('joiners', () => {
  const def = face({
    muscleGroups: [muscles],
    emotions: [
      {
        id: 'e',
        label: 'joy',
        loc,
        influences: [{ group: 'g', muscle: 'up', priority: 1, mapping: linear(0, 1), loc }],
      },
    ],
    features: [
      feature({
        segments: [
          // A = (−3, 0), R0 = (0, 0), R3 = (6, 8), B = (6, 11)
          segment('j', 'joiner', pts([-3, 0], [0, 0], [6, 8], [6, 11]), {
            muscles: [{ group: 'g', muscle: 'up', node: 5, weight: 1 }],
          }),
        ],
      }),
    ],
  });
  const f = compileFace(def);

  it('have six nodes with R1, R2 derived for C1 continuity', () => {
    const p = evaluate(f, {}).segments.j!.points;
    expect(p).toHaveLength(6);
    // |R0R3| = 10. R1 = R0 + (1, 0)·10/3. R2 = R3 + (R3 − B)/|R3B|·10/3 = (6, 8) + (0, −1)·10/3
    expect(p[2]![0]).toBeCloseTo(10 / 3, 12);
    expect(p[2]![1]).toBeCloseTo(0, 12);
    expect(p[3]![0]).toBeCloseTo(6, 12);
    expect(p[3]![1]).toBeCloseTo(8 - 10 / 3, 12);
  });

  it('recompute R1, R2 when their nodes move', () => {
    // B moves up by 10 to (6, 1): R3 − B = (0, 7), |R3B| = 7 → R2 = (6, 8 + 10/3)
    const p = evaluate(f, { joy: 1 }).segments.j!.points;
    expect(p[5]).toEqual([6, 1]);
    expect(p[3]![1]).toBeCloseTo(8 + 10 / 3, 12);
  });
});

describe('opacity and fills', () => {
  const def = face({
    muscleGroups: [muscles],
    emotions: [
      {
        id: 'e',
        label: 'joy',
        loc,
        influences: [{ group: 'g', muscle: 'up', priority: 1, mapping: linear(0, 1), loc }],
      },
      {
        id: 'g',
        label: 'glance',
        loc,
        influences: [{ group: 'g', muscle: 'right', priority: 1, mapping: linear(0, 1), loc }],
      },
    ],
    features: [
      feature({
        segments: [
          segment('wrinkle', 'line', pts([0, 0], [1, 0]), {
            alphaMapping: { group: 'g', muscle: 'up', mapping: linear(-0.5, 1.5) },
          }),
          segment('plain', 'line', pts([0, 0], [1, 0]), { alpha: 0.25 }),
          segment('brushed', 'line', pts([0, 0], [1, 0]), {
            alpha: 0.25,
            brush: { startWidth: 1, maxWidth: 2, endWidth: 1, color: { rgb: 0 }, alpha: 0.75 },
          }),
        ],
        fills: [
          { commands: [], muscles: [{ group: 'g', muscle: 'up', weight: 0.5 }], loc },
          { commands: [], muscles: [], loc },
          {
            commands: [],
            muscles: [
              { group: 'g', muscle: 'up', weight: 0.5 },
              { group: 'g', muscle: 'right', weight: 0.5 },
            ],
            loc,
          },
        ],
      }),
    ],
  });
  const f = compileFace(def);

  it('comes from the alpha mapping of the source tension, clamped to [0, 1]', () => {
    expect(evaluate(f, {}).segments.wrinkle!.opacity).toBe(0); // −0.5 clamped
    expect(evaluate(f, { joy: 0.5 }).segments.wrinkle!.opacity).toBeCloseTo(0.5, 12); // −0.5 + 2·0.5
    expect(evaluate(f, { joy: 1 }).segments.wrinkle!.opacity).toBe(1); // 1.5 clamped
  });

  it('is the stroke style alpha, else the segment alpha, without a mapping', () => {
    const g = evaluate(f, { joy: 1 });
    expect(g.segments.plain!.opacity).toBe(0.25);
    expect(g.segments.brushed!.opacity).toBe(0.75);
  });

  it('moves fills by weight × muscle displacement from a pivot at 0,0, several muscles summed', () => {
    expect(evaluate(f, {}).fills).toEqual([{ offset: [0, 0] }, { offset: [0, 0] }, { offset: [0, 0] }]);
    expect(evaluate(f, { joy: 1 }).fills).toEqual([{ offset: [0, -5] }, { offset: [0, 0] }, { offset: [0, -5] }]);
    // 'right' rests at tension 0.5 (x = 10): glance 0.5 takes it to 1 (x = 20), weight 0.5
    expect(evaluate(f, { glance: 0.5 }).fills[2]).toEqual({ offset: [5, 0] });
    expect(evaluate(f, { joy: 1, glance: 0.5 }).fills[2]).toEqual({ offset: [5, -5] });
  });
});
