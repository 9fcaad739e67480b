// One path-writing interface for every renderer (as in d3-path): geometry code writes to a
// PathSink and never knows whether it feeds an SVG `d` string or a canvas context.

/** The canvas-like subset of path commands the renderers use. */
export interface PathSink {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  quadraticCurveTo(cx: number, cy: number, x: number, y: number): void;
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void;
  closePath(): void;
}

/**
 * A number as SVG writes it: rounded to `decimals` places (0–6), shortest form, never "-0".
 * A non-finite number is a bug upstream (the core keeps geometry finite), so it throws a
 * RangeError instead of reaching the output as "NaN" or being silently replaced.
 *
 * This runs for every coordinate of every frame, so the usual case is written with integers
 * only: round to n = v·10^decimals, then print n's whole and fractional parts. Printing small
 * integers is cheap in JS engines; printing a double (String(1.23)) is not — it was the top
 * self-time function of the live renderer's CPU profile. Same text as String(round(v)).
 */
export function formatNumber(v: number, decimals = 2): string {
  if (!Number.isFinite(v)) throw new RangeError(`grimace-face: cannot write the non-finite number ${v} into SVG`);
  // Beyond 1e15 there are no decimals left to round (and v·100 could overflow).
  if (v >= 1e15 || v <= -1e15) return String(v);
  const k = decimals === 2 ? 100 : 10 ** decimals;
  const n = Math.round(v * k);
  if (n === 0) return '0'; // also catches -0
  if (n <= -2147483648 || n >= 2147483648 || decimals > 6) return String(n / k);
  const a = n < 0 ? -n : n;
  const whole = Math.floor(a / k);
  let frac = a - whole * k;
  const sign = n < 0 ? '-' : '';
  // Two decimals (every coordinate): the fraction's text from a table.
  if (k === 100) return sign + whole + HUNDREDTHS[frac];
  if (frac === 0) return sign + whole;
  let digits = decimals;
  while (frac % 10 === 0) {
    frac /= 10;
    digits--;
  }
  const f = '' + frac;
  return sign + whole + (f.length < digits ? ZEROS[digits - f.length] : '.') + f;
}

/** The decimal point and the zeros between it and the first non-zero digit: ZEROS[2] = '.00'. */
const ZEROS = ['.', '.0', '.00', '.000', '.0000', '.00000'];

/** Hundredths as written after the whole part: '' for 0, '.05', '.1', '.25' (by the general case, at 3 places). */
const HUNDREDTHS = Array.from({ length: 100 }, (_, i) => formatNumber(i / 100, 3).slice(1));

/** A PathSink writing SVG path data (`M0 0L10 0Q…C…Z`), coordinates rounded to 2 decimals. */
export class SVGPathBuilder implements PathSink {
  private d = '';

  moveTo(x: number, y: number): void {
    this.d += 'M' + formatNumber(x) + ' ' + formatNumber(y);
  }

  lineTo(x: number, y: number): void {
    this.d += 'L' + formatNumber(x) + ' ' + formatNumber(y);
  }

  quadraticCurveTo(cx: number, cy: number, x: number, y: number): void {
    this.d += 'Q' + formatNumber(cx) + ' ' + formatNumber(cy) + ' ' + formatNumber(x) + ' ' + formatNumber(y);
  }

  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.d +=
      'C' +
      formatNumber(c1x) +
      ' ' +
      formatNumber(c1y) +
      ' ' +
      formatNumber(c2x) +
      ' ' +
      formatNumber(c2y) +
      ' ' +
      formatNumber(x) +
      ' ' +
      formatNumber(y);
  }

  closePath(): void {
    this.d += 'Z';
  }

  /** The path data written so far. */
  toString(): string {
    return this.d;
  }

  /** Empties the builder for reuse. */
  reset(): this {
    this.d = '';
    return this;
  }
}

/** Path data from a drawing function: `pathData((p) => { p.moveTo(0, 0); … })`. */
export function pathData(draw: (sink: PathSink) => void): string {
  const b = new SVGPathBuilder();
  draw(b);
  return b.toString();
}
