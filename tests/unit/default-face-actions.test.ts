// The built-in faces' (DRAWN_FACES, each in turn) FACS actions, its one-sided emotion (contempt) and its named expressions
// (facedata/actions.xml, emotions.xml, expressions.xml): each action moves what FACS describes
// for it and nothing else, on both sides or on one, and the face's geometry rules hold for every
// action, every expression and their exaggeration. Checks on geometry, not pixels.
import { beforeAll, describe, expect, it } from 'vitest';
import { evaluate, getBuiltInFace } from '../../src/index.js';
import { DRAWN_FACES, readBuiltInFace } from './built-in-face-files.js';
import type { EmotionSet, EvaluateOptions, Face, Geometry, Vec2 } from '../../src/index.js';
import { maxGap, minGap, sample } from '../../src/core/curve-measures.js';
import { asDefined, half, ruleChecker, type Half } from '../../src/core/geometry-rules.js';

// The face under test: set by each describe.each block's beforeAll.
let face: Face;
const geo = (set: EmotionSet, options?: EvaluateOptions): Geometry => evaluate(face, set, options);
let NEUTRAL: Geometry;
/** A gaze direction as actions (x to the page's right, y up; docs/emotions.md). */
const gazeSet = (x: number, y: number): EmotionSet =>
  Object.fromEntries(
    (
      [
        ['AU61', x],
        ['AU62', -x],
        ['AU63', y],
        ['AU64', -y],
      ] as const
    ).filter(([, v]) => v > 0),
  );
const name = (set: EmotionSet): string =>
  Object.entries(set)
    .map(([e, v]) => `${e} ${v}`)
    .join(' + ') || 'neutral';

// ---------------------------------------------------------------------------------------------
// What each action moves, from the FACS manual (Ekman, Friesen & Hager 2002): `moves` must move
// visibly, `may` may move too (a node shared with a moving segment, a minor appearance change
// FACS lists), and every other segment must stay where it is.

const FOREHEAD = ['wr_forehead_1', 'wr_forehead_2', 'wr_forehead_3'];
const CROWS_FEET = ['wr_crowsfeet_1', 'wr_crowsfeet_2', 'wr_crowsfeet_3'];

/** `iris`: the action moves the eye's fill (irises, pupils, highlights) that way, in face units at 1. */
interface ActionSpec {
  label: string;
  moves: string[];
  may?: string[];
  iris?: Vec2;
}
const ACTIONS: Record<string, ActionSpec> = {
  AU1: { label: 'inner brow raiser', moves: ['brow_line', 'wr_forehead_1'], may: FOREHEAD },
  AU2: { label: 'outer brow raiser', moves: ['brow_line', 'wr_forehead_1'], may: FOREHEAD },
  // the lowered brow pushes the inner half of the upper lid down (FACS: narrows the eye)
  AU4: { label: 'brow lowerer', moves: ['brow_line', 'wr_glabella', 'lid_upper'] },
  AU5: { label: 'upper lid raiser', moves: ['lid_upper'] },
  // the upper lid's outer corner is the lower lid's: it rises with it
  AU6: { label: 'cheek raiser', moves: ['lid_lower', 'wr_lowerlid', ...CROWS_FEET], may: ['lid_upper'] },
  AU7: { label: 'lid tightener', moves: ['lid_lower', 'lid_upper'] },
  // FACS AU9: nose wrinkles, nostril wings and upper lip up, inner brows lowered, lower lids
  // pushed up (infraorbital furrow), nasolabial furrow deepened
  AU9: {
    label: 'nose wrinkler',
    moves: ['wr_nose_1', 'wr_nose_2', 'nose_tip', 'nose_wing', 'lip_upper', 'wr_nasolabial', 'brow_line', 'lid_lower'],
    may: ['nose_side', 'lip_lower', 'lid_upper', 'wr_lowerlid'],
  },
  AU10: {
    label: 'upper lip raiser',
    moves: ['lip_upper', 'nose_wing', 'wr_nasolabial'],
    may: ['nose_tip', 'nose_side', 'lip_lower'],
  },
  AU12: { label: 'lip corner puller', moves: ['lip_upper', 'lip_lower', 'wr_nasolabial'], may: ['lip_lower_edge'] },
  AU14: { label: 'dimpler', moves: ['lip_upper', 'lip_lower', 'wr_corner_dimple'], may: ['lip_lower_edge'] },
  AU15: { label: 'lip corner depressor', moves: ['lip_upper', 'lip_lower'], may: ['lip_lower_edge'] },
  AU17: { label: 'chin raiser', moves: ['lip_lower', 'lip_lower_edge', 'wr_chin'], may: ['lip_upper', 'wr_dimple'] },
  AU20: { label: 'lip stretcher', moves: ['lip_upper', 'lip_lower'], may: ['lip_lower_edge'] },
  AU23: { label: 'lip tightener', moves: ['lip_upper', 'lip_lower', 'lip_lower_edge'] },
  AU24: { label: 'lip pressor', moves: ['lip_lower_edge'], may: ['lip_upper', 'lip_lower'] },
  AU25: { label: 'lips part', moves: ['lip_lower'], may: ['lip_lower_edge'] },
  // the corner follows the jaw a little, and the corner is the upper lip's too
  AU26: { label: 'jaw drop', moves: ['lip_lower', 'lip_lower_edge'], may: ['lip_upper'] },
  AU27: { label: 'mouth stretch', moves: ['lip_lower', 'lip_lower_edge'], may: ['lip_upper'] },
  AU43: { label: 'eyes closed', moves: ['lid_upper'], may: ['lid_lower'] },
  AU45: { label: 'blink', moves: ['lid_upper'], may: ['lid_lower'] },
  AU46: { label: 'wink', moves: ['lid_upper', 'wr_lowerlid', ...CROWS_FEET], may: ['lid_lower'] },
  // gaze (FACS eye positions): the irises turn, the upper lids follow the vertical turn
  AU61: { label: 'eyes turn left', moves: [], iris: [1, 0] },
  AU62: { label: 'eyes turn right', moves: [], iris: [-1, 0] },
  AU63: { label: 'eyes up', moves: ['lid_upper'], iris: [0, -1] },
  AU64: { label: 'eyes down', moves: ['lid_upper'], iris: [0, 1] },
};
const AUS = Object.keys(ACTIONS);

/** The named expressions, as facedata/expressions.xml defines them. */
const EXPRESSIONS: Record<string, EmotionSet> = {
  doubt: { 'AU1.left': 0.4, 'AU2.left': 1, 'AU4.right': 0.6, 'AU7.right': 0.6, 'AU14.right': 0.7, AU17: 0.4 },
  wink: { 'AU46.left': 1, 'AU12.left': 0.6 },
  smirk: { 'AU12.right': 0.75, 'AU14.right': 0.3, 'AU6.right': 0.3, 'AU7.right': 0.5 },
  sleepy: { AU43: 0.65, AU1: 0.2, AU26: 0.3 },
  thinking: { AU61: 1, AU63: 1, AU5: 1, AU1: 0.3, AU2: 0.25, 'AU20.left': 1, 'AU14.right': 0.8, AU23: 0.5 },
  pain: { AU4: 0.9, AU6: 0.8, AU7: 0.7, AU9: 0.6, AU10: 0.5, AU20: 0.7, AU25: 0.5, AU43: 0.6 },
};

// ---------------------------------------------------------------------------------------------
// Halves. The face is modelled on x < 0, the face's RIGHT (`points`); its left is the mirror
// half (`mirror.points`, drawn at x > 0; absent when the halves are the same): `half` and
// `asDefined` of src/core/geometry-rules.ts.

let SEGMENTS: string[];
/** The fill that draws both eyes' irises, pupils and highlights (the eye feature's). */
let EYE_FILL: number;
const irisOffset = (g: Geometry): Vec2 => g.fills[EYE_FILL]!.offset;
/** Node indices of a segment that rest on the midline (x = 0): they move by the mean of both sides. */
let MIDLINE: Map<string, number[]>;

const EPS = 0.05; // px: movement below this is not movement
/** How far a segment's half has moved from neutral (0 when it is invisible in both), and its opacity change. */
function change(g: Geometry, id: string, side: Half, skipMidline = false): { move: number; alpha: number } {
  const a = half(g, id, side),
    b = half(NEUTRAL, id, side);
  const mid = skipMidline ? MIDLINE.get(id)! : [];
  let move = 0;
  a.points.forEach((p, k) => {
    if (!mid.includes(k)) move = Math.max(move, Math.hypot(p[0] - b.points[k]![0], p[1] - b.points[k]![1]));
  });
  return { move: a.opacity > 0 || b.opacity > 0 ? move : 0, alpha: Math.abs(a.opacity - b.opacity) };
}
const changed = (c: { move: number; alpha: number }): boolean => c.move > EPS || c.alpha > 0.01;
/** The segments whose `side` half visibly changed. */
const movedOn = (g: Geometry, side: Half): string[] => SEGMENTS.filter((id) => changed(change(g, id, side)));

// ---------------------------------------------------------------------------------------------
// The face's geometry rules (src/core/geometry-rules.ts, shared with the face editor), for both
// halves of a geometry.

const eyeOpening = (g: Geometry, side: Half): number =>
  maxGap(sample(asDefined(g, 'lid_upper', side)), sample(asDefined(g, 'lid_lower', side)).reverse());

let RULES: ReturnType<typeof ruleChecker>;
/** Every rule broken by a geometry, on both halves, as messages (empty when all hold): src/core/geometry-rules.ts. */
const broken = (g: Geometry): string[] => RULES.broken(g);

const SIDES = [
  ['', 'both sides'],
  ['.left', 'left'],
  ['.right', 'right'],
] as const;

// ---------------------------------------------------------------------------------------------

describe.each(DRAWN_FACES)('the built-in face "%s"', (faceName) => {
  beforeAll(() => {
    ({ face } = readBuiltInFace(faceName));
    NEUTRAL = geo({});
    SEGMENTS = face.segments.map((s) => s.id);
    EYE_FILL = face.features[face.segments.find((s) => s.id === 'lid_upper')!.feature]!.fills[0]!;
    MIDLINE = new Map(
      SEGMENTS.map((id) => [id, NEUTRAL.segments[id]!.points.flatMap((p, i) => (p[0] === 0 ? [i] : []))]),
    );
    RULES = ruleChecker(face);
  });

  describe('FACS actions', () => {
    it('defines the action units with their FACS names', async () => {
      expect([...face.actions]).toEqual(AUS);
      for (const a of face.definition.actions) expect(a.label, a.id).toBe(ACTIONS[a.id]!.label);
      expect((await getBuiltInFace(faceName)).actions).toEqual(face.actions);
    });

    it.each(AUS)('%s moves what FACS describes for it and nothing else', (au) => {
      const { moves, may = [], iris } = ACTIONS[au]!;
      for (const v of [0.25, 0.5, 1]) {
        const g = geo({ [au]: v });
        // only gaze moves the irises, and it moves them its way
        const [ox, oy] = irisOffset(g);
        if (!iris) expect([ox, oy], `${au} ${v}: the irises stay`).toEqual([0, 0]);
        else expect(ox * iris[1] - oy * iris[0], `${au} ${v}: the irises go straight`).toBe(0);
        if (iris)
          expect(ox * iris[0] + oy * iris[1], `${au} ${v}: the irises move its way`).toBeGreaterThanOrEqual(5 * v);
        for (const side of ['right', 'left'] as const) {
          const moved = movedOn(g, side);
          expect(
            moved.filter((id) => !moves.includes(id) && !may.includes(id)),
            `${au} ${v}, ${side}: moves what it should not`,
          ).toEqual([]);
          expect(
            moves.filter((id) => !moved.includes(id)),
            `${au} ${v}, ${side}: does not move`,
          ).toEqual([]);
        }
      }
      // and 0.25 is already visible: a node of something it moves goes 2 px, or a wrinkle fades
      // in, or the irises move (by more than 1.25: a pupil against the white shows less)
      const quarter = geo({ [au]: 0.25 });
      const seen =
        moves.some((id) => {
          const c = change(quarter, id, 'right');
          return c.move > 2 || c.alpha > 0.25;
        }) || Math.hypot(...irisOffset(quarter)) > 1.25;
      expect(seen, `${au} 0.25 is visible`).toBe(true);
    });

    // The jaw lies on the midline: it is one muscle for both sides, so one side of AU26 or AU27
    // opens the mouth half as far, evenly (no lopsided mouth).
    const JAW = ['AU26', 'AU27'];
    it.each(JAW)('%s on one side drops the jaw half as far, evenly', (au) => {
      for (const side of ['left', 'right']) {
        const g = geo({ [`${au}.${side}`]: 1 });
        expect(Object.values(g.segments).filter((s) => s.mirror).length, `${au}.${side}`).toBe(0);
        expect(g.muscles.jaw!.tension).toBeCloseTo(geo({ [au]: 1 }).muscles.jaw!.tension / 2, 12);
      }
    });

    it.each(AUS.filter((au) => !JAW.includes(au)))(
      "%s: .left moves only the face's left half, .right only its right; the midline by half",
      (au) => {
        const both = geo({ [au]: 1 });
        for (const [key, mine, other] of [
          [`${au}.left`, 'left', 'right'],
          [`${au}.right`, 'right', 'left'],
        ] as const) {
          const g = geo({ [key]: 1 });
          // its own half moves like with both sides (the midline aside)
          for (const id of SEGMENTS) {
            const p = half(g, id, mine).points,
              q = half(both, id, mine).points,
              mid = MIDLINE.get(id)!;
            p.forEach((pt, k) => {
              if (!mid.includes(k))
                expect(Math.hypot(pt[0] - q[k]![0], pt[1] - q[k]![1]), `${key}: ${id} node ${k}`).toBeLessThan(1e-9);
            });
            expect(half(g, id, mine).opacity, `${key}: ${id} opacity`).toBeCloseTo(half(both, id, mine).opacity, 12);
          }
          // the other half stays, except the midline nodes, which move half as far as with both sides
          expect(
            SEGMENTS.filter((id) => changed(change(g, id, other, true))),
            `${key} moves the ${other} half`,
          ).toEqual([]);
          for (const id of SEGMENTS) {
            const n = NEUTRAL.segments[id]!.points,
              p = g.segments[id]!.points,
              q = both.segments[id]!.points;
            for (const k of MIDLINE.get(id)!) {
              expect(p[k]![0], `${key}: ${id} node ${k} on the midline`).toBeCloseTo(0, 9);
              expect(p[k]![1] - n[k]![1], `${key}: ${id} node ${k} moves by the mean of the sides`).toBeCloseTo(
                (q[k]![1] - n[k]![1]) / 2,
                9,
              );
            }
          }
          // one side set is what FACS draws for that side
          expect(
            movedOn(g, mine).filter((id) => !ACTIONS[au]!.moves.includes(id) && !(ACTIONS[au]!.may ?? []).includes(id)),
            key,
          ).toEqual([]);
        }
      },
    );

    it('moves each action the way FACS says', () => {
      const N = NEUTRAL;
      const P = (g: Geometry, id: string, k: number): Vec2 => g.segments[id]!.points[k]!;
      const dy = (g: Geometry, id: string, k: number): number => P(g, id, k)[1] - P(N, id, k)[1];
      const dx = (g: Geometry, id: string, k: number): number => P(g, id, k)[0] - P(N, id, k)[0];
      const a = (au: string): Geometry => geo({ [au]: 1 });
      const open = (g: Geometry): number => eyeOpening(g, 'right');
      const mouth = (g: Geometry): number => P(g, 'lip_lower', 3)[1] - P(g, 'lip_upper', 0)[1];
      const op = (g: Geometry, id: string): number => g.segments[id]!.opacity;
      // brows: AU1 raises the inner end most (oblique), AU2 the outer end most (arched), AU4 lowers the inner end and pulls it in
      expect(dy(a('AU1'), 'brow_line', 0)).toBeLessThan(-15);
      expect(dy(a('AU1'), 'brow_line', 0)).toBeLessThan(dy(a('AU1'), 'brow_line', 3) - 10);
      expect(dy(a('AU2'), 'brow_line', 3)).toBeLessThan(-12);
      expect(dy(a('AU2'), 'brow_line', 3)).toBeLessThan(dy(a('AU2'), 'brow_line', 0) - 10);
      expect(dy(a('AU4'), 'brow_line', 0)).toBeGreaterThan(15);
      expect(dx(a('AU4'), 'brow_line', 0)).toBeGreaterThan(5);
      expect(op(a('AU4'), 'wr_glabella')).toBeGreaterThan(0.5);
      for (const au of ['AU1', 'AU2']) expect(op(a(au), 'wr_forehead_1'), au).toBeGreaterThan(0.4);
      // eyes: AU5 opens wide, AU6 and AU7 narrow from below (AU6 with crow's feet, AU7 without), AU43/45/46 close
      expect(open(a('AU5'))).toBeGreaterThan(open(N) + 8);
      for (const au of ['AU6', 'AU7']) {
        expect(open(a(au)), au).toBeLessThan(open(N) - 8);
        expect(dy(a(au), 'lid_lower', 1), au).toBeLessThan(-8);
      }
      expect(op(a('AU6'), 'wr_crowsfeet_2')).toBeGreaterThan(0.5);
      expect(op(a('AU7'), 'wr_crowsfeet_2')).toBe(0);
      for (const au of ['AU43', 'AU45', 'AU46']) {
        expect(open(a(au)), `${au} closes the eye (what is left is under the lids' strokes)`).toBeLessThan(2);
        expect(open(geo({ [au]: 0.5 })), `${au} 0.5 half closes it`).toBeLessThan(open(N) / 2);
      }
      expect(op(a('AU46'), 'wr_crowsfeet_2')).toBeGreaterThan(0.5);
      // nose and upper lip: AU9 wrinkles the nose and lowers the inner brow, AU10 lifts the upper lip more and leaves nose and brows smooth
      expect(op(a('AU9'), 'wr_nose_1')).toBeGreaterThan(0.6);
      expect(dy(a('AU9'), 'brow_line', 0)).toBeGreaterThan(3);
      expect(dy(a('AU9'), 'nose_wing', 2)).toBeLessThan(-3);
      expect(op(a('AU10'), 'wr_nose_1')).toBe(0);
      expect(dy(a('AU10'), 'lip_upper', 0)).toBeLessThan(dy(a('AU9'), 'lip_upper', 0) - 5);
      expect(dy(a('AU10'), 'lip_upper', 0)).toBeLessThan(-15);
      // mouth corner: AU12 up and out, AU14 in (and a crease beside it), AU15 down, AU20 straight out, AU23 in
      const c = (g: Geometry): Vec2 => [dx(g, 'lip_upper', 3), dy(g, 'lip_upper', 3)];
      expect(c(a('AU12'))[1]).toBeLessThan(-18);
      expect(c(a('AU12'))[0]).toBeLessThan(-8);
      expect(c(a('AU14'))[0]).toBeGreaterThan(3);
      expect(Math.abs(c(a('AU14'))[1])).toBeLessThan(5);
      expect(op(a('AU14'), 'wr_corner_dimple')).toBeGreaterThan(0.5);
      expect(c(a('AU15'))[1]).toBeGreaterThan(15);
      expect(c(a('AU20'))[0]).toBeLessThan(-12);
      expect(Math.abs(c(a('AU20'))[1])).toBeLessThan(5);
      expect(c(a('AU23'))[0]).toBeGreaterThan(5);
      expect(Math.abs(c(a('AU24'))[0])).toBeLessThan(2);
      // thinner lips: AU23 and AU24 bring the lower lip's outer edge up, AU24 most
      expect(dy(a('AU23'), 'lip_lower_edge', 0)).toBeLessThan(-4);
      expect(dy(a('AU24'), 'lip_lower_edge', 0)).toBeLessThan(dy(a('AU23'), 'lip_lower_edge', 0) - 3);
      // AU17 pushes the lower lip up with a wrinkled chin
      expect(dy(a('AU17'), 'lip_lower', 3)).toBeLessThan(-6);
      expect(op(a('AU17'), 'wr_chin')).toBeGreaterThan(0.5);
      // opening: AU25 parts the lips with the jaw shut, AU26 drops the jaw, AU27 further
      expect(a('AU25').muscles.jaw!.tension).toBe(0);
      expect(mouth(a('AU25'))).toBeGreaterThan(6);
      expect(mouth(a('AU26'))).toBeGreaterThan(15);
      expect(mouth(a('AU27'))).toBeGreaterThan(mouth(a('AU26')) + 12);
    });

    it.each(AUS)(
      "%s keeps the face's geometry rules at 0.25, 0.5 and 1, on both sides and on one, also exaggerated",
      (au) => {
        for (const [suffix] of SIDES) {
          for (const v of [0.25, 0.5, 1]) {
            const set = { [au + suffix]: v };
            expect(broken(geo(set)), name(set)).toEqual([]);
            expect(broken(geo(set, { exaggeration: 2 })), `${name(set)}, exaggeration 2`).toEqual([]);
          }
        }
      },
    );

    it('keeps a closed eye closed in blends: the closing actions hold the lower lid and the levator', () => {
      const lids = (g: Geometry, side: Half): number =>
        minGap(sample(asDefined(g, 'lid_upper', side)), sample(asDefined(g, 'lid_lower', side)).reverse());
      for (const closing of ['AU43', 'AU45', 'AU46', 'wink', 'sleepy']) {
        for (const e of face.emotions) {
          const g = geo({ [closing]: 1, [e]: 1 });
          for (const side of ['right', 'left'] as const) {
            // the corrugator of anger, disgust, fear and sadness still presses the inner upper
            // lid down a little (under the lid's stroke); every other emotion leaves the lids apart
            const limit = ['anger', 'disgust', 'fear', 'sadness'].includes(e) ? -3 : -0.01;
            expect(lids(g, side), `${closing} + ${e}, ${side}`).toBeGreaterThanOrEqual(limit);
          }
        }
      }
    });

    it.each(AUS)('%s changes smoothly with intensity (nothing jumps)', (au) => {
      for (const [suffix] of SIDES) expect(jumps({ [au + suffix]: 1 }), au + suffix).toEqual([]);
    });
  });

  /** Where a set, raised from 0 to its values in 40 steps, jumps: a node by 6 px or more, an opacity by 0.25. */
  const jumps = (set: EmotionSet): string[] => RULES.jumps(set);

  describe('gaze (AU61-AU64)', () => {
    const GRID = [-1, -0.5, 0, 0.5, 1];
    const LIDS = ['lid_upper', 'lid_lower'];

    it('at 0 is the face without it, exactly', () => {
      const zero = { AU61: 0, AU62: 0, AU63: 0, AU64: 0 };
      const sets: EmotionSet[] = [{}, { joy: 1 }, { AU12: 1, 'AU45.left': 0.5 }, { doubt: 1 }];
      for (const set of sets) expect(geo({ ...set, ...zero }), name(set)).toEqual(geo(set));
    });

    it('moves only the irises, pupils, highlights and lids: every other segment and fill stays put', () => {
      for (const base of [{}, ...face.emotions.map((e) => ({ [e]: 0.75 })), { AU43: 0.5 }]) {
        const b = geo(base);
        for (const x of GRID) {
          for (const y of GRID) {
            const g = geo({ ...base, ...gazeSet(x, y) });
            for (const id of SEGMENTS.filter((s) => !LIDS.includes(s))) {
              for (const side of ['right', 'left'] as const)
                expect(half(g, id, side), `${name(base)}, gaze ${x}, ${y}: ${id} (${side})`).toEqual(half(b, id, side));
            }
            g.fills.forEach((f, i) => {
              if (i !== EYE_FILL) expect(f, `${name(base)}, gaze ${x}, ${y}: fill ${i}`).toEqual(b.fills[i]);
            });
          }
        }
      }
    });

    it('turns both eyes the same way on screen, further the further a direction says, and the upper lids follow up and down', () => {
      // one fill draws both irises (a circle in each eye), so one offset moves both alike
      const circles = face.fills[EYE_FILL]!.commands.filter((c) => c.op === 'drawCircle');
      expect(circles.some((c) => c.x < 0) && circles.some((c) => c.x > 0)).toBe(true);
      const [x1] = irisOffset(geo(gazeSet(1, 0))),
        [xh] = irisOffset(geo(gazeSet(0.5, 0)));
      expect(x1).toBeGreaterThan(8); // the page's right: the viewer's right is the face's left
      // an ease-out, 1.5v − 0.5v²: half way out is 62.5 % of the turn, 0.3 already 40 %
      expect(xh).toBeCloseTo(0.625 * x1, 9);
      expect(irisOffset(geo(gazeSet(0.3, 0)))[0]).toBeCloseTo(0.405 * x1, 9);
      expect(irisOffset(geo(gazeSet(-1, 0)))[0]).toBeLessThan(-8);
      expect(irisOffset(geo(gazeSet(0, 1)))[1]).toBeLessThan(-4); // up is −y in face units
      expect(irisOffset(geo(gazeSet(0, -1)))[1]).toBeGreaterThan(4);
      expect(irisOffset(geo(gazeSet(1, 1)))).toEqual([
        irisOffset(geo(gazeSet(1, 0)))[0],
        irisOffset(geo(gazeSet(0, 1)))[1],
      ]);
      const lid = (g: Geometry, side: Half): number =>
        (half(g, 'lid_upper', side).points[1]![1] + half(g, 'lid_upper', side).points[2]![1]) / 2;
      for (const side of ['right', 'left'] as const) {
        const n = lid(NEUTRAL, side),
          down = lid(geo(gazeSet(0, -1)), side) - n,
          up = n - lid(geo(gazeSet(0, 1)), side);
        expect(down, `${side}: looking down lowers the upper lid`).toBeGreaterThan(4);
        expect(up, `${side}: looking up raises it a little`).toBeGreaterThan(1);
        expect(up, `${side}: less than looking down lowers it`).toBeLessThan(down);
        expect(lid(geo(gazeSet(1, 0)), side), `${side}: a sideways look leaves it`).toBe(n);
      }
    });

    // The eye white is a rectangle in the same fill, so it moves with the irises: it must still
    // fill both eyes at the widest turn, with the eyes as wide open as they go.
    it('keeps the eye white under both eyes at every turn', () => {
      const rect = face.fills[EYE_FILL]!.commands.find((c) => c.op === 'drawRect')!;
      if (rect.op !== 'drawRect') throw new Error('no eye white');
      const bases: EmotionSet[] = [{}, { AU5: 1 }, { surprise: 1 }];
      for (const base of bases) {
        for (const x of GRID) {
          for (const y of GRID) {
            const g = geo({ ...base, ...gazeSet(x, y) }, { exaggeration: 2 });
            const [ox, oy] = irisOffset(g);
            for (const side of ['right', 'left'] as const) {
              const outline = [
                ...sample(half(g, 'lid_upper', side).points),
                ...sample(half(g, 'lid_lower', side).points),
              ];
              for (const [px, py] of outline) {
                expect(
                  px >= rect.x + ox &&
                    px <= rect.x + rect.width + ox &&
                    py >= rect.y + oy &&
                    py <= rect.y + rect.height + oy,
                  `${name(base)}, gaze ${x}, ${y}: ${side} eye at ${px}, ${py}`,
                ).toBe(true);
              }
            }
          }
        }
      }
    });

    it('set on one side turns both eyes half as far', () => {
      for (const au of ['AU61', 'AU62', 'AU63', 'AU64']) {
        const [x, y] = irisOffset(geo({ [au]: 1 })),
          [lx, ly] = irisOffset(geo({ [`${au}.left`]: 1 }));
        expect(lx, au).toBeCloseTo(x / 2, 9);
        expect(ly, au).toBeCloseTo(y / 2, 9);
      }
    });
  });

  describe('contempt', () => {
    it('is the seventh emotion, after the six', () => {
      expect([...face.emotions]).toEqual(['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust', 'contempt']);
    });

    it("is one-sided at the mouth: the face's left corner hooked up, the right one lowered; each side channel is its half with its lid", () => {
      const mouth = ['lip_upper', 'lip_lower', 'lip_lower_edge'];
      for (const v of [0.25, 0.5, 1]) {
        const g = geo({ contempt: v });
        expect(
          movedOn(g, 'right').filter((id) => changed(change(g, id, 'right', true))),
          `contempt ${v}: the right half`,
        ).toEqual([...mouth, 'lid_upper']);
        expect(
          movedOn(g, 'left')
            .filter((id) => changed(change(g, id, 'left', true)))
            .sort(),
          `contempt ${v}: the left half`,
        ).toEqual([...mouth, 'lid_upper', 'wr_corner_dimple'].sort());
      }
      // each side channel is its half of the face, and turns the eyes (one muscle for both) half as far
      const both = geo({ contempt: 0.7 });
      for (const [key, mine, other] of [
        ['contempt.left', 'left', 'right'],
        ['contempt.right', 'right', 'left'],
      ] as const) {
        const g = geo({ [key]: 0.7 });
        expect(
          movedOn(g, other).filter((id) => changed(change(g, id, other, true))),
          `${key} leaves the ${other} half`,
        ).toEqual([]);
        for (const id of [...mouth, 'wr_corner_dimple', 'lid_upper'])
          expect(half(g, id, mine), `${key}: ${id}`).toEqual(half(both, id, mine));
        expect(irisOffset(g)[0], `${key}: the look`).toBeCloseTo(irisOffset(both)[0] / 2, 9);
      }
    });

    // In blind checks a corner raised far read as smug, a tightened corner alone as a smirk, a
    // look down as thinking, an upper lip lifted over the teeth as a lip bite, and one corner
    // tucked a little up under heavy lids was named right but as too faint: contempt slants the
    // closed mouth, hooked up at one end, under heavy lids looking away sideways.
    it("reads as disdain at a glance, not a smile or a smirk: a slanted closed mouth hooked up at one end, heavy lids, a sideways look; no cheeks, no crow's feet, no folds", () => {
      const corner = (g: Geometry, side: Half): Vec2 => half(g, 'lip_upper', side).points[3]!;
      const rise = (g: Geometry, side: Half): number => corner(NEUTRAL, side)[1] - corner(g, side)[1];
      const sleepy = geo({ sleepy: 1 });
      for (const v of [0.5, 1]) {
        const g = geo({ contempt: v }),
          at = `contempt ${v}`;
        expect(rise(g, 'left'), `${at}: the left corner goes up`).toBeGreaterThan(12 * v);
        expect(rise(g, 'right'), `${at}: the right corner goes down`).toBeLessThan(-5 * v);
        expect(
          rise(g, 'left') - rise(g, 'right'),
          `${at}: the mouth slants (over 20 between its corners at 1)`,
        ).toBeGreaterThan(20 * v);
        // a smile pulls the corner out as far as up: contempt's is held in by the buccinator
        expect(corner(g, 'left')[0] - corner(NEUTRAL, 'left')[0], `${at}: and not out`).toBeLessThan(0.5);
        expect(half(g, 'wr_corner_dimple', 'left').opacity, `${at}: the crease`).toBeGreaterThan(0.5);
        for (const side of ['left', 'right'] as const) {
          for (const id of ['wr_crowsfeet_2', 'wr_nasolabial', 'wr_lowerlid'])
            expect(half(g, id, side).opacity, `${at}: ${id} (${side})`).toBe(0);
          const gap = half(g, 'lip_lower', side).points[1]![1] - half(g, 'lip_upper', side).points[2]![1];
          expect(gap, `${at}: the lips stay closed (${side})`).toBeLessThan(2);
          expect(half(g, 'brow_line', side), `${at}: the brows stay (${side})`).toEqual(
            half(NEUTRAL, 'brow_line', side),
          );
          expect(eyeOpening(g, side), `${at}: heavy lids (${side})`).toBeLessThan(
            (v === 1 ? 0.65 : 0.8) * eyeOpening(NEUTRAL, side),
          );
          expect(eyeOpening(g, side), `${at}: but open, twice sleepy's (${side})`).toBeGreaterThan(
            2 * eyeOpening(sleepy, side),
          );
        }
        const [x, y] = irisOffset(g);
        expect(x, `${at}: the eyes look away, to the face's right (the page's left)`).toBeLessThan(-5 * v);
        expect(y, `${at}: level, not down (thinking) or up`).toBe(0);
      }
    });

    it('keeps the geometry rules and changes smoothly', () => {
      for (const v of [0.25, 0.5, 1]) {
        expect(broken(geo({ contempt: v })), `contempt ${v}`).toEqual([]);
        expect(broken(geo({ contempt: v }, { exaggeration: 2 })), `contempt ${v}, exaggeration 2`).toEqual([]);
      }
      expect(jumps({ contempt: 1 })).toEqual([]);
    });

    it('keeps the geometry rules blended with every other emotion, action, viseme and expression, at exaggeration 1 and 2', () => {
      const found: string[] = [];
      for (const other of [...face.emotions, ...face.actions, ...face.visemes, ...face.expressions].filter(
        (c) => c !== 'contempt',
      )) {
        for (const [a, b] of [
          [1, 1],
          [1, 0.5],
          [0.5, 1],
        ] as const) {
          for (const exaggeration of [1, 2]) {
            const messages = broken(geo({ contempt: a, [other]: b }, { exaggeration }));
            if (messages.length)
              found.push(`contempt ${a} + ${other} ${b}, exaggeration ${exaggeration}: ${messages[0]}`);
          }
        }
      }
      expect(found).toEqual([]);
    });
  });

  describe('expressions', () => {
    it('lists every expression, each evaluating to its channels scaled by its value', () => {
      expect([...face.expressions]).toEqual(Object.keys(EXPRESSIONS));
      for (const [x, set] of Object.entries(EXPRESSIONS)) {
        expect(geo({ [x]: 1 }), x).toEqual(geo(set));
        const half = Object.fromEntries(Object.entries(set).map(([k, v]) => [k, v * 0.5]));
        expect(geo({ [x]: 0.5 }), `${x} 0.5`).toEqual(geo(half));
      }
    });

    it('keeps the geometry rules at 0.5 and 1, also exaggerated, and changes smoothly', () => {
      for (const x of Object.keys(EXPRESSIONS)) {
        for (const v of [0.5, 1]) {
          expect(broken(geo({ [x]: v })), `${x} ${v}`).toEqual([]);
          expect(broken(geo({ [x]: v }, { exaggeration: 2 })), `${x} ${v}, exaggeration 2`).toEqual([]);
        }
        expect(jumps({ [x]: 1 }), x).toEqual([]);
      }
    });

    it('puts the one-sided expressions on their side', () => {
      const brow = (g: Geometry, side: Half, k: number): number => half(g, 'brow_line', side).points[k]![1];
      const corner = (g: Geometry, side: Half): Vec2 => half(g, 'lip_upper', side).points[3]!;
      const N = NEUTRAL;
      // doubt, the sceptical look: the left brow up, the right one down over a narrowed eye
      const doubt = geo({ doubt: 1 });
      expect(brow(doubt, 'left', 2)).toBeLessThan(brow(N, 'left', 2) - 12);
      expect(brow(doubt, 'right', 0)).toBeGreaterThan(brow(N, 'right', 0) + 5);
      expect(eyeOpening(doubt, 'right')).toBeLessThan(eyeOpening(N, 'right') - 3);
      expect(eyeOpening(doubt, 'left')).toBeGreaterThan(eyeOpening(doubt, 'right') + 3);
      // wink: the left eye shut, the right one open, the left corner up
      const wink = geo({ wink: 1 });
      expect(eyeOpening(wink, 'left')).toBeLessThan(2);
      expect(eyeOpening(wink, 'right')).toBeCloseTo(eyeOpening(N, 'right'), 9);
      expect(corner(wink, 'left')[1]).toBeLessThan(corner(N, 'left')[1] - 10);
      expect(corner(wink, 'right')).toEqual(corner(N, 'right'));
      // smirk: the right corner up and the eye on that side narrowed (knowing); the left half stays
      const smirk = geo({ smirk: 1 });
      expect(corner(smirk, 'right')[1]).toBeLessThan(corner(N, 'right')[1] - 10);
      expect(corner(smirk, 'left')).toEqual(corner(N, 'left'));
      expect(eyeOpening(smirk, 'right')).toBeLessThan(eyeOpening(N, 'right') - 3);
      expect(eyeOpening(smirk, 'left')).toBeCloseTo(eyeOpening(N, 'left'), 9);
      // sleepy: heavy lids on both sides; pain: brows down, eyes narrowed, nose wrinkled
      for (const side of ['left', 'right'] as const) {
        expect(eyeOpening(geo({ sleepy: 1 }), side), `sleepy ${side}`).toBeLessThan(eyeOpening(N, side) / 2);
        const pain = geo({ pain: 1 });
        expect(brow(pain, side, 0), `pain ${side}`).toBeGreaterThan(brow(N, side, 0) + 15);
        expect(eyeOpening(pain, side), `pain ${side}`).toBeLessThan(eyeOpening(N, side) - 8);
        expect(half(pain, 'wr_nose_1', side).opacity).toBeGreaterThan(0.5);
      }
      // thinking: the eyes as far up and to the face's left as they go, the upper lids raised
      // over them (white under the irises), both brows lifted alike without a frown (one raised
      // is doubt's, a frown read as displeasure), the mouth pushed to the left: both corners
      // move that way (+x), the right one tucked in with its crease, neither pulled down, the
      // chin not pushed up
      const thinking = geo({ thinking: 1 }),
        look = geo({ AU61: 1, AU63: 1 });
      expect(irisOffset(thinking)).toEqual(irisOffset(look));
      expect(irisOffset(thinking)[0]).toBeGreaterThan(5);
      expect(irisOffset(thinking)[1]).toBeLessThan(-5);
      for (const side of ['left', 'right'] as const) {
        expect(eyeOpening(thinking, side), side).toBeGreaterThan(eyeOpening(look, side) + 3);
        expect(brow(thinking, side, 0), side).toBeLessThan(brow(N, side, 0) - 5);
        expect(half(thinking, 'wr_glabella', side).opacity, side).toBe(0);
        expect(corner(thinking, side)[1], side).toBeLessThan(corner(N, side)[1] + 5);
      }
      expect(brow(thinking, 'left', 2)).toBeCloseTo(brow(thinking, 'right', 2), 6);
      expect(half(thinking, 'wr_chin', 'left').opacity).toBe(0);
      expect(corner(thinking, 'left')[0]).toBeGreaterThan(corner(N, 'left')[0] + 3);
      expect(corner(thinking, 'right')[0]).toBeGreaterThan(corner(N, 'right')[0] + 3);
      expect(corner(thinking, 'right')[1]).toBeLessThanOrEqual(corner(N, 'right')[1]);
      expect(half(thinking, 'wr_corner_dimple', 'right').opacity).toBeGreaterThan(0.3);
      expect(half(thinking, 'wr_corner_dimple', 'left').opacity).toBe(0);
    });
  });
});
