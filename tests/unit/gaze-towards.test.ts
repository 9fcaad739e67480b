// A point of the page as a gaze direction (src/core/gaze.ts): where a fitted face's eyes are,
// and the saturating rule the element and both crowds share (one reach away: 0.71).
import { describe, expect, it } from 'vitest';
import { eyeLine, eyesIn, gazeTowards } from '../../src/core/gaze.js';
import { evaluateFrame } from '../../src/core/index.js';
import { faceBounds, getDefaultFace, parseFacedata } from '../../src/index.js';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

const eyes = { x: 100, y: 50, reach: 200 };

describe('gazeTowards', () => {
  it('looks right at a point to the right and left at one to the left, up at one above (y up)', () => {
    expect(gazeTowards(eyes, 300, 50)).toEqual([Math.SQRT1_2, 0].map((v) => expect.closeTo(v, 12)));
    expect(gazeTowards(eyes, -100, 50)).toEqual([-Math.SQRT1_2, 0].map((v) => expect.closeTo(v, 12)));
    expect(gazeTowards(eyes, 100, -150)).toEqual([0, Math.SQRT1_2].map((v) => expect.closeTo(v, 12)));
    expect(gazeTowards(eyes, 100, 250)[1]).toBeCloseTo(-Math.SQRT1_2, 12);
    expect(gazeTowards(eyes, 100, 50)).toEqual([0, 0]);
  });

  it('saturates: far points come near ±1 and never pass it; each axis on its own', () => {
    const [x, y] = gazeTowards(eyes, 1e6, 50 + 100);
    expect(x).toBeGreaterThan(0.9999);
    expect(x).toBeLessThanOrEqual(1);
    expect(y).toBeCloseTo(-100 / Math.hypot(100, 200), 12);
    expect(gazeTowards(eyes, -1e9, 1e9).every((v) => v >= -1 && v < -0.9999)).toBe(true); // far left, far down
  });

  it('two faces either side of one point look opposite ways', () => {
    const left = gazeTowards({ x: 50, y: 60, reach: 100 }, 150, 60);
    const right = gazeTowards({ x: 250, y: 60, reach: 100 }, 150, 60);
    expect(left[0]).toBeGreaterThan(0);
    expect(right[0]).toBeCloseTo(-left[0], 12);
  });
});

describe('eyesIn', () => {
  const bounds = { x: -50, y: -60, width: 100, height: 120 };
  it("puts the eyes on the fitted face's middle line at the eye height, the reach one box wide", () => {
    // 200×120 box: the face fits at scale 1, centred.
    expect(eyesIn(bounds, { left: 10, top: 20, width: 200, height: 120 }, -10)).toEqual({ x: 110, y: 70, reach: 200 });
    // 100×240: scale 1, centred vertically; a face drawn off-centre in its bounds moves its eyes.
    expect(eyesIn({ ...bounds, x: -40 }, { left: 0, top: 0, width: 100, height: 240 }, 0)).toEqual({
      x: 40,
      y: 120,
      reach: 100,
    });
    // Scale 2.
    expect(eyesIn(bounds, { left: 0, top: 0, width: 200, height: 240 }, -30)).toEqual({ x: 100, y: 60, reach: 200 });
  });

  it("without an eye height, the box's middle; an empty box has reach 1", () => {
    expect(eyesIn(bounds, { left: 0, top: 0, width: 100, height: 120 }, Number.NaN)).toEqual({
      x: 50,
      y: 60,
      reach: 100,
    });
    expect(eyesIn(bounds, { left: 5, top: 5, width: 0, height: 0 }, 0).reach).toBe(1);
  });
});

describe('eyeLine', () => {
  it("is the lids' height on the built-in face (in the middle third of its bounds), NaN for a face without AU45", () => {
    const face = getDefaultFace();
    const y = eyeLine(face, evaluateFrame(face, {}));
    const b = faceBounds(face);
    expect(y).toBeGreaterThan(b.y + b.height / 3);
    expect(y).toBeLessThan(b.y + (2 * b.height) / 3);
    const minimal = parseFacedata([readFileSync(join(import.meta.dirname, '../fixtures/minimal.xml'), 'utf8')]);
    expect(eyeLine(minimal, evaluateFrame(minimal, {}))).toBeNaN();
  });
});
