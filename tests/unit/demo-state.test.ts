// The demo's pure helpers (demo/state.ts), in Node: the hash, the snippet, the presets, the
// keys per side and the mood pad's arithmetic.
import { describe, expect, it } from 'vitest';
import {
  MOOD_QUADRANTS,
  channelKeys,
  describe as describeValues,
  emotionsAttribute,
  formatHash,
  formatLink,
  moodAt,
  moodKey,
  moodQuadrant,
  moodText,
  orderLabels,
  parseHash,
  parseLink,
  parseMoodText,
  presets,
  sameValues,
  sideKey,
  sidedPercents,
  sideValues,
  slug,
  snippet,
  themeDefaults,
  toEmotionSet,
} from '../../demo/state.js';

const LABELS = orderLabels(['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust']);

describe('demo state', () => {
  it('orders the sliders joy, surprise, fear, sadness, disgust, anger, then unknown labels', () => {
    expect(LABELS).toEqual(['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger']);
    expect(orderLabels(['zest', 'anger', 'awe'])).toEqual(['anger', 'zest', 'awe']);
  });

  it('round-trips the hash, clamping and ignoring what the face does not know', () => {
    const values = parseHash('#joy=75&surprise=50', LABELS);
    expect(values).toEqual({ joy: 75, surprise: 50, fear: 0, sadness: 0, disgust: 0, anger: 0 });
    expect(formatHash(values, LABELS)).toBe('#joy=75&surprise=50');
    expect(parseHash('#JOY=120&fear=-3&awe=50&anger=33.6%&sadness=x', LABELS)).toEqual({
      joy: 100,
      surprise: 0,
      fear: 0,
      sadness: 0,
      disgust: 0,
      anger: 34,
    });
    expect(formatHash(parseHash('', LABELS), LABELS)).toBe('');
  });

  it('describes, names and formats an expression', () => {
    const values = { joy: 75, surprise: 50 };
    expect(describeValues(values, LABELS)).toBe('joy 75%, surprise 50%');
    expect(describeValues({}, LABELS)).toBe('neutral');
    expect(slug(values, LABELS)).toBe('joy75-surprise50');
    expect(emotionsAttribute(values, LABELS)).toBe('joy:0.75 surprise:0.5');
  });

  it('writes the HTML and the JavaScript call that reproduce the face', () => {
    expect(
      snippet({ anger: 100 }, LABELS, { properties: { '--grimace-hair': '#222222' }, skin: 'tan', fade: 0.6 }),
    ).toBe(
      [
        '<!-- HTML -->',
        '<grimace-face emotions="anger:1" skin="tan" style="--grimace-hair: #222222"></grimace-face>',
        '',
        '// JavaScript (fading over 0.6 s)',
        "const face = document.querySelector('grimace-face');",
        'face.setEmotion({ anger: 1 }, 0.6);',
      ].join('\n'),
    );
    expect(snippet({}, LABELS, { properties: {} })).toContain('<grimace-face></grimace-face>');
    expect(snippet({}, LABELS, { properties: {} })).toContain('face.resetEmotion();');
  });

  it('has the six primaries and their fifteen pairwise blends as presets', () => {
    const list = presets(LABELS);
    expect(list).toHaveLength(21);
    expect(list.filter((p) => p.primary).map((p) => p.name)).toEqual(LABELS);
    expect(list[6]).toMatchObject({ name: 'joy + surprise', values: { joy: 100, surprise: 100, fear: 0 } });
  });

  it('finds the themable colours of a face definition with their defaults', () => {
    const def = {
      features: [{ color: { rgb: 0x3b2a20, theme: 'line' }, fills: [{ color: { rgb: 0xf4c9a6, theme: 'skin' } }] }],
      overlays: [{ tint: { rgb: 0x5a3825, theme: 'hair' } }, { color: { rgb: 0 } }],
    };
    expect(themeDefaults(def)).toEqual({ line: '#3b2a20', skin: '#f4c9a6', hair: '#5a3825' });
  });
});

const EMOTIONS = orderLabels(['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust', 'contempt']);
const ACTIONS = ['AU1', 'AU2', 'AU12', 'AU46'];
const KEYS = [...channelKeys(EMOTIONS), ...channelKeys(ACTIONS)];

describe('demo state: channels and sides', () => {
  it('has a plain key and two side keys per channel', () => {
    expect(channelKeys(['AU12', 'joy'])).toEqual(['AU12', 'AU12.left', 'AU12.right', 'joy', 'joy.left', 'joy.right']);
    expect(sideKey('AU12', 'both')).toBe('AU12');
    expect(sideKey('AU12', 'left')).toBe('AU12.left');
    expect(sideKey('AU12', 'right')).toBe('AU12.right');
  });

  it('says what each side shows: a side key above 0 wins over the plain value', () => {
    expect(sideValues({ AU12: 40 }, 'AU12')).toEqual({ left: 40, right: 40, sided: false });
    expect(sideValues({ AU12: 40, 'AU12.left': 70 }, 'AU12')).toEqual({ left: 70, right: 40, sided: true });
    expect(sideValues({ 'AU12.right': 55 }, 'AU12')).toEqual({ left: 0, right: 55, sided: true });
    expect(sideValues({ AU12: 30, 'AU12.left': 0, 'AU12.right': 30 }, 'AU12')).toEqual({
      left: 30,
      right: 30,
      sided: false,
    });
    expect(sideValues({}, 'AU12')).toEqual({ left: 0, right: 0, sided: false });
  });

  it('turns values per side (the core layout: left of each channel, then right) into keys', () => {
    const channels = ['joy', 'AU12', 'AU46', 'AU1'];
    // joy 0.5 both; AU12 0.6 left only; AU46 1 left, 0.3 right; AU1 off.
    const sides = [0.5, 0.6, 1, 0, /* right: */ 0.5, 0, 0.3, 0];
    expect(sidedPercents(sides, channels)).toEqual({ joy: 50, 'AU12.left': 60, 'AU46.left': 100, 'AU46.right': 30 });
    expect(sidedPercents(new Float64Array(8), channels)).toEqual({});
  });

  it('makes the element set from side keys, leaving zeros out', () => {
    expect(toEmotionSet({ joy: 40, 'AU12.left': 60, 'AU12.right': 0, AU1: 0 }, KEYS)).toEqual({
      joy: 0.4,
      'AU12.left': 0.6,
    });
  });
});

describe('demo state: share links', () => {
  it('names the built-in face with face=, first, and leaves the default out', () => {
    const link = parseLink('#face=rosa&joy=75', KEYS);
    expect(link.face).toBe('rosa');
    expect(toEmotionSet(link.values, KEYS)).toEqual({ joy: 0.75 });
    expect(formatLink(link, KEYS)).toBe('#face=rosa&joy=75');
    expect(formatLink({ ...link, face: 'default' }, KEYS)).toBe('#joy=75');
    expect(parseLink('#joy=75', KEYS).face).toBeUndefined();
    expect(parseLink('#face=default&joy=75', KEYS).face).toBeUndefined();
    expect(parseLink('#FACE=Rosa', KEYS).face).toBe('rosa');
    expect(parseLink('#face=%3Cscript%3E', KEYS).face).toBeUndefined();
    expect(snippet({ joy: 75 }, KEYS, { properties: {}, face: 'rosa' })).toContain(
      '<grimace-face face="rosa" emotions="joy:0.75"></grimace-face>',
    );
  });

  it('carries a person with identity=, exactly as written, and gives it to the snippet', () => {
    const link = parseLink('#identity=~1Ab3x-_Q&joy=75', KEYS);
    expect(link.identity).toBe('~1Ab3x-_Q');
    expect(toEmotionSet(link.values, KEYS)).toEqual({ joy: 0.75 });
    expect(formatLink(link, KEYS)).toBe('#identity=~1Ab3x-_Q&joy=75');
    // a seed or the readable spelling survives the round trip through the URL
    for (const id of ['seed:ada@example.org', 'face_width:0.3 jaw:-0.2 hair:bun skin:#8d5524']) {
      expect(parseLink(formatLink({ identity: id, values: {}, exaggeration: 100 }, KEYS), KEYS).identity).toBe(id);
    }
    expect(parseLink('#joy=75', KEYS).identity).toBeUndefined();
    expect(parseLink('#identity=', KEYS).identity).toBeUndefined();
    expect(parseLink(`#identity=${'a'.repeat(601)}`, KEYS).identity).toBeUndefined();
    expect(snippet({ joy: 75 }, KEYS, { properties: {}, identity: '~1Ab3x' })).toContain(
      '<grimace-face identity="~1Ab3x" emotions="joy:0.75"></grimace-face>',
    );
  });

  it('keeps old links working, exactly as before', () => {
    const link = parseLink('#joy=75&surprise=50', KEYS);
    expect(link.exaggeration).toBe(100);
    expect(link.mood).toBeUndefined();
    expect(toEmotionSet(link.values, KEYS)).toEqual({ joy: 0.75, surprise: 0.5 });
    expect(formatLink(link, KEYS)).toBe('#joy=75&surprise=50');
    expect(formatHash(parseHash('#joy=75&surprise=50', KEYS), KEYS)).toBe('#joy=75&surprise=50');
  });

  it('round-trips action sides, the mood and the exaggeration', () => {
    const state = {
      values: { joy: 19, surprise: 20, 'AU2.left': 80, AU12: 60, 'AU12.right': 70 },
      mood: { valence: 0.3, arousal: -0.25 },
      exaggeration: 150,
    };
    const hash = formatLink(state, KEYS);
    expect(hash).toBe('#joy=19&surprise=20&AU2.left=80&AU12=60&AU12.right=70&mood=0.3,-0.25&exaggeration=150');
    const back = parseLink(hash, KEYS);
    expect(back.mood).toEqual(state.mood);
    expect(back.exaggeration).toBe(150);
    expect(sameValues(back.values, state.values, KEYS)).toBe(true);
    expect(formatLink(back, KEYS)).toBe(hash);
    // Keys in any order and case come back in key order.
    expect(formatLink(parseLink('#au12.RIGHT=70&Joy=19&EXAGGERATION=150%', KEYS), KEYS)).toBe(
      '#joy=19&AU12.right=70&exaggeration=150',
    );
    // A space (as + in a URL) between the mood's numbers works too.
    expect(parseLink('#mood=-0.6+0.7', KEYS).mood).toEqual({ valence: -0.6, arousal: 0.7 });
  });

  it('never throws on bad input, and ignores or clamps what it cannot use', () => {
    const bad = [
      '#%E0%A4%A',
      '#=&&=&',
      '#mood=abc',
      '#mood=1,2,3',
      '#mood=NaN,0',
      '#mood=0x1,0',
      '#exaggeration=lots',
      '#exaggeration=1e999',
      '#AU12.middle=50',
      '#AU99=50',
      '#joy.left.right=4',
      '#constructor=1&__proto__=5',
      '#' + 'joy=1&'.repeat(5000),
      '#AU12=-5&AU12.left=1e9',
      'no hash at all',
    ];
    for (const hash of bad) {
      const link = parseLink(hash, KEYS);
      expect(Object.keys(link.values).sort(), hash).toEqual([...KEYS].sort());
      for (const v of Object.values(link.values)) expect(v >= 0 && v <= 100 && Number.isInteger(v), hash).toBe(true);
      expect(link.exaggeration >= 0 && link.exaggeration <= 200, hash).toBe(true);
      expect(() => formatLink(link, KEYS), hash).not.toThrow();
    }
    expect(parseLink('#mood=abc', KEYS).mood).toBeUndefined();
    expect(parseLink('#exaggeration=lots', KEYS).exaggeration).toBe(100);
    expect(parseLink('#exaggeration=1e999', KEYS).exaggeration).toBe(100);
    expect(parseLink('#exaggeration=500', KEYS).exaggeration).toBe(200);
    expect(parseLink('#mood=3,-9', KEYS).mood).toEqual({ valence: 1, arousal: -1 });
    expect(toEmotionSet(parseLink('#AU12=-5&AU12.left=1e9', KEYS).values, KEYS)).toEqual({ 'AU12.left': 1 });
    expect(toEmotionSet(parseLink('#constructor=1&__proto__=5', KEYS).values, KEYS)).toEqual({});
  });

  it('reads a mood as two numbers only', () => {
    expect(parseMoodText('0.6,-0.2')).toEqual({ valence: 0.6, arousal: -0.2 });
    expect(parseMoodText(' .5 ; -1 ')).toEqual({ valence: 0.5, arousal: -1 });
    expect(parseMoodText('0.123,0.456')).toEqual({ valence: 0.12, arousal: 0.46 });
    for (const t of ['', '0.5', '1,2,3', 'a,b', 'Infinity,0', '1e2,0']) expect(parseMoodText(t), t).toBeUndefined();
  });
});

describe('demo state: the snippet with the new attributes', () => {
  it('writes side keys, the exaggeration, and offers setMood for a mood alone', () => {
    expect(snippet({ joy: 19, 'AU12.left': 60 }, KEYS, { properties: {}, exaggeration: 150 })).toBe(
      [
        '<!-- HTML -->',
        '<grimace-face emotions="joy:0.19 AU12.left:0.6" exaggeration="1.5"></grimace-face>',
        '',
        '// JavaScript',
        "const face = document.querySelector('grimace-face');",
        'face.setExaggeration(1.5);',
        'face.setEmotion({ joy: 0.19, "AU12.left": 0.6 });',
      ].join('\n'),
    );
    const withMood = snippet({ joy: 57, surprise: 8 }, KEYS, {
      properties: {},
      fade: 0.6,
      mood: { valence: 0.6, arousal: -0.05 },
    });
    expect(withMood).toContain('<grimace-face emotions="joy:0.57 surprise:0.08"></grimace-face>');
    expect(withMood).toContain('face.setEmotion({ joy: 0.57, surprise: 0.08 }, 0.6);');
    expect(withMood).toContain('// or, from the mood pad: face.setMood(0.6, -0.05, 0.6);');
    // 100 % is the default: nothing about it.
    expect(snippet({ joy: 50 }, KEYS, { properties: {}, exaggeration: 100 })).not.toContain('xaggeration');
    expect(snippet({}, KEYS, { properties: {}, exaggeration: 0 })).toContain(
      '<grimace-face exaggeration="0"></grimace-face>',
    );
  });

  it('describes and names side keys', () => {
    expect(describeValues({ joy: 40, 'AU12.left': 60 }, KEYS)).toBe('joy 40%, AU12.left 60%');
    expect(slug({ 'AU12.left': 60 }, KEYS)).toBe('AU12_left60');
  });
});

describe('demo state: presets with other emotions and named expressions', () => {
  it('blends the basic six, and puts contempt and the expressions in their own row', () => {
    const list = presets(EMOTIONS, [
      { name: 'wink', label: 'wink', values: { 'AU46.left': 100, 'AU12.left': 60 } },
      { name: 'doubt', values: { AU2: 90 } },
    ]);
    expect(list.filter((p) => p.kind === 'primary').map((p) => p.name)).toEqual([
      'joy',
      'surprise',
      'fear',
      'sadness',
      'disgust',
      'anger',
    ]);
    expect(list.filter((p) => p.kind === 'blend')).toHaveLength(15);
    expect(list.filter((p) => p.kind === 'expression').map((p) => [p.name, p.caption])).toEqual([
      ['contempt', 'contempt'],
      ['wink', 'wink'],
      ['doubt', 'doubt'],
    ]);
    expect(list.find((p) => p.name === 'contempt')!.values).toMatchObject({ contempt: 100, joy: 0 });
    expect(toEmotionSet(list.find((p) => p.name === 'wink')!.values, KEYS)).toEqual({
      'AU12.left': 0.6,
      'AU46.left': 1,
    });
  });

  it('treats every emotion as primary when a face has none of the basic six', () => {
    const list = presets(['zest', 'awe']);
    expect(list.map((p) => [p.name, p.kind])).toEqual([
      ['zest', 'primary'],
      ['awe', 'primary'],
      ['zest + awe', 'blend'],
    ]);
  });
});

describe('demo state: the mood pad', () => {
  it('names the quadrants', () => {
    expect(MOOD_QUADRANTS).toEqual(['excited / alert', 'tense / upset', 'sad / bored', 'calm / content']);
    expect(moodQuadrant({ valence: 0.5, arousal: 0.5 })).toBe('excited / alert');
    expect(moodQuadrant({ valence: -0.5, arousal: 0.5 })).toBe('tense / upset');
    expect(moodQuadrant({ valence: -0.5, arousal: -0.5 })).toBe('sad / bored');
    expect(moodQuadrant({ valence: 0.5, arousal: -0.5 })).toBe('calm / content');
    expect(moodQuadrant({ valence: 0, arousal: 0 })).toBe('neutral');
    expect(moodText({ valence: 0.6, arousal: -0.2 })).toBe('valence 0.60, arousal −0.20 (calm / content)');
  });

  it('maps the pointer to valence (x) and arousal (y up), clamped to the pad', () => {
    expect(moodAt(100, 100, 200, 200)).toEqual({ valence: 0, arousal: 0 });
    expect(moodAt(200, 0, 200, 200)).toEqual({ valence: 1, arousal: 1 });
    expect(moodAt(0, 200, 200, 200)).toEqual({ valence: -1, arousal: -1 });
    expect(moodAt(-50, 500, 200, 200)).toEqual({ valence: -1, arousal: -1 });
    expect(moodAt(150, 50, 200, 200)).toEqual({ valence: 0.5, arousal: 0.5 });
    expect(moodAt(10, 10, 0, 0)).toEqual({ valence: 0, arousal: 0 });
  });

  it('moves by 0.05 per arrow key, 0.25 with Shift, Home and Enter to the centre', () => {
    let m = { valence: 0, arousal: 0 };
    for (let i = 0; i < 3; i++) m = moodKey(m, 'ArrowRight')!;
    expect(m).toEqual({ valence: 0.15, arousal: 0 });
    m = moodKey(m, 'ArrowUp', true)!;
    expect(m).toEqual({ valence: 0.15, arousal: 0.25 });
    m = moodKey(m, 'ArrowDown')!;
    m = moodKey(m, 'ArrowLeft')!;
    expect(m).toEqual({ valence: 0.1, arousal: 0.2 });
    for (let i = 0; i < 10; i++) m = moodKey(m, 'ArrowLeft', true)!;
    expect(m).toEqual({ valence: -1, arousal: 0.2 });
    expect(moodKey(m, 'Home')).toEqual({ valence: 0, arousal: 0 });
    expect(moodKey(m, 'Enter')).toEqual({ valence: 0, arousal: 0 });
    expect(moodKey(m, 'a')).toBeUndefined();
    expect(moodKey(m, 'Tab')).toBeUndefined();
    // No drift: twenty steps of 0.05 are exactly 1.
    let n = { valence: 0, arousal: 0 };
    for (let i = 0; i < 20; i++) n = moodKey(n, 'ArrowUp')!;
    expect(n.arousal).toBe(1);
    expect(Object.is(moodKey({ valence: 0.05, arousal: 0 }, 'ArrowLeft')!.valence, 0)).toBe(true);
  });
});
