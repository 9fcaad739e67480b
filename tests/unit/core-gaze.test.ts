// The gaze direction convention (src/core/gaze.ts): x to the page's right is AU61 (the face's own
// left), y up is AU63; values clamped to −1…1; a face has gaze when it has all four actions.
import { describe, expect, it } from 'vitest';
import { GAZE_ACTIONS, gazeSet, hasGaze } from '../../src/core/gaze.js';
import { getDefaultFace, parseFacedata } from '../../src/index.js';

describe('gazeSet', () => {
  it('turns a direction into the gaze actions, only the non-zero ones', () => {
    expect(gazeSet(0, 0)).toEqual({});
    expect(gazeSet(0.3, -0.2)).toEqual({ AU61: 0.3, AU64: 0.2 });
    expect(gazeSet(-1, 1)).toEqual({ AU62: 1, AU63: 1 });
  });

  it('clamps each axis to −1…1', () => {
    expect(gazeSet(4, -9)).toEqual({ AU61: 1, AU64: 1 });
    expect(gazeSet(-1.5, 0.5)).toEqual({ AU62: 1, AU63: 0.5 });
  });
});

describe('hasGaze', () => {
  it('is true for the built-in face and false for a face without the four actions', () => {
    expect(GAZE_ACTIONS.every((a) => getDefaultFace().actions.includes(a))).toBe(true);
    expect(hasGaze(getDefaultFace())).toBe(true);
    const xml =
      '<facedata><musclegroup id="g" color="0x0" width="1" alpha="1" visible="false"/><action id="AU61"/></facedata>';
    expect(hasGaze(parseFacedata([xml]))).toBe(false);
  });
});
