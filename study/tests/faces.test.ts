// The study's faces are loaded and checked at start, like the study file: a built-in face by
// name, and Facedata files beside the study file. Every way a custom face could show something
// other than what is recorded is refused with the study file's place and the face file's own.
import { copyFileSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { getDefaultFace } from 'grimace-face';
import { faceKey, MAX_FACE_FILE, readStudyWithFaces, trialValues } from '../src/study/faces.js';
import { StudyFileError, type StudyProblem } from '../src/study/read.js';
import { planTrials } from '../src/study/trials.js';
import { REPO_DIR } from '../src/paths.js';
import { smallStudy } from './support/studies.js';

const dir = mkdtempSync(join(tmpdir(), 'study-faces-'));
/** The built-in face's files, in its order (facedata/index.json). */
const FILES: string[] = JSON.parse(readFileSync(join(REPO_DIR, 'facedata/index.json'), 'utf8')).files;
for (const f of [...FILES, 'hair.svg']) copyFileSync(join(REPO_DIR, 'facedata', f), join(dir, f));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const custom = (files = FILES) => ({ facedata: files });

async function refused(text: string): Promise<StudyProblem[]> {
  try {
    await readStudyWithFaces(text, 'study.json', dir);
  } catch (e) {
    expect(e).toBeInstanceOf(StudyFileError);
    return [...(e as StudyFileError).errors];
  }
  throw new Error('expected the study to be refused');
}

describe('faces by name', () => {
  it('"rosa" and "default" load; "builtin" is the default face', async () => {
    const text = smallStudy({
      stimuli: [
        { id: 'a', emotions: { joy: 1 }, face: 'rosa' },
        { id: 'b', emotions: { fear: 1 }, face: 'builtin' },
        { id: 'c', emotions: { anger: 1 } },
      ],
    });
    const { study, faces } = await readStudyWithFaces(text, 'study.json', dir);
    expect(study.stimuli.map((s) => s.face)).toEqual([
      { builtin: 'rosa' },
      { builtin: 'default' },
      { builtin: 'default' },
    ]);
    expect([...faces.keys()].sort()).toEqual(['builtin:default', 'builtin:rosa']);
    expect(faces.get('builtin:default')).toBe(getDefaultFace());
    expect(faces.get('builtin:rosa')).not.toBe(getDefaultFace());
  });

  it('an unknown name is refused at its place', async () => {
    const text = smallStudy({ stimuli: [{ id: 'a', emotions: { joy: 1 }, face: 'rosaa' }] });
    const [p] = await refused(text);
    expect(p!.message).toMatch(/stimuli\[0\]\.face: "rosaa" is not a built-in face; use one of "default", "rosa"/);
    expect(p!.line).toBe(text.split('\n').findIndex((l) => l.includes('"rosaa"')) + 1);
  });
});

describe('custom faces are checked at start', () => {
  it('a good one loads, and its trials carry values in its channel order', async () => {
    const text = smallStudy({ defaults: { face: custom() } });
    const { study, faces } = await readStudyWithFaces(text, 'study.json', dir);
    const face = faces.get(faceKey(custom()))!;
    expect(face.channels).toEqual(getDefaultFace().channels);
    const trial = planTrials(study, 'p').find((t) => t.stimulusId === 'joy-75')!;
    const values = trialValues(face, trial);
    expect(values[face.channels.indexOf('joy')]).toBe(0.75);
  });

  const cases: [string, () => unknown, RegExp][] = [
    [
      'a misspelt file',
      () => ({ defaults: { face: custom(['muscles.xml', 'featurs.xml']) } }),
      /defaults\.face: the face file "featurs\.xml" is not there/,
    ],
    [
      'an emotion the face does not know',
      () => ({
        defaults: { face: custom() },
        stimuli: [{ id: 'a', emotions: { suprise: 1 } }, { id: 'b' }, { id: 'c' }],
      }),
      /stimuli\[0\]: the face muscles\.xml \+ .* cannot show this: Unknown emotion "suprise"/,
    ],
    [
      'a face lacking an emotion the study names',
      () => ({ defaults: { face: custom(['muscles.xml', 'features.xml']) } }),
      /stimuli\[0\]: the face muscles\.xml \+ features\.xml cannot show this: Unknown emotion "joy"/,
    ],
    [
      'a malformed file',
      () => {
        writeFileSync(join(dir, 'broken.xml'), '<facedata>\n  <muscle id="m1" \n</facedata>');
        return { defaults: { face: custom(['muscles.xml', 'broken.xml']) } };
      },
      /defaults\.face: the face cannot be read:\n {2}broken\.xml:\d+:\d+/,
    ],
    [
      'a 6 MB file',
      () => {
        writeFileSync(join(dir, 'big.xml'), ' '.repeat(6 * 1024 * 1024));
        return { defaults: { face: custom(['muscles.xml', 'big.xml']) } };
      },
      new RegExp(`"big\\.xml" is 6\\.0 MB; a Facedata file may be at most ${MAX_FACE_FILE / 1048576} MB`),
    ],
    [
      'a javascript: overlay',
      () => {
        writeFileSync(
          join(dir, 'styles-js.xml'),
          readFileSync(join(dir, 'styles.xml'), 'utf8').replace('url="hair"', 'url="javascript:alert(1)"'),
        );
        return { defaults: { face: custom(['muscles.xml', 'features.xml', 'emotions.xml', 'styles-js.xml']) } };
      },
      /styles-js\.xml:\d+:\d+: <overlay> has url="javascript:alert\(1\)", which is not allowed/,
    ],
    [
      'an overlay whose image is missing',
      () => {
        writeFileSync(
          join(dir, 'styles-bald.xml'),
          readFileSync(join(dir, 'styles.xml'), 'utf8').replace('url="hair"', 'url="hare"'),
        );
        return { defaults: { face: custom(['muscles.xml', 'features.xml', 'emotions.xml', 'styles-bald.xml']) } };
      },
      /styles-bald\.xml:\d+:\d+: overlay "hair": its image "hare\.svg" or "hare\.png" is not there/,
    ],
    [
      'a URL instead of a file beside the study',
      () => ({ defaults: { face: { facedata: ['https://example.org/face.xml'] } } }),
      /must be a path beside the study file/,
    ],
    [
      'a path out of the folder',
      () => ({ defaults: { face: { facedata: ['../secret.xml'] } } }),
      /must be a path beside the study file/,
    ],
    [
      'both emotions and mood',
      () => ({ stimuli: [{ id: 'a', emotions: { joy: 1 }, mood: [0.5, 0.5] }] }),
      /stimuli\[0\]: give "emotions" or "mood", not both/,
    ],
  ];
  for (const [what, make, message] of cases) {
    it(`refuses ${what}, with file:line:column`, async () => {
      const text = smallStudy(make() as Record<string, unknown>);
      const list = await refused(text);
      expect(list.map((p) => p.message).join('\n')).toMatch(message);
      for (const p of list) expect(p.line, p.message).toBeGreaterThan(0);
    });
  }
});
