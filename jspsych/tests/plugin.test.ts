// The jsPsych plugin in Chromium with the real jsPsych 8 (from the registry), loaded as a plain
// page loads it (jsPsych's browser build, grimace-face's element as a module script, the
// plugin's one-file build) and, once, from a bundle. An in-page frame recorder watches every
// frame: after each frame is drawn it notes which face element is visible, which face it shows
// and a digest of its drawing, so the tests check the recorded data against what was on screen.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { build } from 'esbuild';
import { ROOT, startHarness, type Harness } from '../../tests/browser/harness.js';
// @ts-expect-error: a plain .mjs script without type declarations
import { buildPlugin } from '../scripts/build.mjs';

let h: Harness;

beforeAll(async () => {
  await buildPlugin({ types: false });
  h = await startHarness();
  h.server.file('/favicon.ico', '', 'image/x-icon'); // Chromium asks for it
}, 120_000);

afterAll(async () => {
  await h?.close();
});

/**
 * The recorder: each frame's rAF timestamp, then, after that frame has been drawn (a message
 * posted from the frame callback runs once rendering is done), what was visible. Faces are
 * numbered in the order they appear in the page (0, 1, …), one per trial.
 */
const RECORDER = `
<script>
window.__frames = []; window.__inputs = [];
const serial = new WeakMap(); let faces = 0;
const digest = (s) => { let x = 5381; for (let i = 0; i < s.length; i++) x = (x * 33 + s.charCodeAt(i)) | 0; return x; };
const shown = (el) => !!el && el.isConnected && getComputedStyle(el).visibility === 'visible';
requestAnimationFrame(function tick(t) {
  requestAnimationFrame(tick);
  const ch = new MessageChannel();
  ch.port1.onmessage = () => {
    const f = document.querySelector('grimace-face');
    if (f && !serial.has(f)) serial.set(f, faces++);
    const svg = f?.shadowRoot?.querySelector('svg');
    const r = f?.getBoundingClientRect();
    window.__frames.push({
      t, face: f ? serial.get(f) : -1, visible: shown(f),
      fixation: shown(document.querySelector('.grimace-fixation')), answer: shown(document.querySelector('.grimace-answer')), mask: shown(document.querySelector('.grimace-mask')),
      isDefault: f?.face ? f.face === window.__defaultFace : null, drawing: svg ? digest(svg.innerHTML) : 0,
      inView: r ? r.top >= 0 && r.bottom <= innerHeight && r.left >= 0 && r.right <= innerWidth : null,
    });
  };
  ch.port2.postMessage(0);
});
for (const type of ['keydown', 'click']) addEventListener(type, (e) => window.__inputs.push({ type, t: e.timeStamp }), true);
</script>`;

/** A plain page: jsPsych's browser build, the element as a module script, the plugin's one-file build. */
let pages = 0;
function plainPage(script: string, body = '', init = ''): string {
  // Digits only: a random name in letters can spell an emotion ("…joy…"), which the tests that
  // scan the page (its URL included) for emotion names would find.
  const path = `/__jspsych/page-${++pages}-${Math.floor(Math.random() * 1e9)}.html`;
  h.server.file(
    path,
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="stylesheet" href="/node_modules/jspsych/css/jspsych.css">
<script src="/node_modules/jspsych/dist/index.browser.min.js"></script>
<script type="module">import { getDefaultFace } from '/dist/grimace-face.element.js'; window.__defaultFace = getDefaultFace();</script>
<script src="/jspsych/dist/index.global.js"></script>
${RECORDER}
</head><body>${body}<script>
window.__done = false;
window.jsPsych = initJsPsych({ ${init} on_finish() { window.__done = true; } });
${script}
</script></body></html>`,
  );
  return h.server.url + path;
}

interface Frame {
  t: number;
  face: number;
  visible: boolean;
  fixation: boolean;
  answer: boolean;
  mask: boolean;
  isDefault: boolean | null;
  drawing: number;
  inView: boolean | null;
}

const frames = (page: Page): Promise<Frame[]> => page.evaluate(() => (window as any).__frames);
const results = (page: Page): Promise<Record<string, any>[]> =>
  page.evaluate(() => (window as any).jsPsych.data.get().values());
const inputs = (page: Page): Promise<{ type: string; t: number }[]> => page.evaluate(() => (window as any).__inputs);

/**
 * Waits until face number `n` has been on screen for `ms` (so an answer comes after its onset)
 * and for at least `count` recorded frames (a busy machine may give few frames in that time).
 */
async function waitShown(page: Page, n: number, ms = 120, count = 1): Promise<void> {
  await page.waitForFunction(
    ([n, ms, count]) => {
      const f = (window as any).__frames as Frame[];
      const shown = f.filter((x) => x.face === n && x.visible);
      return shown.length >= count && f[f.length - 1]!.t - shown[0]!.t >= ms;
    },
    [n, ms, count] as const,
  );
}

/** The onset the recorder saw: the first frame after which face `n` was visible; the frame before it had it hidden. */
function onsetOf(list: Frame[], n: number): Frame {
  const i = list.findIndex((x) => x.face === n && x.visible);
  expect(i, `face ${n} never visible`).toBeGreaterThan(0);
  expect(list[i - 1]!.visible && list[i - 1]!.face === n).toBe(false);
  return list[i]!;
}

async function openPage(
  script: string,
  options: {
    width?: number;
    height?: number;
    scale?: number;
    reducedMotion?: 'reduce';
    body?: string;
    init?: string;
    requests?: string[];
  } = {},
): Promise<Page> {
  const page = await h.browser.newPage({
    viewport: { width: options.width ?? 800, height: options.height ?? 600 },
    deviceScaleFactor: options.scale ?? 1,
  });
  page.on('pageerror', (e) => h.problems.push({ kind: 'pageerror', text: String(e.stack ?? e) }));
  page.on('console', (m) => {
    if (m.type() === 'error') h.problems.push({ kind: 'console', text: m.text() });
  });
  if (options.reducedMotion) await page.emulateMedia({ reducedMotion: options.reducedMotion });
  page.on('request', (r) => options.requests?.push(r.url()));
  await page.goto(plainPage(script, options.body, options.init));
  return page;
}

describe('a timeline in jsPsych', () => {
  it('runs three trials answered by key, button and rating; rt is measured from the first visible frame', async () => {
    const page = await openPage(`jsPsych.run([
      { type: jsPsychGrimaceFace, emotions: { joy: 0.75 }, choices: ['yes', 'no'], keys: ['f', 'j'], prompt: '<p>Happy?</p>' },
      { type: jsPsychGrimaceFace, face: 'rosa', emotions: { sadness: 0.5 }, choices: ['first', 'second', 'third'], size: 200 },
      { type: jsPsychGrimaceFace, mood: [0.6, 0.4], rating: { min: 1, max: 5, min_label: 'not at all', max_label: 'very' }, exaggeration: 1.4 },
    ]);`);
    await waitShown(page, 0);
    await page.keyboard.press('j');
    await waitShown(page, 1);
    await page.getByRole('button', { name: 'second' }).click();
    await waitShown(page, 2);
    await page.getByRole('button', { name: '4' }).click();
    await page.waitForFunction(() => (window as any).__done);
    const [data, list, input] = await Promise.all([results(page), frames(page), inputs(page)]);
    await page.close();

    expect(data.map((d) => [d.response, d.response_source])).toEqual([
      ['no', 'key'],
      ['second', 'button'],
      [4, 'button'],
    ]);
    expect(data.map((d) => d.face)).toEqual(['default', 'rosa', 'default']);
    expect(data[0]).toMatchObject({
      emotions: { joy: 0.75 },
      mood: null,
      exaggeration: 1,
      fade: 0,
      expression_arrived: 0,
      exposure_frames: null,
    });
    expect(data[1]!.emotions).toEqual({ sadness: 0.5 });
    // The mood is recorded, and the emotions it became on this face.
    expect(data[2]).toMatchObject({ mood: [0.6, 0.4], exaggeration: 1.4 });
    expect(Object.keys(data[2]!.emotions).length).toBeGreaterThan(0);

    const answers = [input.find((x) => x.type === 'keydown')!, ...input.filter((x) => x.type === 'click')];
    for (let n = 0; n < 3; n++) {
      const onset = onsetOf(list, n);
      expect(data[n]!.stimulus_onset).toBeCloseTo(onset.t, 2);
      expect(data[n]!.rt).toBe(Math.round(answers[n]!.t - onset.t));
      expect(data[n]!.rt).toBeGreaterThanOrEqual(120);
      // The face, its size and the screen, as they were.
      expect(data[n]).toMatchObject({
        viewport_width: 800,
        viewport_height: 600,
        device_pixel_ratio: 1,
        face_in_view: true,
      });
    }
    expect([data[0]!.face_width_css, data[0]!.face_height_css]).toEqual([250, 300]); // 300 px asked, at most 50vh × 5/6
    expect([data[1]!.face_width_css, data[1]!.face_height_css, data[1]!.face_width_device]).toEqual([200, 240, 200]);
    expect(h.unexpected()).toEqual([]);
  });

  it('on a phone (375 × 667 at 2x), each face is wholly in view from its first frame: below a tall header, and after a trial that was scrolled down', async () => {
    const long = `prompt: '<p>' + 'A long question. '.repeat(30) + '</p>', choices: ['a', 'b', 'c', 'd', 'e', 'f'], keys: ['a', 'b', 'c', 'd', 'e', 'f']`;
    const page = await openPage(
      `jsPsych.run([
      { type: jsPsychGrimaceFace, emotions: { surprise: 1 }, ${long} },
      { type: jsPsychGrimaceFace, emotions: { fear: 1 }, ${long} },
    ]);`,
      {
        width: 375,
        height: 667,
        scale: 2,
        body: '<header style="height: 900px">The study</header><div id="experiment"></div>',
        init: "display_element: 'experiment',",
      },
    );
    await waitShown(page, 0, 300, 4);
    const beforeScroll = await page.evaluate(() => performance.now());
    await page.getByRole('button', { name: 'f' }).click(); // below the fold: the page scrolls down to it
    await waitShown(page, 1, 300, 4);
    await page.keyboard.press('c');
    await page.waitForFunction(() => (window as any).__done);
    const [data, list] = await Promise.all([results(page), frames(page)]);
    await page.close();
    // The first face until the click scrolled, the second all along.
    const first = list.filter((f) => f.face === 0 && f.visible && f.t < beforeScroll);
    const second = list.filter((f) => f.face === 1 && f.visible);
    expect(first.length).toBeGreaterThan(3);
    expect(second.length).toBeGreaterThan(3);
    expect([...first, ...second].every((f) => f.inView)).toBe(true);
    expect(data.map((d) => d.response)).toEqual(['f', 'c']);
    for (const d of data) {
      expect(d).toMatchObject({ viewport_width: 375, viewport_height: 667, device_pixel_ratio: 2, face_in_view: true });
      expect(d.face_width_device).toBe(Math.round(d.face_width_css * 2));
      expect(d.face_width_css).toBeLessThanOrEqual(375 * 0.9);
    }
  });
});

describe('timed exposure', () => {
  it('fixation, then the face for stimulus_duration, then the mask: the frames recorded are the frames it was on screen', async () => {
    const page = await openPage(`jsPsych.run([
      { type: jsPsychGrimaceFace, emotions: { fear: 0.8 }, fixation_duration: 150, stimulus_duration: 100, mask: true, mask_duration: 100, choices: ['x', 'y'], keys: ['x', 'y'] },
    ]);`);
    await page.waitForFunction(() => (window as any).__frames.some((f: Frame) => f.face === 0 && f.visible));
    await page.waitForFunction(() => {
      const f = (window as any).__frames as Frame[];
      const last = f.map((x) => x.visible).lastIndexOf(true);
      return last >= 0 && f.length - last > 20; // the face has gone, and the mask with it
    });
    await page.keyboard.press('y');
    await page.waitForFunction(() => (window as any).__done);
    const [[d], list] = await Promise.all([results(page), frames(page)]);
    await page.close();

    const onset = onsetOf(list, 0);
    const visible = list.filter((f) => f.visible);
    expect(d!.exposure_frames).toBe(visible.length);
    // One run of frames: hidden after it, and it lasted about the duration asked (the span ends on the nearest frame).
    const from = list.indexOf(visible[0]!);
    expect(list.slice(from, from + visible.length).every((f) => f.visible)).toBe(true);
    expect(d!.exposure_ms).toBeGreaterThanOrEqual(100 - d!.frame_interval / 2);
    expect(d!.exposure_ms).toBeCloseTo(list[from + visible.length]!.t - onset.t, 0);
    // The fixation came before the face, the mask after it, never together.
    const fixation = list.filter((f) => f.fixation);
    const mask = list.filter((f) => f.mask);
    expect(fixation.length).toBeGreaterThan(0);
    expect(mask.length).toBeGreaterThan(0);
    expect(fixation.every((f) => f.t < onset.t && !f.visible && !f.answer)).toBe(true); // alone on the screen
    expect(onset.answer).toBe(true); // the prompt and the answers come with the face
    expect(mask.every((f) => f.t > onset.t && !f.visible)).toBe(true);
    expect(list.at(-1)!.mask).toBe(false); // mask_duration ended it
    expect(d).toMatchObject({ response: 'y', response_source: 'key', stimulus_duration: 100 });
    expect(h.unexpected()).toEqual([]);
  });
});

describe('answers and time limits', () => {
  it('a key pressed during the fixation does not count; trial_duration ends a trial without an answer; response_ends_trial: false keeps the first answer', async () => {
    const page = await openPage(`jsPsych.run([
      { type: jsPsychGrimaceFace, emotions: { joy: 0.4 }, fixation_duration: 3000, choices: ['left', 'right'], keys: ['f', 'j'] },
      { type: jsPsychGrimaceFace, emotions: { joy: 0.4 }, keys: ['f'], trial_duration: 300 },
      { type: jsPsychGrimaceFace, emotions: { joy: 0.4 }, choices: ['left', 'right'], keys: ['f', 'j'], response_ends_trial: false, trial_duration: 2000 },
    ]);`);
    await page.waitForFunction(() => (window as any).__frames.some((f: Frame) => f.fixation));
    await page.keyboard.press('f'); // before the face: ignored
    await waitShown(page, 0, 120, 6);
    await page.keyboard.press('j');
    await waitShown(page, 2); // (the two keys must come within the trial's 2 s)
    await page.keyboard.press('f');
    await page.keyboard.press('j'); // a second answer: not recorded
    await page.waitForFunction(() => (window as any).__done);
    const [data, list, input] = await Promise.all([results(page), frames(page), inputs(page)]);
    await page.close();
    const keys = input.filter((x) => x.type === 'keydown');
    expect(keys[0]!.t).toBeLessThan(onsetOf(list, 0).t);
    // Without a stimulus_duration, each face stays on screen from its onset to the end of its trial.
    for (const n of [0, 1, 2]) {
      const after = list.slice(list.indexOf(onsetOf(list, n))).filter((f) => f.face === n); // (the element leaves with its trial)
      // The first face was waited for over six frames, the third's trial lasts 2 s; the 300 ms
      // one has as many frames as the machine gave (its span is checked below).
      expect(after.length).toBeGreaterThan(n === 1 ? 1 : 5);
      expect(after.every((f) => f.visible)).toBe(true);
    }
    expect(data[0]).toMatchObject({ response: 'right', rt: Math.round(keys[1]!.t - onsetOf(list, 0).t) });
    expect(data[1]).toMatchObject({ response: null, response_source: null, rt: null });
    expect(data[2]).toMatchObject({ response: 'left', rt: Math.round(keys[2]!.t - onsetOf(list, 2).t) });
    // The time limit runs from the onset.
    const last = list.filter((f) => f.face === 1 && f.visible).at(-1)!;
    expect(last.t - onsetOf(list, 1).t).toBeGreaterThanOrEqual(300 - 2 * data[1]!.frame_interval);
  });
});

describe('the face shown is the face recorded', () => {
  const FACEDATA = JSON.stringify(
    ['muscles.xml', 'features.xml', 'emotions.xml', 'actions.xml', 'expressions.xml'].map((f) => `/facedata/${f}`),
  );

  it('a loaded face (Facedata files, or rosa) is drawn before it shows, and its fade morphs from neutral', async () => {
    const page = await openPage(`jsPsych.run([
      { type: jsPsychGrimaceFace, facedata: ${FACEDATA}, emotions: { joy: 1 }, fade: 1.5, choices: ['ok'] },
      { type: jsPsychGrimaceFace, face: 'rosa', emotions: { anger: 1 }, fade: 1.5, choices: ['ok'] },
    ]);`);
    // (A fade of 1.5 s: drawn over more than five frames even where a busy machine gives few.)
    for (const n of [0, 1]) {
      await waitShown(page, n, 1800);
      await page.getByRole('button', { name: 'ok' }).click();
    }
    await page.waitForFunction(() => (window as any).__done);
    const [data, list] = await Promise.all([results(page), frames(page)]);
    await page.close();
    for (const n of [0, 1]) {
      const onScreen = list.filter((f) => f.face === n && f.visible);
      // Never the default face object: a loaded face, from the first visible frame on.
      expect(onScreen.every((f) => f.isDefault === false)).toBe(true);
      // A morph: the drawing changes from frame to frame over the fade, then stays.
      const changes = onScreen.filter((f, i) => i > 0 && f.drawing !== onScreen[i - 1]!.drawing).length;
      expect(changes).toBeGreaterThan(5);
      expect(data[n]).toMatchObject({ fade: 1.5 });
      expect(data[n]!.expression_arrived).toBeGreaterThanOrEqual(1500 - 20);
    }
    expect(data[0]!.face).toBe(JSON.parse(FACEDATA).join(' '));
    expect(h.unexpected()).toEqual([]);
  });

  it('with reduced motion the fade is skipped, and recorded as 0', async () => {
    const page = await openPage(
      `jsPsych.run([
      { type: jsPsychGrimaceFace, emotions: { disgust: 0.9 }, fade: 1.5, choices: ['ok'] },
    ]);`,
      { reducedMotion: 'reduce' },
    );
    await waitShown(page, 0, 300);
    await page.getByRole('button', { name: 'ok' }).click();
    await page.waitForFunction(() => (window as any).__done);
    const [[d], list] = await Promise.all([results(page), frames(page)]);
    await page.close();
    const onScreen = list.filter((f) => f.visible);
    expect(new Set(onScreen.map((f) => f.drawing)).size).toBe(1); // the expression from the first frame on
    expect(d).toMatchObject({ fade: 0, expression_arrived: 0, emotions: { disgust: 0.9 } });
  });
});

describe('nothing tells the participant the answer', () => {
  // (The drawing itself holds numbers, which a determined participant could decode; the page's
  // own script holds the timeline. Neither is read out, shown, or in a URL.)
  it('no emotion name or percentage in the DOM (shadow roots too), the accessibility tree or a request: the face is an image named "face"', async () => {
    const requests: string[] = [];
    const page = await openPage(
      `jsPsych.run([
      { type: jsPsychGrimaceFace, face: 'rosa', emotions: { fear: 0.7, surprise: 0.4 }, fade: 0.3, choices: ['first', 'second'] },
    ]);`,
      { requests },
    );
    const scan = () =>
      page.evaluate(() => {
        const face = document.querySelector('grimace-face') as any;
        const names = [...face.emotionLabels, ...face.expressions] as string[];
        const html = (root: Document | ShadowRoot): string =>
          [...root.querySelectorAll('*')]
            .map((el) => el.outerHTML + (el.shadowRoot ? html(el.shadowRoot) : ''))
            .join('');
        const text =
          html(document)
            .replace(/<script[^]*?<\/script>/g, '')
            .toLowerCase() +
          document.title.toLowerCase() +
          location.href.toLowerCase();
        return {
          names,
          found: names
            .filter((n) => text.includes(n.toLowerCase()))
            .map((n) => {
              const i = text.indexOf(n.toLowerCase());
              return `${n} in …${text.slice(Math.max(0, i - 120), i + 60)}…`;
            }),
          values: ['70%', '40%', '70 %', '40 %'].filter((v) => text.includes(v)),
        };
      });
    await waitShown(page, 0, 0);
    const atOnset = await scan();
    await waitShown(page, 0, 500);
    const arrived = await scan();
    const tree = await page.locator('body').ariaSnapshot();
    await page.getByRole('button', { name: 'first' }).click();
    await page.waitForFunction(() => (window as any).__done);
    await page.close();
    expect(atOnset.names).toContain('fear');
    expect(atOnset.found).toEqual([]);
    expect(arrived.found).toEqual([]);
    expect([...atOnset.values, ...arrived.values]).toEqual([]);
    expect(tree).toContain('img "face"');
    for (const n of atOnset.names) expect(tree.toLowerCase()).not.toContain(n.toLowerCase());
    expect(requests.some((u) => u.includes('face-rosa'))).toBe(true); // the face loaded on first use
    expect(requests.filter((u) => atOnset.names.some((n) => u.toLowerCase().includes(n.toLowerCase())))).toEqual([]);
  });
});

describe('bad parameters', () => {
  it('stop the experiment with a clear error, shown on the page and rejected by jsPsych.run', async () => {
    const page = await openPage('');
    const cases = {
      'unknown emotion': { emotions: { suprise: 0.5 }, choices: ['a'] },
      'unknown face': { face: 'bob', emotions: { joy: 0.5 }, choices: ['a'] },
      'missing file': { facedata: ['/facedata/muscles.xml', '/facedata/nope.xml'], choices: ['a'] },
      'emotions and mood': { emotions: { joy: 0.5 }, mood: [0.2, 0.2], choices: ['a'] },
      'a label that tells': { emotions: { joy: 0.5 }, label: 'Joy face', choices: ['a'] },
      'keys without choices to match': { choices: ['a', 'b'], keys: ['f'] },
    };
    const out = await page.evaluate(async (cases) => {
      const result: Record<string, { rejected: string; shown: string }> = {};
      for (const [name, params] of Object.entries(cases)) {
        const box = document.createElement('div');
        document.body.append(box);
        const jsPsych = (window as any).initJsPsych({ display_element: box });
        const rejected = await jsPsych.run([{ type: (window as any).jsPsychGrimaceFace, ...params }]).then(
          () => 'resolved',
          (e: Error) => e.message,
        );
        result[name] = { rejected, shown: box.querySelector('[role="alert"]')?.textContent ?? '' };
        box.remove();
      }
      return result;
    }, cases);
    await page.close();
    for (const { rejected, shown } of Object.values(out)) expect(shown).toBe(rejected);
    expect(out['unknown emotion']!.rejected).toMatch(/^grimace-face plugin: emotions: .*"suprise"/);
    expect(out['unknown face']!.rejected).toMatch(/^grimace-face plugin: face: "bob" is not a built-in face: .*"rosa"/);
    expect(out['missing file']!.rejected).toMatch(/^grimace-face plugin: facedata: .*nope\.xml/);
    expect(out['emotions and mood']!.rejected).toBe(
      'grimace-face plugin: mood: give emotions or mood, not both: which one the face shows would be a guess',
    );
    expect(out['a label that tells']!.rejected).toMatch(/^grimace-face plugin: label: "Joy face" names "joy"/);
    expect(out['keys without choices to match']!.rejected).toMatch(
      /^grimace-face plugin: keys: give one key per choice/,
    );
    expect(h.unexpected([/nope\.xml/, /status of 404/])).toEqual([]);
    h.problems.splice(0); // the 404 this test provoked is accounted for; later tests start clean
  });
});

describe("jsPsych's simulation", () => {
  const timeline = `[
    { type: jsPsychGrimaceFace, emotions: { joy: 0.5 }, choices: ['yes', 'no'], keys: ['f', 'j'] },
    { type: jsPsychGrimaceFace, face: 'rosa', emotions: { fear: 0.5 }, choices: ['first', 'second', 'third'] },
    { type: jsPsychGrimaceFace, mood: [0.5, 0.5], rating: { min: 1, max: 5 }, simulation_options: { data: { rt: 321, response: 4 } } },
  ]`;

  it("data-only makes each trial's data without drawing a face", async () => {
    const page =
      await openPage(`window.__faces = 0; new MutationObserver(() => { window.__faces += document.querySelectorAll('grimace-face').length; }).observe(document.body, { childList: true, subtree: true });
      jsPsych.simulate(${timeline}, 'data-only');`);
    await page.waitForFunction(() => (window as any).__done);
    const [data, faces] = await Promise.all([results(page), page.evaluate(() => (window as any).__faces)]);
    await page.close();
    expect(faces).toBe(0);
    expect(['yes', 'no']).toContain(data[0]!.response);
    expect(data[0]!.response_source).toBe('key');
    expect(['first', 'second', 'third']).toContain(data[1]!.response);
    expect(data[2]).toMatchObject({ response: 4, rt: 321 }); // simulation_options.data wins
    for (const d of data) {
      expect(d.rt).toBeGreaterThan(0);
      expect(d).toMatchObject({ stimulus_onset: null, exposure_frames: null, face_width_css: null });
    }
    expect(data.map((d) => d.face)).toEqual(['default', 'rosa', 'default']);
  });

  it('visual runs the real trials and answers them by key and by button', async () => {
    const page = await openPage(`jsPsych.simulate(${timeline}, 'visual');`);
    await page.waitForFunction(() => (window as any).__done);
    const [data, list] = await Promise.all([results(page), frames(page)]);
    await page.close();
    expect(data.map((d) => d.response_source)).toEqual(['key', 'button', 'button']);
    expect(['yes', 'no']).toContain(data[0]!.response);
    expect(['first', 'second', 'third']).toContain(data[1]!.response);
    for (let n = 0; n < 3; n++) expect(data[n]!.stimulus_onset).toBeCloseTo(onsetOf(list, n).t, 2);
    // The click on 4 came after the 321 ms asked for (timers fire late, never early).
    expect(data[2]!.response).toBe(4);
    expect(data[2]!.rt).toBeGreaterThanOrEqual(321);
    expect(data[2]!.rt).toBeLessThan(321 + 30_000); // (late on a busy machine, but not stalled)
    expect(h.unexpected()).toEqual([]);
  });
});

describe('the example', () => {
  it('examples/index.html runs its three trials and lists what was recorded', async () => {
    const page = await h.browser.newPage({ viewport: { width: 375, height: 667 } });
    const problems: string[] = [];
    page.on('pageerror', (e) => problems.push(String(e)));
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') problems.push(m.text());
    });
    await page.goto(h.server.url + '/jspsych/examples/index.html');
    const shown = () =>
      page.waitForFunction(() => {
        const f = document.querySelector('grimace-face');
        return !!f && getComputedStyle(f).visibility === 'visible';
      });
    await shown();
    await page.keyboard.press('2');
    await page.getByRole('button', { name: '6' }).waitFor();
    await shown();
    await page.getByRole('button', { name: '6' }).click();
    await page.waitForFunction(
      () =>
        document.querySelector('.grimace-mask') &&
        getComputedStyle(document.querySelector('.grimace-mask')!).visibility === 'visible',
    );
    await page.keyboard.press('f');
    const text = await page.locator('pre').textContent();
    await page.close();
    expect(text).toContain('trial 1: default face, {"joy":0.75}\n  response "joy"');
    expect(text).toContain('trial 2: rosa face, {"sadness":0.6,"fear":0.3}\n  response 6');
    expect(text).toMatch(
      /trial 3: default face, \{"anger":1\}\n  response "yes" after \d+ ms, fade 0 s, exposure \d+ frames/,
    );
    expect(problems).toEqual([]);
  });
});

describe('from a bundle', () => {
  it('imports jspsych and @grimace-face/jspsych (which registers <grimace-face>) and runs a trial', async () => {
    const out = await build({
      stdin: {
        contents: `import { initJsPsych } from 'jspsych';
import GrimaceFace from '@grimace-face/jspsych';
const jsPsych = initJsPsych({ on_finish() { window.__done = true; } });
window.jsPsych = jsPsych;
jsPsych.run([{ type: GrimaceFace, emotions: { joy: 0.5 }, keys: [' '], trial_duration: 5000 }]);`,
        resolveDir: ROOT,
        loader: 'js',
      },
      bundle: true,
      format: 'esm',
      write: false,
      logLevel: 'silent',
    });
    h.server.file('/__jspsych/bundle.js', out.outputFiles[0]!.text, 'text/javascript');
    h.server.file(
      '/__jspsych/bundle.html',
      `<!doctype html><meta charset="utf-8"><script type="module" src="/__jspsych/bundle.js"></script>${RECORDER}`,
    );
    const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
    await page.goto(h.server.url + '/__jspsych/bundle.html');
    await waitShown(page, 0);
    await page.keyboard.press(' ');
    await page.waitForFunction(() => (window as any).__done);
    const [[d], list] = await Promise.all([results(page), frames(page)]);
    await page.close();
    expect(d).toMatchObject({ response: ' ', response_source: 'key', face: 'default', emotions: { joy: 0.5 } });
    expect(d!.stimulus_onset).toBeCloseTo(onsetOf(list, 0).t, 2);
  });
});
