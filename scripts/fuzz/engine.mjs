// One fuzz case: mutate the files, then parse + evaluate + renderSVG. Every outcome must be a
// success with finite geometry and a well-formed SVG without NaN, script or event handlers,
// or a FacedataError that names a file, a line and a message. Anything else is a failure.
// Shared by the CLI (scripts/fuzz.mjs, which runs cases in worker threads with a time and
// memory limit) and the unit test (tests/unit/fuzz.test.ts, in-process).
import { XMLValidator } from 'fast-xml-parser';
import { elementExtent, mutate, rng, tags } from './mutate.mjs';

const EMOTION_SETS = [
  {},
  { joy: 1 },
  { anger: 0.75, fear: 0.25 },
  { surprise: 0.5, sadness: 1, disgust: 0.3 },
  'all',
  'sides',
  'expressions',
];

/** The mutated sources of case `seed` (the same seed gives the same case). */
export function caseFor(files, seed) {
  return mutate(files, rng(seed));
}

/** Returns { outcome: 'accepted' | 'rejected' } or { failure: reason }. */
export function checkCase(lib, sources) {
  let face;
  try {
    face = lib.parseFacedata(sources);
  } catch (err) {
    if (!(err instanceof lib.FacedataError))
      return { failure: `threw ${err?.name ?? typeof err}: ${err?.message ?? err}` };
    if (!err.errors.length) return { failure: 'FacedataError with no problems listed' };
    for (const p of err.errors) {
      if (typeof p.file !== 'string' || !p.file) return { failure: `problem without a file: ${JSON.stringify(p)}` };
      if (!Number.isInteger(p.line) || p.line < 0) return { failure: `problem without a line: ${JSON.stringify(p)}` };
      if (!p.message) return { failure: `problem without a message: ${JSON.stringify(p)}` };
    }
    return { outcome: 'rejected' };
  }
  for (const base of EMOTION_SETS) {
    // Every channel at once; each channel on alternating sides (exaggerated); every expression.
    const set =
      base === 'all'
        ? Object.fromEntries(face.channels.map((k) => [k, 1]))
        : base === 'sides'
          ? Object.fromEntries(
              face.channels.map((k, i) => [`${k}.${i % 2 ? 'left' : 'right'}`, 1 - i / (2 * face.channels.length)]),
            )
          : base === 'expressions'
            ? Object.fromEntries(face.expressions.map((k) => [k, 1]))
            : Object.fromEntries(Object.entries(base).filter(([k]) => face.emotions.includes(k)));
    const options = base === 'all' ? { debug: true } : base === 'sides' ? { exaggeration: 2 } : {};
    let g, svg;
    try {
      g = lib.evaluate(face, set, options);
      svg = lib.renderSVG(face, set, options);
    } catch (err) {
      return { failure: `evaluate/render of ${JSON.stringify(set)} threw ${err?.name}: ${err?.message}` };
    }
    const bad = nonFinite(g);
    if (bad) return { failure: `non-finite geometry at ${bad} for ${JSON.stringify(set)}` };
    const notFinite = numericText(svg).match(/NaN|Infinity/);
    if (notFinite) return { failure: `SVG contains ${notFinite[0]} for ${JSON.stringify(set)}` };
    const unsafe = unsafeSvg(svg);
    if (unsafe) return { failure: `SVG ${unsafe} for ${JSON.stringify(set)}` };
  }
  return { outcome: 'accepted' };
}

/** The attribute values that hold numbers (not ids, classes, URLs or the face's names: a segment may be called "Infinity"). */
function numericText(svg) {
  let out = '';
  for (const m of svg.matchAll(/\s([\w:-]+)="([^"]*)"/g))
    if (!/^(?:data-.*|href|class|id)$/.test(m[1])) out += ` ${m[2]}`;
  return out;
}

/** What is wrong with a rendered SVG document, or null: malformed, script, handlers, foreign content. */
function unsafeSvg(svg) {
  const valid = XMLValidator.validate(svg);
  if (valid !== true) return `is not well-formed XML: ${valid.err.msg} (line ${valid.err.line})`;
  if (/<(?:script|foreignObject|iframe|object|embed)\b/i.test(svg)) return 'contains a script or foreign element';
  if (/\son[a-z]+\s*=/i.test(svg)) return 'contains an event handler attribute';
  if (/url\(\s*(?!#)/i.test(svg)) return 'contains a url() that is not a local reference';
  return null;
}

function nonFinite(v, path = '') {
  if (typeof v === 'number') return Number.isFinite(v) ? null : path;
  if (v && typeof v === 'object') {
    for (const [k, x] of Object.entries(v)) {
      const bad = nonFinite(x, `${path}.${k}`);
      if (bad) return bad;
    }
  }
  return null;
}

/** The failure reason for a finished case, or null (a case slower than maxCaseMs fails too). */
export function judge(result, ms, maxCaseMs) {
  return result.failure ?? (ms > maxCaseMs ? `took ${ms.toFixed(0)} ms (limit ${maxCaseMs})` : null);
}

/**
 * Runs `runs` cases from `seed`, in-process. Case i uses seed + i, so any case replays alone.
 * Returns { runs, accepted, rejected, failures: [{ seed, applied, reason, sources }], slowest }.
 */
export function fuzz(lib, files, { runs = 200, seed = 1, maxCaseMs = 2000 } = {}) {
  const failures = [];
  const counts = { accepted: 0, rejected: 0 };
  let slowest = 0;
  for (let i = 0; i < runs; i++) {
    const caseSeed = seed + i;
    const { sources, applied } = caseFor(files, caseSeed);
    const t0 = performance.now();
    const result = checkCase(lib, sources);
    const ms = performance.now() - t0;
    slowest = Math.max(slowest, ms);
    const reason = judge(result, ms, maxCaseMs);
    if (reason) failures.push({ seed: caseSeed, applied, reason, sources });
    else counts[result.outcome]++;
  }
  return { runs, ...counts, failures, slowest };
}

/** The kind of a failure, for minimising: its reason without numbers, names and quoted parts. */
export function failureKind(reason) {
  return String(reason)
    .replace(/"[^"]*"|\{[^}]*\}|\d+(?:\.\d+)?/g, '…')
    .slice(0, 80);
}

/**
 * Shrinks a failing case while it still fails the same way: drops whole files (when the
 * others still fail), then elements, then attributes, greedily. In-process: not for hangs.
 * Returns the smaller sources (the input itself when nothing could go).
 */
export function minimize(lib, sources, reason, { maxChecks = 3000 } = {}) {
  const kind = failureKind(reason);
  let checks = 0;
  const fails = (s) => {
    checks++;
    const r = checkCase(lib, s);
    return r.failure !== undefined && failureKind(r.failure) === kind;
  };
  let cur = sources.map((s) => ({ ...s }));
  for (let i = cur.length - 1; i >= 0 && cur.length > 1; i--) {
    const without = cur.filter((_, k) => k !== i);
    if (fails(without)) cur = without;
  }
  // Elements, attributes (not the XML declaration's), comments and blank lines.
  const pieces = (xml) => [
    ...elementExtents(xml),
    ...[...xml.matchAll(/\s[A-Za-z_][\w-]*="[^"]*"/g)]
      .filter((m) => xml.lastIndexOf('<?', m.index) <= xml.lastIndexOf('>', m.index))
      .map((m) => [m.index, m.index + m[0].length]),
    ...[...xml.matchAll(/<!--[\s\S]*?-->|\n\s*\n/g)].map((m) => [m.index, m.index + m[0].length]),
  ];
  for (let changed = true; changed && checks < maxChecks;) {
    changed = false;
    for (let i = 0; i < cur.length && checks < maxChecks; i++) {
      // Largest pieces first: a dropped <feature> saves more checks than its points.
      const cuts = pieces(cur[i].xml).sort((a, b) => b[1] - b[0] - (a[1] - a[0]));
      for (const [a, b] of cuts) {
        if (checks >= maxChecks) break;
        const xml = cur[i].xml;
        if (b > xml.length) continue;
        const next = cur.map((s, k) => (k === i ? { ...s, xml: xml.slice(0, a) + xml.slice(b) } : s));
        if (fails(next)) {
          cur = next;
          changed = true;
          break; // offsets moved: recompute the pieces
        }
      }
    }
  }
  return cur;
}

/** Every element's extent but the root's, in document order (unclosed ones left out). */
function elementExtents(xml) {
  return tags(xml)
    .filter((t) => t.name !== 'facedata')
    .map((t) => elementExtent(xml, t))
    .filter((e) => e !== null);
}
