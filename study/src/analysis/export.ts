// The export: one row per answer with every stimulus field, as JSON (emotion sets as objects,
// the shapes `evaluate` takes) and as CSV (emotion sets in the `emotions` attribute's grammar,
// "joy:0.75 surprise:0.5", and one column per label). readExport turns either back into rows
// whose `shown` and `answered` are emotion sets again.
import { formatEmotions } from 'grimace-face';
import { answeredSet, type Response } from '../study/answer.js';
import { storedTrial } from '../study/trials.js';
import { faceName, identityOf } from '../study/identity.js';
import type { EmotionSet, Study } from '../study/types.js';
import type { AnswerRow, ParticipantRow, StudyRecord } from '../store.js';
import { stimulusLinks, type LinkBases } from './links.js';

export interface ExportRow {
  readonly study: string;
  /** The study file's version (1, 2, …; a changed file is a new version) and its hash. */
  readonly study_version: number;
  readonly study_hash: string;
  readonly participant: string;
  readonly participant_number: number;
  readonly answer_id: string;
  readonly position: number;
  readonly kind: 'stimulus' | 'check';
  readonly stimulus_id: string;
  readonly repetition: number;
  readonly block: string;
  /** A practice trial: recorded, left out of the results. */
  readonly practice: boolean;
  /** The participant's between-subject condition ('' when the study has none). */
  readonly condition: string;
  /** What was shown: the library's emotion set. */
  readonly shown: EmotionSet;
  readonly mood: readonly [number, number] | null;
  readonly exaggeration: number;
  /** A built-in face's name, or the Facedata files ("default" for a person of the built-in face). */
  readonly face: string;
  /** The person shown, as the identity's short code (formatIdentity: exact, whatever spelling the file used); '' when the stimulus names none. */
  readonly identity: string;
  /** The size the study file asks for (CSS px); `face_css` is what the page drew. */
  readonly size: number;
  /** The fade the study file asks for (s); `fade_played` is what the page played. */
  readonly fade: number;
  readonly fade_played: number | null;
  readonly face_css: readonly [number, number] | null;
  readonly face_device: readonly [number, number] | null;
  readonly viewport: readonly [number, number] | null;
  readonly dpr: number | null;
  /** Whether the whole face was in view on the first frame it showed. */
  readonly in_view: boolean | null;
  readonly exposure_frames: number | null;
  readonly user_agent: string;
  readonly response: Response;
  /** The answer as an emotion set (answer.ts's answeredSet). */
  readonly answered: EmotionSet;
  readonly intensity: number | null;
  readonly free_text: string;
  readonly rt_ms: number;
  readonly check_passed: boolean | null;
  readonly received_at: string;
  readonly demographics: Readonly<Record<string, string | number>>;
  readonly demo_link: string;
  readonly editor_link: string;
}

export function exportRows(record: StudyRecord, rows: readonly AnswerRow[], bases: LinkBases): ExportRow[] {
  const q = record.study.question;
  return rows.map((r) => {
    const t = storedTrial(r.trial);
    const links = stimulusLinks(
      bases,
      t.emotions,
      t.mood,
      t.exaggeration,
      'builtin' in t.face ? t.face.builtin : '',
      identityOf(t.face),
    );
    return {
      study: record.study.id,
      study_version: record.version,
      study_hash: record.hash,
      participant: r.participant_id,
      participant_number: r.participant_number,
      answer_id: r.answer_id,
      position: r.position,
      kind: t.kind,
      stimulus_id: r.stimulus_id,
      repetition: t.repetition,
      block: t.block ?? '',
      practice: t.practice === true,
      condition: r.condition ?? '',
      shown: t.emotions,
      mood: t.mood ?? null,
      exaggeration: t.exaggeration,
      face: faceName(t.face),
      identity: identityOf(t.face),
      size: t.size,
      fade: t.fade,
      fade_played: r.display?.fadePlayed ?? null,
      face_css: r.display?.faceCss ?? null,
      face_device: r.display?.faceDevice ?? null,
      viewport: r.display?.viewport ?? null,
      dpr: r.display?.dpr ?? null,
      in_view: r.display?.inView ?? null,
      exposure_frames: r.display?.exposureFrames ?? null,
      user_agent: r.client?.userAgent ?? '',
      response: r.response,
      answered: answeredSet(q, r.response),
      intensity: r.intensity,
      free_text: r.free_text ?? '',
      rt_ms: r.rt_ms,
      check_passed: r.check_passed,
      received_at: new Date(r.received_at).toISOString(),
      demographics: r.demographics,
      demo_link: links.demo,
      editor_link: links.editor,
    };
  });
}

/** The labels' column: the choice as 0/1, or the rating. */
function labelColumn(response: Response, label: string): number {
  if ('choice' in response) return response.choice === label ? 1 : 0;
  if ('choices' in response) return response.choices.includes(label) ? 1 : 0;
  return response.ratings[label] ?? 0;
}

/** A whole cell that is a plain number (what a spreadsheet reads as a number, not a formula). */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * One CSV cell. The formula guard (OWASP's rule for CSV injection): a text cell starting with
 * = + - @, a tab or a carriage return gets a leading ' so that a spreadsheet shows it as text,
 * unless the whole cell is a number (-0.5 stays -0.5; -1+1 becomes '-1+1).
 */
export function csvCell(v: unknown): string {
  const s = v === null || v === undefined ? '' : String(v);
  const safe = /^[=+\-@\t\r]/.test(s) && !NUMBER.test(s) ? `'${s}` : s;
  return /[",\n\r]/.test(safe) ? `"${safe.replace(/"/g, '""')}"` : safe;
}

export function toCsv(study: Study, rows: readonly ExportRow[]): string {
  const q = study.question;
  const prefix = q.type === 'rating' ? 'rating_' : 'chose_';
  const demo = study.demographics.map((d) => d.id);
  const head = [
    'study',
    'study_version',
    'study_hash',
    'participant',
    'participant_number',
    'answer_id',
    'position',
    'kind',
    'stimulus_id',
    'repetition',
    'block',
    'practice',
    'condition',
    'emotions',
    'mood',
    'exaggeration',
    'face',
    'identity',
    'size',
    'fade',
    'fade_played',
    'face_css',
    'face_device',
    'viewport',
    'dpr',
    'in_view',
    'exposure_frames',
    ...q.labels.map((l) => prefix + l),
    'answered',
    'intensity',
    'free_text',
    'rt_ms',
    'check_passed',
    'received_at',
    ...demo.map((d) => `demographic_${d}`),
    'user_agent',
    'demo_link',
    'editor_link',
  ];
  const lines = rows.map((r) =>
    [
      r.study,
      r.study_version,
      r.study_hash,
      r.participant,
      r.participant_number,
      r.answer_id,
      r.position,
      r.kind,
      r.stimulus_id,
      r.repetition,
      r.block,
      r.practice,
      r.condition,
      formatEmotions(r.shown),
      r.mood ? r.mood.join(' ') : '',
      r.exaggeration,
      r.face,
      r.identity,
      r.size,
      r.fade,
      r.fade_played ?? '',
      r.face_css?.join('x') ?? '',
      r.face_device?.join('x') ?? '',
      r.viewport?.join('x') ?? '',
      r.dpr ?? '',
      r.in_view ?? '',
      r.exposure_frames ?? '',
      ...q.labels.map((l) => labelColumn(r.response, l)),
      formatEmotions(r.answered),
      r.intensity ?? '',
      r.free_text,
      r.rt_ms,
      r.check_passed ?? '',
      r.received_at,
      ...demo.map((d) => r.demographics[d] ?? ''),
      r.user_agent,
      r.demo_link,
      r.editor_link,
    ]
      .map(csvCell)
      .join(','),
  );
  return [head.join(','), ...lines].join('\r\n') + '\r\n';
}

// Reading an export back lives in plain JavaScript (lib/read-export.mjs), so that an analysis
// script in plain Node can import it: `import { readExport } from 'grimace-study/read-export'`.
export { parseCsv, readExport, type ReadBack } from '../../lib/read-export.mjs';

/** The per-participant table: start (the consent), finish, outcome, device, panel ids, demographics. */
export function participantsCsv(study: Study, rows: readonly (ParticipantRow & { version?: number })[]): string {
  const demo = study.demographics.map((d) => d.id);
  const params = study.panel.params;
  const head = [
    'study_version',
    'participant',
    'participant_number',
    'participant_code',
    'consented_at',
    'completed_at',
    'outcome',
    'condition',
    'answered',
    'trials',
    ...params.map((p) => `panel_${p}`),
    'viewport',
    'dpr',
    'user_agent',
    ...demo.map((d) => `demographic_${d}`),
  ];
  const iso = (d: Date | null): string => (d ? new Date(d).toISOString() : '');
  const lines = rows.map((r) =>
    [
      r.version ?? '',
      r.participant_id,
      r.participant_number,
      r.code,
      iso(r.started_at),
      iso(r.completed_at),
      r.outcome ?? '',
      r.condition ?? '',
      r.answered,
      r.trial_count,
      ...params.map((p) => r.panel[p] ?? ''),
      r.display?.viewport.join('x') ?? '',
      r.display?.dpr ?? '',
      r.client.userAgent ?? '',
      ...demo.map((d) => r.demographics[d] ?? ''),
    ]
      .map(csvCell)
      .join(','),
  );
  return [head.join(','), ...lines].join('\r\n') + '\r\n';
}
