// Every kind of bad input: one FacedataError listing each problem with file, line and column.
// Test files are written one element per line so that the expected places can be read off.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { FacedataError, formatProblem, readFacedata, type FacedataSource } from '../../src/facedata/index.js';

const MUSCLES = [
  '<facedata>',
  '  <musclegroup id="g" color="0x000000" width="1" alpha="1" visible="false">',
  '    <muscle id="m"><spline type="line"><point x="0" y="0"/><point x="0" y="1"/></spline></muscle>',
  '  </musclegroup>',
  '  <musclegroup id="h" color="0x000000" width="1" alpha="1" visible="false">',
  '    <muscle id="n"><spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline></muscle>',
  '  </musclegroup>',
  '</facedata>',
].join('\n');

function caught(sources: readonly FacedataSource[]): FacedataError {
  try {
    readFacedata(sources);
  } catch (e) {
    if (e instanceof FacedataError) return e;
    throw e;
  }
  throw new Error('expected a FacedataError');
}

/** The formatted problems for features.xml (the given lines) read after muscles.xml. */
function problems(...lines: string[]): string[] {
  const sources = [
    { xml: MUSCLES, url: 'muscles.xml' },
    { xml: lines.join('\n'), url: 'features.xml' },
  ];
  return caught(sources).errors.map(formatProblem);
}

const fixture = (name: string): string => readFileSync(`tests/fixtures/${name}`, 'utf8');

describe('FacedataError', () => {
  it('carries every problem; its message is the first plus a count', () => {
    const error = caught([
      { xml: MUSCLES, url: 'muscles.xml' },
      {
        url: 'features.xml',
        xml: [
          '<facedata>',
          '<feature>',
          '  <segment id="s" color="0x0" width="1" alpha="1">',
          '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
          '    <addmuscle group="g" muscle="m99" nodenum="0" weight="1"/>',
          '    <addmuscle group="g" muscle="m98" nodenum="0" weight="1"/>',
          '  </segment>',
          '</feature>',
          '</facedata>',
        ].join('\n'),
      },
    ]);
    expect(error).toBeInstanceOf(Error);
    expect(error.name).toBe('FacedataError');
    expect(error.errors[0]).toEqual({
      file: 'features.xml',
      line: 5,
      column: 5,
      element: 'addmuscle',
      message: 'names muscle "m99" in group "g", which is not defined',
    });
    expect(error.message).toBe(
      'features.xml:5:5: <addmuscle> names muscle "m99" in group "g", which is not defined (and 1 more)',
    );
  });
});

describe('muscle references', () => {
  it('reports undefined muscles and groups, and muscles of another group', () => {
    expect(
      problems(
        '<facedata>',
        '<feature>',
        '  <segment id="s" color="0x0" width="1" alpha="1">',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '    <addmuscle group="g" muscle="m99" nodenum="0" weight="1"/>',
        '    <addmuscle group="g" muscle="n" nodenum="0" weight="1"/>',
        '    <addmuscle group="zz" muscle="m" nodenum="1" weight="1"/>',
        '    <addmuscle group="s" muscle="m" weight="1"/>',
        '  </segment>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:5:5: <addmuscle> names muscle "m99" in group "g", which is not defined',
      'features.xml:6:5: <addmuscle> names muscle "n" in group "g", but that muscle is in group "h"',
      'features.xml:7:5: <addmuscle> names group "zz", which is not defined',
      'features.xml:8:5: <addmuscle> names group "s", which is a <segment>, not a <musclegroup>',
    ]);
  });

  it("checks addinfluence, alphamapping and a fill's addmuscle alike", () => {
    expect(
      problems(
        '<facedata>',
        '<emotion id="e">',
        '  <addinfluence group="g" muscle="x">',
        '    <mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping>',
        '  </addinfluence>',
        '</emotion>',
        '<feature>',
        '  <segment id="s" color="0x0" width="1" alpha="1">',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '    <alphamapping group="h" sourcemuscle="m"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></alphamapping>',
        '  </segment>',
        '  <fill><draw/><addmuscle group="g" muscle="q" weight="1"/><addmuscle group="g" muscle="r" weight="x"/></fill>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:3:3: <addinfluence> names muscle "x" in group "g", which is not defined',
      'features.xml:10:5: <alphamapping> names muscle "m" in group "h", but that muscle is in group "g"',
      'features.xml:12:16: <addmuscle> names muscle "q" in group "g", which is not defined',
      'features.xml:12:60: <addmuscle> attribute weight="x" is not a number',
      'features.xml:12:60: <addmuscle> names muscle "r" in group "g", which is not defined',
    ]);
  });

  it("reads an alphamapping's keepsmall as true or false, and nothing else", () => {
    expect(
      problems(
        '<facedata><feature><segment id="s" color="0x0" width="1" alpha="1">',
        '  <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '  <alphamapping group="g" sourcemuscle="m" keepsmall="yes"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></alphamapping>',
        '</segment></feature></facedata>',
      ),
    ).toEqual(['features.xml:3:3: <alphamapping> attribute keepsmall="yes" is not true or false']);
  });
});

describe('splines and points', () => {
  it('reports point counts, spline types, missing coordinates and bad refs', () => {
    expect(
      problems(
        '<facedata>',
        '<feature>',
        '  <segment id="a" color="0x0" width="1" alpha="1">',
        '    <spline type="cubicbezier"><point x="0" y="0"/><point x="1" y="0"/><point x="2" y="0"/></spline>',
        '  </segment>',
        '  <segment id="b" color="0x0" width="1" alpha="1">',
        '    <spline type="spiral"><point x="0" y="0"/></spline>',
        '  </segment>',
        '  <segment id="c" color="0x0" width="1" alpha="1">',
        '    <spline type="joiner">',
        '      <point x="0"/>',
        '      <point ref="nowhere"/>',
        '      <point ref="a" x="1" y="2"/>',
        '      <point id="p1" ref="later"/>',
        '    </spline>',
        '  </segment>',
        '  <segment id="d" color="0x0" width="1" alpha="1">',
        '    <spline type="line"><point id="later" x="0" y="0"/><point x="1" y="1"/></spline>',
        '  </segment>',
        '  <segment id="e" color="0x0" width="1" alpha="1">',
        '    <spline type="quadraticbezier"><point x="0" y="0"/><point x="1" y="1"/><point x="2" y="2"/><point x="3" y="3"/></spline>',
        '  </segment>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:4:5: <spline> has 3 points; a cubicbezier has 4',
      'features.xml:7:5: <spline> has type "spiral"; the spline types are line, quadraticbezier, cubicbezier, joiner',
      'features.xml:11:7: <point> needs x and y, or ref',
      'features.xml:12:7: <point> has ref "nowhere", which names no point',
      'features.xml:13:7: <point> has both ref and x/y; a point either is new (x, y) or names an earlier one (ref)',
      'features.xml:13:7: <point> has ref "a", which names a <segment>, not a <point>',
      'features.xml:14:7: <point> has both id and ref; a ref point is the point it names and has no id of its own',
      'features.xml:14:7: <point> has ref "later", but that point is defined later, at features.xml:18:25; a ref must come after the point it names',
      'features.xml:21:5: <spline> has 4 points; a quadraticbezier has 3',
    ]);
  });

  it('requires refs to follow their point, also across files', () => {
    const a = { xml: fixture('two-files-a.xml'), url: 'a.xml' };
    const b = { xml: fixture('two-files-b.xml'), url: 'b.xml' };
    expect(caught([b, a]).errors.map((p) => `${p.file}:${p.line}:${p.column}: ${p.message}`)).toEqual([
      'b.xml:7:9: has ref "eye_inner", but that point is defined later, at a.xml:19:9; a ref must come after the point it names',
      'b.xml:10:9: has ref "eye_outer", but that point is defined later, at a.xml:16:9; a ref must come after the point it names',
    ]);
  });
});

describe('ids and labels', () => {
  it('reports an id used twice across files, naming both places', () => {
    const a1 = { xml: fixture('two-files-a.xml'), url: 'a1.xml' };
    const a2 = { xml: fixture('two-files-a.xml'), url: 'a2.xml' };
    expect(caught([a1, a2]).errors.map((p) => `${p.file}:${p.line}:${p.column}: <${p.element}> ${p.message}`)).toEqual([
      'a2.xml:4:3: <musclegroup> has id "eye", which the <musclegroup> at a1.xml:4:3 already has',
      'a2.xml:5:5: <muscle> has id "lid", which the <muscle> at a1.xml:5:5 already has',
      'a2.xml:14:5: <segment> has id "upperlid", which the <segment> at a1.xml:14:5 already has',
      'a2.xml:16:9: <point> has id "eye_outer", which the <point> at a1.xml:16:9 already has',
      'a2.xml:19:9: <point> has id "eye_inner", which the <point> at a1.xml:19:9 already has',
    ]);
  });

  it('reports duplicate emotion labels (the label defaults to the id) and malformed ids', () => {
    expect(
      problems(
        '<facedata>',
        '<emotion id="joy"/>',
        '<emotion id="e2" label="joy"/>',
        '<emotion id="joy" label="other"/>',
        '<overlay id="no space" url="x"/>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:3:1: <emotion> has label "joy", which the <emotion> at features.xml:2:1 already has',
      'features.xml:4:1: <emotion> has id "joy", which the <emotion> at features.xml:2:1 already has',
      'features.xml:5:1: <overlay> has id "no space", which is not a name (letters, digits, _ . -; starting with a letter or _)',
    ]);
  });
});

describe('elements and attributes', () => {
  it('reports unknown and misplaced elements, unknown and missing attributes, wrong child counts', () => {
    expect(
      problems(
        '<facedata>',
        '<musclegroup id="g2" color="0x0" width="1" alpha="1">',
        '  <muscle id="m2" tension="1"><spline type="line"><point x="0" y="0"/><point x="0" y="1"/></spline></muscle>',
        '</musclegroup>',
        '<feature>',
        '  <segment id="s" color="0x0" alpha="1" colour="red">',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '    <bogus/>',
        '    <muscle id="m3"/>',
        '  </segment>',
        '  <segment id="t" color="0x0" width="1" alpha="1"/>',
        '  <segment id="u" color="0x0" width="1" alpha="1">',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '  </segment>',
        '</feature>',
        '<overlay id="o"/>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:2:1: <musclegroup> needs attribute visible',
      'features.xml:3:3: <muscle> has an unknown attribute tension',
      'features.xml:6:3: <segment> has an unknown attribute colour',
      'features.xml:6:3: <segment> needs attribute width',
      'features.xml:8:5: <bogus> is not a Facedata element',
      'features.xml:9:5: <muscle> is not allowed inside <segment>',
      'features.xml:11:3: <segment> needs a <spline>',
      'features.xml:14:5: <spline> is one too many: <segment> holds one <spline>',
      'features.xml:17:1: <overlay> needs attribute url',
    ]);
  });

  it('reports bad numbers (incl. empty, NaN, Infinity, overflow, hex), colours and booleans', () => {
    const colour = 'is not a colour (0xRRGGBB, #RRGGBB or name:0xRRGGBB)';
    expect(
      problems(
        '<facedata>',
        '<musclegroup id="a" color="red" width="" alpha="NaN" visible="yes"/>',
        '<musclegroup id="b" color="0x1234567" width="Infinity" alpha="1e999" visible="TRUE"/>',
        '<musclegroup id="c" color="#FFF" width="0x10" alpha="12px" visible="true" zindex="1 2"/>',
        '<musclegroup id="d" color="Skin:0x000000" width="1" alpha="1" visible="false"/>',
        '</facedata>',
      ),
    ).toEqual([
      `features.xml:2:1: <musclegroup> attribute color="red" ${colour}`,
      'features.xml:2:1: <musclegroup> attribute width="" is not a number',
      'features.xml:2:1: <musclegroup> attribute alpha="NaN" is not a number',
      'features.xml:2:1: <musclegroup> attribute visible="yes" is not true or false',
      `features.xml:3:1: <musclegroup> attribute color="0x1234567" ${colour}`,
      'features.xml:3:1: <musclegroup> attribute width="Infinity" is not a number',
      'features.xml:3:1: <musclegroup> attribute alpha="1e999" is not a number',
      'features.xml:3:1: <musclegroup> attribute visible="TRUE" is not true or false',
      `features.xml:4:1: <musclegroup> attribute color="#FFF" ${colour}`,
      'features.xml:4:1: <musclegroup> attribute width="0x10" is not a number',
      'features.xml:4:1: <musclegroup> attribute alpha="12px" is not a number',
      'features.xml:4:1: <musclegroup> attribute zindex="1 2" is not a number',
      `features.xml:5:1: <musclegroup> attribute color="Skin:0x000000" ${colour}`,
    ]);
  });

  it('reports node numbers out of range, and the derived nodes of a joiner', () => {
    const derived = 'nodes 2 and 3 of a joiner are R1 and R2, derived from its other nodes, so no muscle can move them';
    expect(
      problems(
        '<facedata>',
        '<feature>',
        '  <segment id="s" color="0x0" width="1" alpha="1">',
        '    <spline type="cubicbezier"><point x="0" y="0"/><point x="1" y="0"/><point x="2" y="0"/><point x="3" y="0"/></spline>',
        '    <addmuscle group="g" muscle="m" nodenum="3" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="4" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="1.5" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="-1" weight="1"/>',
        '  </segment>',
        '  <segment id="j" color="0x0" width="1" alpha="1">',
        '    <spline type="joiner"><point x="0" y="0"/><point x="1" y="0"/><point x="2" y="0"/><point x="3" y="0"/></spline>',
        '    <addmuscle group="g" muscle="m" nodenum="2" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="3" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="5" weight="1"/>',
        '    <addmuscle group="g" muscle="m" nodenum="6" weight="1"/>',
        '  </segment>',
        '  <fill><draw/><addmuscle group="g" muscle="m" nodenum="0" weight="1"/></fill>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:6:5: <addmuscle> has nodenum 4, but a cubicbezier has 4 nodes (0–3)',
      'features.xml:7:5: <addmuscle> attribute nodenum="1.5" is not a node number (a whole number from 0)',
      'features.xml:8:5: <addmuscle> has nodenum -1, but a cubicbezier has 4 nodes (0–3)',
      `features.xml:12:5: <addmuscle> has nodenum 2: ${derived}`,
      `features.xml:13:5: <addmuscle> has nodenum 3: ${derived}`,
      'features.xml:15:5: <addmuscle> has nodenum 6, but a joiner has 6 nodes (0–5)',
      'features.xml:17:16: <addmuscle> has a nodenum, but a fill moves as a whole: its <addmuscle> takes none',
    ]);
  });

  it('reports bad mappings, priorities, strokestyles', () => {
    expect(
      problems(
        '<facedata>',
        '<emotion id="e">',
        '  <addinfluence group="g" muscle="m" priority="0">',
        '    <mapping type="cubic"><values x0="0"/></mapping>',
        '  </addinfluence>',
        '  <addinfluence group="g" muscle="m">',
        '    <mapping type="sine"><values x0="0" x1="1" y0="0"/><param exponent="1" value="1"/></mapping>',
        '  </addinfluence>',
        '  <addinfluence group="g" muscle="m">',
        '    <mapping type="gauss"><values mean="0" variance="0" value="1" x0="1"/></mapping>',
        '  </addinfluence>',
        '  <addinfluence group="g" muscle="m">',
        '    <mapping type="polynomial"/>',
        '  </addinfluence>',
        '</emotion>',
        '<feature>',
        '  <segment id="s" color="0x0" width="1" alpha="1">',
        '    <spline type="line"><point x="0" y="0"/><point x="1" y="0"/></spline>',
        '    <strokestyle type="pencil"><values/></strokestyle>',
        '  </segment>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:3:3: <addinfluence> has priority 0; a priority must be greater than 0',
      'features.xml:4:5: <mapping> has type "cubic"; the mapping types are sine, gauss and polynomial',
      'features.xml:7:26: <values> needs attribute y1',
      'features.xml:7:56: <param> is not allowed inside <mapping>',
      'features.xml:10:27: <values> has an unknown attribute x0',
      'features.xml:10:27: <values> has variance 0; a variance must be greater than 0',
      'features.xml:13:5: <mapping> needs a <values>',
      'features.xml:19:5: <strokestyle> has type "pencil"; the only strokestyle type is brush',
    ]);
  });
});

describe('malformed files', () => {
  const only = (xml: string): string[] => caught([xml]).errors.map(formatProblem);

  it('reports malformed XML with line and column', () => {
    expect(only('<facedata>\n  <feature>\n</facedata>')).toEqual([
      "#1:3:1: is not well-formed XML: Expected closing tag 'feature' (opened in line 2, col 3) instead of closing tag 'facedata'.",
    ]);
  });

  it('reports the wrong root, a second root, text content and an empty file', () => {
    expect(only('<face/>')).toEqual(['#1:1:1: <face> is the root element; a Facedata file has <facedata> as its root']);
    expect(only('<facedata/>\n<facedata/>')).toEqual([
      '#1:2:1: <facedata> is a second root element; a file has one <facedata>',
    ]);
    expect(only('<facedata>\n  <feature>hello</feature>\n</facedata>')).toEqual([
      '#1:2:3: <feature> contains text "hello"; Facedata elements hold only elements',
    ]);
    expect(only('  \n')).toEqual(['#1: is empty; a Facedata file has a <facedata> element']);
  });

  it('reports problems in every file, but no dangling refs into a file it could not read', () => {
    const error = caught(['<facedata><feature>', fixture('two-files-b.xml'), '<facedata><overlay id="o"/></facedata>']);
    expect(error.errors.map((p) => [p.file, p.message.slice(0, 23)])).toEqual([
      ['#1', 'is not well-formed XML:'],
      ['#3', 'needs attribute url'],
    ]);
  });

  it('throws only FacedataErrors for garbage', () => {
    for (const xml of [
      '<',
      '<facedata',
      '<<<>>>',
      '\u0000',
      '<facedata x="1" x="2"/>',
      '<facedata></feature>',
      '<?xml?>',
      '<facedata><![CDATA[x]]></facedata>',
    ]) {
      expect(() => readFacedata([xml]), JSON.stringify(xml)).toThrow(FacedataError);
    }
  });
});

describe('number range', () => {
  it('rejects numbers beyond ±1e6, which would overflow at extreme tensions (found by the fuzzer)', () => {
    expect(
      problems(
        '<facedata>',
        '<feature>',
        '  <segment id="s" color="0x0" width="1e200" alpha="1">',
        '    <spline type="line"><point x="-2000000" y="0"/><point x="1000000" y="0"/></spline>',
        '  </segment>',
        '</feature>',
        '</facedata>',
      ),
    ).toEqual([
      'features.xml:3:3: <segment> attribute width="1e200" is out of range: numbers must lie within ±1000000',
      'features.xml:4:25: <point> attribute x="-2000000" is out of range: numbers must lie within ±1000000',
    ]);
  });
});

describe('polynomial exponents', () => {
  it('must be whole numbers ≥ 0 (a fraction is NaN below x0, a negative power infinite at x0)', () => {
    const emotion = (exponent: string) => [
      '<facedata>',
      '<emotion id="e" label="joy">',
      '  <addinfluence group="g" muscle="m">',
      '    <mapping type="polynomial">',
      '      <values x0="0.5"/>',
      `      <param exponent="${exponent}" value="1"/>`,
      '    </mapping>',
      '  </addinfluence>',
      '</emotion>',
      '</facedata>',
    ];
    expect(problems(...emotion('0.5'))).toEqual([
      'features.xml:6:7: <param> has exponent 0.5; an exponent must be a whole number 0, 1, 2, …',
    ]);
    expect(problems(...emotion('-1'))).toEqual([
      'features.xml:6:7: <param> has exponent -1; an exponent must be a whole number 0, 1, 2, …',
    ]);
    expect(() =>
      readFacedata([
        { xml: MUSCLES, url: 'muscles.xml' },
        { xml: emotion('2').join('\n'), url: 'features.xml' },
      ]),
    ).not.toThrow();
  });
});
