// The jsPsych plugin: one grimace-face stimulus per trial, with the study kit's rules. The face
// is loaded and drawn, hidden, before it is shown (no other face flashes first; a fade starts
// neutral and morphs); it appears in a frame callback, and that frame's timestamp starts the
// response-time clock; a timed exposure ends on a frame too, and the frames it lasted are
// recorded; the data say what was shown (the face, its values, the fade played, its size).
import type { JsPsych, JsPsychPlugin, TrialType } from 'jspsych';
import type { GrimaceFaceElement } from 'grimace-face';
import { info } from './info.js';
import { listenForAnswers, type Answer } from './answers.js';
import { measureFrameInterval } from './frames.js';
import { present } from './present.js';
import { readTrial, TrialError, type TrialPlan } from './read-trial.js';
import { simulatedAnswer, simulatedData } from './simulate.js';
import { buildStage, showError } from './stage.js';

type Info = typeof info;

/** How long a trial waits for the page to define <grimace-face> before saying what is missing. */
const DEFINE_TIMEOUT_MS = 10_000;

export default class GrimaceFacePlugin implements JsPsychPlugin<Info> {
  static readonly info = info;

  constructor(private readonly jsPsych: JsPsych) {}

  trial(display: HTMLElement, trial: TrialType<Info>, onLoad?: () => void): Promise<Record<string, unknown>> {
    const built: { root?: HTMLElement } = {};
    return runTrial(
      this.jsPsych,
      display,
      trial as unknown as Record<string, unknown>,
      onLoad ?? (() => {}),
      built,
    ).catch((e: unknown) => {
      const error = e instanceof Error ? e : new Error(String(e));
      // Shown unless jsPsych has moved on (the trial was ended while its face loaded).
      if (!built.root || built.root.isConnected) showError(display, error.message);
      throw error;
    });
  }

  /** jsPsych.simulate(): "data-only" makes the data without a page; "visual" answers the real trial. */
  async simulate(
    trial: TrialType<Info>,
    mode: 'data-only' | 'visual',
    options: { data?: Record<string, unknown> },
    onLoad?: () => void,
  ): Promise<Record<string, unknown>> {
    const params = trial as unknown as Record<string, unknown>;
    const plan = readTrial(params);
    const answer = simulatedAnswer(this.jsPsych, plan, options.data);
    if (mode === 'data-only') {
      onLoad?.();
      const data = this.jsPsych.pluginAPI.mergeSimulationData(simulatedData(plan, answer), options);
      this.jsPsych.pluginAPI.ensureSimulationDataConsistency(params, data);
      return data;
    }
    const display = this.jsPsych.getDisplayElement();
    return this.trial(display, trial, () => {
      onLoad?.();
      if (answer.rt === null) return;
      const api = this.jsPsych.pluginAPI;
      if (answer.key !== null) api.pressKey(answer.key, answer.rt);
      else
        api.clickTarget(display.querySelectorAll('.grimace-responses button[data-choice]')[answer.button!]!, answer.rt);
    });
  }
}

function elementDefined(): Promise<void> {
  if (customElements.get('grimace-face')) return Promise.resolve();
  return new Promise((resolve, reject) => {
    const timer = setTimeout(
      () =>
        reject(
          new TrialError(
            'face',
            'the <grimace-face> element is not defined on this page: load grimace-face\'s dist/grimace-face.element.js with <script type="module">, or import "@grimace-face/jspsych" in a bundle',
          ),
        ),
      DEFINE_TIMEOUT_MS,
    );
    customElements.whenDefined('grimace-face').then(() => {
      clearTimeout(timer);
      resolve();
    }, reject);
  });
}

async function loadFace(face: GrimaceFaceElement, plan: TrialPlan): Promise<void> {
  try {
    if (plan.facedata.length) await face.loadFacedata(plan.facedata);
    else if (plan.face !== 'default')
      await face.grimace.loadBuiltInFace(plan.face as Parameters<GrimaceFaceElement['grimace']['loadBuiltInFace']>[0]);
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    if (plan.facedata.length) throw new TrialError('facedata', message);
    throw new TrialError(
      'face',
      e instanceof TypeError ? `${JSON.stringify(plan.face)} is not a built-in face: ${message}` : message,
    );
  }
}

/** The expression the plan asks for, set at once (it throws, changing nothing, on a name the face does not know). */
function setExpression(face: GrimaceFaceElement, plan: TrialPlan, fade: number): void {
  try {
    if (plan.mood) face.setMood(plan.mood[0], plan.mood[1], fade);
    else face.setEmotion(plan.emotions, fade);
  } catch (e) {
    throw new TrialError(plan.mood ? 'mood' : 'emotions', e instanceof Error ? e.message : String(e));
  }
}

/** A label that names an emotion of the face would tell a screen-reader user the answer. */
function checkLabel(face: GrimaceFaceElement, plan: TrialPlan): void {
  const words = plan.label.toLowerCase().split(/[^\p{L}\p{N}]+/u);
  const named = [...face.emotionLabels, ...face.expressions].find((n) => words.includes(n.toLowerCase()));
  if (named)
    throw new TrialError(
      'label',
      `${JSON.stringify(plan.label)} names "${named}": give the face a neutral label, such as "face"`,
    );
}

const reducedMotion = (): boolean =>
  typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
const round = (x: number, digits = 2): number => Math.round(x * 10 ** digits) / 10 ** digits;

async function runTrial(
  jsPsych: JsPsych,
  display: HTMLElement,
  params: Record<string, unknown>,
  onLoad: () => void,
  built: { root?: HTMLElement },
): Promise<Record<string, unknown>> {
  const plan = readTrial(params);
  await elementDefined();
  const stage = buildStage(display, plan);
  built.root = stage.root;
  const face = stage.face as GrimaceFaceElement;

  // Load and draw the face while it is hidden: the default face it starts with never shows.
  await loadFace(face, plan);
  checkLabel(face, plan);
  face.setExaggeration(plan.exaggeration, 0);
  setExpression(face, plan, 0); // checks the names against this face
  const shown = face.getEmotion();
  const fade = reducedMotion() ? 0 : plan.fade;
  if (fade > 0) face.resetEmotion(0); // the fade starts neutral, on the first visible frame
  stage.box.scrollIntoView({ block: 'nearest', inline: 'nearest' });
  // A few frames with the face drawn and laid out (hidden), which also measure the display.
  const interval = await measureFrameInterval();
  if (!stage.root.isConnected) return {}; // jsPsych ended the trial while the face was being drawn

  return new Promise((resolve) => {
    let arrived: number | null = fade > 0 ? null : 0;
    let answer: Answer | null = null;
    let screen: Record<string, unknown> = {};
    let ended = false;

    const shows = present(stage, plan, interval, (onset) => {
      if (fade > 0) setExpression(face, plan, fade);
      screen = measure(stage.face);
      if (plan.trialDuration !== null)
        jsPsych.pluginAPI.setTimeout(end, Math.max(0, plan.trialDuration - (performance.now() - onset)));
      onLoad();
    });
    const onArrive = (e: Event): void => {
      if (arrived === null && !Number.isNaN(shows.onset)) arrived = round(e.timeStamp - shows.onset, 1);
    };
    face.addEventListener('emotionset', onArrive);
    const stopListening = listenForAnswers(
      stage,
      plan,
      (a, b) => jsPsych.pluginAPI.compareKeys(a, b),
      (a) => {
        // The first answer after the onset counts (input queued before the face appeared does not).
        if (answer || ended || Number.isNaN(shows.onset) || a.at < shows.onset) return;
        answer = a;
        for (const b of stage.buttons) b.disabled = true;
        if (plan.responseEndsTrial) end();
      },
    );

    function end(): void {
      if (ended) return;
      ended = true;
      shows.stop();
      stopListening();
      face.removeEventListener('emotionset', onArrive);
      jsPsych.pluginAPI.clearAllTimeouts();
      const a = answer as Answer | null;
      const exposure = shows.exposure;
      resolve({
        response: a ? a.response : null,
        response_source: a ? a.source : null,
        rt: a ? Math.round(a.at - shows.onset) : null,
        face: plan.face ?? plan.facedata.join(' '),
        emotions: shown,
        mood: plan.mood,
        exaggeration: plan.exaggeration,
        fade,
        expression_arrived: arrived,
        stimulus_onset: round(shows.onset, 3),
        stimulus_duration: plan.stimulusDuration,
        exposure_frames: exposure ? exposure.frames : null,
        exposure_ms: exposure ? round(exposure.ms, 1) : null,
        frame_interval: round(interval, 2),
        ...screen,
      });
    }
  });
}

/** The face's size on the screen, and the screen, when it appears. */
function measure(face: HTMLElement): Record<string, unknown> {
  const r = face.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  return {
    face_width_css: round(r.width),
    face_height_css: round(r.height),
    face_width_device: Math.round(r.width * dpr),
    face_height_device: Math.round(r.height * dpr),
    viewport_width: window.innerWidth,
    viewport_height: window.innerHeight,
    device_pixel_ratio: dpr,
    face_in_view: r.top >= 0 && r.left >= 0 && r.bottom <= window.innerHeight && r.right <= window.innerWidth,
  };
}
