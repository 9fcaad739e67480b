// What a participant may send for one trial, checked against the study's question, and what
// an answer means in the library's terms. Pure, shared by the server (to refuse) and the
// analysis (to read back).
import { checkDisplay, type Display } from './display.js';
import { textProblem } from './text.js';
import type { EmotionSet, Question, Study, Trial } from './types.js';

export type Response =
  | { readonly choice: string }
  | { readonly choices: readonly string[] }
  | { readonly ratings: Readonly<Record<string, number>> };

export interface AnswerInput {
  readonly answerId: string;
  readonly participantId: string;
  readonly position: number;
  /** The trial's opaque token (Trial.token). */
  readonly token: string;
  readonly response: Response;
  readonly intensity?: number;
  readonly text?: string;
  readonly rtMs: number;
  readonly display: Display;
}

const UUID = /^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$/;

export function isUuid(x: unknown): x is string {
  return typeof x === 'string' && UUID.test(x);
}

const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);
const isInt = (x: unknown, min: number, max: number): x is number =>
  Number.isInteger(x) && (x as number) >= min && (x as number) <= max;
const own = (o: object, k: string): boolean => Object.prototype.hasOwnProperty.call(o, k);

/** The response for this question, or a message saying what is wrong with it. */
export function checkResponse(question: Question, raw: unknown): Response | string {
  if (!isObject(raw)) return 'response must be an object';
  const keys = Object.keys(raw);
  const labels = question.labels;
  const isLabel = (x: unknown): x is string => typeof x === 'string' && labels.includes(x);
  if (question.type === 'single') {
    if (keys.length !== 1 || !own(raw, 'choice')) return 'response must be { "choice": label }';
    return isLabel(raw.choice) ? { choice: raw.choice } : `choice must be one of ${labels.join(', ')}`;
  }
  if (question.type === 'multiple') {
    if (keys.length !== 1 || !Array.isArray(raw.choices)) return 'response must be { "choices": [label, …] }';
    const c = raw.choices as unknown[];
    if (c.length === 0) return 'choose at least one label';
    if (!c.every(isLabel)) return `every choice must be one of ${labels.join(', ')}`;
    if (new Set(c).size !== c.length) return 'a label is chosen twice';
    return { choices: labels.filter((l) => c.includes(l)) };
  }
  if (keys.length !== 1 || !isObject(raw.ratings)) return 'response must be { "ratings": { label: number, … } }';
  const r = raw.ratings;
  const { min, max } = question.scale;
  const names = Object.keys(r);
  if (names.length !== labels.length || !labels.every((l) => own(r, l)))
    return `rate every label: ${labels.join(', ')}`;
  if (!names.every((n) => isInt(r[n], min, max))) return `each rating must be a whole number from ${min} to ${max}`;
  return { ratings: Object.fromEntries(labels.map((l) => [l, r[l] as number])) };
}

/** A whole answer body: a message for the first thing wrong, or the answer. */
export function checkAnswerBody(study: Study, body: unknown): AnswerInput | string {
  if (!isObject(body)) return 'the body must be a JSON object';
  const allowed = [
    'answerId',
    'participantId',
    'position',
    'token',
    'response',
    'intensity',
    'text',
    'rtMs',
    'display',
  ];
  const extra = Object.keys(body).find((k) => !allowed.includes(k));
  if (extra !== undefined) return `unknown field ${JSON.stringify(extra.slice(0, 40))}`;
  if (!isUuid(body.answerId)) return 'answerId must be a UUID (lower case)';
  if (!isUuid(body.participantId)) return 'participantId must be a UUID (lower case)';
  if (!isInt(body.position, 0, 1_000_000)) return 'position must be a whole number ≥ 0';
  if (typeof body.token !== 'string' || !/^[0-9a-f]{1,32}$/.test(body.token)) return "token must be the trial's token";
  if (!isInt(body.rtMs, 0, 86_400_000)) return 'rtMs must be whole milliseconds, 0 to one day';
  const response = checkResponse(study.question, body.response);
  if (typeof response === 'string') return response;
  const display = checkDisplay(body.display);
  if (typeof display === 'string') return display;
  const out: { -readonly [K in keyof AnswerInput]: AnswerInput[K] } = {
    answerId: body.answerId,
    participantId: body.participantId,
    position: body.position,
    token: body.token,
    response,
    rtMs: body.rtMs,
    display,
  };
  if (study.intensity) {
    if (!isInt(body.intensity, study.intensity.min, study.intensity.max))
      return `intensity must be a whole number from ${study.intensity.min} to ${study.intensity.max}`;
    out.intensity = body.intensity;
  } else if (body.intensity !== undefined) return 'this study asks no intensity';
  if (body.text !== undefined) {
    if (!study.freeText) return 'this study asks no free text';
    if (typeof body.text !== 'string' || body.text.length > study.freeText.maxLength)
      return `text must be a string of at most ${study.freeText.maxLength} characters`;
    const bad = textProblem('text (your comment)', body.text);
    if (bad) return bad;
    if (body.text.trim()) out.text = body.text;
  }
  return out;
}

/** An answer as an emotion set: chosen labels at 1, ratings as a fraction of the scale; labels at 0 are left out. */
export function answeredSet(question: Question, response: Response): EmotionSet {
  if ('choice' in response) return { [response.choice]: 1 };
  if ('choices' in response) return Object.fromEntries(response.choices.map((c) => [c, 1]));
  const { min, max } = question.scale;
  const out: EmotionSet = {};
  for (const [k, v] of Object.entries(response.ratings))
    if (v > min) out[k] = Math.round(((v - min) / (max - min)) * 1000) / 1000;
  return out;
}

/** Whether an attention check was passed: its label chosen (alone), or rated above every other. */
export function passesCheck(response: Response, answer: string): boolean {
  if ('choice' in response) return response.choice === answer;
  if ('choices' in response) return response.choices.length === 1 && response.choices[0] === answer;
  const mine = response.ratings[answer] ?? 0;
  return Object.entries(response.ratings).every(([k, v]) => k === answer || v < mine);
}

/** The check a trial is, if it is one. */
export function checkAnswerOf(study: Study, trial: Trial): string | undefined {
  return trial.kind === 'check' ? study.attentionChecks.find((c) => c.id === trial.stimulusId)?.answer : undefined;
}
