// How a worker crowd splits its faces into bands (bandCuts): counts about equal, and a grid's
// rows never split between two canvases when a row boundary is near the even cut; and where each
// band's canvas goes (bandPlacement): the bounds of its faces, on whole device pixels.
import { describe, expect, it } from 'vitest';
import { bandCuts, bandPlacement } from '../../src/crowd/crowd-workers.js';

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
