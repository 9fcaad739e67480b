// Moving to a PostgreSQL server: a PGlite folder's study, participants and answers copied into
// a fresh PostgreSQL database read back the same, and a second copy adds nothing.
import { afterAll, describe, expect, it } from 'vitest';
import { openDatabase } from '../src/db/database.js';
import { copyDatabase } from '../src/db/copy.js';
import { simulateCrowd } from '../src/bench/simulate.js';
import { listAnswers, registerStudy, researcherToken } from '../src/store.js';
import { readStudy } from '../src/study/read.js';
import { startStudy } from '../src/testing.js';
import { softwareVersions } from '../src/version.js';
import { pgliteBackend, postgresBackend } from './support/backends.js';
import { EXAMPLE } from './support/studies.js';

const pglite = pgliteBackend();
const postgres = postgresBackend();
afterAll(async () => {
  await pglite.dispose();
  await postgres.dispose();
});

describe.skipIf(postgres.unavailable !== undefined)('copying a PGlite folder to PostgreSQL', () => {
  it('keeps every row, the token and the study version', async () => {
    const { options: from } = await pglite.fresh();
    const run = await startStudy(EXAMPLE, from);
    await simulateCrowd(run.server.url, 4, 6, 11);
    const token = run.token;
    await run.close();

    const source = await openDatabase(from);
    const target = await openDatabase((await postgres.fresh()).options);
    try {
      expect(await copyDatabase(source, target)).toEqual({
        studies: 1,
        researcher_tokens: 1,
        participants: 4,
        answers: 24,
        deletions: 0,
      });
      expect(await copyDatabase(source, target)).toEqual({
        studies: 0,
        researcher_tokens: 0,
        participants: 0,
        answers: 0,
        deletions: 0,
      });
      const study = readStudy(EXAMPLE);
      const a = await registerStudy(source, study, EXAMPLE, softwareVersions());
      const b = await registerStudy(target, study, EXAMPLE, softwareVersions());
      expect(b.id).toBe(a.id);
      expect(await researcherToken(target)).toBe(token);
      expect(await listAnswers(target, b)).toEqual(await listAnswers(source, a));
      // A new study version after the copy gets a fresh id, not a copied one.
      const next = await registerStudy(target, study, `${EXAMPLE} `, softwareVersions());
      expect(next.id).toBeGreaterThan(b.id);
    } finally {
      await source.close();
      await target.close();
    }
  });
});
