// Small faces: every renderer asks one rule (src/render/plan-size.ts) how wide to draw a
// segment at the size it is shown, so lines never get thinner than LINE_FLOOR device pixels.
import { describe, expect, it } from 'vitest';
import { compileFace, getDefaultFace, readFacedata } from '../../src/index.js';
import { faceBounds, renderSVG } from '../../src/render/index.js';
import { LINE_FLOOR, boostedPaint, lineBoost, lineFloor } from '../../src/render/plan-size.js';
import { SMALL_FACE } from '../../src/render/plan.js';
import type { Paint } from '../../src/render/color.js';

const face = getDefaultFace();
const b = faceBounds(face);

/** Each segment path's paint attributes, by segment id (the half drawn with the segment's own path). */
function segmentPaints(svg: string): Map<string, Record<string, string>> {
  const out = new Map<string, Record<string, string>>();
  for (const m of svg.matchAll(/<path((?:\s+[\w:-]+="[^"]*")*)\s*\/?>/g)) {
    const attrs: Record<string, string> = {};
    for (const a of m[1]!.matchAll(/([\w:-]+)="([^"]*)"/g)) attrs[a[1]!] = a[2]!;
    if (attrs['data-segment'] && !attrs['data-half'] && !out.has(attrs['data-segment']))
      out.set(attrs['data-segment'], attrs);
  }
  return out;
}

describe('the size rule', () => {
  const seg = (id: string) => face.segments.findIndex((s) => s.id === id);
  const k32 = 32 / b.width; // device pixels per face unit at 32 px

  it('widens the head, the brows and the ears to the floor at 32 px, and nothing at 1000 px', () => {
    for (const id of ['head_crown', 'brow_line', 'ear_rim']) {
      const s = face.segments[seg(id)]!,
        w = s.brush ? s.brush.maxWidth : s.width;
      expect(w + lineBoost(face, seg(id), k32), id).toBeCloseTo(LINE_FLOOR / k32, 9);
      expect(lineBoost(face, seg(id), 1000 / b.width), id).toBe(0);
    }
  });

  it('brings the floor in gradually below SMALL_FACE px, whole from 96 px down, so a resized face never jumps', () => {
    expect(lineFloor(SMALL_FACE)).toBe(0);
    expect(lineFloor(1000)).toBe(0);
    expect(lineFloor(96)).toBe(LINE_FLOOR);
    expect(lineFloor(24)).toBe(LINE_FLOOR);
    for (let px = 90; px < 170; px++) expect(Math.abs(lineFloor(px + 1) - lineFloor(px))).toBeLessThan(0.02);
  });

  it('leaves the eyes, the mouth, the nose and the wrinkles as they are, so nothing fills in, blots or smudges', () => {
    for (const id of [
      'nose_side',
      'nose_tip',
      'lid_upper',
      'lid_lower',
      'lip_upper',
      'lip_lower',
      'lip_lower_edge',
      'wr_forehead_1',
      'wr_glabella',
      'wr_crowsfeet_2',
    ]) {
      expect(lineBoost(face, seg(id), k32), id).toBe(0);
    }
  });

  // At 32 px disgust and anger are both lowered brows over teeth (on the second face they were
  // swapped in a blind check): disgust's folds and nose wrinkles are marked to stay drawn.
  it("draws the wrinkles marked keepsmall (disgust's nasolabial folds and nose wrinkles) at the floor at 32 px, and as defined at 1000 px", () => {
    const marked = face.segments.filter((s) => s.keepSmall).map((s) => s.id);
    expect(marked.sort()).toEqual(['wr_nasolabial', 'wr_nose_1', 'wr_nose_2']);
    for (const id of marked) {
      const s = face.segments[seg(id)]!;
      expect(s.brush!.maxWidth + lineBoost(face, seg(id), k32), id).toBeCloseTo(LINE_FLOOR / k32, 9);
      expect(lineBoost(face, seg(id), 1000 / b.width), id).toBe(0);
    }
  });

  it('follows the mark, not the segment: a face without it leaves those wrinkles too, one with it on another wrinkle widens that one', () => {
    const xml = (id: string): string =>
      `<facedata><musclegroup id="w" color="0x000000" width="1" alpha="1" visible="false"><muscle id="m"><spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline></muscle></musclegroup>` +
      `<feature stroked="true" mirrored="true"><segment id="head" color="0x000000" width="2" alpha="1"><spline type="line"><point x="-100" y="0"/><point x="-100" y="100"/></spline></segment>` +
      ['a', 'b']
        .map(
          (s) =>
            `<segment id="${s}" color="0x000000" width="1" alpha="1"><spline type="line"><point x="-10" y="0"/><point x="-20" y="5"/></spline>` +
            `<alphamapping group="w" sourcemuscle="m"${s === id ? ' keepsmall="true"' : ''}><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></alphamapping></segment>`,
        )
        .join('') +
      `</feature></facedata>`;
    for (const id of ['a', 'b']) {
      const f = compileFace(readFacedata([xml(id)])),
        k = 32 / faceBounds(f).width;
      const boosted = f.segments.map((s, i) => [s.id, lineBoost(f, i, k) > 0]);
      expect(boosted, id).toEqual([
        ['head', true],
        ['a', id === 'a'],
        ['b', id === 'b'],
      ]);
    }
  });

  it('gives a line a wider stroke and a brush a stroke of its own colour', () => {
    const color = { rgb: 0x3b2a20 };
    const line: Paint = { stroke: { color, alpha: 1, thickness: 1 } };
    expect(boostedPaint(line, 2).stroke!.thickness).toBe(3);
    const brush: Paint = { fill: { color, alpha: 0.8 } };
    expect(boostedPaint(brush, 2)).toEqual({ fill: brush.fill, stroke: { color, alpha: 0.8, thickness: 2 } });
    expect(boostedPaint(brush, 0)).toBe(brush);
  });
});

describe('renderSVG at a size (pixelWidth)', () => {
  const set = { surprise: 0.75, disgust: 0.75 };

  it('draws a large face as defined', () => {
    expect(renderSVG(face, set, { idPrefix: 'a', pixelWidth: 2000 })).toBe(renderSVG(face, set, { idPrefix: 'a' }));
  });

  it('draws no line of a 32 px face thinner than the rule says: lines widened, brushes stroked', () => {
    const k = 32 / b.width;
    const plain = segmentPaints(renderSVG(face, set, { idPrefix: 'a' }));
    const small = segmentPaints(renderSVG(face, set, { idPrefix: 'a', pixelWidth: 32 }));
    expect([...small.keys()]).toEqual([...plain.keys()]);
    let widened = 0,
      stroked = 0;
    face.segments.forEach((s, i) => {
      const p = small.get(s.id),
        q = plain.get(s.id);
      if (!p || !q) return; // not drawn in this expression
      const boost = lineBoost(face, i, k);
      if (s.brush) {
        expect(Number(p['stroke-width'] ?? 0), s.id).toBeCloseTo(boost, 1);
        if (boost > 0) {
          stroked++;
          expect(p.stroke, s.id).toBe(p.fill);
        }
      } else {
        expect(Number(p['stroke-width']), s.id).toBeCloseTo(Number(q['stroke-width']) + boost, 1);
        if (boost > 0) widened++;
      }
    });
    expect(widened + stroked).toBeGreaterThanOrEqual(4);
  });

  it('refuses a pixel width that is not a positive number', () => {
    expect(() => renderSVG(face, set, { pixelWidth: -3 })).toThrow(/pixelWidth/);
    expect(() => renderSVG(face, set, { pixelWidth: '64px' as unknown as number })).toThrow(/pixelWidth/);
  });
});
