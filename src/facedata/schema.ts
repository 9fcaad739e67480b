// What each Facedata element may hold: its attributes and its children.
// dtd/facedata.dtd says the same for xmllint; keep the two in step.
import { DRAW_COMMANDS } from './types.js';

export interface ElementSpec {
  readonly required?: readonly string[];
  readonly optional?: readonly string[];
  /** Child element name -> [min, max] count. Absent: the element is empty. */
  readonly children?: Readonly<Record<string, readonly [number, number]>>;
}

/** Looks a name up in one of these tables; element names like `constructor` must not find Object's. */
export function own<T>(table: Readonly<Record<string, T>>, name: string): T | undefined {
  return Object.hasOwn(table, name) ? table[name] : undefined;
}

const ANY = [0, Infinity] as const;
const ONE = [1, 1] as const;
const OPTIONAL = [0, 1] as const;

/** What <facedata> holds: the parts of a face, each with a reader of its own (read.ts's table). */
export const FACEDATA_PARTS = {
  musclegroup: ANY,
  feature: ANY,
  emotion: ANY,
  action: ANY,
  viseme: ANY,
  expression: ANY,
  overlay: ANY,
  underlays: ANY,
  morph: ANY,
  style: ANY,
} as const;

export const SPEC: Readonly<Record<string, ElementSpec>> = {
  facedata: { children: FACEDATA_PARTS },
  musclegroup: {
    required: ['id', 'color', 'width', 'alpha', 'visible'],
    optional: ['zindex'],
    children: { muscle: ANY },
  },
  muscle: { required: ['id'], optional: ['label', 'inittension'], children: { spline: ONE } },
  spline: { required: ['type'], optional: ['id'], children: { point: [1, Infinity] } },
  point: { optional: ['id', 'ref', 'x', 'y'] },
  feature: { optional: ['stroked', 'filled', 'mirrored', 'static', 'zindex'], children: { segment: ANY, fill: ANY } },
  segment: {
    required: ['id', 'color', 'width', 'alpha'],
    optional: ['label'],
    children: { spline: ONE, strokestyle: OPTIONAL, alphamapping: OPTIONAL, addmuscle: ANY },
  },
  strokestyle: { required: ['type'], children: { values: ONE } },
  alphamapping: { required: ['group', 'sourcemuscle'], optional: ['keepsmall'], children: { mapping: ONE } },
  // nodenum is listed so that a fill's addmuscle gets a specific message, not "unknown attribute".
  addmuscle: { required: ['group', 'muscle', 'weight'], optional: ['nodenum'] },
  // A fill's several addmuscle are an extension (2009 allows one): gaze moves an iris two ways.
  fill: { optional: ['id'], children: { draw: ONE, addmuscle: ANY } },
  draw: { children: Object.fromEntries(Object.keys(DRAW_COMMANDS).map((op) => [op, ANY])) },
  ...Object.fromEntries(Object.entries(DRAW_COMMANDS).map(([op, attrs]) => [op, { required: attrs }])),
  emotion: { required: ['id'], optional: ['label'], children: { addinfluence: ANY } },
  action: { required: ['id'], optional: ['label'], children: { addinfluence: ANY } },
  viseme: { required: ['id'], optional: ['label'], children: { addinfluence: ANY } },
  expression: { required: ['id', 'set'], optional: ['label'] },
  addinfluence: { required: ['group', 'muscle'], optional: ['priority', 'side'], children: { mapping: ONE } },
  mapping: { required: ['type'], children: { values: ONE, param: ANY } },
  param: { required: ['exponent', 'value'] },
  overlay: { required: ['id', 'url'], optional: ['x', 'y', 'scale', 'alpha', 'width', 'height', 'tint'] },
  underlays: { children: { underlaygroup: ANY } },
  underlaygroup: { required: ['id', 'base_url'], children: { image: ANY } },
  image: { required: ['id', 'url'], optional: ['dx', 'dy', 'alpha', 'scale'] },
  // Extensions: identities (read/identity.ts). A move names one target: segment (with node), muscle, fill or overlay.
  morph: { required: ['id'], optional: ['label', 'min', 'max'], children: { move: ANY, tension: ANY } },
  move: {
    optional: ['segment', 'node', 'muscle', 'point', 'fill', 'overlay', 'dx', 'dy', 'grow', 'dwidth', 'dheight'],
  },
  tension: { required: ['muscle', 'value'] },
  style: { required: ['kind', 'id'], optional: ['label', 'default'], children: { feature: ANY, overlay: ANY } },
};

/** `<values>` means different things in different parents; its attributes depend on which. */
export const VALUES_SPEC: Readonly<Record<string, ElementSpec>> = {
  brush: { optional: ['startwidth', 'maxwidth', 'endwidth', 'color', 'alpha'] },
  sine: { required: ['x0', 'x1', 'y0', 'y1'] },
  gauss: { required: ['mean', 'variance', 'value'] },
  polynomial: { optional: ['x0'] },
};
