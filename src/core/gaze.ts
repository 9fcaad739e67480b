// Gaze as channels: a direction on the page (x from −1, the page's left, to 1, its right; y from
// −1, down, to 1, up) is the FACS eye positions AU61 (eyes turn left: the face's own left, the
// viewer's right) or AU62 with |x|, and AU63 (eyes up) or AU64 with |y|. A face without them
// (a 2009 file) has no gaze. The built-in faces' actions.xml documents what the actions move.
// A point of the page is a direction by one rule (gazeTowards), for the element and the crowds.
import type { CompiledFace } from './compile.js';
import type { Face, Frame } from './types.js';

/** The gaze actions: to the page's right, left, up, down. */
export const GAZE_ACTIONS = ['AU61', 'AU62', 'AU63', 'AU64'] as const;

/** The gaze direction (x, y), each clamped to −1…1, as channel values; only the non-zero ones. */
export function gazeSet(x: number, y: number): Record<string, number> {
  const cx = x < -1 ? -1 : x > 1 ? 1 : x,
    cy = y < -1 ? -1 : y > 1 ? 1 : y;
  const out: Record<string, number> = {};
  if (cx > 0) out.AU61 = cx;
  else if (cx < 0) out.AU62 = -cx;
  if (cy > 0) out.AU63 = cy;
  else if (cy < 0) out.AU64 = -cy;
  return out;
}

/** Whether a face has gaze: all four gaze actions. */
export const hasGaze = (face: { readonly actions: readonly string[] }): boolean =>
  GAZE_ACTIONS.every((a) => face.actions.includes(a));

/** Where a face's eyes are on the page (CSS px, client coordinates), and how far its gaze reaches: one box width. */
export interface Eyes {
  readonly x: number;
  readonly y: number;
  readonly reach: number;
}

/**
 * The eyes of a face whose `bounds` (face units) are fitted, centred with proportions kept, into
 * `box` (client coordinates): on the face's middle line at height `eyeY` (NaN: the box's middle).
 */
export function eyesIn(
  bounds: { readonly x: number; readonly y: number; readonly width: number; readonly height: number },
  box: { readonly left: number; readonly top: number; readonly width: number; readonly height: number },
  eyeY: number,
): Eyes {
  const s = Math.min(box.width / bounds.width, box.height / bounds.height) || 1;
  return {
    x: box.left + box.width / 2 - (bounds.x + bounds.width / 2) * s,
    y: box.top + box.height / 2 + (Number.isNaN(eyeY) ? 0 : eyeY - (bounds.y + bounds.height / 2)) * s,
    reach: Math.max(1, box.width),
  };
}

/**
 * The direction (x to the page's right, y up, each −1…1) from the eyes to the page point
 * (px, py): each axis saturating, d / √(d² + reach²), so a point one reach away gives 0.71.
 */
export function gazeTowards(eyes: Eyes, px: number, py: number): [number, number] {
  const dx = px - eyes.x,
    dy = eyes.y - py;
  return [dx / Math.hypot(dx, eyes.reach), dy / Math.hypot(dy, eyes.reach)];
}

const eyeLines = new WeakMap<Face, number>();

/**
 * The height of the eyes in face units: the mean of the lids' nodes (what AU45 moves) as `frame` shows them, once per
 * face; NaN for a face without AU45.
 */
export function eyeLine(face: Face, frame: Frame): number {
  let y = eyeLines.get(face);
  if (y !== undefined) return y;
  const f = face as CompiledFace;
  const blink = face.channelIndex.get('AU45');
  const lids = new Set<number>();
  face.muscles.forEach((m, i) => m.influences.some((inf) => inf.channel === blink) && lids.add(i));
  const { start, muscle } = f.nodeMuscles;
  let sum = 0,
    n = 0;
  for (let node = 0; node < f.nodeCount; node++) {
    for (let k = start[node]!; k < start[node + 1]!; k++) {
      if (lids.has(muscle[k]!)) {
        sum += frame.nodes[2 * node + 1]!;
        n++;
        break;
      }
    }
  }
  y = n > 0 ? sum / n : Number.NaN;
  eyeLines.set(face, y);
  return y;
}
