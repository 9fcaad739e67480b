// What the trial puts on the page: the stage (the face, and where the fixation and the mask go,
// all in the face's box), the prompt and the answer buttons. Everything starts hidden; the
// plugin shows each part in a frame callback. Nothing here names the expression shown: the face
// carries only the neutral label it is given.
import type { TrialPlan } from './read-trial.js';

/** The parts of the page that the plugin switches on and off. */
export interface Stage {
  readonly root: HTMLElement;
  readonly box: HTMLElement;
  readonly face: HTMLElement;
  readonly fixation: HTMLElement | null;
  readonly mask: HTMLElement | null;
  /** The prompt and the answer buttons: they appear with the face. */
  readonly answer: HTMLElement;
  readonly responses: HTMLElement;
  /** The answer buttons, in the order of the plan's options. */
  readonly buttons: readonly HTMLButtonElement[];
}

const STYLE_ID = 'grimace-face-jspsych-style';
const CSS = `
.grimace-trial { display: flex; flex-direction: column; align-items: center; gap: 12px; }
.grimace-stage { position: relative; }
.grimace-stage > * { position: absolute; inset: 0; width: 100%; height: 100%; visibility: hidden; }
.grimace-fixation { display: flex; align-items: center; justify-content: center; font-size: 48px; line-height: 1; user-select: none; }
.grimace-mask > canvas { width: 100%; height: 100%; display: block; }
.grimace-answer { visibility: hidden; display: flex; flex-direction: column; align-items: center; gap: 12px; }
.grimace-responses { display: flex; flex-wrap: wrap; justify-content: center; align-items: center; gap: 4px; }
.grimace-responses .jspsych-btn { margin: 4px; min-width: 44px; min-height: 44px; }
.grimace-rating { display: grid; grid-template-columns: auto auto; gap: 4px 0; justify-content: center; }
.grimace-rating .grimace-points { grid-column: 1 / -1; display: flex; gap: 4px; justify-content: center; }
.grimace-rating .jspsych-btn { margin: 0; min-width: 40px; padding: 8px 4px; }
.grimace-scale-label { font-size: 0.9em; text-align: left; }
.grimace-scale-label.max { text-align: right; }
.grimace-error { color: #a00; max-width: 40em; }
`;

function ensureStyle(): void {
  if (document.getElementById(STYLE_ID)) return;
  const style = document.createElement('style');
  style.id = STYLE_ID;
  style.textContent = CSS;
  document.head.append(style);
}

function div(cls: string, attrs: Record<string, string> = {}): HTMLDivElement {
  const el = document.createElement('div');
  el.className = cls;
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  return el;
}

/** A grey noise the size of the face box, drawn once, in blocks of about 6 CSS px. */
function noiseMask(width: number, height: number): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  const cell = 6;
  const cols = Math.max(1, Math.ceil(width / cell));
  const rows = Math.max(1, Math.ceil(height / cell));
  canvas.width = cols;
  canvas.height = rows;
  canvas.style.imageRendering = 'pixelated';
  const ctx = canvas.getContext('2d');
  if (ctx) {
    const img = ctx.createImageData(cols, rows);
    for (let i = 0; i < cols * rows; i++) {
      const v = Math.floor(Math.random() * 256);
      img.data.set([v, v, v, 255], i * 4);
    }
    ctx.putImageData(img, 0, 0);
  }
  return canvas;
}

/** Builds the trial's page in `display` (replacing what was there) with every part hidden. */
export function buildStage(display: HTMLElement, plan: TrialPlan): Stage {
  ensureStyle();
  const root = div('grimace-trial');
  const box = div('grimace-stage');
  // The width the study asked for, smaller on a small screen (at most 90 % of its width, and
  // half its height, leaving room for the answers on a phone); the height follows (5:6). Whole
  // CSS pixels, so that scrolling the face into view shows all of it.
  const width = Math.floor(
    Math.min(plan.size, 0.9 * document.documentElement.clientWidth, (0.5 * window.innerHeight * 5) / 6),
  );
  box.style.width = `${width}px`;
  box.style.height = `${Math.round((width * 6) / 5)}px`;
  const face = document.createElement('grimace-face');
  face.setAttribute('role', 'img');
  face.setAttribute('aria-label', plan.label);
  box.append(face);

  let fixation: HTMLElement | null = null;
  if (plan.fixationDuration > 0) {
    fixation = div('grimace-fixation', { 'aria-hidden': 'true' });
    fixation.innerHTML = plan.fixation;
    box.append(fixation);
  }
  let mask: HTMLElement | null = null;
  if (plan.mask !== null) {
    mask = div('grimace-mask', { 'aria-hidden': 'true' });
    if (typeof plan.mask === 'string') mask.innerHTML = plan.mask;
    box.append(mask);
  }
  const answer = div('grimace-answer');
  root.append(box, answer);

  if (plan.prompt !== null) {
    const prompt = div('grimace-prompt');
    prompt.innerHTML = plan.prompt;
    answer.append(prompt);
  }
  const responses = div('grimace-responses');
  const buttons = plan.options.map((label, i) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'jspsych-btn';
    b.dataset.choice = String(i);
    b.textContent = label;
    return b;
  });
  if (plan.rating) {
    // The points in one row, the end labels under its ends.
    const points = div('grimace-points');
    points.append(...buttons);
    const rating = div('grimace-rating');
    rating.append(points, scaleLabel(plan.rating.minLabel ?? '', 'min'), scaleLabel(plan.rating.maxLabel ?? '', 'max'));
    responses.append(rating);
  } else responses.append(...buttons);
  if (buttons.length) answer.append(responses);

  display.replaceChildren(root);
  if (mask && plan.mask === true) {
    const r = box.getBoundingClientRect();
    mask.append(noiseMask(r.width, r.height));
  }
  return { root, box, face, fixation, mask, answer, responses, buttons };
}

function scaleLabel(text: string, end: 'min' | 'max'): HTMLSpanElement {
  const s = document.createElement('span');
  s.className = `grimace-scale-label ${end}`;
  s.textContent = text;
  return s;
}

/** Shows or hides one part of the stage (call it in a frame callback). */
export function setShown(el: HTMLElement | null, shown: boolean): void {
  if (el) el.style.visibility = shown ? 'visible' : 'hidden';
}

/** Replaces the trial's page with the error, for the researcher trying the experiment. */
export function showError(display: HTMLElement, message: string): void {
  ensureStyle();
  const p = document.createElement('p');
  p.className = 'grimace-error';
  p.setAttribute('role', 'alert');
  p.textContent = message;
  display.replaceChildren(p);
}
