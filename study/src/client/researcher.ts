// The researcher page: the token comes in the link's hash (never sent in a URL, so it stays
// out of logs and Referer headers) and goes to the API in the Authorization header.
import { ApiError, request } from './api.js';
import { h } from './dom.js';
import { blendBars, confusionTable, recognitionChart, rtChart, stimulusTable } from './plots.js';
import type { Summary } from '../analysis/summary.js';

interface SummaryResponse {
  title: string;
  version: number | 'all';
  counts: { participants: number; completed: number; answers: number };
  trialsPerParticipant: number;
  summary: Summary;
}

const app = document.getElementById('app')!;
const KEY = 'grimace-study:researcher-token';

const MALFORMED = "This link's token is malformed or wrong: paste the token printed when the server started.";

/**
 * The token from the link's hash (then the hash is cleared), else the one kept for this tab.
 * A hash that cannot be decoded (`#token=%ZZ`) is 'malformed': the token form says so.
 */
function tokenFromHash(): string | undefined | 'malformed' {
  const m = /(?:^#|&)token=([^&]*)/.exec(location.hash);
  if (m) {
    history.replaceState(null, '', location.pathname);
    let t: string;
    try {
      t = decodeURIComponent(m[1]!).trim();
    } catch {
      return 'malformed';
    }
    if (!t) return 'malformed';
    sessionStorage.setItem(KEY, t);
    return t;
  }
  return sessionStorage.getItem(KEY) ?? undefined;
}

function askToken(message = ''): void {
  const input = h('input', { id: 'token', type: 'password', autocomplete: 'off', required: true });
  const form = h(
    'form',
    { class: 'token-form' },
    h('h1', {}, 'Study results'),
    message ? h('p', { class: 'status', 'data-kind': 'error', role: 'alert' }, message) : null,
    h(
      'div',
      { class: 'field' },
      h('label', { for: 'token' }, 'Researcher token (printed when the server started)'),
      input,
    ),
    h('button', { type: 'submit', class: 'primary' }, 'Show results'),
  );
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    sessionStorage.setItem(KEY, input.value.trim());
    void load(input.value.trim());
  });
  app.replaceChildren(form);
  input.focus();
}

const auth = (token: string): Record<string, string> => ({ Authorization: `Bearer ${token}` });

async function download(
  token: string,
  what: 'export.csv' | 'export.json' | 'participants.csv',
  name: string,
): Promise<void> {
  const res = await fetch(withVersion(`/api/researcher/${what}`), { headers: auth(token) });
  if (!res.ok) throw new Error(`export failed: HTTP ${res.status}`);
  const url = URL.createObjectURL(await res.blob());
  const a = h('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

function section(title: string, id: string, ...children: (Node | null)[]): HTMLElement {
  return h(
    'section',
    { class: 'card', id, 'aria-labelledby': `${id}-h` },
    h('h2', { id: `${id}-h` }, title),
    ...children,
  );
}

function stat(label: string, value: string | number, id: string): HTMLElement {
  return h(
    'div',
    { class: 'stat' },
    h('span', { class: 'stat-value', 'data-stat': id }, value),
    h('span', { class: 'stat-label' }, label),
  );
}

interface Versions {
  current: number;
  versions: {
    version: number;
    hash: string;
    created_at: string;
    participants: number;
    completed: number;
    answers: number;
  }[];
}

/** The version the page shows ('' = the running one). */
let version = '';
const withVersion = (path: string): string => (version ? `${path}?version=${encodeURIComponent(version)}` : path);

/** Every version of the study file, with its counts; choosing one shows it (or all). */
function versionPicker(token: string, v: Versions): HTMLElement {
  const select = h(
    'select',
    { id: 'version' },
    ...v.versions.map((x) =>
      h(
        'option',
        { value: String(x.version), selected: (version || String(v.current)) === String(x.version) },
        `version ${x.version}${x.version === v.current ? ' (running)' : ''}: ${x.participants} participants, ${x.answers} answers, since ${new Date(x.created_at).toLocaleDateString()}`,
      ),
    ),
    h('option', { value: 'all', selected: version === 'all' }, 'all versions together'),
  );
  select.addEventListener('change', () => {
    version = select.value === String(v.current) ? '' : select.value;
    void load(token);
  });
  return h(
    'div',
    { class: 'field versions' },
    h('label', { for: 'version' }, `Study file versions (${v.versions.length}): show`),
    select,
  );
}

async function load(token: string, fromLink = false): Promise<void> {
  let data: SummaryResponse;
  let file: { id: string; hash: string; source: string; software: Record<string, string>; registered: string };
  let versions: Versions;
  try {
    [{ data }, { data: file }, { data: versions }] = await Promise.all([
      request<SummaryResponse>('GET', withVersion('/api/researcher/summary'), undefined, {
        headers: auth(token),
        tries: 3,
      }),
      request<typeof file>('GET', '/api/researcher/study', undefined, { headers: auth(token), tries: 3 }),
      request<Versions>('GET', '/api/researcher/versions', undefined, { headers: auth(token), tries: 3 }),
    ]);
  } catch (e) {
    if (e instanceof ApiError && e.status === 403 && fromLink) return askToken(MALFORMED);
    if (e instanceof ApiError && (e.status === 401 || e.status === 403)) return askToken(e.message);
    app.replaceChildren(
      h(
        'p',
        { class: 'status', 'data-kind': 'error', role: 'alert' },
        `Cannot load the results: ${(e as Error).message}`,
      ),
    );
    return;
  }
  document.title = `Results: ${data.title}`;
  const { counts, summary } = data;
  const completion = counts.participants ? Math.round((counts.completed / counts.participants) * 100) : 0;
  const checks = summary.checks.answers ? `${summary.checks.passed} of ${summary.checks.answers}` : '—';
  const csv = h('button', { type: 'button' }, 'Download CSV');
  const json = h('button', { type: 'button' }, 'Download JSON');
  const people = h('button', { type: 'button' }, 'Participants CSV');
  people.addEventListener('click', () =>
    download(token, 'participants.csv', `${file.id}-${tag}-participants.csv`).catch(failed),
  );
  const refresh = h('button', { type: 'button' }, 'Refresh');
  const failed = (e: unknown): void => alert((e as Error).message);
  const tag = data.version === 'all' ? 'all-versions' : `v${data.version}`;
  csv.addEventListener('click', () => download(token, 'export.csv', `${file.id}-${tag}-answers.csv`).catch(failed));
  json.addEventListener('click', () => download(token, 'export.json', `${file.id}-${tag}-answers.json`).catch(failed));
  refresh.addEventListener('click', () => void load(token));

  app.replaceChildren(
    h('header', { class: 'top' }, h('h1', {}, data.title), h('div', { class: 'buttons' }, refresh, csv, json, people)),
    versionPicker(token, versions),
    h(
      'div',
      { class: 'stats' },
      stat('participants', counts.participants, 'participants'),
      stat('completed', counts.completed, 'completed'),
      stat('completion', `${completion}%`, 'completion'),
      stat('answers', counts.answers, 'answers'),
      stat('attention checks passed', checks, 'checks'),
      stat('trials each', data.trialsPerParticipant, 'trials'),
    ),
    section(
      'Confusion: shown emotion × answered emotion',
      'confusion',
      h(
        'p',
        { class: 'hint' },
        'Single-emotion stimuli. Each cell counts the answers that picked that label (for ratings: rated highest); shading is its share of the row.',
      ),
      h('div', { class: 'scroll' }, confusionTable(summary)),
    ),
    section(
      'Recognition by emotion and intensity',
      'recognition',
      h(
        'p',
        { class: 'hint' },
        'An answer counts once, split equally among the labels it picks (two tied top ratings: half each).',
      ),
      recognitionChart(summary),
      ...Object.entries(summary.recognitionByFace).map(([face, recognition]) =>
        h(
          'div',
          { class: 'per-face', 'data-face': face },
          h('h3', {}, `On the face ${face}`),
          recognitionChart({ recognition }, `Recognition on the face ${face}`),
        ),
      ),
    ),
    section('Answers per blend', 'blends', blendBars(summary)),
    section(
      'Response times',
      'times',
      h('p', { class: 'hint' }, 'Boxes from the first to the third quartile; the line is the median.'),
      rtChart(summary.rt),
    ),
    section(
      'Per stimulus',
      'per-stimulus',
      h('p', { class: 'hint' }, 'Links open the stimulus in the demo or the editor (run npm start).'),
      h('div', { class: 'scroll' }, stimulusTable(summary)),
    ),
    section('Withdrawal', 'withdrawal', withdrawal(token)),
    section(
      'Study file and software',
      'file',
      h(
        'p',
        {},
        `Study ${file.id}, version ${file.hash.slice(0, 12)}, first run ${new Date(file.registered).toLocaleString()}.`,
      ),
      h('ul', {}, ...Object.entries(file.software).map(([k, v]) => h('li', {}, `${k}: ${v}`))),
      h('details', {}, h('summary', {}, 'The study file'), h('pre', {}, file.source)),
    ),
  );
}

/** Deleting one participant's data by the code they were shown at the end; the log of deletions. */
function withdrawal(token: string): HTMLElement {
  const input = h('input', {
    id: 'delete-code',
    autocomplete: 'off',
    placeholder: 'K7P2-Q9XM',
    required: true,
    pattern: '[A-Za-z0-9]{4}-[A-Za-z0-9]{4}',
  });
  const status = h('p', { class: 'status', role: 'status' });
  const log = h('ul', { class: 'deletions' });
  const showLog = async (): Promise<void> => {
    const { data } = await request<{ deletions: { code: string; answers: number; deleted_at: string }[] }>(
      'GET',
      '/api/researcher/deletions',
      undefined,
      { headers: auth(token), tries: 3 },
    );
    log.replaceChildren(
      ...data.deletions.map((d) =>
        h('li', {}, `${d.code}: ${d.answers} answers deleted ${new Date(d.deleted_at).toLocaleString()}`),
      ),
    );
  };
  const form = h(
    'form',
    { class: 'delete-form' },
    h(
      'p',
      { class: 'hint' },
      'A participant who withdraws gives you the participant code shown on their last page. Deleting removes their answers and their row; the log keeps the code, the number of answers and the time.',
    ),
    h('div', { class: 'field' }, h('label', { for: 'delete-code' }, 'Participant code'), input),
    h('button', { type: 'submit' }, "Delete this participant's data"),
    status,
    h('h3', {}, 'Deletions'),
    log,
  );
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    const code = input.value.trim().toUpperCase();
    if (!confirm(`Delete every answer of participant ${code}? This cannot be undone.`)) return;
    request<{ answers: number }>('DELETE', `/api/researcher/participants/${encodeURIComponent(code)}`, undefined, {
      headers: auth(token),
      tries: 3,
    })
      .then(({ data }) => {
        status.textContent = `Deleted participant ${code} (${data.answers} answers). Refresh to see the results without them.`;
        input.value = '';
        return showLog();
      })
      .catch((e: unknown) => {
        status.textContent = `Not deleted: ${(e as Error).message}`;
        status.dataset.kind = 'error';
      });
  });
  void showLog().catch(() => {});
  return form;
}

function start(): void {
  const fromLink = /(?:^#|&)token=/.test(location.hash);
  const token = tokenFromHash();
  if (token === 'malformed') askToken(MALFORMED);
  else if (token) void load(token, fromLink);
  else askToken();
}

// A token link pasted into a tab already on this page changes only the hash: read it then too.
addEventListener('hashchange', () => {
  if (/(?:^#|&)token=/.test(location.hash)) start();
});
start();
