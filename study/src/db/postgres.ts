// A real PostgreSQL server through node-postgres: a pool of connections, a transaction on one
// of them at a time.
import pg from 'pg';
import type { Database, Queryable } from './database.js';

function wrap(client: pg.Pool | pg.PoolClient): Queryable {
  return {
    async query<T>(sql: string, params: readonly unknown[] = []) {
      return (await client.query(sql, [...params])).rows as T[];
    },
    async exec(sql: string) {
      await client.query(sql);
    },
  };
}

export async function openPostgres(url: string): Promise<Database> {
  // Answers are short transactions: 20 connections overlap their round trips under load and
  // leave most of PostgreSQL's default 100 connections to others.
  const pool = new pg.Pool({ connectionString: url, max: 20 });
  // A broken idle connection must not crash the server; the next query gets a fresh one.
  pool.on('error', () => {});
  await pool.query('SELECT 1');
  return {
    kind: 'postgres',
    ...wrap(pool),
    async transaction(fn) {
      const client = await pool.connect();
      try {
        await client.query('BEGIN');
        const result = await fn(wrap(client));
        await client.query('COMMIT');
        return result;
      } catch (e) {
        await client.query('ROLLBACK').catch(() => {});
        throw e;
      } finally {
        client.release();
      }
    },
    close: () => pool.end(),
  };
}
