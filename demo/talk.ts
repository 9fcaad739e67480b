// The talk page (talk.html): a face that says a typed sentence with the browser's voice (speak),
// plays a pasted Amazon Polly or Azure Speech viseme timeline with an audio file
// (playVisemes), or follows the microphone (lipSyncAudio), each blended with the emotion
// picked. Where the browser has no voices it says so, and the face speaks silently. Bad input
// gets a message next to its field, and the face keeps what it showed. Bundled by
// scripts/serve.mjs like demo.ts.
import { defineGrimaceFace, type GrimaceFaceElement, parseEmotions } from '../src/index.js';

defineGrimaceFace();

const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`talk demo: ${selector} is missing from talk.html`);
  return el;
};

const face = $<GrimaceFaceElement>('#face');
const statusEl = $('#status');
const visemeEl = $('#viseme');
const emotionSelect = $<HTMLSelectElement>('#emotion');
const textInput = $<HTMLTextAreaElement>('#text');
const voiceSelect = $<HTMLSelectElement>('#voice');
const voicesNote = $('#voices-note');
const rateInput = $<HTMLInputElement>('#rate');
const rateOutput = $<HTMLOutputElement>('#rate-value');
const timelineInput = $<HTMLTextAreaElement>('#timeline');
const timelineError = $('#timeline-error');
const audioInput = $<HTMLInputElement>('#audio-file');
const audioNote = $('#audio-note');
const micInput = $<HTMLInputElement>('#mic');
const micError = $('#mic-error');

const status = (text: string): void => void (statusEl.textContent = text);
const message = (el: HTMLElement, text: string | null): void => {
  el.textContent = text ?? '';
  el.hidden = text === null;
};

// ---------------------------------------------------------------- emotion

emotionSelect.addEventListener('change', () => {
  face.setEmotion(emotionSelect.value ? parseEmotions(emotionSelect.value) : {}, 0.4);
});

// ---------------------------------------------------------------- speaking a sentence

const synth: SpeechSynthesis | null = typeof speechSynthesis === 'object' ? speechSynthesis : null;
let voices: SpeechSynthesisVoice[] = [];

/** Fills the voice picker from the browser's voices (they may arrive later: voiceschanged). */
function listVoices(): void {
  voices = synth?.getVoices() ?? [];
  const chosen = voiceSelect.value;
  voiceSelect.replaceChildren(
    new Option("the browser's default", ''),
    ...voices.map((v) => new Option(`${v.name} (${v.lang})${v.default ? ' · default' : ''}`, v.voiceURI)),
  );
  if (voices.some((v) => v.voiceURI === chosen)) voiceSelect.value = chosen;
  voiceSelect.disabled = voices.length === 0;
  voicesNote.textContent = !synth
    ? 'This browser has no speech synthesis: the face says the sentence silently, at the chosen rate. Timelines still play.'
    : voices.length === 0
      ? 'This browser has no voices (yet): the face says the sentence silently, at the chosen rate. Timelines still play.'
      : `${voices.length} voice${voices.length === 1 ? '' : 's'} in this browser.`;
  document.documentElement.dataset.voices = String(voices.length);
}
synth?.addEventListener('voiceschanged', listVoices);
listVoices();

rateInput.addEventListener('input', () => void (rateOutput.value = `${Number(rateInput.value).toFixed(1)}×`));

/** Talks so far: only the latest one says on the page how it ended (one that another replaced ends too). */
let talks = 0;

/** Runs one way of talking, saying on the page what the face does; its errors are for the caller to show. */
async function talk(what: string, run: () => Promise<void>): Promise<void> {
  const n = ++talks;
  status(`${what}…`);
  try {
    await run();
    if (n === talks) status('Done.');
  } catch (e) {
    if (n === talks) status('Ready.');
    throw e;
  }
}

$('#speak').addEventListener('click', () => {
  const text = textInput.value.trim();
  if (!text) {
    status('Type a sentence first.');
    textInput.focus();
    return;
  }
  const voice = voices.find((v) => v.voiceURI === voiceSelect.value);
  void talk('Speaking', () => face.speak(text, { rate: Number(rateInput.value), ...(voice ? { voice } : {}) })).catch(
    (e: unknown) => status(`Could not speak: ${errorText(e)}`),
  );
});

$('#stop').addEventListener('click', () => {
  face.stopSpeaking();
  audio?.pause();
});

// ---------------------------------------------------------------- a timeline with its audio

// Our own examples, in each service's documented format ("Hello world").
const POLLY_EXAMPLE = [
  [0, 'sil'],
  [60, 'k'],
  [120, 'e'],
  [220, 't'],
  [290, 'o'],
  [420, 'u'],
  [520, 'E'],
  [610, 't'],
  [700, 't'],
  [780, 'sil'],
]
  .map(([time, value]) => JSON.stringify({ time, type: 'viseme', value }))
  .join('\n');
const AZURE_EXAMPLE = JSON.stringify(
  [
    [0, 0],
    [50, 12],
    [110, 4],
    [200, 14],
    [260, 8],
    [400, 7],
    [500, 5],
    [610, 14],
    [700, 19],
    [800, 0],
  ].map(([ms, visemeId]) => ({ visemeId, audioOffset: ms! * 10_000 })),
  null,
  1,
);

$('#example-polly').addEventListener('click', () => {
  timelineInput.value = POLLY_EXAMPLE;
  invalid(null);
});
$('#example-azure').addEventListener('click', () => {
  timelineInput.value = AZURE_EXAMPLE;
  invalid(null);
});
timelineInput.addEventListener('input', () => invalid(null));

function invalid(text: string | null): void {
  message(timelineError, text);
  if (text === null) timelineInput.removeAttribute('aria-invalid');
  else timelineInput.setAttribute('aria-invalid', 'true');
}

/** The audio file would not play (the timeline was fine). */
class AudioFileError extends Error {}

let audio: HTMLAudioElement | null = null;
let audioUrl = '';
audioInput.addEventListener('change', () => {
  if (audioUrl) URL.revokeObjectURL(audioUrl);
  audio?.pause();
  const file = audioInput.files?.[0];
  audio = file ? new Audio((audioUrl = URL.createObjectURL(file))) : null;
  audioNote.textContent = file
    ? `The timeline plays with ${file.name}, on its clock.`
    : 'Without an audio file the timeline plays silently, on its own clock.';
});

$('#play').addEventListener('click', () => {
  const text = timelineInput.value.trim();
  if (!text) {
    invalid('Paste a timeline first, or pick an example.');
    return;
  }
  invalid(null);
  const sound = audio;
  void talk(sound ? 'Playing the timeline with its audio' : 'Playing the timeline', async () => {
    // The text as pasted: the reader takes a JSON array (cues, Azure's events) or Polly's JSON lines.
    if (!sound) return face.playVisemes(text);
    // The mouth follows the audio's clock: the audio starts once the timeline was read (a bad one plays nothing).
    sound.pause();
    sound.currentTime = 0;
    let started = (): void => {};
    const start = new Promise<void>((resolve) => (started = resolve));
    face.addEventListener('grimace-speechstart', started, { once: true });
    const played = face.playVisemes(text, { audio: sound });
    try {
      await Promise.race([start, played]);
    } finally {
      face.removeEventListener('grimace-speechstart', started);
    }
    await sound.play().catch((e: unknown) => {
      face.stopSpeaking();
      throw new AudioFileError(
        `The audio file cannot be played (${errorText(e)}): try another, or play the timeline without one.`,
      );
    });
    await played;
  }).catch((e: unknown) =>
    invalid(e instanceof AudioFileError ? e.message : `This timeline cannot be played: ${errorText(e)}`),
  );
});

// ---------------------------------------------------------------- the microphone

let stream: MediaStream | null = null;

micInput.addEventListener('change', async () => {
  message(micError, null);
  if (!micInput.checked) {
    await stopMic();
    status('Ready.');
    return;
  }
  if (!navigator.mediaDevices?.getUserMedia) {
    micInput.checked = false;
    message(
      micError,
      'This page cannot use a microphone here (the browser allows it only on https:// or localhost pages).',
    );
    return;
  }
  const n = ++talks; // a speech it replaces says nothing when it ends
  try {
    stream = await navigator.mediaDevices.getUserMedia({ audio: true });
    await face.lipSyncAudio(stream);
    if (n === talks) status('Listening to the microphone.');
  } catch (e) {
    await stopMic();
    micInput.checked = false;
    const name = e instanceof DOMException ? e.name : '';
    message(
      micError,
      name === 'NotAllowedError' || name === 'SecurityError'
        ? 'The microphone was refused. Allow it for this page in the browser (the icon in the address bar), then switch it on again.'
        : name === 'NotFoundError'
          ? 'No microphone was found. Plug one in, then switch it on again.'
          : `The microphone could not be used: ${errorText(e)}`,
    );
  }
});

async function stopMic(): Promise<void> {
  for (const track of stream?.getTracks() ?? []) track.stop();
  stream = null;
  await face.lipSyncAudio(false);
}

// ---------------------------------------------------------------- what the face does

face.addEventListener('grimace-viseme', (e) => void (visemeEl.textContent = e.detail.viseme));
face.addEventListener('grimace-speechend', (e) => {
  visemeEl.textContent = '–';
  // Lip sync ended by another way of talking (one at a time): the switch says so, and the microphone is released.
  if (e.detail.source === 'audio' && micInput.checked) {
    micInput.checked = false;
    for (const track of stream?.getTracks() ?? []) track.stop();
    stream = null;
  }
});

/** An error's message in the page's words: without the call it names (`playVisemes(timeline, options): `), which the page made. */
function errorText(e: unknown): string {
  return (e instanceof Error ? e.message : String(e)).replace(/^[\w.]+\([^)]*\): /, '');
}

document.documentElement.dataset.ready = 'true';
