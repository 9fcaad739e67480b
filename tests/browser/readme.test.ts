// The page examples of the README and docs/*.md in Chromium (see tests/readme-blocks.ts): script blocks marked
// `browser` run in a page with the package and a <grimace-face> as `el`, and their `// →`
// values are checked; every HTML block shows its faces with no error or warning; every CSS
// block is valid CSS. Requests to example.org are answered with the built-in face's files.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { CHECK_SOURCE, blockName, checkCount, checkedScript, docBlocks } from '../readme-blocks.js';
import { ROOT, useHarness } from './harness.js';

const blocks = docBlocks();
const h = useHarness();

async function freshPage(body: string): Promise<Page> {
  const page = await h.open(body);
  await page.route('https://example.org/**', (route) => {
    const name = new URL(route.request().url()).pathname.split('/').pop()!;
    try {
      route.fulfill({
        status: 200,
        contentType: name.endsWith('.svg') ? 'image/svg+xml' : 'application/xml',
        body: readFileSync(join(ROOT, 'facedata', name)),
      });
    } catch {
      route.fulfill({ status: 404, body: 'not found' });
    }
  });
  return page;
}

/** Import lines become reads of the package the page has loaded (window.G). */
const fromPage = (line: string): string => {
  const code = line.replace(/\s*\/\/.*$/, '');
  const m = /^\s*import\s+(?:type\s+)?\{([^}]*)\}\s+from\s+'grimace-face(?:\/element)?';?\s*$/.exec(code);
  if (m) return `const {${m[1]!.replace(/\btype\s+\w+,?/g, '')}} = window.G;`;
  if (/^\s*import\s+'grimace-face(?:\/element)?';?\s*$/.test(code)) return '';
  throw new Error(`readme test: cannot run this import in a page: ${line}`);
};

describe('page examples of the README and docs/', () => {
  for (const block of blocks.filter((b) => b.mode === 'browser' && (b.lang === 'js' || b.lang === 'ts'))) {
    it(`${blockName(block)}: runs in a page and gives what it says`, async () => {
      const page = await freshPage(
        '<div id="face" style="width: 300px; height: 360px"></div><grimace-face id="el"></grimace-face>',
      );
      const body = `${CHECK_SOURCE}\nconst el = document.getElementById('el');\n${checkedScript(block, fromPage)}\nreturn __results;`;
      const seen = h.problems.length;
      const results = (await page.evaluate(`(async () => {\n${body}\n})()`)) as { ok: boolean }[];
      expect(results.filter((r) => !r.ok)).toEqual([]);
      expect(results).toHaveLength(checkCount(block));
      expect(h.problems.slice(seen)).toEqual([]);
      await page.close();
    });
  }

  for (const block of blocks.filter((b) => b.lang === 'html')) {
    it(`${blockName(block)}: the HTML shows its faces, with no error or warning`, async () => {
      const warnings = h.warnings.length;
      const seen = h.problems.length;
      // The script tag of the example is the harness's own (the package is loaded already).
      const page = await freshPage(block.code.replace(/<script[^>]*src="[^"]*grimace-face[^"]*"[^>]*><\/script>/g, ''));
      const faces = await page.evaluate(async () => {
        // Each face ready (one with facedata or a second built-in face loads it first), however long that takes.
        const ready = () =>
          [...document.querySelectorAll('grimace-face')].every(
            (el: any) => typeof el.isReady === 'function' && el.isReady(),
          );
        for (const end = performance.now() + 60_000; !ready() && performance.now() < end;)
          await new Promise((f) => setTimeout(f, 20));
        await new Promise((f) => setTimeout(f, 100));
        const G = (window as any).G;
        return [...document.querySelectorAll('grimace-face')].map((el: any) => {
          const attribute = el.getAttribute('emotions');
          const expected = attribute ? G.parseEmotions(attribute) : {};
          return {
            drawn: el.shadowRoot?.querySelectorAll('svg path').length > 10,
            emotions:
              JSON.stringify(el.getEmotion()) === JSON.stringify(expected) ||
              (attribute === null && el.hasAttribute('mood')),
          };
        });
      });
      expect(faces.length).toBeGreaterThan(0);
      expect(faces.every((f) => f.drawn && f.emotions)).toBe(true);
      expect(h.warnings.slice(warnings)).toEqual([]);
      expect(h.problems.slice(seen)).toEqual([]);
      await page.close();
    });
  }

  for (const block of blocks.filter((b) => b.lang === 'css')) {
    it(`${blockName(block)}: the CSS is valid and applies to the element`, async () => {
      const page = await freshPage('<grimace-face></grimace-face>');
      const r = await page.evaluate((css) => {
        const sheet = new CSSStyleSheet();
        sheet.replaceSync(css);
        document.adoptedStyleSheets = [sheet];
        const rules = [...sheet.cssRules] as CSSStyleRule[];
        const declared = css.split('}').filter((s) => s.includes('{')).length;
        return {
          rules: rules.length,
          declared,
          empty: rules.filter((r) => r.style && r.style.length === 0).map((r) => r.selectorText),
        };
      }, block.code);
      expect(r.rules).toBe(r.declared);
      expect(r.empty).toEqual([]);
      await page.close();
    });
  }
});
