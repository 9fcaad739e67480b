import { describe, expect, it } from 'vitest';
import { SVGPathBuilder, formatNumber, pathData } from '../../src/render/path.js';

describe('formatNumber', () => {
  it('rounds to two decimals in the shortest form', () => {
    expect(formatNumber(1.23456)).toBe('1.23');
    expect(formatNumber(1.235)).toBe('1.24');
    expect(formatNumber(0.1 + 0.2)).toBe('0.3');
    expect(formatNumber(10)).toBe('10');
    expect(formatNumber(-2.5)).toBe('-2.5');
    expect(formatNumber(0.12345, 3)).toBe('0.123');
  });
  it('writes every hundredth as String of the rounded number does, both signs, whole parts to 10^5', () => {
    const wrong: string[] = [];
    for (let i = -200_000; i <= 200_000; i += 7) {
      for (const v of [i / 100, i / 100 + 0.0049, i / 100 - 0.0051]) {
        const expected = String(Math.round(v * 100) / 100).replace(/^-0$/, '0');
        if (formatNumber(v) !== expected) wrong.push(`${v}: ${formatNumber(v)}, not ${expected}`);
      }
    }
    for (const i of [1, 5, 10, 50, 99, 101, 12_345_678])
      if (formatNumber(i / 100) !== String(i / 100)) wrong.push(String(i / 100));
    expect(wrong.slice(0, 5)).toEqual([]);
  });
  it('never writes -0', () => {
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(-0.001)).toBe('0');
    expect(formatNumber(-0.004)).toBe('0');
  });
  it('throws on non-finite numbers instead of writing NaN', () => {
    expect(() => formatNumber(NaN)).toThrow(RangeError);
    expect(() => formatNumber(Infinity)).toThrow(RangeError);
  });
  it('writes huge finite numbers as they are (no overflow while rounding)', () => {
    expect(formatNumber(1.7e308)).toBe('1.7e+308');
    expect(formatNumber(-1e20)).toBe('-100000000000000000000');
  });
});

describe('SVGPathBuilder', () => {
  it('writes canvas-like commands as SVG path data', () => {
    const d = pathData((p) => {
      p.moveTo(0, -0.0001);
      p.lineTo(10.005, 2);
      p.quadraticCurveTo(1, 2, 3, 4);
      p.bezierCurveTo(1, 2, 3, 4, 5, 6.666);
      p.closePath();
    });
    expect(d).toBe('M0 0L10.01 2Q1 2 3 4C1 2 3 4 5 6.67Z');
  });
  it('can be reset and reused', () => {
    const b = new SVGPathBuilder();
    b.moveTo(1, 1);
    b.reset().moveTo(2, 2);
    expect(b.toString()).toBe('M2 2');
  });
  it('refuses NaN coordinates', () => {
    expect(() => pathData((p) => p.moveTo(NaN, 0))).toThrow(/non-finite/);
  });
});
