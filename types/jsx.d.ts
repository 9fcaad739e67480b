// JSX typings for frameworks with a global JSX namespace (Preact, Solid, Stencil, …):
// `import type {} from 'grimace-face/jsx'` once, then <grimace-face emotions="joy:1" /> type-checks.
import type { GrimaceFaceElement } from '../dist/types/index.js';
import type { GrimaceFaceEventProps, GrimaceFaceOwnAttributes } from './attributes.js';

/** The attributes of <grimace-face> in a generic JSX. */
export interface GrimaceFaceJSXAttributes extends GrimaceFaceOwnAttributes, GrimaceFaceEventProps {
  id?: string;
  class?: string;
  className?: string;
  style?: string | Record<string, string | number>;
  slot?: string;
  hidden?: boolean;
  title?: string;
  role?: string;
  'aria-label'?: string;
  ref?: unknown;
  key?: string | number;
}

declare global {
  // eslint-disable-next-line @typescript-eslint/no-namespace
  namespace JSX {
    interface IntrinsicElements {
      'grimace-face': GrimaceFaceJSXAttributes;
    }
  }
}

export type { GrimaceFaceElement };
