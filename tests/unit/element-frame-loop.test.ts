// A face's place in the shared animation loop (frame-loop.ts), over a real FaceState and fake frames: when it joins
// and leaves, what a tick does, and what a swap or a suspension does to a fade in flight.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { getDefaultFace } from '../../src/faces/default-face.js';
import { createFrameLoop } from '../../src/element/frame-loop.js';
import type { EmotionSetDetail } from '../../src/element/grimace-types.js';
import type { Parts } from '../../src/element/parts.js';
import type { Shown } from '../../src/element/shown.js';
import { FaceState } from '../../src/element/state.js';
import type { FaceView } from '../../src/render/view.js';

const face = getDefaultFace();
const [joy] = face.emotions as [string];

/** requestAnimationFrame's callbacks, run by hand. */
const pending = new Map<number, (now: number) => void>();
let handles = 0;
const frame = (now: number): void => {
  const callbacks = [...pending.values()];
  pending.clear();
  for (const cb of callbacks) cb(now);
};

beforeEach(() => {
  vi.stubGlobal('requestAnimationFrame', (cb: (now: number) => void) => (pending.set(++handles, cb), handles));
  vi.stubGlobal('cancelAnimationFrame', (h: number) => pending.delete(h));
});
/** The loops made, suspended after each test so that none stays in the shared ticker. */
const loops: { suspend(on: boolean): void }[] = [];
afterEach(() => {
  for (const loop of loops.splice(0)) loop.suspend(true);
  vi.unstubAllGlobals();
  pending.clear();
});

function setup(partsMove: () => boolean = () => false, partsLoaded = false) {
  const updates: boolean[] = [];
  const view = (): FaceView => ({ update: (_frame: unknown, fading?: boolean) => updates.push(!!fading) }) as never;
  const shown = {
    state: new FaceState(face),
    view: view(),
    label: vi.fn(),
    swap(state: FaceState, v: FaceView) {
      shown.state = state;
      shown.view = v;
    },
  };
  const parts = { any: partsLoaded, drive: partsMove, suspend: vi.fn(), destroy: vi.fn() } as unknown as Parts;
  const said: Record<string, number>[] = [];
  const emit = (_type: string, detail: unknown): unknown => said.push((detail as EmotionSetDetail).emotions);
  const loop = createFrameLoop(shown as unknown as Shown, parts, emit);
  loops.push(loop);
  return { shown, parts, loop, said, updates, view };
}

describe('the frame loop', () => {
  it('joins for a fade, updates the view each frame, says emotionset once on arrival and leaves', () => {
    const { shown, loop, said, updates } = setup();
    loop.arrive(shown.state.setEmotion({ [joy]: 1 }, 100, 0));
    expect(shown.label).toHaveBeenCalledTimes(1);
    expect(loop.animating).toBe(true);
    frame(50);
    expect(updates).toEqual([true]);
    expect(said).toEqual([]);
    frame(150);
    expect(updates).toEqual([true, false]);
    expect(said).toEqual([{ [joy]: 1 }]);
    expect(loop.animating).toBe(false);
    expect(pending.size).toBe(0); // no frame requested once out of the loop
  });

  it('shows a target set without a fade at once, out of the loop', () => {
    const { shown, loop, said, updates } = setup();
    loop.arrive(shown.state.setEmotion({ [joy]: 0.5 }, 0, 0));
    expect(loop.animating).toBe(false);
    expect(updates).toEqual([false]);
    expect(said).toEqual([{ [joy]: 0.5 }]);
  });

  it('stays out while suspended, and a fade in flight rejoins on resume', () => {
    const { shown, parts, loop, said } = setup();
    loop.suspend(true);
    expect(parts.suspend).toHaveBeenCalledWith(true);
    loop.arrive(shown.state.setEmotion({ [joy]: 1 }, 100, 0));
    loop.wake();
    expect(loop.animating).toBe(false);
    loop.suspend(false);
    expect(parts.suspend).toHaveBeenCalledWith(false);
    expect(loop.animating).toBe(true);
    frame(200);
    expect(said).toEqual([{ [joy]: 1 }]);
  });

  it('goes on fading in a new view of the same state, and arrives at once in a new state (unless quiet)', () => {
    const { shown, loop, said, view } = setup();
    loop.arrive(shown.state.setEmotion({ [joy]: 1 }, 100, 0));
    loop.swap(shown.state, view()); // a new renderer
    expect(loop.animating).toBe(true);
    expect(said).toEqual([]);
    loop.swap(new FaceState(face, { [joy]: 0.25 }), view()); // a new face
    expect(loop.animating).toBe(false);
    expect(said).toEqual([{ [joy]: 0.25 }]);
    loop.arrive(shown.state.setEmotion({ [joy]: 1 }, 100, 0));
    loop.swap(new FaceState(face), view(), true); // restart
    expect(loop.animating).toBe(false);
    expect(said).toEqual([{ [joy]: 0.25 }]);
  });

  it('stays in the loop while a loaded part moves, and a new face keeps it there', () => {
    let moves = 2;
    const { loop, updates, view } = setup(() => moves-- > 0, true);
    loop.wake();
    expect(loop.animating).toBe(true);
    frame(16);
    frame(32);
    expect(loop.animating).toBe(true);
    frame(48); // the part has stopped and nothing fades: out
    expect(loop.animating).toBe(false);
    expect(updates).toEqual([]); // no fade and no overlay: nothing to redraw
    loop.swap(new FaceState(face), view());
    expect(loop.animating).toBe(true);
  });
});
