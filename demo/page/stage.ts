// The controls under the big face: Random and Reset, the fade and the exaggeration, and the
// switches for gaze and life (the element's `gaze="pointer"` and `alive`, loaded on first use).
import type { GrimaceFaceElement } from '../../src/index.js';
import { clampExaggeration, type Percents } from '../state.js';
import { $ } from './dom.js';
import type { DemoModel } from './model.js';

export interface StageControls {
  /** Seconds that Random, Reset and the presets fade over. */
  fade(): number;
  /** Percent, 0–200. */
  exaggeration(): number;
  /** Sets the exaggeration (percent) on the slider and the big face, over `fadeTime` seconds. */
  setExaggeration(percent: number, fadeTime?: number): void;
  /** Shows the fade's and the exaggeration's values. */
  show(): void;
}

export interface StageEvents {
  /** Shows an expression, fading over `fadeTime` seconds. */
  apply(values: Percents, fadeTime: number): void;
  /** The values or a setting changed: the page shows them. */
  refresh(): void;
  /** The exaggeration was set (percent), for the other faces. */
  exaggerated(percent: number): void;
}

export function createStageControls(model: DemoModel, faceEl: GrimaceFaceElement, on: StageEvents): StageControls {
  const fadeInput = $<HTMLInputElement>('#fade');
  const fadeOutput = $<HTMLOutputElement>('#fade-value');
  const exaggerationInput = $<HTMLInputElement>('#exaggeration');
  const exaggerationOutput = $<HTMLOutputElement>('#exaggeration-value');
  const followInput = $<HTMLInputElement>('#follow');
  const aliveInput = $<HTMLInputElement>('#alive');
  const fade = (): number => fadeInput.valueAsNumber || 0;
  const exaggeration = (): number => clampExaggeration(exaggerationInput.valueAsNumber);

  function showFade(): void {
    fadeOutput.textContent = `${fade().toFixed(1)} s`;
    fadeInput.style.setProperty('--fill', `${(fade() / Number(fadeInput.max)) * 100}%`);
  }

  function showExaggeration(): void {
    const x = exaggeration();
    exaggerationOutput.textContent = `${x} %`;
    exaggerationInput.style.setProperty('--fill', `${(x / Number(exaggerationInput.max)) * 100}%`);
    exaggerationInput.setAttribute('aria-valuetext', `${x} %`);
  }

  function setExaggeration(percent: number, fadeTime = 0): void {
    const x = clampExaggeration(percent);
    if (exaggerationInput.valueAsNumber !== x) exaggerationInput.value = String(x);
    faceEl.setExaggeration(x / 100, fadeTime);
    on.exaggerated(x);
    showExaggeration();
  }

  fadeInput.addEventListener('input', () => {
    showFade();
    on.refresh();
  });
  exaggerationInput.addEventListener('input', () => {
    faceEl.setExaggeration(exaggeration() / 100, 0);
    showExaggeration();
    on.refresh();
  });
  // The other faces follow when the slider is let go (not at every step of a drag).
  exaggerationInput.addEventListener('change', () => setExaggeration(exaggeration()));

  $('#random').addEventListener('click', () => {
    model.showSet(faceEl.setRandomEmotion(fade()));
    on.refresh();
  });
  $('#reset').addEventListener('click', () => on.apply({}, fade()));

  followInput.addEventListener('change', () => {
    if (followInput.checked) faceEl.setAttribute('gaze', 'pointer');
    else faceEl.removeAttribute('gaze');
  });
  aliveInput.addEventListener('change', () => faceEl.toggleAttribute('alive', aliveInput.checked));

  return {
    fade,
    exaggeration,
    setExaggeration,
    show() {
      showFade();
      showExaggeration();
    },
  };
}
