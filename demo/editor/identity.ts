// The identity panel's pure parts: what a face offers (its own morphs, grouped as the library's
// parameter table groups the built-in face's; its styles by kind; its colour slots), an identity
// fitted to a face (names it lacks dropped, values clamped), a random one from a seed, the
// person as a face of its own (applyIdentity, with no morphs or styles left to apply twice),
// and the identity as text. No DOM: the Node tests drive it.
import {
  formatIdentity,
  hashSeed,
  IDENTITY_CHOICES,
  IDENTITY_COLORS,
  IDENTITY_PARAMETERS,
  identityFromSeed,
  parseIdentity,
  type FaceDefinition,
  type Identity,
} from '../../src/index.js';
import { applyIdentity, hexColor, lineForSkin, themeColors } from '../../src/tools.js';

export type { Identity } from '../../src/index.js';

/** A continuous parameter the face has: one of its morphs. */
export interface Parameter {
  readonly id: string;
  readonly label: string;
  readonly min: number;
  readonly max: number;
}

/** A discrete choice the face has: a kind of style, its styles, and what it shows when none is chosen. */
export interface Choice {
  readonly kind: string;
  /** What the panel calls it: the table's label for the built-in face's kinds ("hair style"), else the kind. */
  readonly label: string;
  readonly options: readonly { readonly id: string; readonly label: string }[];
  /** The default style's id, or 'none' for a kind with no default (beards, glasses). */
  readonly fallback: string;
}

/** Everything the panel shows for a face. */
export interface IdentityControls {
  /** Sliders by group, in the table's order; a face's own morphs that the table lacks come last, as "other". */
  readonly groups: readonly { readonly name: string; readonly parameters: readonly Parameter[] }[];
  readonly choices: readonly Choice[];
  /** Colour slots the identity can set (of skin, hair, iris, those the face has), with the face's own colour. */
  readonly colors: readonly { readonly slot: string; readonly label: string; readonly color: string }[];
}

/** What the panel offers for this face: its morphs, its styles and its colours. */
export function identityControls(def: FaceDefinition): IdentityControls {
  const table = new Map(IDENTITY_PARAMETERS.map((p, i) => [p.id, { ...p, order: i }]));
  const groups = new Map<string, Parameter[]>();
  const morphs = [...(def.morphs ?? [])].sort(
    (a, b) => (table.get(a.id)?.order ?? Infinity) - (table.get(b.id)?.order ?? Infinity),
  );
  for (const m of morphs) {
    const group = table.get(m.id)?.group ?? 'other';
    const list = groups.get(group) ?? [];
    groups.set(group, list);
    list.push({
      id: m.id,
      label: m.label ?? table.get(m.id)?.label ?? m.id.replace(/_/g, ' '),
      min: m.min,
      max: m.max,
    });
  }
  const kinds = new Map<string, { id: string; label: string; isDefault: boolean }[]>();
  for (const s of def.styles ?? []) {
    const list = kinds.get(s.kind) ?? [];
    kinds.set(s.kind, list);
    list.push({ id: s.id, label: s.label ?? s.id.replace(/_/g, ' '), isDefault: s.isDefault });
  }
  const choices = [...kinds].map(([kind, list]): Choice => ({
    kind,
    label: IDENTITY_CHOICES.find((c) => c.kind === kind)?.label ?? kind,
    options: [
      ...(list.some((s) => s.id === 'none') ? [] : [{ id: 'none', label: 'none' }]),
      ...list.map(({ id, label }) => ({ id, label })),
    ],
    fallback: list.find((s) => s.isDefault)?.id ?? 'none',
  }));
  const slots = themeColors(def);
  const colors = IDENTITY_COLORS.filter((c) => slots.has(c.slot)).map(({ slot, label }) => ({
    slot,
    label,
    color: hexColor(slots.get(slot)!),
  }));
  return { groups: [...groups].map(([name, parameters]) => ({ name, parameters })), choices, colors };
}

const round = (v: number): number => Math.round(v * 1000) / 1000;

/**
 * The identity as this face can show it: morph values for morphs it has (clamped to their
 * range, zeros left out), styles of kinds it has (a style it lacks is left out: the kind's
 * default), colours of slots it has. What is left out is what applyIdentity would refuse.
 */
export function fitIdentity(def: FaceDefinition, identity: Identity): Identity {
  const morphs = new Map((def.morphs ?? []).map((m) => [m.id, m]));
  const values: Record<string, number> = {};
  for (const [id, v] of Object.entries(identity.values ?? {})) {
    const m = morphs.get(id);
    const at = m && Number.isFinite(v) ? Math.min(m.max, Math.max(m.min, v)) : 0;
    if (at !== 0) values[id] = at;
  }
  const styles: Record<string, string> = {};
  for (const [kind, id] of Object.entries(identity.styles ?? {})) {
    const ofKind = (def.styles ?? []).filter((s) => s.kind === kind);
    if (ofKind.length && (id === 'none' || ofKind.some((s) => s.id === id))) styles[kind] = id;
  }
  const slots = themeColors(def);
  const colors: Record<string, number> = {};
  for (const [slot, rgb] of Object.entries(identity.colors ?? {}))
    if (slots.has(slot) && Number.isInteger(rgb)) colors[slot] = rgb & 0xffffff;
  return {
    ...(Object.keys(values).length && { values }),
    ...(Object.keys(styles).length && { styles }),
    ...(Object.keys(colors).length && { colors }),
  };
}

/** Whether the identity changes nothing (the face as drawn). */
export const isNeutral = (identity: Identity): boolean =>
  !Object.keys(identity.values ?? {}).length &&
  !Object.keys(identity.styles ?? {}).length &&
  !Object.keys(identity.colors ?? {}).length;

/**
 * A random person for this face from a seed: the library's generator for the parameters it
 * knows (a coherent person), and for a face's own morphs it does not know a value from the
 * seed, within the middle of their range.
 */
export function randomIdentity(def: FaceDefinition, seed: string): Identity {
  const generated = identityFromSeed(seed);
  const known = new Set(IDENTITY_PARAMETERS.map((p) => p.id));
  const values: Record<string, number> = { ...generated.values };
  for (const m of def.morphs ?? []) {
    if (known.has(m.id)) continue;
    const u = hashSeed(`${seed}\u0000${m.id}`) / 2 ** 32;
    values[m.id] = round(m.min + (m.max - m.min) * (0.2 + 0.6 * u));
  }
  return fitIdentity(def, { ...generated, values });
}

/**
 * The person as a face of its own: the identity applied, and nothing left to apply again
 * (no morphs, no styles: the chosen ones are part of it now), so that saved and read back it
 * draws the same person.
 */
export function personDefinition(def: FaceDefinition, identity: Identity): FaceDefinition {
  const fitted = fitIdentity(def, identity);
  // the ink a skin tone needs, as createFace gives it, where the face has an ink slot and the identity none
  const skin = fitted.colors?.['skin'];
  const line =
    skin !== undefined && fitted.colors?.['line'] === undefined && themeColors(def).has('line')
      ? lineForSkin(skin)
      : undefined;
  const {
    morphs: _m,
    styles: _s,
    ...person
  } = applyIdentity(def, line === undefined ? fitted : { ...fitted, colors: { ...fitted.colors, line } });
  return person;
}

/** A code step of a parameter's range: the short code keeps 63 steps (62 intervals) of each. */
export const codeStep = (p: { readonly min: number; readonly max: number }): number => (p.max - p.min) / 62;

/**
 * The identity as text: the short code (formatIdentity) when it says the whole identity (to
 * half a code step), else the readable spelling (a face's own morphs that the code has no place for).
 */
export function identityText(identity: Identity): string {
  try {
    const code = formatIdentity(identity);
    if (sameIdentity(parseIdentity(code), identity)) return code;
  } catch {
    // a name the code has no place for: the readable spelling below
  }
  return readableIdentity(identity);
}

/**
 * The identity as its text says it: fitted to the face, and, where the short code says it,
 * its values at the code's steps, so that the person shown is the person the string gives back.
 */
export function snapIdentity(def: FaceDefinition, identity: Identity): Identity {
  const fitted = fitIdentity(def, identity);
  const text = identityText(fitted);
  return text.startsWith('~') ? fitIdentity(def, parseIdentity(text)) : fitted;
}

/** `face_width:0.3 hair:bun skin:#8d5524`: the spelling parseIdentity reads, like the emotions attribute. */
export function readableIdentity(identity: Identity): string {
  return [
    ...Object.entries(identity.values ?? {}).map(([k, v]) => `${k}:${round(v)}`),
    ...Object.entries(identity.styles ?? {}).map(([k, v]) => `${k}:${v}`),
    ...Object.entries(identity.colors ?? {}).map(([k, v]) => `${k}:${hexColor(v)}`),
  ].join(' ');
}

/** Whether two identities say the same, to half the code's step (values) and exactly (styles, colours). */
export function sameIdentity(a: Identity, b: Identity, step = codeStep({ min: -1, max: 1 }) / 2 + 1e-9): boolean {
  const entries = (x?: Readonly<Record<string, unknown>>): string =>
    JSON.stringify(Object.entries(x ?? {}).sort(([p], [q]) => (p < q ? -1 : p > q ? 1 : 0)));
  const values = new Set([...Object.keys(a.values ?? {}), ...Object.keys(b.values ?? {})]);
  return (
    [...values].every((k) => Math.abs((a.values?.[k] ?? 0) - (b.values?.[k] ?? 0)) <= step) &&
    entries(a.styles) === entries(b.styles) &&
    entries(a.colors) === entries(b.colors)
  );
}
