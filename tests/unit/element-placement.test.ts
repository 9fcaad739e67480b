// The placement of a face's picture in its container: pure functions, no DOM.
import { describe, expect, it } from 'vitest';
import { placed, placementStyle, shownScale, type Placement } from '../../src/element/placement.js';

const bounds = { width: 400, height: 500 };
const DEFAULT_PLACEMENT = placed('showAll');
const at = (change: Partial<Placement>): Placement => ({ ...DEFAULT_PLACEMENT, ...change });

describe('placementStyle', () => {
  it("'showAll' fills the container (CSS fits the face) within the largest box, moved by x, y", () => {
    expect(placementStyle(DEFAULT_PLACEMENT, bounds)).toEqual({
      display: 'block',
      position: 'relative',
      left: '0px',
      top: '0px',
      width: '100%',
      height: '100%',
      maxWidth: '',
      maxHeight: '',
    });
    const style = placementStyle(at({ maxWidth: 200, maxHeight: Infinity, x: -3, y: 7.5 }), bounds);
    expect([style.maxWidth, style.maxHeight, style.left, style.top]).toEqual(['200px', '', '-3px', '7.5px']);
  });

  it("'noScale' draws the bounds at the scale, with no largest box", () => {
    const style = placementStyle(at({ mode: 'noScale', scale: 0.5, maxWidth: 100, maxHeight: 100 }), bounds);
    expect([style.width, style.height, style.maxWidth, style.maxHeight]).toEqual(['200px', '250px', '', '']);
  });
});

describe('shownScale', () => {
  it("is the scale given in 'noScale' mode, without measuring", () => {
    expect(
      shownScale(at({ mode: 'noScale', scale: 2 }), bounds, () => {
        throw new Error('measured');
      }),
    ).toBe(2);
  });

  it("fits the bounds into the measured box in 'showAll' mode (the smaller ratio)", () => {
    expect(shownScale(DEFAULT_PLACEMENT, bounds, () => ({ width: 200, height: 500 }))).toBe(0.5);
    expect(shownScale(DEFAULT_PLACEMENT, bounds, () => ({ width: 800, height: 500 }))).toBe(1);
  });

  it('uses the one side it has, and 1 with none', () => {
    expect(shownScale(DEFAULT_PLACEMENT, bounds, () => ({ width: 100, height: 0 }))).toBe(0.25);
    expect(shownScale(DEFAULT_PLACEMENT, bounds, () => ({ width: 0, height: 1000 }))).toBe(2);
    expect(shownScale(DEFAULT_PLACEMENT, bounds, () => ({ width: 0, height: 0 }))).toBe(1);
  });
});
