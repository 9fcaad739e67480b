// Channels per side, actions, expressions and exaggeration, on a small face of our own
// (tests/fixtures/sides.xml, modelled on x < 0: the face's right; x > 0 is its left).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { evaluate, evaluateFrame, parseFacedata, renderSVG, type Geometry, type Vec2 } from '../../src/index.js';
import { FacedataError } from '../../src/facedata/errors.js';

const xml = readFileSync(new URL('../fixtures/sides.xml', import.meta.url), 'utf8');
const face = parseFacedata([{ xml, url: 'sides.xml' }]);
const NEUTRAL = evaluate(face, {});
const reflect = (p: readonly Vec2[]): Vec2[] => p.map(([x, y]) => [-x, y]);
/** The half drawn on the face's left (x > 0) and on its right (x < 0), whatever the shape. */
const leftHalf = (g: Geometry, id: string): Vec2[] => g.segments[id]!.mirror?.points ?? reflect(g.segments[id]!.points);
const rightHalf = (g: Geometry, id: string): Vec2[] => g.segments[id]!.points;
const moved = (a: readonly Vec2[], b: readonly Vec2[]): number[] =>
  a.flatMap((p, i) => (Math.hypot(p[0] - b[i]![0], p[1] - b[i]![1]) > 1e-9 ? [i] : []));

describe('channels', () => {
  it('lists emotions, actions and expressions', () => {
    expect(face.emotions).toEqual(['joy', 'contempt']);
    expect(face.actions).toEqual(['AU12', 'AU26', 'AU1', 'gaze_right']);
    expect(face.channels).toEqual(['joy', 'contempt', 'AU12', 'AU26', 'AU1', 'gaze_right']);
    expect(face.expressions).toEqual(['smirk', 'doubt']);
    expect(face.definition.actions[0]!.label).toBe('lip corner puller');
  });

  it('blends actions with emotions in one priority model', () => {
    // joy and AU12 both pull the corner by the same mapping: together they agree
    expect(evaluate(face, { joy: 0.5, AU12: 0.5 }).muscles.corner!.tension).toBeCloseTo(0.5, 12);
    expect(evaluate(face, { AU12: 1 }).muscles.corner!.tension).toBe(1);
  });
});

describe('sides', () => {
  it('a symmetric set has no mirror entries, and its halves are reflections', () => {
    const g = evaluate(face, { AU12: 1, AU1: 0.5 });
    for (const s of Object.values(g.segments)) expect(s.mirror).toBeUndefined();
    for (const m of Object.values(g.muscles)) expect(m.mirror).toBeUndefined();
    expect(evaluateFrame(face, { AU12: 1 }).symmetric).toBe(true);
  });

  it(".left moves only the face's left half (x > 0), .right only its right", () => {
    const l = evaluate(face, { 'AU12.left': 1 });
    expect(rightHalf(l, 'lip')).toEqual(rightHalf(NEUTRAL, 'lip'));
    expect(moved(leftHalf(l, 'lip'), leftHalf(NEUTRAL, 'lip'))).toEqual([2, 3]);
    expect(leftHalf(l, 'lip')[3]![0]).toBeGreaterThan(0); // drawn reflected, on the left
    const r = evaluate(face, { 'AU12.right': 1 });
    expect(leftHalf(r, 'lip')).toEqual(leftHalf(NEUTRAL, 'lip'));
    expect(moved(rightHalf(r, 'lip'), rightHalf(NEUTRAL, 'lip'))).toEqual([2, 3]);
    expect(l.muscles.corner!.tension).toBe(0); // the corner muscle is drawn on the right
    expect(l.muscles.corner!.mirror!.tension).toBe(1);
    expect(l.muscles.corner!.mirror!.point[0]).toBeGreaterThan(0);
  });

  it('a plain name is its .left and its .right together', () => {
    const both = evaluate(face, { AU12: 0.7, AU1: 0.4 });
    const l = evaluate(face, { 'AU12.left': 0.7, 'AU1.left': 0.4 });
    const r = evaluate(face, { 'AU12.right': 0.7, 'AU1.right': 0.4 });
    for (const id of ['lip', 'brow_line', 'wrinkle']) {
      expect(leftHalf(both, id)).toEqual(leftHalf(l, id));
      expect(rightHalf(both, id)).toEqual(rightHalf(r, id));
    }
    expect(evaluate(face, { 'AU12.left': 0.7, 'AU12.right': 0.7 })).toEqual(evaluate(face, { AU12: 0.7 }));
  });

  it('a side key overrides the plain name on its side', () => {
    expect(evaluate(face, { AU12: 1, 'AU12.left': 0 })).toEqual(evaluate(face, { 'AU12.right': 1 }));
    expect(evaluate(face, { 'AU12.right': 0.2, AU12: 1 })).toEqual(
      evaluate(face, { 'AU12.left': 1, 'AU12.right': 0.2 }),
    );
  });

  it('a node on the midline moves by the mean of both sides', () => {
    const full = evaluate(face, { AU26: 1 }).segments.lip!.points[0]!;
    const half = evaluate(face, { 'AU26.left': 1 }).segments.lip!.points[0]!;
    expect(half[1] - 40).toBeCloseTo((full[1] - 40) / 2, 12);
    // both halves share it: the mouth stays closed on the midline
    expect(leftHalf(evaluate(face, { 'AU26.left': 1 }), 'lip')[0]).toEqual([-half[0], half[1]]);
  });

  it("a feature drawn once takes each node's side from where it rests", () => {
    const chin = (set: Record<string, number>) =>
      moved(evaluate(face, set).segments.chin!.points, NEUTRAL.segments.chin!.points);
    expect(chin({ 'AU12.left': 1 })).toEqual([1]); // the node at x = 10
    expect(chin({ 'AU12.right': 1 })).toEqual([0]);
    expect(chin({ AU12: 1 })).toEqual([0, 1]);
  });

  it('a fill, drawn once for both halves, moves by the mean of the sides', () => {
    expect(evaluate(face, { gaze_right: 1 }).fills[0]!.offset).toEqual([6, 0]);
    expect(evaluate(face, { 'gaze_right.left': 1 }).fills[0]!.offset).toEqual([3, 0]);
  });

  it('a wrinkle fades in on one side only, drawn as a path of its own', () => {
    const g = evaluate(face, { 'AU1.left': 1 });
    expect(g.segments.wrinkle!.opacity).toBe(0);
    expect(g.segments.wrinkle!.mirror!.opacity).toBe(1);
    const svg = renderSVG(face, { 'AU1.left': 0.5 });
    expect(svg.match(/data-segment="wrinkle"/g)).toHaveLength(1);
    expect(svg).toMatch(
      /<path [^>]*data-segment="wrinkle"[^>]*data-half="mirror" d="M28 -40L12 -40" opacity="0\.5"\/>/,
    );
    // and the symmetric drawing keeps both halves in one path
    expect(renderSVG(face, { AU1: 0.5 })).toMatch(
      /data-segment="wrinkle"[^>]* d="M-28 -40L-12 -40M28 -40L12 -40" opacity="0\.5"/,
    );
    expect(renderSVG(face, { AU1: 0.5 })).not.toMatch(/data-half/);
  });

  it('an emotion defined on one side moves only that side', () => {
    const g = evaluate(face, { contempt: 1 });
    expect(rightHalf(g, 'lip')).toEqual(rightHalf(NEUTRAL, 'lip'));
    expect(moved(leftHalf(g, 'lip'), leftHalf(NEUTRAL, 'lip'))).toEqual([2, 3]);
    // its other side has no influence to move
    expect(evaluate(face, { 'contempt.right': 1 })).toEqual(NEUTRAL);
  });
});

describe('expressions', () => {
  it('is its set, scaled by its value', () => {
    expect(evaluate(face, { smirk: 1 })).toEqual(evaluate(face, { 'AU12.left': 0.8 }));
    expect(evaluate(face, { smirk: 0.5 })).toEqual(evaluate(face, { 'AU12.left': 0.4 }));
    expect(evaluate(face, { doubt: 1 })).toEqual(evaluate(face, { 'AU1.left': 1, AU12: 0.3 }));
  });
  it('shares a channel with another expression by the larger value; names given override it', () => {
    expect(evaluate(face, { smirk: 1, doubt: 1 })).toEqual(
      evaluate(face, { 'AU1.left': 1, 'AU12.left': 0.8, 'AU12.right': 0.3 }),
    );
    expect(evaluate(face, { smirk: 1, AU12: 0.1 })).toEqual(evaluate(face, { AU12: 0.1 }));
    expect(evaluate(face, { smirk: 1, 'AU12.right': 0.5 })).toEqual(
      evaluate(face, { 'AU12.left': 0.8, 'AU12.right': 0.5 }),
    );
  });
});

describe('what the face refuses', () => {
  it('names it does not know, sides of expressions, and sets that are not plain objects', () => {
    const cases: [unknown, RegExp][] = [
      [
        { AU99: 1 },
        /Unknown emotion "AU99"\. This face knows: emotions joy, contempt; actions AU12, AU26, AU1, gaze_right; expressions smirk, doubt/,
      ],
      [{ 'AU12.up': 1 }, /Unknown emotion "AU12\.up"/],
      [{ 'smirk.left': 1 }, /"smirk\.left": an expression has no sides/],
      [{ 'AU12.left': NaN }, /"AU12\.left" needs a finite number/],
      [new Map([['joy', 1]]), /plain object.*got a Map/],
      [new Date(0), /got a Date/],
      [/joy/, /got a RegExp/],
    ];
    for (const [set, message] of cases)
      expect(() => evaluate(face, set as Record<string, number>), String(set)).toThrow(message);
  });
});

describe('exaggeration', () => {
  it('1 is the face as defined, 0 neutral', () => {
    const set = { joy: 0.6, 'AU1.left': 0.3 };
    expect(evaluate(face, set, { exaggeration: 1 })).toEqual(evaluate(face, set));
    expect(renderSVG(face, set, { exaggeration: 1 })).toBe(renderSVG(face, set));
    expect(evaluate(face, set, { exaggeration: 0 })).toEqual(NEUTRAL);
  });
  it("scales each tension's offset from rest, within the muscle's range", () => {
    expect(evaluate(face, { AU12: 0.3 }, { exaggeration: 1.5 }).muscles.corner!.tension).toBeCloseTo(0.45, 12);
    expect(evaluate(face, { AU12: 0.8 }, { exaggeration: 2 }).muscles.corner!.tension).toBe(1);
    // linear muscle: node displacement scales the same way
    const at = (k: number) => evaluate(face, { AU12: 0.3 }, { exaggeration: k }).segments.lip!.points[3]!;
    expect(at(2)[1] - 40).toBeCloseTo(2 * (at(1)[1] - 40), 9);
  });
  it('is continuous in the factor and refuses what is not 0…2', () => {
    let prev = evaluate(face, { joy: 1 }, { exaggeration: 0 }).segments.lip!.points[3]!;
    for (let k = 0.01; k <= 2; k += 0.01) {
      const p = evaluate(face, { joy: 1 }, { exaggeration: k }).segments.lip!.points[3]!;
      expect(Math.hypot(p[0] - prev[0], p[1] - prev[1])).toBeLessThan(0.2);
      prev = p;
    }
    for (const k of [-0.1, 2.01, NaN, Infinity, '1.5']) {
      expect(() => evaluate(face, { joy: 1 }, { exaggeration: k as number })).toThrow(
        /exaggeration must be a number from 0 to 2/,
      );
    }
  });
});

describe('reading actions, expressions and sides', () => {
  const problems = (body: string): string[] => {
    try {
      parseFacedata([{ xml: `<facedata>${body}</facedata>`, url: 'f.xml' }]);
    } catch (e) {
      if (e instanceof FacedataError) return e.errors.map((p) => `${p.line}:${p.column} <${p.element}> ${p.message}`);
      throw e;
    }
    return [];
  };
  const group =
    '<musclegroup id="g" color="0x0" width="1" alpha="1" visible="false"><muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="1"/></spline></muscle></musclegroup>';
  const influence = (attrs = '') =>
    `<addinfluence group="g" muscle="m"${attrs}><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence>`;

  it('reads them', () => {
    expect(
      problems(`${group}<action id="AU1">${influence(' side="left"')}</action><expression id="x" set="AU1.right:1"/>`),
    ).toEqual([]);
  });
  it('locates each mistake', () => {
    expect(problems(`${group}<action id="AU1">${influence(' side="up"')}</action>`)).toEqual([
      expect.stringMatching(/<addinfluence> has side="up"; a side is "left" or "right"/),
    ]);
    expect(problems(`${group}<action id="AU1"/><expression id="x" set="AU2:1 AU1.left:0.5"/>`)).toEqual([
      expect.stringMatching(/<expression> has set entry "AU2", which names no emotion, action or viseme of this face/),
    ]);
    expect(problems(`${group}<action id="AU1"/><expression id="x" set="AU1:2"/>`)).toEqual([
      expect.stringMatching(/<expression> has set="AU1:2": "AU1:2" — the value must be between 0 and 1/),
    ]);
    expect(problems(`<emotion id="e" label="AU1"/><action id="AU1"/>`)).toEqual([
      expect.stringMatching(
        /^1:\d+ <action> has id "AU1", which the <emotion> at f\.xml:1:\d+ already has as its name/,
      ),
    ]);
    expect(problems(`<action id="wink.left"/>`)).toEqual([expect.stringMatching(/may not end in \.left or \.right/)]);
    expect(problems(`<action id="a"/><expression id="e1" set="a:1"/><expression id="e2" set="e1:1"/>`)).toEqual([
      expect.stringMatching(/set entry "e1", which names another expression/),
    ]);
  });
  it('a later influence on the same muscle and side replaces the earlier one; other sides stay', () => {
    const f = parseFacedata([
      `<facedata>${group}<action id="a">${influence()}${influence(' side="left"')}${influence(' priority="2"')}</action></facedata>`,
    ]);
    expect(f.definition.actions[0]!.influences.map((i) => [i.side, i.priority])).toEqual([
      [undefined, 2],
      ['left', 1],
    ]);
  });
});
