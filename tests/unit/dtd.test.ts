// Every shipped face and every valid fixture must validate against the project's DTD, so the
// DTD stays a true description of what grimace-face reads.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { dtdErrors } from './helpers/libxml2.js';

function xmlFiles(dir: string): string[] {
  // Only the directory itself: tests/fixtures/invalid/ holds files meant to fail.
  return readdirSync(dir)
    .filter((name) => name.endsWith('.xml'))
    .map((name) => join(dir, name))
    .sort();
}

/** libxml2's verdict against dtd/facedata.dtd (a DOCTYPE's http:// DTD is never fetched). */
function validate(file: string, xml = readFileSync(file, 'utf8')): { ok: boolean; output: string } {
  const output = dtdErrors([{ name: file, xml }]);
  return { ok: output === '', output };
}

// every built-in face: facedata/ and facedata/faces/NAME/
const faceDirs = readdirSync('facedata/faces')
  .map((name) => join('facedata/faces', name))
  .sort();
const files = [...xmlFiles('facedata'), ...faceDirs.flatMap(xmlFiles), ...xmlFiles('tests/fixtures')];

describe('dtd/facedata.dtd', () => {
  it('finds the fixtures', () => {
    expect(files).toContain('tests/fixtures/full.xml');
    expect(files).not.toContain('tests/fixtures/invalid/billion-laughs.xml');
  });

  it.each(files)('validates %s', (file) => {
    const { ok, output } = validate(file);
    expect(output.split('\n').filter((line) => /error/.test(line))).toEqual([]);
    expect(ok).toBe(true);
  });

  // The 2009 documentation's example (CC BY-NC-SA, so it is read from beside the project, never copied into it).
  const reference = join(import.meta.dirname, '../../../shared/reference/facedataexample.xml');
  it.skipIf(!existsSync(reference))(
    `validates the 2009 example unchanged${existsSync(reference) ? '' : ' (skipped: ../shared/reference/ is not beside this checkout)'}`,
    () => {
      const { ok, output } = validate(reference);
      expect(output.split('\n').filter((line) => /error/.test(line))).toEqual([]);
      expect(ok).toBe(true);
    },
  );

  it('rejects what the reader rejects: an unknown element and a bad spline type', () => {
    const { ok, output } = validate(
      'bad.xml',
      '<facedata><feature><bogus/></feature><musclegroup id="g" color="0x0" width="1" alpha="1" visible="true"><muscle id="m"><spline type="spiral"><point x="0" y="0"/></spline></muscle></musclegroup></facedata>',
    );
    expect(ok).toBe(false);
    expect(output).toMatch(/bogus/);
    expect(output).toMatch(/spiral/);
  });
});
