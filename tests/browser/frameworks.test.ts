// <grimace-face> inside a React 19 app and a Vue 3 app, built the way an app would be (esbuild
// bundling the framework and grimace-face/element), in Chromium: props as attributes and
// objects, refs, the event props the README gives, re-renders, and bad values.
import { join } from 'node:path';
import { build } from 'esbuild';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ROOT, useHarness } from './harness.js';

const h = useHarness();

const REACT_APP = `
import { createRoot } from 'react-dom/client';
import { useRef, useState } from 'react';
import 'grimace-face/element';

const log = (window.log = []);
function App() {
  const ref = useRef(null);
  const [emotions, setEmotions] = useState({ joy: 0.5 });
  window.setEmotions = setEmotions;
  window.faceRef = ref;
  return (
    <grimace-face ref={ref} id="f" emotions={emotions} skin="tan" fade="0" aria-label="Sam"
      onemotionset={(e) => log.push('emotionset ' + JSON.stringify(e.detail.emotions))}
      onloadcomplete={(e) => log.push('loadcomplete ' + e.detail.urls.length)}
      onerror={(e) => log.push('error ' + e.detail.message)} />
  );
}
createRoot(document.getElementById('root')).render(<App />);
`;

const VUE_APP = `
import { createApp, ref } from 'vue/dist/vue.esm-bundler.js';
import 'grimace-face/element';

const log = (window.log = []);
const app = createApp({
  setup() {
    const emotions = ref({ joy: 0.5 });
    window.setEmotions = (v) => { emotions.value = v; };
    return { emotions, log: (line) => log.push(line) };
  },
  template: \`<grimace-face id="f" :emotions="emotions" skin="tan" aria-label="Sam"
    @emotionset="log('emotionset ' + JSON.stringify($event.detail.emotions))"
    @loadcomplete="log('loadcomplete ' + $event.detail.urls.length)"
    @error="log('error ' + $event.detail.message)" />\`,
});
app.config.compilerOptions.isCustomElement = (tag) => tag === 'grimace-face';
app.mount('#root');
`;

async function openApp(name: string, source: string): Promise<Page> {
  const out = await build({
    stdin: { contents: source, loader: 'jsx', resolveDir: ROOT },
    bundle: true,
    format: 'esm',
    write: false,
    jsx: 'automatic',
    logLevel: 'silent',
    define: {
      'process.env.NODE_ENV': '"production"',
      __VUE_OPTIONS_API__: 'true',
      __VUE_PROD_DEVTOOLS__: 'false',
      __VUE_PROD_HYDRATION_MISMATCH_DETAILS__: 'false',
    },
    alias: { 'grimace-face/element': join(ROOT, 'dist/esm/element/entry.js') },
  });
  h.server.file(`/__test/${name}.js`, out.outputFiles[0]!.text, 'text/javascript');
  h.server.file(
    `/__test/${name}.html`,
    `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><div id="root"></div><script type="module" src="/__test/${name}.js"></script>`,
  );
  const page = await h.newPage();
  await page.goto(`${h.server.url}/__test/${name}.html`);
  await page.waitForFunction(() => (window as any).log?.some((l: string) => l.startsWith('loadcomplete')));
  return page;
}

for (const [name, source] of [
  ['react', REACT_APP],
  ['vue', VUE_APP],
] as const) {
  describe(`in a ${name === 'react' ? 'React 19' : 'Vue 3'} app`, () => {
    it("object props, attributes, events, re-renders, a bad value and the author's label all work", async () => {
      const page = await openApp(name, source);
      const first = await page.evaluate(() => {
        const el = document.getElementById('f') as any;
        return {
          emotion: el.getEmotion(),
          skin: getComputedStyle(el.shadowRoot.querySelector('svg')).getPropertyValue('--grimace-skin').trim(),
          label: el.getAttribute('aria-label'),
        };
      });
      expect(first).toEqual({ emotion: { joy: 0.5 }, skin: '#c08a5b', label: 'Sam' });
      await page.evaluate(() => (window as any).setEmotions({ sadness: 0.75 }));
      await page.waitForFunction(() => (window as any).log.some((l: string) => l.includes('sadness')));
      await page.evaluate(() => (window as any).setEmotions('joy:lots'));
      await page.waitForFunction(() => (window as any).log.some((l: string) => l.startsWith('error')));
      const after = await page.evaluate(() => ({
        log: (window as any).log,
        emotion: (document.getElementById('f') as any).getEmotion(),
      }));
      expect(after.emotion).toEqual({ sadness: 0.75 }); // the bad value changed nothing
      expect(after.log).toEqual([
        'loadcomplete 0', // the built-in face, said once listeners can hear it
        'emotionset {"joy":0.5}', // then where the first expression arrived
        'emotionset {"sadness":0.75}',
        'error emotions: "joy:lots" — the value must be a number like 0.75 or a percentage like 75%',
      ]);
      if (name === 'react')
        expect(await page.evaluate(() => (window as any).faceRef.current.getEmotion())).toEqual({ sadness: 0.75 });
      expect(h.unexpected()).toEqual([]);
      await page.close();
    });
  });
}
