// A fill's drawing commands (the Flash Graphics API of 2009 Facedata) as SVG path elements.
// Each run of commands under one fill/line state becomes one <path>: beginFill, endFill and
// lineStyle end the current run. Fill regions use the even-odd rule, as Flash did; shapes
// drawn while a line style is set are stroked with it. lineStyle thickness 0 is Flash's
// hairline: 1 screen pixel (non-scaling stroke). The pen starts at (0,0).
import type { DrawCommand } from '../facedata/types.js';
import type { Paint } from './color.js';
import type { PathSink } from './path.js';

export interface FillShape<P extends PathSink> {
  readonly paint: Paint;
  readonly path: P;
}

/** κ for a quarter circle as one cubic. */
const KAPPA = 0.5522847498307936;

/** An axis-aligned ellipse as four cubics, starting and ending at (cx + rx, cy). */
export function writeEllipse(p: PathSink, cx: number, cy: number, rx: number, ry: number): void {
  const kx = KAPPA * rx,
    ky = KAPPA * ry;
  p.moveTo(cx + rx, cy);
  p.bezierCurveTo(cx + rx, cy + ky, cx + kx, cy + ry, cx, cy + ry);
  p.bezierCurveTo(cx - kx, cy + ry, cx - rx, cy + ky, cx - rx, cy);
  p.bezierCurveTo(cx - rx, cy - ky, cx - kx, cy - ry, cx, cy - ry);
  p.bezierCurveTo(cx + kx, cy - ry, cx + rx, cy - ky, cx + rx, cy);
  p.closePath();
}

/**
 * The shapes the commands draw, in drawing order, each path written into a new sink from `newPath` (an SVG path
 * builder, a Path2D).
 */
export function fillShapes<P extends PathSink>(commands: readonly DrawCommand[], newPath: () => P): FillShape<P>[] {
  const shapes: FillShape<P>[] = [];
  let fill: Extract<DrawCommand, { op: 'beginFill' }> | undefined;
  let line: Extract<DrawCommand, { op: 'lineStyle' }> | undefined;
  let penX = 0,
    penY = 0,
    hasCurrent = false,
    empty = true;
  let run = newPath();

  const flush = (): void => {
    if (!empty && (fill || line)) {
      // The fill and line style commands are the paint (their colour, alpha and thickness).
      shapes.push({ paint: { fill, stroke: line, evenOdd: true }, path: run });
    }
    run = newPath();
    empty = true;
    hasCurrent = false;
  };
  const start = (): void => {
    if (!hasCurrent) run.moveTo(penX, penY);
    hasCurrent = true;
    empty = false;
  };

  for (const c of commands) {
    switch (c.op) {
      case 'beginFill':
        flush();
        fill = c;
        break;
      case 'endFill':
        flush();
        fill = undefined;
        break;
      case 'lineStyle':
        flush();
        line = c;
        break;
      case 'moveTo':
        run.moveTo(c.x, c.y);
        penX = c.x;
        penY = c.y;
        hasCurrent = true;
        break;
      case 'lineTo':
        start();
        run.lineTo(c.x, c.y);
        penX = c.x;
        penY = c.y;
        break;
      case 'curveTo':
        start();
        run.quadraticCurveTo(c.controlX, c.controlY, c.anchorX, c.anchorY);
        penX = c.anchorX;
        penY = c.anchorY;
        break;
      case 'drawCircle': {
        const r = Math.abs(c.radius);
        writeEllipse(run, c.x, c.y, r, r);
        penX = c.x + r;
        penY = c.y;
        hasCurrent = true;
        empty = false;
        break;
      }
      case 'drawEllipse': {
        const rx = c.width / 2,
          ry = c.height / 2;
        writeEllipse(run, c.x + rx, c.y + ry, Math.abs(rx), Math.abs(ry));
        penX = c.x + rx + Math.abs(rx);
        penY = c.y + ry;
        hasCurrent = true;
        empty = false;
        break;
      }
      case 'drawRect':
        run.moveTo(c.x, c.y);
        run.lineTo(c.x + c.width, c.y);
        run.lineTo(c.x + c.width, c.y + c.height);
        run.lineTo(c.x, c.y + c.height);
        run.closePath();
        penX = c.x;
        penY = c.y;
        hasCurrent = true;
        empty = false;
        break;
    }
  }
  flush();
  return shapes;
}
