// The talk page (demo/talk.html) in Debian's Chromium, at desktop and phone widths, driven as a
// person would: it is linked from the demo; it says the browser has no voices (headless
// Chromium has none) and the face still says a typed sentence, silently, with the emotion
// picked; a pasted Polly or Azure timeline plays, with an audio file or without; a broken one
// gets a message next to its field and the face keeps what it showed; the microphone switch
// says clearly when there is no microphone or it was refused, and with one (Chromium's fake
// device, in a Chromium of this file's own) the mouth follows the sound.
import type { Browser, Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium as launchWith } from '../../scripts/chromium.mjs';
import { type DemoPage, faceDrawn, facePaths, openPage, useDemo } from './demo-support.js';

const setup = useDemo();

const WIDTHS = [
  ['desktop', { width: 1280, height: 900 }],
  ['phone', { width: 390, height: 844 }],
] as const;

/** Opens talk.html in a context of its own (`init`: a script run before the page's), recording what goes wrong. */
async function openTalk(
  viewport: { width: number; height: number },
  {
    browser = setup.browser,
    init,
    permissions = [],
  }: { browser?: Browser; init?: () => void; permissions?: string[] } = {},
): Promise<DemoPage> {
  const talk = await openPage(browser, `${setup.server.url}talk.html`, {
    context: { viewport, reducedMotion: 'no-preference' },
    permissions,
    ...(init ? { init } : {}),
    problems: { warnings: true },
  });
  await faceDrawn(talk.page);
  return talk;
}

/** Starts recording, in the page, every drawing of the face and every viseme the readout shows (window.seen). */
const watch = (page: Page): Promise<void> =>
  page.evaluate(() => {
    const w = window as unknown as { seen: { drawings: Set<string>; visemes: Set<string> } };
    const svg = document.querySelector('#face')!.shadowRoot!.querySelector('svg')!;
    const drawing = () => [...svg.querySelectorAll('path')].map((p) => p.getAttribute('d')).join('|');
    w.seen = { drawings: new Set([drawing()]), visemes: new Set() };
    new MutationObserver(() => w.seen.drawings.add(drawing())).observe(svg, { subtree: true, attributes: true });
    const readout = document.querySelector('#viseme')!;
    new MutationObserver(() => w.seen.visemes.add(readout.textContent!)).observe(readout, {
      childList: true,
      characterData: true,
      subtree: true,
    });
  });
const seen = (page: Page) =>
  page.evaluate(() => {
    const { drawings, visemes } = (window as unknown as { seen: { drawings: Set<string>; visemes: Set<string> } }).seen;
    return { drawings: drawings.size, visemes: [...visemes] };
  });
const emotion = (page: Page) =>
  page.evaluate(() =>
    (document.querySelector('#face') as unknown as { getEmotion(): Record<string, number> }).getEmotion(),
  );
const status = (page: Page) => page.locator('#status').textContent();

/**
 * A speech synthesis of the test's, installed before the page loads: no voices until the page
 * has loaded, then two and a voiceschanged event (as Chrome does); it says each utterance in
 * about half a second (start, a boundary per word, end) and keeps them in `spoken`.
 */
const MOCK_SYNTHESIS = () => {
  class Utterance extends EventTarget {
    text: string;
    rate = 1;
    voice: unknown = null;
    lang = '';
    onstart = null;
    onboundary = null;
    onend = null;
    onerror = null;
    constructor(text: string) {
      super();
      this.text = text;
    }
  }
  const fire = (u: any, type: string, init = {}) => {
    const e = Object.assign(new Event(type), { utterance: u, charIndex: 0, name: 'word' }, init);
    u['on' + type]?.(e);
    u.dispatchEvent(e);
  };
  const voices = [
    { name: 'Test English', lang: 'en-US', default: true, localService: true, voiceURI: 'test-en' },
    { name: 'Test Deutsch', lang: 'de-DE', default: false, localService: true, voiceURI: 'test-de' },
  ];
  let listed: typeof voices = [];
  const synth = Object.assign(new EventTarget(), {
    spoken: [] as any[],
    speaking: false,
    pending: false,
    paused: false,
    getVoices: () => listed,
    speak(u: any) {
      synth.spoken.push(u);
      setTimeout(() => fire(u, 'start'), 20);
      const words = [...u.text.matchAll(/\S+/g)];
      words.forEach((w, i) => setTimeout(() => fire(u, 'boundary', { charIndex: w.index }), 40 + i * 60));
      setTimeout(() => fire(u, 'end'), 80 + words.length * 60);
    },
    cancel() {},
    pause() {},
    resume() {},
  });
  Object.defineProperty(window, 'speechSynthesis', { value: synth, configurable: true });
  (window as any).SpeechSynthesisUtterance = Utterance;
  addEventListener('load', () =>
    setTimeout(() => {
      listed = voices;
      synth.dispatchEvent(new Event('voiceschanged'));
    }, 50),
  );
};

/** A WAV file: `seconds` of a tone at `hz`, 16-bit mono. */
function wav(seconds: number, hz = 220, rate = 16000): Buffer {
  const n = Math.round(seconds * rate);
  const b = Buffer.alloc(44 + n * 2);
  b.write('RIFF', 0);
  b.writeUInt32LE(36 + n * 2, 4);
  b.write('WAVEfmt ', 8);
  b.writeUInt32LE(16, 16);
  b.writeUInt16LE(1, 20);
  b.writeUInt16LE(1, 22);
  b.writeUInt32LE(rate, 24);
  b.writeUInt32LE(rate * 2, 28);
  b.writeUInt16LE(2, 32);
  b.writeUInt16LE(16, 34);
  b.write('data', 36);
  b.writeUInt32LE(n * 2, 40);
  for (let i = 0; i < n; i++) b.writeInt16LE(Math.round(Math.sin((2 * Math.PI * hz * i) / rate) * 12000), 44 + i * 2);
  return b;
}

describe('talk page', () => {
  it('is linked from the demo page', async () => {
    const context = await setup.browser.newContext({ reducedMotion: 'reduce' });
    const page = await context.newPage();
    await page.goto(setup.server.url);
    await page.waitForSelector('html[data-ready="true"]');
    await page.locator('#talk-link').click();
    await page.waitForSelector('html[data-ready="true"]');
    expect(new URL(page.url()).pathname).toBe('/talk.html');
    await context.close();
  });

  for (const [name, viewport] of WIDTHS) {
    it(`${name}: says there are no voices, and the face says a typed sentence silently, through the emotion picked`, async () => {
      const t = await openTalk(viewport);
      const { page } = t;
      await expect.poll(() => page.locator('#voices-note').textContent()).toMatch(/no voices/);
      expect(await page.locator('#voice').isDisabled()).toBe(true);
      // An emotion first: the face smiles, and keeps smiling while it talks.
      await page.locator('#emotion').selectOption({ label: 'joy' });
      await expect.poll(() => emotion(page)).toEqual({ joy: 0.7 });
      await expect
        .poll(async () => {
          const a = await facePaths(page);
          await page.waitForTimeout(150);
          return a === (await facePaths(page));
        })
        .toBe(true);
      const smiling = await facePaths(page);
      await watch(page);
      await page.locator('#text').fill('Hello, how are you?');
      await page.locator('#speak').click();
      await expect.poll(() => status(page)).toBe('Speaking…');
      await expect.poll(() => status(page)).toBe('Done.');
      const s = await seen(page);
      expect(s.drawings).toBeGreaterThan(5); // the mouth moved
      expect(s.visemes.length).toBeGreaterThan(3); // …through the visemes the readout showed
      expect(await emotion(page)).toEqual({ joy: 0.7 });
      await expect.poll(() => facePaths(page)).toBe(smiling); // the mouth closed: the smile as it was
      // A long one, stopped: it ends at once.
      await page
        .locator('#text')
        .fill(
          'This is a much longer sentence, which the face would go on saying for quite a few seconds if nobody stopped it.',
        );
      await page.locator('#speak').click();
      await expect.poll(() => status(page)).toBe('Speaking…');
      await page.locator('#stop').click();
      await expect.poll(() => status(page)).toBe('Done.');
      await expect.poll(() => facePaths(page)).toBe(smiling);
      expect(t.problems).toEqual([]);
      await t.close();
    });

    it(`${name}: plays a pasted Polly or Azure timeline, with an audio file; a broken one gets a message and changes nothing`, async () => {
      const t = await openTalk(viewport);
      const { page } = t;
      await page.locator('#emotion').selectOption({ label: 'anger' });
      await expect.poll(() => emotion(page)).toEqual({ anger: 0.7 });
      await expect
        .poll(async () => {
          const a = await facePaths(page);
          await page.waitForTimeout(150);
          return a === (await facePaths(page));
        })
        .toBe(true);
      const angry = await facePaths(page);
      // Broken: a message next to the field, naming the entry; the face as it was.
      await page.locator('#timeline').fill('[{"time": 0, "viseme": "aa"}, {"time": "soon", "viseme": "oh"}]');
      await page.locator('#play').click();
      const error = page.locator('#timeline-error');
      await expect.poll(() => error.isVisible()).toBe(true);
      expect(await error.textContent()).toMatch(/timeline\[1\]\.time must be a number of seconds/);
      expect(await page.locator('#timeline').getAttribute('aria-invalid')).toBe('true');
      expect(await status(page)).toBe('Ready.');
      expect(await facePaths(page)).toBe(angry);
      // The Polly example plays; the error goes.
      await watch(page);
      await page.locator('#example-polly').click();
      expect(await error.isVisible()).toBe(false);
      await page.locator('#play').click();
      await expect.poll(() => status(page)).toBe('Done.');
      expect((await seen(page)).drawings).toBeGreaterThan(3);
      // The Azure example, with an audio file (a tone): it plays on the audio's clock.
      await page.locator('#example-azure').click();
      await page.locator('#audio-file').setInputFiles({ name: 'hello.wav', mimeType: 'audio/wav', buffer: wav(1.2) });
      await expect.poll(() => page.locator('#audio-note').textContent()).toMatch(/hello\.wav/);
      await watch(page);
      await page.locator('#play').click();
      await expect.poll(() => status(page)).toBe('Playing the timeline with its audio…');
      await expect.poll(() => status(page)).toBe('Done.');
      expect((await seen(page)).drawings).toBeGreaterThan(3);
      expect(await emotion(page)).toEqual({ anger: 0.7 });
      await expect.poll(() => facePaths(page)).toBe(angry);
      // An "audio file" that is not one: said next to the field, and the face as it was.
      await page
        .locator('#audio-file')
        .setInputFiles({ name: 'notes.wav', mimeType: 'audio/wav', buffer: Buffer.from('these are not sounds') });
      await page.locator('#play').click();
      await expect.poll(() => error.textContent()).toMatch(/^The audio file cannot be played/);
      await expect.poll(() => status(page)).toBe('Ready.');
      expect(await facePaths(page)).toBe(angry);
      expect(t.problems).toEqual([]);
      await t.close();
    });

    it(`${name}: the microphone switch says clearly when there is no microphone, or it was refused`, async () => {
      // This Chromium has no audio input.
      const t = await openTalk(viewport);
      await t.page.locator('#mic').click(); // (it unchecks itself at once: no check())
      await expect.poll(() => t.page.locator('#mic-error').textContent()).toMatch(/^No microphone was found/);
      expect(await t.page.locator('#mic').isChecked()).toBe(false);
      expect(t.problems).toEqual([]);
      await t.close();
      // The person said no.
      const refused = await openTalk(viewport, {
        init: () => {
          navigator.mediaDevices.getUserMedia = () =>
            Promise.reject(new DOMException('Permission denied', 'NotAllowedError'));
        },
      });
      await refused.page.locator('#mic').click();
      await expect.poll(() => refused.page.locator('#mic-error').textContent()).toMatch(/^The microphone was refused/);
      expect(await refused.page.locator('#mic').isChecked()).toBe(false);
      expect(await refused.page.locator('#mic-error').isVisible()).toBe(true);
      expect(refused.problems).toEqual([]);
      await refused.close();
    });
  }
});

describe('talk page with voices, and without speech synthesis', () => {
  it('lists the voices once the browser has them, and speaks with the one picked', async () => {
    const t = await openTalk({ width: 1280, height: 900 }, { init: MOCK_SYNTHESIS });
    const { page } = t;
    await expect.poll(() => page.locator('#voices-note').textContent()).toBe('2 voices in this browser.');
    expect(await page.locator('#voice').isDisabled()).toBe(false);
    expect(await page.locator('#voice option').allTextContents()).toEqual([
      "the browser's default",
      'Test English (en-US) · default',
      'Test Deutsch (de-DE)',
    ]);
    await page.locator('#voice').selectOption({ label: 'Test Deutsch (de-DE)' });
    await page.locator('#rate').fill('1.5');
    expect(await page.locator('#rate-value').textContent()).toBe('1.5×');
    await watch(page);
    await page.locator('#text').fill('Guten Tag, how are you? 😮');
    await page.locator('#speak').click();
    await expect.poll(() => status(page)).toBe('Done.');
    const said = await page.evaluate(() =>
      (speechSynthesis as unknown as { spoken: { text: string; rate: number; voice: { name: string } }[] }).spoken.map(
        (u) => ({ text: u.text, rate: u.rate, voice: u.voice?.name }),
      ),
    );
    expect(said).toEqual([
      { text: expect.stringMatching(/^Guten Tag, how are you\?\s*$/), rate: 1.5, voice: 'Test Deutsch' },
    ]);
    expect((await seen(page)).drawings).toBeGreaterThan(3); // the mouth followed the voice
    expect(await emotion(page)).toEqual({ surprise: 0.7 }); // the emoji's expression, at its word
    expect(t.problems).toEqual([]);
    await t.close();
  });

  it('says so where the browser has no speech synthesis, and still speaks silently', async () => {
    const t = await openTalk(
      { width: 390, height: 844 },
      {
        init: () => {
          Object.defineProperty(window, 'speechSynthesis', { value: undefined, configurable: true });
        },
      },
    );
    const { page } = t;
    expect(await page.locator('#voices-note').textContent()).toMatch(/^This browser has no speech synthesis/);
    await watch(page);
    await page.locator('#speak').click();
    await expect.poll(() => status(page)).toBe('Done.');
    expect((await seen(page)).drawings).toBeGreaterThan(3);
    expect(t.problems).toEqual([]);
    await t.close();
  });
});

describe('talk page with a microphone', () => {
  let own: Browser | undefined;
  afterAll(async () => {
    await own?.close();
  });

  it("the mouth follows the microphone (a fake device's tone), and stops when switched off or when the face is given a sentence", async () => {
    own = (await launchWith(['--use-fake-device-for-media-stream', '--autoplay-policy=no-user-gesture-required'], {
      own: true,
    })) as Browser;
    const t = await openTalk({ width: 1280, height: 900 }, { browser: own, permissions: ['microphone'] });
    const { page } = t;
    await watch(page);
    await page.locator('#mic').check();
    await expect.poll(() => status(page)).toBe('Listening to the microphone.');
    await expect.poll(async () => (await seen(page)).drawings).toBeGreaterThan(3);
    await page.locator('#mic').uncheck();
    await expect.poll(() => status(page)).toBe('Ready.');
    // On again, then a sentence: one way of talking at a time, so the switch goes off.
    await page.locator('#mic').check();
    await expect.poll(() => status(page)).toBe('Listening to the microphone.');
    await page.locator('#text').fill('Now I say this.');
    await page.locator('#speak').click();
    await expect.poll(() => page.locator('#mic').isChecked()).toBe(false);
    await expect.poll(() => status(page)).toBe('Done.');
    expect(await page.locator('#mic-error').isVisible()).toBe(false);
    expect(t.problems).toEqual([]);
    await t.close();
  });
});
