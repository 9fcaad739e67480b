// Declarative form fields over the definition: each reads its value from the present
// definition and turns an input into an edit. The inspector builds a form from a list of them
// once per selection (and again when the list's shape changes), and refreshes the values of
// fields not being typed in after every change, so a drag or an undo shows at once.
import type { Color, FaceDefinition, MappingDef } from '../../src/index.js';
import { evaluateMapping, LIMITS, NOT_XML_CHAR, THEME_NAME } from '../../src/tools.js';
import { convertMapping, getIn, setIn } from './edits.js';
import { hex, num } from './dom.js';

export type Path = readonly (string | number)[];

export interface Field {
  readonly label: string;
  readonly type: 'number' | 'text' | 'checkbox' | 'color' | 'select' | 'readonly';
  readonly options?: readonly (readonly [string, string])[];
  readonly step?: number;
  readonly get: (def: FaceDefinition) => string | number | boolean;
  /** The definition with the field set to the input's text (or checked state); omitted for read-only fields. */
  readonly set?: (def: FaceDefinition, value: string | boolean) => FaceDefinition;
}

/**
 * A value the field refuses, with what is wrong and what to do: the inspector shows it at the
 * field. The rules are the reader's and the writer's own (src/facedata/names.ts, xml.ts), so
 * whatever a field takes can be saved and opened again.
 */
export class FieldError extends RangeError {}

/** The input as a number the reader would read back: finite, and within its bound. */
export const toNumber = (v: string | boolean): number => {
  const text = typeof v === 'string' ? v.trim() : '';
  const n = text === '' ? NaN : Number(text);
  if (!Number.isFinite(n)) throw new FieldError(`"${String(v)}" is not a number: type one such as 12 or -0.5`);
  if (Math.abs(n) > LIMITS.magnitude)
    throw new FieldError(`${text} is too far: a face's numbers lie within ±${LIMITS.magnitude}`);
  return n;
};

/** Why a text cannot go into a Facedata file (a character XML cannot carry), or undefined. */
export function textProblem(text: string): string | undefined {
  const c = NOT_XML_CHAR.exec(text)?.[0];
  return c === undefined
    ? undefined
    : `it holds the character U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}, which a Facedata file cannot carry: remove it`;
}

/** Why a theme name would not be read back, with a name that would, or undefined. */
export function themeProblem(name: string): string | undefined {
  if (THEME_NAME.test(name)) return undefined;
  const better =
    name
      .toLowerCase()
      .replace(/[^a-z0-9-]+/g, '-')
      .replace(/^[^a-z]+|-+$/g, '') || 'skin';
  return `"${name}" is not a theme name: use lower case letters, digits and hyphens, starting with a letter (such as "${better}"); a page sets the colour as --grimace-${better}`;
}

export function numberField(label: string, path: Path, step = 1): Field {
  return {
    label,
    type: 'number',
    step,
    get: (d) => num(getIn(d, path) as number),
    set: (d, v) => setIn(d, path, toNumber(v)),
  };
}

export function checkField(label: string, path: Path): Field {
  return { label, type: 'checkbox', get: (d) => getIn(d, path) === true, set: (d, v) => setIn(d, path, v === true) };
}

/** A text; `check` says why a text cannot be used there (beyond the characters every text may hold). */
export function textField(
  label: string,
  path: Path,
  {
    optional = false,
    check,
  }: { optional?: boolean; check?: (def: FaceDefinition, text: string) => string | undefined } = {},
): Field {
  return {
    label,
    type: 'text',
    get: (d) => (getIn(d, path) as string | undefined) ?? '',
    set: (d, v) => {
      const text = String(v);
      const problem = textProblem(text) ?? (optional && text === '' ? undefined : check?.(d, text));
      if (problem) throw new FieldError(problem);
      return setIn(d, path, optional && text === '' ? undefined : text);
    },
  };
}

export function readonlyField(label: string, get: (d: FaceDefinition) => string | number): Field {
  return { label, type: 'readonly', get };
}

/** A colour: its RGB value and its theme slot name (empty: not themable). */
export function colorFields(label: string, path: Path): Field[] {
  return [
    {
      label,
      type: 'color',
      get: (d) => hex((getIn(d, path) as Color).rgb),
      set: (d, v) => setIn(d, [...path, 'rgb'], parseInt(String(v).slice(1), 16)),
    },
    {
      label: `${label} theme`,
      type: 'text',
      get: (d) => (getIn(d, path) as Color).theme ?? '',
      set: (d, v) => {
        const name = String(v).trim();
        const problem = name === '' ? undefined : themeProblem(name);
        if (problem) throw new FieldError(problem);
        return setIn(d, [...path, 'theme'], name === '' ? undefined : name);
      },
    },
  ];
}

const MAPPING_TYPES = [
  ['polynomial', 'polynomial'],
  ['sine', 'sine'],
  ['gauss', 'gauss'],
] as const;

/** A mapping's type and values (for a polynomial, each term's exponent and value). */
export function mappingFields(path: Path, m: MappingDef): Field[] {
  const type: Field = {
    label: 'mapping',
    type: 'select',
    options: MAPPING_TYPES,
    get: (d) => (getIn(d, path) as MappingDef).type,
    set: (d, v) => {
      const cur = getIn(d, path) as MappingDef;
      return setIn(
        d,
        path,
        convertMapping(cur, v as MappingDef['type'], (x) => evaluateMapping(cur, x)),
      );
    },
  };
  switch (m.type) {
    case 'sine':
      return [
        type,
        numberField('x0', [...path, 'x0'], 0.05),
        numberField('x1', [...path, 'x1'], 0.05),
        numberField('y0', [...path, 'y0'], 0.05),
        numberField('y1', [...path, 'y1'], 0.05),
      ];
    case 'gauss':
      return [
        type,
        numberField('mean', [...path, 'mean'], 0.05),
        numberField('variance', [...path, 'variance'], 0.01),
        numberField('value', [...path, 'value'], 0.05),
      ];
    case 'polynomial':
      return [
        type,
        numberField('x0', [...path, 'x0'], 0.05),
        ...m.terms.flatMap((_, i) => [
          numberField(`term ${i + 1} exponent`, [...path, 'terms', i, 'exponent'], 1),
          numberField(`term ${i + 1} value`, [...path, 'terms', i, 'value'], 0.05),
        ]),
      ];
  }
}
