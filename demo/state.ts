// The demo's pure parts: emotion order and tints, the URL hash, the reproduction snippet and
// the presets. No DOM here, so each is easy to reason about (and to test from Node).
import { hexColor, themeColors } from '../src/render/color.js';

/** Slider values: emotion label → integer percent, 0–100. */
export type Percents = Record<string, number>;

/** The order the sliders are shown in when the face has these emotions; others follow. */
const PREFERRED = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];

export const TINTS: Readonly<Record<string, string>> = {
  joy: '#e0a100',
  surprise: '#1f9e9a',
  fear: '#7d57c1',
  sadness: '#3b7dd8',
  disgust: '#5b9a3a',
  anger: '#d24b3e',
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

/** `#joy=75&surprise=50` → { joy: 75, surprise: 50 } (labels the face lacks are ignored). */
export function parseHash(hash: string, labels: readonly string[]): Percents {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const values: Percents = Object.fromEntries(labels.map((l) => [l, 0]));
  for (const [key, raw] of params) {
    const label = key.trim().toLowerCase();
    if (!labels.includes(label)) continue;
    const n = Number.parseFloat(raw.replace(/%$/, ''));
    values[label] = clampPercent(n);
  }
  return values;
}

/** { joy: 75, surprise: 50 } → `#joy=75&surprise=50`; neutral → ''. */
export function formatHash(values: Percents, labels: readonly string[]): string {
  const parts = active(values, labels).map(([l, v]) => `${encodeURIComponent(l)}=${v}`);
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
  return active(values, labels).map(([l, v]) => `${l}:${fraction(v)}`).join(' ');
}

export interface SnippetTheme {
  /** CSS custom properties that differ from the defaults, e.g. { '--grimace-hair': '#222222' }. */
  readonly properties: Readonly<Record<string, string>>;
  /** A named skin tone, if one is chosen. */
  readonly skin?: string;
  readonly debug?: boolean;
  /** Seconds for the JavaScript call's fade. */
  readonly fade?: number;
}

function escapeAttr(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** The HTML and the JavaScript call that reproduce the current face. */
export function snippet(values: Percents, labels: readonly string[], theme: SnippetTheme): string {
  const attrs: string[] = [];
  const emotions = emotionsAttribute(values, labels);
  if (emotions) attrs.push(`emotions="${emotions}"`);
  if (theme.skin) attrs.push(`skin="${escapeAttr(theme.skin)}"`);
  if (theme.debug) attrs.push('debug');
  const style = Object.entries(theme.properties).map(([k, v]) => `${k}: ${v}`).join('; ');
  if (style) attrs.push(`style="${escapeAttr(style)}"`);
  const html = `<grimace-face${attrs.map((a) => ' ' + a).join('')}></grimace-face>`;

  const set = active(values, labels).map(([l, v]) => `${/^[A-Za-z_$][\w$]*$/.test(l) ? l : JSON.stringify(l)}: ${fraction(v)}`);
  const fade = Number((theme.fade ?? 0).toFixed(2));
  const args = fade > 0 ? `, ${fade}` : '';
  const call = set.length
    ? `face.setEmotion({ ${set.join(', ')} }${args});`
    : `face.resetEmotion(${fade > 0 ? fade : ''});`;
  return [
    '<!-- HTML -->',
    html,
    '',
    fade > 0 ? `// JavaScript (fading over ${fade} s)` : '// JavaScript',
    "const face = document.querySelector('grimace-face');",
    call,
  ].join('\n');
}

export interface Preset {
  readonly name: string;
  readonly values: Percents;
  readonly primary: boolean;
}

/** Each emotion at 100 %, then every pair of two at 100 % each. */
export function presets(labels: readonly string[]): Preset[] {
  const zero = (): Percents => Object.fromEntries(labels.map((l) => [l, 0]));
  const list: Preset[] = labels.map((l) => ({ name: l, values: { ...zero(), [l]: 100 }, primary: true }));
  labels.forEach((a, i) => {
    labels.slice(i + 1).forEach((b) => {
      list.push({ name: `${a} + ${b}`, values: { ...zero(), [a]: 100, [b]: 100 }, primary: false });
    });
  });
  return list;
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
  skin: 'Skin', hair: 'Hair', iris: 'Iris', lips: 'Lips', line: 'Lines',
};
