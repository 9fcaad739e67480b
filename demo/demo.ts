// The grimace-face demo page: emotion and action sliders, the mood pad, exaggeration, gaze that
// follows the pointer and a life switch, presets, theme, export, custom faces, shareable hash.
// Bundled by scripts/serve.mjs with the project's own sources, so the page needs no network
// beyond its own server.
import {
  BUILT_IN_FACES,
  type BuiltInFaceName,
  createCrowd,
  createFace,
  type CrowdFace,
  defineGrimaceFace,
  type Face,
  FacedataError,
  type FacedataProblem,
  getBuiltInFace,
  getDefaultFace,
  type GrimaceFaceElement,
  MOOD_ANGLES,
  moodToEmotions,
  parseFacedata,
  SKIN_TONES,
} from '../src/index.js';
import {
  THEME_LABELS,
  TINTS,
  active,
  channelKeys,
  clampExaggeration,
  describe,
  formatLink,
  fromEmotionSet,
  moodAt,
  moodKey,
  moodText,
  orderLabels,
  parseLink,
  presets,
  sameValues,
  sideKey,
  sidedPercents,
  sideValues,
  slug,
  snippet,
  themeDefaults,
  orderThemes,
  toEmotionSet,
  type Mood,
  type Percents,
  type Side,
} from './state.js';

type FaceElement = GrimaceFaceElement;

defineGrimaceFace();

const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`demo: ${selector} is missing from index.html`);
  return el;
};

/** A 0–100 % slider (the emotion and action sliders). */
function percentSlider(id: string): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = '0';
  input.max = '100';
  input.step = '1';
  return input;
}

const faceEl = $<FaceElement>('#face');
const slidersEl = $('#sliders');
const expressionEl = $('#expression');
const fadeInput = $<HTMLInputElement>('#fade');
const fadeOutput = $<HTMLOutputElement>('#fade-value');
const snippetEl = $('#snippet code');
const presetGrid = $('#preset-grid');
const errorsEl = $('#errors');
const faceNameEl = $('#face-name');
const builtinButton = $<HTMLButtonElement>('#builtin');
const stage = $('#stage');

/** The face every <grimace-face> on the page shows; undefined = the built-in one. */
let customFace: { face: Face; names: string[] } | undefined;
/** The built-in face picked (the face picker, the link's `face=`): its name and the face. */
let builtIn: { name: BuiltInFaceName; face: Face } = { name: 'default', face: getDefaultFace() };
/** The person shown (a link's `identity=`, as written there), a face made with createFace; undefined = none. */
let person: { text: string; face: Face } | undefined;
const currentFace = (): Face => customFace?.face ?? person?.face ?? builtIn.face;
/** What a link or the snippet names: the built-in face, or the person, or nothing for a face of the user's own. */
const linkFace = (): { face?: string; identity?: string } =>
  customFace ? {} : person ? { identity: person.text } : { face: builtIn.name };
const facePicker = $<HTMLSelectElement>('#face-picker');
/** The emotion labels, in slider order. */
let labels: string[] = [];
/** The action ids, in document order. */
let actions: string[] = [];
/** Every key the values hold: each emotion and action, and their sides (see state.ts). */
let keys: string[] = [];
let values: Percents = {};
/** Which side each action's slider sets. */
const sides: Record<string, Side> = {};
/** The mood pad's point when it was the last thing used (the emotions are its set); else undefined. */
let mood: Mood | undefined;
/** Where the pad's marker is: the last mood used (dimmed once something else changed the face). */
let padPoint: Mood = { valence: 0, arousal: 0 };

function useChannels(face: Face): void {
  labels = orderLabels(face.emotions);
  actions = [...face.actions];
  keys = [...channelKeys(labels), ...channelKeys(actions)];
}
useChannels(getDefaultFace());
values = Object.fromEntries(keys.map((k) => [k, 0]));

const fade = (): number => fadeInput.valueAsNumber || 0;
const exaggerationInput = $<HTMLInputElement>('#exaggeration');
const exaggerationOutput = $<HTMLOutputElement>('#exaggeration-value');
/** Percent, 0–200. */
const exaggeration = (): number => clampExaggeration(exaggerationInput.valueAsNumber);

// ---------------------------------------------------------------- sliders

function buildSliders(): void {
  slidersEl.replaceChildren(
    ...labels.map((label) => {
      const row = document.createElement('div');
      row.className = 'slider';
      row.dataset.emotion = label;
      if (TINTS[label]) row.style.setProperty('--tint', TINTS[label]);
      const id = `emotion-${label.replace(/[^\w-]/g, '_')}`;
      const name = document.createElement('label');
      name.htmlFor = id;
      name.textContent = label[0]!.toUpperCase() + label.slice(1);
      const input = percentSlider(id);
      input.value = String(values[label] ?? 0);
      const output = document.createElement('output');
      output.htmlFor.add(id);
      input.addEventListener('input', () => {
        values[label] = input.valueAsNumber;
        changed();
      });
      row.append(name, input, output);
      return row;
    }),
  );
}

/** "60 %", or "L 60 · R 30" when the sides differ (the face's own left and right). */
function shownValue(channel: string): { text: string; label: string; on: boolean } {
  const { left, right, sided } = sideValues(values, channel);
  if (!sided) return { text: `${left} %`, label: `${left} %`, on: left > 0 };
  return { text: `L ${left} · R ${right}`, label: `left ${left} %, right ${right} %`, on: true };
}

function showSliderValues(): void {
  for (const row of slidersEl.querySelectorAll<HTMLElement>('.slider')) {
    const label = row.dataset.emotion!;
    const v = values[label] ?? 0;
    const input = row.querySelector('input')!;
    if (input.valueAsNumber !== v) input.value = String(v);
    input.style.setProperty('--fill', `${v}%`);
    const shown = shownValue(label);
    input.setAttribute('aria-valuetext', shown.label);
    row.querySelector('output')!.textContent = shown.text;
    row.classList.toggle('active', shown.on);
  }
  for (const row of actionList.querySelectorAll<HTMLElement>('.au')) {
    const id = row.dataset.action!;
    const side = sides[id] ?? 'both';
    const v = values[sideKey(id, side)] ?? 0;
    const input = row.querySelector<HTMLInputElement>('input[type="range"]')!;
    if (input.valueAsNumber !== v) input.value = String(v);
    input.style.setProperty('--fill', `${v}%`);
    const shown = shownValue(id);
    input.setAttribute('aria-valuetext', `${v} % ${SIDE_TEXT[side]}; the face shows ${shown.label}`);
    row.querySelector('output')!.textContent = shown.text;
    row.classList.toggle('active', shown.on);
    for (const radio of row.querySelectorAll<HTMLInputElement>('input[type="radio"]'))
      radio.checked = radio.value === side;
  }
  const count = actions.filter((id) => shownValue(id).on).length;
  actionCount.textContent = count ? `${count} active` : '';
}

// ---------------------------------------------------------------- actions

const actionsCard = $<HTMLDetailsElement>('#actions-card');
const actionList = $('#action-list');
const actionCount = $('#action-count');
const SIDE_TEXT: Record<Side, string> = {
  left: "on the face's left",
  both: 'on both sides',
  right: "on the face's right",
};

/** One row per action of the face: its name, a left / both / right choice, and a slider. */
function buildActions(): void {
  const face = currentFace();
  const labelOf = new Map(face.definition.actions.map((a) => [a.id, a.label]));
  actionsCard.hidden = actions.length === 0;
  actionList.replaceChildren(
    ...actions.map((id) => {
      const safe = id.replace(/[^\w-]/g, '_');
      const row = document.createElement('div');
      row.className = 'au';
      row.dataset.action = id;
      const inputId = `action-${safe}`;
      const name = document.createElement('label');
      name.className = 'au-name';
      name.htmlFor = inputId;
      const code = document.createElement('b');
      code.textContent = id;
      const text = labelOf.get(id);
      name.append(code, ...(text && text !== id ? [' ', text] : []));
      name.title = text && text !== id ? `${id} ${text}` : id;
      const output = document.createElement('output');
      output.htmlFor.add(inputId);

      const group = document.createElement('div');
      group.className = 'sides';
      group.setAttribute('role', 'radiogroup');
      group.setAttribute('aria-label', `${id}: which side the slider sets`);
      for (const [side, short, title] of [
        ['left', 'L', "the face's left (on your right)"],
        ['both', 'both', 'both sides'],
        ['right', 'R', "the face's right (on your left)"],
      ] as const) {
        const option = document.createElement('label');
        option.title = title;
        const radio = document.createElement('input');
        radio.type = 'radio';
        radio.name = `side-${safe}`;
        radio.value = side;
        radio.className = 'visually-hidden';
        radio.setAttribute('aria-label', title);
        radio.checked = (sides[id] ?? 'both') === side;
        radio.addEventListener('change', () => {
          if (!radio.checked) return;
          sides[id] = side;
          showSliderValues();
        });
        const span = document.createElement('span');
        span.textContent = short;
        span.setAttribute('aria-hidden', 'true');
        option.append(radio, span);
        group.append(option);
      }

      const input = percentSlider(inputId);
      input.addEventListener('input', () => {
        values[sideKey(id, sides[id] ?? 'both')] = input.valueAsNumber;
        changed();
      });
      row.append(name, output, group, input);
      return row;
    }),
  );
}

$('#actions-clear').addEventListener('click', () => {
  for (const k of channelKeys(actions)) values[k] = 0;
  changed();
});

// ---------------------------------------------------------------- mood pad

const pad = $('#mood-pad');
const padThumb = $('#mood-thumb');
const padReadout = $('#mood-readout');

function showMood(): void {
  padThumb.style.left = `${((padPoint.valence + 1) / 2) * 100}%`;
  padThumb.style.top = `${((1 - padPoint.arousal) / 2) * 100}%`;
  pad.classList.toggle('stale', !mood);
  const text = moodText(padPoint);
  pad.setAttribute('aria-valuenow', String(padPoint.valence));
  pad.setAttribute('aria-valuetext', mood ? text : `${text}; the sliders have changed since`);
  padReadout.textContent = mood ? text : 'Drag the dot, or focus the pad and use the arrow keys.';
}

/** Colours the pad like the circumplex: each emotion's tint at its angle (see MOOD_ANGLES), fading to the centre. */
function paintPad(): void {
  const stops = Object.entries(MOOD_ANGLES)
    .filter(([l]) => labels.includes(l) && TINTS[l])
    .map(([l, deg]) => [(((90 - deg) % 360) + 360) % 360, TINTS[l]!] as const)
    .sort((a, b) => a[0] - b[0]);
  if (stops.length < 2) {
    pad.style.removeProperty('--wheel');
    return;
  }
  // Wrap: the colour at 0° lies between the last stop and the first.
  const [first, last] = [stops[0]!, stops[stops.length - 1]!];
  const t = (360 - last[0]) / (360 - last[0] + first[0]);
  const wrap = `color-mix(in srgb, ${last[1]} ${Math.round((1 - t) * 100)}%, ${first[1]})`;
  const list = [`${wrap} 0deg`, ...stops.map(([deg, c]) => `${c} ${deg.toFixed(1)}deg`), `${wrap} 360deg`];
  pad.style.setProperty('--wheel', `conic-gradient(${list.join(', ')})`);
}

/** Shows the mood's emotion set on the sliders and the face, at once; the actions stay. */
function useMood(next: Mood): void {
  padPoint = next;
  const emotions = fromEmotionSet(moodToEmotions(next.valence, next.arousal), labels);
  const kept = Object.fromEntries(channelKeys(actions).map((k) => [k, values[k] ?? 0]));
  apply({ ...emotions, ...kept }, 0, next);
}

pad.addEventListener('pointerdown', (e) => {
  if (e.button !== 0) return;
  e.preventDefault();
  pad.focus({ preventScroll: true });
  pad.setPointerCapture(e.pointerId);
  pad.classList.add('dragging');
  const move = (ev: PointerEvent): void => {
    const box = pad.getBoundingClientRect();
    useMood(moodAt(ev.clientX - box.left, ev.clientY - box.top, box.width, box.height));
  };
  move(e);
  const end = (): void => {
    pad.classList.remove('dragging');
    pad.removeEventListener('pointermove', move);
    pad.removeEventListener('pointerup', end);
    pad.removeEventListener('pointercancel', end);
  };
  pad.addEventListener('pointermove', move);
  pad.addEventListener('pointerup', end);
  pad.addEventListener('pointercancel', end);
});

pad.addEventListener('keydown', (e) => {
  if (e.altKey || e.ctrlKey || e.metaKey) return;
  const next = moodKey(padPoint, e.key, e.shiftKey);
  if (!next) return;
  e.preventDefault();
  useMood(next);
});

// ---------------------------------------------------------------- state → page

/** Brings everything that shows the current expression up to date. */
function refresh(): void {
  showSliderValues();
  showMood();
  expressionEl.textContent = describe(values, keys);
  const hash = formatLink({ ...linkFace(), values, mood, exaggeration: exaggeration() }, keys);
  if (hash !== location.hash && !(hash === '' && location.hash === '')) {
    history.replaceState(null, '', hash || location.pathname + location.search);
  }
  snippetEl.textContent = snippet(values, keys, themeForSnippet());
  for (const button of presetGrid.querySelectorAll<HTMLButtonElement>('.preset')) {
    const preset = presetList[Number(button.dataset.index)];
    button.setAttribute('aria-pressed', String(!!preset && sameValues(preset.values, values, keys)));
  }
}

/** The values changed by hand (a slider): the face follows at once, and the mood pad no longer says what it shows. */
function changed(): void {
  mood = undefined;
  faceEl.setEmotion(toEmotionSet(values, keys), 0);
  refresh();
}

/** Shows an expression: on the sliders at once, on the face over `fadeTime` seconds. `from` is the mood it came from, if any. */
function apply(next: Percents, fadeTime: number, from?: Mood): void {
  values = Object.fromEntries(keys.map((k) => [k, next[k] ?? 0]));
  mood = from;
  for (const id of actions) sides[id] = sideShowing(id);
  faceEl.setEmotion(toEmotionSet(values, keys), fadeTime); // an empty set is the neutral face
  refresh();
}

/**
 * The side an action's slider had best show for values that came from elsewhere (a preset, a
 * link): the one key set alone (a wink's left), else the choice as it was.
 */
function sideShowing(id: string): Side {
  const set = (['both', 'left', 'right'] as const).filter((side) => (values[sideKey(id, side)] ?? 0) > 0);
  return set.length === 1 ? set[0]! : (sides[id] ?? 'both');
}

/** Shows what a share link holds: the exaggeration, the values, and the mood pad where it was. */
function applyLink(hash: string, fadeTime: number): void {
  const link = parseLink(hash, keys);
  // The link's face first (its channels are the ones the values name); a name that is not a
  // built-in face is ignored. A face of the user's own stays.
  const name = (BUILT_IN_FACES as readonly string[]).includes(link.face ?? 'default')
    ? ((link.face ?? 'default') as BuiltInFaceName)
    : 'default';
  // A person (identity=) is made first, then shown; one that names no one leaves the face as it was.
  if (!customFace && link.identity && link.identity !== person?.text) {
    void pickPerson(link.identity).then((ok) => {
      if (ok) applyLink(hash, fadeTime);
    });
    return;
  }
  if (!customFace && !link.identity && person) {
    person = undefined;
    switchFace(undefined);
  }
  if (!customFace && !person && name !== builtIn.name) {
    void pickBuiltIn(name).then((ok) => {
      if (ok) applyLink(hash, fadeTime);
    });
    return;
  }
  setExaggeration(link.exaggeration, fadeTime);
  let next = link.values;
  let from: Mood | undefined;
  if (link.mood) {
    padPoint = link.mood;
    const moodValues = fromEmotionSet(moodToEmotions(link.mood.valence, link.mood.arousal), labels);
    // A link with a mood and no emotions (typed by hand: #mood=0.6,-0.2) shows the mood's set.
    if (active(next, channelKeys(labels)).length === 0) next = { ...next, ...moodValues };
    // The pad says what the face shows only while the emotions are its set.
    if (sameValues(moodValues, next, channelKeys(labels))) from = link.mood;
  }
  apply(next, fadeTime, from);
}

// ---------------------------------------------------------------- buttons

function showFade(): void {
  fadeOutput.textContent = `${fade().toFixed(1)} s`;
  fadeInput.style.setProperty('--fill', `${(fade() / Number(fadeInput.max)) * 100}%`);
}
fadeInput.addEventListener('input', () => {
  showFade();
  refresh();
});

function showExaggeration(): void {
  const x = exaggeration();
  exaggerationOutput.textContent = `${x} %`;
  exaggerationInput.style.setProperty('--fill', `${(x / Number(exaggerationInput.max)) * 100}%`);
  exaggerationInput.setAttribute('aria-valuetext', `${x} %`);
}

/** Sets the exaggeration (percent) on the big face, and on the presets' faces. */
function setExaggeration(percent: number, fadeTime = 0): void {
  const x = clampExaggeration(percent);
  if (exaggerationInput.valueAsNumber !== x) exaggerationInput.value = String(x);
  faceEl.setExaggeration(x / 100, fadeTime);
  for (const { face } of presetFaces) face.setExaggeration(x / 100, 0);
  presetCanvas.dataset.exaggeration = String(x / 100);
  showExaggeration();
}

exaggerationInput.addEventListener('input', () => {
  faceEl.setExaggeration(exaggeration() / 100, 0);
  showExaggeration();
  refresh();
});
// The presets' small faces follow when the slider is let go (not at every step of a drag).
exaggerationInput.addEventListener('change', () => setExaggeration(exaggeration()));

$('#random').addEventListener('click', () => {
  const set = faceEl.setRandomEmotion(fade());
  values = fromEmotionSet(set, keys);
  mood = undefined;
  refresh();
});

$('#reset').addEventListener('click', () => apply({}, fade()));

// ---------------------------------------------------------------- presets

let presetList = presets(labels);

/** The face's named expressions, each as its values at intensity 1. */
function expressionPresets(face: Face) {
  const labelOf = new Map(face.definition.expressions.map((e) => [e.id, e.label]));
  return face.expressions.flatMap((name) => {
    const sided = face.expressionValues.get(name);
    return sided ? [{ name, label: labelOf.get(name), values: sidedPercents(sided, face.channels) }] : [];
  });
}

/**
 * The presets' faces are drawn on one canvas over the grid (a crowd: createCrowd, with the
 * page's frame cache), each in the place of its button's `.preset-face` box. The buttons and
 * their labels stay HTML (focus, keyboard, aria-pressed); the canvas is only pixels
 * (aria-hidden, and it lets clicks through).
 */
const presetCanvas = document.createElement('canvas');
presetCanvas.className = 'preset-faces';
presetCanvas.setAttribute('aria-hidden', 'true');
presetGrid.append(presetCanvas);
const presetCrowd = createCrowd(presetCanvas);
let presetFaces: { face: CrowdFace; spot: HTMLElement }[] = [];

/** Where a preset's face goes on the canvas (CSS pixels), or undefined while its box has no size. */
function spotBox(spot: HTMLElement, origin: DOMRect) {
  const r = spot.getBoundingClientRect();
  return r.width > 0 && r.height > 0
    ? { x: r.left - origin.left, y: r.top - origin.top, width: r.width, height: r.height }
    : undefined;
}

/** Puts each face back over its button (the grid's layout changed). */
function placePresetFaces(): void {
  const origin = presetCanvas.getBoundingClientRect();
  for (const { face, spot } of presetFaces) {
    const box = spotBox(spot, origin);
    if (box) face.setBox(box);
  }
}
new ResizeObserver(placePresetFaces).observe(presetGrid);

/** The page's theme on the presets' canvas: the named tone's colours, then the picked ones. */
function themePresets(): void {
  for (const name of [...presetCanvas.style].filter((p) => p.startsWith('--grimace-')))
    presetCanvas.style.removeProperty(name);
  for (const [slot, value] of Object.entries((skinTone && TONES[skinTone]) || {}))
    if (value) presetCanvas.style.setProperty(`--grimace-${slot}`, value);
  for (const [name, value] of Object.entries(themed)) presetCanvas.style.setProperty(name, value);
  presetCrowd.refreshTheme();
}

function buildPresets(): void {
  presetList = presets(labels, expressionPresets(currentFace()));
  for (const { face } of presetFaces) face.remove();
  presetFaces = [];
  const buttons = presetList.map((preset, index) => {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = preset.primary ? 'preset primary-emotion' : 'preset';
    button.dataset.index = String(index);
    button.dataset.preset = preset.name;
    button.dataset.kind = preset.kind;
    const spot = document.createElement('span');
    spot.className = 'preset-face';
    spot.setAttribute('aria-hidden', 'true');
    const caption = document.createElement('span');
    caption.textContent = preset.caption;
    button.append(spot, caption);
    button.addEventListener('click', () => apply(preset.values, fade()));
    return button;
  });
  const of = (kind: string) => buttons.filter((b) => b.dataset.kind === kind);
  const rows = { primaries: of('primary'), blends: of('blend'), expressions: of('expression') };
  for (const [name, list] of Object.entries(rows)) {
    const row = presetGrid.querySelector<HTMLElement>(`.preset-row.${name}`)!;
    row.replaceChildren(...list);
    row.hidden = list.length === 0;
    (row.previousElementSibling as HTMLElement).hidden =
      list.length === 0 || (name === 'primaries' && rows.blends.length === 0 && rows.expressions.length === 0);
  }
  // The faces, once the buttons are laid out (a box of no size yet is placed when the grid resizes).
  const origin = presetCanvas.getBoundingClientRect();
  presetFaces = presetList.map((preset, index) => {
    const spot = buttons[index]!.querySelector<HTMLElement>('.preset-face')!;
    const face = presetCrowd.add({
      ...(spotBox(spot, origin) ?? { x: 0, y: 0, width: 1, height: 1 }),
      face: currentFace(),
      emotions: toEmotionSet(preset.values, keys),
      exaggeration: exaggeration() / 100,
    });
    return { face, spot };
  });
  presetCanvas.dataset.exaggeration = String(exaggeration() / 100);
  presetCanvas.dataset.faces = String(presetFaces.length);
}

// ---------------------------------------------------------------- theme

const themeGrid = $('#theme-grid');
const debugInput = $<HTMLInputElement>('#debug');
/**
 * Custom properties the user picked. They go on every face's own style, as a page author's
 * would: that beats the element's named tones (`skin="tan"`), as its documentation says.
 */
const themed: Record<string, string> = {};
let skinTone = '';
/** The element's named tones, looked up by the name a <select> gives. */
const TONES: Readonly<Record<string, Readonly<Record<string, string | undefined>> | undefined>> = SKIN_TONES;

function allFaces(): FaceElement[] {
  return [...document.querySelectorAll<FaceElement>('grimace-face')];
}

/** Gives one face the page's theme: the named tone and the picked colours. */
function themeFace(el: FaceElement): void {
  if (skinTone) el.setAttribute('skin', skinTone);
  else el.removeAttribute('skin');
  for (const name of [...el.style].filter((p) => p.startsWith('--grimace-'))) {
    if (!themed[name]) el.style.removeProperty(name);
  }
  for (const [name, value] of Object.entries(themed)) el.style.setProperty(name, value);
}

function setProperty(name: string, value: string | undefined): void {
  if (value === undefined) delete themed[name];
  else themed[name] = value;
  for (const el of allFaces()) {
    if (value === undefined) el.style.removeProperty(name);
    else el.style.setProperty(name, value);
  }
  themePresets();
  refresh();
}

/** The colour a slot shows now: the picked one, else the named tone's, else the face's default. */
function shownColour(slot: string, defaults: Record<string, string>): string {
  const tone = skinTone ? TONES[skinTone] : undefined;
  return themed[`--grimace-${slot}`] ?? tone?.[slot] ?? defaults[slot]!;
}

/** One colour picker per themable colour of the current face, showing what the face shows. */
function buildTheme(): void {
  const defaults = themeDefaults(currentFace().definition);
  themeGrid.replaceChildren(
    ...orderThemes(Object.keys(defaults)).flatMap((slot) => {
      const property = `--grimace-${slot}`;
      const id = `theme-${slot}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = THEME_LABELS[slot] ?? slot[0]!.toUpperCase() + slot.slice(1);
      const row = document.createElement('div');
      row.className = 'row';
      const picker = document.createElement('input');
      picker.type = 'color';
      picker.id = id;
      picker.dataset.slot = slot;
      picker.value = shownColour(slot, defaults);
      picker.addEventListener('input', () => setProperty(property, picker.value));
      if (slot === 'skin' && Object.keys(SKIN_TONES).length) {
        const select = document.createElement('select');
        select.id = 'skin-tone';
        select.setAttribute('aria-label', 'Skin tone');
        select.append(new Option('Named tone…', ''), ...Object.keys(SKIN_TONES).map((n) => new Option(n, n)));
        select.value = skinTone;
        select.addEventListener('change', () => setSkinTone(select.value));
        row.append(select);
      }
      row.append(picker);
      return [label, row];
    }),
  );
}

/**
 * Gives every face the named tone ('' = none). A tone sets skin (and some set line and hair)
 * colours; the colours picked for those slots are dropped so that the tone shows.
 */
function setSkinTone(tone: string): void {
  skinTone = tone;
  for (const slot of Object.keys(TONES[tone] ?? {})) delete themed[`--grimace-${slot}`];
  for (const el of allFaces()) themeFace(el);
  themePresets();
  buildTheme();
  refresh();
}

// Gaze and life: the element's `gaze="pointer"` and `alive` attributes (loaded on first use).
const followInput = $<HTMLInputElement>('#follow');
const aliveInput = $<HTMLInputElement>('#alive');
followInput.addEventListener('change', () => {
  if (followInput.checked) faceEl.setAttribute('gaze', 'pointer');
  else faceEl.removeAttribute('gaze');
});
aliveInput.addEventListener('change', () => faceEl.toggleAttribute('alive', aliveInput.checked));

debugInput.addEventListener('change', () => {
  faceEl.toggleAttribute('debug', debugInput.checked);
  refresh();
});
$('#theme-reset').addEventListener('click', () => {
  for (const name of Object.keys(themed)) delete themed[name];
  setSkinTone('');
});

function themeForSnippet() {
  // setMood sets emotions only: the snippet offers it only when the face is the mood's set alone.
  const moodOnly = mood && active(values, channelKeys(actions)).length === 0 ? mood : undefined;
  return {
    properties: { ...themed },
    skin: skinTone || undefined,
    debug: debugInput.checked,
    fade: fade(),
    ...linkFace(),
    exaggeration: exaggeration(),
    mood: moodOnly,
  };
}

// ---------------------------------------------------------------- export

function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

async function exportAs(format: 'svg' | 'png'): Promise<void> {
  try {
    download(await faceEl.capture(format), `grimace-${slug(values, keys)}.${format}`);
  } catch (e) {
    showErrors('Export failed', [], e);
  }
}

$('#download-svg').addEventListener('click', () => void exportAs('svg'));
$('#download-png').addEventListener('click', () => void exportAs('png'));

const copyButton = $<HTMLButtonElement>('#copy');
copyButton.addEventListener('click', async () => {
  const text = snippetEl.textContent ?? '';
  try {
    await navigator.clipboard.writeText(text);
  } catch {
    const range = document.createRange();
    range.selectNodeContents(snippetEl);
    getSelection()?.removeAllRanges();
    getSelection()?.addRange(range);
    document.execCommand('copy');
  }
  copyButton.textContent = 'Copied';
  setTimeout(() => (copyButton.textContent = 'Copy'), 1500);
});

// ---------------------------------------------------------------- custom faces

function showErrors(title: string, problems: readonly FacedataProblem[], error?: unknown): void {
  const heading = document.createElement('p');
  heading.textContent = title;
  const list = document.createElement('ul');
  const items = problems.length
    ? problems.map((p) => {
        const li = document.createElement('li');
        const where = document.createElement('code');
        where.textContent = p.line > 0 ? `${p.file}, line ${p.line}:${p.column}` : p.file;
        li.append(where, ` ${p.element ? `<${p.element}> ` : ''}${p.message}`);
        return li;
      })
    : [
        Object.assign(document.createElement('li'), {
          textContent: error instanceof Error ? error.message : String(error),
        }),
      ];
  list.append(...items);
  errorsEl.replaceChildren(heading, list);
  errorsEl.hidden = false;
}

function clearErrors(): void {
  errorsEl.hidden = true;
  errorsEl.replaceChildren();
}

/** Reads the files in order as one face; on any problem the face that was showing stays. */
async function openFiles(files: readonly File[]): Promise<void> {
  if (!files.length) return;
  const names = files.map((f) => f.name);
  let face: Face;
  try {
    const sources = await Promise.all(files.map(async (f) => ({ xml: await f.text(), url: f.name })));
    face = parseFacedata(sources);
  } catch (e) {
    const problems = e instanceof FacedataError ? e.errors : [];
    const n = problems.length;
    showErrors(
      `${names.join(', ')} could not be loaded${n ? ` (${n} problem${n > 1 ? 's' : ''})` : ''}; the face stays as it was.`,
      problems,
      e,
    );
    return;
  }
  clearErrors();
  switchFace({ face, names });
}

function switchFace(next: { face: Face; names: string[] } | undefined): void {
  customFace = next;
  const face = currentFace();
  const kept = values;
  useChannels(face);
  values = Object.fromEntries(keys.map((k) => [k, kept[k] ?? 0]));
  for (const id of Object.keys(sides)) if (!actions.includes(id)) delete sides[id];
  if (
    mood &&
    !sameValues(fromEmotionSet(moodToEmotions(mood.valence, mood.arousal), labels), values, channelKeys(labels))
  )
    mood = undefined;
  faceEl.face = face;
  faceEl.setEmotion(toEmotionSet(values, keys), 0);
  faceNameEl.textContent = next
    ? next.names.join(' + ')
    : person
      ? `a person of the built-in face (${person.text})`
      : builtIn.name === 'default'
        ? 'the built-in face'
        : `the built-in face “${builtIn.name}”`;
  facePicker.value = builtIn.name;
  builtinButton.hidden = !next && !person;
  buildSliders();
  buildActions();
  buildPresets();
  buildTheme();
  paintPad();
  refresh();
}

const fileInput = $<HTMLInputElement>('#files');
fileInput.addEventListener('change', () => {
  void openFiles([...(fileInput.files ?? [])]).finally(() => (fileInput.value = ''));
});

const drop = $('#drop');
for (const type of ['dragenter', 'dragover'] as const) {
  drop.addEventListener(type, (e) => {
    e.preventDefault();
    drop.classList.add('over');
  });
}
drop.addEventListener('dragleave', () => drop.classList.remove('over'));
drop.addEventListener('drop', (e) => {
  e.preventDefault();
  drop.classList.remove('over');
  void openFiles([...(e.dataTransfer?.files ?? [])]);
});
/** Shows a person of the built-in face (`seed:ada`, a named identity or parameters); false when the text names no one (the face stays). */
async function pickPerson(text: string): Promise<boolean> {
  let face: Face;
  try {
    face = await createFace(text);
  } catch (e) {
    showErrors(
      `The link's identity “${text.length > 60 ? `${text.slice(0, 60)}…` : text}” names no one; the face stays as it was.`,
      [],
      e,
    );
    return false;
  }
  clearErrors();
  person = { text, face };
  switchFace(undefined);
  return true;
}

/** Shows a built-in face (loaded on first use); false when it could not be loaded (the face stays). */
async function pickBuiltIn(name: BuiltInFaceName): Promise<boolean> {
  try {
    builtIn = { name, face: await getBuiltInFace(name) };
    person = undefined;
  } catch (e) {
    showErrors(`The built-in face “${name}” could not be loaded; the face stays as it was.`, [], e);
    facePicker.value = builtIn.name;
    return false;
  }
  clearErrors();
  switchFace(undefined);
  return true;
}

facePicker.replaceChildren(
  ...BUILT_IN_FACES.map((name) => Object.assign(document.createElement('option'), { value: name, textContent: name })),
);
facePicker.value = builtIn.name;
facePicker.addEventListener('change', () => void pickBuiltIn(facePicker.value as BuiltInFaceName));

builtinButton.addEventListener('click', () => {
  clearErrors();
  person = undefined;
  switchFace(undefined);
});

// ---------------------------------------------------------------- start

faceEl.addEventListener('error', (e) => {
  const error: unknown = (e as unknown as CustomEvent).detail;
  showErrors('The face reported an error', error instanceof FacedataError ? error.errors : [], error);
});

window.addEventListener('hashchange', () => applyLink(location.hash, fade()));

buildSliders();
buildActions();
buildPresets();
buildTheme();
paintPad();
applyLink(location.hash, 0);
// A link that sets actions opens their panel.
if (actions.some((id) => shownValue(id).on)) actionsCard.open = true;
showFade();
showExaggeration();
document.documentElement.dataset.ready = 'true';
