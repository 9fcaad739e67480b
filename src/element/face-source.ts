// Which face the `facedata`, `identity` and `face` attributes show, and its load: facedata wins
// over identity, which wins over face. A face that shows or loads already is not loaded again.
import type { Face } from '../core/types.js';
import { builtInFaceIfLoaded, isBuiltInFace, type BuiltInFaceName } from '../faces/built-in-faces.js';
import { getDefaultFace } from '../faces/default-face.js';
import type { EmotionsController } from './emotions-controller.js';
import { asError, isAbort } from './errors.js';
import type { Grimace } from './grimace.js';

/**
 * The face the attributes ask for: the attribute that wins, and its value as used (the URLs with one space between,
 * the identity's text, or a built-in face's name, 'default' for none).
 */
export type FaceChoice = readonly [attribute: 'facedata' | 'identity' | 'face', value: string];

/** Which face the three attributes ask for, given their values (null: absent). */
export function chooseFace(read: (name: FaceChoice[0]) => string | null): FaceChoice {
  const urls = (read('facedata') ?? '').split(/\s+/).filter((u) => u !== ''); // one character class: linear
  if (urls.length) return ['facedata', urls.join(' ')];
  const text = read('identity')?.trim() ?? '';
  if (text) return ['identity', text];
  const name = read('face')?.trim() || 'default';
  // A name that is not one was reported when the attribute was set: the default shows.
  return ['face', isBuiltInFace(name) ? name : 'default'];
}

export interface FaceSource {
  /** The `face` attribute's last good value, '' for "default" (a bad one set keeps it, as the face shown does). */
  name: string;
  /**
   * Shows the face the attributes ask for on `grimace` after a change of the attribute `changed`, loading it unless it
   * shows or loads already; while facedata wins, the other two change nothing.
   */
  show(grimace: Grimace, changed: FaceChoice[0]): void;
  /** Forgets the load in flight (a face given otherwise supersedes it): whether there was one. */
  drop(): boolean;
  /** A load it started is in flight. */
  loading(): boolean;
}

/** An identity load: its text, its token and the face it made, once done. */
interface IdentityLoad {
  readonly text: string;
  readonly token: object;
  face?: Face;
}

/** The face source of `host`'s attributes; the emotions wait for its loads. */
export function faceSource(host: Element, emotions: EmotionsController): FaceSource {
  /** The load in flight, by a token of its own. */
  let token: object | undefined;
  /** The identity last loaded, so that one identity loads once. */
  let identity: IdentityLoad | undefined;
  return {
    name: '',
    show(grimace, changed) {
      const [attribute, value] = chooseFace((name) => host.getAttribute(name));
      if (attribute === 'facedata' && changed !== attribute) return;
      const shows = (face: Face | undefined): boolean => grimace.face === face && grimace.isReady();
      if (attribute === 'face' && value === 'default') {
        token = undefined;
        if (!shows(getDefaultFace())) grimace.setFace(getDefaultFace());
        emotions.retry(grimace);
        return;
      }
      if (attribute === 'face' && shows(builtInFaceIfLoaded(value as BuiltInFaceName))) return;
      if (attribute === 'identity' && identity?.text === value && (token === identity.token || shows(identity.face)))
        return;
      const mine = {};
      const made: IdentityLoad | undefined = (identity =
        attribute === 'identity' ? { text: value, token: mine } : undefined);
      const ended = (): void => void (token === mine && (token = undefined));
      (attribute === 'facedata'
        ? grimace.loadFacedata(value.split(' '))
        : made
          ? grimace.loadIdentity(value)
          : grimace.loadBuiltInFace(value as BuiltInFaceName)
      ).then(
        (face) => {
          if (made) made.face = face;
          ended();
        },
        (e: unknown) => {
          ended();
          // Grimace has dispatched the error event; the console says what was wrong.
          if (!isAbort(e)) console.warn(`<grimace-face> ${attribute}="${value}": ${asError(e).message}`, e);
        },
      );
      token = mine;
    },
    drop() {
      const had = !!token;
      token = undefined;
      return had;
    },
    loading: () => !!token,
  };
}
