import { describe, expect, it } from 'vitest';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { evaluate, toGeometry } from '../../src/core/evaluate.js';
import { FaceState } from '../../src/element/state.js';

const face = getDefaultFace();
const [a, b] = face.emotions as [string, string];

describe('FaceState', () => {
  it('jumps at once without a fade, to exactly evaluate()', () => {
    const s = new FaceState(face);
    expect(s.setEmotion({ [a]: 0.75 }, 0, 0)).toBe('arrived');
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { [a]: 0.75 }));
    expect(s.getEmotion()).toEqual({ [a]: 0.75 });
  });

  it('fades and ends exactly at evaluate()', () => {
    const s = new FaceState(face, { [b]: 1 });
    expect(s.setEmotion({ [a]: 0.6 }, 500, 1000)).toBe('fading');
    expect(s.step(1250)).toBe('fading');
    const mid = toGeometry(face, s.frame);
    expect(mid).not.toEqual(evaluate(face, { [a]: 0.6 }));
    expect(s.step(1500)).toBe('arrived');
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { [a]: 0.6 }));
    expect(s.step(1600)).toBeUndefined(); // nothing more to do
  });

  it('starts a new fade from where the face is, without a jump', () => {
    const s = new FaceState(face);
    s.setEmotion({ [a]: 1 }, 1000, 0);
    s.step(400);
    const before = Float64Array.from(s.frame.tensions);
    s.setEmotion({ [b]: 1 }, 1000, 400);
    s.step(400); // the new fade at its start: the face has not moved
    expect([...s.frame.tensions]).toEqual([...before]);
    s.step(1400);
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { [b]: 1 }));
  });

  it('clamps values and leaves out emotions not given', () => {
    const s = new FaceState(face, { [a]: 0.5, [b]: 0.5 });
    s.setEmotion({ [a]: 7 }, 0, 0);
    expect(s.getEmotion()).toEqual({ [a]: 1 });
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { [a]: 1 }));
  });

  it('refuses invalid input and changes nothing', () => {
    const s = new FaceState(face, { [a]: 0.5 });
    s.setEmotion({ [b]: 1 }, 1000, 0);
    s.step(300);
    const tensions = Float64Array.from(s.frame.tensions);
    const bad: unknown[] = [
      null,
      'joy',
      42,
      [],
      { nosuchemotion: 1 },
      { [a]: NaN },
      { [a]: '0.5' },
      { [a]: Infinity },
      { [a]: null },
    ];
    for (const set of bad) expect(() => s.setEmotion(set as never, 0, 300), JSON.stringify(set)).toThrow(TypeError);
    expect(() => s.setEmotion({ [a]: 1 }, NaN, 300)).toThrow(TypeError);
    expect(() => s.setEmotion({ [a]: 1 }, -1, 300)).toThrow(TypeError);
    expect([...s.frame.tensions]).toEqual([...tensions]);
    expect(s.getEmotion()).toEqual({ [b]: 1 });
    expect(s.isFading).toBe(true);
  });
});
