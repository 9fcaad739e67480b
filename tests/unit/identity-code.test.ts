// Identities as text (src/identity/code.ts): the readable spelling and the short code, both read
// by parseIdentity; formatIdentity writes the short code, exact to its steps; errors name the token.
import { describe, expect, it } from 'vitest';
import {
  formatIdentity,
  IDENTITY_CHOICES,
  IDENTITY_COLORS,
  IDENTITY_PARAMETERS,
  identityFromSeed,
  IdentitySyntaxError,
  NAMED_IDENTITIES,
  parseIdentity,
} from '../../src/index.js';
import type { Identity } from '../../src/index.js';

const STEP = 1 / 62; // of a parameter's range

describe('the short code', () => {
  it('is a version prefix, then one URL-safe character per parameter, choice and colour', () => {
    const code = formatIdentity({
      values: { jaw: 0.3 },
      styles: { hair: 'bun', beard: 'none' },
      colors: { skin: 0x8e5638 },
    });
    expect(code).toMatch(/^~1[A-Za-z0-9._-]+$/);
    expect(code).toHaveLength(2 + IDENTITY_PARAMETERS.length + IDENTITY_CHOICES.length + IDENTITY_COLORS.length);
    expect(encodeURIComponent(code)).toBe(code);
  });

  it('round-trips every parameter exactly to its step, every choice and every palette colour', () => {
    for (let k = 0; k < 200; k++) {
      const identity = identityFromSeed(`round trip ${k}`);
      const code = formatIdentity(identity);
      const back = parseIdentity(code);
      expect(back).toEqual(identity); // the generator's values are on the grid: exact
      expect(formatIdentity(back)).toBe(code);
    }
  });

  it('quantises other values to the nearest step, and clamps them to the range', () => {
    const values: Record<string, number> = {};
    IDENTITY_PARAMETERS.forEach((p, i) => (values[p.id] = p.min + (p.max - p.min) * ((i * 0.137) % 1)));
    const back = parseIdentity(formatIdentity({ values }));
    for (const p of IDENTITY_PARAMETERS)
      expect(Math.abs(back.values![p.id]! - values[p.id]!)).toBeLessThanOrEqual(((p.max - p.min) * STEP) / 2 + 1e-12);
    expect(parseIdentity(formatIdentity({ values: { jaw: 7, age: -3 } })).values).toMatchObject({ jaw: 1, age: 0 });
    // 0, the face as drawn, is one of the steps, exactly
    expect(parseIdentity(formatIdentity({ values: { jaw: 0.001 } })).values!['jaw']).toBe(0);
  });

  it('keeps a choice or colour not given as not given, and a colour off the palette exactly', () => {
    const back = parseIdentity(formatIdentity({ styles: { glasses: 'round' }, colors: { hair: 0x123456 } }));
    expect(back.styles).toEqual({ glasses: 'round' });
    expect(back.colors).toEqual({ hair: 0x123456 });
  });

  it('is the readable spelling when the identity names what the built-in face does not have', () => {
    const identity: Identity = {
      values: { snout: 0.5, jaw: -0.25 },
      styles: { hat: 'fez' },
      colors: { line: 0x101010 },
    };
    const text = formatIdentity(identity);
    expect(text).toBe('snout:0.5 jaw:-0.25 hat:fez line:#101010');
    expect(parseIdentity(text)).toEqual(identity);
  });
});

describe('formatIdentity', () => {
  it('rejects what it could not write back, naming it', () => {
    expect(() => formatIdentity({ values: { jaw: Number.NaN } })).toThrow(
      'formatIdentity(identity): values.jaw must be a finite number; got NaN',
    );
    expect(() => formatIdentity({ styles: { hair: 'two words' } })).toThrow('styles.hair must be a style name');
    expect(() => formatIdentity({ colors: { skin: 0x1000000 } })).toThrow('colors.skin must be a 24-bit RGB number');
    expect(() => formatIdentity(null as unknown as object)).toThrow(TypeError);
  });
});

describe('the readable spelling', () => {
  it('reads parameters, styles and colours, like the emotions attribute', () => {
    expect(parseIdentity('face_width:0.3 jaw=-0.2, hair:bun; beard:none skin:#8d5524 hair:#2b1b10 iris:#abc')).toEqual({
      values: { face_width: 0.3, jaw: -0.2 },
      styles: { hair: 'bun', beard: 'none' },
      colors: { skin: 0x8d5524, hair: 0x2b1b10, iris: 0xaabbcc },
    });
    expect(parseIdentity('')).toEqual({ values: {}, styles: {}, colors: {} });
  });

  it('round-trips through formatIdentity({ readable: true }) to 3 decimals', () => {
    const identity = identityFromSeed('readable');
    const text = formatIdentity(identity, { readable: true });
    expect(text).toMatch(/^face_width:\S+ jaw:/);
    const back = parseIdentity(text);
    for (const p of IDENTITY_PARAMETERS) expect(back.values![p.id]).toBeCloseTo(identity.values![p.id]!, 3);
    expect(formatIdentity(back)).toBe(formatIdentity(identity)); // the same steps
    expect(back.styles).toEqual(identity.styles);
    expect(back.colors).toEqual(identity.colors);
  });

  it('takes a seed, a named identity or a short code as a base that the other entries override', () => {
    const seeded = identityFromSeed('ada');
    expect(parseIdentity('seed:ada')).toEqual(seeded);
    const over = parseIdentity('beard:full seed:ada jaw:1');
    expect(over.values).toEqual({ ...seeded.values, jaw: 1 });
    expect(over.styles).toEqual({ ...seeded.styles, beard: 'full' });
    expect(parseIdentity(`${formatIdentity(seeded)} glasses:round`).styles).toEqual({
      ...seeded.styles,
      glasses: 'round',
    });
    expect(parseIdentity('mei')).toEqual(parseIdentity(NAMED_IDENTITIES['mei']!));
    // a seed runs on to the next entry, spaces and commas and all
    expect(parseIdentity('seed:Ada Lovelace, 1815')).toEqual(identityFromSeed('Ada Lovelace, 1815'));
    expect(parseIdentity('  seed=Ada  Lovelace jaw:1 ').values).toEqual({
      ...identityFromSeed('Ada  Lovelace').values,
      jaw: 1,
    });
  });

  it('passes names it does not know through (a face of ones own has its own morphs and styles)', () => {
    expect(parseIdentity('snout:0.5 hat:fez line:#000')).toEqual({
      values: { snout: 0.5 },
      styles: { hat: 'fez' },
      colors: { line: 0 },
    });
  });
});

describe('hostile text', () => {
  it('is read in one pass: a long text is an error at once, its token clipped in the message', () => {
    const long = 'x'.repeat(200_000);
    expect(() => parseIdentity(`jaw:${long}`)).toThrow(IdentitySyntaxError);
    expect(() => parseIdentity(`jaw:${long}`)).toThrow(/^identity: "jaw:x+…?"/);
    expect(
      (() => {
        try {
          parseIdentity(`jaw:${long}`);
        } catch (e) {
          return (e as Error).message.length;
        }
      })(),
    ).toBeLessThan(300);
    // 100,000 entries: the first repeat is the error
    expect(() => parseIdentity('jaw:0.1 '.repeat(100_000))).toThrow('"jaw" is given twice');
    // a seed that never ends is one seed
    expect(parseIdentity(`seed:${'a '.repeat(50_000)}`)).toEqual(identityFromSeed('a '.repeat(50_000).trimEnd()));
  });
});

describe('errors name the token', () => {
  const A = 'A'.repeat(IDENTITY_PARAMETERS.length); // every parameter at its minimum
  const cases: [string, string, RegExp][] = [
    ['face_width:0.3 jaw:2', 'jaw:2', /from -1 to 1/],
    ['age:-0.1', 'age:-0.1', /from 0 to 1/],
    ['jaw:wide', 'jaw:wide', /a number from -1 to 1/],
    ['hair:mohawk', 'hair:mohawk', /not a hair style; use one of short, long/],
    ['beard:0.5', 'beard:0.5', /beard is a style/],
    ['skin:tan', 'skin:tan', /skin is a colour/],
    ['skin:#12345', 'skin:#12345', /#rgb or #rrggbb/],
    ['jaw:#123456', 'jaw:#123456', /not a colour slot/],
    ['jaw:0.1 jaw:0.2', 'jaw:0.2', /given twice/],
    ['jaw:', 'jaw:', /the value is missing/],
    ['seed: jaw:1', 'seed:', /the seed is missing/],
    [':0.3', ':0.3', /the name is missing/],
    ['bob', 'bob', /not a named identity/],
    ['~2AAAA', '~2AAAA', /starts with "~1"/],
    ['~1AAA', '~1AAA', /a short code has 27 characters/],
    [`~1${A.slice(1)}_...`, `~1${A.slice(1)}_...`, /age is out of its range \(character 21\)/],
    [`~1${A}z..`, `~1${A}z..`, /hair has no style number 51/],
    [`~1${A}.....z`, `~1${A}.....z`, /iris has no palette colour number 51 \(character 27\)/],
    [`~1${A}!..`, `~1${A}!..`, /not a short code character \(character 22\)/],
    ['__proto__:1', '__proto__:1', /not a parameter, style or colour name/],
  ];
  it.each(cases)('%s', (text, token, what) => {
    let error: unknown;
    try {
      parseIdentity(text);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(IdentitySyntaxError);
    expect(error).toBeInstanceOf(SyntaxError);
    expect((error as IdentitySyntaxError).token).toBe(token);
    expect((error as Error).message).toContain(`identity: ${JSON.stringify(token)} — `);
    expect((error as Error).message).toMatch(what);
  });
});
