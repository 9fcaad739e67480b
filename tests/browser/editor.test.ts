// The face editor (demo/editor.html, served by scripts/serve.mjs) in Debian's Chromium, driven
// like a person: drag a node and see the face change, undo it and see it back exactly, edit an
// influence and see the emotion change, save, open the saved files again and get the same face,
// keep the work over a reload, and do it all with the keyboard only; no console errors.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, BrowserContext, Download, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { readFacedata } from 'grimace-face';
import {
  type DemoPage,
  type DemoServer,
  comparePng,
  downloaded,
  openPage,
  stableScreenshot,
  useDemo,
} from './demo-support.js';

const fixtures = join(import.meta.dirname, '../fixtures/demo');

/**
 * A built-in face's Facedata files (its index.json's order) and the images a save writes next
 * to them: one per overlay, the face's own and then its styles' (the default face's hair styles).
 */
function builtInFiles(name: 'default' | 'rosa'): { xml: string[]; images: string[] } {
  const dir = join(import.meta.dirname, '../../facedata', name === 'default' ? '' : `faces/${name}`);
  const xml = (JSON.parse(readFileSync(join(dir, 'index.json'), 'utf8')) as { files: string[] }).files;
  const def = readFacedata(xml.map((f) => ({ xml: readFileSync(join(dir, f), 'utf8'), url: f })));
  return {
    xml,
    images: [...def.overlays, ...(def.styles ?? []).flatMap((st) => st.overlays)].map((o) => `${o.id}.svg`),
  };
}
const DEFAULT = builtInFiles('default');
/** What saving the default face downloads: its files, then its images. */
const SPLIT = DEFAULT.xml.length + DEFAULT.images.length,
  ONE = 1 + DEFAULT.images.length;
/** Every overlay of the editor's face, its styles' too, in the page. */
const OVERLAYS = () => {
  const def = (
    window as unknown as {
      editor: {
        definition: { overlays: Record<string, unknown>[]; styles?: { overlays: Record<string, unknown>[] }[] };
      };
    }
  ).editor.definition;
  return [...def.overlays, ...(def.styles ?? []).flatMap((st) => st.overlays)];
};

// A browser of its own: closing a page through its beforeunload dialog (below) has ended its
// browser in full runs on a busy machine; one of its own keeps that from reaching other files.
const setup = useDemo({ ownBrowser: true });

async function openEditor(options: { context?: BrowserContext; width?: number } = {}): Promise<DemoPage> {
  const editor = await openPage(setup.browser, `${setup.server.url}editor.html`, {
    context: options.context ?? {
      acceptDownloads: true,
      viewport: { width: options.width ?? 1440, height: 1000 },
      reducedMotion: 'reduce',
    },
  });
  await editor.page.waitForSelector('.face-layer path', { state: 'attached' });
  return editor;
}

/** The face as drawn on the canvas (every element of the drawing, as markup). */
const drawing = (page: Page): Promise<string> => page.locator('svg.canvas .face-layer').innerHTML();
/** The drawing less its images' second sources (data-fallback: the built-in face names its hair without extension). */
const withoutFallbacks = (svg: string): string => svg.replace(/ data-fallback="[^"]*"/g, '');
/** '' when the two drawings are the same, else both around where they first differ. */
function firstDifference(expected: string, actual: string): string {
  let i = 0;
  while (i < expected.length && expected[i] === actual[i]) i++;
  if (i === expected.length && i === actual.length) return '';
  return `at ${i}: expected …${expected.slice(Math.max(0, i - 60), i + 60)}… got …${actual.slice(Math.max(0, i - 60), i + 60)}…`;
}
/** Waits a frame or two, for the views to render. */
const frames = (page: Page): Promise<void> =>
  page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

async function dragBy(page: Page, selector: string, dx: number, dy: number): Promise<void> {
  const box = (await page.locator(selector).boundingBox())!;
  const x = box.x + box.width / 2,
    y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(x + (dx * i) / 5, y + (dy * i) / 5);
  await page.mouse.up();
  await frames(page);
}

/** A definition value read in the page (window.editor is the editor's state). */
function nodeAt(page: Page, segment: string, point: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([seg, p]) => {
      const def = (
        window as unknown as {
          editor: {
            definition: { features: { segments: { id: string; spline: { points: { x: number; y: number }[] } }[] }[] };
          };
        }
      ).editor.definition;
      const s = def.features.flatMap((f) => f.segments).find((x) => x.id === seg)!;
      const { x, y } = s.spline.points[p as number]!;
      return { x, y };
    },
    [segment, point] as const,
  );
}

/** Clicks a save button and reads the `count` files it downloads. */
async function saved(
  page: Page,
  button: string,
  count: number,
): Promise<{ name: string; xml: string; bytes: Buffer }[]> {
  const downloads: Download[] = [];
  const onDownload = (d: Download) => downloads.push(d);
  page.on('download', onDownload);
  await page.locator(button).click();
  await expect.poll(() => downloads.length).toBe(count);
  page.off('download', onDownload);
  return Promise.all(
    downloads.map(async (d) => {
      const bytes = await downloaded(d);
      return { name: d.suggestedFilename(), xml: bytes.toString('utf8'), bytes };
    }),
  );
}

describe('face editor', () => {
  it('opens the built-in face in its files, with a handle per node, the outline, the table, the strip, and no console errors', async () => {
    const e = await openEditor();
    const { page } = e;
    expect(await page.locator('#face-title').textContent()).toBe(DEFAULT.xml.join(', '));
    expect(await page.locator('.handle.node[data-node="lip_upper:3"]').count()).toBe(2); // both halves
    expect(await page.locator('.handle.muscle-point').count()).toBeGreaterThan(30);
    // a shared node is one handle that lists every segment using it
    const shared = await page
      .locator('.handle.node:not([data-half])')
      .evaluateAll((els) => els.map((el) => el.getAttribute('data-uses')!).filter((u) => u.includes(' ')));
    expect(shared.length).toBeGreaterThan(0);
    expect(await page.locator('#table .cell').count()).toBeGreaterThan(28 * 20);
    expect(await page.locator('#strip .strip-face').count()).toBe(2 * 7);
    await expect.poll(() => page.locator('#checks .status').textContent()).toMatch(/^Every rule holds/);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('drags a node and the face changes; undo gives it back exactly, redo again', async () => {
    const e = await openEditor();
    const { page } = e;
    const before = await drawing(page);
    const rest = await nodeAt(page, 'lip_upper', 3);
    await dragBy(page, '.handle.node[data-node="lip_upper:3"]:not([data-half])', -12, 16);
    const after = await drawing(page);
    expect(after).not.toBe(before);
    const moved = await nodeAt(page, 'lip_upper', 3);
    expect(moved.x).toBeLessThan(rest.x - 3);
    expect(moved.y).toBeGreaterThan(rest.y + 3);
    // the inspector shows the node
    expect(await page.locator('#inspector h3').first().textContent()).toBe('Node lip_upper:3');
    // one drag is one undo step
    await page.locator('svg.canvas').focus();
    await page.keyboard.press('Control+z');
    await frames(page);
    await expect.poll(() => drawing(page)).toBe(before);
    expect(await nodeAt(page, 'lip_upper', 3)).toEqual(rest);
    expect(await page.locator('#undo').isDisabled()).toBe(true);
    await page.locator('#redo').click();
    await frames(page);
    await expect.poll(() => drawing(page)).toBe(after);
    await page.keyboard.press('Control+Shift+z'); // nothing more to redo: no change
    await page.locator('#undo').click();
    await frames(page);
    await expect.poll(() => drawing(page)).toBe(before);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('moves mirrored halves together, and a shared node once for every segment using it', async () => {
    const e = await openEditor();
    const { page } = e;
    const rest = await nodeAt(page, 'lip_upper', 3);
    // the mirror half's handle: dragging it right moves the defined half left (x → −x)
    await dragBy(page, '.handle.node[data-node="lip_upper:3"][data-half="mirror"]', 15, 0);
    const moved = await nodeAt(page, 'lip_upper', 3);
    expect(moved.x).toBeLessThan(rest.x - 5);
    const [a, b] = await page
      .locator('.handle.node[data-node="lip_upper:3"]')
      .evaluateAll((els) => els.map((el) => Number(el.getAttribute('cx'))));
    expect(a! + b!).toBeCloseTo(0, 0);
    // a node shared by two segments: both have it moved
    const uses = (
      await page
        .locator('.handle.node:not([data-half])')
        .evaluateAll((els) =>
          els.map((el) => el.getAttribute('data-uses')!).filter((u) => u.includes(' ') && u.startsWith('lid_')),
        )
    )[0]!;
    const [first, second] = uses.split(' ') as [string, string];
    await dragBy(page, `.handle.node[data-node="${first}"]:not([data-half])`, 0, -6);
    const positions = await page.evaluate(
      (addresses) => {
        const def = (
          window as unknown as {
            editor: {
              definition: {
                features: {
                  segments: { id: string; spline: { type: string; points: { x: number; y: number }[] } }[];
                }[];
              };
            };
          }
        ).editor.definition;
        return addresses.map((addr) => {
          const [id, n] = addr.split(':') as [string, string];
          const s = def.features.flatMap((f) => f.segments).find((x) => x.id === id)!;
          const p = s.spline.type === 'joiner' ? [0, 1, -1, -1, 2, 3][Number(n)]! : Number(n);
          return s.spline.points[p];
        });
      },
      [first, second],
    );
    expect(positions[0]).toEqual(positions[1]);
    // one step each
    await page.locator('svg.canvas').focus();
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect(await nodeAt(page, 'lip_upper', 3)).toEqual(rest);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('edits an influence in the table and the emotion changes, with the plot following', async () => {
    const e = await openEditor();
    const { page } = e;
    const cell = page.locator('#table .cell[data-channel="joy"][data-muscle="zygomaticus_major"]');
    const joyFace = page.locator('#strip .strip-face[data-emotion="joy"][data-value="1"]');
    const beforeFace = await joyFace.innerHTML();
    const beforePlot = await cell.locator('polyline').getAttribute('points');
    await cell.click();
    await frames(page);
    expect(await page.locator('#inspector h3').first().textContent()).toBe('joy → zygomaticus_major');
    const value = page.locator('#inspector input[id$="term_1_value"]');
    await value.fill('0.2');
    await frames(page);
    await expect.poll(() => joyFace.innerHTML()).not.toBe(beforeFace);
    expect(
      await page
        .locator('#table .cell[data-channel="joy"][data-muscle="zygomaticus_major"] polyline')
        .getAttribute('points'),
    ).not.toBe(beforePlot);
    const plot = await page.locator('#inspector [data-plot="influence"] polyline').getAttribute('points');
    await value.fill('1.2');
    await frames(page);
    expect(await page.locator('#inspector [data-plot="influence"] polyline').getAttribute('points')).not.toBe(plot);
    // typing in one field is one undo step
    await page.locator('#undo').click();
    // The strip redraws on a timer after an edit (preview.ts): wait for it, not for two frames.
    await expect.poll(() => joyFace.innerHTML()).toBe(beforeFace);
    // add an influence in an empty cell, then remove it
    const empty = page.locator('#table .cell.empty').first();
    const [channel, muscle] = [await empty.getAttribute('data-channel'), await empty.getAttribute('data-muscle')];
    await empty.click();
    await frames(page);
    const added = page.locator(`#table .cell[data-channel="${channel}"][data-muscle="${muscle}"]`);
    expect(await added.getAttribute('class')).toContain('full');
    await page.locator('#inspector button.danger').click();
    await frames(page);
    expect(await added.getAttribute('class')).toContain('empty');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('lists the visemes as channels: selects one, previews it with its slider, edits its influence and saves it in visemes.xml', async () => {
    const e = await openEditor();
    const { page } = e;
    const visemes = page.locator('#outline details[data-branch="visemes"]');
    await visemes.locator('> summary').click();
    expect(await visemes.locator('button[data-select]').allTextContents()).toEqual(
      expect.arrayContaining([expect.stringMatching(/^aa/), expect.stringMatching(/^ou/)]),
    );
    expect(await visemes.locator('button[data-select]').count()).toBe(15);
    await visemes.locator('button[data-select=\'{"kind":"channel","channel":"visemes","index":10}\']').click();
    await frames(page);
    expect(await page.locator('#inspector h3').first().textContent()).toBe('Viseme aa');
    // the preview's slider opens the mouth on the canvas
    const closed = await drawing(page);
    await page.locator('.pv-visemes > summary').click();
    await page.locator('#pv-aa').fill('100');
    await expect
      .poll(() =>
        page.evaluate(() => (window as unknown as { editor: { preview: Record<string, number> } }).editor.preview),
      )
      .toEqual({ aa: 1 });
    await expect.poll(() => drawing(page)).not.toBe(closed);
    // its influence on speech's jaw, in the table, edited like an action's
    await page.locator('#table .cell[data-channel="aa"][data-muscle="jaw_speech"]').click();
    await frames(page);
    expect(await page.locator('#inspector h3').first().textContent()).toBe('aa → jaw_speech');
    await page.locator('#inspector input[id$="term_1_value"]').fill('0.55');
    await expect
      .poll(() =>
        page.evaluate(
          () =>
            (
              window as unknown as {
                editor: {
                  definition: { visemes: { id: string; influences: { mapping: { terms: { value: number }[] } }[] }[] };
                };
              }
            ).editor.definition.visemes.find((v) => v.id === 'aa')!.influences[0]!.mapping.terms[0]!.value,
        ),
      )
      .toBe(0.55);
    const split = (await saved(page, '#save-split', SPLIT)).filter((f) => f.name.endsWith('.xml'));
    const file = split.find((f) => f.name === 'visemes.xml')!.xml;
    expect(file.match(/<viseme id="/g)).toHaveLength(15);
    expect(file).toMatch(
      /<viseme id="aa" label="a as in father">\s*<addinfluence group="mouth" muscle="jaw_speech" priority="1">\s*<mapping type="polynomial"><values x0="0"\/><param exponent="1" value="0.55"\/><\/mapping>/,
    );
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('saves one file and the split, and opening the saved files gives the same face', async () => {
    const e = await openEditor();
    const { page } = e;
    await dragBy(page, '.handle.node[data-node="brow_line:0"]:not([data-half])', 0, -8);
    // the saved Facedata names the hair's file (hair.svg, not "hair"): no .png to fall back on
    const edited = withoutFallbacks(await drawing(page));
    expect(await page.locator('#unsaved').isVisible()).toBe(true);
    const split = (await saved(page, '#save-split', SPLIT)).filter((f) => f.name.endsWith('.xml'));
    expect(split.map((f) => f.name)).toEqual(DEFAULT.xml);
    expect(await page.locator('#unsaved').isVisible()).toBe(false);
    expect(await page.locator('#snippet').textContent()).toContain(
      `<grimace-face facedata="${DEFAULT.xml.join(' ')}">`,
    );
    const one = (await saved(page, '#save-one', ONE)).filter((f) => f.name.endsWith('.xml'));
    expect(one).toHaveLength(1);
    // back to the built-in face, then the saved files again (without their image: the hair is
    // looked for where the face that was open found it)
    await page.locator('#open-builtin').click(); // fetched: wait for it
    await expect.poll(() => drawing(page)).not.toBe(edited);
    await page
      .locator('#open-files')
      .setInputFiles(split.map((f) => ({ name: f.name, mimeType: 'application/xml', buffer: Buffer.from(f.xml) })));
    await expect.poll(() => page.locator('#face-title').textContent()).toBe(split.map((f) => f.name).join(', '));
    // Drawn in the next frame; a difference is shown where it starts.
    await expect.poll(async () => firstDifference(edited, withoutFallbacks(await drawing(page)))).toBe('');
    await page
      .locator('#open-files')
      .setInputFiles(one.map((f) => ({ name: f.name, mimeType: 'application/xml', buffer: Buffer.from(f.xml) })));
    await expect.poll(() => page.locator('#face-title').textContent()).toBe('face.xml');
    await expect.poll(async () => firstDifference(edited, withoutFallbacks(await drawing(page)))).toBe('');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('shows the face asked for last when two opens overlap (a slow built-in face, then files)', async () => {
    const e = await openEditor();
    const { page } = e;
    const split = (await saved(page, '#save-split', SPLIT)).filter((f) => f.name.endsWith('.xml'));
    // The built-in face's index is held until the files have been opened and drawn.
    let release!: () => void;
    const held = new Promise<void>((r) => {
      release = r;
    });
    let asked = false;
    await page.route('**/facedata/faces/rosa/index.json', async (route) => {
      asked = true;
      await held;
      await route.continue();
    });
    await page.locator('#builtin-name').selectOption('rosa');
    await page.locator('#open-builtin').click();
    await expect.poll(() => asked).toBe(true);
    await page
      .locator('#open-files')
      .setInputFiles(split.map((f) => ({ name: f.name, mimeType: 'application/xml', buffer: Buffer.from(f.xml) })));
    const title = split.map((f) => f.name).join(', ');
    await expect.poll(() => page.locator('#face-title').textContent()).toBe(title);
    // The title is the built-in face's too (the same names): wait for the files themselves,
    // which name their hair "hair.svg" (the built-in face "hair", drawn with a fallback), and their drawing.
    await expect.poll(() => page.evaluate(OVERLAYS).then((list) => list.map((o) => o.url))).toEqual(DEFAULT.images);
    await expect.poll(async () => /data-fallback/.test(await drawing(page))).toBe(false);
    const files = await drawing(page);
    release();
    // the held face's files arrive and are read (their requests end), and are not shown
    await expect
      .poll(() =>
        page.evaluate(
          () =>
            performance
              .getEntriesByType('resource')
              .filter((r) => r.name.includes('/faces/rosa/') && r.name.endsWith('.xml')).length,
        ),
      )
      .toBe(builtInFiles('rosa').xml.length);
    await frames(page);
    expect(await page.locator('#face-title').textContent()).toBe(title);
    expect(firstDifference(files, await drawing(page))).toBe('');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it.each(['default', 'rosa'])(
    'saves the built-in face %s whole, hair and all: its saved files, opened again, draw the same face',
    async (name) => {
      const e = await openEditor();
      const { page } = e;
      const other = name === 'default' ? 'rosa' : 'default';
      // What the editor shows: a built-in face's name, or 'files'. Opening another waits for its
      // drawing, so a built-in face still being fetched cannot arrive after the files opened next.
      let current = 'default';
      const openBuiltin = async (face: string) => {
        const before = await drawing(page);
        await page.locator('#builtin-name').selectOption(face);
        await page.locator('#open-builtin').click();
        if (face !== current) await expect.poll(() => drawing(page)).not.toBe(before);
        current = face;
      };
      if (name !== 'default') await openBuiltin(name);
      await page.locator('#debug').uncheck();
      await page.addStyleTag({ content: '.handle-layer { display: none }' });
      const picture = () => stableScreenshot(page, 'svg.canvas');
      const shown = await picture();
      const own = builtInFiles(name as 'default' | 'rosa');
      const split = await saved(page, '#save-split', own.xml.length + own.images.length);
      expect(split.map((f) => f.name)).toEqual([...own.xml, ...own.images]);
      expect(split.find((f) => f.xml.includes('<overlay id="hair"'))!.xml).toMatch(
        /<overlay id="hair" url="hair\.svg"/,
      );
      expect(
        split
          .find((f) => f.name === 'hair.svg')!
          .bytes.equals(
            readFileSync(
              join(import.meta.dirname, '../../facedata', name === 'default' ? '' : `faces/${name}`, 'hair.svg'),
            ),
          ),
      ).toBe(true);
      expect(await page.locator('#messages').textContent()).toContain('hair.svg');
      const one = await saved(page, '#save-one', 1 + own.images.length);
      expect(one.map((f) => f.name)).toEqual(['face.xml', ...own.images]);
      // opened again where the other face's images are (so nothing but the saved files can give its hair)
      for (const files of [split, one]) {
        await openBuiltin(other);
        await page.locator('#open-files').setInputFiles(
          files.map((f) => ({
            name: f.name,
            mimeType: f.name.endsWith('.svg') ? 'image/svg+xml' : 'application/xml',
            buffer: f.bytes,
          })),
        );
        current = 'files';
        await expect
          .poll(() => page.locator('#face-title').textContent())
          .toBe(
            files
              .filter((f) => f.name.endsWith('.xml'))
              .map((f) => f.name)
              .join(', '),
          );
        await expect.poll(() => drawing(page)).toContain('data:image/svg+xml');
        const diff = comparePng(shown, await picture());
        expect(diff.sizeMismatch).toBe(false);
        // the same picture, but for a few anti-aliased pixels at the hair's edge (a face without
        // its hair, or with the other face's, differs in tens of thousands)
        expect(diff.differing).toBeLessThan(diff.total / 10_000);
      }
      expect(e.problems).toEqual([]);
      await e.close();
    },
  );

  it('says which overlay image it could not save, and why, and still saves the face', async () => {
    const e = await openEditor();
    const { page } = e;
    // the face's hair (its default hair style's) named at a URL that is not there
    await page.evaluate(() => {
      const ed = (window as any).editor;
      const gone = (o: any) => (o.id === 'hair' ? { ...o, url: 'gone/hair.svg' } : o);
      ed.edit('hair elsewhere', (d: any) => ({
        ...d,
        overlays: d.overlays.map(gone),
        styles: d.styles?.map((st: any) => ({ ...st, overlays: st.overlays.map(gone) })),
      }));
    });
    const files = await saved(page, '#save-split', SPLIT - 1);
    expect(files.find((f) => f.xml.includes('<overlay id="hair"'))!.xml).toMatch(
      /<overlay id="hair" url="gone\/hair\.svg"/,
    );
    const message = await page.locator('#messages').textContent();
    expect(message).toMatch(
      /The image of the overlay "hair" is not saved: \S*gone\/hair\.svg answered HTTP 404\. The saved Facedata still names it as "gone\/hair\.svg": put that image next to the saved files\./,
    );
    expect(e.problems.filter((p) => !/404|gone\/hair/.test(p))).toEqual([]);
    await e.close();
  });

  it('refuses at the field, in words, what the reader or the writer would refuse, and points at the field', async () => {
    const e = await openEditor();
    const { page } = e;
    const inspector = page.locator('#inspector');
    const select = async (selection: object) => {
      await page.evaluate((s) => (window as any).editor.select(s), selection);
      await frames(page);
    };
    /** Types into a field and leaves it: whether it was refused, what the message says. */
    const type = async (label: string, value: string) => {
      const input = inspector.getByLabel(label, { exact: true });
      await input.fill(value);
      await input.dispatchEvent('change');
      await frames(page);
      return {
        invalid: await input.getAttribute('aria-invalid'),
        title: await input.getAttribute('title'),
        message: (await page.locator('#messages p').first().textContent()) ?? '',
      };
    };
    const sadness = await page.evaluate(() =>
      (window as any).editor.definition.emotions.findIndex((x: any) => x.label === 'sadness'),
    );
    await select({ kind: 'channel', channel: 'emotions', index: sadness });
    const side = await type('label', 'sadness.left');
    expect(side.invalid).toBe('true');
    expect(side.message).toBe('Emotion sadness, label: a name may not end in .left or .right, which name the sides');
    expect(side.title).toBe('a name may not end in .left or .right, which name the sides');
    const taken = await type('label', 'joy');
    expect(taken.message).toBe(
      'Emotion sadness, label: the emotion "joy" already has this name (emotions, actions and expressions each need a name of their own)',
    );
    expect(await page.evaluate((i) => (window as any).editor.definition.emotions[i].label, sadness)).toBe('sadness');
    // the message takes the person to the field
    await page.locator('#messages button[data-action="go"]').click();
    expect(await page.evaluate(() => (document.activeElement as HTMLInputElement).getAttribute('aria-invalid'))).toBe(
      'true',
    );
    expect((await type('label', 'grief')).invalid).toBe(null);
    expect(await page.evaluate((i) => (window as any).editor.definition.emotions[i].label, sadness)).toBe('grief');

    // a theme name the reader would not read back
    const feature = await page.evaluate(() =>
      (window as any).editor.definition.features.findIndex((f: any) =>
        f.segments.some((s: any) => s.id === 'head_crown'),
      ),
    );
    await select({ kind: 'segment', id: 'head_crown' });
    const theme = await type('colour theme', 'my skin');
    expect(theme.invalid).toBe('true');
    expect(theme.message).toBe(
      'Segment head_crown, colour theme: "my skin" is not a theme name: use lower case letters, digits and hyphens, starting with a letter (such as "my-skin"); a page sets the colour as --grimace-my-skin',
    );
    // a number beyond what the reader reads
    const far = await type('width', '1e9');
    expect(far.message).toBe("Segment head_crown, width: 1e9 is too far: a face's numbers lie within ±1000000");
    // nothing of it reached the face, which still saves and opens again
    const files = await saved(page, '#save-one', ONE);
    expect(files[0]!.xml).not.toContain('my skin');
    expect(files[0]!.xml).toContain('label="grief"');
    expect(feature).toBeGreaterThanOrEqual(0);
    expect(await page.locator('#messages').textContent()).not.toMatch(
      /compileFace|writeFacedata|checkFace|definition\./,
    );
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it("shows each muscle that moves a fill (the eyes' four, for gaze) with its weight, and edits one weight", async () => {
    const e = await openEditor();
    const { page } = e;
    const feature = await page.evaluate(() =>
      (window as any).editor.definition.features.findIndex((f: any) =>
        f.segments.some((s: any) => s.id === 'lid_upper'),
      ),
    );
    await page.evaluate((f) => (window as any).editor.select({ kind: 'feature', feature: f }), feature);
    const inspector = page.locator('#inspector');
    await expect.poll(() => inspector.getByText('eye/rectus_inferior', { exact: true }).count()).toBe(1);
    for (const m of ['rectus_medialis', 'rectus_lateralis', 'rectus_superior'])
      expect(await inspector.getByText(`eye/${m}`, { exact: true }).count(), m).toBe(1);
    const weight = inspector.getByLabel('weight 3', { exact: true });
    await weight.fill('0.5');
    await weight.dispatchEvent('change');
    await expect
      .poll(() =>
        page.evaluate(
          (f) =>
            (window as any).editor.definition.features[f].fills[0].muscles.map((m: any) => `${m.muscle} ${m.weight}`),
          feature,
        ),
      )
      .toEqual(['rectus_medialis 1', 'rectus_lateralis 1', 'rectus_superior 0.5', 'rectus_inferior 1']);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('shows the located errors of a broken file and keeps the face on screen', async () => {
    const e = await openEditor();
    const { page } = e;
    const before = await drawing(page);
    await page.locator('#open-files').setInputFiles({
      name: 'broken-face.xml',
      mimeType: 'application/xml',
      buffer: readFileSync(join(fixtures, 'broken-face.xml')),
    });
    await expect.poll(() => page.locator('#messages li').first().textContent()).toMatch(/^broken-face\.xml:67:\d+: /);
    await expect.poll(() => drawing(page)).toBe(before);
    expect(await page.locator('#face-title').textContent()).toContain('features.xml');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('opens a face from URLs, and a URL that fails is an error that keeps the face', async () => {
    const e = await openEditor();
    const { page } = e;
    const before = await drawing(page);
    await page.locator('#open-url').fill('facedata/no-such-face.xml');
    await page.locator('#open-url-form button').click();
    await expect.poll(() => page.locator('#messages').textContent()).toMatch(/no-such-face\.xml.*404/);
    await expect.poll(() => drawing(page)).toBe(before);
    await page.locator('#open-url').fill('facedata/muscles.xml facedata/features.xml facedata/emotions.xml');
    await page.locator('#open-url-form button').click();
    await expect.poll(() => page.locator('#face-title').textContent()).toBe('muscles.xml, features.xml, emotions.xml');
    expect(await page.locator('#table thead th').count()).toBe(1 + 7); // no actions in these files
    expect(
      e.problems.filter((p) => !/404|no-such-face/.test(p)),
      e.problems.join('\n'),
    ).toEqual([]);
    await e.close();
  });

  it('keeps the work over a reload, and warns before leaving with unsaved changes', async () => {
    const e = await openEditor();
    const { page } = e;
    await dragBy(page, '.handle.node[data-node="brow_line:0"]:not([data-half])', 10, 0);
    const edited = await drawing(page);
    await expect.poll(() => page.evaluate(() => document.documentElement.dataset.stored)).toBe('1');
    // (the checks' worker loaded first, so that leaving does not cut its request short)
    const checked = () => page.locator('#checks[data-state="done"]').waitFor({ state: 'attached', timeout: 60_000 });
    await checked();
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    await frames(page);
    await expect.poll(() => drawing(page)).toBe(edited);
    await checked();
    expect(await page.locator('#unsaved').isVisible()).toBe(true);
    const dialogs: string[] = [];
    let dismissed: Promise<void> | undefined;
    page.on('dialog', (d) => {
      dialogs.push(d.type());
      dismissed = d.dismiss();
    });
    await page.mouse.click(5, 5); // beforeunload needs a user gesture on the page
    await page.close({ runBeforeUnload: true });
    await expect.poll(() => dialogs).toEqual(['beforeunload']);
    // The dialog gone before the context closes (closing it with the dialog still up, on a busy
    // machine, has ended the browser).
    await dismissed;
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('says plainly that a reload starts the undo history afresh', async () => {
    const e = await openEditor();
    const { page } = e;
    await dragBy(page, '.handle.node[data-node="brow_line:0"]:not([data-half])', 10, 0);
    await expect.poll(() => page.evaluate(() => document.documentElement.dataset.stored)).toBe('1');
    expect(await page.locator('#undo').isDisabled()).toBe(false);
    await page.locator('#checks[data-state="done"]').waitFor({ state: 'attached', timeout: 60_000 });
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    expect(await page.locator('#messages .note').textContent()).toContain(
      "Your work was restored from this browser's storage. The undo history starts afresh after a reload: the steps before it cannot be undone.",
    );
    expect(await page.locator('#undo').isDisabled()).toBe(true);
    expect(await page.locator('#undo').getAttribute('title')).toBe(
      'Nothing to undo: the work was restored after a reload, and the undo history starts afresh then',
    );
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it.each([
    [
      'cut off',
      (text: string) => text.slice(0, Math.floor(text.length / 2)),
      /could not be restored: it is cut off or damaged: it does not read as the editor's work\. It is kept/,
    ],
    [
      'no longer compiling',
      (text: string) => text.replace(/"width":[\d.]+/, '"width":"wide"'),
      /could not be restored: it no longer makes a face: [a-z ]+ "\w+", width must be a finite number within ±1000000, and is "wide"\. It is kept/,
    ],
  ])(
    'keeps stored work that is %s, says it cannot be restored, and offers it as a download',
    async (_, damage, said) => {
      const e = await openEditor();
      const { page } = e;
      // (the checks' worker loaded before each reload, so that leaving does not cut its request short)
      const checked = () => page.locator('#checks[data-state="done"]').waitFor({ state: 'attached', timeout: 60_000 });
      await dragBy(page, '.handle.node[data-node="brow_line:0"]:not([data-half])', 10, 0);
      const KEY = 'grimace-face-editor/v1';
      // the drag's last step stored (a slow drag is stored more than once)
      await expect
        .poll(() =>
          page.evaluate((k) => {
            const ed = (window as any).editor;
            return (
              localStorage.getItem(k) ===
              JSON.stringify({ definition: ed.definition, names: [...ed.names], dirty: ed.dirty })
            );
          }, KEY),
        )
        .toBe(true);
      const kept = damage(await page.evaluate((k) => localStorage.getItem(k)!, KEY));
      await page.evaluate(([k, v]) => localStorage.setItem(k!, v!), [KEY, kept]);
      await checked();
      await page.reload();
      await page.waitForSelector('html[data-ready="true"]');
      const message = page.locator('#unrestored .message');
      expect(await message.textContent()).toMatch(said);
      expect(await message.textContent()).toContain(`It is kept as it was (${kept.length} characters)`);
      // an edit stores the new work, and the old stays where it was set aside
      await dragBy(page, '.handle.node[data-node="brow_line:0"]:not([data-half])', 0, 5);
      await expect.poll(() => page.evaluate(() => document.documentElement.dataset.stored)).toBe('1');
      const aside = await page.evaluate(() =>
        Object.keys(localStorage)
          .filter((k) => k.includes('/unrestored/'))
          .map((k) => JSON.parse(localStorage.getItem(k)!).text),
      );
      expect(aside).toEqual([kept]);
      // offered as a download, exactly as it was kept
      const download = page.waitForEvent('download');
      await message.locator('button[data-action="download"]').click();
      const file = await download;
      expect(file.suggestedFilename()).toMatch(/^grimace-face-editor-work-.*\.json$/);
      expect((await downloaded(file)).toString('utf8')).toBe(kept);
      // and forgotten only when the person says so
      await checked();
      await page.reload();
      await page.waitForSelector('html[data-ready="true"]');
      expect(await page.locator('#unrestored .message').count()).toBe(1);
      await page.locator('#unrestored button[data-action="forget"]').click();
      expect(await page.locator('#unrestored').isHidden()).toBe(true);
      expect(
        await page.evaluate(() => Object.keys(localStorage).filter((k) => k.includes('/unrestored/')).length),
      ).toBe(0);
      expect(e.problems).toEqual([]);
      await e.close();
    },
  );

  it('reaches each of the handles that lie on one another at a closed mouth: a click on the selected one selects the next', async () => {
    const e = await openEditor();
    const { page } = e;
    await page.locator('#debug').uncheck(); // node handles only
    await frames(page);
    // the lips' nodes where the mouth is closed: handles at one place
    const stacked = await page.evaluate(() => {
      const at = new Map<string, string[]>();
      for (const el of document.querySelectorAll('.handle.node:not([data-half])')) {
        const k = `${el.getAttribute('cx')},${el.getAttribute('cy')}`;
        at.set(k, [...(at.get(k) ?? []), el.getAttribute('aria-label')!]);
      }
      return [...at.values()].filter(
        (labels) =>
          labels.length > 1 &&
          labels.some((l) => l.startsWith('lip_upper')) &&
          labels.some((l) => l.startsWith('lip_lower')),
      );
    });
    expect(stacked.length).toBeGreaterThan(0);
    const labels = stacked[0]!;
    const top = page.locator(`.handle.node[aria-label="${labels[labels.length - 1]}"]`);
    const box = (await top.boundingBox())!;
    const click = async () => {
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await frames(page);
      return page.evaluate(() => {
        const sel = (window as any).editor.selection;
        return (
          document.querySelector('.handle.selected:not([data-half])')?.getAttribute('aria-label') ?? JSON.stringify(sel)
        );
      });
    };
    const picked = [await click()];
    expect(await page.locator('#canvas-note').textContent()).toContain(`${labels.length} handles lie here`);
    for (let i = 1; i <= labels.length; i++) picked.push(await click());
    // each of them in turn, then the first again
    expect(new Set(picked.slice(0, labels.length))).toEqual(new Set(labels));
    expect(picked[labels.length]).toBe(picked[0]);
    expect(await page.locator('#canvas-note').textContent()).toMatch(/^Selected .* \(1 of the \d handles here: /);
    // and a drag moves the one selected, not the one drawn on top
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await frames(page);
    const chosen = await page.evaluate(() => (window as any).editor.selection);
    const [segment, n] = chosen.address.split(':');
    const before = await nodeAt(page, segment, Number(n));
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 + 3 * i);
    await page.mouse.up();
    await frames(page);
    expect((await nodeAt(page, segment, Number(n))).y).toBeGreaterThan(before.y);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('points the checks at the emotion and intensity that breaks a rule', async () => {
    const e = await openEditor();
    const { page } = e;
    await expect.poll(() => page.locator('#checks .status').textContent()).toMatch(/^Every rule holds/);
    // the lower lid pulled up through the upper lid
    await page.locator('svg.canvas').focus();
    await dragBy(page, '.handle.node[data-node="lid_lower:1"]:not([data-half])', 0, -60);
    await dragBy(page, '.handle.node[data-node="lid_lower:2"]:not([data-half])', 0, -60);
    await expect.poll(() => page.locator('#checks .status').textContent()).toMatch(/rules? broken/);
    const first = page.locator('#checks .violations button').first();
    expect(await first.textContent()).toMatch(/^\S+ at [\d.]+$/);
    expect(await page.locator('#checks .violations li').first().textContent()).toMatch(
      /lids cross|folds over|brow on the lid/,
    );
    await first.click(); // shows that set on the canvas
    const channel = await first.getAttribute('data-channel');
    if (!channel!.includes(' + '))
      await expect
        .poll(() => page.locator(`#preview-sliders input[data-channel="${channel}"]`).inputValue())
        .not.toBe('0');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('works with the keyboard only: select and move a node, undo, add an influence in the table', async () => {
    const e = await openEditor();
    const { page } = e;
    const before = await drawing(page);
    // Tab from the start of the page to the canvas
    let onCanvas = false;
    for (let i = 0; i < 60 && !onCanvas; i++) {
      await page.keyboard.press('Tab');
      onCanvas = await page.evaluate(() => document.activeElement?.classList.contains('canvas') ?? false);
    }
    expect(onCanvas).toBe(true);
    await page.keyboard.press('n');
    await frames(page);
    const selected = page.locator('.handle.selected');
    expect(await selected.count()).toBeGreaterThan(0);
    const address = (await selected.first().getAttribute('data-node'))!;
    const [seg, n] = address.split(':') as [string, string];
    const rest = await nodeAt(page, seg, Number(n));
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowDown');
    await frames(page);
    expect(await nodeAt(page, seg, Number(n))).toEqual({ x: rest.x + 1, y: rest.y + 10 });
    await expect.poll(() => drawing(page)).not.toBe(before);
    expect(await page.locator('#inspector input[id$="-x"]').inputValue()).toBe(String(rest.x + 1));
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await frames(page);
    await expect.poll(() => drawing(page)).toBe(before);
    // on to the table: Tab until a cell has the focus, move with the arrows, add with Enter
    let inTable = false;
    for (let i = 0; i < 400 && !inTable; i++) {
      await page.keyboard.press('Tab');
      inTable = await page.evaluate(() => document.activeElement?.classList.contains('cell') ?? false);
    }
    expect(inTable).toBe(true);
    for (let i = 0; i < 40; i++) {
      if (await page.evaluate(() => document.activeElement?.classList.contains('empty') ?? false)) break;
      await page.keyboard.press('ArrowRight');
    }
    const cell = await page.evaluate(() => [
      document.activeElement!.getAttribute('data-channel'),
      document.activeElement!.getAttribute('data-muscle'),
    ]);
    await page.keyboard.press('Enter');
    await frames(page);
    const added = page.locator(`#table .cell[data-channel="${cell[0]}"][data-muscle="${cell[1]}"]`);
    expect(await added.getAttribute('class')).toContain('full');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-muscle'))).toBe(cell[1]);
    await page.keyboard.press('Delete');
    await frames(page);
    expect(await added.getAttribute('class')).toContain('empty');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('opens either built-in face: the default from facedata/, "rosa" from facedata/faces/rosa/ with its own hair', async () => {
    const e = await openEditor();
    const { page } = e;
    expect(await page.locator('#builtin-name option').allTextContents()).toEqual(['default', 'rosa']);
    const first = await drawing(page);
    await page.locator('#builtin-name').selectOption('rosa');
    await page.locator('#open-builtin').click();
    await expect.poll(() => drawing(page)).not.toBe(first);
    // rosa's hair: her default hair style's overlay
    const overlay = (await page.evaluate(OVERLAYS))[0] as { url: string; baseUrl: string; x: number };
    expect([overlay.url, new URL(overlay.baseUrl).pathname, overlay.x]).toEqual([
      'hair.svg',
      '/facedata/faces/rosa/styles.xml',
      -230,
    ]);
    expect(await page.locator('#face-title').textContent()).toBe(builtInFiles('rosa').xml.join(', '));
    await expect.poll(() => page.locator('#checks').textContent()).toContain('Every rule holds');
    await page.locator('#builtin-name').selectOption('default');
    await page.locator('#open-builtin').click();
    // the default face's hair is its default hair style's overlay
    await expect
      .poll(() => page.evaluate(OVERLAYS).then((list) => list.filter((o) => o.id === 'hair').map((o) => [o.url, o.x])))
      .toEqual([['hair', -190]]);
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('replaces the overlay (the hair) with an image from disk, and saves it as a file next to the Facedata', async () => {
    const e = await openEditor();
    const { page } = e;
    await page.locator('#outline details[data-branch="overlays"] > summary').click();
    // the hair: the default hair style's overlay, the first of the face's overlays
    await page.locator('#outline button[data-select=\'{"kind":"overlay","index":0}\']').click();
    await frames(page);
    expect(await page.locator('#inspector h3').first().textContent()).toBe('Overlay hair');
    const hair = () => page.evaluate(OVERLAYS).then((list) => list.find((o) => o.id === 'hair')!);
    const svg =
      '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50" viewBox="0 0 100 50"><rect x="5" y="5" width="90" height="40" fill="#ffffff" stroke="#262626"/></svg>';
    await page
      .locator('#overlay-file-0')
      .setInputFiles({ name: 'long-hair.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(svg) });
    await expect.poll(() => hair().then((o) => String(o.url).slice(0, 19))).toBe('data:image/svg+xml;');
    await frames(page);
    await expect.poll(() => drawing(page)).toContain('data:image/svg+xml');
    // its place and size in face units, in the inspector
    for (const [label, value] of [
      ['x', '-50'],
      ['y', '-260'],
      ['width', '100'],
      ['height', '50'],
    ] as const) {
      await page.locator('#inspector').getByLabel(label, { exact: true }).fill(value);
    }
    await frames(page);
    const overlay = await hair();
    expect({ x: overlay.x, y: overlay.y, width: overlay.width, height: overlay.height }).toEqual({
      x: -50,
      y: -260,
      width: 100,
      height: 50,
    });
    // saved: the Facedata names the image file, which is saved too, with what was read
    const files = await saved(page, '#save-split', SPLIT);
    expect(files.map((f) => f.name)).toEqual([...DEFAULT.xml, ...DEFAULT.images]);
    expect(files.find((f) => f.name === 'hair.svg')!.xml).toBe(svg);
    expect(files.find((f) => f.xml.includes('<overlay id="hair"'))!.xml).toMatch(
      /<overlay id="hair" url="hair\.svg" x="-50" y="-260" scale="1" alpha="1" width="100" height="50"/,
    );
    // undo gives the built-in hair back
    for (let i = 0; i < 5; i++) await page.locator('#undo').click();
    await expect.poll(() => hair().then((o) => o.url)).toBe('hair');
    // a file that is not an image is refused with a message, and the hair stays
    await page
      .locator('#overlay-file-0')
      .setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await expect.poll(() => page.locator('#messages').textContent()).toContain('an overlay image must be SVG or PNG');
    expect(e.problems).toEqual([]);
    await e.close();
  });

  it('is linked from the demo page', async () => {
    const context = await setup.browser.newContext();
    const page = await context.newPage();
    await page.goto(setup.server.url);
    expect(await page.locator('a[href="editor.html"]').count()).toBe(1);
    await context.close();
  });
});

describe('a share link', () => {
  it("opens the editor with the preview set to the link's emotions (the demo's and the study kit's links)", async () => {
    const page = await setup.browser.newPage({ viewport: { width: 1440, height: 1000 } });
    await page.goto(`${setup.server.url}editor.html#joy=60&AU2.left=80`);
    await page.waitForSelector('html[data-ready="true"]');
    const preview = await page.evaluate(() => ({ ...(window as any).editor.preview }));
    expect(preview).toEqual({ joy: 0.6, 'AU2.left': 0.8 });
    await page.close();
  });
});
