// Check once, at the edge: a face's state checks a call's arguments when it is made, and runs
// the engine unchecked on every animation frame of a fade.
import { describe, expect, it, vi } from 'vitest';

vi.mock('../../src/core/check.js', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../src/core/check.js')>();
  return {
    ...real,
    checkFace: vi.fn(real.checkFace),
    checkFrame: vi.fn(real.checkFrame),
    checkArray: vi.fn(real.checkArray),
    checkExaggeration: vi.fn(real.checkExaggeration),
  };
});

const check = await import('../../src/core/check.js');
const { getDefaultFace } = await import('../../src/faces/default-face.js');
const { evaluate, toGeometry } = await import('../../src/core/evaluate.js');
const { FaceState } = await import('../../src/element/state.js');

describe('FaceState and the argument checks', () => {
  it('runs no argument check per frame of a fade, and still arrives at evaluate()', () => {
    const face = getDefaultFace();
    const [a] = face.emotions as [string];
    const s = new FaceState(face);
    expect(s.setEmotion({ [a]: 0.8 }, 1000, 0)).toBe('fading');
    const spies = [
      check.checkFace,
      check.checkFrame,
      check.checkArray,
      check.checkExaggeration,
    ] as unknown as ReturnType<typeof vi.fn>[];
    for (const spy of spies) spy.mockClear();
    for (let t = 16; t < 1000; t += 16) expect(s.step(t)).toBe('fading');
    expect(s.step(1000)).toBe('arrived');
    for (const spy of spies) expect(spy).not.toHaveBeenCalled();
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { [a]: 0.8 }));
  });
});
