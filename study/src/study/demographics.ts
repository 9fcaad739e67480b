// The first page's answers, checked against the study's list: known ids only, required ones
// given, numbers in range, choices from the options.
import { textProblem } from './text.js';
import type { Study } from './types.js';

export type Demographics = Record<string, string | number>;

export function checkDemographics(study: Study, raw: unknown): Demographics | string {
  if (raw === undefined) raw = {};
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return 'demographics must be an object';
  const given = raw as Record<string, unknown>;
  const out: Demographics = {};
  const unknown = Object.keys(given).find((k) => !study.demographics.some((d) => d.id === k));
  if (unknown !== undefined) return `unknown demographic ${JSON.stringify(unknown.slice(0, 40))}`;
  for (const d of study.demographics) {
    const v = given[d.id];
    if (v === undefined || v === '' || v === null) {
      if (d.required) return `${d.label}: an answer is required`;
      continue;
    }
    if (d.type === 'number') {
      if (typeof v !== 'number' || !Number.isFinite(v)) return `${d.label}: must be a number`;
      if ((d.min !== undefined && v < d.min) || (d.max !== undefined && v > d.max))
        return `${d.label}: must be from ${d.min ?? '…'} to ${d.max ?? '…'}`;
      out[d.id] = v;
    } else if (d.type === 'choice') {
      if (typeof v !== 'string' || !d.options!.includes(v))
        return `${d.label}: must be one of ${d.options!.join(', ')}`;
      out[d.id] = v;
    } else {
      if (typeof v !== 'string' || v.length > 200) return `${d.label}: must be text of at most 200 characters`;
      const bad = textProblem(d.label, v);
      if (bad) return bad;
      out[d.id] = v.trim();
    }
  }
  return out;
}
