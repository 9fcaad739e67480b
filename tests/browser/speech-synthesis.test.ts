// speak() in Chromium: against a mocked speech synthesis (installed before the page loads: voices,
// and start, boundary and end fired when the test says), the mouth follows the boundary events,
// emoji set the expression and are not spoken, stopSpeaking cancels, a voice that never starts
// gives way to silent speech; and without speech synthesis or without voices the text plays
// silently at its rate and resolves. The test face is tests/browser/speech-face.ts's.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { useHarness } from './harness.js';
import { SPEECH_PAGE_HELPERS } from './speech-face.js';

let page: Page;
const h = useHarness(async () => {
  page = await open(MOCK_SYNTHESIS);
});

/** A speech synthesis of the test's: two voices; it speaks nothing, and fires what the test asks on the last utterance. */
const MOCK_SYNTHESIS = `(() => {
  class Utterance extends EventTarget {
    constructor(text) { super(); Object.assign(this, { text, rate: 1, voice: null, lang: '', onstart: null, onboundary: null, onend: null, onerror: null }); }
  }
  const fire = (u, type, init) => { const e = Object.assign(new Event(type), { utterance: u, charIndex: 0, name: 'word' }, init); u['on' + type]?.(e); u.dispatchEvent(e); };
  const voices = [
    { name: 'Test English', lang: 'en-US', default: true, localService: true, voiceURI: 'test-en' },
    { name: 'Test Deutsch', lang: 'de-DE', default: false, localService: true, voiceURI: 'test-de' },
  ];
  const synth = {
    spoken: [], cancelled: 0, paused: false,
    getVoices: () => voices,
    speak(u) { this.spoken.push(u); },
    cancel() { this.cancelled++; },
    pause() { this.paused = true; },
    resume() { this.paused = false; },
    addEventListener() {}, removeEventListener() {},
    start() { fire(this.spoken.at(-1), 'start'); },
    boundary(charIndex) { fire(this.spoken.at(-1), 'boundary', { charIndex }); },
    end() { fire(this.spoken.at(-1), 'end'); },
    error(error) { fire(this.spoken.at(-1), 'error', { error }); },
  };
  Object.defineProperty(window, 'speechSynthesis', { value: synth, configurable: true });
  window.SpeechSynthesisUtterance = Utterance;
})()`;

const NO_SYNTHESIS = `Object.defineProperty(window, 'speechSynthesis', { value: undefined, configurable: true }); delete window.SpeechSynthesisUtterance;`;

let pages = 0;
/** A page with dist/grimace-face.js (window.G), the speech helpers and the planner (window.plan), with `init` run before anything else. */
async function open(init: string): Promise<Page> {
  const p = await h.newPage();
  if (init) await p.addInitScript(init);
  const path = `/__test/speech-synthesis${++pages}.html`;
  h.server.file(
    path,
    `<!doctype html><html><head><meta charset="utf-8">
<script type="module">import * as G from '/dist/grimace-face.js'; import { planSpeech } from '/dist/esm/speech/english.js'; window.G = G; window.plan = planSpeech; window.__ready = true;</script>
</head><body></body></html>`,
  );
  await p.goto(h.server.url + path);
  await p.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
  await p.evaluate(SPEECH_PAGE_HELPERS);
  return p;
}

const js = <T>(fn: string, p = page): Promise<T> => p.evaluate(fn) as Promise<T>;

interface Word {
  text: string;
  charIndex: number;
  start: number;
  end: number;
}

describe('speak() with speech synthesis (mocked)', () => {
  const TEXT = '😊 Pop, bob! Fife Vivi. Oho, so slow.';
  const RATE = 0.1; // slow: a viseme lasts 0.6 s or more, and the voice's clock cannot run to the later words before the test sends their boundaries

  it('speaks the text without its emoji, in the voice and at the rate asked for; speechstart when the voice starts', async () => {
    const said = await js<{
      text: string;
      rate: number;
      voice: string;
      lang: string;
      spoken: string;
      log: string[];
    }>(`(async () => {
      window.f = makeFace();
      window.log = record(f);
      window.p = plan(${JSON.stringify(TEXT)}, { rate: ${RATE} });
      window.speaking = f.speak(${JSON.stringify(TEXT)}, { voice: 'Test English', rate: ${RATE} }).then(() => log.push('resolved'));
      await new Promise((r) => { const t = () => speechSynthesis.spoken.length ? r() : setTimeout(t, 10); t(); });
      const u = speechSynthesis.spoken[0];
      return { text: u.text, rate: u.rate, voice: u.voice.name, lang: u.lang, spoken: p.spoken, log: [...log] };
    })()`);
    expect(said).toEqual({
      text: said.spoken,
      rate: RATE,
      voice: 'Test English',
      lang: 'en-US',
      spoken: expect.not.stringContaining('😊'),
      log: [],
    });
    expect(said.text).toContain('Pop, bob!');
    expect(await js('drawn(f)')).toBe('closed'); // nothing moves before the voice starts
    await js('speechSynthesis.start()');
    await expect.poll(() => js<string[]>('log')).toContain('speechstart:voice');
  });

  it('an emoji sets the expression at its word, through a short fade', async () => {
    const want = await js('G.parseEmotions(p.cues[0].emotions)');
    expect(want).toHaveProperty('joy');
    await expect.poll(() => js('f.getEmotion()')).toEqual(want);
  });

  it('the mouth follows the boundary events: the clock re-anchors at the word the voice has reached, forwards and back', async () => {
    const words = await js<Word[]>('p.words');
    /** The visemes of word k: the cues from its start to the next word's. */
    const visemesOf = (k: number) =>
      js<string[]>(
        `p.timeline.filter((c) => c.time >= p.words[${k}].start && c.time < p.words[${k}].end).map((c) => c.viseme)`,
      );
    const [w1, w5] = [await visemesOf(1), await visemesOf(5)];
    expect(w1.filter((v) => w5.includes(v))).toEqual([]); // the test can tell "bob" from "so"
    for (const k of [5, 1]) {
      await js(
        `window.seen = []; f.addEventListener('grimace-viseme', (e) => seen.push(e.detail), { once: true }); speechSynthesis.boundary(${words[k]!.charIndex})`,
      );
      await expect.poll(() => js<unknown[]>('seen.length')).toBe(1);
      const { viseme, time } = (await js<{ viseme: string; time: number }[]>('seen'))[0]!;
      expect(time).toBeGreaterThanOrEqual(words[k]!.start);
      expect(time).toBeLessThanOrEqual(words[k + 1]!.start); // held there until the voice gets to the next word
      expect(await visemesOf(k)).toContain(viseme);
    }
    // Held at the next word's start ("Fife", after a pause) until the voice gets there: the lips rest in the pause.
    await expect.poll(() => js('drawn(f)')).toBe('sil');
  });

  it('resolves when the voice ends, after speechend; the mouth closes', async () => {
    await js('speechSynthesis.end()');
    await expect.poll(() => js<string[]>('log.slice(-2)')).toEqual(['speechend:voice', 'resolved']);
    await expect.poll(() => js('drawn(f)')).toBe('closed');
    await expect.poll(() => js('f.grimace.animating')).toBe(false);
  });

  it('stopSpeaking cancels the voice, closes the mouth and resolves', async () => {
    await js(`window.stopped = f.speak('Oh no, how so?').then(() => 'resolved'); 0`);
    await expect.poll(() => js<number>('speechSynthesis.spoken.length')).toBe(2);
    await js('speechSynthesis.start()');
    await expect.poll(() => js('drawn(f)')).not.toBe('closed');
    const cancelled = await js<number>('speechSynthesis.cancelled');
    await js('f.stopSpeaking()');
    expect(await js('stopped')).toBe('resolved');
    expect(await js<number>('speechSynthesis.cancelled')).toBe(cancelled + 1);
    await expect.poll(() => js('drawn(f)')).toBe('closed');
  });

  it('pauses the voice while the element is out of the page, and resumes it when it is back', async () => {
    await js(`window.paused = f.speak('Wait for me.').then(() => 'resolved'); 0`);
    await expect.poll(() => js<number>('speechSynthesis.spoken.length')).toBe(3);
    await js('speechSynthesis.start(); f.remove()');
    await expect.poll(() => js('speechSynthesis.paused')).toBe(true);
    expect(await js('f.grimace.animating')).toBe(false);
    await js('document.body.append(f)');
    await expect.poll(() => js('speechSynthesis.paused')).toBe(false);
    await js('speechSynthesis.end()');
    expect(await js('paused')).toBe('resolved');
  });

  it('refuses bad arguments with errors naming them, and changes nothing', async () => {
    await js(`window.third = f.speak('Hello there'); 0`);
    await expect.poll(() => js<number>('speechSynthesis.spoken.length')).toBe(4);
    const errors = await js<string[]>(`(async () => {
      const why = (p) => p.then(() => 'resolved', (e) => e.name + ': ' + e.message);
      return [await why(f.speak(42)), await why(f.speak('hi', { rate: 0 })), await why(f.speak('hi', { voice: 3 })), await why(f.speak('hi', { pitch: 2 })), await why(f.speak('hi', 'fast'))];
    })()`);
    expect(errors).toEqual([
      'TypeError: speak(text, options): text must be a string; got 42',
      'RangeError: speak(text, options): options.rate must be from 0.1 to 10; got 0',
      'TypeError: speak(text, options): options.voice must be a voice of speechSynthesis.getVoices(), or its name or language; got 3',
      'TypeError: speak(text, options): options.pitch must be one of voice, rate; got "pitch"',
      'TypeError: speak(text, options): options must be an object with voice, rate; got "fast"',
    ]);
    expect(await js<number>('speechSynthesis.spoken.length')).toBe(4); // nothing said
    const cancelled = await js<number>('speechSynthesis.cancelled');
    await js('speechSynthesis.end(); third');
    expect(await js<number>('speechSynthesis.cancelled')).toBe(cancelled); // the speech went on to its end
  });

  it('a voice refused before it starts (Chrome without a user gesture) gives way to the text played silently', async () => {
    const log = await js<string[]>(`(async () => {
      const log = record(f);
      const n = speechSynthesis.spoken.length;
      const speaking = f.speak('No.', { rate: 4 });
      await new Promise((r) => { const t = () => speechSynthesis.spoken.length > n ? r() : setTimeout(t, 10); t(); });
      speechSynthesis.error('not-allowed');
      await speaking;
      return log;
    })()`);
    expect(log[0]).toBe('speechstart:silent');
    expect(log.at(-1)).toBe('speechend:silent');
  });

  it('a voice that never starts gives way to the text played silently (START_WAIT_MS), which resolves', async () => {
    const log = await js<string[]>(`(async () => {
      const log = record(f);
      await f.speak('Bye.', { rate: 4, voice: 'de' });
      return log;
    })()`);
    expect(await js('speechSynthesis.spoken.at(-1).voice.name')).toBe('Test Deutsch'); // a language picks its voice
    expect(log[0]).toBe('speechstart:silent');
    expect(log.at(-1)).toBe('speechend:silent');
    expect(log.filter((e) => e.startsWith('viseme:')).length).toBeGreaterThan(1);
    expect(h.unexpected([/the server responded with a status of 404/, /favicon/])).toEqual([]); // (the favicon)
  });
});

describe('speak() without speech synthesis, or without voices', () => {
  const TEXT = 'Hello 😠 there, how are you?';

  for (const [name, init] of [
    ['no speechSynthesis at all', NO_SYNTHESIS],
    ["headless Chromium's, with no voices", ''],
  ] as const) {
    it(`${name}: plays the text silently at its rate, with the emoji's expression, and resolves`, async () => {
      const p = await open(init);
      const seen = await js<{
        log: string[];
        times: number[];
        end: number;
        emotions: unknown;
        want: unknown;
        voices: number;
      }>(
        `(async () => {
        const f = makeFace();
        const log = record(f), times = [];
        f.addEventListener('grimace-viseme', (e) => times.push(e.detail.time));
        const p = plan(${JSON.stringify(TEXT)}, { rate: 2 });
        await f.speak(${JSON.stringify(TEXT)}, { rate: 2 });
        return { log, times, end: p.timeline.at(-1).time, emotions: f.getEmotion(), want: G.parseEmotions(p.cues[0].emotions), voices: window.speechSynthesis?.getVoices().length ?? -1 };
      })()`,
        p,
      );
      expect(seen.voices).toBeLessThanOrEqual(0);
      expect(seen.log[0]).toBe('speechstart:silent');
      expect(seen.log.at(-1)).toBe('speechend:silent');
      expect(seen.log.filter((e) => e.startsWith('viseme:')).length).toBeGreaterThan(3);
      // At rate 2 the timeline is the rate-2 plan's: its visemes come no later than its end.
      expect(Math.max(...seen.times)).toBeLessThanOrEqual(seen.end + 0.5);
      expect(Math.max(...seen.times)).toBeGreaterThan(seen.end / 2);
      expect(seen.emotions).toEqual(seen.want);
      await p.close();
    });
  }
});
