// Debian's Chromium through playwright-core, launched the same way by the browser tests, the
// benchmark and the contact sheets. Browser downloads do not work here; CHROMIUM_PATH points at
// another Chromium.

/** Headless flags for a container: no sandbox, software raster, nothing phoning home. */
export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

/** Launches Chromium with CHROMIUM_ARGS and `extraArgs`. */
export async function launchChromium(extraArgs = []) {
  const { chromium } = await import('playwright-core');
  return chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: [...CHROMIUM_ARGS, ...extraArgs] });
}
