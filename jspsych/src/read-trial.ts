// A trial's parameters, as jsPsych resolved them, checked and turned into the plan the plugin
// runs. Pure and DOM-free: every refusal is a TrialError that names the parameter and says what
// would do, in the researcher's words. Whether the face knows the emotion names is checked later,
// against the face once it has loaded (see plugin.ts).

/** A bad trial parameter. `parameter` is its name in the trial description. */
export class TrialError extends Error {
  override readonly name = 'TrialError';
  constructor(
    readonly parameter: string,
    message: string,
  ) {
    super(`grimace-face plugin: ${parameter}: ${message}`);
  }
}

export type Keys = 'ALL_KEYS' | 'NO_KEYS' | readonly string[];

export interface RatingScale {
  readonly min: number;
  readonly max: number;
  readonly minLabel: string | null;
  readonly maxLabel: string | null;
}

export interface TrialPlan {
  /** A built-in face's name, or null when `facedata` gives the face. */
  readonly face: string | null;
  readonly facedata: readonly string[];
  readonly emotions: Readonly<Record<string, number>>;
  readonly mood: readonly [number, number] | null;
  readonly exaggeration: number;
  /** Seconds, as asked for (the plugin plays 0 under reduced motion). */
  readonly fade: number;
  readonly size: number;
  readonly label: string;
  readonly prompt: string | null;
  /** The answers offered as buttons: the choices' labels, or the rating's numbers as text. */
  readonly options: readonly string[];
  readonly rating: RatingScale | null;
  readonly keys: Keys;
  readonly stimulusDuration: number | null;
  readonly trialDuration: number | null;
  readonly responseEndsTrial: boolean;
  readonly fixationDuration: number;
  readonly fixation: string;
  /** null: no mask; true: the noise mask; a string: HTML. */
  readonly mask: true | string | null;
  readonly maskDuration: number | null;
}

const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const show = (v: unknown): string =>
  typeof v === 'string' ? JSON.stringify(v) : typeof v === 'object' && v !== null ? JSON.stringify(v) : String(v);

function milliseconds(name: string, v: unknown, { nullable }: { nullable: boolean }): number | null {
  if (v === null || v === undefined) {
    if (nullable) return null;
    throw new TrialError(name, 'give a number of milliseconds');
  }
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0)
    throw new TrialError(name, `${show(v)} is not a number of milliseconds (0 or more${nullable ? ', or null' : ''})`);
  return v;
}

function number(name: string, v: unknown, min: number, max: number, what: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < min || v > max)
    throw new TrialError(name, `${show(v)} is not ${what} (${min} to ${max})`);
  return v;
}

function text(name: string, v: unknown, nullable: boolean): string | null {
  if ((v === null || v === undefined) && nullable) return null;
  if (typeof v !== 'string') throw new TrialError(name, `${show(v)} is not text`);
  return v;
}

/** jsPsych's resolved trial parameters → the plan, or a TrialError. */
export function readTrial(t: Record<string, unknown>): TrialPlan {
  const facedata = t.facedata ?? [];
  if (!Array.isArray(facedata) || facedata.some((u) => typeof u !== 'string' || u.trim() === '')) {
    throw new TrialError(
      'facedata',
      `${show(facedata)} is not a list of Facedata URLs (e.g. ["face/muscles.xml", "face/features.xml"])`,
    );
  }
  const face = facedata.length ? null : text('face', t.face ?? 'default', false)!.trim() || 'default';

  const emotionsGiven = t.emotions ?? {};
  if (!isRecord(emotionsGiven)) {
    throw new TrialError(
      'emotions',
      `${show(emotionsGiven)} is not an emotion set; give an object such as { joy: 0.75, surprise: 0.5 }`,
    );
  }
  const emotions: Record<string, number> = {};
  for (const [name, value] of Object.entries(emotionsGiven)) {
    if (typeof value !== 'number' || !Number.isFinite(value) || value < 0 || value > 1)
      throw new TrialError('emotions', `${name}: ${show(value)} is not a value from 0 to 1`);
    emotions[name] = value;
  }
  let mood: [number, number] | null = null;
  if (t.mood !== null && t.mood !== undefined) {
    const m = t.mood;
    if (
      !Array.isArray(m) ||
      m.length !== 2 ||
      m.some((x) => typeof x !== 'number' || !Number.isFinite(x) || x < -1 || x > 1)
    ) {
      throw new TrialError('mood', `${show(m)} is not [valence, arousal], two numbers from -1 to 1`);
    }
    mood = [m[0] as number, m[1] as number];
    if (Object.values(emotions).some((v) => v > 0))
      throw new TrialError('mood', 'give emotions or mood, not both: which one the face shows would be a guess');
  }

  const choices = t.choices ?? [];
  if (!Array.isArray(choices) || choices.some((c) => typeof c !== 'string'))
    throw new TrialError('choices', `${show(choices)} is not a list of button labels`);
  let rating: RatingScale | null = null;
  if (t.rating !== null && t.rating !== undefined) {
    const r = t.rating;
    if (!isRecord(r))
      throw new TrialError(
        'rating',
        `${show(r)} is not a scale; give { min: 1, max: 7, min_label: "not at all", max_label: "very" }`,
      );
    const min = r.min ?? 1;
    const max = r.max;
    if (
      !Number.isInteger(min) ||
      !Number.isInteger(max) ||
      (max as number) <= (min as number) ||
      (max as number) - (min as number) > 20
    ) {
      throw new TrialError(
        'rating',
        `min ${show(min)} and max ${show(max)} must be whole numbers with min < max, at most 21 points`,
      );
    }
    if (choices.length) throw new TrialError('rating', 'give choices or a rating, not both');
    rating = {
      min: min as number,
      max: max as number,
      minLabel: text('rating.min_label', r.min_label, true),
      maxLabel: text('rating.max_label', r.max_label, true),
    };
  }
  const options = rating
    ? Array.from({ length: rating.max - rating.min + 1 }, (_, i) => String(rating!.min + i))
    : (choices as string[]);

  const keysGiven = t.keys ?? 'NO_KEYS';
  let keys: Keys;
  if (keysGiven === 'ALL_KEYS' || keysGiven === 'NO_KEYS') keys = keysGiven;
  else if (typeof keysGiven === 'string' && keysGiven.length > 0) keys = [keysGiven];
  else if (Array.isArray(keysGiven) && keysGiven.every((k) => typeof k === 'string' && k.length > 0))
    keys = keysGiven as string[];
  else
    throw new TrialError('keys', `${show(keysGiven)} is not a list of keys (e.g. ["f", "j"]), "ALL_KEYS" or "NO_KEYS"`);
  if (Array.isArray(keys) && options.length && keys.length !== options.length) {
    throw new TrialError(
      'keys',
      `give one key per ${rating ? 'point of the rating' : 'choice'} (${options.length} ${rating ? 'points' : 'choices'}, ${keys.length} keys), so each key means one answer`,
    );
  }

  const stimulusDuration = milliseconds('stimulus_duration', t.stimulus_duration, { nullable: true });
  const trialDuration = milliseconds('trial_duration', t.trial_duration, { nullable: true });
  if (options.length === 0 && keys === 'NO_KEYS' && trialDuration === null) {
    throw new TrialError('choices', 'this trial has no way to end: give choices, a rating, keys or a trial_duration');
  }
  if (t.response_ends_trial === false && trialDuration === null) {
    throw new TrialError(
      'response_ends_trial',
      'an answer does not end this trial and there is no trial_duration: it would never end',
    );
  }
  let mask: true | string | null = null;
  if (t.mask === true) mask = true;
  else if (typeof t.mask === 'string') mask = t.mask;
  else if (t.mask !== null && t.mask !== undefined && t.mask !== false)
    throw new TrialError('mask', `${show(t.mask)} is not a mask: give true (a noise mask) or HTML`);
  if (mask !== null && stimulusDuration === null)
    throw new TrialError('mask', 'a mask follows a timed exposure: give a stimulus_duration too');

  return {
    face,
    facedata: facedata as string[],
    emotions,
    mood,
    exaggeration: number('exaggeration', t.exaggeration ?? 1, 0, 2, 'an exaggeration'),
    fade: number('fade', t.fade ?? 0, 0, 60, 'a fade in seconds'),
    size: number('size', t.size ?? 300, 20, 4000, 'a width in CSS pixels'),
    label: text('label', t.label ?? 'face', false)!,
    prompt: text('prompt', t.prompt, true),
    options,
    rating,
    keys,
    stimulusDuration,
    trialDuration,
    responseEndsTrial: t.response_ends_trial !== false,
    fixationDuration: milliseconds('fixation_duration', t.fixation_duration ?? 0, { nullable: false })!,
    fixation: text('fixation', t.fixation ?? '+', false)!,
    mask,
    maskDuration: milliseconds('mask_duration', t.mask_duration, { nullable: true }),
  };
}
