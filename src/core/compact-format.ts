// The tables of the built-in face's compact form, shared by its encoder
// (scripts/default-face.mjs, at build time) and its decoder (default-face.ts), so they cannot drift.
import type { SplineType } from '../facedata/types.js';

export const SPLINE_TYPES: readonly SplineType[] = ['line', 'quadraticbezier', 'cubicbezier', 'joiner'];

/** Each drawing command's op and fields, in their compact order. */
export const DRAW_OPS: readonly (readonly string[])[] = [
  ['beginFill', 'color', 'alpha'], ['endFill'], ['lineStyle', 'thickness', 'color', 'alpha'],
  ['moveTo', 'x', 'y'], ['lineTo', 'x', 'y'], ['curveTo', 'controlX', 'controlY', 'anchorX', 'anchorY'],
  ['drawCircle', 'x', 'y', 'radius'], ['drawEllipse', 'x', 'y', 'width', 'height'], ['drawRect', 'x', 'y', 'width', 'height'],
];
