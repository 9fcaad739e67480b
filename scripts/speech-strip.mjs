#!/usr/bin/env node
// A frame strip of a spoken sentence, for looking at speech by eye: the English approximation's
// timeline of a sentence (planSpeech), played silently on a held clock by the faces of one crowd
// canvas (a crowd face's playVisemes with `at`), one face per frame, every STEP ms, each cell
// captioned with its time, its word and the viseme of the cue it is in; in Chromium.
//
//   node scripts/speech-strip.mjs [--out DIR] [--text "A sentence."] [--built-in NAME] [--emotions "joy:0.6"] [--step MS]
//
// Writes DIR/speech-strip.png (default DIR: sheets/, which git ignores). Uses dist/grimace-face.js:
// run `npm run build` first.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, option as argOption, repoPage } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const option = (name, fallback) => argOption(args, name, fallback);
const text = option('--text', 'Hello! How are you today?');
const face = option('--built-in', 'default');
const emotions = option('--emotions', '');
const step = Number(option('--step', '50'));
if (!(step >= 10))
  throw new Error(`speech-strip: --step must be a number of ms, 10 or more; got ${option('--step', '')}`);
const out = join(resolve(option('--out', join(root, 'sheets'))), 'speech-strip.png');
/** A cell: the face's box, and room for its caption below. */
const W = 120,
  H = 144,
  CAPTION = 34,
  COLUMNS = 10;

const browser = await launchChromium();
try {
  const page = await repoPage(
    browser,
    root,
    '<div id="strip" style="position:relative;display:inline-block;padding:8px;font:11px/1.25 sans-serif"></div>',
    { viewport: { width: COLUMNS * W + 40, height: 800 }, deviceScaleFactor: 2 },
  );
  const summary = await page.evaluate(
    async ({ text, face, emotions, step, W, H, CAPTION, COLUMNS }) => {
      const G = await import('/dist/grimace-face.js');
      const plan = G.planSpeech(text);
      const { timeline, words } = plan;
      const end = timeline[timeline.length - 1].time;
      const times = [];
      for (let t = 0; t <= end + 0.15; t += step / 1000) times.push(Math.round(t * 1000) / 1000);
      const rows = Math.ceil(times.length / COLUMNS);
      const strip = document.getElementById('strip');
      const canvas = document.createElement('canvas');
      canvas.style.cssText = `display:block;width:${COLUMNS * W}px;height:${rows * (H + CAPTION)}px`;
      strip.append(canvas);
      const crowd = G.createCrowd(canvas, { cache: false });
      const built = face === 'default' ? G.getDefaultFace() : await G.getBuiltInFace(face);
      const set = emotions ? G.parseEmotions(emotions) : {};
      const captions = [];
      times.forEach((t, i) => {
        const x = (i % COLUMNS) * W,
          y = Math.floor(i / COLUMNS) * (H + CAPTION);
        void crowd.add({ face: built, x, y, width: W, height: H, emotions: set }).playVisemes(timeline, { at: t });
        const cue = [...timeline].reverse().find((c) => c.time <= t);
        const word = words.find((w) => w.start <= t && t < w.end);
        const caption = document.createElement('div');
        caption.style.cssText = `position:absolute;left:${8 + x}px;top:${8 + y + H}px;width:${W}px;text-align:center;color:#333`;
        caption.innerHTML = `<b>${Math.round(t * 1000)} ms</b> · ${cue ? cue.viseme : '–'}<br>${word ? word.text.replace(/[<&]/g, '') : '&nbsp;'}`;
        strip.append(caption);
        captions.push(cue?.viseme ?? '–');
      });
      // Every face drawn at its time: the canvas has repainted with all of them, and holds still.
      const digest = () => {
        const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        let h = 0;
        for (let i = 0; i < d.length; i += 16) h = (Math.imul(h, 31) + d[i]) | 0;
        return h;
      };
      await new Promise((r) => setTimeout(r, 300));
      for (let last = digest(), n = 0; n < 100; n++) {
        await new Promise((r) => setTimeout(r, 100));
        const now = digest();
        if (now === last && crowd.stats.frames > 0) break;
        last = now;
      }
      return { frames: times.length, spoken: plan.spoken, visemes: captions.join(' ') };
    },
    { text, face, emotions, step, W, H, CAPTION, COLUMNS },
  );
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, await page.locator('#strip').screenshot());
  console.log(
    `speech-strip: ${out} (${summary.frames} frames every ${step} ms of ${JSON.stringify(summary.spoken)}: ${summary.visemes})`,
  );
} finally {
  await browser.close();
}
