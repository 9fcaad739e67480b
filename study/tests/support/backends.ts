// The two databases every server test runs against: PGlite (in a temporary folder) and a
// real PostgreSQL server (a cluster of its own, one database per use). The PostgreSQL side
// is skipped, saying why, only when its binaries are not installed.
import { createHash } from 'node:crypto';
import { cpSync, existsSync, mkdtempSync, readFileSync, renameSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openPglite } from '../../src/db/pglite.js';
import { migrate, MIGRATIONS } from '../../src/db/migrations.js';
import { REPO_DIR } from '../../src/paths.js';
import { pgUnavailable, startCluster, type PgCluster } from './pg-cluster.js';

/**
 * A migrated, empty PGlite data folder, made once per PGlite version and schema and shared by
 * the test files: each test copies it (~0.1 s) rather than running PGlite's initdb (2–5 s).
 */
async function pgliteTemplate(): Promise<string> {
  let version = 'unknown';
  try {
    version = (
      JSON.parse(readFileSync(join(REPO_DIR, 'node_modules/@electric-sql/pglite/package.json'), 'utf8')) as {
        version: string;
      }
    ).version;
  } catch {
    // another layout of node_modules: the key is only less precise
  }
  const key = createHash('sha256').update(version).update(JSON.stringify(MIGRATIONS)).digest('hex').slice(0, 16);
  const dir = join(tmpdir(), `grimace-study-pglite-${key}`);
  if (existsSync(join(dir, 'PG_VERSION'))) return dir;
  const tmp = mkdtempSync(`${dir}-making-`);
  const db = await openPglite(tmp);
  await migrate(db);
  await db.close();
  try {
    renameSync(tmp, dir);
  } catch {
    rmSync(tmp, { recursive: true, force: true }); // another test file made it first
  }
  return dir;
}

export interface Backend {
  readonly name: 'pglite' | 'postgres';
  /** Why it cannot run here (then its tests are skipped), or undefined. */
  readonly unavailable: string | undefined;
  /** A fresh, empty database: its options for openDatabase, and the env for the CLI. */
  fresh(): Promise<{ options: { url?: string; dataDir?: string }; env: Record<string, string>; dataArgs: string[] }>;
  /** Stops what was started. */
  dispose(): Promise<void>;
}

export function pgliteBackend(): Backend {
  const dirs: string[] = [];
  return {
    name: 'pglite',
    unavailable: undefined,
    async fresh() {
      const template = await pgliteTemplate();
      const dir = mkdtempSync(join(tmpdir(), 'study-pglite-'));
      dirs.push(dir);
      cpSync(template, dir, { recursive: true });
      return { options: { dataDir: dir }, env: {}, dataArgs: ['--data', dir] };
    },
    async dispose() {
      for (const d of dirs) rmSync(d, { recursive: true, force: true });
    },
  };
}

export function postgresBackend(): Backend {
  let cluster: PgCluster | undefined;
  let n = 0;
  const unavailable = pgUnavailable();
  if (unavailable) console.warn(`PostgreSQL tests skipped: ${unavailable}`);
  return {
    name: 'postgres',
    unavailable,
    async fresh() {
      cluster ??= await startCluster();
      const url = cluster.createDatabase(`t${process.pid}_${++n}`);
      return { options: { url }, env: { DATABASE_URL: url }, dataArgs: [] };
    },
    async dispose() {
      cluster?.stop();
    },
  };
}

export const backends = (): Backend[] => [pgliteBackend(), postgresBackend()];
