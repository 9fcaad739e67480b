// The plugin's parameter checks, in Node: what a trial plan holds, and the refusals, each naming
// the parameter and what would do.
import { describe, expect, it } from 'vitest';
import { readTrial, TrialError } from '../src/read-trial.js';

/** A trial as jsPsych hands it over: the declared defaults, then the trial's own values. */
const trial = (own: Record<string, unknown>) => ({
  face: 'default',
  facedata: [],
  emotions: {},
  mood: null,
  exaggeration: 1,
  fade: 0,
  size: 300,
  label: 'face',
  prompt: null,
  choices: [],
  keys: 'NO_KEYS',
  rating: null,
  stimulus_duration: null,
  trial_duration: null,
  response_ends_trial: true,
  fixation_duration: 0,
  fixation: '+',
  mask: null,
  mask_duration: null,
  ...own,
});

const refusal = (own: Record<string, unknown>): TrialError => {
  try {
    readTrial(trial(own));
  } catch (e) {
    if (e instanceof TrialError) return e;
    throw e;
  }
  throw new Error(`accepted: ${JSON.stringify(own)}`);
};

describe('readTrial', () => {
  it('reads choices with one key each, a rating as its points, and a timed exposure with a mask', () => {
    const p = readTrial(
      trial({
        emotions: { joy: 0.75 },
        choices: ['yes', 'no'],
        keys: ['f', 'j'],
        stimulus_duration: 150,
        mask: true,
        mask_duration: 200,
      }),
    );
    expect(p).toMatchObject({
      face: 'default',
      emotions: { joy: 0.75 },
      options: ['yes', 'no'],
      keys: ['f', 'j'],
      stimulusDuration: 150,
      mask: true,
      maskDuration: 200,
      rating: null,
    });
    const r = readTrial(trial({ rating: { min: 1, max: 5, max_label: 'very' }, face: 'rosa' }));
    expect(r.options).toEqual(['1', '2', '3', '4', '5']);
    expect(r.rating).toEqual({ min: 1, max: 5, minLabel: null, maxLabel: 'very' });
    expect(r.face).toBe('rosa');
    // Facedata URLs win over a face's name, as the element's attributes do.
    expect(readTrial(trial({ face: 'rosa', facedata: ['a.xml', 'b.xml'], keys: 'ALL_KEYS' }))).toMatchObject({
      face: null,
      facedata: ['a.xml', 'b.xml'],
      keys: 'ALL_KEYS',
    });
  });

  it.each([
    [{ emotions: 'joy:0.75', choices: ['a'] }, 'emotions', 'give an object such as { joy: 0.75'],
    [{ emotions: { joy: 1.5 }, choices: ['a'] }, 'emotions', 'joy: 1.5 is not a value from 0 to 1'],
    [{ emotions: { joy: 0.5 }, mood: [0.5, 0.2], choices: ['a'] }, 'mood', 'give emotions or mood, not both'],
    [{ mood: [2, 0], choices: ['a'] }, 'mood', 'two numbers from -1 to 1'],
    [{ choices: ['a', 'b', 'c'], keys: ['f', 'j'] }, 'keys', 'one key per choice (3 choices, 2 keys)'],
    [{ rating: { min: 1, max: 5 }, keys: ['1'] }, 'keys', 'one key per point of the rating (5 points, 1 keys)'],
    [{ rating: { min: 3, max: 1 } }, 'rating', 'min < max'],
    [{ rating: { min: 1, max: 5 }, choices: ['a'] }, 'rating', 'choices or a rating, not both'],
    [{}, 'choices', 'no way to end'],
    [{ choices: ['a'], stimulus_duration: -5 }, 'stimulus_duration', '-5 is not a number of milliseconds'],
    [{ choices: ['a'], mask: true }, 'mask', 'give a stimulus_duration too'],
    [{ choices: ['a'], stimulus_duration: 100, mask: 3 }, 'mask', 'give true (a noise mask) or HTML'],
    [{ choices: ['a'], response_ends_trial: false }, 'response_ends_trial', 'it would never end'],
    [{ choices: ['a'], fade: 90 }, 'fade', '90 is not a fade in seconds (0 to 60)'],
    [{ choices: ['a'], exaggeration: 3 }, 'exaggeration', '(0 to 2)'],
    [{ choices: ['a'], size: 0 }, 'size', 'a width in CSS pixels'],
    [{ choices: ['a'], facedata: 'face.xml' }, 'facedata', 'not a list of Facedata URLs'],
    [{ choices: ['a'], keys: 5 }, 'keys', '"ALL_KEYS" or "NO_KEYS"'],
  ])('refuses %j, naming %s', (own, parameter, words) => {
    const e = refusal(own);
    expect(e.parameter).toBe(parameter);
    expect(e.message).toContain(`grimace-face plugin: ${parameter}: `);
    expect(e.message).toContain(words);
  });
});
