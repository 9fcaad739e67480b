// jsPsych's simulation modes (jsPsych.simulate(timeline, mode)): "data-only" makes a trial's data
// without showing anything; "visual" runs the trial on the page and answers it as a participant
// would, after the simulated response time, by key or by clicking the button.
import type { JsPsych } from 'jspsych';
import type { TrialPlan } from './read-trial.js';

/** A simulated answer: the response, where it came from, and its rt (null: no answer). */
export interface SimulatedAnswer {
  readonly response: string | number | null;
  readonly source: 'button' | 'key' | null;
  /** The key to press, or the index of the button to click. */
  readonly key: string | null;
  readonly button: number | null;
  readonly rt: number | null;
}

/**
 * An answer the trial would accept, at a response time drawn as jsPsych's plugins draw it;
 * `given` (simulation_options.data) sets the rt, and the response when it is one of the answers.
 */
export function simulatedAnswer(
  jsPsych: JsPsych,
  plan: TrialPlan,
  given: Record<string, unknown> = {},
): SimulatedAnswer {
  const drawn = drawAnswer(jsPsych, plan);
  const rt = typeof given.rt === 'number' ? Math.round(given.rt) : drawn.rt;
  const i = plan.options.findIndex(
    (o, i) => o === given.response || (plan.rating && plan.rating.min + i === given.response),
  );
  if (i < 0) return { ...drawn, rt };
  const response = plan.rating ? plan.rating.min + i : plan.options[i]!;
  return Array.isArray(plan.keys)
    ? { response, source: 'key', key: plan.keys[i]!, button: null, rt }
    : { response, source: 'button', key: null, button: i, rt };
}

function drawAnswer(jsPsych: JsPsych, plan: TrialPlan): SimulatedAnswer {
  const rt = Math.round(jsPsych.randomization.sampleExGaussian(600, 100, 1 / 200, true));
  const options = plan.options.length;
  if (Array.isArray(plan.keys) && plan.keys.length) {
    const i = Math.floor(Math.random() * plan.keys.length);
    const key = plan.keys[i]!;
    return {
      response: options ? (plan.rating ? plan.rating.min + i : plan.options[i]!) : key,
      source: 'key',
      key,
      button: null,
      rt,
    };
  }
  if (options) {
    const i = Math.floor(Math.random() * options);
    return {
      response: plan.rating ? plan.rating.min + i : plan.options[i]!,
      source: 'button',
      key: null,
      button: i,
      rt,
    };
  }
  if (plan.keys === 'ALL_KEYS') {
    const key = jsPsych.pluginAPI.getValidKey('ALL_KEYS') as string;
    return { response: key, source: 'key', key, button: null, rt };
  }
  return { response: null, source: null, key: null, button: null, rt: null };
}

/** The data of a trial simulated without a page: what needs the page (sizes, frames) is null. */
export function simulatedData(plan: TrialPlan, answer: SimulatedAnswer): Record<string, unknown> {
  const late = answer.rt !== null && plan.trialDuration !== null && answer.rt > plan.trialDuration;
  return {
    response: late ? null : answer.response,
    response_source: late ? null : answer.source,
    rt: late ? null : answer.rt,
    face: plan.face ?? plan.facedata.join(' '),
    emotions: plan.emotions,
    mood: plan.mood,
    exaggeration: plan.exaggeration,
    fade: plan.fade,
    expression_arrived: null,
    stimulus_onset: null,
    stimulus_duration: plan.stimulusDuration,
    exposure_frames: null,
    exposure_ms: null,
    frame_interval: null,
    face_width_css: null,
    face_height_css: null,
    face_width_device: null,
    face_height_device: null,
    viewport_width: null,
    viewport_height: null,
    device_pixel_ratio: null,
    face_in_view: null,
  };
}
