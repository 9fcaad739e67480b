// The participant's answer: a button or a key, timed by its input event (event.timeStamp, when
// the browser received it), not by when a handler happened to run.
import type { TrialPlan } from './read-trial.js';
import type { Stage } from './stage.js';

export interface Answer {
  /** The choice's label, the rating's number, or the key. */
  readonly response: string | number;
  readonly source: 'button' | 'key';
  /** The input event's timestamp (ms, performance.now() clock). */
  readonly at: number;
}

/** The answer a button or key index stands for: the choice's label, or the rating's number. */
function option(plan: TrialPlan, i: number): string | number {
  return plan.rating ? plan.rating.min + i : plan.options[i]!;
}

/**
 * Listens for answers on `stage`'s buttons and the plan's keys (compared as jsPsych compares
 * keys); calls `onAnswer` for each. Returns the function that stops listening.
 */
export function listenForAnswers(
  stage: Stage,
  plan: TrialPlan,
  compareKeys: (a: string, b: string) => boolean,
  onAnswer: (a: Answer) => void,
): () => void {
  const onKey = (e: KeyboardEvent): void => {
    if (e.repeat || plan.keys === 'NO_KEYS') return;
    if (plan.keys === 'ALL_KEYS') return onAnswer({ response: e.key, source: 'key', at: e.timeStamp });
    const i = plan.keys.findIndex((k) => compareKeys(e.key, k));
    if (i >= 0) onAnswer({ response: plan.options.length ? option(plan, i) : e.key, source: 'key', at: e.timeStamp });
  };
  const onClick = (e: MouseEvent): void => {
    const button = (e.target as Element | null)?.closest?.('button[data-choice]');
    if (button instanceof HTMLElement && stage.responses.contains(button))
      onAnswer({ response: option(plan, Number(button.dataset.choice)), source: 'button', at: e.timeStamp });
  };
  // In the capture phase: the keydown jsPsych's simulation sends to its display does not bubble.
  document.addEventListener('keydown', onKey, true);
  stage.responses.addEventListener('click', onClick);
  return () => {
    document.removeEventListener('keydown', onKey, true);
    stage.responses.removeEventListener('click', onClick);
  };
}
