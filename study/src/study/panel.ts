// Participant panels (Prolific, MTurk, any other): the URL parameters the study file names are
// taken from the participant link and stored with the participant; at the end, the redirect
// URL template is filled with the outcome's completion code, the outcome and those parameters.
import { textProblem } from './text.js';
import type { Outcome, Study } from './types.js';

export type PanelIds = Readonly<Record<string, string>>;

/** The panel parameters a participant's page sent: only the named ones, short text each. */
export function checkPanel(study: Study, raw: unknown): PanelIds | string {
  if (raw === undefined) return {};
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return 'panel must be an object';
  const out: Record<string, string> = {};
  for (const [k, v] of Object.entries(raw as Record<string, unknown>)) {
    if (!study.panel.params.includes(k))
      return `panel: ${JSON.stringify(k.slice(0, 40))} is not a parameter this study stores`;
    if (typeof v !== 'string' || v.length > 200) return `panel: ${k} must be text of at most 200 characters`;
    const bad = textProblem(`panel: ${k}`, v);
    if (bad) return bad;
    out[k] = v;
  }
  return out;
}

/** The redirect URL for an outcome, or undefined when the study has none. Every value is URL-encoded. */
export function redirectUrl(study: Study, outcome: Outcome, panel: PanelIds): string | undefined {
  const template = study.end.redirect;
  if (!template) return undefined;
  const values: Record<string, string> = { ...panel, code: study.end.codes[outcome] ?? '', outcome };
  return template.replace(/\{([^}]*)\}/g, (_, name: string) => encodeURIComponent(values[name] ?? ''));
}
