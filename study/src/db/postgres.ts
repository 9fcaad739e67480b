// A real PostgreSQL server through node-postgres: a pool of connections, a transaction on one
// of them at a time.
import pg from 'pg';
import type { Database, Queryable } from './queryable.js';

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
  // A connection the server ends (pg_terminate_backend, a failover, an idle timeout) emits
  // `error` on its client: unheard, that would end the process. Idle ones go from the pool;
  // one in use fails its query, which the server answers with a 503; the next query connects anew.
  const ignore = (): void => {};
  pool.on('error', ignore);
  pool.on('connect', (client) => client.on('error', ignore));
  await pool.query('SELECT 1');
  return {
    kind: 'postgres',
    ...wrap(pool),
    async transaction(fn) {
      const client = await pool.connect();
      let result;
      try {
        await client.query('BEGIN');
        result = await fn(wrap(client));
        await client.query('COMMIT');
      } catch (e) {
        let broken = false;
        await client.query('ROLLBACK').catch(() => {
          broken = true;
        });
        // A client whose connection is gone is dropped, not handed to the next request.
        client.release(broken ? (e instanceof Error ? e : true) : undefined);
        throw e;
      }
      client.release();
      return result;
    },
    close: () => pool.end(),
  };
}
