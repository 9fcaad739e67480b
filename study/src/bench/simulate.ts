// Simulated participants over HTTP, for the load test, the bench and the screenshots: each
// consents, then answers its trials in order with a plausible respondent (the shown emotions
// rated by their intensity, plus the confusions people make: fear and surprise, anger and
// disgust), timing every answer's round trip.
import { randomUUID } from 'node:crypto';
import { getDefaultFace } from 'grimace-face';
import { hashSeed, randomSequence } from '../study/random.js';
import type { Demographic, EmotionSet, Question } from '../study/types.js';

/** A trial as the participant API gives it (no names: values in the face's channel order). */
export interface ApiTrial {
  readonly position: number;
  readonly token: string;
  readonly values: readonly number[];
  readonly prompt?: string;
}

/**
 * What a trial shows, decoded as a determined participant could: the values against the
 * built-in faces' channels (the simulated respondent "sees" the face).
 */
export function decodeTrial(trial: ApiTrial): EmotionSet {
  const channels = getDefaultFace().channels;
  const set: EmotionSet = {};
  channels.forEach((c, i) => {
    const v = Math.max(trial.values[i] ?? 0, trial.values[channels.length + i] ?? 0);
    if (v > 0) set[c] = v;
  });
  return set;
}

/** A display record as a desktop browser would send it. */
export const SIMULATED_DISPLAY = {
  faceCss: [300, 360],
  faceDevice: [300, 360],
  viewport: [1280, 900],
  dpr: 1,
  inView: true,
  fadePlayed: 0,
} as const;

const NEIGHBOURS: Record<string, string> = {
  fear: 'surprise',
  surprise: 'fear',
  anger: 'disgust',
  disgust: 'anger',
  sadness: 'fear',
  joy: 'surprise',
};

/** A made-up answer to a trial: what a respondent who mostly sees what is shown would give. */
export function plausibleResponse(question: Question, apiTrial: ApiTrial, random: () => number): unknown {
  const labels = question.labels;
  const trial = {
    emotions: decodeTrial(apiTrial),
    prompt: apiTrial.prompt,
    kind: apiTrial.prompt !== undefined ? 'check' : 'stimulus',
  };
  const strength = (l: string): number => {
    // Weak expressions are read less surely: the shown value varies, the neighbour creeps in.
    let v = (trial.emotions[l] ?? 0) * (0.6 + 0.6 * random());
    for (const [shown, value] of Object.entries(trial.emotions))
      if (NEIGHBOURS[shown] === l) v += value * 0.7 * random();
    return Math.min(1, v + (random() < 0.15 ? random() * 0.5 : 0));
  };
  // Attention checks: a careful respondent (mostly) does what the prompt asks.
  const target = trial.kind === 'check' ? labels.find((l) => trial.prompt?.includes(l)) : undefined;
  if (question.type === 'rating') {
    const { min, max } = question.scale;
    const ratings = Object.fromEntries(
      labels.map((l) => [l, target ? (l === target ? max : min) : min + Math.round(strength(l) * (max - min))]),
    );
    return { ratings };
  }
  const scored = labels
    .map((l) => [l, target ? Number(l === target) : strength(l) + random() * 0.3] as const)
    .sort((a, b) => b[1] - a[1]);
  if (question.type === 'single') return { choice: scored[0]![0] };
  return { choices: scored.filter(([, v], i) => i === 0 || v > 0.5).map(([l]) => l) };
}

export interface SimulationResult {
  readonly participantId: string;
  /** Round-trip milliseconds of each acknowledged answer. */
  readonly latencies: number[];
  readonly acknowledged: string[];
}

interface PublicStudy {
  question: Question;
  demographics: Demographic[];
  intensity?: { min: number; max: number };
}

/** A POST that, like the participant page, sends the same body again when the connection fails. */
async function post(url: string, body: unknown, tries = 5): Promise<{ status: number; data: Record<string, unknown> }> {
  for (let attempt = 1; ; attempt++) {
    try {
      const res = await fetch(url, {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(body),
      });
      return { status: res.status, data: (await res.json()) as Record<string, unknown> };
    } catch (e) {
      if (attempt >= tries) throw e;
      await new Promise((r) => setTimeout(r, 100 * attempt));
    }
  }
}

/**
 * One participant answering `limit` trials (default all) against the server at `base`;
 * `thinkMs` [min, max]: a pause before each answer, as a person looking at the face takes.
 */
export async function simulateParticipant(
  base: string,
  seed: number,
  limit = Infinity,
  thinkMs: readonly [number, number] = [0, 0],
): Promise<SimulationResult> {
  const random = randomSequence(seed);
  const study = (await (await fetch(`${base}/api/study`)).json()) as PublicStudy;
  // The first page: required demographics get an answer, the others are left empty.
  const demographics = Object.fromEntries(
    study.demographics
      .filter((d) => d.required)
      .map((d) => [
        d.id,
        d.type === 'number'
          ? Math.max(d.min ?? 30, Math.min(d.max ?? 30, 30))
          : d.type === 'choice'
            ? d.options![0]!
            : 'somewhere',
      ]),
  );
  // Sent once: unlike an answer, a second try would make a second participant.
  const start = await post(`${base}/api/participants`, { consent: true, demographics }, 1);
  if (start.status !== 201) throw new Error(`POST /api/participants: ${start.status} ${JSON.stringify(start.data)}`);
  const id = start.data.id as string;
  const trials = start.data.trials as ApiTrial[];
  const latencies: number[] = [];
  const acknowledged: string[] = [];
  for (const trial of trials.slice(0, limit)) {
    const think = thinkMs[0] + random() * (thinkMs[1] - thinkMs[0]);
    if (think > 0) await new Promise((r) => setTimeout(r, think));
    const answer = {
      answerId: randomUUID(),
      participantId: id,
      position: trial.position,
      token: trial.token,
      response: plausibleResponse(study.question, trial, random),
      ...(study.intensity && {
        intensity: study.intensity.min + Math.floor(random() * (study.intensity.max - study.intensity.min + 1)),
      }),
      rtMs: 900 + Math.round(random() * 4000),
      display: SIMULATED_DISPLAY,
    };
    const t0 = performance.now();
    const res = await post(`${base}/api/answers`, answer);
    // 200: a resend of an answer whose first response was lost, stored once.
    if (res.status !== 201 && !(res.status === 200 && res.data.duplicate === true))
      throw new Error(`POST /api/answers: ${res.status} ${JSON.stringify(res.data)}`);
    latencies.push(performance.now() - t0);
    acknowledged.push(answer.answerId);
  }
  return { participantId: id, latencies, acknowledged };
}

/** `count` participants at once, each answering `perParticipant` trials. */
export async function simulateCrowd(
  base: string,
  count: number,
  perParticipant: number,
  seed = 1,
  thinkMs: readonly [number, number] = [0, 0],
): Promise<SimulationResult[]> {
  return Promise.all(
    Array.from({ length: count }, (_, i) =>
      simulateParticipant(base, hashSeed(`${seed}:${i}`), perParticipant, thinkMs),
    ),
  );
}

export function percentile(values: readonly number[], p: number): number {
  const s = [...values].sort((a, b) => a - b);
  if (!s.length) return 0;
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil((p / 100) * s.length) - 1))]!;
}
