// Images: <overlay>s drawn over the face (the hair), and the 2009 <underlays>, kept for writing back.

import { ALLOWED_IMAGE_URLS, isAllowedImageUrl, resolveUrl } from '../image-url.js';
import type { OverlayDef, UnderlayGroupDef, UnderlayImageDef } from '../types.js';
import type { XmlElement } from '../xml.js';
import { show } from './attrs.js';
import { where, type ReadContext } from './context.js';

export function readOverlay(r: ReadContext, el: XmlElement): OverlayDef {
  r.check(el);
  const a = r.attrs(el);
  r.defineId(el, a.str('id'));
  const url = a.str('url');
  if (url !== undefined) checkImageUrl(r, el, url);
  return {
    id: a.str('id') ?? '',
    url: url ?? '',
    ...(r.url !== undefined && { baseUrl: r.url }),
    x: a.num('x'),
    y: a.num('y'),
    scale: a.num('scale', 1),
    alpha: a.num('alpha', 1),
    // Extensions: a size in face units, and a tint colour.
    ...(a.has('width') && { width: a.num('width') }),
    ...(a.has('height') && { height: a.num('height') }),
    ...(a.has('tint') && { tint: a.color('tint') }),
    loc: el.loc,
  };
}

/** Refuses a URL the renderers would leave out (judged as they judge it: resolved against its file). */
function checkImageUrl(r: ReadContext, el: XmlElement, url: string): void {
  const resolved = resolveUrl(url, r.url);
  if (isAllowedImageUrl(resolved)) return;
  const against = resolved === url ? '' : ` (against its file's URL: ${show(resolved)})`;
  r.report(el, `has url=${show(url)}${against}, which is not allowed (${ALLOWED_IMAGE_URLS})`);
}

/** Underlay ids were free text in 2009, so they have a namespace of their own. */
export function readUnderlays(r: ReadContext, el: XmlElement): UnderlayGroupDef[] {
  return r.check(el).map((group): UnderlayGroupDef => {
    const images = r.check(group);
    const a = r.attrs(group);
    const id = a.str('id') ?? '';
    const earlier = r.underlayIds.get(id);
    if (earlier) r.report(group, `has id ${show(id)}, which the <underlaygroup> at ${where(earlier.loc)} already uses`);
    else r.underlayIds.set(id, group);
    const imageIds = new Map<string, XmlElement>();
    return {
      id,
      baseUrl: a.str('base_url') ?? '',
      images: images.map((img): UnderlayImageDef => {
        r.check(img);
        const ia = r.attrs(img);
        const imageId = ia.str('id') ?? '';
        const twin = imageIds.get(imageId);
        if (twin)
          r.report(img, `has id ${show(imageId)}, which the <image> at ${where(twin.loc)} in this group already uses`);
        else imageIds.set(imageId, img);
        return {
          id: imageId,
          url: ia.str('url') ?? '',
          dx: ia.num('dx'),
          dy: ia.num('dy'),
          alpha: ia.num('alpha', 1),
          scale: ia.num('scale', 1),
        };
      }),
      loc: group.loc,
    };
  });
}
