// A study server in this process, as the tests, the bench and the screenshots start it:
// a study file, a database (PGlite in a folder or in memory, or DATABASE_URL-style URL),
// migrated and registered, on a free port.
import { openDatabase } from './db/database.js';
import type { Database } from './db/queryable.js';
import { migrate } from './db/migrations.js';
import { readStudyWithFaces } from './study/faces.js';
import { registerStudy, researcherToken, type StudyRecord } from './store.js';
import { startStudyServer, type StudyServer } from './server/app.js';
import { softwareVersions } from './version.js';

export interface RunningStudy {
  readonly server: StudyServer;
  readonly db: Database;
  readonly record: StudyRecord;
  readonly token: string;
  close(): Promise<void>;
}

export async function startStudy(
  source: string,
  db: { url?: string; dataDir?: string } = {},
  filesDir?: string,
): Promise<RunningStudy> {
  const { study, faces } = await readStudyWithFaces(source, 'study.json', filesDir);
  const database = await openDatabase(db);
  await migrate(database);
  const record = await registerStudy(database, study, source, softwareVersions());
  const token = await researcherToken(database);
  const server = await startStudyServer({ db: database, record, faces, token, ...(filesDir && { filesDir }) });
  return {
    server,
    db: database,
    record,
    token,
    async close() {
      await server.close();
      await database.close();
    },
  };
}
