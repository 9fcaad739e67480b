// Analysis in the library's terms: the summary on a worked example, the export read back as
// emotion sets, and the links' hashes read by the demo's own parser (demo/state.ts).
import { execFileSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { formatEmotions, parseEmotions } from 'grimace-face';
import { REPO_DIR } from '../src/paths.js';
import { parseLink } from '../../demo/state.js';
import { csvCell, parseCsv, readExport, toCsv, type ExportRow } from '../src/analysis/export.js';
import { demoHash, linkBases, stimulusLinks } from '../src/analysis/links.js';
import { pickedLabels, summarise } from '../src/analysis/summary.js';
import { answeredSet, type Response } from '../src/study/answer.js';
import { readStudy } from '../src/study/read.js';
import { smallStudy } from './support/studies.js';

const study = readStudy(smallStudy());
const bases = linkBases();

function row(
  participant: string,
  stimulus: string,
  choice: string,
  rt: number,
  kind: 'stimulus' | 'check' = 'stimulus',
): ExportRow {
  const s = study.stimuli.find((x) => x.id === stimulus);
  const shown = s?.emotions ?? {};
  const response: Response = { choice };
  const links = stimulusLinks(bases, shown);
  return {
    study: 'small',
    study_version: 1,
    study_hash: 'h',
    participant,
    participant_number: 1,
    answer_id: `${participant}-${stimulus}`,
    position: 0,
    kind,
    stimulus_id: stimulus,
    repetition: 1,
    block: '',
    practice: false,
    condition: '',
    shown,
    mood: null,
    exaggeration: 1,
    face: 'default',
    identity: '',
    size: 300,
    fade: 0,
    fade_played: 0,
    face_css: [300, 360],
    face_device: [600, 720],
    viewport: [1280, 900],
    dpr: 2,
    in_view: true,
    exposure_frames: null,
    user_agent: 'test',
    response,
    answered: answeredSet(study.question, response),
    intensity: 3,
    free_text: '',
    rt_ms: rt,
    check_passed: kind === 'check' ? choice === 'anger' : null,
    received_at: '2026-01-01T00:00:00.000Z',
    demographics: { age: 30 },
    demo_link: links.demo,
    editor_link: links.editor,
  };
}

// Three participants. joy-75: joy, joy, surprise. fear-100: fear, surprise, surprise. The blend: joy, surprise, surprise.
const rows: ExportRow[] = [
  row('a', 'joy-75', 'joy', 1000),
  row('b', 'joy-75', 'joy', 2000),
  row('c', 'joy-75', 'surprise', 3000),
  row('a', 'fear-100', 'fear', 1500),
  row('b', 'fear-100', 'surprise', 2500),
  row('c', 'fear-100', 'surprise', 3500),
  row('a', 'joy+surprise', 'joy', 1200),
  row('b', 'joy+surprise', 'surprise', 1400),
  row('c', 'joy+surprise', 'surprise', 1600),
  row('a', 'check', 'anger', 900, 'check'),
  row('b', 'check', 'anger', 900, 'check'),
  row('c', 'check', 'joy', 900, 'check'),
];

describe('the summary, worked by hand', () => {
  const s = summarise(study, rows);

  it('confusion: shown × answered counts, checks left out', () => {
    expect(s.answers).toBe(9);
    expect(s.confusion.rows).toEqual(['joy', 'fear']);
    expect(s.confusion.n).toEqual({ joy: 3, fear: 3 });
    expect(s.confusion.picked.joy).toMatchObject({ joy: 2, surprise: 1, fear: 0 });
    expect(s.confusion.picked.fear).toMatchObject({ fear: 1, surprise: 2, joy: 0 });
  });

  it('recognition by emotion and intensity, the blend, times, checks', () => {
    expect(s.recognition.joy).toEqual({ '0.75': { rate: 2 / 3, n: 3 } });
    expect(s.recognition.fear).toEqual({ '1': { rate: 1 / 3, n: 3 } });
    expect(s.blends.map((b) => [b.id, b.picked.joy, b.picked.surprise])).toEqual([['joy+surprise', 1, 2]]);
    expect(s.rt.joy).toEqual({ n: 3, median: 2000, q1: 1500, q3: 2500 });
    expect(s.rt.blends!.median).toBe(1400);
    expect(s.checks).toEqual({ answers: 3, passed: 2, participantsFailing: 1 });
    expect(s.stimuli.find((x) => x.id === 'joy-75')).toMatchObject({
      primary: 'joy',
      intensity: 0.75,
      n: 3,
      meanIntensity: 3,
    });
  });

  it('ratings pick the label rated highest (all of them on a tie, none when all are at the minimum)', () => {
    expect(pickedLabels({ ratings: { joy: 3, fear: 3, anger: 1 } }, 0)).toEqual(['joy', 'fear']);
    expect(pickedLabels({ ratings: { joy: 0, fear: 0 } }, 0)).toEqual([]);
  });
});

describe("the export in the library's terms", () => {
  it('CSV and JSON read back into the same emotion sets', () => {
    const csv = toCsv(study, rows);
    const json = JSON.stringify({ answers: rows });
    const a = readExport(csv);
    const b = readExport(json);
    expect(a).toEqual(b);
    expect(a[6]).toEqual({
      stimulusId: 'joy+surprise',
      kind: 'stimulus',
      participant: 'a',
      version: 1,
      practice: false,
      shown: { joy: 0.75, surprise: 0.75 },
      identity: '',
      answered: { joy: 1 },
      rtMs: 1200,
      demoLink: 'http://127.0.0.1:8080/#joy=75&surprise=75',
    });
    expect(parseCsv(csv)[0]).toMatchObject({
      emotions: 'joy:0.75',
      answered: 'joy:1',
      chose_joy: '1',
      chose_fear: '0',
      demographic_age: '30',
    });
  });

  it('readExport runs in plain Node, by the package name, and reads what the library would', () => {
    const csv = toCsv(study, rows);
    const script =
      "import { readExport } from 'grimace-study/read-export'; let t = ''; process.stdin.on('data', (d) => (t += d)).on('end', () => console.log(JSON.stringify(readExport(t))));";
    const out = execFileSync(process.execPath, ['--input-type=module', '-e', script], {
      cwd: REPO_DIR,
      input: csv,
      encoding: 'utf8',
    });
    const back = JSON.parse(out) as { shown: Record<string, number> }[];
    expect(back).toEqual(readExport(csv));
    rows.forEach((r, i) => expect(back[i]!.shown).toEqual({ ...parseEmotions(formatEmotions(r.shown)) }));
  });

  it('CSV cells are quoted, and text that a spreadsheet would run is defused', () => {
    const r = { ...rows[0]!, free_text: '=HYPERLINK("x"), "quoted"\nline' };
    const csv = toCsv(study, [r]);
    expect(parseCsv(csv)[0]!.free_text).toBe('\'=HYPERLINK("x"), "quoted"\nline');
  });

  it("links use the demo's share-link form: the demo reads them back", () => {
    const keys = ['joy', 'surprise', 'AU12', 'AU12.left', 'AU12.right'];
    const hash = demoHash({ joy: 0.75, 'AU12.left': 0.6 }, undefined, 1.5);
    expect(hash).toBe('#joy=75&AU12.left=60&exaggeration=150');
    const back = parseLink(hash, keys);
    expect(back.values).toMatchObject({ joy: 75, 'AU12.left': 60, surprise: 0 });
    expect(back.exaggeration).toBe(150);
    const mood = parseLink(demoHash({}, [0.6, -0.2]), keys);
    expect(mood.mood).toEqual({ valence: 0.6, arousal: -0.2 });
    expect(stimulusLinks(linkBases('http://localhost:9000'), { fear: 1 })).toEqual({
      demo: 'http://localhost:9000/#fear=100',
      editor: 'http://localhost:9000/editor.html#fear=100',
    });
  });
});

describe('the CSV formula guard (OWASP: = + - @ tab CR, unless the whole cell is a number)', () => {
  it('prefixes every text cell a spreadsheet would run as a formula', () => {
    for (const cell of [
      '=1+1',
      '+1+1',
      '-1+1',
      '-A1',
      '@SUM(A1)',
      '\tx',
      '=HYPERLINK("x")',
      '-',
      '+',
      '1e5-1'.replace(/^/, '-'),
    ]) {
      expect(parseCsv(`h\r\n${csvCell(cell)}\r\n`)[0]!.h, cell).toBe(`'${cell}`);
    }
    expect(csvCell('\rx')).toBe(`"'\rx"`);
  });
  it('leaves numbers and plain text as they are', () => {
    for (const cell of ['-0.5', '+3', '-12', '1e-5', '-1.5e3', '.5', 'joy:0.75 surprise:0.5', 'a=b', ''])
      expect(csvCell(cell), cell).toBe(cell);
    expect(csvCell(-1)).toBe('-1');
  });
});

describe('tied top ratings: one rule', () => {
  it('an answer counts once, split among its tied labels, so no row holds more than n', () => {
    const rating = readStudy(
      smallStudy({
        question: { type: 'rating', labels: ['joy', 'surprise', 'fear'] },
        attentionChecks: [],
        intensity: undefined,
        stimuli: [{ id: 's', emotions: { surprise: 1 } }, { id: 'b' }, { id: 'c' }],
      }),
    );
    const r = (participant: string, ratings: Record<string, number>): ExportRow => ({
      ...row(participant, 'joy-75', 'joy', 1000),
      stimulus_id: 's',
      shown: { surprise: 1 },
      response: { ratings },
      answered: answeredSet(rating.question, { ratings }),
    });
    const s = summarise(rating, [
      r('a', { joy: 0, surprise: 4, fear: 4 }),
      r('b', { joy: 0, surprise: 4, fear: 0 }),
      r('c', { joy: 2, surprise: 2, fear: 2 }),
    ]);
    const picked = s.confusion.picked.surprise!;
    expect(picked).toEqual({ joy: 1 / 3, surprise: 0.5 + 1 + 1 / 3, fear: 0.5 + 1 / 3 });
    expect(Object.values(picked).reduce((a, b) => a + b, 0)).toBeCloseTo(s.confusion.n.surprise!);
    expect(s.stimuli.find((x) => x.id === 's')!.recognition).toBeCloseTo((0.5 + 1 + 1 / 3) / 3);
  });

  it('a mood stimulus is shown as its mood; a built-in face other than the default opens as itself', () => {
    const moody = readStudy(
      smallStudy({ stimuli: [{ id: 'm', mood: [0.6, -0.2], face: 'rosa' }, { id: 'b' }, { id: 'c' }] }),
    );
    const s = summarise(moody, [], (e, m, x, f) => stimulusLinks(bases, e, m, x, f));
    const m = s.stimuli.find((x) => x.id === 'm')!;
    expect(m).toMatchObject({
      mood: [0.6, -0.2],
      face: 'rosa',
      demoLink: 'http://127.0.0.1:8080/#face=rosa&mood=0.6,-0.2',
    });
    expect(parseLink('#face=rosa&mood=0.6,-0.2', ['joy'])).toMatchObject({ face: 'rosa' });
  });
});

describe('results per face', () => {
  it('recognition per face as well as pooled, when the study shows more than one face', () => {
    const two = readStudy(
      smallStudy({
        stimuli: [
          { id: 'joy-d', emotions: { joy: 0.75 } },
          { id: 'joy-r', emotions: { joy: 0.75 }, face: 'rosa' },
          { id: 'c' },
        ],
      }),
    );
    const r = (p: string, stimulus: string, choice: string): ExportRow => ({
      ...row(p, 'joy-75', choice, 1000),
      stimulus_id: stimulus,
      face: stimulus === 'joy-r' ? 'rosa' : 'default',
    });
    const s = summarise(two, [
      r('a', 'joy-d', 'joy'),
      r('b', 'joy-d', 'joy'),
      r('a', 'joy-r', 'joy'),
      r('b', 'joy-r', 'fear'),
    ]);
    expect(s.recognition.joy!['0.75']).toEqual({ rate: 0.75, n: 4 });
    expect(s.recognitionByFace.default!.joy!['0.75']).toEqual({ rate: 1, n: 2 });
    expect(s.recognitionByFace.rosa!.joy!['0.75']).toEqual({ rate: 0.5, n: 2 });
    expect(summarise(study, rows).recognitionByFace).toEqual({});
  });
});
