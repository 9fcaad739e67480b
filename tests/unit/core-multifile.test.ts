// parseFacedata + evaluate across files: refs that cross files are one node, and muscles
// declared in a later file move what an earlier file drew.
import { describe, expect, it } from 'vitest';
import { evaluate, parseFacedata } from '../../src/index.js';

const muscles = `<facedata>
  <musclegroup id="eye" color="0xCC0000" width="1" alpha="1" visible="false">
    <muscle id="lid" inittension="0.25">
      <spline type="line"><point x="0" y="0"/><point x="0" y="-40"/></spline>
    </muscle>
    <muscle id="corner">
      <spline type="line"><point x="0" y="0"/><point x="8" y="0"/></spline>
    </muscle>
  </musclegroup>
</facedata>`;
const upper = `<facedata>
  <feature>
    <segment id="upper" color="0x000000" width="2" alpha="1">
      <spline type="cubicbezier">
        <point id="outer" x="30" y="0"/><point x="25" y="-10"/><point x="5" y="-10"/><point id="inner" x="0" y="0"/>
      </spline>
      <addmuscle group="eye" muscle="lid" nodenum="1" weight="1"/>
    </segment>
  </feature>
</facedata>`;
const lower = `<facedata>
  <feature>
    <segment id="lower" color="0x000000" width="2" alpha="1">
      <spline type="cubicbezier">
        <point ref="inner"/><point x="5" y="8"/><point x="25" y="8"/><point ref="outer"/>
      </spline>
      <addmuscle group="eye" muscle="corner" nodenum="3" weight="0.5"/>
    </segment>
  </feature>
  <emotion id="e1" label="surprise">
    <addinfluence group="eye" muscle="lid" priority="2">
      <mapping type="sine"><values x0="0" x1="1" y0="0" y1="0.75"/></mapping>
    </addinfluence>
    <addinfluence group="eye" muscle="corner">
      <mapping type="polynomial"><values x0="0"/><param exponent="1" value="1"/></mapping>
    </addinfluence>
  </emotion>
  <emotion id="e2" label="joy">
    <addinfluence group="eye" muscle="lid" priority="1">
      <mapping type="sine"><values x0="0" x1="1" y0="0" y1="-0.25"/></mapping>
    </addinfluence>
  </emotion>
</facedata>`;

const face = parseFacedata([
  { xml: muscles, url: 'muscles.xml' },
  { xml: upper, url: 'upper.xml' },
  { xml: lower, url: 'lower.xml' },
]);

describe('a face spanning three files', () => {
  it('knows the emotions of every file, by label', () => {
    expect(face.emotions).toEqual(['surprise', 'joy']);
  });

  it('holds initTension in the neutral face and leaves nodes where the files put them', () => {
    const g = evaluate(face, {});
    expect(g.muscles.lid!.tension).toBe(0.25);
    expect(g.muscles.lid!.point).toEqual([0, -10]);
    expect(g.segments.upper!.points).toEqual([
      [30, 0],
      [25, -10],
      [5, -10],
      [0, 0],
    ]);
    expect(g.segments.lower!.points[0]).toEqual([0, 0]);
  });

  it('moves a node shared through a ref in every segment that uses it', () => {
    // corner at surprise 1: tension 1, point (8, 0); lower's node 3 is "outer" → +0.5·8
    const g = evaluate(face, { surprise: 1 });
    expect(g.segments.lower!.points[3]).toEqual([34, 0]);
    expect(g.segments.upper!.points[0]).toEqual([34, 0]);
  });

  it('moves by the muscle displacement from initTension', () => {
    // lid at surprise 1: 0.25 + 0.75 = 1 → (0, −40); from rest (0, −10): −30
    expect(evaluate(face, { surprise: 1 }).segments.upper!.points[1]).toEqual([25, -40]);
  });

  it('blends emotions on a shared muscle by value × priority', () => {
    // surprise 1 (y 0.75, weight 2) and joy 1 (y −0.25, weight 1): (1.5 − 0.25)/3 = 0.41667
    const t = evaluate(face, { surprise: 1, joy: 1 }).muscles.lid!.tension;
    expect(t).toBeCloseTo(0.25 + 1.25 / 3, 12);
  });
});
