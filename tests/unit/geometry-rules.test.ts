// The geometry rules (src/core/geometry-rules.ts): the curve measures worked by hand, the rules
// holding on the built-in face, and each rule caught on a face broken on purpose, with the
// channel and intensity that breaks it (what the editor's checks show).
import { describe, expect, it } from 'vitest';
import { compileFace, evaluate, getBuiltInFace, getDefaultFace } from '../../src/index.js';
import { DRAWN_FACES } from './built-in-face-files.js';
import type { FaceDefinition, MappingDef, Vec2 } from '../../src/index.js';
import { findIrises, pupilOutside, ruleChecker } from '../../src/core/geometry-rules.js';
import {
  cubic,
  headPolygon,
  insidePolygon,
  maxGap,
  minGap,
  monotonicX,
  sample,
  yAt,
} from '../../src/core/curve-measures.js';
import { checkGeometryRules } from '../../src/core/rule-sweep.js';
import { gazeSet } from '../../src/core/gaze.js';
import { nodeKeyAt, nodePosition, setNodePosition } from '../../src/core/node-identity.js';

const DEF = getDefaultFace().definition;
const face = getDefaultFace();

describe('curve measures', () => {
  const line = (a: Vec2, b: Vec2): Vec2[] => [
    a,
    [a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3],
    [a[0] + (2 * (b[0] - a[0])) / 3, a[1] + (2 * (b[1] - a[1])) / 3],
    b,
  ];

  it('samples a cubic and reads y at x', () => {
    expect(cubic(line([0, 0], [3, 6]), 0.5)).toEqual([1.5, 3]);
    const c = sample(line([0, 0], [10, 10]), 10);
    expect(c).toHaveLength(11);
    expect(yAt(c, 2.5)).toBeCloseTo(2.5, 12);
    expect(yAt(c, 11)).toBeUndefined();
  });

  it('measures the gap between two curves, negative where they cross', () => {
    const upper = sample(line([0, 0], [10, 0])),
      lower = sample(line([0, 4], [10, 4]));
    expect(maxGap(upper, lower)).toBeCloseTo(4, 12);
    expect(minGap(upper, lower)).toBeCloseTo(4, 12);
    const crossing = sample(line([0, -2], [10, 2]));
    expect(minGap(crossing, sample(line([0, 0], [10, 0])))).toBeLessThan(0);
  });

  it('tells a folded curve and a point outside a polygon', () => {
    expect(
      monotonicX([
        [0, 0],
        [1, 0],
        [2, 0],
      ]),
    ).toBe(true);
    expect(
      monotonicX([
        [0, 0],
        [2, 0],
        [1, 0],
        [3, 0],
      ]),
    ).toBe(false);
    const square: Vec2[] = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    expect(insidePolygon(square, [5, 5])).toBe(true);
    expect(insidePolygon(square, [15, 5])).toBe(false);
    const head = headPolygon((id) => evaluate(face, {}).segments[id]!.points);
    expect(insidePolygon(head, [0, 0])).toBe(true);
    expect(insidePolygon(head, [0, -400])).toBe(false);
  });
});

/** The definition with one emotion's influence on a muscle given another mapping. */
function withMapping(def: FaceDefinition, emotion: string, muscle: string, mapping: MappingDef): FaceDefinition {
  return {
    ...def,
    emotions: def.emotions.map((e) =>
      e.label !== emotion
        ? e
        : { ...e, influences: e.influences.map((i) => (i.muscle === muscle ? { ...i, mapping } : i)) },
    ),
  };
}

describe('the rules', () => {
  it('all hold on the built-in face, for every channel and pair', () => {
    const rules = ruleChecker(face);
    expect(rules.broken(rules.neutral)).toEqual([]);
    expect(checkGeometryRules(face)).toEqual([]);
  });

  // One channel at intensity v and exaggeration k is drawn as at k·v (up to 1, then as full
  // intensity exaggerated by k·v), so one sweep of k·v from 0 to 2 covers the whole grid of
  // intensity × exaggeration, channel by channel. Steps of 0.02: the lips of sadness crossed
  // over a band of 0.16 that the six levels above miss.
  const STEP = 0.02;
  const drawnAs = (u: number) => (u <= 1 ? { v: u, k: 1 } : { v: 1, k: u });

  it('a channel at intensity v and exaggeration k is drawn as at k·v (what the sweep below relies on)', () => {
    for (const channel of ['sadness', 'contempt', face.channels[face.channels.length - 1]!]) {
      for (const [v, k] of [
        [0.3, 2],
        [0.45, 1.5],
        [0.8, 1.5],
        [0.9, 2],
      ] as const) {
        const { v: w, k: kk } = drawnAs(v * k);
        expect(evaluate(face, { [channel]: v }, { exaggeration: k })).toEqual(
          evaluate(face, { [channel]: w }, { exaggeration: kk }),
        );
      }
    }
  });

  it.each(DRAWN_FACES)(
    'hold on the built-in face %s for every channel over intensity × exaggeration, in steps of 0.02',
    async (name) => {
      const built = await getBuiltInFace(name);
      const rules = ruleChecker(built);
      const broken: string[] = [];
      for (const channel of built.channels) {
        for (let i = 1; i * STEP <= 2 + 1e-9; i++) {
          const { v, k } = drawnAs(Math.round(i * STEP * 100) / 100);
          const found = rules.broken(evaluate(built, { [channel]: v }, { exaggeration: k }));
          if (found.length) {
            broken.push(`${channel} at ${v} (exaggeration ${k}): ${found[0]}`);
            break; // the first per channel is enough to say what is wrong
          }
        }
      }
      expect(broken).toEqual([]);
    },
  );

  it('catch lids that cross, and say which emotion at which intensity', () => {
    // the lower lid's two control points pulled far up, above the upper lid
    let def = DEF;
    for (const n of [1, 2]) {
      const key = nodeKeyAt(def, 'lid_lower', n)!;
      const p = nodePosition(def, key)!;
      def = setNodePosition(def, key, p.x, p.y - 70);
    }
    const broken = compileFace(def);
    const rules = ruleChecker(broken);
    expect(rules.broken(rules.neutral).join('\n')).toMatch(/lids cross/);
    const found = checkGeometryRules(broken, { channels: ['joy'], pairs: [] });
    expect(found[0]).toMatchObject({ channel: 'joy', intensity: 0.1, rule: 'shape', set: { joy: 0.1 } });
    expect(found[0]!.message).toMatch(/lids cross/);
  });

  it('catch a feature that leaves the head', () => {
    const key = nodeKeyAt(DEF, 'brow_line', 3)!;
    const p = nodePosition(DEF, key)!;
    const rules = ruleChecker(compileFace(setNodePosition(DEF, key, p.x - 200, p.y)));
    expect(rules.broken(rules.neutral).join('\n')).toMatch(/brow_line leaves the head/);
  });

  it('catch a jump between nearby intensities, at the intensity where it happens', () => {
    // joy's zygomaticus switched on at once between 0.5 and 0.51
    const mapping: MappingDef = { type: 'sine', x0: 0.5, x1: 0.51, y0: 0, y1: 1 };
    const jumpy = compileFace(withMapping(DEF, 'joy', 'zygomaticus_major', mapping));
    const found = checkGeometryRules(jumpy, { channels: ['joy'], pairs: [], levels: [] });
    expect(found).toHaveLength(1);
    expect(found[0]).toMatchObject({ channel: 'joy', rule: 'jump' });
    expect(found[0]!.intensity).toBeCloseTo(21 / 40, 12);
    expect(found[0]!.message).toMatch(/^jumps at 21\/40: /);
  });

  it('catch a pupil that leaves the eye, naming the gaze and the channel', () => {
    // the eyes turned three times as far to the face's left (the page's right)
    const def: FaceDefinition = {
      ...DEF,
      muscleGroups: DEF.muscleGroups.map((g) => ({
        ...g,
        muscles: g.muscles.map((m) =>
          m.id !== 'rectus_medialis'
            ? m
            : {
                ...m,
                spline: {
                  ...m.spline,
                  points: m.spline.points.map((p, i) =>
                    i === 0 ? p : { ...p, x: p.x + 2 * (p.x - m.spline.points[0]!.x) },
                  ),
                },
              },
        ),
      })),
    };
    const wide = compileFace(def);
    expect(
      ruleChecker(wide)
        .broken(evaluate(wide, { AU61: 1 }))
        .join('\n'),
    ).toMatch(/right: the pupil at -31,3 is beyond the eye corner/);
    const found = checkGeometryRules(wide, { channels: ['joy'], pairs: [], levels: [] });
    expect(found.map((v) => v.channel)).toEqual(['neutral + gaze 1, -1', 'joy + gaze 1, -1']);
    expect(found[0]!.set).toEqual({ AU61: 1, AU64: 1 });
    expect(found[0]!.message).toMatch(/pupil .* is beyond the eye corner/);
  });

  it('check the channels at the exaggerations asked for, naming the exaggeration', () => {
    // the upper lid's lifter twice as long: sadness at 1 still holds, at exaggeration 2 the lids cross
    const def: FaceDefinition = {
      ...DEF,
      muscleGroups: DEF.muscleGroups.map((g) => ({
        ...g,
        muscles: g.muscles.map((m) =>
          m.id !== 'levator_palpebrae'
            ? m
            : {
                ...m,
                spline: {
                  ...m.spline,
                  points: m.spline.points.map((p, i) =>
                    i === 0 ? p : { ...p, x: 2 * p.x - m.spline.points[0]!.x, y: 2 * p.y - m.spline.points[0]!.y },
                  ),
                },
              },
        ),
      })),
    };
    const long = compileFace(def);
    const only = { channels: ['sadness'], pairs: [], gaze: [], visemes: [], levels: [1], steps: 0 };
    expect(checkGeometryRules(long, only)).toEqual([]);
    const found = checkGeometryRules(long, { ...only, exaggerations: [1, 2] });
    expect(found).toHaveLength(1);
    expect(found[0]).toMatchObject({
      channel: 'sadness, exaggeration 2',
      intensity: 1,
      rule: 'shape',
      set: { sadness: 1 },
    });
    expect(found[0]!.message).toMatch(/lids cross/);
  });

  it('leave out rules whose segments a face lacks', () => {
    const bare: FaceDefinition = {
      ...DEF,
      features: DEF.features.map((f) => ({ ...f, segments: f.segments.map((s) => ({ ...s, id: `x_${s.id}` })) })),
    };
    const rules = ruleChecker(compileFace(bare));
    expect(rules.broken(rules.neutral)).toEqual([]);
  });
});

describe('the iris rule', () => {
  // an eye from (-100, 0) to (-20, 0): the upper lid 10 above the middle, the lower 10 below
  const upper: Vec2[] = sample([
    [-100, 0],
    [-80, -13.3],
    [-40, -13.3],
    [-20, 0],
  ]);
  const lower: Vec2[] = sample([
    [-100, 0],
    [-80, 13.3],
    [-40, 13.3],
    [-20, 0],
  ]);
  const closed: Vec2[] = sample([
    [-100, 0],
    [-80, 0.1],
    [-40, 0.1],
    [-20, 0],
  ]);

  it('keeps the pupil between the corners, an iris radius from each, and between the lids as they are or at rest', () => {
    const open = { upper, lower };
    expect(pupilOutside(open, open, [-60, 0], 10)).toBeUndefined();
    expect(pupilOutside(open, open, [-91, 0], 10)).toBe('beyond the eye corner');
    expect(pupilOutside(open, open, [-89, 0], 10)).toBeUndefined();
    expect(pupilOutside(open, open, [-29, 0], 10)).toBe('beyond the eye corner');
    expect(pupilOutside(open, open, [-60, -11], 10)).toBe('above the upper lid');
    expect(pupilOutside(open, open, [-60, 11], 10)).toBe('below the lower lid');
    // a closed eye has no inside of its own: the lids cover the pupil, which stays in the eye at rest
    const shut = { upper: closed, lower: closed };
    expect(pupilOutside(shut, open, [-60, 3], 10)).toBeUndefined();
    expect(pupilOutside(shut, open, [-60, -11], 10)).toBe('above the upper lid');
    expect(pupilOutside(shut, open, [-15, 0], 10)).toBe('beyond the eye corner');
    // a wide-open eye lets it go further
    const wide = {
      upper: sample([
        [-100, 0],
        [-80, -30],
        [-40, -30],
        [-20, 0],
      ]),
      lower,
    };
    expect(pupilOutside(wide, open, [-60, -15], 10)).toBeUndefined();
  });

  it.each(DRAWN_FACES)('finds both irises of the face %s: a circle in each eye', async (name) => {
    const built = await getBuiltInFace(name);
    const irises = findIrises(built, evaluate(built, {}), ['lid_upper', 'lid_lower']);
    expect(irises.right).toMatchObject({ x: -64, radius: 17 });
    expect(irises.left).toMatchObject({ x: 64, radius: 17 });
  });

  // The sweep the brief asks for: gaze over a grid × every channel and expression at 1 × exaggeration 1 and 2.
  it.each(DRAWN_FACES)(
    'holds on the face %s over gaze (a 5 × 5 grid over −1…1) × every channel and expression × exaggeration 1 and 2',
    async (name) => {
      const built = await getBuiltInFace(name);
      const rules = ruleChecker(built);
      const grid = [-1, -0.5, 0, 0.5, 1];
      const broken: string[] = [];
      for (const channel of ['', ...built.channels, ...built.expressions]) {
        search: for (const x of grid) {
          for (const y of grid) {
            for (const exaggeration of [1, 2]) {
              const set = { ...(channel && { [channel]: 1 }), ...gazeSet(x, y) };
              const found = rules.broken(evaluate(built, set, { exaggeration }));
              if (found.length) {
                broken.push(`${channel || 'neutral'}, gaze ${x}, ${y}, exaggeration ${exaggeration}: ${found[0]}`);
                break search;
              }
            }
          }
        }
      }
      expect(broken).toEqual([]);
    },
  );

  it('is part of checkGeometryRules for a face with gaze', () => {
    expect(checkGeometryRules(face, { channels: ['joy', 'AU43', 'AU5'], pairs: [], gaze: [-1, 0.5, 1] })).toEqual([]);
  });
});
