// English text to a viseme timeline, for the browser's speech synthesis (which gives no visemes):
// a grapheme-to-viseme approximation, not a pronouncing dictionary. Each word is read left to
// right, the longest letter group first (declared in RULES: "tch", "igh", "th", "sh", "ee", "ou"…),
// with a silent final e, a vowel made long by one (make, time, home, cute), r after a vowel, and a
// short list of very common words that break the rules (EXCEPTIONS). Numbers are spelled, emoji
// give expression cues and are not spoken, punctuation gives pauses. Times come from a speaking
// rate of about 13 visemes per second at rate 1 (SPEECH_TIMING). Limits: docs/speech.md.
import { describe } from '../core/check.js';
import type { Timeline, VisemeCue } from './timeline.js';
import type { Viseme } from '../facedata/visemes.js';

/** A word of the spoken text: where it is in `spoken` (the boundary events' charIndex) and when it is said. */
export interface SpokenWord {
  readonly text: string;
  readonly charIndex: number;
  readonly start: number;
  readonly end: number;
}

/** An expression an emoji asks for, at the word it belongs to (see planSpeech). */
export interface EmotionCue {
  readonly time: number;
  readonly charIndex: number;
  /** An emotions string, "joy:0.8"; "" for the neutral face. */
  readonly emotions: string;
}

/** What planSpeech makes of a text. */
export interface SpeechPlan {
  readonly timeline: Timeline;
  readonly words: readonly SpokenWord[];
  readonly cues: readonly EmotionCue[];
  /** The text without its emoji: what the voice reads, and what the words' charIndex counts in. */
  readonly spoken: string;
}

/** Options of planSpeech. */
export interface PlanOptions {
  /** The speaking rate, as SpeechSynthesisUtterance.rate: 1 normal, 2 twice as fast (0.1–10). */
  readonly rate?: number;
}

/**
 * The durations at rate 1, in seconds (a rate divides them, except `leadIn`): a vowel and a
 * consonant viseme (together about 13 visemes per second in running English), the pause at a
 * comma, colon, semicolon, dash or bracket, and at the end of a sentence; `leadIn` is the rest
 * before the first word, so the mouth opens from closed when the timeline plays from 0.
 */
export const SPEECH_TIMING = Object.freeze({ vowel: 0.09, consonant: 0.06, comma: 0.25, sentence: 0.45, leadIn: 0.15 });

/**
 * Emoji and the expression each sets (the emotions string of `<grimace-face emotions>`), looked
 * up without variation selectors and skin tones. An emoji not listed is removed and sets nothing.
 */
export const EMOJI_EMOTIONS: Readonly<Record<string, string>> = Object.freeze({
  '🙂': 'joy:0.5',
  '☺': 'joy:0.6',
  '😊': 'joy:0.8',
  '😀': 'joy:0.9',
  '😃': 'joy:0.9',
  '😄': 'joy:1',
  '😁': 'joy:1',
  '😆': 'joy:1',
  '😂': 'joy:1',
  '🤣': 'joy:1',
  '😍': 'joy:0.9',
  '🥰': 'joy:0.9',
  '😌': 'joy:0.4',
  '😅': 'joy:0.6 fear:0.3',
  '😠': 'anger:0.7',
  '😡': 'anger:1',
  '🤬': 'anger:1',
  '😤': 'anger:0.6',
  '🙁': 'sadness:0.4',
  '☹': 'sadness:0.6',
  '😔': 'sadness:0.5',
  '😞': 'sadness:0.6',
  '😥': 'sadness:0.6',
  '😢': 'sadness:0.7',
  '😭': 'sadness:1',
  '😯': 'surprise:0.5',
  '😳': 'surprise:0.6',
  '😮': 'surprise:0.7',
  '😲': 'surprise:1',
  '🤯': 'surprise:1',
  '😬': 'fear:0.4',
  '😧': 'fear:0.5',
  '😰': 'fear:0.6',
  '😨': 'fear:0.7',
  '😱': 'fear:1',
  '🙄': 'disgust:0.3',
  '😒': 'disgust:0.4',
  '🤢': 'disgust:0.7',
  '🤮': 'disgust:1',
  '😐': '',
  '😑': '',
  '😶': '',
});

/** Times to the microsecond, so that sums of durations print as they were meant. */
const micro = (t: number): number => Math.round(t * 1e6) / 1e6;
const VOWELS: ReadonlySet<Viseme> = new Set<Viseme>(['aa', 'E', 'ih', 'oh', 'ou']);

// ---------------------------------------------------------------------------------------------
// One word: letters to visemes

/** Where a letter group is in its word, for a rule's condition. */
interface At {
  readonly word: string;
  /** Index of the group's first letter. */
  readonly i: number;
  /** Index just after the group. */
  readonly j: number;
}

/** A letter group and its visemes, with an optional condition on where it stands. */
type Rule = readonly [letters: string, visemes: string, when?: (at: At) => boolean];

const isVowelLetter = (c: string | undefined): boolean => c !== undefined && 'aeiouy'.includes(c);
const atStart = ({ i }: At): boolean => i === 0;
const atEnd = ({ word, j }: At): boolean => j === word.length;
const before =
  (letters: string) =>
  ({ word, j }: At): boolean =>
    word[j] !== undefined && letters.includes(word[j]!);
/** r after a vowel colours it (car, her, for) unless a vowel or another r follows (very, carry). */
const rColoured = ({ word, j }: At): boolean => !isVowelLetter(word[j]) && word[j] !== 'r';
/** A vowel made long by a silent e after one consonant: make, time, home, cute, named, makes. */
const magicE = ({ word, j }: At): boolean => /^[bcdfgklmnprstvz]e[sd]?$/.test(word.slice(j));
const hasVowelBefore = (word: string, i: number): boolean => [...word.slice(0, i)].some(isVowelLetter);
/** Whether the letter before the group is one of `letters`. */
const i_after = ({ word, i }: At, letters: string): boolean => i > 0 && letters.includes(word[i - 1]!);
/** An unstressed final -ice, -ive, -ine (office, active, engine): short, whatever the e says. */
const laterSyllableEnd = (at: At): boolean =>
  hasVowelBefore(at.word, at.i) && ['', 's', 'd'].includes(at.word.slice(at.j));
/** A final e (or e before a final s or d) after a consonant, in a word with an earlier vowel, is silent. */
const silentE = ({ word, i }: At): boolean => {
  const rest = word.slice(i + 1),
    prev = word[i - 1];
  if (
    !(rest === '' || rest === 's' || rest === 'd') ||
    prev === undefined ||
    isVowelLetter(prev) ||
    !hasVowelBefore(word, i)
  )
    return false;
  if (rest === 'd' && 'td'.includes(prev)) return false; // wanted, needed
  if (rest === 's' && 'sxzh'.includes(prev)) return false; // boxes, wishes
  return true;
};

/**
 * The letter groups, longest first at each position (the order below only breaks ties between
 * groups of one length: the first whose condition holds wins). Visemes are space-separated; ""
 * is a silent group.
 */
export const RULES: readonly Rule[] = [
  // consonant groups
  ['tch', 'CH'],
  ['dge', 'CH'],
  ['sch', 'SS kk'],
  ['tion', 'CH aa nn'],
  ['sion', 'CH aa nn'],
  ['ture', 'CH RR'],
  ['nge', 'nn CH', (at) => ['', 's', 'd'].includes(at.word.slice(at.j))],
  ['th', 'TH'],
  ['sh', 'CH'],
  ['ch', 'CH'],
  ['ph', 'FF'],
  ['wh', 'ou'],
  ['ck', 'kk'],
  ['ng', 'kk'],
  ['nk', 'kk'],
  ['qu', 'kk ou'],
  ['kn', 'nn', atStart],
  ['gn', 'nn', atStart],
  ['gn', 'nn', atEnd],
  ['wr', 'RR', atStart],
  ['ps', 'SS', atStart],
  ['mb', 'PP', atEnd],
  ['gh', 'kk', atStart],
  ['gh', ''],
  // vowel groups
  ['eigh', 'E ih'],
  ['augh', 'oh'],
  ['ough', 'oh'],
  ['igh', 'aa ih'],
  ['ee', 'ih'],
  ['ea', 'ih'],
  ['ie', 'aa ih', (at) => atEnd(at) && at.word.length === 3],
  ['ie', 'ih'],
  ['oe', 'oh ou'],
  ['oo', 'ou'],
  ['ou', 'aa ou'],
  ['oa', 'oh ou'],
  ['oi', 'oh ih'],
  ['oy', 'oh ih'],
  ['ai', 'E ih'],
  ['ay', 'E ih'],
  ['ei', 'E ih'],
  ['ey', 'ih', (at) => atEnd(at) && at.word.length > 4],
  ['ey', 'E ih'],
  ['au', 'oh'],
  ['aw', 'oh'],
  ['ew', 'ou'],
  ['ue', 'ou'],
  ['ui', 'ou'],
  ['ow', 'aa ou', (at) => !atEnd(at) || at.word.length <= 3],
  ['ow', 'oh ou'],
  ['ar', 'aa RR', rColoured],
  ['or', 'RR', (at) => i_after(at, 'w') && rColoured(at)],
  ['or', 'oh RR', rColoured],
  ['er', 'RR', rColoured],
  ['ir', 'RR', rColoured],
  ['ur', 'RR', rColoured],
  ['ice', 'ih SS', laterSyllableEnd],
  ['ive', 'ih FF', laterSyllableEnd],
  ['ine', 'ih nn', laterSyllableEnd],
  ['oor', 'oh RR'],
  ['ind', 'aa ih nn DD', atEnd],
  ['ild', 'aa ih nn DD', atEnd],
  ['old', 'oh ou nn DD'],
  ['all', 'oh nn', (at) => atEnd(at) || before('s')(at)],
  ['alk', 'oh kk'],
  // single vowels
  ['a', 'E ih', magicE],
  ['a', 'aa'],
  ['e', '', silentE],
  ['e', 'ih', magicE],
  ['e', 'ih', (at) => atEnd(at) && !hasVowelBefore(at.word, at.i)],
  ['e', 'E'],
  ['i', 'aa ih', magicE],
  ['i', 'aa ih', atEnd],
  ['i', 'ih'],
  ['o', 'oh ou', magicE],
  ['o', 'oh ou', atEnd],
  ['o', 'aa'],
  ['u', 'ou', (at) => magicE(at) && i_after(at, 'rlj')],
  ['u', 'ih ou', magicE],
  ['u', 'ou', ({ word, j }) => word.startsWith('ll', j) || word.startsWith('sh', j)],
  ['u', 'aa'],
  ['y', 'ih', (at) => atStart(at) && isVowelLetter(at.word[1])],
  ['y', 'aa ih', (at) => magicE(at) || (atEnd(at) && !hasVowelBefore(at.word, at.i))],
  ['y', 'ih'],
  // single consonants
  ['c', 'SS', before('eiy')],
  ['c', 'kk'],
  ['g', 'CH', (at) => before('eiy')(at) && at.word[at.i - 1] !== 'g'],
  ['g', 'kk'],
  ['x', 'SS', atStart],
  ['x', 'kk SS'],
  ['b', 'PP'],
  ['m', 'PP'],
  ['p', 'PP'],
  ['f', 'FF'],
  ['v', 'FF'],
  ['d', 'DD'],
  ['t', 'DD'],
  ['n', 'nn'],
  ['l', 'nn'],
  ['r', 'RR'],
  ['s', 'SS'],
  ['z', 'SS'],
  ['j', 'CH'],
  ['k', 'kk'],
  ['q', 'kk'],
  ['w', 'ou'],
  ['h', ''],
  // letters that are not a–z after accents are taken off
  ['ß', 'SS'],
  ['æ', 'aa'],
  ['ø', 'oh'],
  ['œ', 'E'],
  ['þ', 'TH'],
  ['ð', 'TH'],
  ['ł', 'nn'],
];

/** Titles whose full stop does not end a sentence (their visemes are in EXCEPTIONS). */
const TITLES: ReadonlySet<string> = new Set(['mr', 'mrs', 'ms', 'dr', 'st']);

/** Very common words the rules get wrong, as said (visemes space-separated). */
export const EXCEPTIONS: Readonly<Record<string, string>> = Object.freeze({
  the: 'TH aa',
  a: 'aa',
  oh: 'oh ou',
  i: 'aa ih',
  of: 'aa FF',
  to: 'DD ou',
  do: 'DD ou',
  two: 'DD ou',
  who: 'ou',
  you: 'ih ou',
  your: 'ih oh RR',
  are: 'aa RR',
  one: 'ou aa nn',
  once: 'ou aa nn SS',
  were: 'ou RR',
  where: 'ou E RR',
  there: 'TH E RR',
  their: 'TH E RR',
  have: 'aa FF',
  give: 'kk ih FF',
  live: 'nn ih FF',
  love: 'nn aa FF',
  come: 'kk aa PP',
  some: 'SS aa PP',
  done: 'DD aa nn',
  none: 'nn aa nn',
  gone: 'kk aa nn',
  said: 'SS E DD',
  says: 'SS E SS',
  does: 'DD aa SS',
  any: 'E nn ih',
  many: 'PP E nn ih',
  eye: 'aa ih',
  friend: 'FF RR E nn DD',
  people: 'PP ih PP nn',
  put: 'PP ou DD',
  could: 'kk ou DD',
  would: 'ou DD',
  should: 'CH ou DD',
  "don't": 'DD oh ou nn DD',
  "won't": 'ou oh ou nn DD',
  get: 'kk E DD',
  girl: 'kk RR nn',
  begin: 'PP ih kk ih nn',
  together: 'DD aa kk E TH RR',
  forget: 'FF oh RR kk E DD',
  own: 'oh ou nn',
  through: 'TH RR ou',
  though: 'TH oh ou',
  enough: 'ih nn aa FF',
  key: 'kk ih',
  ok: 'oh ou kk E ih',
  okay: 'oh ou kk E ih',
  only: 'oh ou nn ih',
  over: 'oh ou FF RR',
  most: 'PP oh ou SS DD',
  almost: 'oh nn PP oh ou SS DD',
  both: 'PP oh ou TH',
  open: 'oh ou PP E nn',
  woman: 'ou PP aa nn',
  women: 'ou ih PP ih nn',
  "i'm": 'aa ih PP',
  "i'll": 'aa ih nn',
  "i've": 'aa ih FF',
  "i'd": 'aa ih DD',
  mr: 'PP ih SS DD RR',
  mrs: 'PP ih SS ih SS',
  ms: 'PP ih SS',
  dr: 'DD aa kk DD RR',
  st: 'SS E ih nn DD',
});

const RULES_AT = ((): ReadonlyMap<string, readonly Rule[]> => {
  const byFirst = new Map<string, Rule[]>();
  for (const rule of RULES) {
    const list = byFirst.get(rule[0][0]!) ?? [];
    list.push(rule);
    byFirst.set(rule[0][0]!, list);
  }
  // longest first; a stable sort keeps the declared order among groups of one length
  for (const list of byFirst.values()) list.sort((a, b) => b[0].length - a[0].length);
  return byFirst;
})();

/** Letters our rules have no group for (other scripts) still move the mouth: a viseme by code point. */
const GENERIC: readonly Viseme[] = ['aa', 'DD', 'E', 'nn', 'oh', 'SS', 'ih', 'kk'];

const split = (visemes: string): Viseme[] => (visemes === '' ? [] : (visemes.split(' ') as Viseme[]));
/** A doubled letter is one sound: a viseme right after the same one is not repeated. */
const add = (out: Viseme[], v: Viseme): void => {
  if (out[out.length - 1] !== v) out.push(v);
};

/** The visemes of one word by the rules above (letters only; case, accents and apostrophes ignored). */
export function wordVisemes(word: string): Viseme[] {
  const w = word.normalize('NFD').replace(/\p{M}/gu, '').toLowerCase().replace(/’/g, "'");
  const known = EXCEPTIONS[w];
  if (known !== undefined && Object.hasOwn(EXCEPTIONS, w)) return split(known);
  const letters = w.replace(/'/g, '');
  const out: Viseme[] = [];
  for (let i = 0; i < letters.length;) {
    const c = letters[i]!;
    const rule = RULES_AT.get(c)?.find(
      ([group, , when]) => letters.startsWith(group, i) && (!when || when({ word: letters, i, j: i + group.length })),
    );
    if (rule) {
      for (const v of split(rule[1])) add(out, v);
      i += rule[0].length;
    } else {
      const code = c.codePointAt(0)!;
      if (/\p{L}/u.test(c)) add(out, GENERIC[code % GENERIC.length]!);
      i += code > 0xffff ? 2 : 1;
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Numbers as words

const ONES = [
  'zero',
  'one',
  'two',
  'three',
  'four',
  'five',
  'six',
  'seven',
  'eight',
  'nine',
  'ten',
  'eleven',
  'twelve',
  'thirteen',
  'fourteen',
  'fifteen',
  'sixteen',
  'seventeen',
  'eighteen',
  'nineteen',
];
const TENS = ['', '', 'twenty', 'thirty', 'forty', 'fifty', 'sixty', 'seventy', 'eighty', 'ninety'];
const SCALES = ['', 'thousand', 'million', 'billion', 'trillion'];

function below1000(n: number): string[] {
  const out: string[] = [];
  if (n >= 100) out.push(ONES[Math.floor(n / 100)]!, 'hundred');
  const r = n % 100;
  if (r >= 20) out.push(TENS[Math.floor(r / 10)]!, ...(r % 10 ? [ONES[r % 10]!] : []));
  else if (r > 0 || out.length === 0) out.push(ONES[r]!);
  return out;
}

/** A number as it is read: "1,250.5" → one thousand two hundred fifty point five; very long ones digit by digit. */
export function numberWords(digits: string): string[] {
  const [whole = '', fraction] = digits.replace(/,/g, '').split('.');
  const out: string[] = [];
  if (whole.length > 15) out.push(...[...whole].map((d) => ONES[Number(d)]!));
  else {
    let n = Number(whole);
    if (n === 0) out.push('zero');
    for (let scale = 0; n > 0; scale++, n = Math.floor(n / 1000)) {
      const group = n % 1000;
      if (group) out.unshift(...below1000(group), ...(SCALES[scale] ? [SCALES[scale]!] : []));
    }
  }
  if (fraction) out.push('point', ...[...fraction].map((d) => ONES[Number(d)]!));
  return out;
}

// ---------------------------------------------------------------------------------------------
// A text: emoji out, words and pauses, times

// An emoji with its modifiers, variation selectors and zero-width-joined parts, or a flag; © and ® are text.
const EMOJI =
  /(?![©®])\p{Extended_Pictographic}(?:\p{Emoji_Modifier}|\uFE0F|\u20E3)*(?:\u200D\p{Extended_Pictographic}(?:\p{Emoji_Modifier}|\uFE0F)*)*|\p{Regional_Indicator}{2}/gu;
// A number (1,250.5), a word (letters with inner apostrophes), or pause punctuation.
const TOKEN =
  /(\d{1,3}(?:,\d{3})+(?:\.\d+)?|\d+(?:\.\d+)?)|([\p{L}\p{M}]+(?:['’][\p{L}\p{M}]+)*)|([.!?…]+)|([,;:()\u2013\u2014]|\s-\s)/gu;

/**
 * Plans the speaking of an English text: its timeline, its words with their place in `spoken`
 * (the text without emoji, for the synthesis's boundary events) and times, and the expression
 * cues of its emoji. An emoji sets its expression at the next word; one after the last word of the
 * text, at the first word of the sentence it ends ("I won! 😄" smiles while it says so).
 */
export function planSpeech(text: string, options: PlanOptions = {}): SpeechPlan {
  if (typeof text !== 'string')
    throw new TypeError(`planSpeech(text, options): text must be a string, not ${describe(text)}`);
  const rate = options?.rate ?? 1;
  if (typeof rate !== 'number' || !(rate >= 0.1 && rate <= 10)) {
    throw new RangeError(
      `planSpeech(text, options): options.rate must be a number from 0.1 to 10 (1 is normal), not ${describe(rate)}`,
    );
  }
  const { spoken, emoji } = removeEmoji(text);

  const cues: VisemeCue[] = [];
  const words: SpokenWord[] = [];
  const sentenceStarts: number[] = []; // index in `words` of each sentence's first word
  let time = SPEECH_TIMING.leadIn;
  let pause = 0; // the pause owed before the next word
  let newSentence = true;
  let lastWordEnd = -1;
  const say = (v: Viseme): void => {
    const last = cues[cues.length - 1];
    if (last?.viseme !== v) cues.push({ time: micro(time), viseme: v });
    time += (VOWELS.has(v) ? SPEECH_TIMING.vowel : SPEECH_TIMING.consonant) / rate;
  };

  for (const m of spoken.matchAll(TOKEN)) {
    const [, number, word, stop, comma] = m;
    // the full stop of a title (Mr. Smith) is no pause
    if (stop === '.' && m.index === lastWordEnd && TITLES.has(words[words.length - 1]!.text.toLowerCase())) continue;
    if (stop || comma) {
      pause = Math.max(pause, (stop ? SPEECH_TIMING.sentence : SPEECH_TIMING.comma) / rate);
      if (stop) newSentence = true;
      continue;
    }
    if (pause > 0 && words.length) {
      cues.push({ time: micro(time), viseme: 'sil' });
      time += pause;
    }
    pause = 0;
    if (newSentence) sentenceStarts.push(words.length);
    newSentence = false;
    const start = time;
    for (const part of number ? numberWords(number) : [word!]) for (const v of wordVisemes(part)) say(v);
    words.push({ text: m[0], charIndex: m.index, start: micro(start), end: micro(time) });
    lastWordEnd = m.index + m[0].length;
  }
  if (cues.length) cues.push({ time: micro(time), viseme: 'sil' });

  const emotionCues = emoji.map(({ at, emotions }): EmotionCue => {
    let k = words.findIndex((w) => w.charIndex >= at);
    if (k < 0) k = sentenceStarts[sentenceStarts.length - 1] ?? -1;
    const w = words[k];
    return Object.freeze({ time: w ? w.start : 0, charIndex: w ? w.charIndex : 0, emotions });
  });
  return Object.freeze({
    timeline: Object.freeze(cues.map((c) => Object.freeze(c))),
    words: Object.freeze(words.map((w) => Object.freeze(w))),
    cues: Object.freeze(emotionCues),
    spoken,
  });
}

/**
 * The text without emoji (without the space an emoji leaves doubled, with one where it joined two words), and where
 * each listed one was.
 */
function removeEmoji(text: string): { spoken: string; emoji: { at: number; emotions: string }[] } {
  let spoken = '',
    pos = 0;
  const emoji: { at: number; emotions: string }[] = [];
  for (const m of text.matchAll(EMOJI)) {
    spoken += text.slice(pos, m.index);
    pos = m.index + m[0].length;
    if (spoken === '' || /\s$/.test(spoken)) pos += /^\s*/.exec(text.slice(pos))![0].length;
    else if (/^[\p{L}\p{N}]/u.test(text.slice(pos, pos + 2))) spoken += ' '; // "hi😊there": two words still
    const key = m[0].replace(/[\uFE0F\u20E3]|\p{Emoji_Modifier}/gu, '');
    if (Object.hasOwn(EMOJI_EMOTIONS, key)) emoji.push({ at: spoken.length, emotions: EMOJI_EMOTIONS[key]! });
  }
  spoken += text.slice(pos);
  // an emoji at the end leaves no space behind it
  return { spoken: /\s$/.test(text) ? spoken : spoken.trimEnd(), emoji };
}
