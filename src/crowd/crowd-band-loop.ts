// A worker crowd's frames on the page's thread, in the shared ticker: the bands placed again
// when faces came, left or moved, or the pixel ratio changed; the faces of page bands stepped
// and their bands painted (workers step and paint their own).
import { sharedTicker, type TickerClient } from '../element/ticker.js';
import { blinked, spoken } from './crowd-face.js';
import { REPAINT, type StepEvents, stepFace } from './crowd-loop.js';
import type { Member } from './crowd-bands.js';
import type { BandSet } from './crowd-band-set.js';
import { arrived } from './crowd-member.js';

export interface BandLoop {
  /** Something changed: `layout` when faces came, left, moved or changed colours. */
  wake(layout?: boolean): void;
  /** A page band's face changed: its band is painted in the next frame. */
  changed(member: Member): void;
  destroy(): void;
}

const events: StepEvents<Member> = {
  blinked: (m, times) => blinked(m.api, times),
  spoken: (m, seq) => spoken(m.api, seq),
  arrived,
};

/** The frame loop of `bands` over the crowd's `faces`, at the device pixel ratio `ratio()` reads. */
export function bandLoop(bands: BandSet, faces: () => readonly Member[], ratio: () => number): BandLoop {
  /** Faces of page bands whose frames changed since those bands last painted. */
  const pending = new Set<Member>();
  let placed = false,
    destroyed = false;
  let shownRatio = 0;
  const client: TickerClient = {
    tick: (now) => {
      if (destroyed) return false;
      if (!placed || ratio() !== shownRatio) {
        placed = true;
        shownRatio = ratio();
        bands.place(faces(), shownRatio, performance.now());
      }
      // The page steps only the faces it draws; workers run their own. (A copy: an event's
      // listener may add or remove faces.)
      for (const m of [...faces()])
        if (m.band?.inWorker === false && stepFace(m, now, shownRatio, events) & REPAINT) pending.add(m);
      bands.paint(pending);
      pending.clear();
      // On while the page has fades to step, or faces to place (a listener may have started either).
      return !placed || faces().some((m) => m.band?.inWorker === false && (m.state.isFading || m.life.moving));
    },
  };
  const loop: BandLoop = {
    wake(layout = false) {
      if (layout) placed = false;
      if (!destroyed) sharedTicker().add(client);
    },
    changed(member) {
      pending.add(member);
      loop.wake();
    },
    destroy() {
      destroyed = true;
      sharedTicker().remove(client);
    },
  };
  return loop;
}
