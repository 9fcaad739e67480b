// Seeded mutations of Facedata files: each returns a new list of { xml, url } sources.
// Text-level on purpose: the fuzzer must also produce what no XML library would write.

/** A small, fast, seedable PRNG (mulberry32). */
export function rng(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  next.int = (n) => Math.floor(next() * n);
  next.pick = (list) => list[next.int(list.length)];
  return next;
}

const NASTY_VALUES = [
  '',
  ' ',
  '-1',
  '-1e308',
  '1e308',
  '1e999',
  'NaN',
  'Infinity',
  '-Infinity',
  '0x',
  '0xZZZZZZ',
  '#12',
  'abc',
  'ünïcødé',
  '日本',
  '\u202e',
  '9'.repeat(400),
  '1'.repeat(20000),
  '0.5.5',
  '+',
  '1e-400',
  'true',
  'null',
  '&amp;',
  '&lt;script&gt;',
  'javascript:alert(1)',
  'data:text/html,<b>x</b>',
  '../../../etc/passwd',
  '7',
  '0',
  '2',
];

/** Start tags with their extents: { name, start, end (after '>'), selfClosing }. */
export function tags(xml) {
  const out = [];
  const re = /<([A-Za-z_][\w.-]*)\b[^<>]*?(\/?)>/g;
  for (let m; (m = re.exec(xml));)
    out.push({ name: m[1], start: m.index, end: re.lastIndex, selfClosing: m[2] === '/' });
  return out;
}

/** The extent of the element whose start tag is t: through its matching end tag (null: unclosed). */
export function elementExtent(xml, t) {
  if (t.selfClosing) return [t.start, t.end];
  const re = new RegExp(`<(/?)${t.name}\\b[^<>]*?(/?)>`, 'g');
  re.lastIndex = t.end;
  let depth = 1;
  for (let m; (m = re.exec(xml));) {
    if (m[1]) depth--;
    else if (!m[2]) depth++;
    if (depth === 0) return [t.start, re.lastIndex];
  }
  return null;
}

/** A random element's extent (an unclosed one: its start tag). */
function randomElement(xml, r) {
  const all = tags(xml).filter((t) => t.name !== 'facedata');
  if (!all.length) return null;
  const t = r.pick(all);
  return elementExtent(xml, t) ?? [t.start, t.end];
}

const splice = (s, a, b, insert = '') => s.slice(0, a) + insert + s.slice(b);

export const MUTATIONS = {
  deleteElement(xml, r) {
    const e = randomElement(xml, r);
    return e ? splice(xml, e[0], e[1]) : xml;
  },
  duplicateElement(xml, r) {
    const e = randomElement(xml, r);
    return e ? splice(xml, e[1], e[1], xml.slice(e[0], e[1])) : xml;
  },
  moveElement(xml, r) {
    const e = randomElement(xml, r);
    if (!e) return xml;
    const piece = xml.slice(e[0], e[1]);
    const rest = splice(xml, e[0], e[1]);
    const at = r.pick(tags(rest)) ?? { start: 0 };
    return splice(rest, at.start, at.start, piece);
  },
  setAttribute(xml, r) {
    const attrs = [...xml.matchAll(/\s([A-Za-z_][\w-]*)="([^"]*)"/g)];
    if (!attrs.length) return xml;
    const m = r.pick(attrs);
    const value = r.pick(NASTY_VALUES).replace(/"/g, '&quot;').replace(/</g, '&lt;');
    const at = m.index + m[0].indexOf('"') + 1;
    return splice(xml, at, at + m[2].length, value);
  },
  // Valid but extreme numbers: these pass validation and reach evaluate and render.
  perturbNumber(xml, r) {
    const nums = [...xml.matchAll(/="(-?\d+(?:\.\d+)?)"/g)];
    if (!nums.length) return xml;
    const m = r.pick(nums);
    const v = r.pick([
      '0',
      '-0',
      '1e6',
      '-1e6',
      '1e200',
      '-1e200',
      '1e-300',
      String(-Number(m[1])),
      String(Number(m[1]) * 1000),
    ]);
    const at = m.index + 2;
    return splice(xml, at, at + m[1].length, v);
  },
  // Edge values inside the accepted range (±1e6): zero-length splines, zero widths and
  // variances, x0 = x1, denormals, negative exponents. These reach the core and the renderer.
  edgeNumber(xml, r) {
    const nums = [...xml.matchAll(/="(-?\d+(?:\.\d+)?)"/g)];
    if (!nums.length) return xml;
    const v = r.pick([
      '0',
      '-0',
      '1e6',
      '-1e6',
      '999999.9999999',
      '1e-300',
      '5e-324',
      '-5e-324',
      '1e-7',
      '-1',
      '0.5',
      '1',
      '2',
      '-2',
      '3',
    ]);
    // Several at once, so that neighbours (x0 and x1, a point and the next) can coincide.
    let out = xml;
    for (let k = 1 + r.int(4); k > 0; k--) {
      const all = [...out.matchAll(/="(-?\d+(?:\.\d+)?)"/g)]; // fewer each time: '1e-7' is not matched
      if (!all.length) break;
      const m = all[r.int(all.length)];
      out = splice(out, m.index + 2, m.index + 2 + m[1].length, v);
    }
    return out;
  },
  deleteAttribute(xml, r) {
    const attrs = [...xml.matchAll(/\s[A-Za-z_][\w-]*="[^"]*"/g)];
    if (!attrs.length) return xml;
    const m = r.pick(attrs);
    return splice(xml, m.index, m.index + m[0].length);
  },
  dropRef(xml, r) {
    const refs = [...xml.matchAll(/ref="([^"]*)"/g)];
    if (!refs.length) return xml;
    const m = r.pick(refs);
    return splice(xml, m.index, m.index + m[0].length, r() < 0.5 ? 'ref="nowhere"' : 'x="1"');
  },
  cutShort(xml, r) {
    return xml.slice(0, r.int(xml.length));
  },
  swapAttributeValues(xml, r) {
    const attrs = [...xml.matchAll(/\s[A-Za-z_][\w-]*="([^"]*)"/g)];
    if (attrs.length < 2) return xml;
    let [a, b] = [r.pick(attrs), r.pick(attrs)];
    if (a.index > b.index) [a, b] = [b, a];
    if (a.index === b.index) return xml;
    const at = (m) => m.index + m[0].indexOf('"') + 1;
    return splice(splice(xml, at(b), at(b) + b[1].length, a[1]), at(a), at(a) + a[1].length, b[1]);
  },
  // What hand-edited or hostile files contain: declarations, entities, deep nesting, long
  // values, text, CDATA, comments, processing instructions, repeated attributes.
  insertMarkup(xml, r) {
    const at = r.pick(tags(xml)) ?? { start: 0, end: 0 };
    const piece = r.pick([
      () => '<!DOCTYPE facedata [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;">]>',
      () => '<!DOCTYPE facedata SYSTEM "file:///etc/passwd">',
      () => '<!DOCTYPE facedata [<!ENTITY x SYSTEM "http://127.0.0.1:9/x">]>',
      () => '<x>'.repeat(20 + r.int(30)) + '</x>'.repeat(r.int(50)),
      () => `<emotion id="long" label="${'x'.repeat(r.pick([9999, 10000, 10001, 100000]))}"/>`,
      () => 'stray text &amp; more',
      () => '<![CDATA[ ]]> <!-- ]]> --> <?pi data?>',
      () => '&unknown; &#0; &#xD800; &',
      () => '<feature zindex="1" zindex="2"/>',
      () => '<overlay id="o" url="javascript:alert(1)"/><overlay id="p" url="data:text/html,&lt;script&gt;"/>',
      () => '<emotion id="__proto__" label="constructor"/>',
      // The extensions: actions, expressions, sides.
      () =>
        `<action id="${r.pick(['AU12', 'AU1', 'joy', 'x.left', '__proto__', 'a'])}" label="${r.pick(NASTY_VALUES)}"/>`,
      () =>
        `<expression id="${r.pick(['doubt', 'wink', 'joy', 'e.right', 'x'])}" set="${r
          .pick([
            'AU12.left:1',
            'joy:2',
            'doubt:1',
            'AU12.up:1',
            'x:1 x:1',
            ' '.repeat(5000),
            'joy:1,'.repeat(2000),
            r.pick(NASTY_VALUES),
          ])
          .replace(/"/g, '&quot;')
          .replace(/</g, '&lt;')}"/>`,
      () =>
        '<action id="s"><addinfluence group="mouth" muscle="jaw" side="both"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence></action>',
      () =>
        '<action id="t"><addinfluence group="mouth" muscle="jaw" side="left"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1e6"/></mapping></addinfluence></action>',
    ])();
    return r() < 0.5 ? splice(xml, at.start, at.start, piece) : splice(xml, at.end, at.end, piece);
  },
  // Inputs that grow: what a quadratic pass or a limit that can be bypassed shows at once (a
  // case must stay fast: the fuzzer's per-case time limit catches super-linear reading).
  growRun(xml, r) {
    const at = r.int(xml.length + 1);
    const unit = r.pick([
      '<',
      'a',
      ' ',
      '&',
      '"',
      "'",
      '=',
      '/',
      '<a',
      '<!',
      '<?',
      '&#',
      '0',
      '.',
      ':',
      '\u00a0',
      '\u0000',
    ]);
    return splice(xml, at, at, unit.repeat(r.pick([1000, 20000, 100000, 400000]) / unit.length));
  },
  growName(xml, r) {
    const at = r.pick(tags(xml)) ?? { end: 0 };
    const name = 'a'.repeat(r.pick([5000, 80000, 300000]));
    return splice(
      xml,
      at.end,
      at.end,
      r.pick([`<${name}`, `<${name}>`, `</${name}>`, `<feature ${name}="1"/>`, `<point id="${name}"/>`]),
    );
  },
  growNesting(xml, r) {
    const at = r.pick(tags(xml)) ?? { end: 0 };
    const depth = r.pick([31, 32, 33, 1000, 100000]);
    return splice(xml, at.end, at.end, '<feature>'.repeat(depth) + (r() < 0.5 ? '</feature>'.repeat(depth) : ''));
  },
  growAttributes(xml, r) {
    const at = r.pick(tags(xml)) ?? { end: 0 };
    const count = r.pick([99, 100, 101, 5000, 100000]);
    return splice(
      xml,
      at.end,
      at.end,
      `<segment${Array.from({ length: count }, (_, i) => ` a${i}="${i}"`).join('')}/>`,
    );
  },
  growElements(xml, r) {
    const at = xml.lastIndexOf('</facedata>');
    // Past the limit (refused at once) and well under it: a face at the limit itself is valid and
    // takes seconds to render seven times over (tests/unit/facedata-hostile.test.ts reads one).
    const count = r.pick([20000, 50010, 200000]);
    const piece = r.pick(['<feature/>', '<overlay id="o" url="x.png"/>', '<!x/>', '<![x[ ]]>']);
    return at < 0 ? xml + piece.repeat(count) : splice(xml, at, at, piece.repeat(count));
  },
  unclosedConstruct(xml, r) {
    const at = r.int(xml.length + 1);
    return splice(
      xml,
      at,
      at,
      r.pick([
        '<!--',
        '<![CDATA[',
        '<?xml',
        '<!DOCTYPE facedata [',
        '<feature id="',
        "<feature id='",
        '<',
        '&amp',
        '<![',
        '<!',
      ]) + r.pick(['', 'x'.repeat(100000), ' '.repeat(100000)]),
    );
  },
  growSet(xml, r) {
    const at = r.pick(tags(xml)) ?? { end: 0 };
    const count = r.pick([1000, 50000]);
    return splice(
      xml,
      at.end,
      at.end,
      `<expression id="big" set="${r.pick(['joy:1 ', ' ', ':', 'AU12.left:0.5,', '%'])}${r.pick(['joy:1 ', ' ', ':', 'AU12.left:0.5,', '%']).repeat(count)}"/>`,
    );
  },
  flipBytes(xml, r) {
    const chars = [...xml];
    for (let k = 1 + r.int(8); k > 0; k--) chars[r.int(chars.length)] = String.fromCharCode(r.int(0x3000));
    return chars.join('');
  },
};

const NAMES = Object.keys(MUTATIONS);

/** 1–3 mutations on randomly chosen files. Returns { sources, applied: ['file: mutation', …] }. */
export function mutate(sources, r) {
  const out = sources.map((s) => ({ ...s }));
  const applied = [];
  for (let k = 1 + r.int(3); k > 0; k--) {
    const i = r.int(out.length);
    const name = r.pick(NAMES);
    out[i].xml = MUTATIONS[name](out[i].xml, r);
    applied.push(`${out[i].url ?? '#' + (i + 1)}: ${name}`);
  }
  return { sources: out, applied };
}
