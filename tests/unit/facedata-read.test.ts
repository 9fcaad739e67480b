// Reading valid Facedata: structure, defaults, refs, multi-file faces.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readFacedata, type FaceDefinition } from '../../src/facedata/index.js';

const fixture = (name: string): { xml: string; url: string } => ({
  xml: readFileSync(`tests/fixtures/${name}`, 'utf8'),
  url: name,
});

describe('readFacedata: minimal.xml', () => {
  const face = readFacedata([fixture('minimal.xml')]);

  it('reads the muscle group and its muscle', () => {
    expect(face.muscleGroups).toEqual([
      {
        id: 'mouth',
        color: { rgb: 0x336699 },
        width: 1,
        alpha: 0.5,
        visible: false,
        zindex: 0,
        muscles: [
          {
            id: 'smile',
            group: 'mouth',
            initTension: 0,
            spline: {
              type: 'line',
              points: [
                { x: 0, y: 0, node: '~smile.0' },
                { x: 0, y: -10, node: '~smile.1' },
              ],
            },
            loc: { file: 'minimal.xml', line: 7, column: 5 },
          },
        ],
        loc: { file: 'minimal.xml', line: 6, column: 3 },
      },
    ]);
  });

  it('reads the feature with feature defaults (false, zindex 0) and its segment', () => {
    expect(face.features).toEqual([
      {
        stroked: true,
        filled: false,
        mirrored: false,
        static: false,
        zindex: 0,
        segments: [
          {
            id: 'lip',
            color: { rgb: 0 },
            width: 2,
            alpha: 1,
            spline: {
              type: 'line',
              points: [
                { x: -20, y: 40, node: '~lip.0' },
                { x: 20, y: 40, node: '~lip.1' },
              ],
            },
            muscles: [{ group: 'mouth', muscle: 'smile', node: 1, weight: 1 }],
            loc: { file: 'minimal.xml', line: 15, column: 5 },
          },
        ],
        fills: [],
        loc: { file: 'minimal.xml', line: 14, column: 3 },
      },
    ]);
  });

  it('reads the emotion, with priority defaulting to 1', () => {
    expect(face.emotions).toEqual([
      {
        id: 'e1',
        label: 'joy',
        influences: [
          {
            group: 'mouth',
            muscle: 'smile',
            priority: 1,
            mapping: { type: 'sine', x0: 0, x1: 1, y0: 0, y1: 1 },
            loc: { file: 'minimal.xml', line: 24, column: 5 },
          },
        ],
        loc: { file: 'minimal.xml', line: 23, column: 3 },
      },
    ]);
    expect(face.overlays).toEqual([]);
    expect(face.underlays).toEqual([]);
    expect(face.files).toEqual(['minimal.xml']);
  });

  it('names a source without URL by its position', () => {
    const xml = fixture('minimal.xml').xml;
    const two = readFacedata([xml, { xml: '<facedata/>' }]);
    expect(two.files).toEqual(['#1', '#2']);
    expect(two.muscleGroups[0]?.loc).toEqual({ file: '#1', line: 6, column: 3 });
  });
});

describe('readFacedata: full.xml (every element)', () => {
  const face = readFacedata([fixture('full.xml')]);
  const [feature, nose] = face.features;
  const segment = (id: string) => feature?.segments.find((s) => s.id === id);

  it('reads colours in both notations and muscle attributes', () => {
    const group = face.muscleGroups[0];
    expect(group?.color).toEqual({ rgb: 0x00aa00 });
    expect(group?.zindex).toBe(-1);
    expect(group?.muscles[1]).toMatchObject({ id: 'frown', label: 'frown', initTension: 0.5 });
  });

  it('reads a brush with a themable colour, and an alpha mapping', () => {
    const brow = segment('brow_left');
    expect(brow?.label).toBe('left brow');
    expect(brow?.spline.id).toBe('brow_line');
    expect(brow?.brush).toEqual({
      startWidth: 1,
      maxWidth: 5,
      endWidth: 2,
      color: { rgb: 0xf1c27d, theme: 'skin' },
      alpha: 0.75,
    });
    expect(brow?.alphaMapping).toEqual({
      group: 'brow',
      muscle: 'frown',
      mapping: { type: 'gauss', mean: 0.5, variance: 0.04, value: 0.5 },
    });
  });

  it('fills brush defaults from the segment: widths = segment width, its colour, alpha 1', () => {
    expect(segment('brow_hint')?.brush).toEqual({
      startWidth: 3,
      maxWidth: 3,
      endWidth: 3,
      color: { rgb: 0x222222 },
      alpha: 1,
    });
  });

  it('resolves refs to the named points, sharing their node', () => {
    expect(segment('brow_join')?.spline).toEqual({
      type: 'joiner',
      points: [
        { x: 10, y: -50, node: 'brow_a' },
        { x: 40, y: -55, node: 'brow_b' },
        { x: 60, y: -50, node: '~brow_join.2' },
        { x: 70, y: -40, node: '~brow_join.3' },
      ],
    });
  });

  it('reads joiner node 5 and an addmuscle without nodenum (every node)', () => {
    expect(segment('brow_join')?.muscles).toEqual([
      { group: 'brow', muscle: 'frown', node: 5, weight: 2 },
      { group: 'brow', muscle: 'frown', weight: 0.25 },
    ]);
  });

  it('reads fills: every drawing command in order, and the moving muscles', () => {
    expect(feature?.fills).toEqual([
      {
        commands: [
          { op: 'lineStyle', thickness: 1, color: { rgb: 0 }, alpha: 1 },
          { op: 'beginFill', color: { rgb: 0xffffff }, alpha: 1 },
          { op: 'moveTo', x: 0, y: 0 },
          { op: 'lineTo', x: 10, y: 0 },
          { op: 'curveTo', controlX: 15, controlY: 5, anchorX: 10, anchorY: 10 },
          { op: 'drawCircle', x: 5, y: 5, radius: 2 },
          { op: 'drawEllipse', x: 0, y: 0, width: 8, height: 4 },
          { op: 'drawRect', x: 1, y: 2, width: 3, height: 4 },
          { op: 'endFill' },
        ],
        muscles: [{ group: 'brow', muscle: 'raise', weight: 0.5 }],
        loc: { file: 'full.xml', line: 58, column: 5 },
      },
    ]);
  });

  it('reads feature booleans and zindex', () => {
    expect(feature).toMatchObject({ stroked: true, filled: false, mirrored: true, static: false, zindex: 3 });
    expect(nose).toMatchObject({ stroked: false, filled: false, mirrored: false, static: false, zindex: 0 });
    expect(nose?.segments[0]?.spline.type).toBe('quadraticbezier');
  });

  it("replaces an emotion's earlier influence on the same muscle, keeping its position", () => {
    const anger = face.emotions[0];
    expect(anger?.label).toBe('anger');
    expect(anger?.influences.map((i) => [i.muscle, i.priority, i.mapping])).toEqual([
      ['frown', 4, { type: 'sine', x0: 0, x1: 1, y0: 0.5, y1: 1 }],
      ['raise', 1, { type: 'gauss', mean: 0.5, variance: 0.1, value: 1 }],
    ]);
    expect(anger?.influences[0]?.loc.line).toBe(95); // the later addinfluence's own place
  });

  it('decodes predefined entities in labels', () => {
    expect(face.emotions[1]).toMatchObject({ id: 'e_fear', label: 'fear & dread', influences: [] });
  });

  it('reads overlays with the file URL as base, and underlays', () => {
    expect(face.overlays).toEqual([
      {
        id: 'glasses',
        url: 'img/glasses.png',
        baseUrl: 'full.xml',
        x: 1,
        y: 2,
        scale: 1.5,
        alpha: 0.5,
        loc: { file: 'full.xml', line: 102, column: 3 },
      },
    ]);
    expect(face.underlays).toEqual([
      {
        id: 'tracing',
        baseUrl: 'underlays/',
        images: [
          { id: 'photo', url: 'photo.jpg', dx: -5, dy: 7, alpha: 0.3, scale: 2 },
          { id: 'sketch', url: 'sketch.png', dx: 0, dy: 0, alpha: 1, scale: 1 },
        ],
        loc: { file: 'full.xml', line: 104, column: 5 },
      },
    ]);
  });
});

describe('readFacedata: a face in two files', () => {
  const face: FaceDefinition = readFacedata([fixture('two-files-a.xml'), fixture('two-files-b.xml')]);

  it('resolves refs into the earlier file', () => {
    const lower = face.features[1]?.segments[0];
    expect(lower?.spline.points).toEqual([
      { x: 0, y: 0, node: 'eye_inner' },
      { x: 5, y: 8, node: '~lowerlid.1' },
      { x: 25, y: 8, node: '~lowerlid.2' },
      { x: 30, y: 0, node: 'eye_outer' },
    ]);
    expect(face.features[0]?.segments[0]?.spline.points[0]).toEqual({ x: 30, y: 0, node: 'eye_outer' });
  });

  it('merges everything, in file order', () => {
    expect(face.files).toEqual(['two-files-a.xml', 'two-files-b.xml']);
    expect(face.muscleGroups.map((g) => g.id)).toEqual(['eye']);
    expect(face.features.map((f) => f.segments[0]?.id)).toEqual(['upperlid', 'lowerlid']);
    expect(face.features[1]?.loc.file).toBe('two-files-b.xml');
  });

  it('uses muscles of the earlier file; the label defaults to the id', () => {
    expect(face.emotions).toEqual([
      {
        id: 'surprise',
        label: 'surprise',
        influences: [
          {
            group: 'eye',
            muscle: 'lid',
            priority: 2,
            mapping: { type: 'sine', x0: 0.2, x1: 0.8, y0: 0, y1: 1 },
            loc: { file: 'two-files-b.xml', line: 15, column: 5 },
          },
        ],
        loc: { file: 'two-files-b.xml', line: 14, column: 3 },
      },
    ]);
    expect(face.muscleGroups[0]?.muscles[0]).toMatchObject({ label: 'lid', initTension: 0.25 });
  });

  it('keeps the overlay URL as written, with the URL of its own file as base', () => {
    expect(face.overlays[0]).toMatchObject({ url: 'hair/short', baseUrl: 'two-files-b.xml' });
    const fromString = readFacedata([fixture('two-files-a.xml').xml, fixture('two-files-b.xml').xml]);
    expect(fromString.overlays[0]?.url).toBe('hair/short');
    expect(fromString.overlays[0]).not.toHaveProperty('baseUrl');
  });

  it('lets a muscle be named in a file before the one that defines it', () => {
    const emotionFirst =
      '<facedata><emotion id="e"><addinfluence group="eye" muscle="lid"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence></emotion></facedata>';
    const face2 = readFacedata([emotionFirst, fixture('two-files-a.xml').xml]);
    expect(face2.emotions[0]?.influences[0]?.muscle).toBe('lid');
  });
});

describe('readFacedata: details', () => {
  const MUSCLE =
    '<musclegroup id="g" color="0x0" width="1" alpha="1" visible="true"><muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="1"/></spline></muscle></musclegroup>';

  it("dedupes a segment's addmuscle on the same node: the later weight wins", () => {
    const face = readFacedata([
      `<facedata>${MUSCLE}<feature><segment id="s" color="0x0" width="1" alpha="1">
      <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>
      <addmuscle group="g" muscle="m" nodenum="0" weight="1"/>
      <addmuscle group="g" muscle="m" nodenum="1" weight="2"/>
      <addmuscle group="g" muscle="m" nodenum="0" weight="3"/>
    </segment></feature></facedata>`,
    ]);
    expect(face.features[0]?.segments[0]?.muscles).toEqual([
      { group: 'g', muscle: 'm', node: 0, weight: 3 },
      { group: 'g', muscle: 'm', node: 1, weight: 2 },
    ]);
  });

  it('accepts the number, colour and overlay forms it documents', () => {
    const face = readFacedata([
      `<facedata>
      <musclegroup id="g" color="line-2:#0A0B0C" width="+2" alpha=".5" visible="true" zindex="1e1"/>
      <musclegroup id="h" color="0xabc" width="-0.25" alpha="1." visible="false"/>
      <overlay id="o" url="x" width="20" height="10" tint="hair:0x5A3825"/>
    </facedata>`,
    ]);
    expect(face.muscleGroups.map((g) => [g.color, g.width, g.alpha, g.zindex])).toEqual([
      [{ rgb: 0x0a0b0c, theme: 'line-2' }, 2, 0.5, 10],
      [{ rgb: 0xabc }, -0.25, 1, 0],
    ]);
    expect(face.overlays[0]).toEqual({
      id: 'o',
      url: 'x',
      x: 0,
      y: 0,
      scale: 1,
      alpha: 1,
      width: 20,
      height: 10,
      tint: { rgb: 0x5a3825, theme: 'hair' },
      loc: { file: '#1', line: 4, column: 7 },
    });
  });

  it('reads a polynomial mapping, x0 defaulting to 0', () => {
    const face = readFacedata([
      `<facedata>${MUSCLE}<emotion id="e"><addinfluence group="g" muscle="m" priority="0.5">
      <mapping type="polynomial"><values/><param exponent="0" value="0.1"/><param exponent="3" value="2"/></mapping>
    </addinfluence></emotion></facedata>`,
    ]);
    expect(face.emotions[0]?.influences[0]?.mapping).toEqual({
      type: 'polynomial',
      x0: 0,
      terms: [
        { exponent: 0, value: 0.1 },
        { exponent: 3, value: 2 },
      ],
    });
    expect(face.emotions[0]?.influences[0]?.priority).toBe(0.5);
  });

  it('counts lines and columns across CRLF line ends', () => {
    const face = readFacedata(['<facedata>\r\n\r\n   <feature/>\r\n  <feature/></facedata>']);
    expect(face.features.map((f) => f.loc)).toEqual([
      { file: '#1', line: 3, column: 4 },
      { file: '#1', line: 4, column: 3 },
    ]);
  });

  it('allows comments, processing instructions and whitespace', () => {
    const face = readFacedata([
      '<?xml version="1.0"?>\n<!-- a <feature/> in a comment -->\n<facedata>\n  <?tool x?>\n  <!-- c -->\n</facedata>\n',
    ]);
    expect(face.features).toEqual([]);
  });
});

describe('readFacedata: a fill moved by several muscles (an extension)', () => {
  const xml = [
    '<facedata>',
    '<musclegroup id="eye" color="0x0" width="1" alpha="1" visible="false">',
    '  <muscle id="side"><spline type="line"><point x="0" y="0"/><point x="10" y="0"/></spline></muscle>',
    '  <muscle id="up"><spline type="line"><point x="0" y="0"/><point x="0" y="-6"/></spline></muscle>',
    '</musclegroup>',
    '<feature filled="true" mirrored="true">',
    '  <fill><draw/>',
    '    <addmuscle group="eye" muscle="side" weight="1"/>',
    '    <addmuscle group="eye" muscle="up" weight="0.5"/>',
    '    <addmuscle group="eye" muscle="side" weight="0.8"/>',
    '  </fill>',
    '</feature>',
    '</facedata>',
  ].join('\n');

  it('keeps every muscle in document order; the same muscle again replaces its weight', () => {
    const [feature] = readFacedata([{ xml, url: 'eye.xml' }]).features;
    expect(feature!.fills[0]!.muscles).toEqual([
      { group: 'eye', muscle: 'side', weight: 0.8 },
      { group: 'eye', muscle: 'up', weight: 0.5 },
    ]);
  });
});
