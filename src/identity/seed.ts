// The seeded face generator: a seed → an identity of the built-in face, the same on every
// platform (the numbers are the core's integer PRNG, then only +, −, ×, ÷ and rounding, which
// IEEE 754 makes exact everywhere; no Math.random, no locale, no transcendental functions).
//
// A person first, then a face: three latent variables, each drawn on its own, then every
// parameter from them plus noise. Age (0 young adult … 1 old) greys the hair, adds wrinkles and
// lid droop and thins the lips; presentation (−1 masculine … 1 feminine) leans the jaw, brows,
// lips and hair style one way or the other without fixing them; skin tone picks a colour and
// (like ancestry) shifts which hair and eye colours are likely. No shape parameter reads the
// skin tone, so shape never follows skin.
import { Random, hashSeed } from '../core/random.js';
import type { Identity } from './apply.js';
import { HAIR_GREYS, IDENTITY_CHOICES, IDENTITY_COLORS, IDENTITY_PARAMETERS, quantize } from './parameters.js';

/** How each parameter leans with the latent variables: value = age·a + presentation·p + noise·n (then clamped). */
const LEANS: Readonly<Record<string, readonly [age: number, presentation: number, noise: number]>> = {
  face_width: [0.1, -0.25, 0.42],
  jaw: [0.05, -0.45, 0.38],
  chin: [0, -0.2, 0.42],
  cheeks: [-0.3, 0.2, 0.42],
  forehead: [0.15, 0, 0.42],
  eye_size: [-0.2, 0.2, 0.42],
  eye_spacing: [0, 0, 0.42],
  eye_tilt: [0, 0.1, 0.42],
  lid_fold: [0.25, 0, 0.42],
  brow_thickness: [-0.1, -0.45, 0.38],
  brow_arch: [0, 0.35, 0.38],
  brow_height: [0, 0.2, 0.42],
  nose_length: [0.2, -0.15, 0.42],
  nose_width: [0.1, -0.15, 0.42],
  nose_tip: [0, 0.1, 0.42],
  mouth_width: [0, -0.05, 0.42],
  lip_fullness: [-0.3, 0.3, 0.38],
  ears: [0.3, -0.1, 0.42],
};

/** Hair styles by presentation, as relative weights: [masculine, feminine]; age adds to bald and receding. */
const HAIR_WEIGHTS: Readonly<Record<string, readonly [number, number]>> = {
  short: [5, 2],
  long: [0.6, 5],
  curly: [2, 3],
  bald: [1, 0.1],
  bun: [0.3, 3],
  buzz: [3, 0.4],
  bob: [0.2, 3],
  afro: [1.5, 1.5],
  ponytail: [0.4, 3],
  receding: [1.5, 0.05],
};
/** A kind's styles but 'none', as the choices table lists them (its order is the draw's). */
const drawn = (kind: string): readonly string[] =>
  IDENTITY_CHOICES.find((c) => c.kind === kind)!.options.filter((o) => o !== 'none');
const BEARDS = drawn('beard');
const GLASSES = drawn('glasses');

/** A choice by weight (weights ≥ 0, not all 0), from one uniform number. */
function pick<T extends string>(weights: Readonly<Record<T, number>>, u: number): T {
  const entries = Object.entries(weights) as [T, number][];
  let total = 0;
  for (const [, w] of entries) total += w;
  let x = u * total;
  for (const [k, w] of entries) {
    if (x < w) return k;
    x -= w;
  }
  return entries[entries.length - 1]![0];
}
const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));

/**
 * The identity of a seed (any string: a user name, an e-mail address): every parameter, one
 * style of each kind and the three colours, values on the short code's grid, so
 * formatIdentity(identityFromSeed(s)) is exact. The same on every platform.
 */
export function identityFromSeed(seed: string): Identity {
  // Each stream from its own hash of the seed, so adding a parameter never changes the others.
  const stream = (name: string): Random => new Random(hashSeed(`${name}\u0000${String(seed)}`));
  const latent = stream('person');
  const age = latent.next();
  // Mostly clearly one way or the other, some in between: |p| in [0.2, 1), a tenth in [−0.4, 0.4).
  const u = latent.next();
  const presentation = u < 0.1 ? u * 8 - 0.4 : (latent.next() < 0.5 ? -1 : 1) * (0.2 + 0.8 * latent.next());
  const skinIndex = Math.floor(stream('skin').next() * IDENTITY_COLORS[0]!.palette.length);

  const shape = stream('shape');
  const values: Record<string, number> = {};
  for (const p of IDENTITY_PARAMETERS) {
    if (p.id === 'age') {
      values[p.id] = quantize(p, age);
      continue;
    }
    const [a, q, n] = LEANS[p.id]!;
    values[p.id] = quantize(p, a * (2 * age - 1) + q * presentation + n * shape.normal());
  }

  const masc = (1 - presentation) / 2; // 0 … 1
  const choices = stream('choices');
  const weights: Record<string, number> = {};
  for (const [id, [m, f]] of Object.entries(HAIR_WEIGHTS))
    weights[id] = m * masc + f * (1 - masc) + (id === 'bald' || id === 'receding' ? 3 * masc * age * age : 0);
  const hair = pick(weights, choices.next());
  // Beards: mostly with a masculine presentation, and only sometimes.
  const bearded = choices.next() < (presentation < 0 ? 0.15 + 0.35 * masc : 0.01);
  const beard = bearded ? BEARDS[Math.floor(choices.next() * BEARDS.length)]! : 'none';
  const spectacled = choices.next() < 0.15 + 0.35 * age;
  const glasses = spectacled ? GLASSES[Math.floor(choices.next() * GLASSES.length)]! : 'none';

  const colours = stream('colours');
  const [skinSlot, hairSlot, irisSlot] = IDENTITY_COLORS as [
    (typeof IDENTITY_COLORS)[0],
    (typeof IDENTITY_COLORS)[0],
    (typeof IDENTITY_COLORS)[0],
  ];
  const dark = skinIndex / (skinSlot.palette.length - 1); // 0 lightest … 1 deepest
  const light = 1 - dark,
    light2 = light * light,
    light3 = light2 * light; // products, not **: exact everywhere
  // Hair: greys with age (none below 0.5, most past 0.85, white only at the oldest), else a
  // colour likely for the skin tone.
  const greying = clamp((age - 0.5) * 2, 0, 1);
  const grey = colours.next() < clamp(greying * 1.3, 0, 1);
  const hairIndex = grey
    ? HAIR_GREYS[clamp(Math.floor(greying * (HAIR_GREYS.length - 1) + colours.next() * 1.2), 0, HAIR_GREYS.length - 1)]!
    : pick(
        {
          0: 1 + 5 * dark,
          1: 2 + 3 * dark,
          2: 2,
          3: 2,
          4: 1.5 - dark,
          5: 0.6 * light,
          6: 0.5 * light2,
          7: light,
          8: 0.8 * light2,
          9: 0.5 * light3,
        },
        colours.next(),
      );
  const irisIndex = pick(
    {
      0: 1 + 4 * dark,
      1: 2 + 2 * dark,
      2: 1.5,
      3: 1,
      4: 0.5,
      5: 0.8 * light2,
      6: 0.6 * light2,
      7: 1.2 * light3,
      8: 0.6 * light3,
    },
    colours.next(),
  );

  return {
    values,
    styles: { hair, beard, glasses },
    colors: {
      skin: skinSlot.palette[skinIndex]!,
      hair: hairSlot.palette[Number(hairIndex)]!,
      iris: irisSlot.palette[Number(irisIndex)]!,
    },
  };
}
