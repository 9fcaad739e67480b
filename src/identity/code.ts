// An identity as text, in one place: two spellings, both read by parseIdentity.
//
//   readable  = entry *( separator entry )        ; like the emotions attribute
//   entry     = name ":" value                      ; also "="
//             / "seed:" text                         ; identityFromSeed(text), under the other entries;
//                                                    ; text runs to the next entry or code ("seed:Ada Lovelace")
//             / named                                ; a named identity (NAMED_IDENTITIES), likewise
//             / code                                 ; a short code, likewise
//   value     = number                               ; a parameter (face_width:0.3)
//             / "#" hex                              ; a colour slot (skin:#8d5524, hair:#2b1b10)
//             / style                                ; a style kind (hair:bun, beard:none)
//   code      = "~1" 1 char per parameter, choice and colour (IDENTITY_PARAMETERS, _CHOICES, _COLORS order)
//
// The short code: each parameter one of 63 steps over its range (A = min, f = the middle, - =
// max); each choice its option's index, "." when not given; each colour its palette index, "."
// when not given, or "_" and four characters of 24-bit RGB. URL-safe throughout.
import { clip, NUMBER } from '../facedata/emotion-syntax.js';
import type { Identity } from './apply.js';
import { NAMED_IDENTITIES } from './named.js';
import { CODE_STEPS, IDENTITY_CHOICES, IDENTITY_COLORS, IDENTITY_PARAMETERS, stepOf, stepValue } from './parameters.js';
import { identityFromSeed } from './seed.js';

/** A malformed identity text; `token` is the part that is wrong. */
export class IdentitySyntaxError extends SyntaxError {
  override readonly name = 'IdentitySyntaxError';
  constructor(
    readonly token: string,
    what: string,
  ) {
    super(`identity: ${JSON.stringify(clip(token))} — ${what}`);
  }
}

const DIGITS = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const PREFIX = '~1';
const CODE_LENGTH = PREFIX.length + IDENTITY_PARAMETERS.length + IDENTITY_CHOICES.length + IDENTITY_COLORS.length;
const UNSET = '.',
  CUSTOM = '_';
const NAME = /^[A-Za-z_][\w-]*$/;
const HEX = /^#(?:[0-9a-f]{3}|[0-9a-f]{6})$/i;

const PARAMETER = new Map(IDENTITY_PARAMETERS.map((p) => [p.id, p]));
const CHOICE = new Map(IDENTITY_CHOICES.map((c) => [c.kind, c]));
const COLOR = new Map(IDENTITY_COLORS.map((c) => [c.slot, c]));

/**
 * Reads an identity from either spelling (see the grammar above). Parameters are checked
 * against their ranges, the built-in face's choices against their styles and colours as #rgb or
 * #rrggbb; other names pass through (a face of one's own has its own morphs and styles, and
 * applyIdentity checks them). Throws IdentitySyntaxError naming the wrong token.
 */
export function parseIdentity(text: string): Identity {
  return readIdentity(String(text), 0);
}

function readIdentity(text: string, depth: number): Identity {
  const values: Record<string, number> = {},
    styles: Record<string, string> = {},
    colors: Record<string, number> = {};
  const given = new Set<string>();
  const under = (base: Identity): void => {
    for (const [k, v] of Object.entries(base.values ?? {})) if (!given.has(k)) values[k] = v;
    for (const [k, v] of Object.entries(base.styles ?? {})) if (!given.has(k)) styles[k] = v;
    for (const [k, v] of Object.entries(base.colors ?? {})) if (!given.has(`#${k}`)) colors[k] = v;
  };
  const bases: Identity[] = [];
  const tokens = [...text.matchAll(/[^\s,;]+/g)];
  for (let t = 0; t < tokens.length; t++) {
    const token = tokens[t]![0];
    if (/^seed[:=]/.test(token)) {
      // the seed runs on to the next entry or code, so that it may hold spaces ("seed:Ada Lovelace")
      const start = tokens[t]!.index + 5;
      while (t + 1 < tokens.length && !/^(?:[^:=]+[:=]|~)/.test(tokens[t + 1]![0])) t++;
      const seed = text.slice(start, tokens[t]!.index + tokens[t]![0].length);
      if (seed === '') throw new IdentitySyntaxError(token, 'the seed is missing (like "seed:ada")');
      bases.push(identityFromSeed(seed));
      continue;
    }
    if (token.startsWith('~')) {
      bases.push(readCode(token));
      continue;
    }
    const sep = token.search(/[:=]/);
    if (sep < 0) {
      const named = Object.hasOwn(NAMED_IDENTITIES, token) ? NAMED_IDENTITIES[token] : undefined;
      if (named === undefined || depth > 0) {
        throw new IdentitySyntaxError(
          token,
          `not a named identity (${Object.keys(NAMED_IDENTITIES).join(', ')}); an entry is a name and a value, like "face_width:0.3" or "seed:ada"`,
        );
      }
      bases.push(readIdentity(named, depth + 1));
      continue;
    }
    const name = token.slice(0, sep),
      raw = token.slice(sep + 1);
    if (name === '') throw new IdentitySyntaxError(token, 'the name is missing before the ":" (like "jaw:0.3")');
    if (!NAME.test(name) || name === '__proto__')
      throw new IdentitySyntaxError(token, `${JSON.stringify(clip(name))} is not a parameter, style or colour name`);
    if (raw === '')
      throw new IdentitySyntaxError(
        token,
        `the value is missing (like "${name}:${CHOICE.get(name)?.options[1] ?? (COLOR.has(name) ? '#8d5524' : '0.3')}")`,
      );
    const key = raw.startsWith('#') ? `#${name}` : name;
    if (given.has(key)) throw new IdentitySyntaxError(token, `${JSON.stringify(name)} is given twice`);
    given.add(key);
    const parameter = PARAMETER.get(name),
      choice = CHOICE.get(name),
      color = COLOR.get(name);
    if (raw.startsWith('#')) {
      if (parameter || (choice && !color)) throw new IdentitySyntaxError(token, `${name} is not a colour slot`);
      if (!HEX.test(raw)) throw new IdentitySyntaxError(token, 'a colour is #rgb or #rrggbb, like #8d5524');
      colors[name] = hexValue(raw);
    } else if (parameter || NUMBER.test(raw)) {
      if (!parameter && (choice || color))
        throw new IdentitySyntaxError(
          token,
          choice ? `${name} is a style: one of ${choice.options.join(', ')}` : `${name} is a colour, like #8d5524`,
        );
      if (!NUMBER.test(raw))
        throw new IdentitySyntaxError(token, `${name} takes a number from ${parameter!.min} to ${parameter!.max}`);
      const v = Number(raw);
      if (parameter && !(v >= parameter.min && v <= parameter.max))
        throw new IdentitySyntaxError(token, `${name} is from ${parameter.min} to ${parameter.max}`);
      if (!Number.isFinite(v)) throw new IdentitySyntaxError(token, 'the value must be a finite number');
      values[name] = v;
    } else {
      if (color && !choice) throw new IdentitySyntaxError(token, `${name} is a colour, like #8d5524`);
      if (choice && !choice.options.includes(raw))
        throw new IdentitySyntaxError(token, `not a ${choice.label}; use one of ${choice.options.join(', ')}`);
      if (!NAME.test(raw)) throw new IdentitySyntaxError(token, `${JSON.stringify(clip(raw))} is not a style name`);
      styles[name] = raw;
    }
  }
  for (const base of bases) under(base);
  return { values, styles, colors };
}

function readCode(token: string): Identity {
  if (!token.startsWith(PREFIX))
    throw new IdentitySyntaxError(token, `a short code starts with "${PREFIX}" (this version reads no other)`);
  const values: Record<string, number> = {},
    styles: Record<string, string> = {},
    colors: Record<string, number> = {};
  let i = PREFIX.length,
    at = i;
  const bad = (what: string): never => {
    throw new IdentitySyntaxError(token, `${what} (character ${at + 1})`);
  };
  const digit = (): number => {
    at = i;
    const d = DIGITS.indexOf(token[i++] ?? '');
    return d < 0 ? bad('not a short code character') : d;
  };
  for (const p of IDENTITY_PARAMETERS) {
    const k = digit();
    if (k > CODE_STEPS) bad(`${p.id} is out of its range`);
    values[p.id] = stepValue(p, k);
  }
  for (const c of IDENTITY_CHOICES) {
    if (token[i] === UNSET) {
      i++;
      continue;
    }
    const k = digit();
    styles[c.kind] = c.options[k] ?? bad(`${c.kind} has no style number ${k}`);
  }
  for (const c of IDENTITY_COLORS) {
    if (token[i] === UNSET) {
      i++;
      continue;
    }
    if (token[i] === CUSTOM) {
      i++;
      let rgb = 0;
      for (let n = 0; n < 4; n++) rgb = rgb * 64 + digit();
      if (rgb > 0xffffff) bad(`${c.slot} is not a 24-bit colour`);
      colors[c.slot] = rgb;
      continue;
    }
    const k = digit();
    colors[c.slot] = c.palette[k] ?? bad(`${c.slot} has no palette colour number ${k}`);
  }
  if (i !== token.length)
    throw new IdentitySyntaxError(
      token,
      `a short code has ${CODE_LENGTH} characters or more (custom colours), not ${token.length}`,
    );
  return { values, styles, colors };
}

const hexValue = (raw: string): number =>
  Number.parseInt(raw.length === 4 ? [...raw.slice(1)].map((c) => c + c).join('') : raw.slice(1), 16);
const hex = (rgb: number): string => `#${rgb.toString(16).padStart(6, '0')}`;

/** Options of formatIdentity. */
export interface FormatIdentityOptions {
  /** The readable spelling (`face_width:0.3 hair:bun …`) instead of the short code. */
  readonly readable?: boolean;
}

/**
 * An identity as text that parseIdentity reads back: the short code (exact to its steps: 1/62
 * of a parameter's range) when every name is the built-in face's, otherwise (or with
 * `readable`) the readable spelling, parameters rounded to 3 decimals.
 */
export function formatIdentity(identity: Identity, options: FormatIdentityOptions = {}): string {
  if (identity === null || typeof identity !== 'object')
    throw new TypeError(
      `formatIdentity(identity): identity must be an object like { values, styles, colors }; got ${identity === null ? 'null' : typeof identity}`,
    );
  const values = identity.values ?? {},
    styles = identity.styles ?? {},
    colors = identity.colors ?? {};
  for (const [k, v] of Object.entries(values))
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new TypeError(`formatIdentity(identity): values.${k} must be a finite number; got ${String(v)}`);
  for (const [k, v] of Object.entries(styles))
    if (typeof v !== 'string' || !NAME.test(v))
      throw new TypeError(`formatIdentity(identity): styles.${k} must be a style name; got ${JSON.stringify(v)}`);
  for (const [k, v] of Object.entries(colors))
    if (!Number.isInteger(v) || v < 0 || v > 0xffffff)
      throw new TypeError(
        `formatIdentity(identity): colors.${k} must be a 24-bit RGB number such as 0x8d5524; got ${String(v)}`,
      );
  const fits =
    Object.keys(values).every((k) => PARAMETER.has(k)) &&
    Object.entries(styles).every(([k, v]) => CHOICE.get(k)?.options.includes(v)) &&
    Object.keys(colors).every((k) => COLOR.has(k));
  if (!options.readable && fits) {
    let code = PREFIX;
    for (const p of IDENTITY_PARAMETERS) code += DIGITS[stepOf(p, values[p.id] ?? 0)];
    for (const c of IDENTITY_CHOICES)
      code += styles[c.kind] === undefined ? UNSET : DIGITS[c.options.indexOf(styles[c.kind]!)];
    for (const c of IDENTITY_COLORS) {
      const rgb = colors[c.slot];
      const k = rgb === undefined ? -1 : c.palette.indexOf(rgb);
      if (rgb === undefined) code += UNSET;
      else if (k >= 0) code += DIGITS[k];
      else code += CUSTOM + [18, 12, 6, 0].map((s) => DIGITS[(rgb >> s) & 63]).join('');
    }
    return code;
  }
  const out: string[] = [];
  for (const [k, v] of Object.entries(values)) {
    const p = PARAMETER.get(k);
    out.push(`${k}:${String(Math.round((p ? Math.min(p.max, Math.max(p.min, v)) : v) * 1000) / 1000)}`);
  }
  for (const [k, v] of Object.entries(styles)) out.push(`${k}:${v}`);
  for (const [k, v] of Object.entries(colors)) out.push(`${k}:${hex(v)}`);
  return out.join(' ');
}
