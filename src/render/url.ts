// Overlay URLs: resolved against the Facedata file's URL, limited to image sources that cannot
// run script (http:, https:, relative paths, data:image/png|jpeg|gif|webp|svg+xml), and given an
// extension when the 2009 file left it out (tried as .svg, then .png).

// Schemes are case-insensitive (RFC 3986 3.1): every scheme test here ignores case — SCHEME
// and DATA_IMAGE with /i, isAllowedImageUrl and hasExtension on the lowercased scheme.
// Anchored; one letter, then one repeated class that cannot hold ':': a failing match gives
// back that one run once, so it is linear.
const SCHEME = /^([a-z][a-z0-9+.-]*):/i;
// A literal prefix and one choice of literals, no repetition: linear.
const DATA_IMAGE = /^data:image\/(?:png|jpeg|gif|webp|svg\+xml)[;,]/i;

/** True for a data: URL of one of the image types an overlay may be (capture checks what it inlines). */
export function isImageDataUrl(url: string): boolean {
  return DATA_IMAGE.test(url);
}
// Whitespace and control characters are stripped or ignored by URL parsers ("java\tscript:"),
// backslashes count as slashes, and lone surrogates, U+FFFE and U+FFFF cannot be written into
// XML at all: a URL containing any of them is refused outright (a URL is a name, not text to
// clean: a cleaned URL would load something else). One character class (`u`: a surrogate
// pair is one character and passes): linear.
const UNSAFE_CHARS = /[\u0000-\u0020\u007f-\u009f\\\ud800-\udfff\ufffe\uffff]/u;

export interface OverlaySource {
  /** The URL to load first. */
  readonly href: string;
  /** The second try when the URL had no extension (`.png`), else undefined. */
  readonly fallback?: string;
}

/** True when the URL is one an overlay may load. */
export function isAllowedImageUrl(url: string): boolean {
  if (url === '' || UNSAFE_CHARS.test(url)) return false;
  const m = SCHEME.exec(url);
  if (!m) return true; // relative, or scheme-relative (//host/…: the page's http/https)
  const scheme = m[1]!.toLowerCase();
  if (scheme === 'http' || scheme === 'https') return true;
  return scheme === 'data' && isImageDataUrl(url);
}

/** Resolves `url` against `base` (absolute or relative); data: and absolute URLs stay as they are. */
export function resolveUrl(url: string, base?: string): string {
  if (!base || SCHEME.test(url)) return url;
  if (SCHEME.test(base)) {
    try {
      return new URL(url, base).href;
    } catch {
      return url;
    }
  }
  // A relative base: join by hand (new URL needs an absolute base).
  if (url.startsWith('/')) return url;
  const cut = base.search(/[?#]/); // one character class: linear
  const path = cut < 0 ? base : base.slice(0, cut);
  return path.slice(0, path.lastIndexOf('/') + 1) + url;
}

/** Whether the URL's last path segment has an extension (`hair.png`, not `hair` or `v1.0/hair`); a data: URL (any case: `DATA:`) needs none. */
export function hasExtension(url: string): boolean {
  if (SCHEME.exec(url)?.[1]!.toLowerCase() === 'data') return true;
  const cut = url.search(/[?#]/); // one character class: linear
  const path = cut < 0 ? url : url.slice(0, cut);
  const last = path.slice(path.lastIndexOf('/') + 1);
  return last.includes('.');
}

function withExtension(url: string, ext: string): string {
  const cut = url.search(/[?#]/); // one character class: linear
  return cut < 0 ? url + ext : url.slice(0, cut) + ext + url.slice(cut);
}

/** The overlay's source, or undefined (with the reason) when the URL is not allowed. */
export function overlaySource(url: string, baseUrl?: string): OverlaySource | { readonly error: string } {
  const resolved = resolveUrl(url, baseUrl);
  if (!isAllowedImageUrl(resolved)) {
    return { error: `overlay URL ${JSON.stringify(resolved.length > 60 ? resolved.slice(0, 60) + '…' : resolved)} is not allowed (only http:, https:, relative paths and data:image/png|jpeg|gif|webp|svg+xml)` };
  }
  if (hasExtension(resolved)) return { href: resolved };
  return { href: withExtension(resolved, '.svg'), fallback: withExtension(resolved, '.png') };
}
