// The researcher page's numbers, computed from the export rows (so a count from the export
// always equals what the page shows). Attention checks are reported on their own and left out
// of everything else. "Picked" labels of an answer: the chosen ones, or for ratings those
// rated highest (above the scale's minimum). The counting rule: every answer counts once,
// split equally among its picked labels (a tie of two top ratings gives each 0.5), so a row
// of the confusion table never holds more than its n answers.
import type { Response } from '../study/answer.js';
import { faceName, identityOf } from '../study/identity.js';
import type { EmotionSet, Study } from '../study/types.js';
import type { ExportRow } from './export.js';

export interface Spread {
  readonly n: number;
  readonly median: number;
  readonly q1: number;
  readonly q3: number;
}

export interface StimulusSummary {
  readonly id: string;
  readonly shown: EmotionSet;
  /** A mood stimulus's [valence, arousal] (its `shown` is then empty). */
  readonly mood?: readonly [number, number];
  /** The face it was shown on: a built-in face's name, or its Facedata files. */
  readonly face: string;
  /** The person of the built-in face it was shown as (the identity's short code), when the stimulus names one. */
  readonly identity?: string;
  /** The one emotion shown (a primary stimulus), else undefined (a blend or neutral). */
  readonly primary?: string;
  readonly intensity?: number;
  readonly n: number;
  /** Label → answers that picked it. */
  readonly picked: Record<string, number>;
  /** Label → the mean of the answered emotion sets' values (0…1). */
  readonly mean: Record<string, number>;
  /** Primary only: the share of answers that picked the shown emotion. */
  readonly recognition?: number;
  readonly rt: Spread;
  readonly meanIntensity?: number;
  readonly demoLink: string;
  readonly editorLink: string;
}

export interface Summary {
  readonly labels: readonly string[];
  readonly answers: number;
  readonly checks: { readonly answers: number; readonly passed: number; readonly participantsFailing: number };
  readonly stimuli: StimulusSummary[];
  /** Shown emotion (primaries, by label order) → label → answers that picked it; `n` per row. */
  readonly confusion: {
    readonly rows: string[];
    readonly n: Record<string, number>;
    readonly picked: Record<string, Record<string, number>>;
  };
  /** Emotion → intensity (as a string, e.g. "0.75") → share recognised and how many answers. */
  readonly recognition: Record<string, Record<string, { readonly rate: number; readonly n: number }>>;
  /** The same per face, when the study shows more than one face (pooled rates mix faces). */
  readonly recognitionByFace: Record<string, Summary['recognition']>;
  readonly blends: StimulusSummary[];
  /** Response times per shown emotion (primaries), and for all blends together. */
  readonly rt: Record<string, Spread>;
}

export function pickedLabels(response: Response, scaleMin: number): string[] {
  if ('choice' in response) return [response.choice];
  if ('choices' in response) return [...response.choices];
  const top = Math.max(...Object.values(response.ratings));
  return top > scaleMin ? Object.keys(response.ratings).filter((k) => response.ratings[k] === top) : [];
}

/** The emotion a set shows alone (one label above 0), if it does. */
export function primaryOf(set: EmotionSet, labels: readonly string[]): string | undefined {
  const on = Object.keys(set).filter((k) => set[k]! > 0);
  return on.length === 1 && labels.includes(on[0]!) ? on[0] : undefined;
}

function quantile(sorted: readonly number[], q: number): number {
  if (!sorted.length) return 0;
  const x = (sorted.length - 1) * q;
  const lo = Math.floor(x);
  return sorted[lo]! + (sorted[Math.min(lo + 1, sorted.length - 1)]! - sorted[lo]!) * (x - lo);
}

export function spread(values: readonly number[]): Spread {
  const s = [...values].sort((a, b) => a - b);
  return { n: s.length, median: quantile(s, 0.5), q1: quantile(s, 0.25), q3: quantile(s, 0.75) };
}

/** Links for a stimulus (links.ts's stimulusLinks with the server's bases). */
export type LinksFor = (
  emotions: EmotionSet,
  mood: readonly [number, number] | undefined,
  exaggeration: number,
  face?: string,
  identity?: string,
) => { demo: string; editor: string };

export function summarise(study: Study, rows: readonly ExportRow[], linksFor?: LinksFor): Summary {
  const labels = study.question.labels;
  const min = study.question.scale.min;
  // Practice trials are recorded in the export and left out of every number here.
  const answers = rows.filter((r) => r.kind === 'stimulus' && !r.practice);
  const checks = rows.filter((r) => r.kind === 'check');
  const failing = new Set(checks.filter((r) => r.check_passed === false).map((r) => r.participant));

  const byStimulus = new Map<string, ExportRow[]>();
  for (const s of study.stimuli) if (!s.practice) byStimulus.set(s.id, []);
  for (const r of answers)
    (byStimulus.get(r.stimulus_id) ?? byStimulus.set(r.stimulus_id, []).get(r.stimulus_id)!).push(r);

  const stimuli: StimulusSummary[] = [];
  for (const [id, list] of byStimulus) {
    const def = study.stimuli.find((s) => s.id === id);
    const shown = def?.emotions ?? list[0]?.shown ?? {};
    const primary = primaryOf(shown, labels);
    const picked = Object.fromEntries(labels.map((l) => [l, 0]));
    const mean = Object.fromEntries(labels.map((l) => [l, 0]));
    for (const r of list) {
      const mine = pickedLabels(r.response, min);
      for (const l of mine) picked[l] = (picked[l] ?? 0) + 1 / mine.length;
      for (const l of labels) mean[l]! += (r.answered[l] ?? 0) / list.length;
    }
    const intensities = list.map((r) => r.intensity).filter((x): x is number => x !== null);
    const face = def ? faceName(def.face) : (list[0]?.face ?? 'default');
    const identity = def ? identityOf(def.face) : (list[0]?.identity ?? '');
    const links =
      def && linksFor
        ? linksFor(def.emotions, def.mood, def.exaggeration, face, identity)
        : { demo: list[0]?.demo_link ?? '', editor: list[0]?.editor_link ?? '' };
    stimuli.push({
      id,
      shown,
      ...(def?.mood && !Object.keys(def.emotions).length && { mood: def.mood }),
      face,
      ...(identity && { identity }),
      ...(primary && { primary, intensity: shown[primary]! }),
      n: list.length,
      picked,
      mean,
      ...(primary && { recognition: list.length ? picked[primary]! / list.length : 0 }),
      rt: spread(list.map((r) => r.rt_ms)),
      ...(intensities.length && { meanIntensity: intensities.reduce((a, b) => a + b, 0) / intensities.length }),
      demoLink: links.demo,
      editorLink: links.editor,
    });
  }

  const rowsShown = labels.filter((l) => stimuli.some((s) => s.primary === l));
  const confusion = {
    rows: rowsShown,
    n: {} as Record<string, number>,
    picked: {} as Record<string, Record<string, number>>,
  };
  const recognitionOf = (list: readonly StimulusSummary[]): Summary['recognition'] => {
    const out: Summary['recognition'] = {};
    for (const e of rowsShown) {
      const mine = list.filter((s) => s.primary === e);
      if (!mine.length) continue;
      out[e] = {};
      for (const s of [...mine].sort((a, b) => a.intensity! - b.intensity!)) {
        const key = String(s.intensity);
        const prev = out[e][key] ?? { rate: 0, n: 0 };
        const n = prev.n + s.n;
        out[e][key] = { n, rate: n ? (prev.rate * prev.n + (s.recognition ?? 0) * s.n) / n : 0 };
      }
    }
    return out;
  };
  const recognition = recognitionOf(stimuli);
  const faces = [...new Set(stimuli.map((s) => s.face))];
  const recognitionByFace =
    faces.length > 1
      ? Object.fromEntries(faces.map((f) => [f, recognitionOf(stimuli.filter((s) => s.face === f))]))
      : {};
  const rt: Record<string, Spread> = {};
  for (const e of rowsShown) {
    const mine = stimuli.filter((s) => s.primary === e);
    confusion.n[e] = mine.reduce((n, s) => n + s.n, 0);
    confusion.picked[e] = Object.fromEntries(labels.map((l) => [l, mine.reduce((n, s) => n + s.picked[l]!, 0)]));
    rt[e] = spread(answers.filter((r) => primaryOf(r.shown, labels) === e).map((r) => r.rt_ms));
  }
  const blends = stimuli.filter((s) => !s.primary && Object.values(s.shown).filter((v) => v > 0).length >= 2);
  const blendIds = new Set(blends.map((b) => b.id));
  if (blends.length) rt.blends = spread(answers.filter((r) => blendIds.has(r.stimulus_id)).map((r) => r.rt_ms));

  return {
    labels,
    answers: answers.length,
    checks: {
      answers: checks.length,
      passed: checks.filter((r) => r.check_passed).length,
      participantsFailing: failing.size,
    },
    stimuli,
    confusion,
    recognition,
    recognitionByFace,
    blends,
    rt,
  };
}
