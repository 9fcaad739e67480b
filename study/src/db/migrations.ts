// The schema, as numbered migrations applied in order, each once, each in its own transaction
// with the version it brings. A database a newer kit has migrated is refused, not guessed at.
import type { Database } from './queryable.js';

export interface Migration {
  readonly version: number;
  readonly name: string;
  readonly sql: string;
}

export const MIGRATIONS: readonly Migration[] = [
  {
    version: 1,
    name: 'studies, participants, answers',
    sql: `
CREATE TABLE studies (
  id serial PRIMARY KEY,
  slug text NOT NULL,
  content_hash text NOT NULL UNIQUE,  -- sha256 of the study file: one row per version of it
  source text NOT NULL,               -- the study file as it was read
  spec jsonb NOT NULL,                -- the study as the kit understood it (defaults filled in)
  software jsonb NOT NULL,            -- versions of the kit and of grimace-face
  created_at timestamptz NOT NULL DEFAULT now()
);
CREATE TABLE researcher_tokens (
  token text PRIMARY KEY,
  created_at timestamptz NOT NULL DEFAULT now()
);
CREATE TABLE participants (
  id uuid PRIMARY KEY,                -- random, the participant's only identity
  study_id integer NOT NULL REFERENCES studies(id),
  plan jsonb NOT NULL,                -- the trials in this participant's order
  trial_count integer NOT NULL,
  answered integer NOT NULL DEFAULT 0,
  demographics jsonb NOT NULL DEFAULT '{}',
  created_at timestamptz NOT NULL DEFAULT now(),
  completed_at timestamptz
);
CREATE INDEX participants_study ON participants (study_id);
CREATE TABLE answers (
  id uuid PRIMARY KEY,                -- chosen by the page: a resent answer is the same row
  participant_id uuid NOT NULL REFERENCES participants(id),
  study_id integer NOT NULL REFERENCES studies(id),
  position integer NOT NULL,
  stimulus_id text NOT NULL,
  trial jsonb NOT NULL,               -- everything shown: emotions, face, size, fade, …
  response jsonb NOT NULL,            -- { choice } | { choices } | { ratings }
  intensity integer,
  free_text text,
  rt_ms integer NOT NULL,
  check_passed boolean,               -- attention checks only
  received_at timestamptz NOT NULL DEFAULT now(),
  UNIQUE (participant_id, position)
);
CREATE INDEX answers_study ON answers (study_id, participant_id, position);
`,
  },
  {
    version: 2,
    name: "what was shown: the display of each answer, the participant's browser",
    sql: `
ALTER TABLE answers ADD COLUMN display jsonb;             -- sizes, viewport, DPR, fade played (display.ts)
ALTER TABLE participants ADD COLUMN client jsonb NOT NULL DEFAULT '{}';  -- the user agent
`,
  },
  {
    version: 3,
    name: 'panels and people: panel ids, participant codes, outcomes, the deletion log',
    sql: `
ALTER TABLE participants ADD COLUMN panel jsonb NOT NULL DEFAULT '{}';  -- the panel's URL parameters (PROLIFIC_PID, …)
ALTER TABLE participants ADD COLUMN code text;                         -- shown at the end; withdrawal by this code
CREATE UNIQUE INDEX participants_code ON participants (code);
ALTER TABLE participants ADD COLUMN outcome text;                      -- 'complete' | 'failedChecks', when completed
CREATE TABLE deletions (
  id serial PRIMARY KEY,
  code text NOT NULL,                 -- the participant code the researcher gave
  study_id integer REFERENCES studies(id),
  answers integer NOT NULL,           -- how many answers were deleted
  deleted_at timestamptz NOT NULL DEFAULT now()
);
`,
  },
  {
    version: 4,
    name: 'designs: between-subject condition and arrival index per participant',
    sql: `
ALTER TABLE participants ADD COLUMN condition text;        -- the between-subject condition, if the study has them
ALTER TABLE participants ADD COLUMN arrival integer;       -- 0, 1, … within the condition: the Latin square's row
CREATE INDEX participants_condition ON participants (study_id, condition);
`,
  },
];

/** Any constant: every kit that migrates takes the same lock, so two starting at once wait in turn. */
const LOCK = 16_2009;

/** Brings the schema up to date; returns the version it is at. */
export async function migrate(db: Database): Promise<number> {
  await db.exec(`CREATE TABLE IF NOT EXISTS schema_migrations (
  version integer PRIMARY KEY,
  name text NOT NULL,
  applied_at timestamptz NOT NULL DEFAULT now()
)`);
  const latest = MIGRATIONS[MIGRATIONS.length - 1]!.version;
  for (const m of MIGRATIONS) {
    await db.transaction(async (tx) => {
      await tx.query('SELECT pg_advisory_xact_lock($1)', [LOCK]);
      const done = await tx.query<{ version: number }>(
        'SELECT version FROM schema_migrations ORDER BY version DESC LIMIT 1',
      );
      const current = done[0]?.version ?? 0;
      if (current > latest)
        throw new Error(
          `the database is at schema version ${current}, newer than this kit knows (${latest}): use a newer kit`,
        );
      if (m.version <= current) return;
      await tx.exec(m.sql);
      await tx.query('INSERT INTO schema_migrations (version, name) VALUES ($1, $2)', [m.version, m.name]);
    });
  }
  return latest;
}
