// `npm run study -- --study FILE [--data DIR] [--port N] [--demo-url URL]`: reads the study
// file, opens the database (PGlite in DIR, or the PostgreSQL server DATABASE_URL names),
// migrates it, and serves the pages, printing the participant and researcher links.
import { isAbsolute, join, resolve, dirname } from 'node:path';
import { openDatabase } from './db/database.js';
import type { Database } from './db/queryable.js';
import { migrate } from './db/migrations.js';
import { readFileSync } from 'node:fs';
import { StudyFileError } from './study/read.js';
import { readStudyWithFaces } from './study/faces.js';
import { listVersions, registerStudy, researcherToken } from './store.js';
import { startStudyServer } from './server/app.js';
import { softwareVersions } from './version.js';
import { STUDY_DIR } from './paths.js';

interface Args {
  study?: string;
  data?: string;
  port?: number;
  demoUrl?: string;
}

const USAGE =
  'usage: npm run study -- --study FILE [--data DIR] [--port N] [--demo-url URL]   (DATABASE_URL=postgres://… uses that server)';

function parseArgs(argv: readonly string[]): Args {
  const args: Args = {};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    const value = (): string => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${a} needs a value\n${USAGE}`);
      return v;
    };
    if (a === '--study') args.study = value();
    else if (a === '--data') args.data = value();
    else if (a === '--port') args.port = Number(value());
    else if (a === '--demo-url') args.demoUrl = value();
    else if (a === '--help' || a === '-h') {
      console.log(USAGE);
      process.exit(0);
    } else throw new Error(`unknown argument ${a}\n${USAGE}`);
  }
  return args;
}

export async function main(argv = process.argv.slice(2)): Promise<void> {
  const args = parseArgs(argv);
  if (!args.study) throw new Error(`--study FILE is required\n${USAGE}`);
  // npm runs scripts from the package root; paths on the command line are the caller's.
  const cwd = process.env.INIT_CWD ?? process.cwd();
  const file = isAbsolute(args.study) ? args.study : resolve(cwd, args.study);
  let source: string;
  try {
    source = readFileSync(file, 'utf8');
  } catch (e) {
    throw new StudyFileError([
      { file, line: 0, column: 0, path: '', message: `cannot read the study file: ${(e as Error).message}` },
    ]);
  }
  // Every face is loaded and checked now: a study that would show another face than it records does not start.
  const { study, faces } = await readStudyWithFaces(source, file, dirname(file));
  const url = process.env.DATABASE_URL || undefined;
  const dataDir = args.data ? resolve(cwd, args.data) : join(STUDY_DIR, 'data', study.id);
  const port = args.port ?? (process.env.PORT ? Number(process.env.PORT) : 8090);
  if (!Number.isInteger(port) || port < 0 || port > 65535) throw new Error(`bad port ${port}`);

  const db: Database = await openDatabase(url ? { url } : { dataDir });
  await migrate(db);
  const record = await registerStudy(db, study, source, softwareVersions());
  const token = await researcherToken(db);
  const server = await startStudyServer({
    db,
    record,
    faces,
    token,
    port,
    filesDir: dirname(file),
    ...(args.demoUrl && { demoUrl: args.demoUrl }),
  });

  console.log(`study "${study.title}" (${study.id}, version ${record.version}, ${record.hash.slice(0, 12)})`);
  const versions = await listVersions(db, study.id);
  if (versions.length > 1) {
    const others = versions.filter((v) => v.id !== record.id);
    const isNew = versions[versions.length - 1]!.id === record.id && record.createdAt.getTime() > Date.now() - 60_000;
    console.log(
      `${isNew ? 'the study file has changed: this is a new version' : 'an earlier version of the study file'} (version ${record.version} of ${versions.length}).` +
        ` The other versions keep their data (${others.map((v) => `version ${v.version}: ${v.participants} participants`).join(', ')}): the researcher page shows each version or all of them.`,
    );
  }
  console.log(`data: ${url ? 'PostgreSQL at DATABASE_URL' : dataDir}`);
  console.log(`participant link: ${server.url}/`);
  console.log(`researcher link:  ${server.url}/researcher#token=${token}`);
  console.log('ready');

  const stop = async (): Promise<void> => {
    await server.close();
    await db.close();
    process.exit(0);
  };
  process.once('SIGINT', () => void stop());
  process.once('SIGTERM', () => void stop());
  // Killing npm does not pass on to this process (npm run study execs it): when the process that
  // started it is gone, stop too, rather than keep the port.
  const parent = process.ppid;
  setInterval(() => {
    if (process.ppid !== parent) void stop();
  }, 1000).unref();
}

main().catch((e: unknown) => {
  console.error(
    e instanceof StudyFileError ? `the study file has problems:\n${e.message}` : e instanceof Error ? e.message : e,
  );
  process.exit(1);
});
