// JSX typings for React 19: `import type {} from 'grimace-face/react'` once in the app
// (or list "grimace-face/react" in tsconfig's "types"), then <grimace-face emotions="joy:1" />
// type-checks, with its attributes, ref and event props (onemotionset, onloadcomplete, …).
import type { DetailedHTMLProps, HTMLAttributes } from 'react';
import type { GrimaceFaceElement } from '../dist/types/index.js';
import type { GrimaceFaceEventProps, GrimaceFaceOwnAttributes } from './attributes.js';

/** The props of <grimace-face> in React. */
export type GrimaceFaceProps = Omit<DetailedHTMLProps<HTMLAttributes<GrimaceFaceElement>, GrimaceFaceElement>, keyof GrimaceFaceOwnAttributes> &
  GrimaceFaceOwnAttributes &
  GrimaceFaceEventProps;

declare module 'react' {
  // eslint-disable-next-line @typescript-eslint/no-namespace
  namespace JSX {
    interface IntrinsicElements {
      'grimace-face': GrimaceFaceProps;
    }
  }
}
