// `npm run study:copy -- --data DIR --to postgres://…`: copies a PGlite study folder into a
// PostgreSQL database (see src/db/copy.ts), then prints what it copied.
import { resolve } from 'node:path';
import { openDatabase } from './db/database.js';
import { migrate } from './db/migrations.js';
import { copyDatabase } from './db/copy.js';

const USAGE = 'usage: npm run study:copy -- --data DIR --to postgres://user@host:port/db';

async function main(argv: readonly string[]): Promise<void> {
  const get = (name: string): string | undefined => {
    const i = argv.indexOf(name);
    return i >= 0 ? argv[i + 1] : undefined;
  };
  const data = get('--data');
  const to = get('--to') ?? process.env.DATABASE_URL;
  if (!data || !to) throw new Error(USAGE);
  const from = await openDatabase({ dataDir: resolve(process.env.INIT_CWD ?? process.cwd(), data) });
  const target = await openDatabase({ url: to });
  try {
    await migrate(from);
    const copied = await copyDatabase(from, target);
    console.log(
      `copied ${Object.entries(copied)
        .map(([t, n]) => `${n} ${t}`)
        .join(', ')}; start the study with DATABASE_URL set to the target`,
    );
  } finally {
    await from.close();
    await target.close();
  }
}

main(process.argv.slice(2)).catch((e: unknown) => {
  console.error(e instanceof Error ? e.message : e);
  process.exit(1);
});
