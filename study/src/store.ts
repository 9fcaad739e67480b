// Everything the server stores and reads, as functions over a Database. Each answer is one
// transaction that locks its participant's row, so a participant's answers arrive in order,
// once each, and an answer counts as saved only when its COMMIT has returned.
import { createHash, randomBytes, randomUUID } from 'node:crypto';
import { sqlState, type Database, type Queryable } from './db/queryable.js';
import { checkAnswerOf, passesCheck, type AnswerInput, type Response } from './study/answer.js';
import type { Demographics } from './study/demographics.js';
import { planTrials, storedTrial } from './study/trials.js';
import type { Outcome, Study, Trial } from './study/types.js';
import { Refusal } from './refusal.js';

export interface StudyRecord {
  readonly id: number;
  /** 1, 2, …: the versions of the study file with this study id, in the order first run. */
  readonly version: number;
  readonly hash: string;
  readonly study: Study;
  readonly source: string;
  readonly software: Readonly<Record<string, string>>;
  readonly createdAt: Date;
}

/** The row for this study file (made the first time this exact file is used). */
export async function registerStudy(
  db: Database,
  study: Study,
  source: string,
  software: Record<string, string>,
): Promise<StudyRecord> {
  const hash = createHash('sha256').update(source).digest('hex');
  await db.query(
    'INSERT INTO studies (slug, content_hash, source, spec, software) VALUES ($1, $2, $3, $4, $5) ON CONFLICT (content_hash) DO NOTHING',
    [study.id, hash, source, JSON.stringify(study), JSON.stringify(software)],
  );
  const [row] = await db.query<{ id: number; software: Record<string, string>; created_at: Date }>(
    'SELECT id, software, created_at FROM studies WHERE content_hash = $1',
    [hash],
  );
  const versions = await listVersions(db, study.id);
  return {
    id: row!.id,
    version: versions.find((v) => v.id === row!.id)!.version,
    hash,
    study,
    source,
    software: row!.software,
    createdAt: row!.created_at,
  };
}

/** One version of a study file (one row of studies), with its counts. */
export interface VersionRow {
  readonly id: number;
  readonly version: number;
  readonly hash: string;
  readonly created_at: Date;
  readonly participants: number;
  readonly completed: number;
  readonly answers: number;
}

/** Every version of the study with this id, oldest first. */
export async function listVersions(db: Queryable, slug: string): Promise<VersionRow[]> {
  return db.query<VersionRow>(
    `SELECT s.id, (row_number() OVER (ORDER BY s.created_at, s.id))::int AS version, s.content_hash AS hash, s.created_at,
            count(p.id)::int AS participants, count(p.completed_at)::int AS completed, coalesce(sum(p.answered), 0)::int AS answers
       FROM studies s LEFT JOIN participants p ON p.study_id = s.id
      WHERE s.slug = $1 GROUP BY s.id ORDER BY s.created_at, s.id`,
    [slug],
  );
}

/** An earlier version's record, as it was stored (what that kit understood of its file, with today's defaults for what it lacked). */
export async function storedRecord(db: Queryable, current: StudyRecord, id: number): Promise<StudyRecord | undefined> {
  if (id === current.id) return current;
  const [row] = await db.query<{
    id: number;
    slug: string;
    content_hash: string;
    source: string;
    spec: Study;
    software: Record<string, string>;
    created_at: Date;
  }>('SELECT id, slug, content_hash, source, spec, software, created_at FROM studies WHERE id = $1 AND slug = $2', [
    id,
    current.study.id,
  ]);
  if (!row) return undefined;
  const versions = await listVersions(db, row.slug);
  const spec = row.spec as Study & Record<string, unknown>;
  const study: Study = {
    ...current.study,
    ...spec,
    panel: spec.panel ?? { params: [] },
    conditions: spec.conditions ?? [],
    end: { ...current.study.end, ...spec.end, codes: spec.end?.codes ?? {} },
    stimuli: spec.stimuli.map((s) => ({
      ...s,
      face: (s.face as unknown) === 'builtin' ? { builtin: 'default' } : s.face,
      practice: s.practice ?? false,
      timing: s.timing ?? { iti: 0, fixation: 0, mask: 0 },
    })),
  };
  return {
    id: row.id,
    version: versions.find((v) => v.id === row.id)!.version,
    hash: row.content_hash,
    study,
    source: row.source,
    software: row.software,
    createdAt: row.created_at,
  };
}

/** The researcher's token: made once per database, then the same one on every start. */
export async function researcherToken(db: Database): Promise<string> {
  await db.query('INSERT INTO researcher_tokens (token) SELECT $1 WHERE NOT EXISTS (SELECT 1 FROM researcher_tokens)', [
    randomBytes(24).toString('base64url'),
  ]);
  const [row] = await db.query<{ token: string }>('SELECT token FROM researcher_tokens ORDER BY created_at LIMIT 1');
  return row!.token;
}

/** A participant as the store has it: the whole plan (stimulus ids and all: never sent to the page as it is). */
export interface ParticipantState {
  readonly id: string;
  /** The participant's code, shown at the end: the researcher deletes their data by it. */
  readonly code: string;
  readonly trials: readonly Trial[];
  readonly answered: number;
  readonly completed: boolean;
  readonly outcome: Outcome | null;
  readonly panel: Readonly<Record<string, string>>;
}

/** Letters and digits that cannot be mistaken for one another (no 0/O, 1/I/L, U). */
const CODE_LETTERS = '23456789ABCDEFGHJKMNPQRSTVWXYZ';

/** A participant code such as "K7P2-Q9XM": 30^8 ≈ 6.6 × 10^11 codes. */
export function participantCode(): string {
  const bytes = randomBytes(8);
  const chars = [...bytes].map((b) => CODE_LETTERS[b % CODE_LETTERS.length]);
  return `${chars.slice(0, 4).join('')}-${chars.slice(4).join('')}`;
}

/** What the participant's browser is, as its request said. */
export interface ClientInfo {
  readonly userAgent: string;
}

export async function createParticipant(
  db: Database,
  record: StudyRecord,
  demographics: Demographics,
  client: ClientInfo = { userAgent: '' },
  panel: Readonly<Record<string, string>> = {},
): Promise<ParticipantState> {
  const id = randomUUID();
  const conditions = record.study.conditions;
  // Only a design that depends on who came before (conditions, a Latin square) needs the count under a lock.
  const counted = conditions.length > 0 || record.study.order.counterbalance === 'latin';
  for (let attempt = 0; ; attempt++) {
    const code = participantCode();
    try {
      if (!counted) {
        const trials = planTrials(record.study, id);
        await db.query(
          'INSERT INTO participants (id, study_id, plan, trial_count, demographics, client, panel, code) VALUES ($1, $2, $3, $4, $5, $6, $7, $8)',
          [
            id,
            record.id,
            JSON.stringify(trials),
            trials.length,
            JSON.stringify(demographics),
            JSON.stringify(client),
            JSON.stringify(panel),
            code,
          ],
        );
        return { id, code, trials, answered: 0, completed: false, outcome: null, panel };
      }
      return await db.transaction(async (tx) => {
        // One arrival at a time per study: the counts below are then exact, however many arrive at once.
        await tx.query('SELECT pg_advisory_xact_lock($1, $2)', [ASSIGN_LOCK, record.id]);
        const rows = await tx.query<{ condition: string | null; n: number }>(
          'SELECT condition, count(*)::int AS n FROM participants WHERE study_id = $1 GROUP BY condition',
          [record.id],
        );
        const count = (c: string | null): number => rows.find((r) => r.condition === c)?.n ?? 0;
        // Balanced: the condition with the fewest participants so far (the first of those).
        const condition = conditions.length
          ? conditions.reduce((best, c) => (count(c) < count(best) ? c : best))
          : null;
        const arrival = count(condition);
        const trials = planTrials(record.study, id, { ...(condition !== null && { condition }), index: arrival });
        await tx.query(
          'INSERT INTO participants (id, study_id, plan, trial_count, demographics, client, panel, code, condition, arrival) VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10)',
          [
            id,
            record.id,
            JSON.stringify(trials),
            trials.length,
            JSON.stringify(demographics),
            JSON.stringify(client),
            JSON.stringify(panel),
            code,
            condition,
            arrival,
          ],
        );
        return { id, code, trials, answered: 0, completed: false, outcome: null, panel };
      });
    } catch (e) {
      if (sqlState(e) !== '23505' || attempt > 3) throw e; // a code taken already: draw another
    }
  }
}

/** The advisory lock's first key for assigning conditions (the second is the study's id). */
const ASSIGN_LOCK = 2009;

/** JSON with object keys sorted: jsonb gives keys back in its own order, not the sender's. */
function canonical(x: unknown): string {
  if (Array.isArray(x)) return `[${x.map(canonical).join(',')}]`;
  if (x && typeof x === 'object')
    return `{${Object.keys(x)
      .sort()
      .map((k) => `${JSON.stringify(k)}:${canonical((x as Record<string, unknown>)[k])}`)
      .join(',')}}`;
  return JSON.stringify(x);
}

const same = (a: unknown, b: unknown): boolean => canonical(a) === canonical(b);

/**
 * Stores one answer. Resolves 'stored' after the commit, or 'duplicate' when this exact answer
 * (same id, same content) is stored already: a page resending after a lost response. Throws a
 * Refusal for an unknown participant (404), an answer out of turn or a reused id (409), or a
 * stimulus that is not the trial's (400).
 */
export async function getParticipant(
  db: Database,
  record: StudyRecord,
  id: string,
): Promise<ParticipantState | undefined> {
  const [row] = await db.query<{
    plan: Trial[];
    answered: number;
    completed_at: Date | null;
    code: string;
    outcome: Outcome | null;
    panel: Record<string, string>;
  }>('SELECT plan, answered, completed_at, code, outcome, panel FROM participants WHERE id = $1 AND study_id = $2', [
    id,
    record.id,
  ]);
  return (
    row && {
      id,
      code: row.code,
      trials: row.plan.map(storedTrial),
      answered: row.answered,
      completed: row.completed_at !== null,
      outcome: row.outcome,
      panel: row.panel,
    }
  );
}

/** What saving an answer did, and whether the participant has now answered every trial. */
export interface Saved {
  readonly outcome: 'stored' | 'duplicate';
  readonly completed: boolean;
}

/** How a participation that has answered everything ended: too many failed checks, or complete. */
async function finish(tx: Queryable, record: StudyRecord, participantId: string): Promise<void> {
  const [f] = await tx.query<{ n: number }>(
    'SELECT count(*)::int AS n FROM answers WHERE participant_id = $1 AND check_passed = false',
    [participantId],
  );
  const outcome: Outcome = f!.n > record.study.end.allowedFailedChecks ? 'failedChecks' : 'complete';
  await tx.query('UPDATE participants SET outcome = $2 WHERE id = $1', [participantId, outcome]);
}

export async function saveAnswer(db: Database, record: StudyRecord, a: AnswerInput): Promise<Saved> {
  try {
    return await db.transaction(async (tx) => {
      // Only this answer's trial of the plan: the whole plan is tens of kilobytes of JSON.
      const [p] = await tx.query<{
        trial: Trial | null;
        answered: number;
        trial_count: number;
        completed_at: Date | null;
      }>(
        'SELECT plan -> $3::int AS trial, answered, trial_count, completed_at FROM participants WHERE id = $1 AND study_id = $2 FOR UPDATE',
        [a.participantId, record.id, a.position],
      );
      if (!p) throw new Refusal(404, 'unknown participant');
      const [prior] = await tx.query<{
        participant_id: string;
        position: number;
        trial: Trial;
        response: Response;
        intensity: number | null;
        free_text: string | null;
        rt_ms: number;
        display: unknown;
      }>(
        'SELECT participant_id, position, trial, response, intensity, free_text, rt_ms, display FROM answers WHERE id = $1',
        [a.answerId],
      );
      if (prior) {
        const again =
          prior.participant_id === a.participantId &&
          prior.position === a.position &&
          storedTrial(prior.trial).token === a.token &&
          same(prior.response, a.response) &&
          prior.intensity === (a.intensity ?? null) &&
          prior.free_text === (a.text ?? null) &&
          prior.rt_ms === a.rtMs &&
          same(prior.display, a.display);
        if (again) return { outcome: 'duplicate', completed: p.completed_at !== null };
        throw new Refusal(409, 'this answerId is already used by another answer');
      }
      if (a.position >= p.trial_count)
        throw new Refusal(404, `unknown trial: this participant has ${p.trial_count} trials`);
      if (a.position < p.answered)
        throw new Refusal(409, `trial ${a.position} is already answered (answers cannot be changed)`);
      if (a.position > p.answered) throw new Refusal(409, `trial ${p.answered} comes first`);
      const trial = storedTrial(p.trial!);
      if (trial.token !== a.token) throw new Refusal(400, `this is not trial ${a.position}'s token`);
      const check = checkAnswerOf(record.study, trial);
      await tx.query(
        `INSERT INTO answers (id, participant_id, study_id, position, stimulus_id, trial, response, intensity, free_text, rt_ms, check_passed, display)
         VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12)`,
        [
          a.answerId,
          a.participantId,
          record.id,
          a.position,
          trial.stimulusId,
          JSON.stringify(trial),
          JSON.stringify(a.response),
          a.intensity ?? null,
          a.text ?? null,
          a.rtMs,
          check === undefined ? null : passesCheck(a.response, check),
          JSON.stringify(a.display),
        ],
      );
      await tx.query(
        `UPDATE participants SET answered = answered + 1,
           completed_at = CASE WHEN answered + 1 = trial_count THEN now() ELSE completed_at END WHERE id = $1`,
        [a.participantId],
      );
      const completed = a.position + 1 === p.trial_count;
      if (completed) await finish(tx, record, a.participantId);
      return { outcome: 'stored', completed };
    });
  } catch (e) {
    // Two requests racing with one answerId for different participants: the key decides.
    if (sqlState(e) === '23505') throw new Refusal(409, 'this answerId is already used by another answer');
    throw e;
  }
}

/** One stored answer, joined with its participant: what the export is made of. */
export interface AnswerRow {
  readonly answer_id: string;
  readonly participant_id: string;
  readonly participant_number: number;
  readonly position: number;
  readonly stimulus_id: string;
  readonly trial: Trial;
  readonly response: Response;
  readonly intensity: number | null;
  readonly free_text: string | null;
  readonly rt_ms: number;
  readonly check_passed: boolean | null;
  readonly received_at: Date;
  readonly display: import('./study/display.js').Display | null;
  readonly demographics: Demographics;
  readonly client: ClientInfo;
  readonly condition: string | null;
}

export async function listAnswers(db: Database, record: StudyRecord): Promise<AnswerRow[]> {
  // participant_number: the order participants started in, 1…, stable for a given data set.
  return db.query<AnswerRow>(
    `SELECT a.id AS answer_id, a.participant_id, n.number AS participant_number, a.position, a.stimulus_id, a.trial, a.response,
            a.intensity, a.free_text, a.rt_ms, a.check_passed, a.received_at, a.display, p.demographics, p.client, p.condition
       FROM answers a
       JOIN participants p ON p.id = a.participant_id
       JOIN (SELECT id, (row_number() OVER (ORDER BY created_at, id))::int AS number FROM participants WHERE study_id = $1) n ON n.id = a.participant_id
      WHERE a.study_id = $1
      ORDER BY n.number, a.position`,
    [record.id],
  );
}

export interface Counts {
  readonly participants: number;
  readonly completed: number;
  readonly answers: number;
}

export async function counts(db: Database, record: StudyRecord): Promise<Counts> {
  const [row] = await db.query<Counts>(
    `SELECT count(*)::int AS participants, count(completed_at)::int AS completed, coalesce(sum(answered), 0)::int AS answers
       FROM participants WHERE study_id = $1`,
    [record.id],
  );
  return row!;
}

/** One participant's row for the researcher: when, on what, in which condition, how it ended. */
export interface ParticipantRow {
  readonly participant_id: string;
  readonly participant_number: number;
  readonly code: string;
  readonly started_at: Date;
  readonly completed_at: Date | null;
  readonly outcome: Outcome | null;
  readonly condition: string | null;
  readonly answered: number;
  readonly trial_count: number;
  readonly panel: Record<string, string>;
  readonly client: ClientInfo;
  readonly demographics: Demographics;
  /** The display of the first answer (viewport, DPR), if any. */
  readonly display: import('./study/display.js').Display | null;
}

export async function listParticipants(db: Database, record: StudyRecord): Promise<ParticipantRow[]> {
  return db.query<ParticipantRow>(
    `SELECT p.id AS participant_id, (row_number() OVER (ORDER BY p.created_at, p.id))::int AS participant_number, p.code, p.created_at AS started_at,
            p.completed_at, p.outcome, p.condition, p.answered, p.trial_count, p.panel, p.client, p.demographics,
            (SELECT a.display FROM answers a WHERE a.participant_id = p.id ORDER BY a.position LIMIT 1) AS display
       FROM participants p WHERE p.study_id = $1 ORDER BY p.created_at, p.id`,
    [record.id],
  );
}

/**
 * Deletes one participant's data (their answers and their row) by the code they were shown,
 * and logs the deletion (the code, the study, how many answers, when). Undefined: no such code.
 */
export async function deleteParticipant(db: Database, code: string): Promise<{ answers: number } | undefined> {
  return db.transaction(async (tx) => {
    const [p] = await tx.query<{ id: string; study_id: number }>(
      'SELECT id, study_id FROM participants WHERE code = $1 FOR UPDATE',
      [code],
    );
    if (!p) return undefined;
    const gone = await tx.query('DELETE FROM answers WHERE participant_id = $1 RETURNING 1', [p.id]);
    await tx.query('DELETE FROM participants WHERE id = $1', [p.id]);
    await tx.query('INSERT INTO deletions (code, study_id, answers) VALUES ($1, $2, $3)', [
      code,
      p.study_id,
      gone.length,
    ]);
    return { answers: gone.length };
  });
}

export interface DeletionRow {
  readonly code: string;
  readonly answers: number;
  readonly deleted_at: Date;
}

export async function listDeletions(db: Database): Promise<DeletionRow[]> {
  return db.query<DeletionRow>('SELECT code, answers, deleted_at FROM deletions ORDER BY deleted_at, id');
}
