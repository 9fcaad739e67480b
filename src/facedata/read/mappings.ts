// <mapping>: a tension (or a channel's value) to a number, as a sine, a gauss or a polynomial.

import { SPEC, VALUES_SPEC, type ElementSpec } from '../schema.js';
import type { MappingDef } from '../types.js';
import type { XmlElement } from '../xml.js';
import { show } from './attrs.js';
import type { ReadContext } from './context.js';

/** A sine or gauss <mapping> (or one of no known type): one <values>, no <param>. */
const MAPPING_WITHOUT_PARAMS: ElementSpec = { ...SPEC.mapping, children: { values: [1, 1] } };

export function readMapping(r: ReadContext, el: XmlElement): MappingDef | undefined {
  const type = r.attrs(el).str('type');
  const spec = type !== undefined && Object.hasOwn(VALUES_SPEC, type) && type !== 'brush' ? type : undefined;
  const children = r.check(el, spec === 'polynomial' ? SPEC.mapping : MAPPING_WITHOUT_PARAMS);
  if (type !== undefined && !spec) {
    r.report(el, `has type ${show(type)}; the mapping types are sine, gauss and polynomial`);
  }
  const values = children.find((c) => c.name === 'values');
  if (!spec || !values) return undefined;
  r.check(values, VALUES_SPEC[spec]);
  const v = r.attrs(values);
  if (spec === 'sine') return { type: spec, x0: v.num('x0'), x1: v.num('x1'), y0: v.num('y0'), y1: v.num('y1') };
  if (spec === 'gauss') {
    const variance = v.num('variance', 1);
    if (variance <= 0) r.report(values, `has variance ${variance}; a variance must be greater than 0`);
    return { type: spec, mean: v.num('mean'), variance, value: v.num('value') };
  }
  const terms = children
    .filter((c) => c.name === 'param')
    .map((p) => {
      r.check(p);
      const pa = r.attrs(p);
      const exponent = pa.num('exponent');
      // (x − x0)^k is a polynomial only for whole k ≥ 0: a fraction is NaN below x0, a negative
      // power infinite at x0.
      if (!Number.isInteger(exponent) || exponent < 0)
        r.report(p, `has exponent ${exponent}; an exponent must be a whole number 0, 1, 2, …`);
      return { exponent, value: pa.num('value') };
    });
  return { type: 'polynomial', x0: v.num('x0'), terms };
}
