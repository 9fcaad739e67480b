// Speech from the page in Chromium, on a test face whose mouth can be read back
// (tests/browser/speech-face.ts): playVisemes on an audio element's clock (the test sets its
// time) and on the page's, bad timelines refused with nothing changed, the events in order,
// one speech at a time, stopSpeaking, blinks and expressions through speech (one overlay),
// pausing when the element leaves the page, the canvas renderer, and lipSyncAudio with
// generated sound.
import { describe, expect, it } from 'vitest';
import { usePage } from './harness.js';
import { SPEECH_PAGE_HELPERS } from './speech-face.js';

const { h, page } = usePage('', { setup: (page) => page.evaluate(SPEECH_PAGE_HELPERS) });

// Cues far apart, so that mid-cue the cue's viseme is the one drawn whatever the coarticulation.
const TIMELINE = [
  { time: 0, viseme: 'sil' },
  { time: 0.2, viseme: 'aa' },
  { time: 0.8, viseme: 'PP' },
  { time: 1.4, viseme: 'oh' },
  { time: 2.0, viseme: 'FF' },
  { time: 2.6, viseme: 'sil' },
];
const MIDDLES: [number, string][] = [
  [0.5, 'aa'],
  [1.1, 'PP'],
  [1.7, 'oh'],
  [2.3, 'FF'],
];

const js = <T>(fn: string): Promise<T> => page.evaluate(fn) as Promise<T>;

describe('playVisemes', () => {
  it("on an audio element's clock: the viseme drawn at time t is the timeline's, as the test sets the time", async () => {
    await js(`(async () => {
      window.f = makeFace();
      window.audio = await silentAudio(3);
      window.played = f.playVisemes(${JSON.stringify(TIMELINE)}, { audio }).then(() => 'resolved');
    })()`);
    for (const [t, viseme] of MIDDLES) {
      await js(`seek(audio, ${t})`);
      await expect.poll(() => js('drawn(f)')).toBe(viseme);
    }
    // Back in time too: it follows a seek either way.
    await js('seek(audio, 0.5)');
    await expect.poll(() => js('drawn(f)')).toBe('aa');
    expect(await js('f.getEmotion()')).toEqual({}); // the mouth is not part of the expression
  });

  it('ends with the audio: the promise resolves and the mouth closes', async () => {
    await js('audio.playbackRate = 4; audio.currentTime = 2.5; audio.play()');
    expect(await js('played')).toBe('resolved');
    await expect.poll(() => js('drawn(f)')).toBe('closed');
    await expect.poll(() => js('f.grimace.animating')).toBe(false);
  });

  it("on the page's clock: plays the timeline through, with the events in order, and resolves", async () => {
    const log = await js<string[]>(`(async () => {
      const log = record(f);
      await f.playVisemes(${JSON.stringify(TIMELINE)});
      log.push('resolved');
      return log;
    })()`);
    expect(log).toEqual([
      'speechstart:timeline',
      'viseme:aa',
      'viseme:PP',
      'viseme:oh',
      'viseme:FF',
      'viseme:sil',
      'speechend:timeline',
      'resolved',
    ]);
    await expect.poll(() => js('drawn(f)')).toBe('closed');
  });

  it('reads Azure viseme events and Polly speech marks', async () => {
    const azure = [
      { visemeId: 0, audioOffset: 0 },
      { visemeId: 2, audioOffset: 2_000_000 },
      { visemeId: 21, audioOffset: 8_000_000 },
      { visemeId: 0, audioOffset: 14_000_000 },
    ];
    const polly = [
      '{"time":0,"type":"viseme","value":"sil"}',
      '{"time":200,"type":"viseme","value":"a"}',
      '{"time":800,"type":"viseme","value":"p"}',
      '{"time":1400,"type":"viseme","value":"sil"}',
    ].join('\n');
    for (const timeline of [azure, polly]) {
      await js(`seek(audio, 0.5)`);
      await js(`window.played = f.playVisemes(${JSON.stringify(timeline)}, { audio }); 0`);
      await expect.poll(() => js('drawn(f)')).toBe('aa');
      await js('seek(audio, 1.1)');
      await expect.poll(() => js('drawn(f)')).toBe('PP');
      await js('f.stopSpeaking(); played');
    }
  });

  it('refuses a bad timeline or option with an error naming the entry, and changes nothing', async () => {
    await js(`seek(audio, 0.5).then(() => { window.played = f.playVisemes(${JSON.stringify(TIMELINE)}, { audio }); })`);
    await expect.poll(() => js('drawn(f)')).toBe('aa');
    const errors = await js<string[]>(`(async () => {
      const why = (p) => p.then(() => 'resolved', (e) => e.name + ': ' + e.message);
      return [
        await why(f.playVisemes([{ time: 0, viseme: 'aa' }, { time: -1, viseme: 'oh' }])),
        await why(f.playVisemes([{ time: 0, viseme: 'aa' }, { time: 1, viseme: 'xx' }])),
        await why(f.playVisemes(${JSON.stringify(TIMELINE)}, { audio: 'song.mp3' })),
        await why(f.playVisemes(${JSON.stringify(TIMELINE)}, { clock: 1 })),
      ];
    })()`);
    expect(errors[0]).toMatch(/^(TypeError|RangeError): .*timeline\[1\]\.time/);
    expect(errors[1]).toMatch(/^(TypeError|RangeError): .*timeline\[1\]\.viseme/);
    expect(errors[2]).toBe(
      'TypeError: playVisemes(timeline, options): options.audio must be an HTMLMediaElement (an <audio> or <video>); got "song.mp3"',
    );
    expect(errors[3]).toBe(
      'TypeError: playVisemes(timeline, options): options.clock must be one of audio; got "clock"',
    );
    // The timeline playing plays on.
    await js('seek(audio, 1.1)');
    await expect.poll(() => js('drawn(f)')).toBe('PP');
  });

  it('one speech at a time: a new one ends the one before (its promise resolves, speechend), and stopSpeaking ends it', async () => {
    const log = await js<string[]>(`(async () => {
      const log = record(f);
      const second = f.playVisemes([{ time: 0, viseme: 'oh' }, { time: 60, viseme: 'sil' }]);
      await played;
      log.push('first resolved');
      f.stopSpeaking();
      await second;
      log.push('second resolved');
      return log;
    })()`);
    // The first ends (its mouth goes to rest: viseme sil) before the second starts; stopped at once, the second says no viseme.
    expect(log).toEqual([
      'viseme:sil',
      'speechend:timeline',
      'speechstart:timeline',
      'first resolved',
      'speechend:timeline',
      'second resolved',
    ]);
    await expect.poll(() => js('drawn(f)')).toBe('closed'); // the mouth closes (smoothly: over CLOSE_MS)
    await expect.poll(() => js('f.grimace.animating')).toBe(false);
  });
});

describe('speech with the rest of the face', () => {
  it('a blink during speech and speech during joy: one overlay for both, and the expression stays the target', async () => {
    await js(`(async () => {
      f.setEmotion({ joy: 1 });
      await seek(audio, 0.5);
      window.played = f.playVisemes(${JSON.stringify(TIMELINE)}, { audio });
      await f.setLife({ seed: 1, at: 0, gaze: false, breathe: false });
    })()`);
    await expect.poll(() => js('drawn(f)')).toBe('aa');
    expect(await js<number>('smile(f)')).toBeGreaterThan(0.9);
    // Held mid-blink: the lid shuts while the mouth still says aa and the smile stays.
    const blink = await js<number>(
      'G.createLife({ blink: true, gaze: false, breathe: false, seed: 1 }).blinksBetween(0, 60000)[0]',
    );
    await js(`f.setLife({ seed: 1, at: ${blink + 40}, gaze: false, breathe: false })`);
    await expect.poll(() => js<number>('lid(f)')).toBeGreaterThan(0.3);
    expect(await js('drawn(f)')).toBe('aa');
    expect(await js<number>('smile(f)')).toBeGreaterThan(0.9);
    expect(await js('f.getEmotion()')).toEqual({ joy: 1 });
    await js('f.setLife(false); f.stopSpeaking(); f.resetEmotion()');
    await expect.poll(() => js('drawn(f)')).toBe('closed');
  });

  it('pauses when the element leaves the page and goes on where it was when it comes back', async () => {
    const log = await js<string[]>(`(async () => {
      const log = record(f);
      window.played = f.playVisemes([{ time: 0, viseme: 'oh' }, { time: 0.3, viseme: 'sil' }]).then(() => log.push('resolved'));
      await new Promise((r) => f.addEventListener('grimace-viseme', r, { once: true }));
      f.remove();
      return log;
    })()`);
    expect(log).toEqual(['speechstart:timeline', 'viseme:oh']);
    await expect.poll(() => js('f.grimace.animating')).toBe(false);
    expect(await js('drawn(f)')).toBe('oh'); // held where it was
    await js('document.body.append(f)');
    await js('played');
    expect(await js('window.f.isConnected')).toBe(true);
  });

  it('works with renderer="canvas": the canvas shows the mouth the timeline says', async () => {
    const pictures = await js<{ closed: string; open: string; again: string }>(`(async () => {
      const c = window.c = makeFace({ renderer: 'canvas' });
      await new Promise((r) => { const t = () => c.shadowRoot.querySelector('canvas')?.width > 100 ? r() : requestAnimationFrame(t); t(); });
      const picture = () => c.shadowRoot.querySelector('canvas').toDataURL();
      const closed = picture();
      await seek(audio, 1.7);
      const playing = c.playVisemes(${JSON.stringify(TIMELINE)}, { audio });
      await new Promise((r) => { const t = () => drawn(c) === 'oh' ? r() : requestAnimationFrame(t); t(); }); // drawn in the frame that moved it
      const open = picture();
      c.stopSpeaking();
      await playing;
      await new Promise((r) => { const t = () => drawn(c) === 'closed' && !c.grimace.animating ? r() : requestAnimationFrame(t); t(); });
      return { closed, open, again: picture() };
    })()`);
    expect(pictures.open).not.toBe(pictures.closed);
    expect(pictures.again).toBe(pictures.closed);
  });
});

describe('the built-in faces', () => {
  it("draw at time t the timeline's viseme blended with the expression: evaluate(face, expression + viseme), SVG and canvas alike", async () => {
    const seen = await js<{ face: string; renderer: string; moved: boolean }[]>(`(async () => {
      const audio = await silentAudio(3);
      await seek(audio, 1.7); // inside oh's segment, beyond the blending window: oh alone, at 1
      const out = [];
      const points = (g) => Object.values(g.segments).flatMap((s) => s.points.flat()).map((v) => Math.round(v * 1000) / 1000);
      const same = (a, b) => JSON.stringify(points(a)) === JSON.stringify(points(b));
      for (const [face, renderer] of [['default', 'svg'], ['default', 'canvas'], ['rosa', 'svg']]) {
        const el = document.createElement('grimace-face');
        el.setAttribute('renderer', renderer);
        el.setAttribute('face', face);
        const loaded = new Promise((r) => el.addEventListener('loadcomplete', r, { once: true }));
        document.body.append(el);
        await loaded;
        const playing = el.playVisemes(${JSON.stringify(TIMELINE)}, { audio });
        const until = (test) => new Promise((r) => { const t = () => test() ? r() : requestAnimationFrame(t); t(); });
        await until(() => same(el.getGeometry(), G.evaluate(el.face, { oh: 1 })));
        const moved = !same(el.getGeometry(), G.evaluate(el.face, {}));
        el.setEmotion({ joy: 0.8 });
        await until(() => same(el.getGeometry(), G.evaluate(el.face, { joy: 0.8, oh: 1 })));
        el.stopSpeaking();
        await playing;
        await until(() => same(el.getGeometry(), G.evaluate(el.face, { joy: 0.8 })) && !el.grimace.animating);
        out.push({ face, renderer, moved });
        el.remove();
      }
      return out;
    })()`);
    expect(seen).toEqual([
      { face: 'default', renderer: 'svg', moved: true },
      { face: 'default', renderer: 'canvas', moved: true },
      { face: 'rosa', renderer: 'svg', moved: true },
    ]);
  });
});

describe('from the light entry', () => {
  it('loads grimace-face.speech.js with the first speech call, not before, and speaks', async () => {
    h.server.file(
      '/__test/speech-light.html',
      `<!doctype html><html><head><meta charset="utf-8">
<script type="module">import '/dist/grimace-face.element.js'; window.__ready = true;</script>
</head><body><grimace-face id="f" emotions="joy:0.5"></grimace-face></body></html>`,
    );
    const p = await h.newPage();
    const requested: string[] = [];
    p.on('request', (r) => requested.push(new URL(r.url()).pathname));
    await p.goto(h.server.url + '/__test/speech-light.html');
    await p.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
    const scripts = () => requested.filter((r) => r.startsWith('/dist/'));
    expect(scripts()).toEqual(['/dist/grimace-face.element.js']);
    const log = await p.evaluate(async () => {
      const f = document.getElementById('f') as any;
      const log: string[] = [];
      f.addEventListener('grimace-speechend', () => log.push('end'));
      await f.playVisemes([
        { time: 0, viseme: 'aa' },
        { time: 0.2, viseme: 'sil' },
      ]);
      f.stopSpeaking();
      return log;
    });
    expect(log).toEqual(['end']);
    expect(scripts()).toEqual(['/dist/grimace-face.element.js', '/dist/grimace-face.speech.js']);
    await p.close();
  });
});

describe('lipSyncAudio', () => {
  it('opens the mouth with loudness and closes it in silence (generated sound through a MediaStream)', async () => {
    await js(`(async () => {
      const gen = new AudioContext();
      await gen.resume();
      const osc = gen.createOscillator();
      osc.frequency.value = 220;
      window.gain = gen.createGain();
      gain.gain.value = 0;
      const out = gen.createMediaStreamDestination();
      osc.connect(gain).connect(out);
      osc.start();
      window.l = makeFace();
      window.log = record(l);
      await l.lipSyncAudio(out.stream);
    })()`);
    const open = () => js<number>('Math.max(...mouth(l).slice(1))'); // sil (index 0) is the mouth at rest
    await expect.poll(() => js('log')).toEqual(['speechstart:audio']);
    expect(await open()).toBeLessThan(0.05);
    await js('gain.gain.value = 0.8');
    await expect.poll(open).toBeGreaterThan(0.3);
    await js('gain.gain.value = 0');
    await expect.poll(open).toBeLessThan(0.02);
    await js('l.lipSyncAudio(false)');
    await expect.poll(() => js<string[]>('log')).toContain('speechend:audio');
    await expect.poll(() => js('l.grimace.animating')).toBe(false);
    const errors = await js<string>(`l.lipSyncAudio('mic').then(() => 'resolved', (e) => e.name + ': ' + e.message)`);
    expect(errors).toBe(
      'TypeError: lipSyncAudio(source): source must be an HTMLMediaElement, a MediaStream or false; got "mic"',
    );
  });

  it("follows an <audio> element's sound (a generated WAV: a tone, then silence), and can again after it stopped", async () => {
    await js(`(async () => {
      window.tone = await silentAudio(4, 1.5);
      window.m = makeFace();
      window.mlog = record(m);
      await m.lipSyncAudio(tone);
    })()`);
    const open = () => js<number>('Math.max(...mouth(m).slice(1))');
    expect(await open()).toBeLessThan(0.02);
    await js('tone.play()');
    await expect.poll(open).toBeGreaterThan(0.3); // the tone
    await expect.poll(open).toBeLessThan(0.02); // the silence after it
    await js('m.lipSyncAudio(false); tone.pause(); tone.currentTime = 0');
    await expect.poll(() => js<string>('mlog.at(-1)')).toBe('speechend:audio');
    expect(await js<string[]>('mlog')).toEqual([
      'speechstart:audio',
      ...(await js<string[]>('mlog.slice(1, -2)')),
      'viseme:sil',
      'speechend:audio',
    ]);
    // Again: the element keeps its one source node, and still plays through the speakers.
    await js('m.lipSyncAudio(tone).then(() => tone.play())');
    await expect.poll(open).toBeGreaterThan(0.3);
    await js('m.stopSpeaking(); tone.pause()');
    await expect.poll(open).toBeLessThan(0.02);
    expect(h.unexpected([/the server responded with a status of 404/, /favicon/])).toEqual([]); // (the favicon)
  });
});
