// The golden renders' recipe, in one place: which faces, which emotion sets, which options.
// scripts/golden.mjs writes the goldens with it (against dist/), tests/unit/golden.test.ts checks
// them with it (against src/). Both pass in the library module, so this file imports none.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { basename, join } from 'node:path';

export const EMOTIONS = ['anger', 'joy', 'surprise', 'disgust', 'sadness', 'fear'];

/** Our own fixture faces: a directory name under tests/golden/fixtures/ and its files, read together in order. */
export const FIXTURES = [
  { id: 'full', files: ['full.xml'] },
  { id: 'minimal', files: ['minimal.xml'] },
  { id: 'two-files', files: ['two-files-a.xml', 'two-files-b.xml'] },
  { id: 'button-face', files: ['demo/button-face.xml'] },
];

/**
 * The 2009 example, relative to the repo root. CC BY-NC-SA: it and its renders are never
 * committed; only SHA-256 hashes of the renders are (tests/golden/reference-2009.json).
 */
export const REFERENCE = '../shared/reference/facedataexample.xml';

/** A file-name-safe form of a case name ('fear & dread-1' → 'fear_dread-1'). */
const safe = (s) => s.replace(/[^A-Za-z0-9.+-]+/g, '_');
const named = (set) =>
  Object.entries(set)
    .map(([k, v]) => `${k}-${v}`)
    .join('+');
const c = (name, set, options = {}) => ({ name: safe(name), set, options });

/** The built-in face: neutral, every emotion at four levels, every pair, uneven mixes, options. */
export function defaultCases() {
  const out = [c('neutral', {})];
  for (const e of EMOTIONS) for (const v of [0.25, 0.5, 0.75, 1]) out.push(c(`${e}-${v}`, { [e]: v }));
  for (let i = 0; i < EMOTIONS.length; i++) {
    for (let j = i + 1; j < EMOTIONS.length; j++) {
      const [a, b] = [EMOTIONS[i], EMOTIONS[j]];
      out.push(c(`${a}+${b}-0.75`, { [a]: 0.75, [b]: 0.75 }));
    }
  }
  for (const set of [
    { joy: 0.8, surprise: 0.3 },
    { anger: 0.6, disgust: 0.4, sadness: 0.2 },
    { fear: 0.9, sadness: 0.5, surprise: 0.25 },
  ])
    out.push(c(`mix-${named(set)}`, set));
  out.push(c('debug-neutral', {}, { debug: true }));
  out.push(c('debug-joy-1', { joy: 1 }, { debug: true }));
  out.push(c('css-sadness-0.75', { sadness: 0.75 }, { colorMode: 'css' }));
  out.push(c('theme-skin-anger-0.75', { anger: 0.75 }, { theme: { skin: '#c08a5b' } }));
  return out;
}

/** Any other face: neutral, each of its emotions at 0.5 and 1, debug neutral. */
export function faceCases(emotions) {
  const out = [c('neutral', {})];
  for (const e of emotions) for (const v of [0.5, 1]) out.push(c(`${e}-${v}`, { [e]: v }));
  out.push(c('debug-neutral', {}, { debug: true }));
  return out;
}

/** Facedata files as parseFacedata sources: { xml, url: their base name }. */
export function sources(paths) {
  return paths.map((p) => ({ xml: readFileSync(p, 'utf8'), url: basename(p) }));
}

function unique(cases, where) {
  const seen = new Set();
  for (const k of cases) {
    if (seen.has(k.name)) throw new Error(`golden cases: ${where} has two cases named ${k.name}`);
    seen.add(k.name);
  }
  return cases;
}

/**
 * The golden suites for a repo root, rendered with `lib` (dist/grimace-face.js or src/index.ts):
 * [{ id, dir (relative to tests/golden/), face(), cases: [{ name, set, options }] }].
 * The reference suite is { id: 'reference-2009', path, face(), cases(face) }: its cases come from
 * its emotions, so reading it waits until the caller knows the file is there.
 */
export function goldenSuites(lib, root) {
  const suites = [
    { id: 'default', dir: 'default', face: () => lib.getDefaultFace(), cases: unique(defaultCases(), 'default') },
  ];
  for (const f of FIXTURES) {
    const face = lib.parseFacedata(sources(f.files.map((p) => join(root, 'tests/fixtures', p))));
    suites.push({ id: f.id, dir: `fixtures/${f.id}`, face: () => face, cases: unique(faceCases(face.emotions), f.id) });
  }
  const path = join(root, REFERENCE);
  const reference = {
    id: 'reference-2009',
    path,
    face: () => lib.parseFacedata(sources([path])),
    cases: (face) => unique(faceCases(face.emotions), 'reference-2009'),
  };
  return { suites, reference };
}

/** One case's SVG, with the ids the goldens were made with (renderSVG's default prefix is new on every call). */
export const render = (lib, face, k) => lib.renderSVG(face, k.set, { idPrefix: 'g', ...k.options });

/** The hex SHA-256 of a render's UTF-8 bytes (what reference-2009.json holds). */
export const sha256 = (svg) => createHash('sha256').update(svg, 'utf8').digest('hex');
