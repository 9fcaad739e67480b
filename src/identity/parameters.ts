// The identity space of the built-in face, declared once: its continuous parameters (the morph
// targets of facedata/identity.xml), its discrete choices (the styles of facedata/styles.xml)
// and the palettes its colours are drawn from. The short code (code.ts), the generator
// (seed.ts), the editor's panel and the docs all read these tables.

/** Where a parameter belongs, for panels that group them. */
export type IdentityGroup = 'face' | 'eyes' | 'brows' | 'nose' | 'mouth' | 'ears' | 'age';

/** A continuous identity parameter: a morph target of the built-in face, by its id. */
export interface IdentityParameter {
  readonly id: string;
  readonly label: string;
  readonly group: IdentityGroup;
  readonly min: number;
  readonly max: number;
}

const p = (id: string, label: string, group: IdentityGroup, min = -1, max = 1): IdentityParameter =>
  Object.freeze({ id, label, group, min, max });

/** The continuous parameters, in the short code's order (new ones go at the end, with a new code version). */
export const IDENTITY_PARAMETERS: readonly IdentityParameter[] = Object.freeze([
  p('face_width', 'face width', 'face'),
  p('jaw', 'jaw', 'face'),
  p('chin', 'chin', 'face'),
  p('cheeks', 'cheek fullness', 'face'),
  p('forehead', 'forehead height', 'face'),
  p('eye_size', 'eye size', 'eyes'),
  p('eye_spacing', 'eye spacing', 'eyes'),
  p('eye_tilt', 'eye tilt', 'eyes'),
  p('lid_fold', 'lid fold', 'eyes'),
  p('brow_thickness', 'brow thickness', 'brows'),
  p('brow_arch', 'brow arch', 'brows'),
  p('brow_height', 'brow height', 'brows'),
  p('nose_length', 'nose length', 'nose'),
  p('nose_width', 'nose width', 'nose'),
  p('nose_tip', 'nose tip', 'nose'),
  p('mouth_width', 'mouth width', 'mouth'),
  p('lip_fullness', 'lip fullness', 'mouth'),
  p('ears', 'ears', 'ears'),
  p('age', 'age (wrinkles at rest, lid droop)', 'age', 0, 1),
]);

/** A discrete choice: a style kind of the built-in face and its style ids ('none' = nothing drawn). */
export interface IdentityChoice {
  readonly kind: string;
  readonly label: string;
  /** The style ids, the default first. */
  readonly options: readonly string[];
}

/** The discrete choices, in the short code's order (options are appended, never reordered). */
export const IDENTITY_CHOICES: readonly IdentityChoice[] = Object.freeze([
  Object.freeze({
    kind: 'hair',
    label: 'hair style',
    options: Object.freeze(['short', 'long', 'curly', 'bald', 'bun', 'buzz', 'bob', 'afro', 'ponytail', 'receding']),
  }),
  Object.freeze({
    kind: 'beard',
    label: 'beard',
    options: Object.freeze(['none', 'stubble', 'full', 'goatee', 'moustache']),
  }),
  Object.freeze({
    kind: 'glasses',
    label: 'glasses',
    options: Object.freeze(['none', 'round', 'rectangular', 'cat_eye']),
  }),
]);

/** A colour slot of the built-in face (its theme name) and the palette the generator draws from. */
export interface IdentityColor {
  readonly slot: string;
  readonly label: string;
  /** 24-bit RGB, in the short code's order (entries are appended, never reordered). */
  readonly palette: readonly number[];
}

/**
 * The colour slots. Skin runs from very light to very deep in steps a viewer tells apart; hair
 * from black through browns, reds and blonds to greys and white; irises from dark brown to blue.
 */
export const IDENTITY_COLORS: readonly IdentityColor[] = Object.freeze([
  Object.freeze({
    slot: 'skin',
    label: 'skin tone',
    palette: Object.freeze([
      0xf8e1d4, 0xf3d2bc, 0xedc3a5, 0xe4b28e, 0xd9a27c, 0xc98e66, 0xb87a52, 0xa36744, 0x8e5638, 0x78462d, 0x623824,
      0x4e2c1d,
    ]),
  }),
  Object.freeze({
    slot: 'hair',
    label: 'hair colour',
    palette: Object.freeze([
      0x17120f, 0x2b1b10, 0x4a3020, 0x5a3825, 0x7a4a2a, 0x8e3b1f, 0xb0552a, 0x9a7548, 0xc9a46a, 0xe0c690, 0x6e6862,
      0x9c968f, 0xc9c4bd, 0xe8e4de,
    ]),
  }),
  Object.freeze({
    slot: 'iris',
    label: 'eye colour',
    palette: Object.freeze([0x2e1c12, 0x4b2e1a, 0x6a4524, 0x7a6234, 0x8d6a2e, 0x5e7a45, 0x6f8089, 0x4a7bb7, 0x7fa7cf]),
  }),
]);

/** The palettes' indices the generator reads by meaning (hair: the greys and white, oldest last). */
export const HAIR_GREYS: readonly number[] = Object.freeze([10, 11, 12, 13]);

/**
 * Steps of a parameter's range on the identity grid (63 values, so the middle, 0, is one of them): the short code's
 * resolution.
 */
export const CODE_STEPS = 62;

/** A parameter's step on the grid (the value clamped to its range first). */
export const stepOf = (p: IdentityParameter, v: number): number =>
  Math.round(((Math.min(p.max, Math.max(p.min, v)) - p.min) / (p.max - p.min)) * CODE_STEPS);
/** The value of a step (the middle exactly). */
export const stepValue = (p: IdentityParameter, k: number): number =>
  k * 2 === CODE_STEPS ? (p.min + p.max) / 2 : p.min + ((p.max - p.min) * k) / CODE_STEPS;
/** A parameter's value on the grid (clamped to its range). */
export const quantize = (p: IdentityParameter, v: number): number => stepValue(p, stepOf(p, v));

/** The ink colour a skin tone needs so the drawing still reads (the face's own line colour on light skin). */
export function lineForSkin(rgb: number): number | undefined {
  const luma = (0.299 * ((rgb >> 16) & 255) + 0.587 * ((rgb >> 8) & 255) + 0.114 * (rgb & 255)) / 255;
  return luma < 0.32 ? 0x140c08 : luma < 0.45 ? 0x1c120c : luma < 0.55 ? 0x2e1f16 : undefined;
}
