// A throwaway PostgreSQL cluster for the tests: initdb into a temporary folder, pg_ctl start
// on a free port (loopback only, trust auth, no Unix socket in shared places), and stop +
// delete afterwards. Debian keeps the binaries in /usr/lib/postgresql/<version>/bin; PG_BIN
// points elsewhere. PostgreSQL refuses to run as root, so as root the binaries run as the
// `postgres` user that Debian's package creates.
import { execFileSync, spawnSync } from 'node:child_process';
import { chownSync, existsSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { freePort } from '../../src/bench/cli-server.js';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export function findPgBin(): string | undefined {
  const candidates = process.env.PG_BIN ? [process.env.PG_BIN] : [];
  const root = '/usr/lib/postgresql';
  if (existsSync(root)) {
    for (const v of readdirSync(root).sort((a, b) => Number(b) - Number(a))) candidates.push(join(root, v, 'bin'));
  }
  return candidates.find((d) => existsSync(join(d, 'initdb')) && existsSync(join(d, 'pg_ctl')));
}

/** Why the PostgreSQL tests cannot run here, or undefined when they can. */
export function pgUnavailable(): string | undefined {
  if (!findPgBin())
    return 'PostgreSQL binaries (initdb, pg_ctl) not found in /usr/lib/postgresql/*/bin: apt-get install postgresql (or set PG_BIN)';
  if (process.getuid?.() === 0 && spawnSync('id', ['-u', 'postgres']).status !== 0)
    return 'running as root and there is no "postgres" user to run PostgreSQL as';
  return undefined;
}

export interface PgCluster {
  readonly url: string;
  /** A fresh database in the cluster; its URL. */
  createDatabase(name: string): string;
  stop(): void;
}

export async function startCluster(): Promise<PgCluster> {
  const bin = findPgBin();
  if (!bin) throw new Error(pgUnavailable());
  const dir = mkdtempSync(join(tmpdir(), 'study-pg-'));
  const data = join(dir, 'data');
  const asRoot = process.getuid?.() === 0;
  if (asRoot) {
    const uid = Number(execFileSync('id', ['-u', 'postgres']).toString());
    const gid = Number(execFileSync('id', ['-g', 'postgres']).toString());
    chownSync(dir, uid, gid);
  }
  const run = (cmd: string, args: string[]): void => {
    const [file, argv] = asRoot
      ? ['setpriv', ['--reuid=postgres', '--regid=postgres', '--init-groups', join(bin, cmd), ...args]]
      : [join(bin, cmd), args];
    const r = spawnSync(file, argv, { encoding: 'utf8', cwd: dir });
    if (r.status !== 0) throw new Error(`${cmd} failed (${r.status}): ${r.stderr || r.stdout}`);
  };
  run('initdb', ['-D', data, '-U', 'study', '--auth=trust', '--no-sync', '-E', 'UTF8', '--locale=C']);
  // A free port, as the system gives one: another test file starting at the same moment may
  // take it before this cluster binds it, so a start that fails is tried again on another.
  let port = 0;
  for (let attempt = 1; ; attempt++) {
    port = await freePort();
    try {
      // fsync stays on: the crash test checks what PostgreSQL promises after a commit.
      run('pg_ctl', [
        '-D',
        data,
        '-l',
        join(dir, 'log'),
        '-w',
        '-t',
        '120',
        '-o',
        `-p ${port} -k ${dir} -c listen_addresses=127.0.0.1 -c max_connections=100`,
        'start',
      ]);
      break;
    } catch (e) {
      if (attempt === 3) throw e;
    }
  }
  const base = `postgres://study@127.0.0.1:${port}`;
  let stopped = false;
  // A test process that ends without stopping it must not leave a server running.
  process.once('exit', () => {
    try {
      cluster.stop();
    } catch {
      // already gone
    }
  });
  const cluster: PgCluster = {
    url: `${base}/postgres`,
    createDatabase(name) {
      const psql = join(bin, 'psql');
      const r = spawnSync(
        psql,
        [
          '-h',
          '127.0.0.1',
          '-p',
          String(port),
          '-U',
          'study',
          '-d',
          'postgres',
          '-v',
          'ON_ERROR_STOP=1',
          '-c',
          `CREATE DATABASE "${name}"`,
        ],
        { encoding: 'utf8' },
      );
      if (r.status !== 0) throw new Error(`CREATE DATABASE failed: ${r.stderr}`);
      return `${base}/${name}`;
    },
    stop() {
      if (stopped) return;
      stopped = true;
      try {
        run('pg_ctl', ['-D', data, '-m', 'immediate', '-w', 'stop']);
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
    },
  };
  return cluster;
}
