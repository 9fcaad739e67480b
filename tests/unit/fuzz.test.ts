// A bounded, seeded fuzz run over the built-in face's files (the full fuzzer is `npm run fuzz`),
// and the cases earlier runs found, kept as regression fixtures in tests/fixtures/fuzz/.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: plain ES module shared with scripts/fuzz.mjs
import { checkCase, fuzz } from '../../scripts/fuzz/engine.mjs';
import * as lib from '../../src/index.js';

const root = join(__dirname, '../..');
const read = (dir: string, files: string[]) => files.map((url) => ({ url, xml: readFileSync(join(dir, url), 'utf8') }));
const builtin = read(join(root, 'facedata'), JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files);

describe('fuzzing the loader, core and renderer', () => {
  it('turns 150 mutated faces into clean faces or located FacedataErrors', () => {
    const r = fuzz(lib, builtin, { runs: 150, seed: 20261212 });
    const report = r.failures.map((f: { seed: number; applied: string[]; reason: string }) => `seed ${f.seed} (${f.applied.join('; ')}): ${f.reason}`);
    expect(report).toEqual([]);
    // The run exercised both paths: some mutants still load, some are rejected.
    expect(r.accepted).toBeGreaterThan(0);
    expect(r.rejected).toBeGreaterThan(0);
  }, 120_000);

  const fixtures = join(root, 'tests/fixtures/fuzz');
  const cases = existsSync(fixtures) ? readdirSync(fixtures).filter((d) => existsSync(join(fixtures, d, 'files.json'))) : [];
  it.each(cases)('regression case %s stays handled', (name) => {
    const dir = join(fixtures, name);
    const result = checkCase(lib, read(dir, JSON.parse(readFileSync(join(dir, 'files.json'), 'utf8'))));
    expect(result.failure).toBeUndefined();
  });
});
