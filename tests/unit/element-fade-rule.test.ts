// one rule for fade times. The `fade` attribute (parseFadeTime) and the API
// (FaceState, which Grimace's setEmotion and the other fading calls go through) accept and
// refuse exactly the same numbers: 0 to MAX_FADE_SECONDS. The browser side (the attribute
// against el.setEmotion) is in tests/browser/hostile-input.test.ts.
import { describe, expect, it } from 'vitest';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { parseFadeTime } from '../../src/element/emotions-attr.js';
import { FADE_TIME_RULE, isFadeTime, MAX_FADE_SECONDS } from '../../src/element/fade.js';
import { FaceState } from '../../src/element/state.js';

const face = getDefaultFace();
const [a] = face.emotions as [string];

/** Fade times in seconds around the edges of the range, and the hostile ones. */
const FADE_SECONDS = [
  0,
  -0,
  1e-320,
  0.001,
  0.5,
  3,
  59.999,
  60,
  60 + 1e-12,
  60.001,
  61,
  600,
  3600,
  1e9,
  1e305,
  Number.MAX_VALUE,
  Infinity,
  -1e-9,
  -1,
  -Infinity,
  NaN,
];

/** Whether the attribute text takes the value (its seconds, or 'refused'). */
function viaAttribute(text: string): number | 'refused' {
  try {
    return parseFadeTime(text);
  } catch (e) {
    expect(e).toBeInstanceOf(TypeError);
    return 'refused';
  }
}

/** Whether FaceState takes the fade, given in ms as Grimace gives it (v * 1000). */
function viaState(seconds: number): 'fading' | 'arrived' | 'refused' {
  const s = new FaceState(face);
  try {
    return s.setEmotion({ [a]: 1 }, seconds * 1000, 0);
  } catch (e) {
    expect(e).toBeInstanceOf(TypeError);
    expect(s.getEmotion()).toEqual({}); // refused: nothing changed
    expect(s.isFading).toBe(false);
    return 'refused';
  }
}

describe('the fade time rule', () => {
  it(`is 0 to ${MAX_FADE_SECONDS} s, both included`, () => {
    expect(MAX_FADE_SECONDS).toBe(60);
    expect(FADE_TIME_RULE).toBe('the fade time must be a number of seconds from 0 to 60');
    expect(FADE_SECONDS.filter(isFadeTime)).toEqual([0, -0, 1e-320, 0.001, 0.5, 3, 59.999, 60]);
    for (const v of ['1', null, undefined, {}, 1n]) expect(isFadeTime(v), String(v)).toBe(false);
  });

  it('the attribute and the API agree on every value: the same accepted, the same refused', () => {
    for (const v of FADE_SECONDS) {
      const accepted = isFadeTime(v);
      // The same number written as the attribute would be (String(v), as `el.fade = v` writes it), in s and in ms.
      const texts = [String(v), `${String(v)}s`];
      for (const text of texts) {
        const got = viaAttribute(text);
        expect(got === 'refused' ? 'refused' : 'accepted', `fade="${text}"`).toBe(accepted ? 'accepted' : 'refused');
        if (got !== 'refused') expect(got === v, `fade="${text}" reads as ${got}`).toBe(true); // (-0 is written "0")
      }
      const state = viaState(v);
      expect(state === 'refused' ? 'refused' : 'accepted', `setEmotion(set, ${v})`).toBe(
        accepted ? 'accepted' : 'refused',
      );
      expect(state).toBe(!accepted ? 'refused' : v * 1000 > 0 ? 'fading' : 'arrived');
    }
    // Milliseconds on the edge.
    expect(viaAttribute('60000ms')).toBe(60);
    expect(viaAttribute('60001ms')).toBe('refused');
  });

  it('the longest fade still arrives, and leaves nothing fading', () => {
    const s = new FaceState(face);
    expect(s.setEmotion({ [a]: 1 }, MAX_FADE_SECONDS * 1000, 0)).toBe('fading');
    expect(s.step(MAX_FADE_SECONDS * 500)).toBe('fading');
    expect(s.step(MAX_FADE_SECONDS * 1000)).toBe('arrived');
    expect(s.isFading).toBe(false);
  });

  it('refuses with the same words in the attribute, FaceState and the exaggeration fade', () => {
    expect(() => parseFadeTime('1e305')).toThrow(FADE_TIME_RULE);
    expect(() => new FaceState(face).setEmotion({}, 1e308, 0)).toThrow(FADE_TIME_RULE);
    expect(() => new FaceState(face).setExaggeration(1.5, Infinity, 0)).toThrow(FADE_TIME_RULE);
  });
});
