#!/usr/bin/env node
// A frame strip of a blink during joy, for looking at life by eye: <grimace-face> elements
// showing joy at 0.75 with life held at fixed times (setLife's `at`) through one blink of a
// seed, each captured as PNG and set side by side with its time, in Chromium.
//
//   node scripts/blink-strip.mjs [--built-in NAME] [--seed SEED] [--out FILE]
//
// Writes FILE (default: sheets/blink-strip.png, which git ignores). Uses dist/grimace-face.js:
// run `npm run build` first.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, option as argOption, repoPage } from './chromium.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const option = (name, fallback) => argOption(args, name, fallback);
const face = option('--built-in', 'default');
const seed = option('--seed', 'strip');
const out = resolve(option('--out', join(root, 'sheets', 'blink-strip.png')));

const browser = await launchChromium();
try {
  const page = await repoPage(
    browser,
    root,
    '<div id="strip" style="display:inline-flex;gap:4px;padding:8px;font:13px sans-serif"></div>',
    { viewport: { width: 1400, height: 400 }, deviceScaleFactor: 1 },
  );
  const times = await page.evaluate(
    async ({ face, seed }) => {
      const G = await import('/dist/grimace-face.js');
      const life = G.createLife({ blink: true, gaze: true, breathe: true, seed });
      const start = life.blinksBetween(0, 120_000)[0];
      const times = [-40, 0, 20, 40, 60, 80, 100, 120, 140, 160].map((d) => start + d);
      const strip = document.getElementById('strip');
      for (const t of times) {
        const el = document.createElement('grimace-face');
        el.style.cssText = 'position:fixed;left:0;top:0;width:120px;height:144px';
        if (face !== 'default') el.setAttribute('face', face);
        el.setAttribute('emotions', 'joy:0.75');
        document.body.append(el);
        if (face !== 'default') await new Promise((r) => el.addEventListener('loadcomplete', r, { once: true }));
        await el.setLife({ seed, at: t });
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const blob = await el.capture('png', { width: 120, height: 144, pixelRatio: 2 });
        const s = life.sample(t, { blink: 0, gazeX: 0, gazeY: 0, breathe: 0 });
        const cell = document.createElement('figure');
        cell.style.cssText = 'margin:0;text-align:center';
        const img = new Image(120, 144);
        img.src = URL.createObjectURL(blob);
        await img.decode();
        const caption = document.createElement('figcaption');
        caption.textContent = `${t - start >= 0 ? '+' : ''}${t - start} ms · AU45 ${s.blink.toFixed(2)}`;
        cell.append(img, caption);
        strip.append(cell);
        el.remove();
      }
      return times.map((t) => t - start);
    },
    { face, seed },
  );
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, await page.locator('#strip').screenshot());
  console.log(
    `blink-strip: ${out} (${face}, seed ${JSON.stringify(seed)}, ${times.join(' ')} ms from the blink's start)`,
  );
} finally {
  await browser.close();
}
