// Hostile input to the reader: each problem found, with its regression test.
// 1 a quadratic pre-scan, and messages quoting a whole 80,000-character name; 2 limits that an
// unknown "<!" construct let through, and problems without bound; 3 cut-off files located at
// 1:1; 4 malformed XML accepted; 5 arguments that were not sources failing deep inside.
// (How the time grows with the input, stage by stage, is tests/unit/complexity-reader.test.ts.)
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { FacedataError, formatProblem, LIMITS, readFacedata } from '../../src/facedata/index.js';
import { MAX_PROBLEMS } from '../../src/facedata/errors.js';
import { parseFacedata, renderSVG } from '../../src/index.js';
import { wellFormedErrors } from './helpers/libxml2.js';

/** CPU time: far above any rejection here (milliseconds), far below what the quadratic scan took (seconds to minutes). */
const QUICK_MS = 1000;

function caught(sources: unknown): FacedataError {
  try {
    readFacedata(sources as never);
  } catch (e) {
    if (e instanceof FacedataError) return e;
    throw e;
  }
  throw new Error('expected a FacedataError');
}
const problems = (xml: string): string[] => caught([xml]).errors.map(formatProblem);
/** This process's CPU time since `start`, in ms. */
function cpuMsSince(start: NodeJS.CpuUsage): number {
  const { user, system } = process.cpuUsage(start);
  return (user + system) / 1000;
}
function timed(xml: string): { found: string[]; ms: number } {
  // CPU time, not the clock's: other processes on a busy machine do not count.
  const start = process.cpuUsage();
  const found = problems(xml);
  return { found, ms: cpuMsSince(start) };
}

describe('1. every pass over the input is linear, and messages quote input clipped', () => {
  it('an unfinished tag with an 80,000-character name is refused at once, its name clipped', () => {
    const { found, ms } = timed('<facedata><' + 'a'.repeat(80_000));
    expect(found).toEqual([
      `#1:1:80012: is not well-formed XML: the file ends inside the <${'a'.repeat(40)}…> tag opened at 1:11`,
    ]);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('a million "<" are refused at once, at the first', () => {
    const { found, ms } = timed('<'.repeat(1_000_000));
    expect(found).toEqual([
      '#1:1:1: is not well-formed XML: "<" must start a tag, a comment or a declaration; here it is followed by "<" (write &lt; for a "<" in text)',
    ]);
    expect(ms).toBeLessThan(QUICK_MS);
  });

  it('no message quotes more than a few dozen characters of the input, however long its names and values', () => {
    const long = 'b'.repeat(80_000);
    const value = 'v'.repeat(LIMITS.attributeLength);
    const inputs = [
      `<facedata><${long}/></facedata>`, // an element name
      `<facedata></${long}></facedata>`, // an end tag's name
      `<facedata><feature ${long}="1"/></facedata>`, // an attribute name
      `<facedata><feature ${long}="1" ${long}="2"/></facedata>`, // twice
      `<facedata><emotion id="${value}"/><emotion id="${value}"/></facedata>`, // an id, taken
      `<facedata><emotion id="e" label="${value}"/><emotion id="f" label="${value}"/></facedata>`, // a label, taken
      `<facedata><feature zindex="${value}"/></facedata>`, // a number
      `<facedata><emotion id="e" label="&${'x'.repeat(9_000)};"/></facedata>`, // an entity name
      `<facedata><emotion id="e" label="&#${'9'.repeat(9_000)};"/></facedata>`, // a character reference
      `<facedata>${long}</facedata>`, // text
      `<facedata/>${long}`, // text after the root
      `<facedata><?${long} x</facedata>`, // an unclosed processing instruction
      `<facedata><!${long}></facedata>`, // an unknown declaration
      // Refs: a muscle group, a muscle, a point; a spline type.
      `<facedata><feature><segment id="s" color="0x0" width="1" alpha="1"><spline type="${value}"><point ref="${value}"/></spline><addmuscle group="${value}" muscle="${value}" weight="1"/></segment></feature></facedata>`,
    ];
    for (const xml of inputs) {
      const error = caught([xml]);
      for (const p of error.errors) expect(formatProblem(p).length, formatProblem(p).slice(0, 200)).toBeLessThan(300);
      expect(error.message.length).toBeLessThan(300);
    }
  });
});

describe('2. the limits hold on every path, and problems are bounded', () => {
  it('refuses the unknown "<!" constructs that went round the limits, at once and at their place', () => {
    const bypass = '<facedata><![xxxxxx ]]>' + '<feature/>'.repeat(490_000) + '</facedata>';
    const { found, ms } = timed(bypass);
    expect(found).toEqual([
      '#1:1:11: is not well-formed XML: "<![xxxxxx" is not XML: "<!" starts only a comment (<!--), a CDATA section (<![CDATA[) or the DOCTYPE (<!DOCTYPE)',
    ]);
    expect(ms).toBeLessThan(QUICK_MS);

    const bang = '<facedata><!x/>' + '<a/>'.repeat(1_200_000) + '</facedata>';
    const second = timed(bang);
    expect(second.found).toEqual([
      '#1:1:11: is not well-formed XML: "<!x/" is not XML: "<!" starts only a comment (<!--), a CDATA section (<![CDATA[) or the DOCTYPE (<!DOCTYPE)',
    ]);
    expect(second.ms).toBeLessThan(QUICK_MS);
  });

  it('counts elements the same whatever comes before them: the scan that checks the limits builds the tree', () => {
    const before = ['', '<!-- <feature/> -->', '<?pi <feature/> ?>', '<![CDATA[ ]]>', '\n  '];
    for (const prefix of before) {
      const xml = `<!DOCTYPE facedata [<!ELEMENT facedata ANY><!-- ]> -->]>\n<facedata>${prefix}${'<feature/>'.repeat(LIMITS.elements)}</facedata>`;
      expect(problems(xml), JSON.stringify(prefix)).toEqual([
        expect.stringMatching(/^#1:\d+:\d+: is element number 50001; the limit is 50000 elements per file$/),
      ]);
    }
    // Within the limit, the same file is read in full.
    expect(
      readFacedata([`<facedata><!-- x --><?pi?>${'<feature/>'.repeat(LIMITS.elements - 1)}</facedata>`]).features,
    ).toHaveLength(LIMITS.elements - 1);
  });

  it('keeps the first MAX_PROBLEMS problems and counts the rest', () => {
    const start = process.cpuUsage();
    const error = caught([`<facedata>${'<x/>'.repeat(49_000)}</facedata>`]);
    expect(cpuMsSince(start)).toBeLessThan(QUICK_MS);
    expect(MAX_PROBLEMS).toBe(100);
    expect(error.errors).toHaveLength(MAX_PROBLEMS);
    expect(error.total).toBe(49_000);
    expect(error.message).toBe('#1:1:11: <x> is not a Facedata element (and 48999 more)');
    // Across files too, and for problems the XML scan finds (values with unknown entities).
    const entities = `<facedata>${'<emotion id="e" label="&x;"/>'.repeat(300)}</facedata>`;
    const both = caught([entities, entities]);
    expect(both.errors).toHaveLength(MAX_PROBLEMS);
    expect(both.total).toBeGreaterThan(600);
    expect(both.message).toMatch(/ \(and \d+ more\)$/);
  });
});

describe('3. a cut-off file is located where it ends, naming what is left open', () => {
  it('names the innermost element left open, and where it opened', () => {
    const xml =
      '<facedata>\n  <musclegroup id="g" color="0x0" width="1" alpha="1" visible="false">\n    <muscle id="m"/>\n';
    expect(problems(xml)).toEqual([
      '#1:4:1: is not well-formed XML: the file ends here, but <musclegroup> opened at 2:3 is never closed',
    ]);
  });

  it('names the tag, value, comment or section the file ends in', () => {
    const cases: [string, string][] = [
      [
        '<facedata>\n  <muscle id="m"',
        '#1:2:17: is not well-formed XML: the file ends inside the <muscle> tag opened at 2:3',
      ],
      [
        '<facedata>\n  <muscle id="m',
        '#1:2:16: is not well-formed XML: the file ends inside the value of attribute id of <muscle>, opened at 2:14',
      ],
      [
        '<facedata>\n  </facedata',
        '#1:2:13: is not well-formed XML: the file ends inside the </facedata> tag opened at 2:3',
      ],
      [
        '<facedata>\n  <',
        '#1:2:4: is not well-formed XML: the file ends after "<", and <facedata> opened at 1:1 is never closed',
      ],
      ['<facedata>\n  <!-- a', '#1:2:9: is not well-formed XML: the file ends inside a comment opened at 2:3'],
      ['<facedata>\n  <!-', '#1:2:6: is not well-formed XML: the file ends inside "<!-" opened at 2:3'],
      [
        '<facedata>\n  <![CDATA[ a',
        '#1:2:14: is not well-formed XML: the file ends inside a CDATA section opened at 2:3',
      ],
      [
        '<facedata>\n  <?pi a',
        '#1:2:9: is not well-formed XML: the file ends inside the processing instruction <?pi opened at 2:3',
      ],
      [
        '<!DOCTYPE facedata [\n  <!ELEMENT a ANY>',
        '#1:2:19: is not well-formed XML: the file ends inside the DOCTYPE opened at 1:1',
      ],
      [
        '<?xml version="1.0" encoding="UT',
        '#1:1:33: is not well-formed XML: the file ends inside the XML declaration opened at 1:1',
      ],
    ];
    for (const [xml, message] of cases) expect(problems(xml), JSON.stringify(xml)).toEqual([message]);
  });

  it('locates every cut of the shipped faces where the file ends (24 of 59 cut files said 1:1 before)', () => {
    const files = ['muscles', 'features', 'emotions', 'actions', 'expressions'].map((name) =>
      readFileSync(`facedata/${name}.xml`, 'utf8'),
    );
    for (const text of files) {
      for (let n = 1; n <= 40; n++) {
        const cut = text.slice(0, Math.floor(((text.trimEnd().length - 1) * n) / 41));
        const lines = cut.split('\n');
        const end = { line: lines.length, column: lines[lines.length - 1]!.length + 1 };
        const [first] = caught([cut]).errors;
        expect({ line: first!.line, column: first!.column }, `${formatProblem(first!)} (cut at ${cut.length})`).toEqual(
          end,
        );
        expect(first!.message).toMatch(/^is not well-formed XML: the file ends /);
      }
    }
  });
});

describe('4. what an XML parser must refuse is refused, at its place', () => {
  const refused: [string, string][] = [
    [
      '<facedata/>\nhello',
      '#1:2:1: is not well-formed XML: text "hello" after the root element; only comments, processing instructions and white space may stand outside it',
    ],
    [
      'hello<facedata/>',
      '#1:1:1: is not well-formed XML: text "hello" before the root element; only comments, processing instructions and white space may stand outside it',
    ],
    [
      '<facedata>\n  <?xml version="1.0"?>\n</facedata>',
      '#1:2:3: is not well-formed XML: an XML declaration (<?xml …?>) is allowed only at the very start of the file',
    ],
    [
      ' <?xml version="1.0"?><facedata/>',
      '#1:1:2: is not well-formed XML: an XML declaration (<?xml …?>) is allowed only at the very start of the file',
    ],
    [
      '<?xml encoding="UTF-8"?><facedata/>',
      '#1:1:7: is not well-formed XML: the XML declaration is <?xml version="1.0" encoding="…" standalone="yes|no"?>, encoding and standalone optional, in this order',
    ],
    [
      '<facedata>\n  <![foo[ x ]]>\n</facedata>',
      '#1:2:3: is not well-formed XML: "<![foo[" is not XML: "<!" starts only a comment (<!--), a CDATA section (<![CDATA[) or the DOCTYPE (<!DOCTYPE)',
    ],
    ['<![CDATA[x]]><facedata/>', '#1:1:1: is not well-formed XML: a CDATA section is allowed only inside an element'],
    [
      '<facedata/><!DOCTYPE facedata>',
      '#1:1:12: is not well-formed XML: a DOCTYPE is allowed only before the root element',
    ],
    [
      '<!DOCTYPE facedata [ junk ]><facedata/>',
      '#1:1:22: is not well-formed XML: "junk ]><fa" is not allowed in a DOCTYPE: it holds <!ELEMENT>, <!ATTLIST> and <!NOTATION> declarations, comments and processing instructions',
    ],
    [
      '<facedata><!-- a -- b --></facedata>',
      '#1:1:18: is not well-formed XML: "--" is not allowed inside a comment (the comment opened at 1:11)',
    ],
    [
      '<facedata a="1"b="2"/>',
      '#1:1:16: is not well-formed XML: attribute b of <facedata> must be separated from what comes before it by a space',
    ],
    ['<facedata a=1/>', '#1:1:13: is not well-formed XML: the value of attribute a of <facedata> must be in quotes'],
    ['<facedata/ >', '#1:1:10: is not well-formed XML: "/" in the <facedata> tag must be followed by ">"'],
    [
      '<facedata>\u0001</facedata>',
      '#1:1:11: is not well-formed XML: contains the character "\\u0001" (U+0001), which XML does not allow',
    ],
    [
      '<facedata>\ud800</facedata>',
      '#1:1:11: is not well-formed XML: contains the character "\\ud800" (U+D800), which XML does not allow',
    ],
    [
      '<?XML version="1.0"?><facedata/>',
      '#1:1:1: is not well-formed XML: <?XML is not allowed: the name xml is reserved (an XML declaration is <?xml …?>, at the very start of the file)',
    ],
    [
      '<facedata></a></facedata>',
      "#1:1:11: is not well-formed XML: Expected closing tag 'facedata' (opened in line 1, col 1) instead of closing tag 'a'.",
    ],
    ['</facedata>', '#1:1:1: is not well-formed XML: the end tag </facedata> closes no element'],
    // Refused by the reader, located: a repeated attribute, and text, which Facedata never holds.
    ['<facedata a="1" a="2"/>', '#1:1:1: <facedata> has the attribute a twice'],
    ['<facedata>]]></facedata>', '#1:1:1: <facedata> contains text "]]>"; Facedata elements hold only elements'],
  ];

  it.each(refused)('%j', (xml, message) => {
    expect(problems(xml)[0]).toBe(message);
  });

  it('reads only XML white space as white space: a number padded with U+00A0 is no number, U+00A0 between elements is text', () => {
    expect(problems('<facedata>\n<feature zindex="\u00a01"/></facedata>')).toEqual([
      '#1:2:1: <feature> attribute zindex="\\u00a01" is not a number',
    ]);
    expect(problems('<facedata><feature zindex="1\u2003"/></facedata>')).toEqual([
      '#1:1:11: <feature> attribute zindex="1\\u2003" is not a number',
    ]);
    expect(problems('<facedata>\u00a0</facedata>')).toEqual([
      '#1:1:1: <facedata> contains text "\\u00a0"; Facedata elements hold only elements',
    ]);
    // XML white space around a value is trimmed, as it always was.
    expect(readFacedata(['<facedata><feature zindex=" \t2\r\n"/></facedata>']).features[0]!.zindex).toBe(2);
  });

  it('reads attribute values as XML does: tab, CR LF and LF become spaces; references do not', () => {
    const label = (value: string): string | undefined =>
      readFacedata([`<facedata><emotion id="e" label="${value}"/></facedata>`]).emotions[0]!.label;
    expect(label('a\tb\r\nc\nd\re')).toBe('a b c d e');
    expect(label('a&#9;b&#10;c')).toBe('a\tb\nc');
    expect(label('\u00a0a\u00a0')).toBe('\u00a0a\u00a0');
  });

  it('accepts what is well-formed: declaration, DOCTYPE, comments, PIs, CDATA white space, CR LF, a byte order mark', () => {
    const xml =
      '\ufeff<?xml version="1.0" encoding="UTF-8" standalone="no"?>\r\n<!DOCTYPE facedata PUBLIC "-//x//EN" "facedata.dtd" [\r\n  <!ATTLIST feature zindex CDATA "1>2">\r\n  <?pi x?><!-- c -->\r\n]>\r\n<!-- before -->\r\n<facedata>\r\n  <?pi?><![CDATA[ \t ]]>\r\n  <feature\r\n    zindex = \'3\' />\r\n</facedata >\r\n<?after?><!-- after -->\r\n';
    const face = readFacedata([xml]);
    expect(face.features.map((f) => [f.zindex, f.loc.line, f.loc.column])).toEqual([[3, 9, 3]]);
  });

  // libxml2 (xmllint's library, helpers/libxml2.ts) as a second opinion on the cases above: what
  // it refuses, the reader refuses; what it accepts, the reader reads (text aside, which Facedata forbids).
  it('agrees with libxml2 on which of these files are well-formed XML', () => {
    const wellFormed = (xml: string): boolean => wellFormedErrors(xml, 'f.xml') === '';
    // (Lone surrogates cannot be encoded as UTF-8, and libxml2 reads a repeated attribute and
    // "]]>" in text as errors too, so all but those are compared.)
    for (const [xml] of refused.filter(([x]) => !x.includes('\ud800')))
      expect(wellFormed(xml), JSON.stringify(xml)).toBe(false);
    expect(wellFormed('<facedata><feature zindex="\u00a01"/></facedata>')).toBe(true);
  });
});

describe('5. readFacedata and parseFacedata check their argument', () => {
  const forms = 'an XML string or an object { xml: string, url?: string }';
  const cases: [unknown, string][] = [
    [null, `Facedata sources must be an array, each item ${forms}; got null`],
    [undefined, `Facedata sources must be an array, each item ${forms}; got undefined`],
    ['<facedata/>', `Facedata sources must be an array, each item ${forms}; got a string`],
    [{ xml: '<facedata/>' }, `Facedata sources must be an array, each item ${forms}; got an object`],
    [[{ xml: 42 }], `Facedata source 0 (sources[0]) must be ${forms}; its xml is a number`],
    [
      ['<facedata/>', Buffer.from('<facedata/>')],
      `Facedata source 1 (sources[1]) must be ${forms}; got a Buffer of bytes (decode it first, e.g. new TextDecoder().decode(bytes))`,
    ],
    [
      [new Uint8Array(4)],
      `Facedata source 0 (sources[0]) must be ${forms}; got a Uint8Array of bytes (decode it first, e.g. new TextDecoder().decode(bytes))`,
    ],
    [
      [{ xml: '<facedata/>', url: 42 }],
      'Facedata source 0 (sources[0]) has a url that is a number; a url is a string, or left out',
    ],
    [
      [{ xml: '<facedata/>', url: null }],
      'Facedata source 0 (sources[0]) has a url that is null; a url is a string, or left out',
    ],
    [[null], `Facedata source 0 (sources[0]) must be ${forms}; got null`],
    [[42], `Facedata source 0 (sources[0]) must be ${forms}; got a number`],
    [[['<facedata/>']], `Facedata source 0 (sources[0]) must be ${forms}; got an array`],
    // eslint-disable-next-line no-sparse-arrays
    [['<facedata/>', , '<facedata/>'], `Facedata source 1 (sources[1]) must be ${forms}; got undefined`],
  ];

  it.each(cases)('%o', (sources, message) => {
    expect(() => readFacedata(sources as never)).toThrow(new TypeError(message));
    // parseFacedata checks its argument itself (src/core/check.ts), in its own words, naming the same source.
    const index = /\(sources\[\d+\]\)/.exec(message)?.[0].slice(1, -1);
    expect(() => parseFacedata(sources as never)).toThrow(
      index ? expect.objectContaining({ name: 'TypeError', message: expect.stringContaining(index) }) : TypeError,
    );
  });

  it('a source with a url that is no string is refused before anything is drawn from it', () => {
    expect(() => renderSVG(parseFacedata([{ xml: '<facedata/>', url: 42 } as never]))).toThrow(TypeError);
    // An empty list is an empty face, as before; strings and objects mix.
    expect(readFacedata([]).features).toEqual([]);
    expect(
      readFacedata(['<facedata><feature/></facedata>', { xml: '<facedata><feature/></facedata>', url: 'b.xml' }])
        .features,
    ).toHaveLength(2);
  });
});
