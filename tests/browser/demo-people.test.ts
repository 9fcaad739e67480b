// The people page (demo/people.html) in Debian's Chromium, at desktop and phone widths, driven
// as a person would: it is linked from the demo; it shows 48 people, each the person of its
// seed (the page's people are the library's, checked here in Node) with an expression of its
// own; the same set seed gives the same people, Reshuffle gives others; and a face is a link
// that opens the demo showing that person with that expression.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { createFace, formatIdentity, getDefaultFace, identityFromSeed } from 'grimace-face';
import { type DemoPage, openPage, useDemo } from './demo-support.js';

const setup = useDemo();

function openPeople(suffix = '', viewport = { width: 1280, height: 900 }): Promise<DemoPage> {
  return openPage(setup.browser, `${setup.server.url}people.html${suffix}`, {
    context: { viewport, reducedMotion: 'reduce' },
    problems: { warnings: true, failedRequests: 'all' },
  });
}

/** The people shown: each link's person (the short code), seed, target and whether it has a drawn face. */
const people = (page: Page) =>
  page.$$eval('#people .person a', (links) =>
    links.map((a) => ({
      identity: (a as HTMLAnchorElement).dataset.identity!,
      seed: (a as HTMLAnchorElement).dataset.seed!,
      href: (a as HTMLAnchorElement).getAttribute('href')!,
      paths: a.querySelectorAll('svg path').length,
      label: a.getAttribute('aria-label'),
    })),
  );
const setSeed = (page: Page): Promise<string | undefined> =>
  page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('seed') ?? undefined);

describe('people page', () => {
  it('is linked from the demo, and shows 48 drawn people, each the person of its seed', async () => {
    const demo = await openPeople();
    const { page } = demo;
    await page.goto(`${setup.server.url}`);
    await page.locator('#people-link').click();
    await page.waitForSelector('html[data-ready="true"]');
    expect(new URL(page.url()).pathname).toBe('/people.html');
    const list = await people(page);
    expect(list).toHaveLength(48);
    expect(list.every((p) => p.paths > 10)).toBe(true);
    // 48 different people, each the library's person of its seed
    expect(new Set(list.map((p) => p.identity)).size).toBe(48);
    const set = (await setSeed(page))!;
    expect(set).toMatch(/^[a-z0-9]{6}$/);
    list.forEach((p, i) => {
      expect(p.seed).toBe(`${set}-${i + 1}`);
      expect(p.identity).toBe(formatIdentity(identityFromSeed(p.seed)));
      expect(p.href).toMatch(
        new RegExp(
          `^\\./#identity=${encodeURIComponent(p.identity).replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(&\\w+=\\d+)?$`,
        ),
      );
    });
    // the expressions vary: several emotions, and the links say what each face shows
    expect(new Set(list.map((p) => /&(\w+)=/.exec(p.href)?.[1] ?? 'neutral')).size).toBeGreaterThanOrEqual(4);
    expect(list[0]!.label).toMatch(/^Person 1 \(seed \w+-1\), (neutral|\w+ \d+ %): open in the demo$/);
    expect(demo.problems).toEqual([]);
    await demo.close();
  });

  it('shows the same people for the same set seed, and others after Reshuffle', async () => {
    const a = await openPeople('#seed=people-test');
    const first = await people(a.page);
    expect(first[0]!.seed).toBe('people-test-1');
    const b = await openPeople('#seed=people-test');
    expect(await people(b.page)).toEqual(first);
    await b.close();

    await a.page.locator('#reshuffle').click();
    await expect.poll(() => setSeed(a.page)).not.toBe('people-test');
    const next = await setSeed(a.page);
    await a.page.waitForSelector(`#people[data-set="${next}"]`);
    await a.page.waitForSelector('html[data-ready="true"]');
    const shuffled = await people(a.page);
    expect(shuffled).toHaveLength(48);
    expect(shuffled.filter((p) => first.some((f) => f.identity === p.identity))).toEqual([]);
    // Back: the first set again
    await a.page.goBack();
    await a.page.waitForSelector('#people[data-set="people-test"]');
    await a.page.waitForSelector('html[data-ready="true"]');
    expect(await people(a.page)).toEqual(first);
    expect(a.problems).toEqual([]);
    await a.close();
  });

  it('a face opens the demo showing that person, with that expression', async () => {
    const p = await openPeople('#seed=people-link');
    const list = await people(p.page);
    // a face with an expression (the set is fixed, so this one always is the same)
    const index = list.findIndex((x) => /&\w+=\d+$/.test(x.href));
    const chosen = list[index]!;
    await p.page.locator('#people .person a').nth(index).click();
    await p.page.waitForSelector('html[data-ready="true"]');
    await p.page.waitForFunction(
      (code) => (document.querySelector('#face-name')?.textContent ?? '').includes(code),
      chosen.identity,
    );
    const url = new URL(p.page.url());
    expect(url.pathname).toBe('/');
    expect(new URLSearchParams(url.hash.slice(1)).get('identity')).toBe(chosen.identity);
    const [, emotion, percent] = /&(\w+)=(\d+)$/.exec(chosen.href)!;
    // the element shows the person (the face createFace makes of the code) and the expression
    const shown = await p.page.evaluate(() => {
      const el = document.querySelector('#face') as unknown as {
        face: { definition: unknown };
        getEmotion(): Record<string, number>;
      };
      return { definition: JSON.stringify(el.face.definition), emotions: el.getEmotion() };
    });
    expect(shown.definition).toBe(JSON.stringify((await createFace(chosen.identity)).definition));
    expect(shown.definition).not.toBe(JSON.stringify(getDefaultFace().definition));
    expect(shown.emotions).toEqual({ [emotion!]: Number(percent) / 100 });
    // the demo's own link keeps the person
    expect(new URLSearchParams(new URL(p.page.url()).hash.slice(1)).get('identity')).toBe(chosen.identity);
    expect(p.problems).toEqual([]);
    await p.close();
  });

  it('fits a phone: three faces a row, nothing wider than the screen', async () => {
    const p = await openPeople('#seed=people-phone', { width: 390, height: 844 });
    expect(await people(p.page)).toHaveLength(48);
    const layout = await p.page.evaluate(() => {
      const boxes = [...document.querySelectorAll('#people .person')]
        .slice(0, 4)
        .map((li) => li.getBoundingClientRect());
      return {
        overflow: document.documentElement.scrollWidth - innerWidth,
        tops: boxes.map((b) => Math.round(b.top)),
        width: Math.round(boxes[0]!.width),
      };
    });
    expect(layout.overflow).toBeLessThanOrEqual(0);
    expect(layout.tops[0]).toBe(layout.tops[2]);
    expect(layout.tops[3]).toBeGreaterThan(layout.tops[0]!);
    expect(layout.width).toBeGreaterThan(90);
    expect(p.problems).toEqual([]);
    await p.close();
  });
});

describe('demo with an identity in its link', () => {
  it('says so when the identity names no one, and keeps the face', async () => {
    const p = await openPeople();
    await p.page.goto(`${setup.server.url}#identity=hair:mohawk&joy=50`);
    await p.page.waitForSelector('html[data-ready="true"]');
    await expect.poll(() => p.page.locator('#errors').textContent()).toMatch(/names no one; the face stays as it was/);
    const definition = await p.page.evaluate(() =>
      JSON.stringify((document.querySelector('#face') as unknown as { face: { definition: unknown } }).face.definition),
    );
    expect(definition).toBe(JSON.stringify(getDefaultFace().definition));
    await p.close();
  });
});
