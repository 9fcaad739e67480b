// JSX typings for Preact: `import type {} from 'grimace-face/preact'` once in the app, then
// <grimace-face emotions="joy:1" /> type-checks (Preact reads JSX from its own module).
import type { GrimaceFaceJSXAttributes } from './jsx.js';

declare module 'preact' {
  // eslint-disable-next-line @typescript-eslint/no-namespace
  namespace JSX {
    interface IntrinsicElements {
      'grimace-face': GrimaceFaceJSXAttributes;
    }
  }
}
