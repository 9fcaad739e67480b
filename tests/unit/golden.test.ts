// Golden renders: renderSVG of today's source equals, byte for byte, the SVG files in
// tests/golden/ (the built-in face and our fixtures) and the SHA-256 hashes of the 2009 example's
// renders. The recipe is tests/golden/cases.mjs, shared with scripts/golden.mjs, which wrote them.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: plain ES module shared with scripts/golden.mjs
import { goldenSuites, REFERENCE, render, sha256 } from '../golden/cases.mjs';
import * as lib from '../../src/index.js';
import type { EmotionSet, Face, RenderOptions } from '../../src/index.js';

type Case = { name: string; set: EmotionSet; options: RenderOptions };
type Suite = { id: string; dir: string; face: () => Face; cases: Case[] };
type Reference = { path: string; face: () => Face; cases: (face: Face) => Case[] };

const root = join(__dirname, '../..');
const golden = join(root, 'tests/golden');
const { suites, reference } = goldenSuites(lib, root) as { suites: Suite[]; reference: Reference };

for (const s of suites) {
  describe(`golden renders: ${s.dir}`, () => {
    const face = s.face();
    const dir = join(golden, s.dir);

    it('has exactly one golden file per case', () => {
      const files = existsSync(dir)
        ? readdirSync(dir)
            .filter((f) => f.endsWith('.svg'))
            .sort()
        : [];
      expect(files).toEqual(s.cases.map((k) => `${k.name}.svg`).sort());
    });

    it.each(s.cases.map((k) => [k.name, k] as const))('%s', (_name, k) => {
      const file = join(dir, `${k.name}.svg`);
      const expected = existsSync(file) ? readFileSync(file, 'utf8') : `(missing golden file ${file})`;
      const svg: string = render(lib, face, k);
      expect(svg).toBe(expected);
    });
  });
}

describe('golden renders: the 2009 example (SHA-256 hashes only)', () => {
  const hashes = JSON.parse(readFileSync(join(golden, 'reference-2009.json'), 'utf8')) as Record<string, string>;
  const present = existsSync(reference.path);
  const why = present ? '' : ` (skipped: ${REFERENCE} not found; it is not part of the project)`;
  const face = present ? reference.face() : undefined;
  const cases = face ? reference.cases(face) : [];

  it.skipIf(!present)(`its cases are the ones hashed${why}`, () => {
    expect(cases.map((k) => k.name)).toEqual(Object.keys(hashes));
  });

  it.skipIf(!present).each(Object.keys(hashes))(`%s${why}`, (name) => {
    const k = cases.find((c) => c.name === name);
    expect(k, `no case ${name} in the recipe`).toBeDefined();
    expect(sha256(render(lib, face!, k!))).toBe(hashes[name]);
  });
});
