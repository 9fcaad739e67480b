// People as stimuli: a stimulus names a person of the built-in face (`identity`: a seed, a
// named identity or parameters), so that a study can cross identities with emotions. The
// person is read into the identity's short code when the study is read, checked when the
// server starts (a spelling that names no one, or a face and a person at once, is refused at
// its place), sent to the page as that code, shown by the page's element, and recorded
// exactly in both exports, beside a demo link that opens the same person.
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { randomUUID } from 'node:crypto';
// @ts-expect-error: a plain .mjs script without type declarations
import { launchChromium } from '../../scripts/chromium.mjs';
import {
  createFace,
  formatIdentity,
  getDefaultFace,
  identityFromSeed,
  NAMED_IDENTITIES,
  parseIdentity,
  renderSVG,
  type Face,
} from 'grimace-face';
import { readExport } from '../src/analysis/export.js';
import { faceKey, readStudyWithFaces, trialValues } from '../src/study/faces.js';
import { identityCode } from '../src/study/identity.js';
import { readStudy, StudyFileError, type StudyProblem } from '../src/study/read.js';
import { planTrials } from '../src/study/trials.js';
import { SIMULATED_DISPLAY, type ApiTrial } from '../src/bench/simulate.js';
import { startStudy, type RunningStudy } from '../src/testing.js';
import { pgliteBackend } from './support/backends.js';
import { call } from './support/http.js';
import { smallStudy } from './support/studies.js';

const ADA = formatIdentity(identityFromSeed('ada'));
const KOFI = formatIdentity(identityFromSeed('kofi'));

/** Two people × two emotions, and a check on a third person. */
const crossed = (extra: Record<string, unknown> = {}): string =>
  smallStudy({
    stimuli: [
      { id: 'ada-joy', identity: 'seed:ada', emotions: { joy: 0.75 } },
      { id: 'ada-fear', identity: 'seed:ada', emotions: { fear: 1 } },
      { id: 'kofi-joy', identity: 'seed:kofi', emotions: { joy: 0.75 } },
      { id: 'kofi-fear', identity: KOFI, emotions: { fear: 1 } },
    ],
    attentionChecks: [
      {
        id: 'check',
        after: 2,
        prompt: 'Attention check: choose anger.',
        answer: 'anger',
        emotions: { anger: 1 },
        identity: 'seed:mei',
      },
    ],
    ...extra,
  });

async function refused(text: string): Promise<StudyProblem[]> {
  try {
    await readStudyWithFaces(text, 'study.json', undefined);
  } catch (e) {
    expect(e).toBeInstanceOf(StudyFileError);
    return [...(e as StudyFileError).errors];
  }
  throw new Error('expected the study to be refused');
}

const lineOf = (text: string, needle: string): number => text.split('\n').findIndex((l) => l.includes(needle)) + 1;

describe('a stimulus names a person', () => {
  it('reads a seed, a short code and parameters into the short code, exactly', () => {
    expect(identityCode('seed:ada')).toBe(ADA);
    expect(identityCode(ADA)).toBe(ADA);
    expect(identityCode('  seed:ada ')).toBe(ADA);
    const readable = 'face_width:0.3 hair:bun';
    expect(identityCode(readable)).toBe(formatIdentity(parseIdentity(readable)));
    expect(identityCode(readable)).not.toBe(ADA);
    // a named identity: the table's person
    expect(identityCode('kofi')).toBe(formatIdentity(parseIdentity(NAMED_IDENTITIES['kofi']!)));
    expect(() => identityCode('seed:')).toThrow(/"seed:"/);
    expect(() => identityCode('face_widht:0.3')).toThrow(/the built-in face has no "face_widht"/);
  });

  it('crosses people with emotions: every trial carries its person, the check its own', () => {
    const study = readStudy(crossed());
    expect(study.stimuli.map((s) => s.face)).toEqual([
      { identity: ADA },
      { identity: ADA },
      { identity: KOFI },
      { identity: KOFI },
    ]);
    expect(study.attentionChecks[0]!.face).toEqual({ identity: formatIdentity(identityFromSeed('mei')) });
    const trials = planTrials(study, 'p1');
    expect(new Set(trials.map((t) => `${t.stimulusId} ${JSON.stringify(t.face)}`))).toEqual(
      new Set([
        `ada-joy {"identity":"${ADA}"}`,
        `ada-fear {"identity":"${ADA}"}`,
        `kofi-joy {"identity":"${KOFI}"}`,
        `kofi-fear {"identity":"${KOFI}"}`,
        `check {"identity":"${formatIdentity(identityFromSeed('mei'))}"}`,
      ]),
    );
  });

  it("the closest presentation wins: a stimulus's face over the defaults' person, and its person over the defaults' face", () => {
    const study = readStudy(
      smallStudy({
        defaults: { identity: 'seed:ada' },
        stimuli: [
          { id: 'a', emotions: { joy: 1 } },
          { id: 'b', emotions: { joy: 1 }, face: 'rosa' },
          { id: 'c', emotions: { joy: 1 }, identity: 'seed:kofi' },
        ],
      }),
    );
    expect(study.stimuli.map((s) => s.face)).toEqual([{ identity: ADA }, { builtin: 'rosa' }, { identity: KOFI }]);
  });

  it('a built-in face that is a named identity is that person, recorded as one', () => {
    const study = readStudy(
      smallStudy({
        stimuli: [
          { id: 'a', emotions: { joy: 1 }, face: 'kofi' },
          { id: 'b', emotions: { joy: 1 }, identity: 'kofi' },
          { id: 'c', emotions: { joy: 1 }, face: 'rosa' },
        ],
      }),
    );
    const kofi = formatIdentity(parseIdentity(NAMED_IDENTITIES['kofi']!));
    expect(study.stimuli.map((s) => s.face)).toEqual([{ identity: kofi }, { identity: kofi }, { builtin: 'rosa' }]);
  });

  it('loads each person once when the server starts, as a face of its own that shows the trial', async () => {
    const { study, faces } = await readStudyWithFaces(crossed(), 'study.json', undefined);
    expect([...faces.keys()].filter((k) => k.startsWith('identity:')).sort()).toEqual(
      [`identity:${ADA}`, `identity:${formatIdentity(identityFromSeed('mei'))}`, `identity:${KOFI}`].sort(),
    );
    const ada = faces.get(faceKey({ identity: ADA }))!;
    const kofi = faces.get(faceKey({ identity: KOFI }))!;
    // the people are themselves, not the default face
    const draw = (face: Face): string => renderSVG(face, {}, { idPrefix: 'p' });
    expect(draw(ada)).toBe(draw(await createFace(ADA)));
    expect(draw(ada)).not.toBe(draw(getDefaultFace()));
    expect(draw(ada)).not.toBe(draw(kofi));
    const trial = planTrials(study, 'p').find((t) => t.stimulusId === 'ada-joy')!;
    expect(trialValues(ada, trial)[ada.channels.indexOf('joy')]).toBe(0.75);
  });

  const cases: [string, () => Record<string, unknown>, string, RegExp][] = [
    [
      'a person who is no one',
      () => ({ stimuli: [{ id: 'a', emotions: { joy: 1 }, identity: 'face_widht:0.3' }] }),
      'face_widht',
      /stimuli\[0\]\.identity: "face_widht:0\.3" names no one: the built-in face has no "face_widht"/,
    ],
    [
      'an empty seed',
      () => ({ stimuli: [{ id: 'a', emotions: { joy: 1 }, identity: 'seed:' }] }),
      '"seed:"',
      /stimuli\[0\]\.identity: "seed:" names no one: identity: "seed:"/,
    ],
    [
      'a face and a person at once',
      () => ({ stimuli: [{ id: 'a', emotions: { joy: 1 }, face: 'rosa', identity: 'seed:ada' }] }),
      '"seed:ada"',
      /stimuli\[0\]: give "face" or "identity", not both/,
    ],
    [
      'a bad person in the defaults',
      () => ({ defaults: { identity: 'hair:mohawk' } }),
      'mohawk',
      /defaults\.identity: "hair:mohawk" names no one/,
    ],
    [
      'a person that is not a string',
      () => ({ stimuli: [{ id: 'a', emotions: { joy: 1 }, identity: 3 }] }),
      '"identity": 3',
      /stimuli\[0\]\.identity: must be string/,
    ],
  ];
  for (const [what, make, needle, message] of cases) {
    it(`refuses ${what}, at its line`, async () => {
      const text = smallStudy(make());
      const list = await refused(text);
      const p = list.find((x) => message.test(x.message));
      expect(p, list.map((x) => x.message).join('\n')).toBeDefined();
      expect(p!.line).toBe(lineOf(text, needle));
    });
  }
});

describe('the person shown is the person recorded', () => {
  let browser: Browser;
  let run: RunningStudy;
  const pglite = pgliteBackend();
  beforeAll(async () => {
    [browser, run] = await Promise.all([
      launchChromium() as Promise<Browser>,
      startStudy(crossed(), (await pglite.fresh()).options),
    ]);
  });
  afterAll(async () => {
    await browser?.close();
    await run?.close();
    await pglite.dispose();
  });
  const auth = () => ({ Authorization: `Bearer ${run.token}` });

  it("the page shows each trial's person (its short code on the element), drawn as that person", async () => {
    const context = await browser.newContext({ viewport: { width: 800, height: 900 } });
    const page = await context.newPage();
    const problems: string[] = [];
    page.on('pageerror', (e) => problems.push(e.message));
    await page.goto(`${run.server.url}/`);
    await page.waitForSelector('form.consent');
    await page.fill('#demo-age', '41');
    await page.keyboard.press('Enter');
    await page.waitForSelector('form.trial[data-position="0"][data-ready]');
    const id = await page.evaluate(
      () =>
        JSON.parse(localStorage.getItem(Object.keys(localStorage).find((k) => k.startsWith('grimace-study:'))!)!)
          .participantId as string,
    );
    const plan = (
      await run.db.query<{ plan: { stimulusId: string; face: { identity: string } }[] }>(
        'SELECT plan FROM participants WHERE id = $1',
        [id],
      )
    )[0]!.plan;
    const drawings = new Map<string, string>();
    for (let at = 0; at < plan.length; at++) {
      await page.waitForSelector(`form.trial[data-position="${at}"][data-ready]`);
      const face = page.locator('grimace-face');
      expect(await face.getAttribute('identity')).toBe(plan[at]!.face.identity);
      // what the element draws, neutral: the person's own face
      const drawing = await page.evaluate(
        () => (document.querySelector('grimace-face') as unknown as { face: { definition: unknown } }).face.definition,
      );
      drawings.set(plan[at]!.face.identity, JSON.stringify(drawing));
      await page.keyboard.press(at === 2 ? '6' : '1');
      await page.keyboard.press('Tab');
      await page.keyboard.press('Space');
      await page.keyboard.press('Enter');
      await page.waitForFunction((p) => !document.querySelector(`form.trial[data-position="${p}"]`), at);
    }
    await page.waitForSelector('.end');
    // three people, three faces
    expect(drawings.size).toBe(3);
    expect(new Set(drawings.values()).size).toBe(3);
    expect(problems).toEqual([]);
    await context.close();
  });

  it('both exports record the short code of the person shown, and link to the demo with it', async () => {
    const r = await call(run.server.url, 'POST', '/api/participants', { consent: true, demographics: { age: 30 } });
    const trials = r.body.trials as (ApiTrial & { face: unknown })[];
    // the page gets the person, as the code, with the values: nothing more
    expect(new Set(trials.map((t) => JSON.stringify(t.face)))).toEqual(
      new Set([ADA, KOFI, formatIdentity(identityFromSeed('mei'))].map((i) => JSON.stringify({ identity: i }))),
    );
    for (const t of trials) {
      const a = await call(run.server.url, 'POST', '/api/answers', {
        answerId: randomUUID(),
        participantId: r.body.id,
        position: t.position,
        token: t.token,
        response: { choice: 'joy' },
        intensity: 3,
        rtMs: 1200,
        display: SIMULATED_DISPLAY,
      });
      expect(a.status, a.text).toBe(201);
    }
    const json = await call(run.server.url, 'GET', '/api/researcher/export.json', undefined, auth());
    const rows = (
      json.body.answers as {
        participant: string;
        stimulus_id: string;
        identity: string;
        face: string;
        demo_link: string;
      }[]
    ).filter((x) => x.participant === r.body.id);
    const byId = Object.fromEntries(rows.map((x) => [x.stimulus_id, x]));
    expect(byId['ada-joy']).toMatchObject({ identity: ADA, face: 'default' });
    expect(byId['ada-fear']!.identity).toBe(ADA);
    expect(byId['kofi-joy']!.identity).toBe(KOFI);
    // written as a seed or as the code: recorded the same
    expect(byId['kofi-fear']!.identity).toBe(KOFI);
    expect(byId['ada-joy']!.demo_link).toBe(`http://127.0.0.1:8080/#identity=${encodeURIComponent(ADA)}&joy=75`);
    const csv = await call(run.server.url, 'GET', '/api/researcher/export.csv', undefined, auth());
    expect(csv.text.split('\r\n')[0]).toContain(',face,identity,');
    const fromCsv = readExport(csv.text).filter((x) => x.participant === r.body.id);
    expect(fromCsv).toEqual(readExport(json.text).filter((x) => x.participant === r.body.id));
    expect(Object.fromEntries(fromCsv.map((x) => [x.stimulusId, x.identity]))).toEqual({
      'ada-joy': ADA,
      'ada-fear': ADA,
      'kofi-joy': KOFI,
      'kofi-fear': KOFI,
      check: formatIdentity(identityFromSeed('mei')),
    });
  });
});
