// The grimace-face demo page: sliders, presets, theme, export, custom faces, shareable hash.
// Bundled by scripts/serve.mjs with the project's own sources (importing them registers
// <grimace-face>), so the page needs no network beyond its own server.
import { FacedataError, SKIN_TONES, getDefaultFace, parseFacedata } from '../src/index.js';
import type { Face, FacedataProblem, GrimaceFaceElement } from '../src/index.js';
import {
  THEME_LABELS, TINTS, describe, formatHash, fromEmotionSet, orderLabels, parseHash, presets, sameValues, slug,
  snippet, themeDefaults, orderThemes, toEmotionSet, type Percents,
} from './state.js';

type FaceElement = GrimaceFaceElement;

const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`demo: ${selector} is missing from index.html`);
  return el;
};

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
let labels: string[] = orderLabels(getDefaultFace().emotions);
let values: Percents = Object.fromEntries(labels.map((l) => [l, 0]));

const fade = (): number => fadeInput.valueAsNumber || 0;

// ---------------------------------------------------------------- sliders

function buildSliders(): void {
  slidersEl.replaceChildren(...labels.map((label) => {
    const row = document.createElement('div');
    row.className = 'slider';
    row.dataset.emotion = label;
    if (TINTS[label]) row.style.setProperty('--tint', TINTS[label]);
    const id = `emotion-${label.replace(/[^\w-]/g, '_')}`;
    const name = document.createElement('label');
    name.htmlFor = id;
    name.textContent = label[0]!.toUpperCase() + label.slice(1);
    const input = document.createElement('input');
    input.type = 'range';
    input.id = id;
    input.min = '0';
    input.max = '100';
    input.step = '1';
    input.value = String(values[label] ?? 0);
    const output = document.createElement('output');
    output.htmlFor.add(id);
    input.addEventListener('input', () => {
      values[label] = input.valueAsNumber;
      faceEl.setEmotion(toEmotionSet(values, labels), 0);
      refresh();
    });
    row.append(name, input, output);
    return row;
  }));
}

function showSliderValues(): void {
  for (const row of slidersEl.querySelectorAll<HTMLElement>('.slider')) {
    const label = row.dataset.emotion!;
    const v = values[label] ?? 0;
    const input = row.querySelector('input')!;
    if (input.valueAsNumber !== v) input.value = String(v);
    input.style.setProperty('--fill', `${v}%`);
    input.setAttribute('aria-valuetext', `${v} %`);
    row.querySelector('output')!.textContent = `${v} %`;
    row.classList.toggle('active', v > 0);
  }
}

// ---------------------------------------------------------------- state → page

/** Brings everything that shows the current expression up to date. */
function refresh(): void {
  showSliderValues();
  expressionEl.textContent = describe(values, labels);
  const hash = formatHash(values, labels);
  if (hash !== location.hash && !(hash === '' && location.hash === '')) {
    history.replaceState(null, '', hash || location.pathname + location.search);
  }
  snippetEl.textContent = snippet(values, labels, themeForSnippet());
  for (const button of presetGrid.querySelectorAll<HTMLButtonElement>('.preset')) {
    const preset = presetList[Number(button.dataset.index)];
    button.setAttribute('aria-pressed', String(!!preset && sameValues(preset.values, values, labels)));
  }
}

/** Shows an expression: on the sliders at once, on the face over `fadeTime` seconds. */
function apply(next: Percents, fadeTime: number): void {
  values = Object.fromEntries(labels.map((l) => [l, next[l] ?? 0]));
  faceEl.setEmotion(toEmotionSet(values, labels), fadeTime); // an empty set is the neutral face
  refresh();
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

$('#random').addEventListener('click', () => {
  const set = faceEl.setRandomEmotion(fade());
  values = fromEmotionSet(set, labels);
  refresh();
});

$('#reset').addEventListener('click', () => apply({}, fade()));

// ---------------------------------------------------------------- presets

let presetList = presets(labels);

function buildPresets(): void {
  presetList = presets(labels);
  const buttons = presetList.map((preset, index) => {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = preset.primary ? 'preset primary-emotion' : 'preset';
    button.dataset.index = String(index);
    button.dataset.preset = preset.name;
    const face = document.createElement('grimace-face') as FaceElement;
    face.setAttribute('aria-hidden', 'true');
    themeFace(face);
    useFace(face);
    face.setEmotion(toEmotionSet(preset.values, labels), 0);
    const caption = document.createElement('span');
    caption.textContent = preset.name;
    button.append(face, caption);
    button.addEventListener('click', () => apply(preset.values, fade()));
    return button;
  });
  const blends = buttons.filter((b) => !b.classList.contains('primary-emotion'));
  presetGrid.querySelector('.primaries')!.replaceChildren(...buttons.filter((b) => b.classList.contains('primary-emotion')));
  presetGrid.querySelector('.blends')!.replaceChildren(...blends);
  for (const el of presetGrid.querySelectorAll<HTMLElement>('h3, .blends')) el.hidden = blends.length === 0;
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
  refresh();
}

/** The colour a slot shows now: the picked one, else the named tone's, else the face's default. */
function shownColour(slot: string, defaults: Record<string, string>): string {
  const tone = skinTone ? (SKIN_TONES[skinTone] as Record<string, string | undefined> | undefined) : undefined;
  return themed[`--grimace-${slot}`] ?? tone?.[slot] ?? defaults[slot]!;
}

/** One colour picker per themable colour of the current face, showing what the face shows. */
function buildTheme(): void {
  const defaults = themeDefaults((customFace?.face ?? getDefaultFace()).definition);
  themeGrid.replaceChildren(...orderThemes(Object.keys(defaults)).flatMap((slot) => {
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
  }));
}

/**
 * Gives every face the named tone ('' = none). A tone sets skin (and some set line and hair)
 * colours; the colours picked for those slots are dropped so that the tone shows.
 */
function setSkinTone(tone: string): void {
  skinTone = tone;
  for (const slot of Object.keys(SKIN_TONES[tone] ?? {})) delete themed[`--grimace-${slot}`];
  for (const el of allFaces()) themeFace(el);
  buildTheme();
  refresh();
}

debugInput.addEventListener('change', () => {
  faceEl.toggleAttribute('debug', debugInput.checked);
  refresh();
});
$('#theme-reset').addEventListener('click', () => {
  for (const name of Object.keys(themed)) delete themed[name];
  setSkinTone('');
});

function themeForSnippet() {
  return { properties: { ...themed }, skin: skinTone || undefined, debug: debugInput.checked, fade: fade() };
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
    download(await faceEl.capture(format), `grimace-${slug(values, labels)}.${format}`);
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

/** Points an element at the page's current face (custom or built-in). */
function useFace(el: FaceElement): void {
  if (customFace) el.face = customFace.face;
}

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
    : [Object.assign(document.createElement('li'), { textContent: error instanceof Error ? error.message : String(error) })];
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
      problems, e);
    return;
  }
  clearErrors();
  switchFace({ face, names });
}

function switchFace(next: { face: Face; names: string[] } | undefined): void {
  customFace = next;
  const face = next?.face ?? getDefaultFace();
  const kept = values;
  labels = orderLabels(face.emotions);
  values = Object.fromEntries(labels.map((l) => [l, kept[l] ?? 0]));
  faceEl.face = face;
  faceEl.setEmotion(toEmotionSet(values, labels), 0);
  faceNameEl.textContent = next ? next.names.join(' + ') : 'the built-in face';
  builtinButton.hidden = !next;
  buildSliders();
  buildPresets();
  buildTheme();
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
builtinButton.addEventListener('click', () => {
  clearErrors();
  switchFace(undefined);
});

// ---------------------------------------------------------------- start

faceEl.addEventListener('error', (e) => {
  const error: unknown = (e as unknown as CustomEvent).detail;
  showErrors('The face reported an error', error instanceof FacedataError ? error.errors : [], error);
});

window.addEventListener('hashchange', () => apply(parseHash(location.hash, labels), fade()));

buildSliders();
buildPresets();
buildTheme();
apply(parseHash(location.hash, labels), 0);
showFade();
document.documentElement.dataset.ready = 'true';
