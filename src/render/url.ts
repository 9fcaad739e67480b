// Overlay URLs: resolved against the Facedata file's URL, limited to image sources that cannot
// run script (facedata/image-url.ts), and given an extension when the 2009 file left it out
// (tried as .svg, then .png).

import { clip } from '../facedata/emotion-syntax.js';
import { ALLOWED_IMAGE_URLS, isAllowedImageUrl, resolveUrl, urlScheme } from '../facedata/image-url.js';

// The rule itself is the facedata layer's: the reader refuses what it refuses.
export { isAllowedImageUrl, isImageDataUrl, resolveUrl } from '../facedata/image-url.js';

export interface OverlaySource {
  /** The URL to load first. */
  readonly href: string;
  /** The second try when the URL had no extension (`.png`), else undefined. */
  readonly fallback?: string;
}

/**
 * Whether the URL's last path segment has an extension (`hair.png`, not `hair` or `v1.0/hair`); a data: URL (any case:
 * `DATA:`) needs none.
 */
export function hasExtension(url: string): boolean {
  if (urlScheme(url) === 'data') return true;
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
    return {
      error: `overlay URL ${JSON.stringify(clip(resolved))} is not allowed (${ALLOWED_IMAGE_URLS})`,
    };
  }
  if (hasExtension(resolved)) return { href: resolved };
  return { href: withExtension(resolved, '.svg'), fallback: withExtension(resolved, '.png') };
}
