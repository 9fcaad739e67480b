// The built-in faces drawn in files (DRAWN_FACES: facedata/, facedata/faces/NAME/), each: it loads,
// getBuiltInFace(name) is the same face, and each emotion moves what it should; the same tests
// for every face. Checks on geometry, not pixels: points come from evaluate().
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { evaluate, getBuiltInFace, getDefaultFace } from '../../src/index.js';
import { readFacedata } from '../../src/facedata/read.js';
import { expandDefinition, expandMorphs } from '../../src/core/compact-format.js';
import type { CompactDefinition } from '../../src/core/compact-format.js';
import { compactOf, DRAWN_FACES, faceDir, readBuiltInFace } from './built-in-face-files.js';
import type { EmotionSet, Face, Geometry, Vec2 } from '../../src/index.js';
import { maxGap, sample } from '../../src/core/curve-measures.js';
import { ruleChecker } from '../../src/core/geometry-rules.js';

// The face under test: set by each describe.each block's beforeAll.
let DIR: string, files: string[], face: Face, compact: CompactDefinition, full: CompactDefinition;

const EMOTIONS = ['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust'] as const;
const LEVELS = [0.1, 0.25, 0.5, 0.75, 0.9, 1];
const PAIRS: [string, string][] = EMOTIONS.flatMap((a, i) =>
  EMOTIONS.slice(i + 1).map((b): [string, string] => [a, b]),
);

/** Every emotion at several intensities, every pair at 0.75 and as uneven mixes. */
const SETS: EmotionSet[] = [
  {},
  ...EMOTIONS.flatMap((e) => LEVELS.map((v) => ({ [e]: v }))),
  ...PAIRS.flatMap(([a, b]) => [
    { [a]: 0.75, [b]: 0.75 },
    { [a]: 1, [b]: 0.35 },
    { [a]: 0.35, [b]: 1 },
    { [a]: 1, [b]: 1 },
  ]),
];
const name = (set: EmotionSet): string =>
  Object.entries(set)
    .map(([e, v]) => `${e} ${v}`)
    .join(' + ') || 'neutral';

/** The exaggeration the geometry-rule tests evaluate at (they run at 1, 1.5 and 2). */
let exaggeration = 1;
const geo = (set: EmotionSet): Geometry => evaluate(face, set, { exaggeration });
/** Runs a rule test at each exaggeration: the rules hold for caricatures too. */
const atEveryExaggeration = (test: () => void) => (k: number) => {
  exaggeration = k;
  try {
    test();
  } finally {
    exaggeration = 1;
  }
};
const EXAGGERATIONS = [1, 1.5, 2];
const pts = (g: Geometry, id: string): Vec2[] => {
  const s = g.segments[id];
  if (!s) throw new Error(`no segment ${id}`);
  return s.points;
};
let NEUTRAL: Geometry;

// Node numbers of the segments the tests look at (see facedata/features.xml).
const corner = (g: Geometry): Vec2 => pts(g, 'lip_upper')[3]!;
const browInner = (g: Geometry): Vec2 => pts(g, 'brow_line')[0]!;

/** The face's geometry rules (src/core/geometry-rules.ts, shared with the face editor). */
let RULES: ReturnType<typeof ruleChecker>;

describe.each(DRAWN_FACES)('the built-in face "%s"', (faceName) => {
  beforeAll(async () => {
    ({ files, face } = readBuiltInFace(faceName));
    DIR = faceDir(faceName);
    compact = await compactOf(faceName);
    full = await compactOf(faceName, true);
    NEUTRAL = geo({});
    RULES = ruleChecker(face);
  });

  describe('its files', () => {
    it('loads from its folder in index.json order and defines the six emotions, then contempt', () => {
      expect(files.length).toBeGreaterThan(0);
      expect([...face.emotions].sort()).toEqual([...EMOTIONS, 'contempt'].sort());
      expect(face.definition.overlays.map((o) => o.id)).toEqual(['hair']);
    });

    it('is what getBuiltInFace(name) returns (the default: getDefaultFace())', async () => {
      const built = await getBuiltInFace(faceName);
      if (faceName === 'default') expect(built).toBe(getDefaultFace());
      expect(built.emotions).toEqual(face.emotions);
      expect(built.muscles.map((m) => m.id)).toEqual(face.muscles.map((m) => m.id));
      expect(built.segments.map((s) => s.id)).toEqual(face.segments.map((s) => s.id));
      expect(Array.from(built.initialNodes)).toEqual(Array.from(face.initialNodes));
      for (const set of SETS.filter((_, i) => i % 7 === 0))
        expect(evaluate(built, set), name(set)).toEqual(evaluate(face, set));
      const strip = ({ url, baseUrl, loc, ...o }: Record<string, unknown>) => o;
      expect(built.definition.overlays.map((o) => strip({ ...o }))).toEqual(
        face.definition.overlays.map((o) => strip({ ...o })),
      );
    });

    it('decodes its compact form to the definition read from its files (less locations, labels, node key names)', () => {
      const read = readFacedata(files.map((f) => ({ xml: readFileSync(join(DIR, f), 'utf8'), url: f })));
      // node keys numbered in order of first appearance, as the compact form does
      const keys = new Map<string, string>();
      const normal = (v: unknown, key = ''): unknown => {
        if (Array.isArray(v)) return v.map((x) => normal(x));
        if (!v || typeof v !== 'object') return v;
        const o: Record<string, unknown> = {};
        for (const [k, x] of Object.entries(v)) {
          if (k === 'loc' || k === 'baseUrl' || k === 'url' || (k === 'label' && key !== 'emotions')) continue;
          if (k === 'node' && typeof x === 'string') {
            if (!keys.has(x)) keys.set(x, String(keys.size));
            o[k] = keys.get(x);
          } else o[k] = normal(x, k);
        }
        return o;
      };
      const normalTop = (d: object) => {
        keys.clear();
        return Object.fromEntries(
          Object.entries(d).map(([k, v]) => [
            k,
            k === 'emotions' ? v.map((e: object) => normal(e, 'emotions')) : normal(v),
          ]),
        );
      };
      // The module shown carries no morphs and only the default styles; the full one everything.
      const { morphs: _m, styles, ...rest } = read;
      const defaults = styles?.filter((st) => st.isDefault) ?? [];
      expect(normalTop(expandDefinition(compact))).toEqual(
        normalTop(defaults.length ? { ...rest, styles: defaults } : rest),
      );
      const morphs = expandMorphs(full);
      expect(normalTop({ ...expandDefinition(full), ...(morphs && { morphs }) })).toEqual(normalTop(read));
    });

    it('joy raises the mouth corners, more as it grows', () => {
      let last = corner(NEUTRAL)[1];
      for (const v of [0.25, 0.5, 0.75, 1]) {
        const y = corner(geo({ joy: v }))[1];
        expect(y, `joy ${v}`).toBeLessThan(last - 2);
        last = y;
      }
      expect(corner(NEUTRAL)[1] - corner(geo({ joy: 1 }))[1]).toBeGreaterThan(15);
    });

    it('sadness lowers the mouth corners', () => {
      let last = corner(NEUTRAL)[1];
      for (const v of [0.25, 0.5, 0.75, 1]) {
        const y = corner(geo({ sadness: v }))[1];
        expect(y, `sadness ${v}`).toBeGreaterThan(last + 1);
        last = y;
      }
    });

    it('joy keeps the corners up against surprise and fear', () => {
      for (const other of ['surprise', 'fear'])
        expect(corner(geo({ joy: 0.75, [other]: 0.75 }))[1]).toBeLessThan(corner(NEUTRAL)[1] - 8);
    });

    it('surprise raises the whole brow, and fear and sadness its inner end', () => {
      const neutral = pts(NEUTRAL, 'brow_line');
      for (const v of [0.25, 0.5, 0.75, 1]) {
        const brow = pts(geo({ surprise: v }), 'brow_line');
        brow.forEach((p, i) => expect(p[1], `surprise ${v}, brow node ${i}`).toBeLessThan(neutral[i]![1] - 2));
      }
      expect(pts(geo({ surprise: 1 }), 'brow_line')[1]![1]).toBeLessThan(neutral[1]![1] - 20);
      for (const e of ['fear', 'sadness'])
        expect(browInner(geo({ [e]: 0.75 }))[1], e).toBeLessThan(browInner(NEUTRAL)[1] - 8);
    });

    it('anger lowers the inner brows and pulls them together', () => {
      let last = browInner(NEUTRAL);
      for (const v of [0.25, 0.5, 0.75, 1]) {
        const p = browInner(geo({ anger: v }));
        expect(p[1], `anger ${v}`).toBeGreaterThan(last[1] + 1);
        expect(p[0], `anger ${v}`).toBeGreaterThan(last[0]);
        last = p;
      }
      // a V: at full anger the inner end is well below the outer end
      const brow = pts(geo({ anger: 1 }), 'brow_line');
      expect(brow[0]![1] - brow[3]![1]).toBeGreaterThan(10);
    });

    it('surprise and fear open the eyes, joy narrows them', () => {
      const opening = (g: Geometry): number =>
        maxGap(sample(pts(g, 'lid_upper')), sample(pts(g, 'lid_lower')).reverse());
      const neutral = opening(NEUTRAL);
      expect(opening(geo({ surprise: 0.75 }))).toBeGreaterThan(neutral + 3);
      expect(opening(geo({ fear: 0.75 }))).toBeGreaterThan(neutral + 3);
      expect(opening(geo({ joy: 0.75 }))).toBeLessThan(neutral - 3);
      expect(opening(geo({ surprise: 0.75, joy: 0.75 })), 'surprise keeps the eyes wide against joy').toBeGreaterThan(
        neutral,
      );
    });

    it('surprise drops the jaw and opens the mouth', () => {
      const gap = (g: Geometry): number => pts(g, 'lip_lower')[3]![1] - pts(g, 'lip_upper')[0]![1];
      expect(gap(NEUTRAL)).toBeCloseTo(0, 5);
      expect(gap(geo({ surprise: 0.5 }))).toBeGreaterThan(10);
      expect(gap(geo({ surprise: 1 }))).toBeGreaterThan(25);
    });

    it('gives each emotion its own mouth: crying, pressed or clenched, stretched, raised upper lip', () => {
      const gap = (g: Geometry): number => pts(g, 'lip_lower')[3]![1] - pts(g, 'lip_upper')[0]![1];
      const c0 = corner(NEUTRAL);
      // sadness: closed or barely open up to 0.75, an open crying mouth with the corners well down at 1
      for (const v of [0.25, 0.5]) expect(gap(geo({ sadness: v })), `sadness ${v}`).toBeLessThan(2);
      expect(gap(geo({ sadness: 0.75 }))).toBeLessThan(8);
      const cry = geo({ sadness: 1 });
      expect(gap(cry)).toBeGreaterThan(25);
      expect(corner(cry)[1] - c0[1]).toBeGreaterThan(20);
      expect(corner(cry)[0]).toBeLessThan(c0[0] - 4); // wide
      // the lower lip is a flat, low edge (a trapezoid, not a lens): its side control point is
      // about as low as its middle
      const low = pts(cry, 'lip_lower');
      expect(Math.abs(low[1]![1] - low[3]![1])).toBeLessThan(6 * exaggeration);
      // anger: lips pressed at 0.25-0.5, then parted over clenched teeth (the jaw stays shut)
      for (const v of [0.25, 0.5]) expect(gap(geo({ anger: v })), `anger ${v}`).toBeLessThan(2);
      const mad = geo({ anger: 1 });
      expect(gap(mad)).toBeGreaterThan(20);
      expect(mad.muscles.jaw!.tension).toBe(0);
      // ... in a squared opening, not a lens: each lip's side control point sits almost straight
      // above (below) the corner, so the ends are steep, and the one next to the midline is far
      // out, so the middle is flat
      for (const v of [0.9, 1]) {
        const g = geo({ anger: v }),
          up = pts(g, 'lip_upper'),
          lo = pts(g, 'lip_lower'),
          c = corner(g);
        expect(Math.abs(up[2]![0] - c[0]), `anger ${v}: upper lip end steep`).toBeLessThan(4);
        expect(Math.abs(lo[1]![0] - c[0]), `anger ${v}: lower lip end steep`).toBeLessThan(4);
        expect(c[1] - up[2]![1], `anger ${v}: upper side up`).toBeGreaterThan(10);
        expect(lo[1]![1] - c[1], `anger ${v}: lower side down`).toBeGreaterThan(10);
        expect(up[1]![0], `anger ${v}: flat top`).toBeLessThan(c[0] / 2);
      }
      // fear: corners stretched out and never up (it must not read as a grin), mouth open
      for (const v of [0.25, 0.5, 0.75, 1]) {
        const c = corner(geo({ fear: v }));
        expect(c[1], `fear ${v}`).toBeGreaterThanOrEqual(c0[1]);
        expect(c[0], `fear ${v}`).toBeLessThan(c0[0] - 3);
      }
      expect(gap(geo({ fear: 1 }))).toBeGreaterThan(20);
      // disgust: the middle of the upper lip goes up, the corners stay low
      const yuck = geo({ disgust: 1 });
      expect(pts(NEUTRAL, 'lip_upper')[0]![1] - pts(yuck, 'lip_upper')[0]![1]).toBeGreaterThan(22);
      expect(corner(yuck)[1]).toBeGreaterThan(pts(yuck, 'lip_upper')[0]![1] + 20);
      // ... into a square arch (steep sides by the corners), big enough to read at 64 px, with
      // the folds and the nose wrinkles already strong at half intensity
      const arch = pts(yuck, 'lip_upper');
      expect(corner(yuck)[1] - arch[2]![1]).toBeGreaterThan(20);
      expect(Math.abs(arch[2]![0] - corner(yuck)[0])).toBeLessThan(6 * exaggeration);
      const half = geo({ disgust: 0.5 });
      expect(half.segments.wr_nasolabial!.opacity).toBeGreaterThan(0.6);
      expect(half.segments.wr_nose_1!.opacity).toBeGreaterThan(0.6);
    });

    // A blend keeps the cue that names each part (docs/emotions.md, "Blends"): these three
    // lost one of them in a blind check.
    it("keeps joy's smile in joy + disgust, with disgust's raised upper lip, nose wrinkles and lowered brows", () => {
      const mix = geo({ joy: 0.75, disgust: 0.75 }),
        happy = geo({ joy: 0.75 }),
        yuck = geo({ disgust: 0.75 });
      expect(Math.abs(corner(mix)[1] - corner(happy)[1]), 'the corners as high as in joy').toBeLessThan(1.5);
      expect(pts(mix, 'lip_lower')[3]![1] - corner(mix)[1], "the lower lip a smile's U").toBeGreaterThan(20);
      const raised = (g: Geometry) => pts(NEUTRAL, 'lip_upper')[0]![1] - pts(g, 'lip_upper')[0]![1];
      expect(raised(mix), 'the upper lip raised').toBeGreaterThan(0.75 * raised(yuck));
      expect(mix.segments.wr_nose_1!.opacity).toBeGreaterThan(0.6);
      expect(browInner(mix)[1]).toBeGreaterThan(browInner(NEUTRAL)[1] + 8);
    });

    it("keeps sadness's oblique brows and mouth in sadness + surprise, with surprise's raised brows and wide eyes", () => {
      const mix = geo({ sadness: 0.75, surprise: 0.75 }),
        sad = geo({ sadness: 0.75 }),
        wow = geo({ surprise: 0.75 });
      const slant = (g: Geometry) =>
        pts(g, 'brow_line')[3]![1] -
        pts(g, 'brow_line')[0]![1] -
        (pts(NEUTRAL, 'brow_line')[3]![1] - pts(NEUTRAL, 'brow_line')[0]![1]);
      expect(slant(mix), 'the inner ends higher than the outer, as in sadness').toBeGreaterThan(0.5 * slant(sad));
      for (const i of [0, 3])
        expect(pts(mix, 'brow_line')[i]![1], `brow node ${i} raised`).toBeLessThan(
          pts(NEUTRAL, 'brow_line')[i]![1] - 5,
        );
      expect(mix.muscles.levator_palpebrae!.tension, 'eyes wide').toBeGreaterThan(
        NEUTRAL.muscles.levator_palpebrae!.tension + 0.2,
      );
      expect(corner(mix)[1] - pts(mix, 'lip_upper')[0]![1], 'the corners down, as in sadness').toBeGreaterThan(15);
      expect(mix.muscles.jaw!.tension, "the mouth sadness's, not surprise's open one").toBeLessThan(
        0.5 * wow.muscles.jaw!.tension,
      );
    });

    it("keeps surprise's raised brows and wide eyes in surprise + disgust, with disgust's raised upper lip and nose wrinkles", () => {
      const mix = geo({ surprise: 0.75, disgust: 0.75 }),
        yuck = geo({ disgust: 0.75 });
      for (const i of [0, 3])
        expect(pts(mix, 'brow_line')[i]![1], `brow node ${i} raised`).toBeLessThan(
          pts(NEUTRAL, 'brow_line')[i]![1] - 8,
        );
      expect(mix.muscles.levator_palpebrae!.tension, 'eyes wide').toBeGreaterThan(
        NEUTRAL.muscles.levator_palpebrae!.tension + 0.2,
      );
      const raised = (g: Geometry) => pts(NEUTRAL, 'lip_upper')[0]![1] - pts(g, 'lip_upper')[0]![1];
      expect(raised(mix), 'the upper lip raised').toBeGreaterThan(0.8 * raised(yuck));
      expect(mix.segments.wr_nose_1!.opacity).toBeGreaterThan(0.6);
    });

    // At 32 px the nose wrinkles fade (src/render/plan-size.ts), and a blind check swapped anger
    // and disgust: the mouth's shape and the brows carry the difference at every size.
    it('tells disgust from anger at any size: a tall arch under flatter brows, against a wide bar of teeth under a V', () => {
      // how far the upper lip's middle rises above the corners, for the mouth's width
      const tall = (g: Geometry) => (corner(g)[1] - pts(g, 'lip_upper')[0]![1]) / (2 * Math.abs(corner(g)[0]));
      const vee = (g: Geometry) => pts(g, 'brow_line')[0]![1] - pts(g, 'brow_line')[3]![1];
      for (const v of [0.75, 1]) {
        const mad = geo({ anger: v }),
          yuck = geo({ disgust: v });
        expect(tall(yuck), `disgust ${v}: an arch more than twice as tall for its width as anger's`).toBeGreaterThan(
          2.2 * tall(mad),
        );
        expect(vee(mad), `anger ${v}: a deeper V than disgust's`).toBeGreaterThan(vee(yuck) + 9);
      }
    });

    it("keeps anger's glare in joy + anger, where joy + disgust squints, and a dropped mouth from surprise in surprise + fear", () => {
      const lid = (g: Geometry) => g.muscles.levator_palpebrae!.tension - NEUTRAL.muscles.levator_palpebrae!.tension;
      expect(lid(geo({ joy: 0.75, anger: 0.75 })), 'joy + anger: the lids up').toBeGreaterThan(0.05);
      expect(lid(geo({ joy: 0.75, disgust: 0.75 })), 'joy + disgust: the lids down').toBeLessThan(0);
      const mix = geo({ surprise: 0.75, fear: 0.75 });
      expect(mix.muscles.jaw!.tension, "the jaw mostly surprise's").toBeGreaterThan(
        0.8 * geo({ surprise: 0.75 }).muscles.jaw!.tension,
      );
      expect(corner(mix)[0], 'the corners stretched, as in fear').toBeLessThan(corner(NEUTRAL)[0] - 3);
    });

    it('draws the brows of anger as a V and those of fear flat and raised', () => {
      const angry = pts(geo({ anger: 1 }), 'brow_line');
      expect(angry[0]![1] - angry[3]![1], 'inner end well below the outer end').toBeGreaterThan(15);
      expect(angry[0]![0], 'inner end close to the nose bridge').toBeGreaterThan(-22);
      // anger keeps its V against sadness
      const both = pts(geo({ anger: 0.75, sadness: 0.75 }), 'brow_line');
      expect(both[0]![1], 'a clear V against sadness').toBeGreaterThan(both[3]![1] + 10);
      expect(both[0]![1], 'the inner ends below their rest').toBeGreaterThan(pts(NEUTRAL, 'brow_line')[0]![1] + 8);
      // fear: every brow node up, the inner end drawn in
      const n = pts(NEUTRAL, 'brow_line');
      const afraid = pts(geo({ fear: 1 }), 'brow_line');
      afraid.forEach((p, i) => expect(p[1], `fear brow node ${i}`).toBeLessThan(n[i]![1] - 4));
      expect(afraid[0]![0]).toBeGreaterThan(n[0]![0]);
    });

    it.each(EXAGGERATIONS)(
      'keeps the lids inside the eye, the brows above them, the lips from crossing and every moving feature inside the head, for every emotion and blend (exaggeration %s)',
      atEveryExaggeration(() => {
        for (const set of SETS) expect(RULES.broken(geo(set)), name(set)).toEqual([]);
      }),
    );

    it('joins the mirrored halves smoothly on the midline in every pose (no tent, no notch)', () => {
      // a mirrored segment that ends on x = 0 must keep that end on x = 0 and its neighbouring
      // control point at the same y (a horizontal tangent), or the halves meet at a corner
      const ends: { id: string; end: number; next: number }[] = [];
      for (const s of face.segments) {
        if (!face.features[s.feature]!.mirrored || s.type === 'line') continue;
        const p = pts(NEUTRAL, s.id);
        const last = p.length - 1;
        if (p[0]![0] === 0) ends.push({ id: s.id, end: 0, next: s.type === 'joiner' ? 2 : 1 });
        if (p[last]![0] === 0) ends.push({ id: s.id, end: last, next: s.type === 'joiner' ? 3 : last - 1 });
      }
      expect(ends.map((e) => e.id)).toEqual(
        expect.arrayContaining(['lip_upper', 'lip_lower', 'lip_lower_edge', 'nose_tip', 'wr_chin']),
      );
      for (const set of SETS) {
        const g = geo(set);
        for (const { id, end, next } of ends) {
          const p = pts(g, id);
          expect(Math.abs(p[end]![0]), `${name(set)}: ${id} leaves the midline`).toBeLessThan(1e-9);
          if (Math.abs(p[next]![0]) > 1e-9)
            expect(p[next]![1], `${name(set)}: ${id} meets its mirror at a corner`).toBeCloseTo(p[end]![1], 6);
        }
      }
    });

    it('has its wrinkles invisible in the neutral face and visible with their emotions', () => {
      const wrinkles = face.segments.filter((s) => s.alphaMapping);
      expect(wrinkles.length).toBeGreaterThanOrEqual(10);
      for (const s of wrinkles) {
        expect(face.muscles[s.alphaMuscle]!.group).toBe('wrinkle');
        expect(NEUTRAL.segments[s.id]!.opacity, s.id).toBe(0);
      }
      const expected: Record<string, string[]> = {
        wr_forehead_1: ['surprise', 'fear', 'sadness'],
        wr_glabella: ['anger', 'disgust'],
        wr_nasolabial: ['joy', 'disgust'],
        wr_crowsfeet_2: ['joy'],
        wr_lowerlid: ['joy'],
        wr_nose_1: ['disgust'],
        wr_chin: ['sadness'],
      };
      for (const [id, emotions] of Object.entries(expected)) {
        for (const e of emotions)
          expect(geo({ [e]: 0.75 }).segments[id]!.opacity, `${id} with ${e}`).toBeGreaterThan(0.2);
      }
      // and not with emotions that do not make them
      expect(geo({ surprise: 1 }).segments.wr_glabella!.opacity).toBe(0);
      expect(geo({ anger: 1 }).segments.wr_crowsfeet_2!.opacity).toBe(0);
    });

    it.each(EXAGGERATIONS)(
      'changes smoothly with intensity (nothing jumps) (exaggeration %s)',
      atEveryExaggeration(() => {
        for (const e of EMOTIONS)
          expect(RULES.jumps({ [e]: 1 }, { exaggeration, limits: { move: 6 * exaggeration } }), e).toEqual([]);
      }),
    );
  });
});
