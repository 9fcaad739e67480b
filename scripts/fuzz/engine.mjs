// One fuzz case: mutate the files, then parse + evaluate + renderSVG. Every outcome must be a
// success with finite geometry and an SVG without NaN, or a FacedataError that names a file,
// a line and a message. Anything else is a failure.
import { mutate, rng } from './mutate.mjs';

const EMOTION_SETS = [{}, { joy: 1 }, { anger: 0.75, fear: 0.25 }, { surprise: 0.5, sadness: 1, disgust: 0.3 }];

/** Returns { outcome: 'accepted' | 'rejected' } or { failure: reason }. */
export function checkCase(lib, sources) {
  let face;
  try {
    face = lib.parseFacedata(sources);
  } catch (err) {
    if (!(err instanceof lib.FacedataError)) return { failure: `threw ${err?.name ?? typeof err}: ${err?.message ?? err}` };
    if (!err.errors.length) return { failure: 'FacedataError with no problems listed' };
    for (const p of err.errors) {
      if (typeof p.file !== 'string' || !p.file) return { failure: `problem without a file: ${JSON.stringify(p)}` };
      if (!Number.isInteger(p.line) || p.line < 0) return { failure: `problem without a line: ${JSON.stringify(p)}` };
      if (!p.message) return { failure: `problem without a message: ${JSON.stringify(p)}` };
    }
    return { outcome: 'rejected' };
  }
  for (const base of EMOTION_SETS) {
    const set = Object.fromEntries(Object.entries(base).filter(([k]) => face.emotions.includes(k)));
    let g, svg;
    try {
      g = lib.evaluate(face, set);
      svg = lib.renderSVG(face, set);
    } catch (err) {
      return { failure: `evaluate/render of ${JSON.stringify(set)} threw ${err?.name}: ${err?.message}` };
    }
    const bad = nonFinite(g);
    if (bad) return { failure: `non-finite geometry at ${bad} for ${JSON.stringify(set)}` };
    const bad2 = nonFiniteInSvg(svg);
    if (bad2) return { failure: `SVG has a non-finite number in ${bad2} for ${JSON.stringify(set)}` };
  }
  return { outcome: 'accepted' };
}

// Geometry attributes only: an id or label may well be the word "Infinity".
const NUMERIC_ATTRS = /\s(d|transform|viewBox|x|y|cx|cy|r|rx|ry|width|height|opacity|stroke-width|fill-opacity|stroke-opacity)="([^"]*)"/g;
function nonFiniteInSvg(svg) {
  for (const m of svg.matchAll(NUMERIC_ATTRS)) if (/NaN|Infinity/.test(m[2])) return `${m[1]}="${m[2].slice(0, 60)}"`;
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

/**
 * Runs `runs` cases from `seed`. Case i uses seed + i, so any case replays alone.
 * Returns { runs, ok, rejected, failures: [{ seed, applied, reason, sources }], slowest }.
 */
export function fuzz(lib, files, { runs = 200, seed = 1, maxCaseMs = 2000 } = {}) {
  const failures = [];
  const counts = { accepted: 0, rejected: 0 };
  let slowest = 0;
  for (let i = 0; i < runs; i++) {
    const caseSeed = seed + i;
    const { sources, applied } = mutate(files, rng(caseSeed));
    const t0 = performance.now();
    const result = checkCase(lib, sources);
    const ms = performance.now() - t0;
    slowest = Math.max(slowest, ms);
    const reason = result.failure ?? (ms > maxCaseMs ? `took ${ms.toFixed(0)} ms (limit ${maxCaseMs})` : null);
    if (reason) failures.push({ seed: caseSeed, applied, reason, sources });
    else counts[result.outcome]++;
  }
  return { runs, ...counts, failures, slowest };
}
