// The demo's pure parts: emotion order and tints, the keys the sliders set (channels and their
// sides), the URL hash, the reproduction snippet, the presets and the mood pad's arithmetic.
// No DOM here, so each is easy to reason about (and to test from Node).
//
// Values are kept as percents per key, the keys the element takes: a channel name (`joy`,
// `AU12`: both sides) and its side keys (`AU12.left`, `AU12.right`: that side of the face,
// overriding the plain name). A side key at 0 is left out (that side follows the plain name).
import { MOOD_ANGLES } from '../src/index.js';
import { hexColor, themeColors } from '../src/tools.js';

/** Slider values: key (emotion label, action id, or either with .left / .right) → integer percent, 0–100. */
export type Percents = Record<string, number>;

/** Which side of the face an action slider sets: the face's own left or right, or both. */
export type Side = 'left' | 'both' | 'right';

/** A point on the mood pad: valence (x) and arousal (y), each −1…1. */
export interface Mood {
  readonly valence: number;
  readonly arousal: number;
}

/** The keys for these channels, in order: each name, then its .left and .right. */
export function channelKeys(channels: readonly string[]): string[] {
  return channels.flatMap((c) => [c, `${c}.left`, `${c}.right`]);
}

/** The key a slider set to `side` writes: `AU12`, `AU12.left` or `AU12.right`. */
export function sideKey(channel: string, side: Side): string {
  return side === 'both' ? channel : `${channel}.${side}`;
}

/** What each side of the face shows for a channel (a side key above 0 wins over the plain value), and whether they differ. */
export function sideValues(values: Percents, channel: string): { left: number; right: number; sided: boolean } {
  const both = clampPercent(values[channel] ?? 0);
  const left = clampPercent(values[`${channel}.left`] ?? 0) || both;
  const right = clampPercent(values[`${channel}.right`] ?? 0) || both;
  return { left, right, sided: left !== right };
}

/** A slider's readout: "60 %", or "L 60 · R 30" when the sides differ (the face's own left and right); `on` when the face shows it. */
export function shownValue(values: Percents, channel: string): { text: string; label: string; on: boolean } {
  const { left, right, sided } = sideValues(values, channel);
  if (!sided) return { text: `${left} %`, label: `${left} %`, on: left > 0 };
  return { text: `L ${left} · R ${right}`, label: `left ${left} %, right ${right} %`, on: true };
}

/**
 * Values per channel and side, laid out as the core lays them out (face.expressionValues: the
 * face's left side of each channel, then its right side; fractions) → percents: the plain key
 * where both sides agree, else the two side keys.
 */
export function sidedPercents(sides: ArrayLike<number>, channels: readonly string[]): Percents {
  const out: Percents = {};
  channels.forEach((c, i) => {
    const left = clampPercent((sides[i] ?? 0) * 100);
    const right = clampPercent((sides[channels.length + i] ?? 0) * 100);
    if (left === right) {
      if (left > 0) out[c] = left;
    } else {
      if (left > 0) out[`${c}.left`] = left;
      if (right > 0) out[`${c}.right`] = right;
    }
  });
  return out;
}

/** The order the sliders are shown in when the face has these emotions; others follow. */
const PREFERRED = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];

export const TINTS: Readonly<Record<string, string>> = {
  joy: '#e0a100',
  surprise: '#1f9e9a',
  fear: '#7d57c1',
  sadness: '#3b7dd8',
  disgust: '#5b9a3a',
  anger: '#d24b3e',
  contempt: '#a0607e',
};

export function orderLabels(labels: readonly string[]): string[] {
  const known = PREFERRED.filter((l) => labels.includes(l));
  return [...known, ...labels.filter((l) => !known.includes(l))];
}

export function clampPercent(value: number): number {
  return Number.isFinite(value) ? Math.min(100, Math.max(0, Math.round(value))) : 0;
}

/** Only the active (non-zero) emotions, in label order. */
export function active(values: Percents, labels: readonly string[]): [string, number][] {
  return labels.map((l) => [l, clampPercent(values[l] ?? 0)] as [string, number]).filter(([, v]) => v > 0);
}

/** Percents → the element's emotion set (fractions). Emotions left out are 0. */
export function toEmotionSet(values: Percents, labels: readonly string[]): Record<string, number> {
  return Object.fromEntries(active(values, labels).map(([l, v]) => [l, v / 100]));
}

/** An emotion set (fractions) → percents for the given labels (unknown labels are dropped). */
export function fromEmotionSet(set: Readonly<Record<string, number>>, labels: readonly string[]): Percents {
  return Object.fromEntries(labels.map((l) => [l, clampPercent((set[l] ?? 0) * 100)]));
}

/** The hash's parameters; never throws (a malformed escape becomes U+FFFD). */
function hashParams(hash: string): [string, string][] {
  try {
    return [...new URLSearchParams(String(hash).replace(/^#/, ''))];
  } catch {
    return [];
  }
}

/** Finds the key a hash parameter names: exactly, else ignoring case (`JOY`, `au12.LEFT`). */
function keyFinder(keys: readonly string[]): (name: string) => string | undefined {
  const exact = new Set(keys);
  const folded = new Map<string, string>();
  for (const k of keys) if (!folded.has(k.toLowerCase())) folded.set(k.toLowerCase(), k);
  return (name) => {
    const n = name.trim();
    return exact.has(n) ? n : folded.get(n.toLowerCase());
  };
}

/** `#joy=75&AU12.left=60` → { joy: 75, 'AU12.left': 60, …0 } (keys the face lacks are ignored). */
export function parseHash(hash: string, labels: readonly string[]): Percents {
  const values: Percents = Object.fromEntries(labels.map((l) => [l, 0]));
  const find = keyFinder(labels);
  for (const [name, raw] of hashParams(hash)) {
    const key = find(name);
    if (key !== undefined) values[key] = clampPercent(Number.parseFloat(raw.replace(/%$/, '')));
  }
  return values;
}

function hashParts(values: Percents, labels: readonly string[]): string[] {
  return active(values, labels).map(([l, v]) => `${encodeURIComponent(l)}=${v}`);
}

/** { joy: 75, surprise: 50 } → `#joy=75&surprise=50`; neutral → ''. */
export function formatHash(values: Percents, labels: readonly string[]): string {
  const parts = hashParts(values, labels);
  return parts.length ? `#${parts.join('&')}` : '';
}

/** Everything a share link holds. */
export interface LinkState {
  /** The built-in face's name (`face=rosa`); absent: the default face. */
  readonly face?: string;
  /** A person of the built-in face (`identity=~1Ab…`, `seed:ada` or a named one), as createFace takes it; checked by the page. */
  readonly identity?: string;
  readonly values: Percents;
  /** Where the mood pad was, when it was the last thing used. */
  readonly mood?: Mood;
  /** Percent, 0–200 (100: as defined). */
  readonly exaggeration: number;
}

/** Rounds to hundredths and clamps to −1…1 (NaN → 0). */
export function clampMood(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(-1, Math.round(x * 100) / 100)) + 0 : 0;
}

export function clampExaggeration(percent: number): number {
  return Number.isFinite(percent) ? Math.min(200, Math.max(0, Math.round(percent))) : 100;
}

/** `0.6,-0.2` (or a space, `+` in a URL, between) → a mood; anything else → undefined. */
export function parseMoodText(text: string): Mood | undefined {
  const parts = String(text)
    .trim()
    .split(/[\s,;]+/);
  if (parts.length !== 2) return undefined;
  const [v, a] = parts.map((p) => (/^[+-]?(\d+\.?\d*|\.\d+)$/.test(p) ? Number(p) : NaN));
  return Number.isFinite(v) && Number.isFinite(a) ? { valence: clampMood(v!), arousal: clampMood(a!) } : undefined;
}

function moodNumber(x: number): string {
  return String(Number(clampMood(x).toFixed(2)));
}

/** The longest identity a link may carry: a short code is about 30 characters, a readable one a few hundred. */
const MAX_IDENTITY = 600;

/**
 * A share link's hash → what it shows. The values as parseHash reads them; `face=rosa` (a
 * built-in face's name; the page checks it is one); `identity=~1Ab…` (a person: the page
 * makes the face with createFace, which checks it); `mood=0.6,-0.2` (valence, arousal);
 * `exaggeration=150` (percent). A face's own channel named `mood` or
 * `exaggeration` would win over these. Bad parts are ignored; this never throws.
 */
export function parseLink(hash: string, keys: readonly string[]): LinkState {
  const values = parseHash(hash, keys);
  const find = keyFinder(keys);
  let mood: Mood | undefined;
  let exaggeration = 100;
  let face: string | undefined;
  let identity: string | undefined;
  for (const [name, raw] of hashParams(hash)) {
    if (find(name) !== undefined) continue;
    const n = name.trim().toLowerCase();
    if (n === 'face') face = /^[a-z][\w-]*$/i.test(raw.trim()) ? raw.trim().toLowerCase() : undefined;
    else if (n === 'identity') identity = raw.trim() && raw.trim().length <= MAX_IDENTITY ? raw.trim() : undefined;
    else if (n === 'mood') mood = parseMoodText(raw);
    else if (n === 'exaggeration') {
      const x = Number.parseFloat(raw.replace(/%$/, ''));
      exaggeration = Number.isFinite(x) ? clampExaggeration(x) : 100;
    }
  }
  return {
    ...(face && face !== 'default' && { face }),
    ...(identity && { identity }),
    values,
    ...(mood && { mood }),
    exaggeration,
  };
}

/** The hash for a link: the face (when not the default) or the identity, the active values in key order, then the mood and the exaggeration (when not 100). */
export function formatLink(state: LinkState, keys: readonly string[]): string {
  const parts = hashParts(state.values, keys);
  if (state.identity) parts.unshift(`identity=${encodeURIComponent(state.identity)}`);
  if (state.face && state.face !== 'default') parts.unshift(`face=${encodeURIComponent(state.face)}`);
  if (state.mood) parts.push(`mood=${moodNumber(state.mood.valence)},${moodNumber(state.mood.arousal)}`);
  const x = clampExaggeration(state.exaggeration);
  if (x !== 100) parts.push(`exaggeration=${x}`);
  return parts.length ? `#${parts.join('&')}` : '';
}

/** "joy 75%, surprise 50%" or "neutral". */
export function describe(values: Percents, labels: readonly string[]): string {
  const parts = active(values, labels).map(([l, v]) => `${l} ${v}%`);
  return parts.length ? parts.join(', ') : 'neutral';
}

/** A file-name-friendly name: "joy75-surprise50" or "neutral". */
export function slug(values: Percents, labels: readonly string[]): string {
  const parts = active(values, labels).map(([l, v]) => `${l.replace(/[^\p{L}\p{N}_-]+/gu, '_')}${v}`);
  return parts.length ? parts.join('-') : 'neutral';
}

function fraction(v: number): string {
  return String(Number((v / 100).toFixed(2)));
}

/** The `emotions` attribute for these values: "joy:0.75 surprise:0.5" ('' when neutral). */
export function emotionsAttribute(values: Percents, labels: readonly string[]): string {
  return active(values, labels)
    .map(([l, v]) => `${l}:${fraction(v)}`)
    .join(' ');
}

export interface SnippetTheme {
  /** CSS custom properties that differ from the defaults, e.g. { '--grimace-hair': '#222222' }. */
  readonly properties: Readonly<Record<string, string>>;
  /** A named skin tone, if one is chosen. */
  readonly skin?: string;
  readonly debug?: boolean;
  /** Seconds for the JavaScript call's fade. */
  readonly fade?: number;
  /** Percent, 0–200; 100 (the default) is left out. */
  readonly exaggeration?: number;
  /** The mood pad's point, when the face came from it alone (setMood sets emotions only): the snippet mentions setMood. */
  readonly mood?: Mood;
  /** The built-in face's name, when not the default: the `face` attribute. */
  readonly face?: string;
  /** The person shown (a short code): the `identity` attribute. */
  readonly identity?: string;
}

function escapeAttr(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** The HTML and the JavaScript call that reproduce the current face. */
export function snippet(values: Percents, labels: readonly string[], theme: SnippetTheme): string {
  const attrs: string[] = [];
  if (theme.face && theme.face !== 'default') attrs.push(`face="${escapeAttr(theme.face)}"`);
  if (theme.identity) attrs.push(`identity="${escapeAttr(theme.identity)}"`);
  const emotions = emotionsAttribute(values, labels);
  if (emotions) attrs.push(`emotions="${escapeAttr(emotions)}"`);
  const exaggeration = clampExaggeration(theme.exaggeration ?? 100);
  if (exaggeration !== 100) attrs.push(`exaggeration="${fraction(exaggeration)}"`);
  if (theme.skin) attrs.push(`skin="${escapeAttr(theme.skin)}"`);
  if (theme.debug) attrs.push('debug');
  const style = Object.entries(theme.properties)
    .map(([k, v]) => `${k}: ${v}`)
    .join('; ');
  if (style) attrs.push(`style="${escapeAttr(style)}"`);
  const html = `<grimace-face${attrs.map((a) => ' ' + a).join('')}></grimace-face>`;

  const set = active(values, labels).map(
    ([l, v]) => `${/^[A-Za-z_$][\w$]*$/.test(l) ? l : JSON.stringify(l)}: ${fraction(v)}`,
  );
  const fade = Number((theme.fade ?? 0).toFixed(2));
  const args = fade > 0 ? `, ${fade}` : '';
  const calls: string[] = [];
  if (exaggeration !== 100) calls.push(`face.setExaggeration(${fraction(exaggeration)});`);
  calls.push(
    set.length ? `face.setEmotion({ ${set.join(', ')} }${args});` : `face.resetEmotion(${fade > 0 ? fade : ''});`,
  );
  if (theme.mood) {
    calls.push(
      `// or, from the mood pad: face.setMood(${moodNumber(theme.mood.valence)}, ${moodNumber(theme.mood.arousal)}${args});`,
    );
  }
  return [
    '<!-- HTML -->',
    html,
    '',
    fade > 0 ? `// JavaScript (fading over ${fade} s)` : '// JavaScript',
    "const face = document.querySelector('grimace-face');",
    ...calls,
  ].join('\n');
}

export interface Preset {
  readonly name: string;
  /** The caption (an expression's label; otherwise the name). */
  readonly caption: string;
  readonly values: Percents;
  /** primary: a basic emotion; blend: two of them; expression: another emotion or a named expression. */
  readonly kind: 'primary' | 'blend' | 'expression';
  readonly primary: boolean;
}

/** A named expression of the face, as presets() takes it. */
export interface ExpressionPreset {
  readonly name: string;
  readonly label?: string;
  /** Its values at intensity 1 (see sidedPercents). */
  readonly values: Percents;
}

/** The basic emotions, which the presets blend; other emotions (contempt) go with the expressions. */
export const BASIC_EMOTIONS: readonly string[] = PREFERRED;

/**
 * The presets: each primary emotion at 100 % (the basic six the face has; all its emotions
 * when it has none of those), every pair of two primaries at 100 % each, then the face's other
 * emotions at 100 % and its named expressions.
 */
export function presets(labels: readonly string[], expressions: readonly ExpressionPreset[] = []): Preset[] {
  const basic = labels.filter((l) => BASIC_EMOTIONS.includes(l));
  const primaries = basic.length ? basic : [...labels];
  const others = labels.filter((l) => !primaries.includes(l));
  const zero = (): Percents => Object.fromEntries(labels.map((l) => [l, 0]));
  const list: Preset[] = primaries.map((l) => ({
    name: l,
    caption: l,
    values: { ...zero(), [l]: 100 },
    kind: 'primary',
    primary: true,
  }));
  primaries.forEach((a, i) => {
    primaries.slice(i + 1).forEach((b) => {
      const name = `${a} + ${b}`;
      list.push({ name, caption: name, values: { ...zero(), [a]: 100, [b]: 100 }, kind: 'blend', primary: false });
    });
  });
  for (const l of others)
    list.push({ name: l, caption: l, values: { ...zero(), [l]: 100 }, kind: 'expression', primary: false });
  for (const e of expressions) {
    list.push({
      name: e.name,
      caption: e.label || e.name,
      values: { ...e.values },
      kind: 'expression',
      primary: false,
    });
  }
  return list;
}

const QUADRANTS = ['excited / alert', 'tense / upset', 'sad / bored', 'calm / content'] as const;

/** The mood pad's quadrant names: top-right, top-left, bottom-left, bottom-right. */
export const MOOD_QUADRANTS: readonly string[] = QUADRANTS;

/** The quadrant a mood lies in ('neutral' at the centre). */
export function moodQuadrant({ valence: v, arousal: a }: Mood): string {
  if (v === 0 && a === 0) return 'neutral';
  return a >= 0 ? (v >= 0 ? QUADRANTS[0] : QUADRANTS[1]) : v < 0 ? QUADRANTS[2] : QUADRANTS[3];
}

function signed(x: number): string {
  const t = Math.abs(x).toFixed(2);
  return x < 0 ? `−${t}` : t;
}

/** "valence 0.60, arousal −0.20 (calm / content)": the pad's aria-valuetext and readout. */
export function moodText(mood: Mood): string {
  return `valence ${signed(mood.valence)}, arousal ${signed(mood.arousal)} (${moodQuadrant(mood)})`;
}

/** The point under the pointer: x, y inside a box of width × height (y down) → a mood. */
export function moodAt(x: number, y: number, width: number, height: number): Mood {
  return {
    valence: clampMood(width > 0 ? (2 * x) / width - 1 : 0),
    arousal: clampMood(height > 0 ? 1 - (2 * y) / height : 0),
  };
}

/** The mood after a key on the pad: arrows 0.05 (Shift 0.25), Home or Enter the centre; undefined for other keys. */
export function moodKey(mood: Mood, key: string, shift = false): Mood | undefined {
  const step = shift ? 0.25 : 0.05;
  const at = (dv: number, da: number): Mood => ({
    valence: clampMood(mood.valence + dv),
    arousal: clampMood(mood.arousal + da),
  });
  switch (key) {
    case 'ArrowRight':
      return at(step, 0);
    case 'ArrowLeft':
      return at(-step, 0);
    case 'ArrowUp':
      return at(0, step);
    case 'ArrowDown':
      return at(0, -step);
    case 'Home':
    case 'Enter':
      return { valence: 0, arousal: 0 };
    default:
      return undefined;
  }
}

/**
 * The mood pad's colours, like the circumplex: each emotion's tint at its angle (see
 * MOOD_ANGLES), as a conic gradient; undefined when fewer than two of the face's emotions have one.
 */
export function moodWheel(labels: readonly string[]): string | undefined {
  const stops = Object.entries(MOOD_ANGLES)
    .filter(([l]) => labels.includes(l) && TINTS[l])
    .map(([l, deg]) => [(((90 - deg) % 360) + 360) % 360, TINTS[l]!] as const)
    .sort((a, b) => a[0] - b[0]);
  if (stops.length < 2) return undefined;
  // Wrap: the colour at 0° lies between the last stop and the first.
  const [first, last] = [stops[0]!, stops[stops.length - 1]!];
  const t = (360 - last[0]) / (360 - last[0] + first[0]);
  const wrap = `color-mix(in srgb, ${last[1]} ${Math.round((1 - t) * 100)}%, ${first[1]})`;
  const list = [`${wrap} 0deg`, ...stops.map(([deg, c]) => `${c} ${deg.toFixed(1)}deg`), `${wrap} 360deg`];
  return `conic-gradient(${list.join(', ')})`;
}

export function sameValues(a: Percents, b: Percents, labels: readonly string[]): boolean {
  return labels.every((l) => clampPercent(a[l] ?? 0) === clampPercent(b[l] ?? 0));
}

/** The face's themable colour slots and their default colours (the first one found), e.g. { skin: '#f4c9a6' }. */
export function themeDefaults(definition: unknown): Record<string, string> {
  return Object.fromEntries([...themeColors(definition)].map(([slot, rgb]) => [slot, hexColor(rgb)]));
}

/** The order theme pickers are shown in; slots not listed follow, by name. */
export function orderThemes(names: readonly string[]): string[] {
  const preferred = ['skin', 'hair', 'iris', 'lips', 'line'];
  const known = preferred.filter((n) => names.includes(n));
  return [...known, ...names.filter((n) => !known.includes(n)).sort()];
}

export const THEME_LABELS: Readonly<Record<string, string>> = {
  skin: 'Skin',
  hair: 'Hair',
  iris: 'Iris',
  lips: 'Lips',
  line: 'Lines',
};
