// The one table of <grimace-face>'s attributes: each one's property, how the property reflects it
// and how it applies to the face. The element's members (attribute-members.ts), the typings
// (scripts/attribute-types.mjs) and the custom-elements manifest are all made from it.
import { BUILT_IN_FACES, isBuiltInFace } from '../faces/built-in-faces.js';
import type { GrimaceFaceAttributeName } from './attribute-properties.js';
import type { Attribute } from './element-types.js';
import { parseExaggeration, parseFadeTime, parseMood } from './emotions-attr.js';
import { oneOf } from './errors.js';
import { parseScaleMode } from './placement.js';
import { skinRule, skinStyle, type Skin } from './skin.js';
import { canvasViewsLoaded } from './view-factory.js';

/**
 * The attributes, in the order the first connection applies them (emotions last). Each entry's doc is its property's;
 * @get, @set and @jsx give the property's and JSX's types.
 */
export const ATTRIBUTES = {
  /**
   * A built-in face by name (BUILT_IN_FACES): "default" (absent), "rosa" or a named identity ("ada", …). The property
   * `faceName` is the name in use: the attribute's last good value; '' = "default". @get string @set string | null
   * @jsx BuiltInFaceName
   */
  face: {
    property: 'faceName',
    reflect: 'optional',
    get: (h) => h.source.name,
    apply(h, value, _, g) {
      const name = value?.trim() ?? '';
      // checked here, so a bad name is reported as the `face` attribute's
      if (name && !isBuiltInFace(name)) {
        throw new TypeError(
          `face: ${JSON.stringify(value)} — not a built-in face; use one of ${BUILT_IN_FACES.join(', ')} (or facedata="…" for a face of your own)`,
        );
      }
      h.source.name = name;
      h.source.show(g, 'face');
    },
  },
  /**
   * Space-separated Facedata URLs; '' or null = the built-in face (the `face` attribute's). @get string @set string |
   * null @jsx string
   */
  facedata: { reflect: 'optional', apply: (h, _, __, g) => h.source.show(g, 'facedata') },
  /**
   * A person: the built-in face as createFace(identity) — "seed:ada", a named identity ("ada"), a parameter string
   * ("jaw:-0.2 hair:bun skin:#8d5524") or a short code ("~1…"); wins over `face`. A bad value fires `error` and keeps
   * the face shown. @get string @set string | null @jsx string
   */
  identity: { reflect: 'optional', apply: (h, _, __, g) => h.source.show(g, 'identity') },
  /** Seconds a change of `emotions` takes (0–60; also "300ms"). @get number @jsx number | string */
  fade: {
    reflect: 'text',
    get(h) {
      const text = h.el.getAttribute('fade');
      try {
        return text === null ? 0 : parseFadeTime(text);
      } catch {
        return h.fade; // the last good value, which is the one in use
      }
    },
    apply: (h, value) => void (h.fade = value === null ? 0 : parseFadeTime(value)),
  },
  /** 'showAll' (default) or 'noScale'. @get ScaleMode */
  'scale-mode': {
    property: 'scaleMode',
    reflect: 'text',
    get(h, g) {
      try {
        return parseScaleMode(h.el.getAttribute('scale-mode'));
      } catch {
        return g?.getScaleMode() ?? 'showAll';
      }
    },
    apply: (h, value, _, g) => g.setScaleMode(parseScaleMode(value)),
  },
  /** Shows muscles and nodes (the 2009 Facemap view). @get boolean */
  debug: {
    reflect: 'boolean',
    apply: (h, value, _, g) => g.setDebug(value !== null),
  },
  /**
   * The skin in use: a named tone (see SKIN_TONES) or a colour (#rgb, #rrggbb), or null. A bad value set keeps the
   * one before. @get Skin | null @jsx Skin
   */
  skin: {
    reflect: 'optional',
    get: (h) => h.skin,
    apply(h, value, _, g) {
      // Its own rule, written only for a good value: a bad one keeps the skin that shows.
      skinStyle(h.el.shadowRoot!).textContent = skinRule(value);
      h.skin = value as Skin | null;
      g.refreshTheme();
    },
  },
  /** 0…2, 1 as defined (the default). @get number @jsx number | string */
  exaggeration: {
    reflect: 'text',
    again: true,
    get: (_, g) => g?.getExaggeration() ?? 1,
    apply: (h, value, fade, g) => g.setExaggeration(value === null ? 1 : parseExaggeration(value), fade),
  },
  /**
   * 'svg' (default) or 'canvas': the picture drawn on a canvas, for pages with many faces (loaded on first use). @get
   * RendererKind
   */
  renderer: {
    reflect: 'text',
    get: (h) => (h.el.getAttribute('renderer') === 'canvas' ? 'canvas' : 'svg'),
    apply(h, value, _, g) {
      const kind = oneOf('renderer', 'renderer', value === null ? 'svg' : value.trim().toLowerCase(), 'svg', 'canvas');
      g.setRenderer(kind).then(
        () => {
          // A canvas face reads its colours from CSS: again when the element's style or class changes.
          h.theme?.disconnect();
          h.theme = (kind === 'canvas' && canvasViewsLoaded()?.watchTheme(h.el, () => g.refreshTheme())) || null;
        },
        (e: unknown) => h.report('renderer', e),
      );
    },
  },
  /**
   * Where the eyes look: "x y", each −1…1 (x to the page's right, y up; e.g. "0.3 -0.2"), fading like `emotions`, or
   * "pointer" to follow the pointer; absent = straight ahead. @get string @set string | null @jsx string
   */
  gaze: {
    reflect: 'optional',
    apply: (h, value, fade, g) => void g.lookAt(value ?? '', fade).catch((e: unknown) => h.report('gaze', e)),
  },
  /**
   * Idle life on top of the expression (blinks, small gaze shifts, breathing; docs/life.md); the attribute's value,
   * if any, is its seed. @get boolean
   */
  alive: {
    reflect: 'boolean',
    apply(h, value, _, g) {
      const seed = value?.trim();
      void g.setLife(seed === undefined ? false : seed ? { seed } : {});
    },
  },
  /**
   * "valence arousal", each −1…1 (e.g. "0.6 -0.2"); used when `emotions` is absent or empty. @get string @set string
   * | null @jsx string
   */
  mood: {
    reflect: 'optional',
    again: true,
    apply(h, value, fade, g) {
      if (value?.trim()) parseMood(value); // a bad mood is reported even while emotions wins
      if ((h.el.getAttribute('emotions') ?? '').trim() === '') h.emotions.apply(g, fade, true);
    },
  },
  /**
   * The emotion set ("joy:0.75 surprise:0.5"); the property also takes an object, which it formats. @get string @set
   * string | EmotionSet
   */
  emotions: { reflect: 'set', again: true, apply: (h, _, fade, g) => h.emotions.apply(g, fade, true) },
} satisfies Record<GrimaceFaceAttributeName, Attribute>;

/** The attributes' names, in the table's order. */
export const ATTRIBUTE_NAMES = Object.keys(ATTRIBUTES) as GrimaceFaceAttributeName[];
