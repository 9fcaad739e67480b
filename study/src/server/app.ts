// The study's HTTP server: the two pages, the library's files, and a JSON API. Every refusal
// is a 4xx with a message (Refusal); an answer is acknowledged (201) only after its commit.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type IncomingMessage, type ServerResponse } from 'node:http';
import { createHash, timingSafeEqual } from 'node:crypto';
import { extname, join, normalize, sep } from 'node:path';
import type { AddressInfo } from 'node:net';
import { sqlState, type Database } from '../db/queryable.js';
import { Refusal } from '../refusal.js';
import { checkAnswerBody, isUuid } from '../study/answer.js';
import { checkDemographics } from '../study/demographics.js';
import {
  counts,
  createParticipant,
  deleteParticipant,
  getParticipant,
  listAnswers,
  listDeletions,
  listParticipants,
  listVersions,
  storedRecord,
  saveAnswer,
  type ParticipantState,
  type StudyRecord,
} from '../store.js';
import { checkPanel, redirectUrl } from '../study/panel.js';
import { faceKey, trialValues, type StudyFaces } from '../study/faces.js';
import { exportRows, participantsCsv, toCsv } from '../analysis/export.js';
import { summarise } from '../analysis/summary.js';
import { linkBases, stimulusLinks, type LinkBases } from '../analysis/links.js';
import { REPO_DIR } from '../paths.js';
import { buildAssets, type Asset } from './assets.js';
import { readJson, send, sendJson } from './http.js';
import type { Study } from '../study/types.js';

export interface ServerOptions {
  readonly db: Database;
  readonly record: StudyRecord;
  /** Every face the study uses, loaded and checked (faces.ts's readStudyWithFaces). */
  readonly faces: StudyFaces;
  readonly token: string;
  readonly port?: number;
  readonly host?: string;
  /** The study file's folder: its .xml and .svg files are served under /files/ (custom faces). */
  readonly filesDir?: string;
  /** Where the demo runs, for the researcher's links (default http://127.0.0.1:8080/). */
  readonly demoUrl?: string;
}

export interface StudyServer {
  readonly url: string;
  readonly port: number;
  close(): Promise<void>;
}

const FILE_TYPES: Record<string, string> = {
  '.js': 'text/javascript; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json; charset=utf-8',
};

/** A file under `dir` (never outside it) with one of `types`, or undefined. */
function fileUnder(dir: string, rel: string, types: readonly string[]): string | undefined {
  const file = normalize(join(dir, rel));
  if (!file.startsWith(dir + sep) || !types.includes(extname(file))) return undefined;
  return existsSync(file) && statSync(file).isFile() ? file : undefined;
}

/**
 * What participants may know about the study: not its stimuli, seed, check answers or
 * completion code (that comes with the last answer's acknowledgement).
 */
function publicStudy(record: StudyRecord) {
  const s: Study = record.study;
  return {
    hash: record.hash,
    title: s.title,
    description: s.description,
    consent: s.consent,
    panel: s.panel,
    demographics: s.demographics,
    question: s.question,
    ...(s.intensity && { intensity: s.intensity }),
    ...(s.freeText && { freeText: s.freeText }),
    end: { text: s.end.text, redirectText: s.end.redirectText },
    lang: s.lang,
    texts: s.texts,
  };
}

/**
 * A participant's trials as the page gets them: an opaque token, the face to load, and what
 * to show as numbers in that face's channel order. No stimulus id, emotion name or intensity.
 */
function publicParticipant(record: StudyRecord, faces: StudyFaces, state: ParticipantState) {
  return {
    id: state.id,
    answered: state.answered,
    completed: state.completed,
    ...(state.completed && completion(record, state)),
    trials: state.trials.map((t) => ({
      position: t.position,
      token: t.token,
      face:
        'builtin' in t.face
          ? { builtin: t.face.builtin }
          : 'identity' in t.face
            ? { identity: t.face.identity }
            : { facedata: t.face.facedata.map((u) => `/files/${u}`) },
      values: trialValues(faces.get(faceKey(t.face))!, t),
      exaggeration: t.exaggeration,
      size: t.size,
      fade: t.fade,
      timing: t.timing ?? { iti: 0, fixation: 0, mask: 0 },
      ...(t.prompt !== undefined && { prompt: t.prompt }),
      ...(t.practice && { practice: true }),
    })),
  };
}

/** What a participant who has answered every trial is given: their code, the outcome's completion code, the redirect. */
function completion(record: StudyRecord, state: ParticipantState) {
  const outcome = state.outcome ?? 'complete';
  const code = record.study.end.codes[outcome];
  const redirect = redirectUrl(record.study, outcome, state.panel);
  return { participantCode: state.code, outcome, ...(code && { completionCode: code }), ...(redirect && { redirect }) };
}

/** Headers for served face files: never run as a page of the study's origin, even opened directly. */
const FILE_HEADERS = {
  'Cache-Control': 'no-cache',
  'X-Content-Type-Options': 'nosniff',
  'Content-Security-Policy': "sandbox; default-src 'none'; img-src 'self' data:; style-src 'unsafe-inline'",
  'Referrer-Policy': 'no-referrer',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'X-Frame-Options': 'DENY',
};

function sameSecret(given: string, token: string): boolean {
  const a = createHash('sha256').update(given).digest();
  const b = createHash('sha256').update(token).digest();
  return timingSafeEqual(a, b);
}

export async function startStudyServer(options: ServerOptions): Promise<StudyServer> {
  const { db, record, token, faces } = options;
  const assets: Map<string, Asset> = await buildAssets({
    lang: record.study.lang,
    loading: record.study.texts.loading ?? 'Loading…',
  });
  const bases: LinkBases = linkBases(options.demoUrl);
  const libDir = join(REPO_DIR, 'dist');
  const faceDir = join(REPO_DIR, 'facedata');

  const requireToken = (req: IncomingMessage): void => {
    const auth = req.headers.authorization ?? '';
    const m = /^Bearer (\S+)$/.exec(auth);
    if (!m) throw new Refusal(401, 'the researcher token is missing (Authorization: Bearer TOKEN)');
    if (!sameSecret(m[1]!, token)) throw new Refusal(403, 'the researcher token is wrong');
  };
  /** The versions a researcher request asks for (`?version=N` or `all`; the running one by default). */
  const recordsFor = async (query: URLSearchParams): Promise<StudyRecord[]> => {
    const asked = query.get('version');
    if (asked === null || asked === '' || asked === String(record.version)) return [record];
    const versions = await listVersions(db, record.study.id);
    if (asked === 'all') return Promise.all(versions.map(async (v) => (await storedRecord(db, record, v.id))!));
    const v = versions.find((x) => String(x.version) === asked);
    if (!v)
      throw new Refusal(
        404,
        `there is no version ${asked.slice(0, 20)} of this study (versions 1 to ${versions.length}, or all)`,
      );
    return [(await storedRecord(db, record, v.id))!];
  };
  const exportedOf = async (records: readonly StudyRecord[]) =>
    (await Promise.all(records.map(async (r) => exportRows(r, await listAnswers(db, r), bases)))).flat();

  async function route(req: IncomingMessage, res: ServerResponse, path: string, query: URLSearchParams): Promise<void> {
    const method = req.method ?? 'GET';
    const only = (...methods: string[]): void => {
      if (!methods.includes(method)) throw new Refusal(405, `use ${methods.join(' or ')} here`);
    };
    const asset = assets.get(path);
    if (asset) {
      only('GET', 'HEAD');
      return send(res, 200, asset.body, asset.type);
    }
    const served = path.startsWith('/lib/')
      ? fileUnder(libDir, path.slice(5), ['.js'])
      : path.startsWith('/facedata/')
        ? fileUnder(faceDir, path.slice(10), ['.xml', '.svg', '.json'])
        : path.startsWith('/files/') && options.filesDir
          ? fileUnder(options.filesDir, path.slice(7), ['.xml', '.svg', '.png'])
          : undefined;
    if (served) {
      only('GET', 'HEAD');
      // The library's own scripts run as scripts; face files and uploads are data.
      const headers = path.startsWith('/lib/')
        ? { 'Cache-Control': 'no-cache', 'X-Content-Type-Options': 'nosniff' }
        : FILE_HEADERS;
      res.writeHead(200, { 'Content-Type': FILE_TYPES[extname(served)] ?? 'application/octet-stream', ...headers });
      if (method === 'HEAD') return void res.end();
      createReadStream(served).pipe(res);
      return;
    }
    if (path === '/api/study') {
      only('GET');
      return sendJson(res, 200, publicStudy(record));
    }
    if (path === '/api/participants') {
      only('POST');
      const body = await readJson(req);
      if (typeof body !== 'object' || body === null || Array.isArray(body))
        throw new Refusal(400, 'the body must be a JSON object');
      const { consent, demographics, panel, ...rest } = body as Record<string, unknown>;
      if (Object.keys(rest).length)
        throw new Refusal(400, `unknown field ${JSON.stringify(Object.keys(rest)[0]!.slice(0, 40))}`);
      if (consent !== true) throw new Refusal(400, 'consent must be true to take part');
      const d = checkDemographics(record.study, demographics);
      if (typeof d === 'string') throw new Refusal(400, d);
      const ids = checkPanel(record.study, panel);
      if (typeof ids === 'string') throw new Refusal(400, ids);
      const client = { userAgent: String(req.headers['user-agent'] ?? '').slice(0, 500) };
      return sendJson(res, 201, publicParticipant(record, faces, await createParticipant(db, record, d, client, ids)));
    }
    if (path === '/api/declines') {
      // Consent declined: nothing is stored; the panel's code and redirect for "declined".
      only('POST');
      const body = await readJson(req);
      const raw =
        typeof body === 'object' && body !== null && !Array.isArray(body)
          ? (body as Record<string, unknown>).panel
          : undefined;
      const ids = checkPanel(record.study, raw);
      if (typeof ids === 'string') throw new Refusal(400, ids);
      const code = record.study.end.codes.declined;
      const redirect = redirectUrl(record.study, 'declined', ids);
      return sendJson(res, 200, {
        outcome: 'declined',
        ...(code && { completionCode: code }),
        ...(redirect && { redirect }),
      });
    }
    const p = /^\/api\/participants\/([^/]+)$/.exec(path);
    if (p) {
      only('GET');
      if (!isUuid(p[1])) throw new Refusal(400, 'a participant id is a UUID');
      const state = await getParticipant(db, record, p[1]);
      if (!state) throw new Refusal(404, 'unknown participant');
      return sendJson(res, 200, publicParticipant(record, faces, state));
    }
    if (path === '/api/answers') {
      only('POST');
      const input = checkAnswerBody(record.study, await readJson(req));
      if (typeof input === 'string') throw new Refusal(400, input);
      const saved = await saveAnswer(db, record, input);
      // The completion code only now: this answer, the last, is committed.
      const state = saved.completed ? await getParticipant(db, record, input.participantId) : undefined;
      return sendJson(res, saved.outcome === 'stored' ? 201 : 200, {
        stored: true,
        duplicate: saved.outcome === 'duplicate',
        answerId: input.answerId,
        completed: saved.completed,
        ...(state && completion(record, state)),
      });
    }
    const del = /^\/api\/researcher\/participants\/([^/]+)$/.exec(path);
    if (del) {
      only('DELETE');
      requireToken(req);
      const code = del[1]!.trim().toUpperCase();
      if (!/^[A-Z0-9]{4}-[A-Z0-9]{4}$/.test(code)) throw new Refusal(400, 'a participant code looks like K7P2-Q9XM');
      const gone = await deleteParticipant(db, code);
      if (!gone) throw new Refusal(404, `no participant has the code ${code}`);
      console.log(`study server: deleted participant ${code} (${gone.answers} answers)`);
      return sendJson(res, 200, { deleted: code, answers: gone.answers });
    }
    if (path.startsWith('/api/researcher/')) {
      only('GET');
      requireToken(req);
      const what = path.slice('/api/researcher/'.length);
      if (what === 'deletions') return sendJson(res, 200, { deletions: await listDeletions(db) });
      if (what === 'versions')
        return sendJson(res, 200, { current: record.version, versions: await listVersions(db, record.study.id) });
      const records = await recordsFor(query);
      const tag = records.length > 1 ? 'all-versions' : `v${records[0]!.version}`;
      const peopleOf = async () =>
        (
          await Promise.all(
            records.map(async (r) => (await listParticipants(db, r)).map((p) => ({ ...p, version: r.version }))),
          )
        ).flat();
      if (what === 'participants.csv') {
        return send(res, 200, participantsCsv(record.study, await peopleOf()), 'text/csv; charset=utf-8', {
          'Content-Disposition': `attachment; filename="${record.study.id}-${tag}-participants.csv"`,
        });
      }
      if (what === 'participants.json') return sendJson(res, 200, { participants: await peopleOf() });
      if (what === 'summary') {
        const rows = await exportedOf(records);
        const all = await Promise.all(records.map((r) => counts(db, r)));
        const sum = { participants: 0, completed: 0, answers: 0 };
        for (const c of all) for (const k of ['participants', 'completed', 'answers'] as const) sum[k] += c[k];
        return sendJson(res, 200, {
          counts: sum,
          trialsPerParticipant: trialCount(record.study),
          version: records.length > 1 ? 'all' : records[0]!.version,
          summary: summarise(record.study, rows, (e, m, x, f, i) => stimulusLinks(bases, e, m, x, f, i)),
          title: record.study.title,
        });
      }
      if (what === 'export.json') {
        const rows = await exportedOf(records);
        return sendJson(res, 200, {
          study: {
            id: record.study.id,
            version: records.length > 1 ? 'all' : records[0]!.version,
            hash: record.hash,
            title: record.study.title,
            software: record.software,
          },
          answers: rows,
        });
      }
      if (what === 'export.csv') {
        return send(res, 200, toCsv(record.study, await exportedOf(records)), 'text/csv; charset=utf-8', {
          'Content-Disposition': `attachment; filename="${record.study.id}-${tag}-answers.csv"`,
        });
      }
      if (what === 'study') {
        return sendJson(res, 200, {
          id: record.study.id,
          hash: record.hash,
          source: record.source,
          software: record.software,
          registered: record.createdAt,
        });
      }
    }
    throw new Refusal(404, `nothing at ${path.slice(0, 100)}`);
  }

  const server = createServer((req, res) => {
    let path: string;
    let query: URLSearchParams;
    try {
      const url = new URL(req.url ?? '/', 'http://x');
      path = decodeURIComponent(url.pathname);
      query = url.searchParams;
    } catch {
      return sendJson(res, 400, { error: 'bad URL' });
    }
    route(req, res, path, query).catch((e: unknown) => {
      if (res.headersSent) return void res.destroy();
      if (e instanceof Refusal) {
        // A body cut off at the limit is still arriving: close rather than read it all.
        if (e.status === 413) res.setHeader('Connection', 'close');
        return sendJson(res, e.status, { error: e.message });
      }
      if (isConnectionLoss(e)) {
        // The database is away (restarted, failed over, connection ended): nothing was stored; the pages retry.
        console.error(`study server: ${req.method} ${path}: the database is not reachable: ${(e as Error).message}`);
        return sendJson(res, 503, { error: 'the study cannot store answers this moment; trying again' });
      }
      console.error(`study server: ${req.method} ${path}:`, e);
      sendJson(res, 500, { error: 'the server could not do this now; try again' });
    });
  });
  // A keep-alive connection the server closes just as a request arrives on it fails that
  // request (ECONNRESET). The pages resend, but the window should be rare: 30 s rather than 5.
  server.keepAliveTimeout = 30_000;
  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(options.port ?? 0, options.host ?? '127.0.0.1', () => resolve());
  });
  const { port } = server.address() as AddressInfo;
  const url = `http://${options.host ?? '127.0.0.1'}:${port}`;
  return {
    url,
    port,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

/** A database that went away mid-request: its connection ended, or it cannot be reached. */
function isConnectionLoss(e: unknown): boolean {
  const code = sqlState(e) ?? '';
  // 57P0x: the administrator, a crash or a shutdown ended the session; 08xxx: connection exceptions.
  if (/^(57P0|08)/.test(code) || ['ECONNREFUSED', 'ECONNRESET', 'EPIPE', 'ETIMEDOUT'].includes(code)) return true;
  return (
    e instanceof Error &&
    /Connection terminated|connection error|Client has encountered a connection error|not queryable/i.test(e.message)
  );
}

/** Trials each participant gets: every stimulus's repeats and the checks. */
export function trialCount(study: Study): number {
  return study.stimuli.reduce((n, s) => n + s.repeat, 0) + study.attentionChecks.length;
}
