// A small plot of a mapping's curve y(t) over t ∈ [0, 1], as an SVG element. The y range
// covers the curve and 0 (the baseline is drawn), so a mapping to 0 is a flat line on it.
import type { MappingDef } from '../../src/index.js';
import { evaluateMapping } from '../../src/tools.js';
import { num, s } from './dom.js';

/** The curve's points, t from 0 to 1 in `n` steps. */
export function mappingSamples(m: MappingDef, n = 32): [number, number][] {
  return Array.from({ length: n + 1 }, (_, i) => [i / n, evaluateMapping(m, i / n)]);
}

/** An SVG plot, `width` × `height` px; `axes` labels the y range. */
export function mappingPlot(m: MappingDef, { width = 48, height = 24, axes = false } = {}): SVGSVGElement {
  const pts = mappingSamples(m, axes ? 64 : 24);
  let lo = Math.min(0, ...pts.map((p) => p[1])),
    hi = Math.max(0, ...pts.map((p) => p[1]));
  if (hi - lo < 1e-9) {
    hi += 0.5;
    lo -= 0.5;
  }
  const pad = axes ? 14 : 2;
  const x = (t: number): number => pad + t * (width - pad - 2);
  const y = (v: number): number => 2 + (1 - (v - lo) / (hi - lo)) * (height - 4 - (axes ? 10 : 0));
  const svg = s('svg', {
    class: 'plot',
    width,
    height,
    viewBox: `0 0 ${width} ${height}`,
    role: 'img',
    'aria-label': `y(t) from ${num(pts[0]![1])} at 0 to ${num(pts[pts.length - 1]![1])} at 1`,
  });
  svg.append(s('line', { class: 'zero', x1: x(0), x2: x(1), y1: y(0), y2: y(0) }));
  svg.append(
    s('polyline', { class: 'curve', points: pts.map(([t, v]) => `${x(t).toFixed(1)},${y(v).toFixed(1)}`).join(' ') }),
  );
  if (axes) {
    const text = (tx: number, ty: number, str: string, anchor = 'start') => {
      const el = s('text', { x: tx, y: ty, 'text-anchor': anchor });
      el.textContent = str;
      return el;
    };
    svg.append(
      text(pad - 2, y(hi) + 4, num(hi), 'end'),
      text(pad - 2, y(lo), num(lo), 'end'),
      text(x(0), height - 1, '0'),
      text(x(1), height - 1, 't = 1', 'end'),
    );
  }
  return svg;
}
