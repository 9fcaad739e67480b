// The `skin` attribute's named tones, the :host rule each writes and the <style> it goes in.

/** The names of the `skin` attribute's tones. */
export type SkinTone = 'porcelain' | 'light' | 'medium' | 'tan' | 'brown' | 'deep';
/** What `skin` takes: a named tone, or a skin colour as #rgb or #rrggbb. */
export type Skin = SkinTone | `#${string}`;

/**
 * The named skin tones of the `skin` attribute. Each sets --grimace-skin; the darker ones also
 * set a darker --grimace-line and --grimace-hair so the drawing still reads. CSS the page sets
 * on the element itself still wins (these are :host rules).
 */
export const SKIN_TONES: Readonly<Record<SkinTone, Readonly<{ skin: string; line?: string; hair?: string }>>> =
  Object.freeze({
    porcelain: { skin: '#f8e1d4' },
    light: { skin: '#f1c7a3' },
    medium: { skin: '#dba77c' },
    tan: { skin: '#c08a5b', line: '#2e1f16' },
    brown: { skin: '#8f5b3a', line: '#1c120c', hair: '#1f1712' },
    deep: { skin: '#6b4430', line: '#140c08', hair: '#16100d' },
  });

/** The :host rule for a `skin` value ('' for none); a value that is neither a tone nor a colour throws. */
export function skinRule(value: string | null): string {
  if (value === null) return '';
  const tone = Object.hasOwn(SKIN_TONES, value)
    ? SKIN_TONES[value as SkinTone]
    : /^#(?:[0-9a-f]{3}|[0-9a-f]{6})$/i.test(value)
      ? { skin: value }
      : null;
  if (!tone)
    throw new TypeError(
      `skin: ${JSON.stringify(value)} — not a skin tone; use one of ${Object.keys(SKIN_TONES).join(', ')}, a colour such as #c08a5b, or set --grimace-skin in CSS`,
    );
  return `:host{${Object.entries(tone)
    .map(([k, v]) => `--grimace-${k}:${v}`)
    .join(';')}}`;
}

/** The shadow root's <style> for the `skin` attribute, made on first use. */
export function skinStyle(root: ShadowRoot): HTMLStyleElement {
  let style = root.querySelector<HTMLStyleElement>('style[data-skin]');
  if (!style) {
    style = root.ownerDocument.createElement('style');
    style.setAttribute('data-skin', '');
    root.prepend(style);
  }
  return style;
}
