// How a worker crowd splits its faces into bands (bandCuts): counts about equal, and a grid's
// rows never split between two canvases when a row boundary is near the even cut; and where each
// band's canvas goes (bandPlacement): the bounds of its faces, on whole device pixels; a band's
// canvas and its faces' boxes in CSS pixels (bandRect, boxInBand); each worker's cache budget; a
// crowd's counts from its bands' (bandStats); and the registry of its faces.
import { describe, expect, it } from 'vitest';
import { bandStats } from '../../src/crowd/crowd-band-set.js';
import { faceRegistry } from '../../src/crowd/crowd-registry.js';
import { bandCuts, bandPlacement, bandRect, boxInBand, workerCacheBytes } from '../../src/crowd/crowd-placement.js';

/** The y of each face of a grid of `count` faces in rows of `columns`, sorted as the crowd sorts them. */
const grid = (count: number, columns: number, h = 100): number[] =>
  Array.from({ length: count }, (_, i) => Math.floor(i / columns) * h);

describe('bandCuts', () => {
  it('cuts a grid at row boundaries, in bands of about equal counts', () => {
    expect(bandCuts(grid(100, 13), 2)).toEqual([0, 52, 100]); // rows of 13: the cut moves from 50 to 52
    expect(bandCuts(grid(100, 10), 2)).toEqual([0, 50, 100]);
    expect(bandCuts(grid(100, 10), 3)).toEqual([0, 30, 70, 100]); // 33 and 67 move to the nearest row starts
    expect(bandCuts(grid(6, 3), 2)).toEqual([0, 3, 6]);
  });

  it('cuts evenly when no row boundary is near (one row), and never leaves a band out of order', () => {
    expect(bandCuts(grid(10, 10), 2)).toEqual([0, 5, 10]);
    expect(bandCuts([], 2)).toEqual([0, 0, 0]);
    expect(bandCuts(grid(1, 1), 3)).toEqual([0, 0, 1, 1]);
    for (const n of [1, 2, 3, 5, 8]) {
      const cuts = bandCuts(grid(37, 4), n);
      expect(cuts).toHaveLength(n + 1);
      expect(cuts[0]).toBe(0);
      expect(cuts[n]).toBe(37);
      for (let k = 1; k <= n; k++) expect(cuts[k]).toBeGreaterThanOrEqual(cuts[k - 1]!);
    }
  });
});

describe('bandPlacement', () => {
  const face = (x: number, y: number, size = 50): { box: { x: number; y: number; width: number; height: number } } => ({
    box: { x, y, width: size, height: size },
  });

  it('gives each band the bounds of its faces, sorted top to bottom, on whole device pixels', () => {
    // given out of order: two rows of two
    const faces = [face(60, 60), face(0, 0), face(60, 0), face(0, 60)];
    const [top, bottom] = bandPlacement(faces, 2, 1);
    expect(top!.own).toEqual([faces[1], faces[2]]);
    expect(bottom!.own).toEqual([faces[3], faces[0]]);
    expect(top).toMatchObject({ px0: 0, py0: 0, width: 110, height: 50 });
    expect(bottom).toMatchObject({ px0: 0, py0: 60, width: 110, height: 50 });
    // at ratio 1.5, a face from 10.5 to 30.5 px covers device pixels 15.75 to 45.75: rows 15 to 45
    const [only] = bandPlacement([face(0.5, 10.5, 20)], 1, 1.5);
    expect(only).toMatchObject({ px0: 0, py0: 15, width: 31, height: 31 });
  });

  it('gives a band without faces one device pixel at the origin', () => {
    // one face in three bands: bandCuts gives it to the middle one
    const [a, b, c] = bandPlacement([face(10, 10)], 3, 2);
    expect(a).toMatchObject({ own: [], px0: 0, py0: 0, width: 1, height: 1 });
    expect(b).toMatchObject({ px0: 20, py0: 20, width: 100, height: 100 });
    expect(b!.own).toHaveLength(1);
    expect(c).toMatchObject({ own: [], px0: 0, py0: 0, width: 1, height: 1 });
  });
});

describe('bandRect and boxInBand', () => {
  it("give a band's canvas and its faces' boxes in CSS pixels, from the band's device pixels", () => {
    // at ratio 1.5, a face from 10.5 to 30.5 px: its band starts at device pixel 15, CSS pixel 10
    const box = { x: 0.5, y: 10.5, width: 20, height: 20 };
    const [place] = bandPlacement([{ box }], 1, 1.5);
    expect(bandRect(place!, 1.5)).toEqual({ x: 0, y: 10, width: 31 / 1.5, height: 31 / 1.5 });
    expect(boxInBand(box, place!, 1.5)).toEqual({ x: 0.5, y: 0.5, width: 20, height: 20 });
    // a band lower down: the face's box is measured from the band's corner, its size kept
    const lower = { x: 60, y: 130, width: 50, height: 40 };
    const [, band] = bandPlacement([{ box: { x: 0, y: 0, width: 50, height: 40 } }, { box: lower }], 2, 2);
    expect(band).toMatchObject({ px0: 120, py0: 260 });
    expect(bandRect(band!, 2)).toEqual({ x: 60, y: 130, width: 50, height: 40 });
    expect(boxInBand(lower, band!, 2)).toEqual({ x: 0, y: 0, width: 50, height: 40 });
  });
});

describe('workerCacheBytes', () => {
  it("splits the crowd's frame cache budget between its workers, in whole bytes; none stays none", () => {
    expect(workerCacheBytes(64_000_000, 2)).toBe(32_000_000);
    expect(workerCacheBytes(100, 3)).toBe(33);
    expect(workerCacheBytes(false, 4)).toBe(false);
  });
});

describe('bandStats', () => {
  const band = (frames: number, cached: number, drawn: number, faces: number) => ({
    frames,
    cached,
    drawn,
    members: Array.from({ length: faces }),
  });

  it('counts the frames of the band with faces that repainted least, and sums what all bands drew', () => {
    const stats = bandStats([band(12, 30, 5, 2), band(7, 10, 4, 3), band(1, 0, 0, 0)]);
    expect(stats.frames).toBe(7); // the empty band's one repaint does not count
    expect(stats).toMatchObject({ cached: 40, drawn: 9 });
    expect(stats.bands).toEqual([
      { frames: 12, cached: 30, drawn: 5 },
      { frames: 7, cached: 10, drawn: 4 },
      { frames: 1, cached: 0, drawn: 0 },
    ]);
  });

  it('counts no frames while no band has faces', () => {
    expect(bandStats([band(3, 0, 0, 0), band(2, 0, 0, 0)])).toMatchObject({ frames: 0, cached: 0, drawn: 0 });
  });
});

describe('faceRegistry', () => {
  it('keeps faces in the order added and by id; a face that has left is not found, and leaves once', () => {
    const faces = faceRegistry<{ id: number }>();
    const [a, b, c] = [{ id: faces.nextId() }, { id: faces.nextId() }, { id: faces.nextId() }];
    expect([a.id, b.id, c.id]).toEqual([1, 2, 3]);
    for (const f of [b, a, c]) faces.add(f);
    expect(faces.list).toEqual([b, a, c]);
    expect(faces.get(1)).toBe(a);
    expect(faces.remove(a)).toBe(true);
    expect(faces.remove(a)).toBe(false);
    expect(faces.get(1)).toBeUndefined();
    expect(faces.list).toEqual([b, c]);
    faces.clear();
    expect(faces.list).toEqual([]);
    expect(faces.get(2)).toBeUndefined();
    expect(faces.nextId()).toBe(4); // ids are never given twice
  });
});
