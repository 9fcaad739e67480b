// The English grapheme-to-viseme approximation (src/speech/english.ts): a fixed word list whose
// visemes were written by hand from the rules in docs/speech.md, numbers, timings at a rate,
// words' charIndex in the spoken text, and emoji that set expressions and are not spoken.
import { describe, expect, it } from 'vitest';
import {
  EMOJI_EMOTIONS,
  EXCEPTIONS,
  numberWords,
  planSpeech,
  RULES,
  SPEECH_TIMING,
  wordVisemes,
} from '../../src/speech/english.js';
import { createMouth } from '../../src/speech/mouth.js';
import { VISEMES, visemeIndex } from '../../src/facedata/visemes.js';

/** Each word and its visemes by the rules: the letter groups, the silent e, long vowels, r after a vowel. */
const WORDS: Record<string, string> = {
  // single letters, short vowels
  cat: 'kk aa DD',
  bed: 'PP E DD',
  sit: 'SS ih DD',
  hot: 'aa DD',
  cup: 'kk aa PP',
  big: 'PP ih kk',
  box: 'PP aa kk SS',
  // a silent final e makes the vowel before it long
  make: 'PP E ih kk',
  time: 'DD aa ih PP',
  home: 'oh ou PP',
  cute: 'kk ih ou DD',
  these: 'TH ih SS',
  face: 'FF E ih SS',
  type: 'DD aa ih PP',
  makes: 'PP E ih kk SS',
  rule: 'RR ou nn',
  use: 'ih ou SS',
  // but not in an unstressed final -ice, -ive, -ine
  office: 'aa FF ih SS',
  active: 'aa kk DD ih FF',
  machine: 'PP aa CH ih nn',
  // consonant digraphs
  ship: 'CH ih PP',
  chin: 'CH ih nn',
  think: 'TH ih kk',
  phone: 'FF oh ou nn',
  when: 'ou E nn',
  back: 'PP aa kk',
  sing: 'SS ih kk',
  judge: 'CH aa CH',
  queen: 'kk ou ih nn',
  knee: 'nn ih',
  write: 'RR aa ih DD',
  lamb: 'nn aa PP',
  change: 'CH aa nn CH',
  nation: 'nn aa CH aa nn',
  // vowel digraphs
  need: 'nn ih DD',
  food: 'FF ou DD',
  out: 'aa ou DD',
  now: 'nn aa ou',
  show: 'CH oh ou',
  rain: 'RR E ih nn',
  day: 'DD E ih',
  boat: 'PP oh ou DD',
  coin: 'kk oh ih nn',
  saw: 'SS oh',
  new: 'nn ou',
  blue: 'PP nn ou',
  night: 'nn aa ih DD',
  eight: 'E ih DD',
  goes: 'kk oh ou SS',
  money: 'PP aa nn ih',
  they: 'TH E ih',
  thought: 'TH oh DD',
  tie: 'DD aa ih',
  // r after a vowel, unless a vowel or another r follows
  car: 'kk aa RR',
  her: 'RR',
  for: 'FF oh RR',
  work: 'ou RR kk',
  door: 'DD oh RR',
  very: 'FF E RR ih',
  carry: 'kk aa RR ih',
  care: 'kk E ih RR',
  more: 'PP oh ou RR',
  // soft c and g, y as a vowel and as a consonant, doubled letters as one sound
  city: 'SS ih DD ih',
  gem: 'CH E PP',
  page: 'PP E ih CH',
  bigger: 'PP ih kk RR',
  yes: 'ih E SS',
  my: 'PP aa ih',
  happy: 'aa PP ih',
  hello: 'E nn oh ou',
  ball: 'PP oh nn',
  find: 'FF aa ih nn DD',
  old: 'oh ou nn DD',
  go: 'kk oh ou',
  oh: 'oh ou',
  hi: 'aa ih',
  // the exceptions: very common words the rules get wrong
  the: 'TH aa',
  of: 'aa FF',
  only: 'oh ou nn ih',
  you: 'ih ou',
  one: 'ou aa nn',
  have: 'aa FF',
  said: 'SS E DD',
  could: 'kk ou DD',
  "don't": 'DD oh ou nn DD',
};

describe('wordVisemes', () => {
  it('gives each word of the fixed list its hand-written visemes', () => {
    const got = Object.fromEntries(Object.keys(WORDS).map((w) => [w, wordVisemes(w).join(' ')]));
    expect(got).toEqual(WORDS);
  });

  it('ignores case, accents and the curly apostrophe', () => {
    expect(wordVisemes('CAFÉ')).toEqual(wordVisemes('cafe'));
    expect(wordVisemes('Don’t')).toEqual(wordVisemes("don't"));
    expect(wordVisemes('Straße')).toEqual(['SS', 'DD', 'RR', 'aa', 'SS']);
  });

  it('still moves the mouth for letters of other scripts, one viseme each', () => {
    const greek = wordVisemes('λόγος');
    expect(greek.length).toBeGreaterThanOrEqual(3);
    expect(greek.every((v) => VISEMES.includes(v))).toBe(true);
  });

  it('every rule and exception gives names of the 15 visemes', () => {
    for (const [letters, visemes] of RULES) {
      for (const v of visemes ? visemes.split(' ') : []) expect(VISEMES, `${letters} → ${v}`).toContain(v);
    }
    for (const [word, visemes] of Object.entries(EXCEPTIONS)) {
      for (const v of visemes.split(' ')) expect(VISEMES, `${word} → ${v}`).toContain(v);
    }
  });
});

describe('numberWords', () => {
  it('spells numbers as they are read', () => {
    expect(numberWords('0')).toEqual(['zero']);
    expect(numberWords('42')).toEqual(['forty', 'two']);
    expect(numberWords('115')).toEqual(['one', 'hundred', 'fifteen']);
    expect(numberWords('1,250.5')).toEqual(['one', 'thousand', 'two', 'hundred', 'fifty', 'point', 'five']);
    expect(numberWords('3000000')).toEqual(['three', 'million']);
    expect(numberWords('1234567890123456789')).toHaveLength(19);
  });
});

describe('planSpeech', () => {
  it('times the visemes at about 13 per second at rate 1, vowels longer than consonants', () => {
    const { timeline, words } = planSpeech(
      'She sells sea shells by the sea shore and the shells she sells are surely seashells',
    );
    const spoken = timeline.filter((c) => c.viseme !== 'sil').length;
    const speaking = words.reduce((sum, w) => sum + w.end - w.start, 0);
    expect(spoken / speaking).toBeGreaterThan(12);
    expect(spoken / speaking).toBeLessThan(15);
    // "She": CH then ih, a consonant's duration after the lead-in
    expect(timeline.slice(0, 2)).toEqual([
      { time: SPEECH_TIMING.leadIn, viseme: 'CH' },
      { time: SPEECH_TIMING.leadIn + SPEECH_TIMING.consonant, viseme: 'ih' },
    ]);
    expect(words[0]).toEqual({
      text: 'She',
      charIndex: 0,
      start: SPEECH_TIMING.leadIn,
      end: SPEECH_TIMING.leadIn + SPEECH_TIMING.consonant + SPEECH_TIMING.vowel,
    });
  });

  it('a rate divides every duration but the lead-in', () => {
    const slow = planSpeech('Good morning, Ada.', { rate: 1 }),
      fast = planSpeech('Good morning, Ada.', { rate: 2 });
    expect(fast.timeline.map((c) => c.viseme)).toEqual(slow.timeline.map((c) => c.viseme));
    const lead = SPEECH_TIMING.leadIn;
    slow.timeline.forEach((c, i) => expect(fast.timeline[i]!.time - lead).toBeCloseTo((c.time - lead) / 2, 5));
  });

  it('pauses at commas and longer at the end of a sentence, with sil; the timeline ends in sil', () => {
    const { timeline, words } = planSpeech('Yes, no. Maybe');
    const gap = (a: number, b: number): number => words[b]!.start - words[a]!.end;
    expect(gap(0, 1)).toBeCloseTo(SPEECH_TIMING.comma, 6);
    expect(gap(1, 2)).toBeCloseTo(SPEECH_TIMING.sentence, 6);
    expect(timeline.filter((c) => c.viseme === 'sil').map((c) => c.time)).toEqual([
      words[0]!.end,
      words[1]!.end,
      words[2]!.end,
    ]);
    // sorted, and no viseme twice in a row
    timeline.slice(1).forEach((c, i) => {
      expect(c.time).toBeGreaterThan(timeline[i]!.time);
      expect(c.viseme).not.toBe(timeline[i]!.viseme);
    });
  });

  it('reads a title as a word, its full stop as no pause', () => {
    const { words, timeline } = planSpeech('Dr. Who met Mr. Smith.');
    expect(words.map((w) => w.text)).toEqual(['Dr', 'Who', 'met', 'Mr', 'Smith']);
    for (let i = 1; i < words.length; i++) expect(words[i]!.start).toBe(words[i - 1]!.end);
    expect(timeline.filter((c) => c.viseme === 'sil')).toHaveLength(1);
    expect(wordVisemes("I'm")).toEqual(['aa', 'ih', 'PP']);
  });

  it('gives each word its charIndex in the spoken text, numbers spelled but kept as written', () => {
    const { words, spoken, timeline } = planSpeech('It costs 42 dollars, isn’t it?');
    expect(spoken).toBe('It costs 42 dollars, isn’t it?');
    expect(words.map((w) => [w.text, w.charIndex])).toEqual([
      ['It', 0],
      ['costs', 3],
      ['42', 9],
      ['dollars', 12],
      ['isn’t', 21],
      ['it', 27],
    ]);
    for (const w of words) expect(spoken.slice(w.charIndex, w.charIndex + w.text.length)).toBe(w.text);
    // "42" is said as "forty two": forty FF oh RR DD ih, two DD ou
    const said = timeline.filter((c) => c.time >= words[2]!.start && c.time < words[2]!.end).map((c) => c.viseme);
    expect(said).toEqual(['FF', 'oh', 'RR', 'DD', 'ih', 'DD', 'ou']);
  });

  it('takes emoji out of the spoken text and sets their expression at the next word', () => {
    const { spoken, words, cues } = planSpeech('Hello 😊 world, look 😮 there');
    expect(spoken).toBe('Hello world, look there');
    expect(cues).toEqual([
      { time: words[1]!.start, charIndex: words[1]!.charIndex, emotions: 'joy:0.8' },
      { time: words[3]!.start, charIndex: spoken.indexOf('there'), emotions: 'surprise:0.7' },
    ]);
  });

  it('sets a trailing emoji’s expression at the first word of the sentence it ends', () => {
    const { spoken, words, cues } = planSpeech('Hi there. I won the race! 😄');
    expect(spoken).toBe('Hi there. I won the race!');
    expect(cues).toEqual([{ time: words[2]!.start, charIndex: 10, emotions: 'joy:1' }]);
  });

  it('reads the declared emoji table, with skin tones and variation selectors, and drops unlisted emoji', () => {
    const table: [string, string][] = [
      ['😊', 'joy:0.8'],
      ['🙂', 'joy:0.5'],
      ['😀', 'joy:0.9'],
      ['😄', 'joy:1'],
      ['😠', 'anger:0.7'],
      ['😡', 'anger:1'],
      ['😢', 'sadness:0.7'],
      ['😭', 'sadness:1'],
      ['😮', 'surprise:0.7'],
      ['😲', 'surprise:1'],
      ['😨', 'fear:0.7'],
      ['😱', 'fear:1'],
      ['🤢', 'disgust:0.7'],
      ['🤮', 'disgust:1'],
      ['😐', ''],
    ];
    for (const [emoji, emotions] of table) {
      expect(EMOJI_EMOTIONS[emoji]).toBe(emotions);
      expect(planSpeech(`${emoji} go`).cues[0]?.emotions).toBe(emotions);
    }
    expect(planSpeech('☺️ fine').cues[0]?.emotions).toBe('joy:0.6');
    expect(planSpeech('Hi😊there, 👩‍💻done!🎉').spoken).toBe('Hi there, done!');
    const dropped = planSpeech('Pizza 🍕 and 👍🏽 a flag 🇫🇷 © 2026');
    expect(dropped.spoken).toBe('Pizza and a flag © 2026');
    expect(dropped.cues).toEqual([]);
  });

  it('closes the mouth at 0 and after the end, so the timeline plays from rest', () => {
    const { timeline } = planSpeech('Mama made bread.');
    const mouth = createMouth(),
      out = new Float64Array(VISEMES.length);
    expect(mouth.start(timeline)).toBeGreaterThan(0);
    expect(mouth.sample(timeline, 0, out)[visemeIndex('sil')]).toBe(1);
    expect(mouth.sample(timeline, timeline[0]!.time, out)[visemeIndex('PP')]).toBeGreaterThan(0.5);
  });

  it('plans nothing for a text with no words, and refuses a text that is not a string or a wrong rate', () => {
    expect(planSpeech('  ... !')).toEqual({ timeline: [], words: [], cues: [], spoken: '  ... !' });
    expect(planSpeech('😊')).toEqual({
      timeline: [],
      words: [],
      cues: [{ time: 0, charIndex: 0, emotions: 'joy:0.8' }],
      spoken: '',
    });
    expect(() => planSpeech(5 as unknown as string)).toThrow(TypeError);
    expect(() => planSpeech('hi', { rate: 0 })).toThrow(
      'planSpeech(text, options): options.rate must be a number from 0.1 to 10 (1 is normal), not 0',
    );
    expect(() => planSpeech('hi', { rate: Number.NaN })).toThrow(RangeError);
  });
});
