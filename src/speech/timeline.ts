// Viseme timelines: what a speech service or a page hands us, read into one sorted list of cues in
// our 15 visemes. Three formats, recognised by their first entry or named with `{ format }`:
//   plain  [{ time, viseme }]          time in seconds, viseme one of VISEMES
//   azure  [{ visemeId, audioOffset }] Azure Speech's VisemeReceived events: ids 0–21, offsets in 100-ns ticks
//   polly  {"time":125,"type":"viseme","value":"p"} per line, or those objects: Amazon Polly speech marks, ms
// A bad entry throws a TypeError (wrong type) or a RangeError (out of range, unknown, unsorted) that
// names it; nothing partial is returned. DOM-free: runs in workers and Node.
import { describe } from '../core/check.js';
import { VISEMES, visemeIndex, type Viseme } from '../facedata/visemes.js';

/** One mouth shape of a timeline: `viseme` peaks at `time`, in seconds from the start. */
export interface VisemeCue {
  readonly time: number;
  readonly viseme: Viseme;
}

/** Viseme cues sorted by time (equal times allowed), as readTimeline returns them. */
export type Timeline = readonly VisemeCue[];

/** The formats readTimeline reads. */
export type TimelineFormat = 'plain' | 'azure' | 'polly';

/** Options of readTimeline: `format` skips the recognition of the format by its first entry. */
export interface ReadTimelineOptions {
  readonly format?: TimelineFormat;
}

/**
 * Azure Speech's 22 viseme ids (en-US) in our 15, by id. The ids and their phonemes are Microsoft's
 * table in "Get facial position with viseme" (learn.microsoft.com, Azure AI Speech); the choice of
 * our viseme for each is ours, documented in docs/speech.md.
 */
export const AZURE_VISEMES: readonly Viseme[] = [
  'sil', // 0  silence
  'aa', //  1  æ ə ʌ
  'aa', //  2  ɑ
  'oh', //  3  ɔ
  'E', //   4  ɛ ʊ
  'RR', //  5  ɝ
  'ih', //  6  j i ɪ
  'ou', //  7  w u
  'oh', //  8  o
  'aa', //  9  aʊ (opens, then rounds)
  'oh', //  10 ɔɪ
  'aa', //  11 aɪ
  'kk', //  12 h (Polly's table puts h with k, g)
  'RR', //  13 ɹ
  'nn', //  14 l
  'SS', //  15 s z
  'CH', //  16 ʃ tʃ dʒ ʒ
  'TH', //  17 ð
  'FF', //  18 f v
  'DD', //  19 d t n θ
  'kk', //  20 k g ŋ
  'PP', //  21 p b m
];

/**
 * Amazon Polly's viseme names in our 15. The names and their phonemes are Amazon's table in
 * "Visemes and Amazon Polly" and the en-US phoneme/viseme table (docs.aws.amazon.com, Polly
 * developer guide); `l` appears in the en-US table beside the 17 names of the viseme page.
 */
export const POLLY_VISEMES: Readonly<Record<string, Viseme>> = Object.freeze({
  sil: 'sil',
  p: 'PP', // p b m
  t: 'DD', // t d n
  S: 'CH', // ʃ ʒ tʃ dʒ
  T: 'TH', // θ ð
  f: 'FF', // f v
  k: 'kk', // k g ŋ h
  i: 'ih', // i ɪ j
  r: 'RR', // ɹ
  s: 'SS', // s z
  u: 'ou', // u ʊ w
  '@': 'aa', // ə ɚ
  a: 'aa', // æ ɑ aɪ aʊ
  e: 'E', // eɪ
  E: 'E', // ɛ ɝ
  o: 'oh', // oʊ
  O: 'oh', // ɔ ɔɪ
  l: 'nn', // l
});

const FORMATS: readonly TimelineFormat[] = ['plain', 'azure', 'polly'];
const TICKS_PER_SECOND = 1e7;

/** An entry to read and the words that name it in a message (`timeline[3]`, `timeline line 4`). */
interface Entry {
  readonly value: unknown;
  readonly name: string;
}

/**
 * Reads a viseme timeline in any of the three formats into our cues, sorted by time. `who` starts
 * every error message: `playVisemes(timeline): timeline[3].time must be a number of seconds ≥ 0, not "x"`.
 */
export function readTimeline(input: unknown, who: string, options: ReadTimelineOptions = {}): Timeline {
  const forced = options?.format;
  if (forced !== undefined && !FORMATS.includes(forced)) {
    throw new RangeError(`${who}: options.format must be "plain", "azure" or "polly", not ${describe(forced)}`);
  }
  const entries = toEntries(input, who);
  if (entries.length === 0) return Object.freeze([]);
  const format = forced ?? detect(entries, who);
  const cues =
    format === 'plain'
      ? readPlain(entries, who)
      : format === 'azure'
        ? readAzure(entries, who)
        : readPolly(entries, who);
  return Object.freeze(cues);
}

/** An array's items or a text's JSON lines (or a JSON array in text), each with its name. */
function toEntries(input: unknown, who: string): Entry[] {
  // Array.from, not map: a hole in a sparse array is an entry too (undefined), and is refused by name
  if (Array.isArray(input)) return Array.from(input as unknown[], (value, i) => ({ value, name: `timeline[${i}]` }));
  if (typeof input !== 'string') {
    throw new TypeError(
      `${who}: timeline must be an array of cues ({ time, viseme }, Azure viseme events or Polly speech marks) or Polly speech-mark text, not ${describe(input)}`,
    );
  }
  const text = input.trim();
  if (text.startsWith('[')) {
    let parsed: unknown;
    try {
      parsed = JSON.parse(text);
    } catch (e) {
      throw new TypeError(`${who}: timeline text starts with "[" but is not a JSON array (${(e as Error).message})`);
    }
    return toEntries(parsed, who);
  }
  const entries: Entry[] = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i]!.trim();
    if (line === '') continue;
    const name = `timeline line ${i + 1}`;
    try {
      entries.push({ value: JSON.parse(line), name });
    } catch {
      throw new TypeError(`${who}: ${name} must be one JSON object (a Polly speech mark), not ${describe(line)}`);
    }
  }
  return entries;
}

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const field = (o: Record<string, unknown>, lower: string, upper: string): unknown =>
  o[lower] !== undefined ? o[lower] : o[upper];

/** The format of the first entry that is an object: the keys say which service made it. */
function detect(entries: readonly Entry[], who: string): TimelineFormat {
  const first = entries[0]!;
  const o = first.value;
  if (isObject(o)) {
    if (field(o, 'visemeId', 'VisemeId') !== undefined) return 'azure';
    if (o.type !== undefined && o.value !== undefined) return 'polly';
    if (o.viseme !== undefined) return 'plain';
  }
  const keys = isObject(o) ? Object.keys(o) : [];
  const got = keys.length ? `an object with keys ${keys.slice(0, 6).join(', ')}` : describe(o);
  throw new TypeError(
    `${who}: ${first.name} must be a cue { time, viseme }, an Azure viseme event { visemeId, audioOffset } or a Polly speech mark { time, type, value }, not ${got}`,
  );
}

function needObject(e: Entry, who: string, shape: string): Record<string, unknown> {
  if (!isObject(e.value)) throw new TypeError(`${who}: ${e.name} must be ${shape}, not ${describe(e.value)}`);
  return e.value;
}

/** A time ≥ 0 in some unit: a TypeError for a non-number, a RangeError for a negative or endless one. */
function needTime(v: unknown, what: string, unit: string, who: string): number {
  const message = `${who}: ${what} must be a number of ${unit} ≥ 0, not ${describe(v)}`;
  if (typeof v !== 'number') throw new TypeError(message);
  if (!(v >= 0) || v === Infinity) throw new RangeError(message);
  return v;
}

/** Cues in order: a cue before the one it follows is refused, naming both. */
function push(
  cues: VisemeCue[],
  time: number,
  viseme: Viseme,
  what: string,
  previous: { what: string; time: number },
  who: string,
): void {
  if (cues.length && time < previous.time) {
    throw new RangeError(
      `${who}: ${what} (${time}) is before ${previous.what} (${previous.time}): a timeline must be sorted by time`,
    );
  }
  cues.push(Object.freeze({ time, viseme }));
  previous.what = what;
  previous.time = time;
}

function readPlain(entries: readonly Entry[], who: string): VisemeCue[] {
  const cues: VisemeCue[] = [];
  const previous = { what: '', time: 0 };
  for (const e of entries) {
    const o = needObject(e, who, 'a cue { time, viseme }');
    const time = needTime(o.time, `${e.name}.time`, 'seconds', who);
    const v = o.viseme;
    if (typeof v !== 'string')
      throw new TypeError(`${who}: ${e.name}.viseme must be a viseme name (${VISEMES.join(', ')}), not ${describe(v)}`);
    if (visemeIndex(v) < 0) {
      const near = VISEMES.find((name) => name.toLowerCase() === v.toLowerCase());
      throw new RangeError(
        `${who}: ${e.name}.viseme must be one of ${VISEMES.join(', ')}, not ${describe(v)}${near ? ` (did you mean "${near}"?)` : ''}`,
      );
    }
    push(cues, time, v as Viseme, `${e.name}.time`, previous, who);
  }
  return cues;
}

function readAzure(entries: readonly Entry[], who: string): VisemeCue[] {
  const cues: VisemeCue[] = [];
  const previous = { what: '', time: 0 };
  for (const e of entries) {
    const o = needObject(e, who, 'an Azure viseme event { visemeId, audioOffset }');
    const upper = o.visemeId === undefined && o.VisemeId !== undefined;
    const idKey = upper ? 'VisemeId' : 'visemeId',
      offsetKey = upper ? 'AudioOffset' : 'audioOffset';
    const id = o[idKey];
    const idMessage = `${who}: ${e.name}.${idKey} must be an Azure viseme id, a whole number 0–21, not ${describe(id)}`;
    if (typeof id !== 'number') throw new TypeError(idMessage);
    if (!Number.isInteger(id) || id < 0 || id >= AZURE_VISEMES.length) throw new RangeError(idMessage);
    const ticks = needTime(o[offsetKey], `${e.name}.${offsetKey}`, '100-ns ticks', who);
    push(cues, ticks / TICKS_PER_SECOND, AZURE_VISEMES[id]!, `${e.name}.${offsetKey}`, previous, who);
  }
  return cues;
}

function readPolly(entries: readonly Entry[], who: string): VisemeCue[] {
  const cues: VisemeCue[] = [];
  const previous = { what: '', time: 0 };
  for (const e of entries) {
    const o = needObject(e, who, 'a Polly speech mark { time, type, value }');
    if (typeof o.type !== 'string')
      throw new TypeError(
        `${who}: ${e.name}.type must be a speech-mark type ("viseme", "word", "sentence" or "ssml"), not ${describe(o.type)}`,
      );
    if (o.type !== 'viseme') continue;
    const ms = needTime(o.time, `${e.name}.time`, 'milliseconds', who);
    const v = o.value;
    const names = Object.keys(POLLY_VISEMES).join(' ');
    if (typeof v !== 'string')
      throw new TypeError(`${who}: ${e.name}.value must be a Polly viseme name (${names}), not ${describe(v)}`);
    const ours = Object.hasOwn(POLLY_VISEMES, v) ? POLLY_VISEMES[v] : undefined;
    if (!ours)
      throw new RangeError(`${who}: ${e.name}.value must be one of Polly's visemes ${names}, not ${describe(v)}`);
    push(cues, ms / 1000, ours, `${e.name}.time`, previous, who);
  }
  if (cues.length === 0) {
    throw new RangeError(
      `${who}: timeline has ${entries.length} Polly speech marks but none of type "viseme" (ask Polly for SpeechMarkTypes ["viseme"])`,
    );
  }
  return cues;
}
