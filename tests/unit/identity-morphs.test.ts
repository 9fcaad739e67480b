// The built-in face's morph targets (facedata/identity.xml): one per continuous identity
// parameter, each a plausible person at its ends, and the face's geometry rules holding at every
// parameter's extremes, alone and in pairs, for every emotion and action, at exaggeration 1 and 2:
// lids and lips never cross, the brows stay above the lids, nothing leaves the head, a blink
// still closes the eye. Checks on geometry, over the definition read from the files.
import { beforeAll, describe, expect, it } from 'vitest';
import { compileFace, evaluate } from '../../src/index.js';
import type { EmotionSet, Face, FaceDefinition, Geometry, MorphDef } from '../../src/index.js';
import { readFacedata } from '../../src/facedata/read.js';
import { applyIdentity } from '../../src/identity/apply.js';
import { asDefined, half, ruleChecker, type Half } from '../../src/core/geometry-rules.js';
import { maxGap, minGap, sample } from '../../src/core/curve-measures.js';
import { checkGeometryRules } from '../../src/core/rule-sweep.js';
import { gazeSet } from '../../src/core/gaze.js';
import { readBuiltInFace } from './built-in-face-files.js';

/** The parameters of ID.md section 2, in its order: face, eyes, brows, nose, mouth, ears, age. */
const PARAMETERS = [
  'face_width',
  'jaw',
  'chin',
  'cheeks',
  'forehead',
  'eye_size',
  'eye_spacing',
  'eye_tilt',
  'lid_fold',
  'brow_thickness',
  'brow_arch',
  'brow_height',
  'nose_length',
  'nose_width',
  'nose_tip',
  'mouth_width',
  'lip_fullness',
  'ears',
  'age',
];

let DEF: FaceDefinition;
let PLAIN: Face;
const morph = (id: string): MorphDef => DEF.morphs!.find((m) => m.id === id)!;
/** Each parameter's ends: min and max (age: only 1, its 0 is the face as drawn). */
const ends = (id: string): number[] => [morph(id).min, morph(id).max].filter((v) => v !== 0);
const faceAt = (values: Record<string, number>): Face => compileFace(applyIdentity(DEF, { values }));

const CLOSING = ['AU43', 'AU45'];
/** The gap between an eye's lids: [smallest (negative: crossed), largest (how far open)]. */
function lids(g: Geometry, side: Half): [number, number] {
  const upper = sample(asDefined(g, 'lid_upper', side)),
    lower = sample(asDefined(g, 'lid_lower', side)).reverse();
  return [minGap(upper, lower), maxGap(upper, lower)];
}

/**
 * What breaks on a face: every channel at 1 and at exaggeration 2, and a closed eye (AU43, AU45)
 * alone and with every emotion: it stays closed (open no wider than the face as drawn closes it,
 * by more than a tenth of the eye), and its lids never cross (but for the corrugator's press on
 * the inner lid in anger, disgust, fear and sadness, as on the face as drawn). `wide`: also
 * every emotion looking to the four corners of the gaze and under every viseme, exaggerated.
 */
function broken(face: Face, closedWidth: number, wide = false): string[] {
  const rules = ruleChecker(face);
  const out = rules.broken(rules.neutral).map((m) => `neutral: ${m}`);
  const at = (set: EmotionSet, exaggeration: number, name: string): void => {
    const found = rules.broken(evaluate(face, set, { exaggeration }));
    if (found.length) out.push(`${name}${exaggeration === 1 ? '' : `, exaggeration ${exaggeration}`}: ${found[0]}`);
  };
  for (const c of face.channels) for (const k of [1, 2]) at({ [c]: 1 }, k, c);
  for (const e of wide ? face.emotions : []) {
    for (const [x, y] of [
      [-1, -1],
      [-1, 1],
      [1, -1],
      [1, 1],
    ] as const)
      at({ [e]: 1, ...gazeSet(x, y) }, 2, `${e} + gaze ${x}, ${y}`);
    for (const v of face.visemes) at({ [e]: 1, [v]: 1 }, 2, `${e} + ${v}`);
  }
  for (const closing of CLOSING) {
    for (const e of ['', ...face.emotions]) {
      const g = evaluate(face, { [closing]: 1, ...(e && { [e]: 1 }) });
      const limit = ['anger', 'disgust', 'fear', 'sadness'].includes(e) ? -3 : -0.01;
      for (const side of ['right', 'left'] as const) {
        const [min, open] = lids(g, side);
        if (min < limit) out.push(`${closing}${e && ` + ${e}`} (${side}): the lids cross (${min.toFixed(2)})`);
        if (!e && open > closedWidth) out.push(`${closing} (${side}): the eye stays open ${open.toFixed(2)}`);
      }
    }
  }
  return out;
}

let CLOSED: number;

beforeAll(() => {
  const { sources } = readBuiltInFace('default');
  DEF = readFacedata(sources);
  PLAIN = compileFace(DEF);
  // the face as drawn, blinking, and a tenth of its eye's height open
  const g = evaluate(PLAIN, { AU45: 1 });
  const eye = lids(evaluate(PLAIN, {}), 'right')[1];
  CLOSED =
    Math.max(...CLOSING.map((c) => lids(evaluate(PLAIN, { [c]: 1 }), 'right')[1]), lids(g, 'right')[1]) + 0.1 * eye;
});

describe("the built-in face's morph targets (facedata/identity.xml)", () => {
  it("are the contract's parameters, in its order: -1..1 each, age 0..1", () => {
    expect(DEF.morphs!.map((m) => m.id)).toEqual(PARAMETERS);
    for (const m of DEF.morphs!) expect([m.id, m.min, m.max]).toEqual(m.id === 'age' ? ['age', 0, 1] : [m.id, -1, 1]);
  });

  it('draw the face as it is at 0', () => {
    const zero = faceAt(Object.fromEntries(PARAMETERS.map((id) => [id, 0])));
    const sets: EmotionSet[] = [{}, { joy: 1 }, { surprise: 0.75, AU45: 1 }];
    for (const set of sets) expect(evaluate(zero, set)).toEqual(evaluate(PLAIN, set));
  });

  // A parameter changes the person: at each end it moves what it names by a few face units (the
  // head is about 330 across), and the face at -1 differs from the face at +1.
  it.each(PARAMETERS.filter((id) => id !== 'age'))(
    '%s changes the neutral face at each end, the two ends apart',
    (id) => {
      const neutral = evaluate(PLAIN, {});
      const furthest = (g: Geometry): number =>
        Math.max(
          ...Object.entries(g.segments).flatMap(([sid, s]) =>
            s.points.map((p, k) =>
              Math.hypot(p[0] - neutral.segments[sid]!.points[k]![0], p[1] - neutral.segments[sid]!.points[k]![1]),
            ),
          ),
        );
      const lo = evaluate(faceAt({ [id]: -1 }), {}),
        hi = evaluate(faceAt({ [id]: 1 }), {});
      for (const g of [lo, hi]) {
        expect(furthest(g)).toBeGreaterThan(2.5);
        expect(furthest(g)).toBeLessThan(20); // a person, not a caricature
      }
      expect(lo).not.toEqual(hi);
    },
  );

  it('eye_size scales the eye and how far its lids travel: open at rest, wide open, narrowed in a smile', () => {
    const open = (f: Face, set: EmotionSet): number => lids(evaluate(f, set), 'right')[1];
    for (const [v, k] of [
      [-1, 0.85],
      [1, 1.15],
    ] as const) {
      const f = faceAt({ eye_size: v });
      const sets: EmotionSet[] = [{}, { surprise: 1 }, { joy: 1 }];
      for (const set of sets) expect(open(f, set) / open(PLAIN, set)).toBeCloseTo(k, 1);
    }
  });

  it("age shows the forehead lines, the folds beside the nose and the crow's feet faintly at rest, and lowers the upper lid", () => {
    const young = evaluate(PLAIN, {}),
      old = evaluate(faceAt({ age: 1 }), {});
    for (const id of ['wr_forehead_1', 'wr_nasolabial', 'wr_crowsfeet_2']) {
      expect(young.segments[id]!.opacity, id).toBe(0);
      expect(old.segments[id]!.opacity, id).toBeGreaterThan(0.03);
      expect(old.segments[id]!.opacity, id).toBeLessThan(0.35);
    }
    const lidTop = (g: Geometry): number => Math.min(...sample(g.segments.lid_upper!.points).map((p) => p[1]));
    expect(lidTop(old) - lidTop(young)).toBeGreaterThan(1.5);
    // the lines at rest are where an expression starts from: a smile still creases more
    expect(evaluate(faceAt({ age: 1 }), { joy: 1 }).segments.wr_crowsfeet_2!.opacity).toBeGreaterThan(
      old.segments.wr_crowsfeet_2!.opacity,
    );
  });

  // The eye's white is one rectangle for both eyes, centred on the midline and moved by the gaze:
  // it must still reach each eye's outer corner when the eyes look furthest sideways, however
  // wide-set and big the eyes are (or skin shows in the corner).
  it('keep the eyes white to their corners at the sideways gaze, for every end of the eye parameters and their pairs', () => {
    const eyes = ['eye_size', 'eye_spacing', 'eye_tilt', 'lid_fold'];
    const identities = [
      ...eyes.flatMap((id) => ends(id).map((v) => ({ [id]: v }))),
      ...[-1, 1].flatMap((a) => [-1, 1].map((b) => ({ eye_size: a, eye_spacing: b }))),
    ];
    for (const values of identities) {
      const face = faceAt(values);
      const fill = face.features[face.segments.find((s) => s.id === 'lid_upper')!.feature]!.fills[0]!;
      const rect = face.fills[fill]!.commands.find((c) => c.op === 'drawRect') as { x: number; width: number };
      for (const x of [-1, 1]) {
        const g = evaluate(face, gazeSet(x, 0));
        const [ox] = g.fills[fill]!.offset;
        const corners = (['right', 'left'] as const).flatMap((side) => [
          half(g, 'lid_upper', side).points[0]![0],
          half(g, 'lid_upper', side).points[3]![0],
        ]);
        expect(rect.x + ox, `${JSON.stringify(values)}, gaze ${x}`).toBeLessThan(Math.min(...corners));
        expect(rect.x + rect.width + ox, `${JSON.stringify(values)}, gaze ${x}`).toBeGreaterThan(Math.max(...corners));
      }
    }
  });

  // Every parameter's ends: the whole sweep of checkGeometryRules (every channel at six
  // intensities and its jumps, every pair of emotions; gaze and visemes are in `broken`).
  it.each(PARAMETERS)(
    'keep the geometry rules at the ends of %s, for every channel, pair, gaze and viseme, at exaggeration 1 and 2, and a blink still closes',
    (id) => {
      for (const v of ends(id)) {
        const face = faceAt({ [id]: v });
        const swept = checkGeometryRules(face, { gaze: [], visemes: [] }).map(
          (x) => `${x.channel} at ${x.intensity}: ${x.message}`,
        );
        expect([...swept, ...broken(face, CLOSED, true)], `${id} ${v}`).toEqual([]);
      }
    },
  );

  // Pairs: every parameter's ends with every other's (four faces a pair), for every channel at 1,
  // exaggeration 1 and 2, and the closed eye. Linear morphs can still add up where two move the same
  // nodes (the jaw and the chin, the lid fold and age); this is where that would show.
  it.each(PARAMETERS)('keep the geometry rules with %s at either end and any other parameter at either end', (id) => {
    const found: string[] = [];
    for (const other of PARAMETERS.slice(PARAMETERS.indexOf(id) + 1)) {
      for (const a of ends(id)) {
        for (const b of ends(other)) {
          const problems = broken(faceAt({ [id]: a, [other]: b }), CLOSED);
          if (problems.length) found.push(`${id} ${a} + ${other} ${b}: ${problems[0]}`);
        }
      }
    }
    expect(found).toEqual([]);
  });
});
