// FaceState's overlay (overlay.ts: gaze and life): channel values on top of the target, at once, not part
// of getEmotion(), added to a fade as a difference of tensions.
import { GCProfiler } from 'node:v8';
import { describe, expect, it } from 'vitest';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { evaluate, evaluateFrame, toGeometry } from '../../src/core/evaluate.js';
import { FaceState } from '../../src/element/state.js';
import { Overlay } from '../../src/element/overlay.js';

const face = getDefaultFace();
const joy = { joy: 0.75 };
const tensionsOf = (set: Record<string, number>): Float64Array => evaluateFrame(face, set).tensions;
/** The muscles a channel pulls (both sides' indices). */
function pulled(channel: string): number[] {
  const c = face.channelIndex.get(channel)!;
  const m = face.muscles.length;
  return face.muscles.flatMap((mu, i) => (mu.influences.some((f) => f.channel === c) ? [i, m + i] : []));
}

describe('FaceState overlay', () => {
  it('closes the lids in a blink during joy and keeps the smile; getEmotion() does not see it', () => {
    const s = new FaceState(face, joy);
    const o = new Overlay(s);
    const blink = o.channel('AU45');
    expect(blink).toBeGreaterThanOrEqual(0);
    o.set(blink, 1);
    expect(s.step(0)).toBe('overlay');
    expect(s.step(16)).toBeUndefined(); // nothing changed since
    expect(s.getEmotion()).toEqual(joy);
    const want = tensionsOf({ ...joy, AU45: 1 });
    for (let i = 0; i < want.length; i++) expect(s.frame.tensions[i]).toBeCloseTo(want[i]!, 12);
    // The smile's muscles are joy's alone; the lids' are the blink's.
    const smile = tensionsOf(joy);
    const lids = new Set(pulled('AU45'));
    const mouth = pulled('joy').filter((i) => !lids.has(i));
    expect(mouth.length).toBeGreaterThan(0);
    for (const i of mouth) expect(s.frame.tensions[i]).toBeCloseTo(smile[i]!, 12);
    expect([...lids].some((i) => Math.abs(s.frame.tensions[i]! - smile[i]!) > 0.05)).toBe(true);
  });

  it('shows exactly the target again once cleared', () => {
    const s = new FaceState(face, joy);
    const o = new Overlay(s);
    o.set(o.channel('AU45'), 0.6);
    s.step(0);
    expect(toGeometry(face, s.frame)).not.toEqual(evaluate(face, joy));
    o.clear();
    expect(s.step(10)).toBe('overlay');
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, joy));
    s.setEmotion({ sadness: 0.5 }, 0, 20); // a new target, with the overlay buffers in place
    expect(toGeometry(face, s.frame)).toEqual(evaluate(face, { sadness: 0.5 }));
  });

  it('adds its effect to a fade: the fading tensions plus tensions(target + overlay) − tensions(target)', () => {
    const lit = new FaceState(face, { sadness: 1 });
    const plain = new FaceState(face, { sadness: 1 });
    const o = new Overlay(lit);
    o.set(o.channel('AU45'), 1);
    lit.setEmotion(joy, 1000, 0);
    plain.setEmotion(joy, 1000, 0);
    expect(lit.step(500)).toBe('fading');
    plain.step(500);
    const delta = tensionsOf({ ...joy, AU45: 1 }).map((t, i) => t - tensionsOf(joy)[i]!);
    for (let i = 0; i < delta.length; i++)
      expect(lit.frame.tensions[i]).toBeCloseTo(plain.frame.tensions[i]! + delta[i]!, 12);
    expect(lit.step(1000)).toBe('arrived');
    for (let i = 0; i < delta.length; i++)
      expect(lit.frame.tensions[i]).toBeCloseTo(tensionsOf({ ...joy, AU45: 1 })[i]!, 12);
    expect(lit.getEmotion()).toEqual(joy);
  });

  it('closes the lids fully at any exaggeration, the expression still at its own', () => {
    const s = new FaceState(face, joy, 0.5);
    const o = new Overlay(s);
    o.set(o.channel('AU45'), 1);
    s.step(0);
    const want = tensionsOf({ joy: 0.375, AU45: 1 });
    const lid = pulled('AU45')[0]!;
    expect(s.frame.tensions[lid]).toBeCloseTo(want[lid]!, 12);
  });

  it('ignores a channel the face lacks, and clamps values to 0…1', () => {
    const s = new FaceState(face, joy);
    const o = new Overlay(s);
    s.step(0); // the overlay's first compose: nothing set yet
    expect(o.channel('AU99')).toBe(-1);
    o.set(-1, 1);
    expect(s.step(0)).toBeUndefined();
    const blink = o.channel('AU45');
    o.set(blink, 7);
    expect(o.get(blink)).toBe(1);
    o.set(blink, Number.NaN);
    expect(o.get(blink)).toBe(0);
  });

  it('changes the overlay every frame allocating no more than a fade frame does', () => {
    const collections = (frame: (i: number) => void): number => {
      for (let i = 0; i < 2000; i++) frame(i); // warm up the JIT
      const profiler = new GCProfiler();
      profiler.start();
      for (let i = 0; i < 50_000; i++) frame(i);
      return profiler.stop().statistics.length;
    };
    const fading = new FaceState(face, joy);
    fading.setEmotion({ sadness: 1 }, 60_000, 0);
    const fade = collections((i) => void fading.step(i % 50_000)); // times inside the 60 s fade: it never arrives
    const s = new FaceState(face, joy);
    const o = new Overlay(s);
    const blink = o.channel('AU45');
    const overlay = collections((i) => {
      o.set(blink, (i % 97) / 97);
      s.step(i);
    });
    // A frame's arrays (2 × 80 muscles of doubles) made anew each time would be 50,000 × 1.3 KB: dozens of collections.
    expect(overlay).toBeLessThanOrEqual(fade + 2);
  });
});
