// The one interface the store talks to. Two drivers implement it: PGlite (PostgreSQL compiled
// to WebAssembly, in-process, data in a folder) and node-postgres for a real server. Both run
// the same SQL; nothing above this file knows which one it has.

export interface Queryable {
  /** One statement with $1… parameters; rows as plain objects. */
  query<T = Record<string, unknown>>(sql: string, params?: readonly unknown[]): Promise<T[]>;
  /** Several statements, no parameters (migrations). */
  exec(sql: string): Promise<void>;
}

export interface Database extends Queryable {
  readonly kind: 'pglite' | 'postgres';
  /** Runs `fn` in a transaction: committed when it resolves, rolled back when it throws. */
  transaction<T>(fn: (tx: Queryable) => Promise<T>): Promise<T>;
  close(): Promise<void>;
}

export interface DatabaseOptions {
  /** A postgres:// URL: use that server. */
  readonly url?: string;
  /** Otherwise PGlite with its data in this folder (undefined: in memory, for tests). */
  readonly dataDir?: string;
}

/** Opens the database the options name; the drivers load only when used. */
export async function openDatabase(options: DatabaseOptions): Promise<Database> {
  if (options.url) {
    const { openPostgres } = await import('./postgres.js');
    return openPostgres(options.url);
  }
  const { openPglite } = await import('./pglite.js');
  return openPglite(options.dataDir);
}

/** SQLSTATE of a database error, if it has one (both drivers put it in `code`). */
export function sqlState(e: unknown): string | undefined {
  const code = (e as { code?: unknown } | null)?.code;
  return typeof code === 'string' ? code : undefined;
}
