// The participant page: consent and demographics, then one face at a time with the question,
// then the end. Nothing is shown as saved before the server has acknowledged it; an answer is
// resent (same answer id) until it is, and a reload continues where the server says we are.
import { ApiError, request } from './api.js';
import { h, paragraphs } from './dom.js';
import { forget, loadSaved, store, type Saved } from './progress.js';
import { answerForm, type AnswerForm } from './question.js';
import { showStimulus, type StimulusSpec } from './stimulus.js';
import { fill, TEXTS, type TextKey } from '../study/texts.js';
import type { Demographic, Question, Scale } from '../study/types.js';

interface PublicStudy {
  hash: string;
  title: string;
  description: string;
  consent: { text: string; agree: string; decline: string; declined: string };
  panel: { params: string[] };
  demographics: Demographic[];
  question: Question;
  intensity?: Scale & { prompt: string };
  freeText?: { prompt: string; maxLength: number };
  end: { text: string; redirectText: string };
  lang: string;
  texts: Record<string, string>;
}

/** What the end of a participation gives: the participant's own code, the panel's code and where to go. */
interface Ending {
  participantCode?: string;
  completionCode?: string;
  redirect?: string;
  outcome?: string;
}

/** A trial as the server sends it: an opaque token and the face as numbers (server/app.ts). */
interface PageTrial extends StimulusSpec {
  position: number;
  token: string;
  prompt?: string;
  practice?: true;
}

interface ParticipantState {
  id: string;
  trials: PageTrial[];
  answered: number;
  completed: boolean;
  participantCode?: string;
  completionCode?: string;
  redirect?: string;
}

const app = document.getElementById('app')!;
let status: HTMLElement;
/** The study's texts (the kit's English ones unless the study file gives its own). */
let texts: Record<string, string> = { ...TEXTS };
const t = (key: TextKey, values?: Record<string, string | number>): string => fill(texts[key] ?? TEXTS[key], values);

function show(...children: Node[]): void {
  status = h('p', { class: 'status', role: 'status' });
  app.replaceChildren(...children, status);
}

function say(text: string, kind: 'info' | 'error' = 'info'): void {
  status.textContent = text;
  status.dataset.kind = kind;
}

const waiting = (seconds: number, _reason: string, code: number): void =>
  say(t('notSavedRetry', { reason: code ? t('serverBusy', { status: code }) : t('noConnection'), seconds }), 'error');

async function main(): Promise<void> {
  show(h('p', { class: 'loading' }, t('loading')));
  const { data: study } = await request<PublicStudy>('GET', '/api/study', undefined, { onWait: waiting });
  texts = study.texts;
  document.documentElement.lang = study.lang;
  document.title = study.title;
  const key = `grimace-study:${study.hash}`;
  let saved: Saved = loadSaved(key);
  // The panel's ids from the link (only those the study names).
  const query = new URLSearchParams(location.search);
  const panel: Record<string, string> = {};
  for (const p of study.panel.params) {
    const v = query.get(p);
    if (v !== null) panel[p] = v;
  }
  // A shared browser: a link with other panel ids is another person, who starts fresh.
  const samePerson = Object.keys(panel).every((k) => saved.panel?.[k] === panel[k]);
  if (saved.participantId && !samePerson) {
    forget(key);
    saved = {};
  }
  if (saved.participantId) {
    try {
      const { data } = await request<ParticipantState>('GET', `/api/participants/${saved.participantId}`, undefined, {
        onWait: waiting,
      });
      return run(study, key, saved, data);
    } catch (e) {
      // 404: the server does not know us (its data was reset); 400: what was stored is not an id. Start again.
      if (!(e instanceof ApiError) || (e.status !== 404 && e.status !== 400)) throw e;
      saved = {};
      store(key, saved);
    }
  }
  consentPage(
    study,
    async (demographics) => {
      const { data } = await request<ParticipantState>(
        'POST',
        '/api/participants',
        { consent: true, demographics, panel },
        { onWait: waiting },
      );
      saved = { participantId: data.id, panel };
      store(key, saved);
      run(study, key, saved, data);
    },
    async () => {
      // Declined: nothing is stored, here or on the server.
      const { data } = await request<Ending>('POST', '/api/declines', { panel }, { onWait: waiting });
      forget(key);
      declinedPage(study, data);
    },
  );
}

function consentPage(
  study: PublicStudy,
  start: (demographics: Record<string, string | number>) => Promise<void>,
  decline: () => Promise<void>,
): void {
  const fields = study.demographics.map((d) => demographicField(d));
  const button = h('button', { type: 'submit', class: 'primary' }, study.consent.agree);
  const no = h('button', { type: 'button', class: 'decline' }, study.consent.decline);
  no.addEventListener('click', () => {
    no.disabled = true;
    button.disabled = true;
    decline().catch((e: unknown) => {
      no.disabled = false;
      button.disabled = false;
      say(e instanceof Error ? e.message : String(e), 'error');
    });
  });
  const form = h(
    'form',
    { class: 'consent' },
    h('h1', {}, study.title),
    ...paragraphs(study.description),
    h('section', { class: 'consent-text', 'aria-label': 'Consent' }, ...paragraphs(study.consent.text)),
    fields.length
      ? h('fieldset', { class: 'demographics' }, h('legend', {}, t('aboutYou')), ...fields.map((f) => f.row))
      : null,
    h('div', { class: 'actions' }, button, no),
  );
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    if (!form.reportValidity()) return;
    const values: Record<string, string | number> = {};
    for (const f of fields) {
      const v = f.value();
      if (v !== undefined) values[f.id] = v;
    }
    button.disabled = true;
    say(t('starting'));
    start(values).catch((e: unknown) => {
      button.disabled = false;
      say(e instanceof Error ? e.message : String(e), 'error');
    });
  });
  show(form);
}

function demographicField(d: Demographic): { id: string; row: HTMLElement; value: () => string | number | undefined } {
  const id = `demo-${d.id}`;
  let input: HTMLInputElement | HTMLSelectElement;
  if (d.type === 'choice') {
    input = h(
      'select',
      { id, name: d.id, required: d.required },
      h('option', { value: '' }, '—'),
      ...d.options!.map((o) => h('option', { value: o }, o)),
    );
  } else {
    input = h('input', {
      id,
      name: d.id,
      type: d.type === 'number' ? 'number' : 'text',
      inputmode: d.type === 'number' ? 'numeric' : undefined,
      min: d.min,
      max: d.max,
      maxlength: d.type === 'text' ? 200 : undefined,
      required: d.required,
      autocomplete: 'off',
    });
  }
  const row = h(
    'div',
    { class: 'field' },
    h('label', { for: id }, d.label, d.required ? '' : h('span', { class: 'optional' }, t('optional'))),
    input,
  );
  return {
    id: d.id,
    row,
    value: () => {
      const v = input.value.trim();
      if (v === '') return undefined;
      return d.type === 'number' ? Number(v) : v;
    },
  };
}

function run(study: PublicStudy, key: string, saved: Saved, state: ParticipantState): void {
  let answered = state.answered;
  let ending: Ending = state;
  const total = state.trials.length;
  // An answer sent before a reload: resent if the server has not got it yet, else dropped.
  if (saved.pending && saved.pending.position < answered) {
    delete saved.pending;
    store(key, saved);
  }

  const next = (): void => {
    if (answered >= total) return endPage(study, key, total, ending);
    const trial = state.trials[answered]!;
    const pending = saved.pending?.position === trial.position ? saved.pending : undefined;
    trialPage(study, trial, answered, total, pending, async (answer) => {
      answer.participantId = state.id;
      saved.pending = answer;
      store(key, saved);
      say(t('saving'));
      try {
        const { data } = await request<Ending & { completed: boolean }>('POST', '/api/answers', answer, {
          onWait: waiting,
        });
        if (data.completed) ending = data;
        answered++;
      } catch (e) {
        if (!(e instanceof ApiError) || e.status !== 409) {
          // Refused: this answer cannot be stored as it is. It is not resent after a reload.
          delete saved.pending;
          store(key, saved);
          throw e;
        }
        // Answered already (another tab, or an earlier send): continue where the server is.
        const { data } = await request<ParticipantState>('GET', `/api/participants/${state.id}`, undefined, {
          onWait: waiting,
        });
        answered = data.answered;
        ending = data;
      }
      delete saved.pending;
      store(key, saved);
      next();
    });
  };
  next();
}

function progressBar(done: number, total: number): HTMLElement {
  const pct = Math.round((done / total) * 100);
  return h(
    'div',
    {
      class: 'progress',
      role: 'progressbar',
      'aria-valuemin': 0,
      'aria-valuemax': total,
      'aria-valuenow': done,
      'aria-valuetext': t('progressValue', { done, total }),
      'aria-label': t('progressLabel'),
    },
    h('div', { class: 'progress-bar', style: `width: ${pct}%` }),
    h('span', { class: 'progress-text' }, t('progressText', { done, total })),
  );
}

type Answer = Record<string, unknown> & { position: number; answerId: string };

function trialPage(
  study: PublicStudy,
  trial: PageTrial,
  done: number,
  total: number,
  pending: Answer | undefined,
  submit: (a: Answer) => Promise<void>,
): void {
  const form: AnswerForm = answerForm(study, trial, texts);
  const button = h('button', { type: 'submit', class: 'primary' }, done + 1 === total ? t('finish') : t('next'));
  const box = h('div', { class: 'face-box' });
  const el = h(
    'form',
    { class: 'trial', 'data-position': trial.position, novalidate: true },
    progressBar(done, total),
    trial.practice ? h('p', { class: 'practice-note' }, t('practice')) : null,
    box,
    form.element,
    h('div', { class: 'actions' }, button),
  );
  // The answer waits for the face: nothing can be sent before the stimulus was shown.
  let shown: Awaited<ReturnType<typeof showStimulus>> | undefined;
  let sending = false;
  const send = (answer: Answer): void => {
    sending = true;
    button.disabled = true;
    form.disable();
    submit(answer).catch((e: unknown) => {
      sending = false;
      button.disabled = false;
      form.enable();
      say(t('notSaved', { reason: e instanceof Error ? e.message : String(e) }), 'error');
    });
  };
  el.addEventListener('submit', (ev) => {
    ev.preventDefault();
    if (sending || !shown) return;
    const result = form.read();
    if (typeof result === 'string') {
      say(result, 'error');
      form.focusFirstMissing();
      return;
    }
    send({
      answerId: uuid(),
      participantId: '',
      position: trial.position,
      token: trial.token,
      ...result,
      rtMs: Math.round(performance.now() - shown.shownAt),
      display: shown.display(),
    });
  });
  show(el);
  if (pending) {
    // Resending what was answered before the reload, as it was.
    say(t('savingLast'));
    send(pending);
  }
  form.disable();
  showStimulus(box, trial, t('faceLabel', { n: done + 1, total }), t('fixation')).then(
    (s) => {
      shown = s;
      el.dataset.ready = '';
      if (!sending) form.enable();
      if (!pending) form.focusFirst();
    },
    (e: unknown) => say(t('faceFailed', { reason: e instanceof Error ? e.message : String(e) }), 'error'),
  );
}

/** A random UUID (v4). crypto.randomUUID exists only on HTTPS and localhost; getRandomValues everywhere. */
function uuid(): string {
  if (typeof crypto.randomUUID === 'function') return crypto.randomUUID();
  const b = crypto.getRandomValues(new Uint8Array(16));
  b[6] = (b[6]! & 0x0f) | 0x40;
  b[8] = (b[8]! & 0x3f) | 0x80;
  const hex = [...b].map((x) => x.toString(16).padStart(2, '0')).join('');
  return `${hex.slice(0, 8)}-${hex.slice(8, 12)}-${hex.slice(12, 16)}-${hex.slice(16, 20)}-${hex.slice(20)}`;
}

/** The panel's way back: its completion code, and a button to its redirect. */
function panelParts(study: PublicStudy, ending: Ending): (HTMLElement | null)[] {
  return [
    ending.completionCode
      ? h(
          'p',
          { class: 'code' },
          t('completionCode'),
          h('strong', { 'data-code': 'completion' }, ending.completionCode),
        )
      : null,
    ending.redirect
      ? h(
          'p',
          {},
          h('a', { class: 'button primary', href: ending.redirect, rel: 'noreferrer' }, study.end.redirectText),
        )
      : null,
  ];
}

function endPage(study: PublicStudy, key: string, total: number, ending: Ending): void {
  const heading = h('h1', { tabindex: -1 }, t('done'));
  const again = h('button', { type: 'button', class: 'new-participant' }, t('newParticipant'));
  again.addEventListener('click', () => {
    // A shared browser: the next person starts with nothing of this one's.
    forget(key);
    location.reload();
  });
  show(
    h(
      'section',
      { class: 'end' },
      progressBar(total, total),
      heading,
      ...paragraphs(study.end.text),
      ...panelParts(study, ending),
      ending.participantCode
        ? h(
            'p',
            { class: 'participant-code' },
            t('participantCode'),
            h('strong', { 'data-code': 'participant' }, ending.participantCode),
            t('participantCodeNote'),
          )
        : null,
      h('p', {}, again),
    ),
  );
  say(t('allSaved', { total }));
  heading.focus();
}

function declinedPage(study: PublicStudy, ending: Ending): void {
  const heading = h('h1', { tabindex: -1 }, t('declinedTitle'));
  show(
    h(
      'section',
      { class: 'end declined' },
      heading,
      ...paragraphs(study.consent.declined),
      ...panelParts(study, ending),
    ),
  );
  heading.focus();
}

main().catch((e: unknown) => {
  app.replaceChildren(
    h(
      'p',
      { class: 'status', 'data-kind': 'error', role: 'alert' },
      t('cannotStart', { reason: e instanceof Error ? e.message : String(e) }),
    ),
  );
});
