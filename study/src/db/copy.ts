// Moving a study's data from one database to another (PGlite folder → PostgreSQL server):
// the target is migrated, then every table is copied row by row in one transaction, so a
// failed copy leaves the target as it was. Rows already there (same keys) are kept, so
// running it twice copies nothing twice.
import type { Database } from './queryable.js';
import { migrate } from './migrations.js';

/** Tables in the order their foreign keys need, with their key column(s). */
const TABLES: readonly [string, string][] = [
  ['studies', 'id'],
  ['researcher_tokens', 'token'],
  ['participants', 'id'],
  ['answers', 'id'],
  ['deletions', 'id'],
];

const JSON_COLUMNS = new Set([
  'spec',
  'software',
  'plan',
  'demographics',
  'trial',
  'response',
  'display',
  'client',
  'panel',
]);

export async function copyDatabase(from: Database, to: Database): Promise<Record<string, number>> {
  await migrate(to);
  const copied: Record<string, number> = {};
  await to.transaction(async (tx) => {
    for (const [table, key] of TABLES) {
      const rows = await from.query(`SELECT * FROM ${table} ORDER BY ${key}`);
      let n = 0;
      for (const row of rows) {
        const cols = Object.keys(row);
        const values = cols.map((c) => (JSON_COLUMNS.has(c) && row[c] !== null ? JSON.stringify(row[c]) : row[c]));
        const placeholders = cols.map((_, i) => `$${i + 1}`).join(', ');
        const done = await tx.query(
          `INSERT INTO ${table} (${cols.join(', ')}) VALUES (${placeholders}) ON CONFLICT DO NOTHING RETURNING 1`,
          values,
        );
        n += done.length;
      }
      copied[table] = n;
    }
    // studies.id is a serial: the next new study must not take a copied id.
    for (const table of ['studies', 'deletions']) {
      await tx.query(
        `SELECT setval(pg_get_serial_sequence('${table}', 'id'), GREATEST((SELECT max(id) FROM ${table}), 1))`,
      );
    }
  });
  return copied;
}
