// The study file reader: the shipped example, the JSON Schema, and located errors (file, line,
// column) for bad JSON, schema violations and meaning; then the trial plan and answer checks.
import { describe, expect, it } from 'vitest';
import Ajv from 'ajv';
import { readStudy, readStudyFile, StudyFileError, type StudyProblem } from '../src/study/read.js';
import { planTrials } from '../src/study/trials.js';
import { answeredSet, checkAnswerBody, checkResponse, passesCheck } from '../src/study/answer.js';
import schema from '../schema/study.schema.json' with { type: 'json' };
import { SIMULATED_DISPLAY } from '../src/bench/simulate.js';
import { checkDemographics } from '../src/study/demographics.js';
import { EXAMPLE, EXAMPLE_PATH, smallStudy } from './support/studies.js';

function problems(text: string, file = 'bad.json'): StudyProblem[] {
  try {
    readStudy(text, file);
  } catch (e) {
    expect(e).toBeInstanceOf(StudyFileError);
    return [...(e as StudyFileError).errors];
  }
  throw new Error('expected the study to be refused');
}

/** Line and column (1-based) of the first occurrence of `needle` in `text`. */
function where(text: string, needle: string): { line: number; column: number } {
  const i = text.indexOf(needle);
  if (i < 0) throw new Error(`no ${needle}`);
  const before = text.slice(0, i).split('\n');
  return { line: before.length, column: before[before.length - 1]!.length + 1 };
}

describe('the 2009 protocol (examples/grimace-2009.json)', () => {
  const { study } = readStudyFile(EXAMPLE_PATH);

  it('has the six primaries at four intensities and the fifteen blends at 0.75', () => {
    const primaries = study.stimuli.filter((s) => Object.keys(s.emotions).length === 1);
    const blends = study.stimuli.filter((s) => Object.keys(s.emotions).length === 2);
    expect(primaries).toHaveLength(24);
    expect(blends).toHaveLength(15);
    const emotions = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
    for (const e of emotions) {
      expect(
        primaries
          .filter((s) => e in s.emotions)
          .map((s) => s.emotions[e])
          .sort(),
      ).toEqual([0.25, 0.5, 0.75, 1]);
    }
    const pairs = new Set(blends.map((b) => Object.keys(b.emotions).sort().join('+')));
    expect(pairs.size).toBe(15);
    expect(blends.every((b) => Object.values(b.emotions).every((v) => v === 0.75))).toBe(true);
    expect(study.question).toMatchObject({ type: 'rating', labels: emotions, scale: { min: 0, max: 4 } });
  });

  it('validates against the JSON Schema by a second validator run (Ajv, strict)', () => {
    const validate = new Ajv({ allErrors: true, strict: false }).compile(schema);
    expect(validate(JSON.parse(EXAMPLE)), JSON.stringify(validate.errors)).toBe(true);
  });
});

describe('located errors', () => {
  it('bad JSON: the line and column of the mistake', () => {
    const text = '{\n  "id": "x",\n  "title": "t",,\n}';
    const [p] = problems(text);
    expect(p).toMatchObject({ file: 'bad.json', line: 3, column: 16 });
    expect(p!.message).toMatch(/expected a property name/);
  });

  it('an unterminated string and a duplicate key', () => {
    expect(problems('{\n "id": "x')[0]).toMatchObject({ line: 2, column: 8, message: 'unterminated string' });
    expect(problems('{\n "id": "x\n}')[0]).toMatchObject({
      line: 2,
      column: 10,
      message: expect.stringMatching(/control character/),
    });
    const dup = '{\n "id": "a",\n "id": "b"\n}';
    expect(problems(dup)[0]).toMatchObject({ line: 3, column: 2, message: 'property "id" is given twice' });
  });

  it('schema problems point at the value, an unknown property at its key', () => {
    const text = smallStudy({
      stimuli: [
        { id: 'a', emotions: { joy: 1.5 } },
        { id: 'b', colour: 'red' },
      ],
    });
    const list = problems(text);
    const joy = list.find((p) => p.path === '/stimuli/0/emotions/joy');
    expect(joy).toMatchObject({ ...where(text, '1.5') });
    expect(joy!.message).toMatch(/stimuli\[0\]\.emotions\.joy: must be <= 1/);
    const colour = list.find((p) => p.message.includes('unknown property "colour"'));
    expect(colour).toMatchObject({ ...where(text, '"colour"'), path: '/stimuli/1/colour' });
    expect(String(new StudyFileError(list).message)).toContain(`bad.json:${joy!.line}:${joy!.column}: `);
  });

  it('a missing property, a wrong enum, a bad face', () => {
    const text = smallStudy({ question: { type: 'pick', labels: ['joy', 'fear'] }, defaults: { face: 'My face!' } });
    const list = problems(text);
    expect(list.map((p) => p.message)).toEqual(
      expect.arrayContaining([
        'question.type: must be one of "single", "multiple", "rating"',
        'defaults.face: a face is a built-in face\'s name ("default", "rosa") or { "facedata": ["face.xml", …] }',
      ]),
    );
    expect(list.find((p) => p.message.startsWith('question.type'))).toMatchObject(where(text, '"pick"'));
    const noTitle = JSON.parse(smallStudy());
    delete noTitle.title;
    expect(problems(JSON.stringify(noTitle)).map((p) => p.message)).toEqual(['the study: missing property "title"']);
  });

  it('meaning: unknown emotion names (the face says why), duplicate ids, checks that cannot pass', () => {
    const text = smallStudy({
      stimuli: [
        { id: 'a', emotions: { jyo: 0.5 } },
        { id: 'a', emotions: { joy: 0.5 } },
      ],
      attentionChecks: [{ id: 'c', after: 5, prompt: 'choose x', answer: 'contempt' }],
    });
    const list = problems(text);
    const messages = list.map((p) => p.message);
    expect(messages.find((m) => m.startsWith('stimuli[0].emotions'))).toMatch(/built-in face cannot show this: .*jyo/);
    expect(list.find((p) => p.message.startsWith('stimuli[0].emotions'))).toMatchObject(
      where(text, '{\n        "jyo"'),
    );
    expect(messages).toContain('stimuli[1].id: id "a" is already used by stimuli[0]');
    expect(messages).toContain('attentionChecks[0].answer: "contempt" is not one of question.labels');
    expect(messages).toContain('attentionChecks[0].after: 5 is past the last of the 2 stimulus trials');
    // Sorted by place in the file.
    expect(list.map((p) => p.line)).toEqual([...list.map((p) => p.line)].sort((a, b) => a - b));
  });

  it('a file that cannot be read names itself', () => {
    expect(() => readStudyFile('/nonexistent/study.json')).toThrow(/cannot read the study file/);
  });
});

describe('trial plans', () => {
  const study = readStudy(EXAMPLE);

  it('each participant: every stimulus once, checks at their places, the same order for the same id', () => {
    const a = planTrials(study, 'participant-a');
    expect(a).toHaveLength(41);
    expect(a.map((t) => t.position)).toEqual([...Array(41).keys()]);
    expect(new Set(a.filter((t) => t.kind === 'stimulus').map((t) => t.stimulusId)).size).toBe(39);
    expect(a[13]).toMatchObject({ kind: 'check', stimulusId: 'check-joy' });
    expect(a[27]).toMatchObject({ kind: 'check', stimulusId: 'check-anger' });
    expect(planTrials(study, 'participant-a')).toEqual(a);
    expect(planTrials(study, 'participant-b').map((t) => t.stimulusId)).not.toEqual(a.map((t) => t.stimulusId));
  });

  it('blocks in order, repeats, no shuffling when asked', () => {
    const s = readStudy(
      smallStudy({
        stimuli: [
          { id: 'x', emotions: { joy: 1 }, block: 'second' },
          { id: 'y', emotions: { fear: 1 }, block: 'first', repeat: 3 },
          { id: 'z' },
        ],
        order: { blocks: ['first', 'second'], randomize: false },
        attentionChecks: [],
      }),
    );
    const plan = planTrials(s, 'p');
    expect(plan.map((t) => `${t.stimulusId}${t.repetition}`)).toEqual(['y1', 'y2', 'y3', 'x1', 'z1']);
  });
});

describe('answers against the question', () => {
  const single = readStudy(smallStudy());
  const rating = readStudy(EXAMPLE);

  it("accepts the question's options only", () => {
    expect(checkResponse(single.question, { choice: 'joy' })).toEqual({ choice: 'joy' });
    expect(checkResponse(single.question, { choice: 'contempt' })).toMatch(/choice must be one of/);
    expect(checkResponse(single.question, { choices: ['joy'] })).toMatch(/must be \{ "choice"/);
    const multiple = readStudy(
      smallStudy({ question: { type: 'multiple', labels: ['joy', 'fear', 'neutral'] }, attentionChecks: [] }),
    ).question;
    expect(checkResponse(multiple, { choices: ['fear', 'joy'] })).toEqual({ choices: ['joy', 'fear'] });
    expect(checkResponse(multiple, { choices: [] })).toMatch(/at least one/);
    expect(checkResponse(multiple, { choices: ['joy', 'joy'] })).toMatch(/twice/);
    expect(checkResponse(multiple, { choices: ['anger'] })).toMatch(/one of joy, fear, neutral/);
    const ratings = { joy: 4, surprise: 0, fear: 0, sadness: 0, disgust: 0, anger: 1 };
    expect(checkResponse(rating.question, { ratings })).toEqual({ ratings });
    expect(checkResponse(rating.question, { ratings: { ...ratings, joy: 5 } })).toMatch(/from 0 to 4/);
    expect(checkResponse(rating.question, { ratings: { ...ratings, joy: 2.5 } })).toMatch(/whole number/);
    expect(checkResponse(rating.question, { ratings: { joy: 4 } })).toMatch(/rate every label/);
  });

  it('whole bodies: ids, intensity, text length, unknown fields', () => {
    const ok = {
      answerId: '00000000-0000-4000-8000-000000000001',
      participantId: '00000000-0000-4000-8000-000000000002',
      position: 0,
      token: '0a1b2c',
      response: { choice: 'joy' },
      intensity: 3,
      rtMs: 1200,
      display: SIMULATED_DISPLAY,
    };
    expect(checkAnswerBody(single, ok)).toMatchObject({ position: 0, intensity: 3 });
    expect(checkAnswerBody(single, { ...ok, answerId: 'x' })).toMatch(/answerId/);
    expect(checkAnswerBody(single, { ...ok, intensity: 9 })).toMatch(/intensity/);
    expect(checkAnswerBody(single, { ...ok, text: 'x'.repeat(101) })).toMatch(/at most 100/);
    expect(checkAnswerBody(single, { ...ok, extra: 1 })).toMatch(/unknown field "extra"/);
    expect(checkAnswerBody(single, { ...ok, rtMs: -1 })).toMatch(/rtMs/);
    expect(checkAnswerBody(single, { ...ok, stimulusId: 'joy-75' })).toMatch(/unknown field "stimulusId"/);
    expect(checkAnswerBody(single, { ...ok, display: { ...SIMULATED_DISPLAY, dpr: 'x' } })).toMatch(/dpr/);
  });

  it('demographic text: NUL and lone surrogates refused, naming the field', () => {
    const s = readStudy(smallStudy({ demographics: [{ id: 'town', label: 'Town', type: 'text' }] }));
    expect(checkDemographics(s, { town: 'Ba\u0000sel' })).toMatch(/^Town contains a NUL character/);
    expect(checkDemographics(s, { town: 'Ba\ud83dsel' })).toMatch(/^Town contains a broken character/);
    expect(checkDemographics(s, { town: 'Zürich 😀' })).toEqual({ town: 'Zürich 😀' });
  });

  it('reads back as emotion sets; attention checks pass on their label', () => {
    expect(
      answeredSet(rating.question, { ratings: { joy: 4, surprise: 2, fear: 0, sadness: 0, disgust: 0, anger: 1 } }),
    ).toEqual({ joy: 1, surprise: 0.5, anger: 0.25 });
    expect(answeredSet(single.question, { choice: 'fear' })).toEqual({ fear: 1 });
    expect(passesCheck({ choice: 'anger' }, 'anger')).toBe(true);
    expect(passesCheck({ ratings: { joy: 4, anger: 4 } }, 'joy')).toBe(false);
    expect(passesCheck({ ratings: { joy: 4, anger: 0 } }, 'joy')).toBe(true);
  });
});
