// One overlay per FaceState (overlay.ts overlayOf), shared by gaze, life and speech: the
// visemes and a blink written by two controllers show together over the expression, exactly
// as the channels would if they were all in the target, and getEmotion() sees none of them.
import { describe, expect, it } from 'vitest';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { evaluateFrame } from '../../src/core/evaluate.js';
import { FaceState } from '../../src/element/state.js';
import { overlayOf } from '../../src/element/overlay.js';

const face = getDefaultFace();

describe('the shared overlay', () => {
  it('is one per state, made on first use', () => {
    const s = new FaceState(face, { joy: 0.5 });
    expect(overlayOf(s)).toBe(overlayOf(s));
    expect(overlayOf(new FaceState(face))).not.toBe(overlayOf(s));
  });

  it('shows a viseme and a blink set by two writers at once, over joy: tensions(joy + oh + AU45)', () => {
    const s = new FaceState(face, { joy: 0.75 });
    const speech = overlayOf(s),
      life = overlayOf(s);
    speech.set(speech.channel('oh'), 1);
    life.set(life.channel('AU45'), 1);
    expect(s.step(0)).toBe('overlay');
    const want = evaluateFrame(face, { joy: 0.75, oh: 1, AU45: 1 }).tensions;
    for (let i = 0; i < want.length; i++) expect(s.frame.tensions[i]).toBeCloseTo(want[i]!, 12);
    expect(s.getEmotion()).toEqual({ joy: 0.75 });
    // The mouth back to rest leaves the blink.
    speech.set(speech.channel('oh'), 0);
    s.step(16);
    const blink = evaluateFrame(face, { joy: 0.75, AU45: 1 }).tensions;
    for (let i = 0; i < blink.length; i++) expect(s.frame.tensions[i]).toBeCloseTo(blink[i]!, 12);
  });
});
