// The grimace-face demo page (index.html): emotion and action sliders, the mood pad,
// exaggeration, gaze that follows the pointer and a life switch, presets, theme, export, custom
// faces, shareable hash. One DemoModel, and views (demo/page/) that each show a part of it; this
// file makes them and says what a change does: the model changes, the big face follows, and
// every view shows the model again. Bundled by scripts/serve.mjs with the project's own sources,
// so the page needs no network beyond its own server.
import { defineGrimaceFace, FacedataError, type GrimaceFaceElement } from '../src/index.js';
import { describe, toEmotionSet, type Mood, type Percents } from './state.js';
import { $ } from './page/dom.js';
import { DemoModel, type CustomFace } from './page/model.js';
import { createErrors } from './page/errors.js';
import { createSliders } from './page/sliders.js';
import { createActionsPanel } from './page/actions.js';
import { createMoodPad } from './page/mood-pad.js';
import { createPresets } from './page/presets.js';
import { createStageControls } from './page/stage.js';
import { createThemePanel } from './page/theme.js';
import { createSnippet } from './page/snippet.js';
import { wireExport } from './page/export.js';
import { createFacePicker } from './page/face-picker.js';
import { wireCustomFaces } from './page/custom-faces.js';
import { createLink } from './page/link.js';

defineGrimaceFace();

const faceEl = $<GrimaceFaceElement>('#face');
const expressionEl = $('#expression');
const model = new DemoModel();
const errors = createErrors();
const sliders = createSliders(model, changed);
const actions = createActionsPanel(model, changed);
const pad = createMoodPad(model, (mood) => {
  model.padPoint = mood;
  apply(model.valuesForMood(mood), 0, mood);
});
const presets = createPresets(model, (values) => apply(values, stage.fade()));
const stage = createStageControls(model, faceEl, {
  apply,
  refresh,
  exaggerated: (percent) => presets.setExaggeration(percent),
});
const theme = createThemePanel(model, faceEl, { recoloured: () => presets.theme(), refresh });
const snippet = createSnippet(model, { debug: theme.debug, fade: stage.fade, exaggeration: stage.exaggeration });
wireExport(model, faceEl, errors);
const faces = createFacePicker(model, errors, showFace);
wireCustomFaces(errors, showFace);
const link = createLink(model, { faces, stage, apply, showFace });

/** Brings everything that shows the current expression up to date. */
function refresh(): void {
  sliders.show();
  actions.show();
  pad.show();
  expressionEl.textContent = describe(model.values, model.keys);
  link.write();
  snippet.show();
  presets.show();
}

/** A slider changed the model's values: the face follows at once. */
function changed(): void {
  faceEl.setEmotion(toEmotionSet(model.values, model.keys), 0);
  refresh();
}

/** Shows an expression: on the sliders at once, on the face over `fadeTime` seconds. `from` is the mood it came from, if any. */
function apply(next: Percents, fadeTime: number, from?: Mood): void {
  model.show(next, from);
  faceEl.setEmotion(toEmotionSet(model.values, model.keys), fadeTime); // an empty set is the neutral face
  refresh();
}

/** The views that are made for the face's channels and colours. */
function build(): void {
  sliders.build();
  actions.build();
  presets.build(stage.exaggeration());
  theme.build();
  pad.paint();
}

/** Shows a face of the user's own (`custom`), else the built-in face or the person the model holds. */
function showFace(custom: CustomFace | undefined): void {
  model.useFace(custom);
  faceEl.face = model.face;
  faceEl.setEmotion(toEmotionSet(model.values, model.keys), 0);
  faces.show();
  build();
  refresh();
}

faceEl.addEventListener('error', (e) => {
  const error: unknown = (e as unknown as CustomEvent).detail;
  errors.show('The face reported an error', error instanceof FacedataError ? error.errors : [], error);
});
window.addEventListener('hashchange', () => link.read(location.hash, stage.fade()));

build();
link.read(location.hash, 0);
// A link that sets actions opens their panel.
actions.openWhenSet();
stage.show();
document.documentElement.dataset.ready = 'true';
