// Speech per face in both crowds (createCrowd and createWorkerCrowd), in Chromium: a crowd face
// plays a viseme timeline (playVisemes) through the speech engine's mouth into its viseme
// channels, on top of its expression. With the clock held (`at`), the mouth drawn at time t is
// the one the engine samples at t (the same picture as those weights given as channels); a
// playing timeline resolves once it has played and the mouth has closed; the worker crowd is
// sent the timeline once and samples it itself; bad timelines reject naming the entry, and
// change nothing.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createMouth } from '../../src/speech/mouth.js';
import { readTimeline } from '../../src/speech/timeline.js';
import { VISEMES } from '../../src/facedata/visemes.js';
import { ROOT, usePage } from './harness.js';
import { CROWD_HELPERS, KINDS } from './crowd-helpers.js';

const { page } = usePage('<div id="box"></div>', { setup: (page) => page.evaluate(CROWD_HELPERS) });

/** "Wave to me": Polly speech marks, our own, in Polly's documented format (ms, Polly's viseme names). */
const POLLY = readFileSync(join(ROOT, 'tests/fixtures/speech/polly-wave-to-me.jsonl'), 'utf8');
const TIMELINE = readTimeline(POLLY, 'test');

/** The fixture said three times over (about 2 s): long enough for a loaded machine to draw it in many frames. */
const MARKS = POLLY.trim()
  .split('\n')
  .map((l) => JSON.parse(l) as { time: number });
const SPAN = MARKS[MARKS.length - 1]!.time + 60;
const LONG = [0, 1, 2].flatMap((k) => MARKS.map((m) => JSON.stringify({ ...m, time: m.time + k * SPAN }))).join('\n');

/** The weights the engine samples at t (s), as channels (only those above 0). */
function mouthAt(t: number): Record<string, number> {
  const w = createMouth().sample(TIMELINE, t, new Float64Array(VISEMES.length));
  return Object.fromEntries(VISEMES.map((v, i) => [v, w[i]!] as const).filter(([, x]) => x > 0));
}

/** Times inside the timeline: on three cues and halfway between two. */
const TIMES = [TIMELINE[2]!.time, (TIMELINE[3]!.time + TIMELINE[4]!.time) / 2, TIMELINE[TIMELINE.length - 3]!.time];

describe('speech per face in a crowd', () => {
  for (const kind of KINDS) {
    it(`${kind}: with the clock held, the mouth drawn at t is the timeline's, on top of the expression`, async () => {
      const expected = TIMES.map(mouthAt);
      // The timeline moves the mouth at these times (else the comparison below proves nothing).
      for (const w of expected) expect(Object.keys(w).filter((v) => v !== 'sil').length).toBeGreaterThan(0);
      const r = await page.evaluate(
        async ([kind, polly, times, expected]) => {
          const { T } = window as any;
          const W = 300,
            H = 120;
          const { crowd, el } = T.crowd(kind, W, H, undefined, { cache: false });
          const faces = [0, 1, 2].map((i) =>
            crowd.add({ x: i * 100, y: 0, width: 100, height: 120, emotions: { joy: 0.5 } }),
          );
          await T.still(crowd, W, H, 0);
          const plain = T.picture(crowd, W, H);
          const out = [];
          for (let k = 0; k < times.length; k++) {
            // Face 0 speaks, held at t; face 1 is given the weights as channels; face 2 speaks the same, held at t.
            const f0 = T.frames(crowd);
            void faces[0].playVisemes(polly, { at: times[k] });
            faces[1].setEmotion({ joy: 0.5, ...expected[k] });
            void faces[2].playVisemes(polly, { at: times[k] });
            await T.still(crowd, W, H, f0);
            const now = T.picture(crowd, W, H);
            out.push({
              asChannels: T.differ(T.cell(now, 0, W), T.cell(now, 1, W)),
              same: T.differ(T.cell(now, 0, W), T.cell(now, 2, W)),
              moved: T.differ(T.cell(now, 0, W), T.cell(plain, 0, W)),
              emotion: faces[0].getEmotion(),
              speaking: faces[0].speaking,
            });
          }
          // Stopped: the face shows its expression again.
          faces[0].stopSpeaking();
          faces[2].stopSpeaking();
          faces[1].setEmotion({ joy: 0.5 });
          const f0 = T.frames(crowd);
          await T.still(crowd, W, H, f0);
          const after = T.differ(T.picture(crowd, W, H), plain);
          const speaking = faces[0].speaking;
          crowd.destroy();
          el.remove();
          return { out, after, speaking };
        },
        [kind, POLLY, TIMES, expected] as const,
      );
      for (const o of r.out) {
        expect(o.moved).toBeGreaterThan(0.002); // the mouth shows
        expect(o.asChannels).toBeLessThan(0.0005); // …as the engine's weights at t
        expect(o.same).toBe(0);
        expect(o.emotion).toEqual({ joy: 0.5 }); // visemes are not part of the expression
        expect(o.speaking).toBe(true);
      }
      // The three times are three different mouths.
      expect(new Set(r.out.map((o) => o.moved.toFixed(4))).size).toBeGreaterThan(1);
      expect(r.speaking).toBe(false);
      expect(r.after).toBeLessThan(0.0005);
    });
  }

  for (const kind of KINDS) {
    it(`${kind}: a timeline plays on the crowd's clock and resolves when it has played; a new one replaces it`, async () => {
      const r = await page.evaluate(
        async ([kind, polly, long]) => {
          const { T } = window as any;
          const W = 200,
            H = 120;
          const { crowd, el } = T.crowd(kind, W, H, undefined, { cache: false });
          const [a, b] = [0, 1].map((i) => crowd.add({ x: i * 100, y: 0, width: 100, height: 120 }));
          await T.still(crowd, W, H, 0);
          const plain = T.picture(crowd, W, H);
          const events: string[] = [];
          for (const e of ['grimace-speechstart', 'grimace-speechend']) a.addEventListener(e, () => events.push(e));
          // A first timeline, replaced by a second before it ends: the first resolves then.
          let first = 'pending';
          const one = a.playVisemes(polly, { at: 0.3 }).then(() => {
            first = 'resolved';
          });
          const f0 = T.frames(crowd);
          const t0 = performance.now();
          const two = a.playVisemes(long);
          await one;
          const replaced = first;
          // While it plays, the picture changes from frame to frame (the mouth moves); then it ends.
          const pictures = new Set();
          let done = false;
          void two.then(() => {
            done = true;
          });
          while (!done) {
            pictures.add(T.digest(T.picture(crowd, W, H)));
            await T.wait(20);
          }
          const took = performance.now() - t0;
          const speaking = a.speaking;
          await T.still(crowd, W, H, f0);
          const after = T.differ(T.picture(crowd, W, H), plain);
          // stopSpeaking ends one at once.
          const three = a.playVisemes(polly);
          a.stopSpeaking();
          await three;
          const b0 = b.speaking;
          // Destroyed while its faces speak: their promises resolve.
          const last = [a.playVisemes(long), b.playVisemes(polly, { at: 0.2 })];
          crowd.destroy();
          el.remove();
          await Promise.all(last);
          return { replaced, pictures: pictures.size, took, speaking, after, events, b0 };
        },
        [kind, POLLY, LONG] as const,
      );
      const long = readTimeline(LONG, 'test');
      const end = long[long.length - 1]!.time * 1000;
      expect(r.replaced).toBe('resolved');
      expect(r.took).toBeGreaterThanOrEqual(end); // not before its last cue
      expect(r.pictures).toBeGreaterThan(2);
      expect(r.speaking).toBe(false);
      expect(r.after).toBeLessThan(0.0005); // the mouth closed: the face as it was
      // Replaced, played, stopped, and ended by the crowd's destroy().
      expect(r.events).toEqual(Array(4).fill(['grimace-speechstart', 'grimace-speechend']).flat());
      expect(r.b0).toBe(false);
    });
  }

  it('refuses bad timelines and options, naming the entry, and changes nothing', async () => {
    const r = await page.evaluate(
      async ([polly]) => {
        const { T } = window as any;
        const { crowd, el } = T.crowd('page', 100, 120, undefined, { cache: false });
        const f = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
        void f.playVisemes(polly, { at: 0.4 });
        await T.still(crowd, 100, 120, 0);
        const before = T.picture(crowd, 100, 120);
        const tries = [
          () =>
            f.playVisemes([
              { time: 0, viseme: 'aa' },
              { time: 'soon', viseme: 'oh' },
            ]),
          () =>
            f.playVisemes([
              { time: 0, viseme: 'aa' },
              { time: 0.2, viseme: 'xx' },
            ]),
          () => f.playVisemes('{"time":0,"type":"viseme","value":"p"}\nnot json'),
          () => f.playVisemes(42),
          () => f.playVisemes(polly, { at: -1 }),
          () => f.playVisemes(polly, { audio: {} }),
        ];
        const out = [];
        for (const t of tries) {
          try {
            await t();
            out.push('no error');
          } catch (e: any) {
            out.push(`${e.name}: ${e.message}`);
          }
        }
        await T.still(crowd, 100, 120, 0);
        const changed = T.differ(T.picture(crowd, 100, 120), before);
        const speaking = f.speaking;
        crowd.destroy();
        el.remove();
        return { out, changed, speaking };
      },
      [POLLY] as const,
    );
    expect(r.out[0]).toMatch(/^TypeError: playVisemes\(timeline\): timeline\[1\]\.time/);
    expect(r.out[1]).toMatch(/^RangeError: playVisemes\(timeline\): timeline\[1\]\.viseme/);
    expect(r.out[2]).toMatch(/^TypeError: playVisemes\(timeline\): timeline line 2/);
    expect(r.out[3]).toMatch(/^TypeError: playVisemes\(timeline\): timeline must be/);
    expect(r.out[4]).toMatch(/^TypeError: playVisemes\(timeline, options\): options\.at must be a time in seconds/);
    expect(r.out[5]).toMatch(/^TypeError: playVisemes\(timeline, options\): options\.audio must be at/);
    expect(r.changed).toBe(0);
    expect(r.speaking).toBe(true); // the held timeline still plays
  });
});

describe('a worker crowd samples speech in its workers', () => {
  it('a face moved to another band takes its timeline and clock along', async () => {
    const t = TIMES[0]!;
    const expected = mouthAt(t);
    const r = await page.evaluate(
      async ([polly, t, expected]) => {
        const { T } = window as any;
        const W = 200,
          H = 240;
        const { crowd, el } = T.crowd('workers', W, H, undefined, { cache: false });
        // Two rows, two bands: a speaks (held) in the top one, b shows the weights as channels.
        const a = crowd.add({ x: 0, y: 0, width: 100, height: 120 });
        const b = crowd.add({ x: 100, y: 0, width: 100, height: 120, emotions: expected });
        const c = crowd.add({ x: 0, y: 120, width: 100, height: 120 });
        crowd.add({ x: 100, y: 120, width: 100, height: 120 });
        void a.playVisemes(polly, { at: t });
        await T.still(crowd, W, H, 0);
        const before = T.differ(T.cell(T.picture(crowd, W, H), 0, W, 0), T.cell(T.picture(crowd, W, H), 1, W, 0));
        // a and c change places: a is drawn by the other worker now.
        const bands = crowd.canvases.map((canvas: HTMLCanvasElement) => canvas.style.top);
        a.setBox({ x: 0, y: 120, width: 100, height: 120 });
        c.setBox({ x: 0, y: 0, width: 100, height: 120 });
        const f0 = T.frames(crowd);
        await T.still(crowd, W, H, f0);
        const now = T.picture(crowd, W, H);
        const after = T.differ(T.cell(now, 0, W, 1), T.cell(now, 1, W, 0));
        const speaking = a.speaking;
        crowd.destroy();
        el.remove();
        return { before, after, speaking, bands };
      },
      [POLLY, t, expected] as const,
    );
    expect(r.bands).toEqual(['0px', '120px']);
    expect(r.before).toBeLessThan(0.0005);
    expect(r.after).toBeLessThan(0.0005);
    expect(r.speaking).toBe(true);
  });

  it('sends a timeline once, not a message per frame', async () => {
    const r = await page.evaluate(
      async ([polly]) => {
        const { T } = window as any;
        let posted = 0;
        const post = Worker.prototype.postMessage;
        Worker.prototype.postMessage = function (this: Worker, ...args: any[]) {
          posted++;
          return (post as any).apply(this, args);
        };
        try {
          const { crowd, el } = T.crowd('workers', 400, 240, undefined, { cache: false });
          const faces = Array.from({ length: 8 }, (_, i) =>
            crowd.add({ x: (i % 4) * 100, y: Math.floor(i / 4) * 120, width: 100, height: 120 }),
          );
          await T.until(() => crowd.stats.frames > 0);
          // A long timeline (the cues of the fixture, again and again for a minute).
          const cues: unknown[] = [];
          const lines = polly
            .trim()
            .split('\n')
            .map((l: string) => JSON.parse(l));
          const span = lines[lines.length - 1].time + 100;
          for (let k = 0; k < 60_000 / span; k++) for (const m of lines) cues.push({ ...m, time: m.time + k * span });
          const sent = posted;
          const ends = faces.map((f: any) => f.playVisemes(cues));
          const calls = posted - sent;
          const frames = crowd.stats.frames;
          await T.until(() => crowd.stats.frames >= frames + 30);
          const result = {
            calls,
            perFrame: (posted - sent - calls) / (crowd.stats.frames - frames),
            frames: crowd.stats.frames - frames,
            workers: crowd.workers,
          };
          for (const f of faces) f.stopSpeaking();
          await Promise.all(ends);
          crowd.destroy();
          el.remove();
          return result;
        } finally {
          Worker.prototype.postMessage = post;
        }
      },
      [POLLY] as const,
    );
    expect(r.workers).toBe(2);
    expect(r.calls).toBe(8); // one message per face's timeline
    expect(r.frames).toBeGreaterThanOrEqual(30);
    expect(r.perFrame).toBe(0);
  });
});
