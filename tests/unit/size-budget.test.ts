// The light entry's size budget: what a page that shows faces downloads first. Measured as the
// benchmark measures it (gzip -9 of the built file; `npm test` builds first).
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';

const dist = join(import.meta.dirname, '../../dist');
const light = join(dist, 'grimace-face.element.js');
const rosa = join(dist, 'grimace-face.face-rosa.js');

/**
 * The light entry's gzip bytes, with a few bytes of slack. It grows only for what a page needs on first paint; every
 * capability that can wait loads from a file of its own (the tests below). What each change cost or saved is in the
 * commit that moved this number; where the bytes go, `node bench/size-breakdown.mjs` (through `npm run bench`).
 */
const LIGHT_ENTRY_BUDGET = 28_710;

describe.skipIf(!existsSync(light))('the light entry (dist/grimace-face.element.js)', () => {
  it(`stays within ${LIGHT_ENTRY_BUDGET} bytes gzip`, () => {
    expect(gzipSync(readFileSync(light), { level: 9 }).length).toBeLessThanOrEqual(LIGHT_ENTRY_BUDGET);
  });

  it('leaves the second face in a file of its own, which it imports when asked for it', () => {
    const code = readFileSync(light, 'utf8');
    const other = readFileSync(rosa, 'utf8');
    // The start of the second face's data (its first muscle group: the brows, placed otherwise) is in its file only.
    const sample = /\[\[\["brow",[^\]]+\]\]\],\["frontalis_lateral",[^\]]+\]/.exec(other)?.[0];
    expect(sample).toBeTruthy();
    expect(code).not.toContain(sample);
    expect(code).toMatch(/import\(["']\.\/grimace-face\.face-rosa\.js["']\)/);
  });

  it('leaves gaze and life in a file of their own, which it imports on first use', () => {
    const code = readFileSync(light, 'utf8');
    expect(readFileSync(join(dist, 'grimace-face.life.js'), 'utf8')).toContain('grimace-blink');
    expect(code).not.toContain('prefers-reduced-motion: reduce)").matches'); // the life controller's own query
    expect(code).not.toMatch(/blinksBetween/);
    expect(code).toMatch(/import\(["']\.\/grimace-face\.life\.js["']\)/);
  });

  it('leaves identities in a file of their own, which it imports on first use', () => {
    const code = readFileSync(light, 'utf8');
    const identity = readFileSync(join(dist, 'grimace-face.identity.js'), 'utf8');
    // The parameter table, the short code's errors and the generator's hair styles are in the identity file only.
    for (const marker of ['brow_thickness', 'IdentitySyntaxError', 'ponytail']) {
      expect(identity).toContain(marker);
      expect(code).not.toContain(marker);
    }
    expect(code).toMatch(/import\(["']\.\/grimace-face\.identity\.js["']\)/);
  });

  it('leaves speech in a file of its own, which it imports on first use', () => {
    const code = readFileSync(light, 'utf8');
    const speech = readFileSync(join(dist, 'grimace-face.speech.js'), 'utf8');
    // The utterance, the analyser and the English rules are in the speech file only.
    for (const marker of ['SpeechSynthesisUtterance', 'createAnalyser', 'grimace-speechstart']) {
      expect(speech).toContain(marker);
      expect(code).not.toContain(marker);
    }
    expect(code).toMatch(/import\(["']\.\/grimace-face\.speech\.js["']\)/);
  });
});
