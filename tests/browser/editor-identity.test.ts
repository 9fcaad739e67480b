// The editor's identity panel (demo/editor.html) in Debian's Chromium, driven as a person would:
// a slider per morph of the face and a choice per kind of style; a slider changes the person
// (not the face being edited); the short string, pasted back, gives the same person; a string
// that names no one is said, the person staying; Random is the person of its seed; and Save as
// Facedata downloads the person as a face of its own that reads back (in Node) as the same drawing.
import type { Download, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import {
  compileFace,
  formatIdentity,
  IDENTITY_PARAMETERS,
  identityFromSeed,
  readFacedata,
  renderSVG,
} from 'grimace-face';
import { type DemoPage, downloaded, openPage, useDemo } from './demo-support.js';

const setup = useDemo();

async function openEditor(width = 1440): Promise<DemoPage> {
  const editor = await openPage(setup.browser, `${setup.server.url}editor.html`, {
    context: { acceptDownloads: true, viewport: { width, height: 1000 }, reducedMotion: 'reduce' },
    problems: { failedRequests: 'none' },
  });
  await editor.page.waitForSelector('#identity .id-face path', { state: 'attached' });
  return editor;
}

/** The person as the panel draws it: every path's `d`, in order. */
const person = (page: Page): Promise<string[]> =>
  page.$$eval('#identity .id-face path', (ps) => ps.map((p) => p.getAttribute('d') ?? ''));
/** The face being edited, as the canvas draws it. */
const canvas = (page: Page): Promise<string> => page.locator('svg.canvas .face-layer').innerHTML();
const code = (page: Page): Promise<string> => page.locator('#identity-code').inputValue();
/** The person drawn once the panel has drawn the identity and the expression the editor holds now. */
async function settled(page: Page): Promise<string[]> {
  await page.waitForFunction(() => {
    const { identity, preview } = (window as unknown as { editor: { identity: unknown; preview: unknown } }).editor;
    return (
      document.querySelector<HTMLElement>('#identity .id-face')?.dataset.drawn === JSON.stringify([identity, preview])
    );
  });
  return person(page);
}

describe("the editor's identity panel", () => {
  it("has a slider per morph of the face, in the table's groups, and a choice per kind of style", async () => {
    const e = await openEditor();
    const { page } = e;
    const offered = await page.evaluate(() => {
      const def = (
        window as unknown as { editor: { definition: { morphs?: { id: string }[]; styles?: { kind: string }[] } } }
      ).editor.definition;
      return {
        morphs: (def.morphs ?? []).map((m) => m.id).sort(),
        kinds: [...new Set((def.styles ?? []).map((s) => s.kind))].sort(),
        sliders: [...document.querySelectorAll<HTMLInputElement>('#identity input[data-morph]')]
          .map((i) => i.dataset.morph!)
          .sort(),
        selects: [...document.querySelectorAll<HTMLSelectElement>('#identity select[data-kind]')]
          .map((s) => s.dataset.kind!)
          .sort(),
        groups: [...document.querySelectorAll('#identity .id-group legend')].map((l) => l.textContent),
        colors: [...document.querySelectorAll<HTMLInputElement>('#identity input[type=color]')]
          .map((i) => i.dataset.slot)
          .sort(),
      };
    });
    // the built-in face has every parameter of the table
    expect(offered.morphs).toEqual(IDENTITY_PARAMETERS.map((p) => p.id).sort());
    expect(offered.sliders).toEqual(offered.morphs);
    expect(offered.selects).toEqual(offered.kinds);
    expect(offered.kinds).toEqual(['beard', 'glasses', 'hair']);
    expect(offered.groups.slice(0, 3)).toEqual(['face', 'eyes', 'brows']);
    expect(offered.colors).toEqual(['hair', 'iris', 'skin']);
    expect(await page.locator('#id-style-hair option').count()).toBeGreaterThanOrEqual(9);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('a slider changes the person, not the face being edited, and the short string brings the person back', async () => {
    const e = await openEditor();
    const { page } = e;
    const asDrawn = await settled(page);
    const edited = await canvas(page);
    // by keyboard: 20 steps of a hundredth of the range to the right
    await page.locator('#id-face_width').focus();
    for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowRight');
    await expect.poll(() => page.locator('#id-face_width + output').textContent()).toBe('0.4');
    await page.locator('#id-style-hair').selectOption('bun');
    const chosen = await settled(page);
    expect(chosen).not.toEqual(asDrawn);
    const text = await code(page);
    expect(text).toMatch(/^~1[\w.-]+$/);
    // the face being edited is as it was, and nothing is unsaved
    expect(await canvas(page)).toBe(edited);
    expect(await page.evaluate(() => document.documentElement.dataset.dirty)).toBe('false');

    await page.locator('#identity-neutral').click();
    await expect.poll(() => settled(page)).toEqual(asDrawn);
    expect(await page.locator('#id-face_width').inputValue()).toBe('0');

    // the string, pasted back: the same person, the same sliders
    await page.locator('#identity-code').fill(text);
    await page.locator('#identity-code').press('Enter');
    await expect.poll(() => settled(page)).toEqual(chosen);
    expect(Number(await page.locator('#id-face_width').inputValue())).toBeCloseTo(0.4, 1);
    expect(await page.locator('#id-style-hair').inputValue()).toBe('bun');
    expect(await code(page)).toBe(text);

    // a string that names no one: said, next to the field; the person stays
    await page.locator('#identity-code').fill('hair:mohawk');
    await page.locator('#identity-code').press('Enter');
    await expect
      .poll(() => page.locator('#identity-error').textContent())
      .toMatch(/mohawk.*The person stays as it was/);
    expect(await page.locator('#identity-code').getAttribute('aria-invalid')).toBe('true');
    expect(await person(page)).toEqual(chosen);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('Random is the person of a new seed, and Save as Facedata downloads that person as a face of its own', async () => {
    const e = await openEditor();
    const { page } = e;
    const before = await settled(page);
    await page.locator('#identity-random').click();
    await expect.poll(() => page.locator('#identity-seed').textContent()).toMatch(/seed “\w+”/);
    const seed = /seed “(\w+)”/.exec((await page.locator('#identity-seed').textContent())!)![1]!;
    expect(await code(page)).toBe(formatIdentity(identityFromSeed(seed)));
    const shown = await settled(page);
    expect(shown).not.toEqual(before);

    const downloads: Download[] = [];
    page.on('download', (d) => downloads.push(d));
    await page.locator('#identity-save').click();
    await expect.poll(() => page.locator('#messages').textContent()).toMatch(/^Saved /);
    await expect.poll(() => downloads.some((d) => d.suggestedFilename() === `person-${seed}.xml`)).toBe(true);
    const file = downloads.find((d) => d.suggestedFilename() === `person-${seed}.xml`)!;
    const xml = (await downloaded(file)).toString('utf8');
    // read back in Node: a face without morphs or styles, drawing what the panel drew
    const def = readFacedata([{ xml, url: file.suggestedFilename() }]);
    expect(def.morphs ?? []).toEqual([]);
    expect(def.styles ?? []).toEqual([]);
    const svg = renderSVG(compileFace(def), {}, { width: 220, idPrefix: 'identity-face-' });
    expect([...svg.matchAll(/<path[^>]* d="([^"]*)"/g)].map((m) => m[1])).toEqual(shown);
    // the face being edited is unsaved no more than before
    expect(await page.evaluate(() => document.documentElement.dataset.dirty)).toBe('false');
    expect(e.problems).toEqual([]);
    await e.close();
  });
});
