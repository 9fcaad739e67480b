// The study's faces, loaded and checked when the server starts, as the study file is: a
// built-in face by name, a person of the built-in face (its identity's short code, made with
// createFace), or Facedata files beside the study file (found, at most
// MAX_FACE_FILE bytes, read without error, overlays only at relative paths), and every
// stimulus's emotions or mood shown by its face. A problem names the study file's place and,
// for a face file, the file's own line and column. What a trial shows travels to the page as
// numbers in the face's channel order (trialValues), never as emotion names.
import { readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize, sep } from 'node:path';
import {
  BUILT_IN_FACES,
  createFace,
  emotionValues,
  getBuiltInFace,
  moodToEmotions,
  parseFacedata,
  type BuiltInFaceName,
  type Face,
} from 'grimace-face';
import { facePath, locate, readablePath, sortProblems, StudyFileError, type Report } from './read.js';
import type { EmotionSet, FaceSource, Study, Trial } from './types.js';

/** The largest Facedata file a study may use: a face is tens of kilobytes. */
export const MAX_FACE_FILE = 2 * 1024 * 1024;

/** One key per distinct face of a study. */
export function faceKey(f: FaceSource): string {
  return 'builtin' in f
    ? `builtin:${f.builtin}`
    : 'identity' in f
      ? `identity:${f.identity}`
      : `facedata:${f.facedata.join(' ')}`;
}

/** A study's faces by faceKey. */
export type StudyFaces = ReadonlyMap<string, Face>;

/** A face's file, relative to the study's folder, never outside it. */
function fileIn(dir: string, rel: string): string | undefined {
  const file = normalize(join(dir, rel));
  return file.startsWith(dir.endsWith(sep) ? dir : dir + sep) ? file : undefined;
}

function isFile(file: string | undefined): boolean {
  try {
    return file !== undefined && statSync(file).isFile();
  } catch {
    return false;
  }
}

/** Loads one face; a problem is reported at `path` and undefined returned. */
async function loadFace(
  source: FaceSource,
  filesDir: string | undefined,
  path: string,
  report: Report,
): Promise<Face | undefined> {
  const where = readablePath(path);
  if ('builtin' in source) {
    if (!(BUILT_IN_FACES as readonly string[]).includes(source.builtin)) return undefined; // reported by read.ts
    return getBuiltInFace(source.builtin as BuiltInFaceName);
  }
  if ('identity' in source) {
    try {
      return await createFace(source.identity);
    } catch (e) {
      report(path, `${where}: the person ${JSON.stringify(source.identity)} cannot be made: ${(e as Error).message}`);
      return undefined;
    }
  }
  if (!filesDir) {
    report(
      path,
      `${where}: a face of Facedata files needs the study file's folder (start the server with --study FILE)`,
    );
    return undefined;
  }
  const sources: { xml: string; url: string }[] = [];
  for (const rel of source.facedata) {
    const file = fileIn(filesDir, rel);
    let size = -1;
    try {
      if (file) size = statSync(file).isFile() ? statSync(file).size : -1;
    } catch {
      // missing: said below
    }
    if (!file || size < 0) {
      report(path, `${where}: the face file ${JSON.stringify(rel)} is not there (looked in ${filesDir})`);
      return undefined;
    }
    if (size > MAX_FACE_FILE) {
      report(
        path,
        `${where}: the face file ${JSON.stringify(rel)} is ${(size / 1048576).toFixed(1)} MB; a Facedata file may be at most ${MAX_FACE_FILE / 1048576} MB`,
      );
      return undefined;
    }
    sources.push({ xml: readFileSync(file, 'utf8'), url: rel });
  }
  let face: Face;
  try {
    face = parseFacedata(sources);
  } catch (e) {
    // A FacedataError's message lists each problem as file:line:column: message.
    report(path, `${where}: the face cannot be read:\n  ${(e as Error).message.split('\n').join('\n  ')}`);
    return undefined;
  }
  for (const o of face.definition.overlays) {
    const loc = (o as { loc?: { file: string; line: number; column: number } }).loc;
    const at = loc ? `${loc.file}:${loc.line}:${loc.column}: ` : '';
    // The renderer draws overlays from relative paths only; anything else would show a different face.
    if (/^[a-z][a-z0-9+.-]*:/i.test(o.url) || o.url.startsWith('/') || o.url.startsWith('\\')) {
      report(
        path,
        `${where}: ${at}overlay ${JSON.stringify(o.id)} has the URL ${JSON.stringify(o.url.slice(0, 60))}; an overlay is an image at a path relative to its Facedata file`,
      );
      return undefined;
    }
    // A missing image would show the face without it (a bald face): the file must be there.
    const rel = join(dirname(loc?.file ?? source.facedata[0]!), o.url);
    const tries = /\.(svg|png)$/i.test(o.url) ? [rel] : [`${rel}.svg`, `${rel}.png`];
    if (!tries.some((t) => isFile(fileIn(filesDir, t)))) {
      report(
        path,
        `${where}: ${at}overlay ${JSON.stringify(o.id)}: its image ${tries.map((t) => JSON.stringify(t)).join(' or ')} is not there (looked in ${filesDir})`,
      );
      return undefined;
    }
  }
  return face;
}

/** The mood's emotions that the face defines (what the element's `mood` shows on it). */
function moodForFace(face: Face, valence: number, arousal: number): EmotionSet {
  return Object.fromEntries(
    Object.entries(moodToEmotions(valence, arousal)).filter(([name]) => face.channelIndex.has(name)),
  );
}

/** What a face cannot show of a presentation (its emotions, or its mood), or undefined. */
function shownProblem(
  face: Face,
  emotions: EmotionSet,
  mood: readonly [number, number] | undefined,
): string | undefined {
  if (mood && Object.keys(emotions).length === 0) {
    return Object.keys(moodForFace(face, mood[0], mood[1])).length
      ? undefined
      : 'the face defines none of the emotions this mood is made of';
  }
  try {
    emotionValues(face, emotions);
    return undefined;
  } catch (e) {
    return (e as Error).message;
  }
}

/** Loads every face of the study and checks every stimulus and attention check against its face. */
export async function checkFaces(
  study: Study,
  raw: RawFaces,
  filesDir: string | undefined,
  report: Report,
): Promise<StudyFaces> {
  const faces = new Map<string, Face>();
  const failed = new Set<string>();
  const faceOf = async (source: FaceSource, path: string): Promise<Face | undefined> => {
    const key = faceKey(source);
    if (failed.has(key)) return undefined;
    let face = faces.get(key);
    if (!face) {
      face = await loadFace(source, filesDir, path, report);
      if (!face) {
        failed.add(key);
        return undefined;
      }
      faces.set(key, face);
    }
    return face;
  };
  const items = [
    ...study.stimuli.map((s, i) => ({ s, own: `/stimuli/${i}`, raw: raw.stimuli[i]!, what: `stimuli[${i}]` })),
    ...study.attentionChecks.map((s, i) => ({
      s: { ...s, mood: undefined },
      own: `/attentionChecks/${i}`,
      raw: raw.attentionChecks?.[i] ?? {},
      what: `attentionChecks[${i}]`,
    })),
  ];
  for (const { s, own, raw: r, what } of items) {
    const face = await faceOf(s.face, facePath(r, own, raw.defaults));
    if (!face) continue;
    const why = shownProblem(face, s.emotions, s.mood);
    const label =
      'builtin' in s.face
        ? `the built-in face "${s.face.builtin}"`
        : 'identity' in s.face
          ? `the person ${s.face.identity}`
          : `the face ${s.face.facedata.join(' + ')}`;
    // The default face's emotions were checked with the file (read.ts), in the same words.
    if (why && !('builtin' in s.face && s.face.builtin === 'default'))
      report(
        `${own}/${s.mood && !Object.keys(s.emotions).length ? 'mood' : 'emotions'}`,
        `${what}: ${label} cannot show this: ${why}`,
      );
  }
  return faces;
}

/** The parts of the raw file checkFaces needs to place its problems. */
export interface RawFaces {
  readonly defaults?: { identity?: unknown };
  readonly stimuli: readonly { face?: unknown; identity?: unknown }[];
  readonly attentionChecks?: readonly { face?: unknown; identity?: unknown }[];
}

/** Reads a study file's text and loads and checks its faces. Throws StudyFileError with every problem. */
export async function readStudyWithFaces(
  text: string,
  file: string,
  filesDir: string | undefined,
): Promise<{ study: Study; faces: StudyFaces }> {
  const read = locate(text, file);
  if (read.problems.length) throw new StudyFileError(sortProblems(read.problems));
  const raw = JSON.parse(text) as RawFaces;
  const faces = await checkFaces(read.study, raw, filesDir, read.report);
  if (read.problems.length) throw new StudyFileError(sortProblems(read.problems));
  return { study: read.study, faces };
}

/** Decimal places sent for each value: finer than any drawing shows. */
const PLACES = 1e6;

/**
 * What a trial shows as numbers: the face's values per channel and side (left side of every
 * channel, then the right; face.channels order), as the library's emotionValues lays them out.
 * A mood is turned into the face's emotions first. The page turns them back with the face it has
 * loaded (the same channels), so no name travels.
 */
export function trialValues(face: Face, trial: Pick<Trial, 'emotions' | 'mood'>): number[] {
  const set =
    trial.mood && Object.keys(trial.emotions).length === 0
      ? moodForFace(face, trial.mood[0], trial.mood[1])
      : trial.emotions;
  return Array.from(emotionValues(face, set), (v) => Math.round(v * PLACES) / PLACES);
}
