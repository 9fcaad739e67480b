// A crowd face's life and gaze (src/crowd/crowd-life.ts), DOM-free as in a worker: its blinks
// are the engine's for its seed, its clock stops while paused and goes on where it stopped, a
// gaze fade lands exactly on its target, life off gives the face's plain picture back, and
// breathing lifts it by whole device pixels.
import { describe, expect, it } from 'vitest';
import { CrowdLife } from '../../src/crowd/crowd-life.js';
import { FaceState } from '../../src/element/state.js';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { createLife, type LifeSettings } from '../../src/life/life.js';

const SETTINGS: LifeSettings = { blink: true, gaze: true, breathe: true, seed: 'crowd face 7' };
const FRAME = 1000 / 60;

/** Runs `life` frame by frame from `from` to `to` (page ms), stepping its state; the blinks' times. */
function run(life: CrowdLife, state: FaceState, from: number, to: number): number[] {
  const blinks: number[] = [];
  for (let t = from; t < to; t += FRAME) {
    if (life.moving && life.frame(t)) blinks.push(...life.blinks);
    state.step(t);
  }
  return blinks;
}

describe("a crowd face's life", () => {
  it('blinks when the engine says for its seed, on its own clock from setLife', () => {
    const state = new FaceState(getDefaultFace(), { joy: 1 });
    const life = new CrowdLife(state);
    life.setLife(SETTINGS, 5000); // the page's clock is at 5 s: life's starts at 0
    const seen = run(life, state, 5000, 65_000);
    const expected = createLife(SETTINGS).blinksBetween(0, 60_000 - FRAME);
    expect(expected.length).toBeGreaterThan(5);
    expect(seen).toEqual(expected);
    expect(state.getEmotion()).toEqual({ joy: 1 });
  });

  it('stops its clock while paused, takes no frames then, and goes on where it stopped', () => {
    const state = new FaceState(getDefaultFace());
    const life = new CrowdLife(state);
    life.setLife(SETTINGS, 0);
    run(life, state, 0, 10_000);
    life.setPaused(true, 10_000);
    const at = life.elapsed(10_000);
    expect(life.moving).toBe(false);
    expect(life.elapsed(70_000)).toBe(at); // a minute off screen
    life.setPaused(false, 70_000);
    expect(life.moving).toBe(true);
    expect(life.elapsed(71_000)).toBeCloseTo(at + 1000, 6);
    // The blinks after the pause are the engine's after `at`: the minute away was not lived.
    const seen = run(life, state, 70_000, 80_000);
    const expected = createLife(SETTINGS).blinksBetween(at, at + 10_000 - FRAME);
    expect(seen).toEqual(expected);
  });

  it('holds life at `at` (frozen: no frames after the first)', () => {
    const state = new FaceState(getDefaultFace());
    const life = new CrowdLife(state);
    life.setLife(SETTINGS, 0, 1234, true);
    expect(life.moving).toBe(true); // one frame for the change
    life.frame(0);
    expect(life.moving).toBe(false);
    expect(life.elapsed(99_999)).toBe(1234);
  });

  it('fades the gaze and lands exactly on it; life off and the gaze ahead give the plain picture back', () => {
    const face = getDefaultFace();
    const plain = new FaceState(face, { sadness: 0.6 });
    const state = new FaceState(face, { sadness: 0.6 });
    const life = new CrowdLife(state);
    life.lookAt(0.5, -0.25, 300, 1000);
    life.frame(1150);
    expect(life.gazeX).toBeGreaterThan(0.25);
    expect(life.gazeX).toBeLessThan(0.5);
    life.frame(1300);
    expect([life.gazeX, life.gazeY]).toEqual([0.5, -0.25]);
    expect(life.moving).toBe(false);
    state.step(1300);
    expect(Array.from(state.frame.tensions)).not.toEqual(Array.from(plain.frame.tensions)); // the eyes turned
    life.setLife(SETTINGS, 2000);
    run(life, state, 2000, 6000);
    life.setLife(false, 6000);
    life.lookAt(0, 0, 0, 6000);
    life.frame(6000);
    state.step(6000);
    const a = Array.from(state.frame.tensions),
      b = Array.from(plain.frame.tensions);
    a.forEach((v, i) => expect(v).toBeCloseTo(b[i]!, 12));
  });

  it('lifts the face by whole device pixels as it breathes', () => {
    const life = new CrowdLife(new FaceState(getDefaultFace()));
    life.setLife({ blink: false, gaze: false, breathe: true, seed: 1 }, 0);
    const lifts = new Set<number>();
    for (let t = 0; t < 10_000; t += FRAME) {
      life.frame(t);
      lifts.add(life.lift(300, 2) * 2); // a 300 px box at 2×: ±2.4 device px at most
      expect(life.lift(100, 1)).toBe(0); // a 100 px box at 1×: ±0.4 px, never a whole one
    }
    expect([...lifts].every(Number.isInteger)).toBe(true);
    expect(Math.max(...lifts)).toBe(2);
    expect(Math.min(...lifts)).toBe(-2);
  });
});
