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
 * The light entry's gzip bytes: 26,910 with both built-in faces, plus what the drawing plan, the
 * view and the Grimace parts cost over the code they replaced (about 180 bytes, still to be won
 * back), plus at most 300 for small faces (the size watch; the size rule loads only below 160 px),
 * plus 190 for gaze and contempt's new cues in the default face's data (four eye muscles,
 * AU61–AU64, a fill's muscles, contempt's first cues), plus 400 for gaze and life's code
 * (lookAt, setLife, the `gaze` and `alive` attributes and FaceState's overlay hook; the rest,
 * grimace-face.life.js, loads with the first call), plus 30 for issue 29's stronger blend and
 * disgust cues in the face data (priorities and tensions: a few more digits), plus 10 for
 * thinking's and contempt's clearer cues and the small-face mark on disgust's wrinkles
 * (`keepsmall`: read from the compact data and compiled; the rule itself loads with the size rule),
 * plus 382 for issue 25's visemes: 124 for visemes as channels in the core (compact form, compile,
 * messages, and visemes adding up among themselves in the blend), 258 for the default face's 15
 * visemes, its two speech muscles and the holds of emotions and actions on them, plus 175 for
 * speech's stubs (speak, stopSpeaking, playVisemes, lipSyncAudio, their lazy
 * import and the parts' shared loader; the rest, grimace-face.speech.js, loads with the first call),
 * less 127 won back for issue 25 (−52 moodToEmotions' own describe, now check.ts's; −49 the
 * placement, choice, fade-time and easeOut checks failing through check.ts's fail and describe;
 * −12 render's copy of the point counts; −8 polynomials with exponents 1, 2, … written as their
 * values alone in the compact data; −6 one check for a bad emotion name), plus 10 for doubt's
 * narrowed eye (issue 24: set apart from thinking), plus 39 for the hundredths table of formatNumber
 * (issue 23: one live frame about 0.9× the time it took, below its cost before faces were evaluated
 * per side), plus 191 for issue 26's styles in the core (compileFace draws a face's default styles:
 * their check, resolveStyles, the compact form's styles and fill ids, the default face's hair as its
 * default style; morphs and the other styles load with identities), plus 20 for the ids of the
 * default face's six fills that its morphs move (iris, ear_skin, mouth_inside, tongue, teeth_lower,
 * teeth_upper), plus 240 for createFace and randomFace (their import of grimace-face.identity.js,
 * which has the parameter table, the short code, the generator, applyIdentity and the face's morphs
 * and styles), the named identities' names in BUILT_IN_FACES, the element's `identity` attribute and
 * Grimace's loadIdentity, rounded up to the next 10.
 */
const LIGHT_ENTRY_BUDGET = 28_960;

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
