// Links that open a stimulus in the demo or the editor. Their hash is the demo's share-link
// form (demo/state.ts: `#joy=75&AU12.left=60&mood=0.6,-0.2&exaggeration=150`, percents);
// a test reads these back with the demo's own parser so the two cannot drift apart.
import type { EmotionSet } from '../study/types.js';

export interface LinkBases {
  /** The demo page, e.g. http://127.0.0.1:8080/ (`npm start`). */
  readonly demo: string;
  /** The editor page, e.g. http://127.0.0.1:8080/editor.html. */
  readonly editor: string;
}

export function linkBases(demo = 'http://127.0.0.1:8080/'): LinkBases {
  const base = demo.endsWith('/') ? demo : `${demo}/`;
  return { demo: base, editor: `${base}editor.html` };
}

const fixed = (x: number): string => String(Number(x.toFixed(2)));

/** The share-link hash for what a stimulus shows ('' for a neutral face); `identity`: the person's short code, shown as that person (`identity=~1…`). */
export function demoHash(
  emotions: EmotionSet,
  mood?: readonly [number, number],
  exaggeration = 1,
  face = 'default',
  identity = '',
): string {
  // A built-in face other than the default opens as itself (`face=rosa`); a face of Facedata files cannot be named in a link.
  const parts = /^[a-z][a-z0-9-]*$/.test(face) && face !== 'default' ? [`face=${face}`] : [];
  if (identity) parts.push(`identity=${encodeURIComponent(identity)}`);
  parts.push(
    ...Object.entries(emotions)
      .filter(([, v]) => v > 0)
      .map(([k, v]) => `${encodeURIComponent(k)}=${Math.round(v * 100)}`),
  );
  if (mood && !Object.keys(emotions).some((k) => emotions[k]! > 0))
    parts.push(`mood=${fixed(mood[0])},${fixed(mood[1])}`);
  if (Math.round(exaggeration * 100) !== 100) parts.push(`exaggeration=${Math.round(exaggeration * 100)}`);
  return parts.length ? `#${parts.join('&')}` : '';
}

export function stimulusLinks(
  bases: LinkBases,
  emotions: EmotionSet,
  mood?: readonly [number, number],
  exaggeration = 1,
  face = 'default',
  identity = '',
): { demo: string; editor: string } {
  const hash = demoHash(emotions, mood, exaggeration, face, identity);
  return { demo: bases.demo + hash, editor: bases.editor + hash };
}
