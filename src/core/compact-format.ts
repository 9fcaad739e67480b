// The tables of the built-in face's compact form, shared by its encoder
// (scripts/default-face.mjs, at build time) and its decoder (default-face.ts), and derived from
// the reader's own tables of the format, so the three cannot drift.
import { DRAW_COMMANDS, POINT_COUNT, type SplineType } from '../facedata/types.js';

export const SPLINE_TYPES = Object.keys(POINT_COUNT) as readonly SplineType[];

/** Each drawing command's op and fields, in their compact order. */
export const DRAW_OPS: readonly (readonly string[])[] = Object.entries(DRAW_COMMANDS).map(([op, fields]) => [op, ...fields]);

/** The side of an influence or an expression entry: both, the face's left, its right. */
export const SIDE_CODES = [undefined, 'left', 'right'] as const;
