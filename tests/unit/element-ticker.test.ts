import { describe, expect, it } from 'vitest';
import { createTicker, type TickerClient } from '../../src/element/ticker.js';
import { easeOut, TensionFade } from '../../src/element/fade.js';

function fakeFrames() {
  const pending = new Map<number, (now: number) => void>();
  let next = 1;
  return {
    request: (cb: (now: number) => void) => (pending.set(next, cb), next++),
    cancel: (h: number) => void pending.delete(h),
    get count() {
      return pending.size;
    },
    run(now: number) {
      const cbs = [...pending.values()];
      pending.clear();
      for (const cb of cbs) cb(now);
    },
  };
}

describe('ticker', () => {
  it('runs one frame loop for all clients and stops when none is left', () => {
    const frames = fakeFrames();
    const ticker = createTicker(frames.request, frames.cancel);
    const seen: string[] = [];
    const client = (name: string, frames: number): TickerClient => ({
      tick: (now) => (seen.push(`${name}@${now}`), --frames > 0),
    });
    const a = client('a', 2);
    const b = client('b', 1);
    ticker.add(a);
    ticker.add(b);
    expect(frames.count).toBe(1); // one requestAnimationFrame, not one per face
    frames.run(16);
    expect(seen).toEqual(['a@16', 'b@16']);
    expect([ticker.has(a), ticker.has(b)]).toEqual([true, false]);
    expect(frames.count).toBe(1);
    frames.run(32);
    expect(seen).toEqual(['a@16', 'b@16', 'a@32']);
    expect(ticker.has(a)).toBe(false);
    expect(frames.count).toBe(0);
  });
  it('requests one frame per frame when a client leaves and another joins during the loop', () => {
    const frames = fakeFrames();
    const ticker = createTicker(frames.request, frames.cancel);
    const b: TickerClient = { tick: () => true };
    // a arrives and, from its "arrived" event, starts b: still one loop, with b in it.
    const a: TickerClient = { tick: () => (ticker.add(b), false) };
    ticker.add(a);
    frames.run(16);
    expect(frames.count).toBe(1);
    expect(ticker.has(b)).toBe(true);
    // the last client leaves and another joins within one loop: still exactly one request.
    const c: TickerClient = { tick: () => true };
    const d: TickerClient = { tick: () => (ticker.remove(b), ticker.remove(d), ticker.add(c), true) };
    ticker.add(d);
    frames.run(32);
    expect(frames.count).toBe(1);
    expect([ticker.has(b), ticker.has(d), ticker.has(c)]).toEqual([false, false, true]);
  });
  it('cancels the frame when the last client is removed', () => {
    const frames = fakeFrames();
    const ticker = createTicker(frames.request, frames.cancel);
    const c: TickerClient = { tick: () => true };
    ticker.add(c);
    ticker.add(c);
    expect(frames.count).toBe(1);
    ticker.remove(c);
    expect(frames.count).toBe(0);
    expect(ticker.has(c)).toBe(false);
  });
  it('keeps the others going when one client throws', () => {
    const frames = fakeFrames();
    const errors: unknown[] = [];
    const ticker = createTicker(frames.request, frames.cancel, (e) => errors.push(e));
    let ticks = 0;
    const bad: TickerClient = {
      tick: () => {
        throw new Error('boom');
      },
    };
    const good: TickerClient = { tick: () => (ticks++, true) };
    ticker.add(bad);
    ticker.add(good);
    frames.run(1);
    frames.run(2);
    expect(errors).toHaveLength(1);
    expect(ticks).toBe(2);
    expect([ticker.has(bad), ticker.has(good)]).toEqual([false, true]);
  });
});

describe('fade', () => {
  it('eases out: y = 1 − (1 − x)²', () => {
    expect(easeOut(0)).toBe(0);
    expect(easeOut(1)).toBe(1);
    expect(easeOut(0.5)).toBe(0.75);
    expect(easeOut(0.25)).toBe(1 - 0.75 * 0.75);
  });
  it('interpolates tensions and ends exactly at the target', () => {
    const f = new TensionFade(2);
    const to = new Float64Array([0.1 + 0.2, 1 / 3]);
    f.begin([1, 0], to, 100, 1000);
    const out = new Float64Array(2);
    expect(f.step(50, out)).toBe(false); // before the start: still at `from`
    expect([...out]).toEqual([1, 0]);
    expect(f.step(600, out)).toBe(false);
    expect(out[0]).toBeCloseTo(1 + (to[0]! - 1) * 0.75, 15);
    expect(out[1]).toBeCloseTo((1 / 3) * 0.75, 15);
    expect(f.step(1100, out)).toBe(true);
    expect(out).toEqual(to); // exactly, not approximately
  });
});
