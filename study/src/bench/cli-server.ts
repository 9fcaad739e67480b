// The study server as a separate process, started the way a researcher starts it
// (bin/study.mjs): so a test can SIGKILL it, and so the load run's simulated participants do
// not share the server's thread (PGlite runs in it).
import { spawn, type ChildProcess } from 'node:child_process';
import { createServer } from 'node:net';
import { join } from 'node:path';
import { STUDY_DIR } from '../paths.js';

export async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address() as { port: number };
      s.close(() => resolve(port));
    });
  });
}

export interface CliServer {
  readonly proc: ChildProcess;
  readonly url: string;
  readonly token: string;
  readonly output: () => string;
}

export async function startCli(
  studyFile: string,
  dataArgs: readonly string[],
  env: Record<string, string>,
  port?: number,
): Promise<CliServer> {
  const p = port ?? (await freePort());
  const proc = spawn(
    process.execPath,
    [join(STUDY_DIR, 'bin/study.mjs'), '--study', studyFile, '--port', String(p), ...dataArgs],
    {
      env: { ...process.env, ...env, INIT_CWD: STUDY_DIR },
      stdio: ['ignore', 'pipe', 'pipe'],
    },
  );
  let out = '';
  proc.stdout!.on('data', (d: Buffer) => (out += d.toString()));
  proc.stderr!.on('data', (d: Buffer) => (out += d.toString()));
  await new Promise<void>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the study server did not start in 120 s:\n${out}`)), 120_000);
    const check = (): void => {
      if (/^ready$/m.test(out)) {
        clearTimeout(timer);
        resolve();
      }
    };
    proc.stdout!.on('data', check);
    proc.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`the study server exited (${code}):\n${out}`));
    });
  });
  const token = /researcher link: +\S+#token=(\S+)/.exec(out)![1]!;
  return { proc, url: `http://127.0.0.1:${p}`, token, output: () => out };
}

/** The ids of the answers the server has stored (from its JSON export). */
export async function storedAnswerIds(server: CliServer): Promise<string[]> {
  const res = await fetch(`${server.url}/api/researcher/export.json`, {
    headers: { Authorization: `Bearer ${server.token}` },
  });
  if (!res.ok) throw new Error(`export: HTTP ${res.status}`);
  return ((await res.json()) as { answers: { answer_id: string }[] }).answers.map((a) => a.answer_id);
}

export function kill(server: CliServer, signal: NodeJS.Signals = 'SIGKILL'): Promise<void> {
  return new Promise((resolve) => {
    if (server.proc.exitCode !== null || server.proc.signalCode !== null) return resolve();
    server.proc.once('exit', () => resolve());
    server.proc.kill(signal);
  });
}
