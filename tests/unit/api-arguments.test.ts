// Every public function checks its arguments, and a wrong one is a TypeError that names the
// function, the argument, what was expected and what it got: "renderSVG(face, emotionSet, options): face must be a Face from …;
// got null". The checks live in src/core/check.ts (and check-definition.ts for compileFace).
import { describe, expect, it } from 'vitest';
import * as lib from '../../src/index.js';
import * as light from '../../src/element/entry.js';
import type { Face, FaceDefinition, Frame } from '../../src/index.js';
import {
  definition,
  face as defFace,
  feature,
  group,
  overlay,
  P,
  segment,
  sineMap,
  emotion,
  testFace,
} from './render-helpers.js';

const FACE = 'a Face from parseFacedata, compileFace or getDefaultFace';

/** The TypeError `f` throws (fails the test if it throws anything else, or nothing). */
function typeError(f: () => unknown): TypeError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(TypeError);
    return e as TypeError;
  }
  throw new Error('expected a TypeError, but nothing was thrown');
}

async function rejection(f: () => Promise<unknown>): Promise<TypeError> {
  const e = await f().then(
    () => undefined,
    (err: unknown) => err,
  );
  expect(e).toBeInstanceOf(TypeError);
  return e as TypeError;
}

const escape = (s: string): string => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
/** The message's shape: `fn: what must be …; got …`. */
const says = (fn: string, what: string, got?: string): RegExp =>
  new RegExp(`^${escape(fn)}: ${escape(what)} must be .+; got ${got === undefined ? '.+' : escape(got)}`);

const f = lib.getDefaultFace();
const small = testFace();
/** Values that are not faces: each must be refused wherever a face is expected. */
const notFaces: [string, unknown][] = [
  ['null', null],
  ['undefined', undefined],
  ['42', 42],
  ['"face"', 'face'],
  ['an array of length 0', []],
  ['an object', {}],
  ['a FaceDefinition', f.definition],
  ['an object shaped like a Face that compileFace did not make', { ...f }],
  ['an object shaped like a Face that compileFace did not make', structuredClone(small)],
];

describe('a face argument must be a compiled Face', () => {
  const frame = lib.createFrame(f);
  const values = lib.emotionValues(f, {});
  const calls: [string, (face: unknown) => unknown][] = [
    ['createFrame(face)', (x) => lib.createFrame(x as Face)],
    ['emotionValues(face, emotionSet, out)', (x) => lib.emotionValues(x as Face, {})],
    ['computeTensions(face, values, out, exaggeration)', (x) => lib.computeTensions(x as Face, values, frame.tensions)],
    ['applyTensions(face, frame)', (x) => lib.applyTensions(x as Face, frame)],
    ['evaluateFrame(face, emotionSet, frame, options)', (x) => lib.evaluateFrame(x as Face, {})],
    ['evaluate(face, emotionSet, options)', (x) => lib.evaluate(x as Face, {})],
    ['toGeometry(face, frame)', (x) => lib.toGeometry(x as Face, frame)],
    ['renderSVG(face, emotionSet, options)', (x) => lib.renderSVG(x as Face, {})],
    ['renderSVGFrame(face, frame, options)', (x) => lib.renderSVGFrame(x as Face, frame)],
    ['faceBounds(face)', (x) => lib.faceBounds(x as Face)],
  ];
  it.each(calls)('%s', (fn, call) => {
    for (const [got, value] of notFaces) {
      const e = typeError(() => call(value));
      expect(e.message).toMatch(says(fn, 'face', got));
      expect(e.message).toContain(`face must be ${FACE}`);
    }
  });

  it('a Proxy whose every trap throws is still described, and refused with the TypeError', () => {
    const trap = (): never => {
      throw new Error('trap');
    };
    const hostile = new Proxy({}, { get: trap, has: trap, getPrototypeOf: trap, ownKeys: trap });
    expect(typeError(() => lib.renderSVG(hostile as Face)).message).toMatch(
      says('renderSVG(face, emotionSet, options)', 'face', 'an object'),
    );
    expect(typeError(() => lib.faceBounds(hostile as Face)).message).toMatch(
      says('faceBounds(face)', 'face', 'an object'),
    );
  });

  it('the message of the issue, word for word', () => {
    expect(typeError(() => lib.renderSVG(null as unknown as Face, {})).message).toBe(
      `renderSVG(face, emotionSet, options): face must be ${FACE}; got null`,
    );
  });

  it("every face the package makes passes: parsed, compiled, built in, and the light entry's", () => {
    const parsed = lib.parseFacedata([
      `<facedata><musclegroup id="g" color="0x0" width="1" alpha="1" visible="false"><muscle id="m"><spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline></muscle></musclegroup></facedata>`,
    ]);
    for (const face of [
      parsed,
      lib.compileFace(f.definition),
      f,
      light.getDefaultFace(),
      light.compileFace(small.definition),
    ]) {
      expect(() => lib.renderSVG(face, {})).not.toThrow();
      expect(() => light.evaluate(face, {})).not.toThrow();
    }
  });
});

describe('one registry of compiled faces for every copy of the package code', () => {
  it("a second copy of the checks (as in the light entry's lazily loaded capture file) knows the faces the first compiled", async () => {
    // @ts-expect-error: a query makes vite load a second instance of the module
    const copy = (await import('../../src/core/check.js?second-copy')) as typeof import('../../src/core/check.js');
    const checks = await import('../../src/core/check.js');
    expect(copy).not.toBe(checks);
    expect(copy.isFace(small)).toBe(true);
    expect(copy.isFace({ ...small })).toBe(false);
    const frame = lib.createFrame(small);
    expect(() => copy.checkFrame('x()', small, frame)).not.toThrow();
    expect(() => copy.checkFrame('x()', f, frame)).toThrow(/a Frame made for another face/);
  });
});

describe('frames and value arrays must be of the face, of its sizes', () => {
  const other = testFace();
  const own = lib.createFrame(small);

  it('a frame made for another face is refused, even of the same sizes', () => {
    for (const [fn, call] of [
      ['applyTensions(face, frame)', (fr: Frame) => lib.applyTensions(small, fr)],
      ['toGeometry(face, frame)', (fr: Frame) => lib.toGeometry(small, fr)],
      ['evaluateFrame(face, emotionSet, frame, options)', (fr: Frame) => lib.evaluateFrame(small, {}, fr)],
      ['renderSVGFrame(face, frame, options)', (fr: Frame) => lib.renderSVGFrame(small, fr)],
    ] as const) {
      expect(typeError(() => call(lib.createFrame(other))).message).toMatch(
        says(fn, 'frame', 'a Frame made for another face'),
      );
      expect(typeError(() => call(lib.createFrame(f))).message).toMatch(says(fn, 'frame'));
      expect(() => call(own)).not.toThrow();
    }
  });

  it('a frame of the wrong size or shape says which arrays are wrong', () => {
    const big = lib.createFrame(f);
    // Not made by createFrame: only its sizes can tell.
    const hand = (): Frame => ({ ...own, tensions: new Float64Array(own.tensions.length) });
    expect(() => lib.applyTensions(small, hand())).not.toThrow();
    const wrong: [unknown, RegExp][] = [
      [{ ...big }, /tensions is a Float64Array of length \d+, this face needs 8 entries/],
      [{ ...own, nodes: new Float64Array(3) }, /nodes is a Float64Array of length 3, this face needs \d+ entries/],
      [{ ...own, opacities: [1, 1] }, /opacities is an array of length 2/],
      [{}, /tensions is undefined/],
      [null, /got null$/],
      [7, /got 7$/],
    ];
    for (const [frame, detail] of wrong) {
      const e = typeError(() => lib.toGeometry(small, frame as Frame));
      expect(e.message).toMatch(says('toGeometry(face, frame)', 'frame'));
      expect(e.message).toMatch(detail);
    }
  });

  it("computeTensions: values and out are Float64Arrays of the face's sizes; exaggeration 0…2", () => {
    const fn = 'computeTensions(face, values, out, exaggeration)';
    const values = lib.emotionValues(small, { joy: 1 });
    const out = new Float64Array(small.muscles.length * 2);
    expect(typeError(() => lib.computeTensions(small, new Float64Array(3), out)).message).toMatch(
      says(fn, 'values', 'a Float64Array of length 3'),
    );
    expect(typeError(() => lib.computeTensions(small, [...values] as unknown as Float64Array, out)).message).toMatch(
      says(fn, 'values', `an array of length ${values.length}`),
    );
    expect(typeError(() => lib.computeTensions(small, values, new Float64Array(1))).message).toMatch(says(fn, 'out'));
    expect(typeError(() => lib.computeTensions(small, values, null as unknown as Float64Array)).message).toMatch(
      says(fn, 'out', 'null'),
    );
    for (const k of [NaN, -1, 3, '1', null]) {
      expect(typeError(() => lib.computeTensions(small, values, out, k as number)).message).toMatch(
        says(fn, 'exaggeration'),
      );
    }
    expect(lib.computeTensions(small, values, out, 1.5)).toBe(out);
  });

  it('emotionValues: out is a Float64Array of two entries per channel', () => {
    const fn = 'emotionValues(face, emotionSet, out)';
    expect(typeError(() => lib.emotionValues(small, {}, new Float64Array(1))).message).toMatch(
      says(fn, 'out', 'a Float64Array of length 1'),
    );
    expect(typeError(() => lib.emotionValues(small, {}, {} as Float64Array)).message).toMatch(
      says(fn, 'out', 'an object'),
    );
    const out = new Float64Array(small.channels.length * 2);
    expect(lib.emotionValues(small, { joy: 1 }, out)).toBe(out);
  });
});

describe('emotion sets: the checks emotionValues always made, named by the function that took the set', () => {
  it('evaluate, evaluateFrame and renderSVG put their name first', () => {
    const cases: [string, (set: unknown) => unknown][] = [
      ['evaluate(face, emotionSet, options)', (s) => lib.evaluate(small, s as never)],
      ['evaluateFrame(face, emotionSet, frame, options)', (s) => lib.evaluateFrame(small, s as never)],
      ['renderSVG(face, emotionSet, options)', (s) => lib.renderSVG(small, s as never)],
    ];
    for (const [fn, call] of cases) {
      expect(typeError(() => call(null)).message).toMatch(
        new RegExp(
          `^${escape(fn)}: An emotion set is a plain object like \\{ joy: 0.75 \\}; got null\\. This face knows: `,
        ),
      );
      expect(typeError(() => call(new Map())).message).toMatch(/got a Map/);
      expect(typeError(() => call({ glee: 1 })).message).toMatch(
        new RegExp(`^${escape(fn)}: Unknown emotion "glee"\\. This face knows: emotions joy, sleepy, look, angry`),
      );
      expect(typeError(() => call({ joy: NaN })).message).toMatch(
        new RegExp(`^${escape(fn)}: "joy" needs a finite number in \\[0, 1\\]; got NaN`),
      );
    }
  });

  it('emotionValues keeps them as they were (the element shows them to page authors as they are)', () => {
    expect(typeError(() => lib.emotionValues(small, { glee: 1 })).message).toMatch(
      /^Unknown emotion "glee"\. This face knows: /,
    );
  });

  it('renderSVG without a set is the neutral face; a set left out elsewhere is an error', () => {
    expect(lib.renderSVG(small, undefined, { idPrefix: 'g' })).toBe(lib.renderSVG(small, {}, { idPrefix: 'g' }));
    expect(typeError(() => lib.evaluate(small, undefined as never)).message).toMatch(
      /^evaluate\(face, emotionSet, options\): An emotion set is a plain object .*; got undefined/,
    );
  });
});

describe('options must be objects whose documented fields have the right types', () => {
  it('evaluate, evaluateFrame: options and exaggeration', () => {
    for (const [fn, call] of [
      ['evaluate(face, emotionSet, options)', (o: unknown) => lib.evaluate(small, {}, o as never)],
      [
        'evaluateFrame(face, emotionSet, frame, options)',
        (o: unknown) => lib.evaluateFrame(small, {}, undefined, o as never),
      ],
    ] as const) {
      for (const o of [null, 3, 'x', [], true]) expect(typeError(() => call(o)).message).toMatch(says(fn, 'options'));
      for (const k of ['1', null, NaN, -0.1, 2.1, Infinity]) {
        expect(typeError(() => call({ exaggeration: k })).message).toMatch(says(fn, 'options.exaggeration'));
        expect(typeError(() => call({ exaggeration: k })).message).toMatch(/exaggeration must be a number from 0 to 2/);
      }
      expect(() => call({})).not.toThrow();
      expect(() => call(undefined)).not.toThrow();
      expect(() => call({ exaggeration: 2, unknownField: 'ignored' })).not.toThrow();
    }
  });

  it('renderSVG, renderSVGFrame: every option', () => {
    const frame = lib.evaluateFrame(small, {});
    for (const [fn, call] of [
      ['renderSVG(face, emotionSet, options)', (o: unknown) => lib.renderSVG(small, {}, o as never)],
      ['renderSVGFrame(face, frame, options)', (o: unknown) => lib.renderSVGFrame(small, frame, o as never)],
    ] as const) {
      for (const o of [null, 3, 'x', [], () => {}])
        expect(typeError(() => call(o)).message).toMatch(says(fn, 'options'));
      const bad: [string, unknown[]][] = [
        ['width', ['300px" onload="x', '1e3', -1, 0, NaN, Infinity, null, true]],
        ['height', [[], {}, '']],
        ['title', [3, null, {}, ['x']]],
        ['debug', [1, 'true', null]],
        ['theme', ['red', 3, [], null]],
        ['colorMode', ['CSS', 'live', 1, null]],
        ['idPrefix', [['a'], 3, '', '1x', 'a b', 'a\u0000b', 'é']],
        ['onWarning', ['console.warn', {}, null]],
        ['exaggeration', ['1', 3]],
      ];
      for (const [field, values] of bad) {
        for (const v of values)
          expect(typeError(() => call({ [field]: v })).message, `${field}: ${String(v)}`).toMatch(
            says(fn, `options.${field}`),
          );
      }
      expect(() =>
        call({
          width: 300,
          height: '360px',
          title: 't',
          debug: false,
          theme: {},
          colorMode: 'css',
          idPrefix: 'a_1-',
          onWarning: () => {},
          exaggeration: 0,
        }),
      ).not.toThrow();
    }
  });
});

describe('compileFace: the definition', () => {
  const fn = 'compileFace(definition)';
  it('must be a FaceDefinition, not null, a number, or a Face', () => {
    for (const v of [null, undefined, 42, 'xml', []])
      expect(typeError(() => lib.compileFace(v as never)).message).toMatch(says(fn, 'definition'));
    expect(typeError(() => lib.compileFace(f as never)).message).toMatch(says(fn, 'definition', 'a compiled Face'));
    expect(typeError(() => lib.compileFace({} as never)).message).toMatch(
      says(fn, 'definition.muscleGroups', 'undefined'),
    );
  });

  /** A good definition with one part replaced. */
  const base = (): FaceDefinition =>
    definition({
      muscleGroups: [group('g', [{ id: 'm', type: 'line', points: [P(0, 0), P(0, 10)] }])],
      features: [
        feature([
          segment('s', 'line', [P(0, 0), P(10, 0)], { muscles: [{ group: 'g', muscle: 'm', node: 1, weight: 1 }] }),
        ]),
      ],
      emotions: [emotion('joy', [{ group: 'g', muscle: 'm', mapping: sineMap(0, 1, 0, 1) }])],
      overlays: [overlay('o', 'hair.png')],
    });
  type Edit = (d: any) => void; // eslint-disable-line @typescript-eslint/no-explicit-any
  const bad: [string, Edit][] = [
    [
      'definition.features[0].segments[0].muscles[0].muscle',
      (d) => {
        d.features[0].segments[0].muscles[0].muscle = 'nope';
      },
    ],
    [
      'definition.features[0].segments[0].muscles[0].node',
      (d) => {
        d.features[0].segments[0].muscles[0].node = 2;
      },
    ],
    [
      'definition.features[0].segments[0].spline.points',
      (d) => {
        d.features[0].segments[0].spline.points.pop();
      },
    ],
    [
      'definition.features[0].segments[0].spline.type',
      (d) => {
        d.features[0].segments[0].spline.type = 'spiral';
      },
    ],
    [
      'definition.features[0].segments[0].spline.points[0].x',
      (d) => {
        d.features[0].segments[0].spline.points[0].x = NaN;
      },
    ],
    [
      'definition.features[0].segments[0].spline.points[1].y',
      (d) => {
        d.features[0].segments[0].spline.points[1].y = 1e300;
      },
    ],
    [
      'definition.features[0].segments[0].color.rgb',
      (d) => {
        d.features[0].segments[0].color = { rgb: '#000' };
      },
    ],
    [
      'definition.features[0].segments[0].id',
      (d) => {
        d.features[0].segments[0].id = 'a\u0000b';
      },
    ],
    [
      'definition.features[0].mirrored',
      (d) => {
        d.features[0].mirrored = 'yes';
      },
    ],
    [
      'definition.emotions[0].influences[0].mapping.type',
      (d) => {
        d.emotions[0].influences[0].mapping = { type: 'cosine' };
      },
    ],
    [
      'definition.emotions[0].influences[0].muscle',
      (d) => {
        d.emotions[0].influences[0].muscle = 'nope';
      },
    ],
    [
      'definition.emotions[0].influences[0].side',
      (d) => {
        d.emotions[0].influences[0].side = 'middle';
      },
    ],
    [
      'definition.emotions[0].label',
      (d) => {
        d.emotions[0].label = 'joy\nfear';
      },
    ],
    [
      'definition.emotions[1].label',
      (d) => {
        d.emotions.push({ ...d.emotions[0] });
      },
    ],
    [
      'definition.muscleGroups[0].muscles[1].id',
      (d) => {
        d.muscleGroups[0].muscles.push({ ...d.muscleGroups[0].muscles[0] });
      },
    ],
    [
      'definition.muscleGroups[0].muscles[0].initTension',
      (d) => {
        d.muscleGroups[0].muscles[0].initTension = '0';
      },
    ],
    [
      'definition.expressions[0].set[0].channel',
      (d) => {
        d.expressions = [{ id: 'x', set: [{ channel: 'glee', value: 1 }] }];
      },
    ],
    [
      'definition.expressions[0].id',
      (d) => {
        d.expressions = [{ id: 'joy', set: [] }];
      },
    ],
    [
      'definition.overlays[0].id',
      (d) => {
        d.overlays[0].id = 'o\u0085';
      },
    ],
    [
      'definition.overlays[0].url',
      (d) => {
        d.overlays[0].url = 42;
      },
    ],
    [
      'definition.overlays',
      (d) => {
        d.overlays = null;
      },
    ],
    [
      'definition.features[0].fills[0].commands[0].op',
      (d) => {
        d.features[0].fills = [{ commands: [{ op: 'drawStar' }] }];
      },
    ],
    [
      'definition.features[0].fills[0].commands[0].radius',
      (d) => {
        d.features[0].fills = [{ commands: [{ op: 'drawCircle', x: 0, y: 0 }] }];
      },
    ],
  ];
  it.each(bad)('names the problem: %s', (path, edit) => {
    const d = structuredClone(base());
    expect(() => lib.compileFace(d)).not.toThrow();
    edit(d);
    expect(typeError(() => lib.compileFace(d)).message).toMatch(says(fn, path));
  });

  it('a definition the reader made, and the built-in one, pass unchanged', () => {
    expect(lib.renderSVG(lib.compileFace(f.definition), { joy: 1 }, { idPrefix: 'g' })).toBe(
      lib.renderSVG(f, { joy: 1 }, { idPrefix: 'g' }),
    );
    expect(lib.renderSVG(defFace(base()), {})).toContain('<svg');
  });
});

describe('the other public functions', () => {
  it('getDefaultFace takes no arguments', () => {
    expect(typeError(() => (lib.getDefaultFace as (x: unknown) => Face)('sad')).message).toMatch(
      says('getDefaultFace()', 'the argument list', '1 argument'),
    );
    expect(lib.getDefaultFace()).toBe(f);
  });

  it('moodToEmotions names its argument (its own tests have the details)', () => {
    expect(typeError(() => lib.moodToEmotions('1' as never, 0)).message).toBe(
      'moodToEmotions: valence must be a finite number from -1 to 1; got "1"',
    );
  });

  // parseFacedata's sources are checked by readFacedata (one place; tests/unit/facedata-hostile.test.ts has the details).
  it('parseFacedata: an array of XML strings or { xml, url } objects, checked as readFacedata checks them', () => {
    for (const v of [null, undefined, '<facedata/>', {}])
      expect(typeError(() => lib.parseFacedata(v as never)).message).toMatch(/^Facedata sources must be an array/);
    for (const v of [42, null, { xml: 3 }, { xml: '<facedata/>', url: 3 }, ['<facedata/>']]) {
      expect(typeError(() => lib.parseFacedata(['<facedata/>', v] as never)).message).toMatch(
        /^Facedata source 1 \(sources\[1\]\)/,
      );
    }
    expect(() =>
      lib.parseFacedata(['<facedata/>', { xml: '<facedata/>', url: 'b.xml' }, { xml: '<facedata/>' }]),
    ).not.toThrow();
  });

  describe.each([
    ['the full module', lib.loadFacedata],
    ['the light entry', light.loadFacedata],
  ] as const)('loadFacedata of %s', (_name, load) => {
    const fn = 'loadFacedata(urls, options)';
    const fetch = async (): Promise<never> => {
      throw new Error('not called');
    };
    it('urls: a non-empty array of non-empty strings', async () => {
      for (const v of [null, undefined, 'face.xml', [], {}, 3])
        expect((await rejection(() => load(v as never))).message).toMatch(says(fn, 'urls'));
      for (const v of ['', 3, null, ['a']])
        expect((await rejection(() => load(['a.xml', v] as never, { fetch }))).message).toMatch(says(fn, 'urls[1]'));
    });
    it('options: an object with urlPrefix, fetch, timeout, signal of the right types', async () => {
      for (const o of [null, 'https://x/', 3, []])
        expect((await rejection(() => load(['a.xml'], o as never))).message).toMatch(says(fn, 'options'));
      const bad: [string, unknown[]][] = [
        ['urlPrefix', [3, {}, null]],
        ['fetch', ['fetch', {}, null]],
        ['timeout', [-1, NaN, '100', null]],
        ['signal', [{}, true, null, 'abort']],
      ];
      for (const [field, values] of bad) {
        for (const v of values)
          expect(
            (await rejection(() => load(['a.xml'], { fetch, [field]: v } as never))).message,
            `${field}: ${String(v)}`,
          ).toMatch(says(fn, `options.${field}`));
      }
    });
    it('good arguments reach the fetch', async () => {
      const seen: string[] = [];
      const ok = async (url: string) => {
        seen.push(url);
        return { ok: true, status: 200, statusText: 'OK', text: async () => '<facedata/>' };
      };
      const face = await load(['a.xml'], {
        urlPrefix: 'https://faces.example/',
        fetch: ok,
        timeout: Infinity,
        signal: new AbortController().signal,
      });
      expect(seen).toEqual(['https://faces.example/a.xml']);
      expect(() => lib.renderSVG(face)).not.toThrow();
    });
  });
});

describe('the writer and the text helpers check their arguments too', () => {
  it('writeFacedata names what it got: nothing, something else, or a compiled Face', () => {
    expect(typeError(() => lib.writeFacedata(null as never)).message).toMatch(
      /^writeFacedata\(definition, options\): definition must be a FaceDefinition .*; got null/,
    );
    expect(typeError(() => lib.writeFacedata({} as never)).message).toMatch(
      /^writeFacedata\(definition, options\): definition must be a FaceDefinition .*its files is not a list/,
    );
    expect(typeError(() => lib.writeFacedata(lib.getDefaultFace() as never)).message).toMatch(
      /got a compiled Face: pass face\.definition/,
    );
    expect(typeError(() => lib.writeFacedata(lib.getDefaultFace().definition, null as never)).message).toMatch(
      /options must be an object/,
    );
  });

  it('formatEmotions, describeEmotions, easeOut and defineGrimaceFace refuse what they cannot use', () => {
    expect(typeError(() => lib.formatEmotions(null as never)).message).toMatch(
      /^formatEmotions\(set\): set must be an emotion set, a plain object like \{ joy: 0\.75 \}; got null/,
    );
    expect(typeError(() => lib.describeEmotions(['joy'] as never)).message).toMatch(
      /^describeEmotions\(set\): .*; got an array/,
    );
    expect(typeError(() => lib.formatEmotions(new Map() as never)).message).toMatch(/plain object/);
    expect(typeError(() => lib.easeOut('x' as never)).message).toMatch(/^easeOut\(x\): x must be a number/);
    expect(typeError(() => lib.defineGrimaceFace(5 as never)).message).toMatch(
      /^defineGrimaceFace\(name\): name must be a custom element name.*; got number/,
    );
    expect(typeError(() => lib.defineGrimaceFace('Face')).message).toMatch(/got "Face"/);
    expect(lib.formatEmotions({ joy: 0.5, anger: 0 })).toBe('joy:0.5');
    expect(lib.easeOut(0.5)).toBe(0.75);
  });
});
