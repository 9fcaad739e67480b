// The package loads in Node: importing dist/grimace-face.js registers nothing and touches no DOM.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, it } from 'vitest';

const dist = join(import.meta.dirname, '../../dist/grimace-face.js');

it('imports in Node without touching the DOM', async () => {
  if (!existsSync(dist)) throw new Error('dist/grimace-face.js is missing: run `npm run build` first (npm test does)');
  const touched: string[] = [];
  const traps = [
    'document',
    'window',
    'requestAnimationFrame',
    'cancelAnimationFrame',
    'matchMedia',
    'ResizeObserver',
    'MutationObserver',
    'getComputedStyle',
  ];
  for (const name of traps) {
    Object.defineProperty(globalThis, name, { configurable: true, get: () => (touched.push(name), undefined) });
  }
  try {
    const m = await import(pathToFileURL(dist).href);
    expect(typeof m.Grimace).toBe('function');
    expect(typeof m.GrimaceFaceElement).toBe('function');
    expect(m.parseEmotions('joy:75%')).toEqual({ joy: 0.75 });
    expect(m.describeEmotions(m.parseEmotions('joy:0.5 anger:0.25'))).toBe('joy 50%, anger 25%');
    expect(Object.keys(m.SKIN_TONES)).toEqual(['porcelain', 'light', 'medium', 'tan', 'brown', 'deep']);
    // The face model still works with no DOM.
    const face = m.getDefaultFace();
    expect(m.renderSVG(face, { joy: 1 })).toMatch(/^<svg /);
  } finally {
    for (const name of traps) delete (globalThis as Record<string, unknown>)[name];
  }
  expect(touched).toEqual([]);
  expect('customElements' in globalThis).toBe(false);
});
