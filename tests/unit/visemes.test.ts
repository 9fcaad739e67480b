// Visemes, the mouth shapes of speech, as channels of the face (docs/visemes.md): the format
// (reader, writer, DTD, located errors), the channels they compile to, what each viseme of the
// built-in faces moves, the rule for speech with emotion, and the geometry rules over every
// viseme × emotion and expression.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  compileFace,
  computeTensions,
  emotionValues,
  evaluate,
  FacedataError,
  getBuiltInFace,
  parseFacedata,
  readFacedata,
  writeFacedata,
} from '../../src/index.js';
import type { Face, FaceDefinition, Geometry } from '../../src/index.js';
import { maxGap, sample } from '../../src/core/curve-measures.js';
import { checkGeometryRules } from '../../src/core/rule-sweep.js';
import { ruleChecker } from '../../src/core/geometry-rules.js';
import { VISEMES } from '../../src/facedata/visemes.js';
import { DRAWN_FACES, readBuiltInFace } from './built-in-face-files.js';
import { dtdErrors } from './helpers/libxml2.js';

const group =
  '<musclegroup id="g" color="0x0" width="1" alpha="1" visible="false"><muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="10"/></spline></muscle></musclegroup>';
const influence =
  '<addinfluence group="g" muscle="m"><mapping type="polynomial"><values x0="0"/><param exponent="1" value="1"/></mapping></addinfluence>';

/** The problems reading one file gives, as "line:column <element> message". */
function problems(xml: string): string[] {
  try {
    readFacedata([{ xml: `<facedata>${xml}</facedata>`, url: 'f.xml' }]);
  } catch (e) {
    if (e instanceof FacedataError) return e.errors.map((p) => `${p.line}:${p.column} <${p.element}> ${p.message}`);
    throw e;
  }
  return [];
}

describe('the format', () => {
  it('reads <viseme> as a channel named by its id, after the emotions and actions', () => {
    const face = parseFacedata([
      `<facedata>${group}<emotion id="e" label="joy">${influence}</emotion><action id="AU1"/><viseme id="oh" label="o (go)">${influence}</viseme><viseme id="PP"/></facedata>`,
    ]);
    expect(face.visemes).toEqual(['oh', 'PP']);
    expect(face.channels).toEqual(['joy', 'AU1', 'oh', 'PP']);
    expect(face.definition.visemes![0]).toMatchObject({
      id: 'oh',
      label: 'o (go)',
      influences: [{ muscle: 'm', priority: 1 }],
    });
    // a channel like any: a value, a side, a blend
    expect(evaluate(face, { oh: 0.5 }).muscles.m!.tension).toBe(0.5);
    expect(evaluate(face, { 'oh.left': 1 }).muscles.m!.tension).toBe(0.5); // on the midline: the mean of both sides
    expect(evaluate(face, { joy: 1, oh: 1 }).muscles.m!.tension).toBe(1);
    expect(() => evaluate(face, { ah: 1 })).toThrow(/visemes oh, PP/);
  });

  it('reads a face without visemes (a 2009 file) as one with none', () => {
    const face = parseFacedata([readFileSync('tests/fixtures/minimal.xml', 'utf8')]);
    expect(face.visemes).toEqual([]);
    expect(face.definition.visemes).toEqual([]);
    // a hand-built definition may leave them out
    const { visemes: _, ...old } = face.definition;
    expect(compileFace(old as FaceDefinition).visemes).toEqual([]);
    expect(writeFacedata(old as FaceDefinition)[0]!.xml).not.toMatch(/<viseme/);
  });

  it('locates a viseme that is not one of the 15, a second one, and a name another channel has', () => {
    expect(problems(`${group}<viseme id="ah">${influence}</viseme>`)).toEqual([
      `1:${11 + group.length} <viseme> has id "ah", which is not a viseme (${VISEMES.join(', ')})`,
    ]);
    expect(problems(`<viseme id="aa"/><viseme id="aa"/>`)).toEqual([
      expect.stringMatching(/^1:28 <viseme> has id "aa", which the <viseme> at f\.xml:1:11 already has$/),
    ]);
    expect(problems(`<action id="oh"/><viseme id="oh"/>`)).toEqual([
      expect.stringMatching(/<viseme> has id "oh", which the <action> at f\.xml:1:11 already has as its name/),
    ]);
    expect(problems(`<emotion id="e" label="E"/><viseme id="E"/>`)).toEqual([
      expect.stringMatching(/<viseme> has id "E", which the <emotion> at f\.xml:1:11 already has as its name/),
    ]);
    expect(problems(`<viseme id="sil"/><expression id="sil" set=""/>`)).toEqual([
      expect.stringMatching(/<expression> has id "sil", which the <viseme> at/),
    ]);
    expect(problems(`<viseme/>`)).toEqual([expect.stringMatching(/<viseme> .*id/)]);
    // and refuses them in a definition built by hand
    const def = readFacedata([`<facedata>${group}<viseme id="aa"/></facedata>`]);
    expect(() => compileFace({ ...def, visemes: [...def.visemes!, def.visemes![0]!] })).toThrow(
      /definition\.visemes\[1\]\.id must be unique/,
    );
  });

  it('names visemes in expressions', () => {
    const face = parseFacedata([
      `<facedata>${group}<viseme id="aa">${influence}</viseme><expression id="yawn" set="aa:0.8"/></facedata>`,
    ]);
    expect(evaluate(face, { yawn: 1 }).muscles.m!.tension).toBeCloseTo(0.8, 12);
  });

  it('writes them back: read → write → read gives the same face, for both built-in faces', () => {
    for (const name of DRAWN_FACES) {
      const { sources, face } = readBuiltInFace(name);
      expect(face.visemes, name).toEqual([...VISEMES]);
      // the definition as read (a compiled face's draws only the default styles)
      const written = writeFacedata(readFacedata(sources), { split: 'original' });
      expect(written.map((f) => f.name)).toContain('visemes.xml');
      const again = readFacedata(written.map((f) => ({ xml: f.xml, url: f.name })));
      const strip = (d: FaceDefinition) => JSON.parse(JSON.stringify(d, (k, v) => (k === 'loc' ? undefined : v)));
      expect(strip(again)).toEqual(strip(readFacedata(sources)));
      expect(dtdErrors(written)).toBe('');
    }
  });

  it('the DTD allows exactly the 15, and a file with an id outside them fails it', () => {
    const dtd = readFileSync('dtd/facedata.dtd', 'utf8');
    const ids = /<!ATTLIST viseme\s+id\s+\(([^)]*)\)/
      .exec(dtd)![1]!
      .split('|')
      .map((s) => s.trim());
    expect(ids).toEqual([...VISEMES]);
    expect(
      dtdErrors([{ name: 'v.xml', xml: `<facedata>${group}<viseme id="oh">${influence}</viseme></facedata>` }]),
    ).toBe('');
    expect(dtdErrors([{ name: 'v.xml', xml: '<facedata><viseme id="ah"/></facedata>' }])).toMatch(/ah/);
  });
});

// ---------------------------------------------------------------------------- the built-in faces

const faces: [string, Face][] = await Promise.all(
  DRAWN_FACES.map(async (n) => [n, await getBuiltInFace(n)] as [string, Face]),
);

/**
 * What each viseme may move, as docs/visemes.md says: the lips (both inner edges and the lower
 * lip's outer edge), the jaw (the tongue and the lower teeth), the chin's wrinkles (PP's
 * pressed lips) or the nostrils (FF's lifted upper lip).
 */
const LIPS = ['lip_upper', 'lip_lower', 'lip_lower_edge'];
const MOVES: Readonly<Record<string, { segments: readonly string[]; jaw: boolean }>> = Object.fromEntries(
  VISEMES.map((v) => [
    v,
    {
      segments:
        v === 'sil'
          ? []
          : v === 'PP'
            ? [...LIPS, 'wr_chin', 'wr_dimple']
            : v === 'FF'
              ? [...LIPS, 'nose_tip', 'nose_wing', 'nose_side']
              : LIPS,
      jaw: !['sil', 'PP', 'FF'].includes(v),
    },
  ]),
);

/** The visible segments (in either pose) whose points or opacity differ, and whether any fill moved. */
function moved(a: Geometry, b: Geometry): { segments: string[]; fills: number } {
  const segments = Object.keys(a.segments).filter((id) => {
    const p = a.segments[id]!,
      q = b.segments[id]!;
    if (Math.max(p.opacity, q.opacity) === 0) return false;
    return (
      Math.abs(p.opacity - q.opacity) > 1e-9 ||
      p.points.some((pt, i) => Math.hypot(pt[0] - q.points[i]![0], pt[1] - q.points[i]![1]) > 1e-9)
    );
  });
  return {
    segments,
    fills: a.fills.filter(
      (f, i) => Math.hypot(f.offset[0] - b.fills[i]!.offset[0], f.offset[1] - b.fills[i]!.offset[1]) > 1e-9,
    ).length,
  };
}

/** The lips' opening: the largest gap between the upper and the lower lip's inner edges. */
const opening = (g: Geometry): number =>
  maxGap(sample(g.segments.lip_upper!.points), sample([...g.segments.lip_lower!.points].reverse()));
const corner = (g: Geometry): [number, number] => g.segments.lip_upper!.points[3]!;

describe.each(faces)('the visemes of the built-in face %s', (_name, face) => {
  const neutral = evaluate(face, {});

  it('are the 15, in their order', () => {
    expect(face.visemes).toEqual([...VISEMES]);
  });

  it.each([...VISEMES])('%s moves what it documents and nothing else', (v) => {
    const m = moved(evaluate(face, { [v]: 1 }), neutral);
    expect(m.segments.filter((s) => !MOVES[v]!.segments.includes(s))).toEqual([]);
    expect(m.fills > 0).toBe(MOVES[v]!.jaw);
    if (v !== 'sil') expect(m.segments).toEqual(expect.arrayContaining(['lip_upper', 'lip_lower']));
    else expect(m.segments).toEqual([]);
  });

  it('give the shapes their documents describe: aa open, oh rounder and narrower, ou smaller still, E wide, PP and sil closed', () => {
    const at = (v: string) => evaluate(face, { [v]: 1 });
    const width = (g: Geometry) => -2 * corner(g)[0];
    const rest = width(neutral);
    expect(opening(at('aa'))).toBeGreaterThan(20);
    expect(width(at('aa'))).toBeCloseTo(rest, 6);
    expect(width(at('oh'))).toBeLessThan(0.8 * rest);
    expect(opening(at('oh')) / width(at('oh'))).toBeGreaterThan(1.2 * (opening(at('aa')) / width(at('aa'))));
    expect(width(at('ou'))).toBeLessThan(0.75 * width(at('oh')));
    expect(opening(at('ou'))).toBeLessThan(0.7 * opening(at('oh')));
    expect(opening(at('ou'))).toBeGreaterThan(5);
    expect(width(at('E'))).toBeGreaterThan(1.1 * rest);
    expect(opening(at('E'))).toBeLessThan(opening(at('aa')) / 2);
    for (const closed of ['PP', 'sil']) expect(opening(at(closed)), closed).toBeLessThan(0.5);
    // PP presses: the lower lip's red rolls in, its outer edge comes up
    expect(at('PP').segments.lip_lower_edge!.points[0]![1]).toBeLessThan(
      neutral.segments.lip_lower_edge!.points[0]![1] - 8,
    );
  });

  /** The overlay's effect, as speech applies it: tensions(target + visemes) − tensions(target). */
  function overlayDelta(target: Record<string, number>, visemes: Record<string, number>): Float64Array {
    const t = (set: Record<string, number>) =>
      computeTensions(face, emotionValues(face, set), new Float64Array(2 * face.muscles.length));
    const a = t({ ...target, ...visemes }),
      b = t(target);
    return a.map((x, i) => x - b[i]!);
  }
  const jaw = face.muscles.findIndex((m) => m.id === 'jaw_speech');

  it('speech through a smile: joy + oh keeps the corners up around the open mouth', () => {
    const joy = evaluate(face, { joy: 0.75 }),
      both = evaluate(face, { joy: 0.75, oh: 1 });
    expect(both.muscles.zygomaticus_major!.tension).toBe(joy.muscles.zygomaticus_major!.tension);
    expect(opening(both)).toBeGreaterThan(opening(joy) + 8);
    // the mouth still curves up: its corners above the middle of the upper lip, where oh alone drops them below it
    const top = (g: Geometry) => g.segments.lip_upper!.points[0]![1];
    expect(corner(both)[1]).toBeLessThan(top(both) - 5);
    expect(corner(evaluate(face, { oh: 1 }))[1]).toBeGreaterThan(top(neutral));
    expect(overlayDelta({ joy: 0.75 }, { oh: 1 })[jaw]).toBe(overlayDelta({}, { oh: 1 })[jaw]); // joy lets speech open freely
  });

  it('speech through tight lips: anger + aa opens less than aa alone, less the angrier', () => {
    const alone = overlayDelta({}, { aa: 1 })[jaw]!;
    expect(overlayDelta({ anger: 0.5 }, { aa: 1 })[jaw]).toBeCloseTo(alone / 2, 12);
    expect(overlayDelta({ anger: 1 }, { aa: 1 })[jaw]).toBeCloseTo(alone / 3, 12);
    const grow = (target: Record<string, number>) =>
      opening(evaluate(face, { ...target, aa: 1 })) - opening(evaluate(face, target));
    expect(grow({ anger: 1 })).toBeLessThan(0.5 * grow({}));
    // surprise, fear and sadness, whose mouths are open already, add half the opening at 1
    for (const e of ['surprise', 'fear', 'sadness'])
      expect(overlayDelta({ [e]: 1 }, { aa: 1 })[jaw], e).toBeCloseTo(alone / 2, 12);
  });

  it("leaves every pose without a viseme as it was: the holds of emotions and actions act only on speech's muscles", () => {
    const speech = new Set(['jaw_speech', 'incisivus_labii']);
    const def = face.definition;
    const without = compileFace({
      ...def,
      muscleGroups: def.muscleGroups.map((g) => ({ ...g, muscles: g.muscles.filter((m) => !speech.has(m.id)) })),
      features: def.features.map((f) => ({
        ...f,
        segments: f.segments.map((s) => ({ ...s, muscles: s.muscles.filter((m) => !speech.has(m.muscle)) })),
        fills: f.fills.map((fl) => ({ ...fl, muscles: fl.muscles.filter((m) => !speech.has(m.muscle)) })),
      })),
      emotions: def.emotions.map((e) => ({ ...e, influences: e.influences.filter((i) => !speech.has(i.muscle)) })),
      actions: def.actions.map((a) => ({ ...a, influences: a.influences.filter((i) => !speech.has(i.muscle)) })),
      // an expression that names a viseme moves speech's muscles by its own choice
      expressions: def.expressions.filter((x) => !x.set.some((c) => face.visemes.includes(c.channel))),
      visemes: [],
    });
    const sets = [
      ...face.emotions.map((e) => ({ [e]: 1 })),
      ...face.actions.map((a) => ({ [a]: 1 })),
      ...without.expressions.map((x) => ({ [x]: 1 })),
      { joy: 0.75, anger: 0.75 },
      { surprise: 1, fear: 0.5 },
      { sadness: 0.75, disgust: 0.75 },
    ];
    for (const set of sets) {
      for (const exaggeration of [1, 2]) {
        const a = evaluate(face, set, { exaggeration }),
          b = evaluate(without, set, { exaggeration });
        expect(a.segments, JSON.stringify(set)).toEqual(b.segments);
        expect(a.fills).toEqual(b.fills);
      }
    }
  });

  it('keep the geometry rules over every viseme × emotion and expression, at exaggeration 1 and 2', () => {
    expect(checkGeometryRules(face, { channels: face.visemes, pairs: [], gaze: [] })).toEqual([]);
  });

  it('keep them halfway between any two visemes (a transition of speech), over every emotion and expression at 1, at exaggeration 1 and 2', () => {
    const rules = ruleChecker(face);
    const moods = [{}, ...[...face.emotions, ...face.expressions].map((e) => ({ [e]: 1 }))];
    const broken: string[] = [];
    face.visemes.forEach((a, i) =>
      face.visemes.slice(i + 1).forEach((b) => {
        for (const mood of moods) {
          for (const exaggeration of [1, 2]) {
            const messages = rules.broken(evaluate(face, { ...mood, [a]: 0.5, [b]: 0.5 }, { exaggeration }));
            if (messages.length)
              broken.push(`${JSON.stringify(mood)} + ${a} + ${b} at ${exaggeration}: ${messages[0]}`);
          }
        }
      }),
    );
    expect(broken).toEqual([]);
  });
});

describe('checkGeometryRules over visemes', () => {
  it('names the expression and viseme that break a rule', () => {
    const face = faces[0]![1];
    const def = face.definition;
    // a pucker twice as strong folds the lips over surprise's rounded mouth
    const strong = compileFace({
      ...def,
      visemes: def.visemes!.map((v) =>
        v.id !== 'ou'
          ? v
          : {
              ...v,
              influences: v.influences.map((i) =>
                i.muscle !== 'incisivus_labii'
                  ? i
                  : { ...i, mapping: { type: 'polynomial', x0: 0, terms: [{ exponent: 1, value: 2.5 }] } },
              ),
            },
      ),
    });
    const found = checkGeometryRules(strong, { channels: ['ou'], pairs: [], gaze: [], levels: [] });
    expect(found.length).toBeGreaterThan(0);
    expect(found.some((v) => /^(\w+ [\d.]+ \+ )?ou(, exaggeration 2)?$/.test(v.channel) && v.set.ou === 1)).toBe(true);
    expect(
      checkGeometryRules(strong, { channels: ['ou'], pairs: [], gaze: [], levels: [], visemes: [] }).every(
        (v) => v.channel === 'ou',
      ),
    ).toBe(true);
  });
});

describe('visemes blend among themselves by adding up', () => {
  const face = faces[0]![1];
  const jaw = (set: Record<string, number>) => evaluate(face, set).muscles.jaw_speech!.tension;

  it("a mouth between two shapes is between them: speech's weights, which sum to 1, blend the shapes linearly", () => {
    // aa opens speech's jaw 0.8, oh 0.7 (visemes.xml)
    expect(jaw({ aa: 1 })).toBeCloseTo(0.8, 12);
    expect(jaw({ aa: 0.5, sil: 0.5 })).toBeCloseTo(0.4, 12);
    expect(jaw({ aa: 0.5, oh: 0.5 })).toBeCloseTo(0.75, 12);
    expect(jaw({ aa: 0.25, oh: 0.25, sil: 0.5 })).toBeCloseTo(0.375, 12);
    // two shapes set at 1 by hand make one viseme's worth (their mean), not both stacked
    expect(jaw({ aa: 1, oh: 1 })).toBeCloseTo(0.75, 12);
  });

  it('an emotion weighs against all of speech at once', () => {
    expect(jaw({ anger: 1, aa: 0.5, oh: 0.5 })).toBeCloseTo(0.75 / 3, 12);
    expect(jaw({ surprise: 1, aa: 0.5, oh: 0.5 })).toBeCloseTo(0.75 / 2, 12);
  });
});
