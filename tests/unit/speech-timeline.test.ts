// readTimeline (src/speech/timeline.ts): the three formats speech services and pages give, read
// from our own fixtures (tests/fixtures/speech, written in the documented formats), and the
// errors for bad ones: the right class, the entry named, nothing returned.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { AZURE_VISEMES, POLLY_VISEMES, readTimeline, type Timeline } from '../../src/speech/timeline.js';
import { VISEMES } from '../../src/facedata/visemes.js';
import { ROOT } from '../readme-blocks.js';

const WHO = 'playVisemes(timeline)';
const fixture = (name: string): string => readFileSync(join(ROOT, 'tests/fixtures/speech', name), 'utf8');
const pairs = (t: Timeline): [number, string][] => t.map((c) => [c.time, c.viseme]);

/** The error `fn` throws (it must throw). */
function thrown(fn: () => unknown): Error {
  try {
    fn();
  } catch (e) {
    return e as Error;
  }
  throw new Error('did not throw');
}

describe('readTimeline: plain cues', () => {
  it('reads [{ time, viseme }] in seconds, as given', () => {
    const t = readTimeline(JSON.parse(fixture('plain-hello.json')), WHO);
    expect(pairs(t)).toEqual([
      [0, 'sil'],
      [0.1, 'E'],
      [0.18, 'nn'],
      [0.26, 'oh'],
      [0.4, 'ou'],
      [0.55, 'sil'],
    ]);
    expect(Object.isFrozen(t) && Object.isFrozen(t[0])).toBe(true);
  });

  it('reads the same list from JSON text, and an empty list as an empty timeline', () => {
    expect(readTimeline(fixture('plain-hello.json'), WHO)).toEqual(
      readTimeline(JSON.parse(fixture('plain-hello.json')), WHO),
    );
    expect(readTimeline([], WHO)).toEqual([]);
    expect(readTimeline('  \n', WHO)).toEqual([]);
  });

  it('allows equal times and reads every one of the 15 names', () => {
    const t = readTimeline(
      VISEMES.map((viseme, i) => ({ time: Math.floor(i / 2) * 0.05, viseme })),
      WHO,
    );
    expect(t.map((c) => c.viseme)).toEqual([...VISEMES]);
  });

  it('refuses a time that is not a number with a TypeError naming the entry', () => {
    const e = thrown(() =>
      readTimeline(
        [
          { time: 0, viseme: 'sil' },
          { time: 0.1, viseme: 'aa' },
          { time: 0.2, viseme: 'E' },
          { time: 'x', viseme: 'oh' },
        ],
        WHO,
      ),
    );
    expect(e).toBeInstanceOf(TypeError);
    expect(e.message).toBe('playVisemes(timeline): timeline[3].time must be a number of seconds ≥ 0, not "x"');
  });

  it('refuses negative, endless and NaN times with a RangeError', () => {
    for (const time of [-0.1, Infinity, NaN]) {
      const e = thrown(() => readTimeline([{ time, viseme: 'aa' }], WHO));
      expect(e).toBeInstanceOf(RangeError);
      expect(e.message).toContain('timeline[0].time must be a number of seconds ≥ 0, not');
    }
  });

  it('refuses an unknown name with a RangeError, suggesting the name in the right case', () => {
    const e = thrown(() =>
      readTimeline(
        [
          { time: 0, viseme: 'aa' },
          { time: 0.1, viseme: 'pp' },
        ],
        WHO,
      ),
    );
    expect(e).toBeInstanceOf(RangeError);
    expect(e.message).toMatch(
      /^playVisemes\(timeline\): timeline\[1\]\.viseme must be one of sil, PP, .*, not "pp" \(did you mean "PP"\?\)$/,
    );
    expect(thrown(() => readTimeline([{ time: 0, viseme: 3 }], WHO))).toBeInstanceOf(TypeError);
  });

  it('refuses an unsorted list, naming both entries', () => {
    const e = thrown(() =>
      readTimeline(
        [
          { time: 0, viseme: 'aa' },
          { time: 0.5, viseme: 'E' },
          { time: 0.2, viseme: 'oh' },
        ],
        WHO,
      ),
    );
    expect(e).toBeInstanceOf(RangeError);
    expect(e.message).toBe(
      'playVisemes(timeline): timeline[2].time (0.2) is before timeline[1].time (0.5): a timeline must be sorted by time',
    );
  });

  it('refuses what is not a timeline at all, and entries that are not objects', () => {
    for (const bad of [null, 5, { time: 0, viseme: 'aa' }, undefined]) {
      const e = thrown(() => readTimeline(bad, WHO));
      expect(e).toBeInstanceOf(TypeError);
      expect(e.message).toMatch(/^playVisemes\(timeline\): timeline must be an array of cues/);
    }
    expect(thrown(() => readTimeline([{ time: 0, viseme: 'aa' }, 7], WHO)).message).toBe(
      'playVisemes(timeline): timeline[1] must be a cue { time, viseme }, not 7',
    );
    expect(thrown(() => readTimeline([{ start: 0, mouth: 'a' }], WHO)).message).toContain(
      'timeline[0] must be a cue { time, viseme }, an Azure viseme event { visemeId, audioOffset } or a Polly speech mark { time, type, value }, not an object with keys start, mouth',
    );
    expect(thrown(() => readTimeline('[{"time": 0,', WHO))).toBeInstanceOf(TypeError);
    // a hole in a sparse array is an entry that is not a cue
    expect(thrown(() => readTimeline([{ time: 0, viseme: 'aa' }, , { time: 1, viseme: 'E' }], WHO)).message).toBe(
      'playVisemes(timeline): timeline[1] must be a cue { time, viseme }, not undefined',
    );
  });
});

describe('readTimeline: Azure Speech viseme events', () => {
  it('reads ids 0–21 with offsets in 100-ns ticks (the SDK’s VisemeReceived spelling)', () => {
    const t = readTimeline(JSON.parse(fixture('azure-fish-soup.json')), WHO);
    expect(pairs(t)).toEqual([
      [0, 'sil'],
      [0.05, 'FF'],
      [0.125, 'ih'],
      [0.2, 'CH'],
      [0.31, 'SS'],
      [0.39, 'ou'],
      [0.52, 'PP'],
      [0.63, 'sil'],
    ]);
  });

  it('reads the capitalised spelling of the C# and C++ SDKs (VisemeId, AudioOffset), also from text', () => {
    expect(pairs(readTimeline(fixture('azure-pascal-case.json'), WHO))).toEqual([
      [0, 'sil'],
      [0.04375, 'kk'],
      [0.1125, 'E'],
      [0.2, 'DD'],
      [0.2875, 'sil'],
    ]);
  });

  it('reads events that carry their fields as getters, as the JavaScript SDK’s event objects do', () => {
    class VisemeEvent {
      constructor(
        private readonly offset: number,
        private readonly id: number,
      ) {}
      get audioOffset(): number {
        return this.offset;
      }
      get visemeId(): number {
        return this.id;
      }
    }
    expect(pairs(readTimeline([new VisemeEvent(0, 0), new VisemeEvent(1_000_000, 2)], WHO))).toEqual([
      [0, 'sil'],
      [0.1, 'aa'],
    ]);
  });

  it('maps every one of the 22 ids to one of our visemes', () => {
    expect(AZURE_VISEMES).toHaveLength(22);
    expect(AZURE_VISEMES.every((v) => VISEMES.includes(v))).toBe(true);
    // the lip closures and the lip–teeth contact, where a wrong choice shows most
    expect([AZURE_VISEMES[0], AZURE_VISEMES[21], AZURE_VISEMES[18], AZURE_VISEMES[7]]).toEqual([
      'sil',
      'PP',
      'FF',
      'ou',
    ]);
  });

  it('refuses id 22 with a RangeError naming the entry, and a fraction or a string id too', () => {
    const e = thrown(() => readTimeline(fixture('azure-bad-id.json'), WHO));
    expect(e).toBeInstanceOf(RangeError);
    expect(e.message).toBe(
      'playVisemes(timeline): timeline[2].visemeId must be an Azure viseme id, a whole number 0–21, not 22',
    );
    expect(thrown(() => readTimeline([{ visemeId: 1.5, audioOffset: 0 }], WHO))).toBeInstanceOf(RangeError);
    expect(thrown(() => readTimeline([{ visemeId: '3', audioOffset: 0 }], WHO))).toBeInstanceOf(TypeError);
    const offset = thrown(() => readTimeline([{ VisemeId: 3, AudioOffset: -5 }], WHO));
    expect(offset).toBeInstanceOf(RangeError);
    expect(offset.message).toBe(
      'playVisemes(timeline): timeline[0].AudioOffset must be a number of 100-ns ticks ≥ 0, not -5',
    );
  });
});

describe('readTimeline: Amazon Polly speech marks', () => {
  const expected: [number, string][] = [
    [0.005, 'ou'],
    [0.08, 'E'],
    [0.21, 'FF'],
    [0.29, 'DD'],
    [0.35, 'ou'],
    [0.43, 'PP'],
    [0.5, 'ih'],
    [0.64, 'sil'],
  ];

  it('reads JSON-lines text, skipping the word and sentence marks, times in ms', () => {
    expect(pairs(readTimeline(fixture('polly-wave-to-me.jsonl'), WHO))).toEqual(expected);
  });

  it('reads the same marks as parsed objects, and with CRLF line ends', () => {
    const lines = fixture('polly-wave-to-me.jsonl').trim().split('\n');
    expect(
      pairs(
        readTimeline(
          lines.map((l) => JSON.parse(l)),
          WHO,
        ),
      ),
    ).toEqual(expected);
    expect(pairs(readTimeline(lines.join('\r\n'), WHO))).toEqual(expected);
  });

  it('maps every Polly viseme name to one of ours', () => {
    for (const name of ['p', 't', 'S', 'T', 'f', 'k', 'i', 'r', 's', 'u', '@', 'a', 'e', 'E', 'o', 'O', 'sil']) {
      expect(VISEMES).toContain(POLLY_VISEMES[name]);
    }
    expect([POLLY_VISEMES.p, POLLY_VISEMES.f, POLLY_VISEMES.S, POLLY_VISEMES.s]).toEqual(['PP', 'FF', 'CH', 'SS']);
  });

  it('refuses an unknown viseme name with a RangeError naming the line', () => {
    const e = thrown(() => readTimeline(fixture('polly-unknown-viseme.jsonl'), WHO));
    expect(e).toBeInstanceOf(RangeError);
    expect(e.message).toMatch(
      /^playVisemes\(timeline\): timeline line 4\.value must be one of Polly's visemes sil p t S .*, not "x"$/,
    );
  });

  it('refuses unsorted marks, a line that is not JSON, and marks without any viseme', () => {
    const unsorted = thrown(() => readTimeline(fixture('polly-unsorted.jsonl'), WHO));
    expect(unsorted).toBeInstanceOf(RangeError);
    expect(unsorted.message).toBe(
      'playVisemes(timeline): timeline line 3.time (0.06) is before timeline line 2.time (0.09): a timeline must be sorted by time',
    );
    const notJson = thrown(() => readTimeline('{"time":5,"type":"viseme","value":"p"}\n{"time":9,"type":', WHO));
    expect(notJson).toBeInstanceOf(TypeError);
    expect(notJson.message).toBe(
      'playVisemes(timeline): timeline line 2 must be one JSON object (a Polly speech mark), not "{\\"time\\":9,\\"type\\":"',
    );
    const words = thrown(() => readTimeline('{"time":5,"type":"word","start":0,"end":2,"value":"Hi"}', WHO));
    expect(words).toBeInstanceOf(RangeError);
    expect(words.message).toContain('none of type "viseme"');
    expect(thrown(() => readTimeline([{ time: '5', type: 'viseme', value: 'p' }], WHO))).toBeInstanceOf(TypeError);
  });
});

describe('readTimeline: { format }', () => {
  it('reads with the format named, refusing entries of another', () => {
    const polly = fixture('polly-wave-to-me.jsonl');
    expect(readTimeline(polly, WHO, { format: 'polly' })).toEqual(readTimeline(polly, WHO));
    const e = thrown(() => readTimeline(polly, WHO, { format: 'azure' }));
    expect(e).toBeInstanceOf(TypeError);
    expect(e.message).toBe(
      'playVisemes(timeline): timeline line 1.visemeId must be an Azure viseme id, a whole number 0–21, not undefined',
    );
  });

  it('refuses an unknown format', () => {
    const e = thrown(() => readTimeline([], WHO, { format: 'ssml' as never }));
    expect(e).toBeInstanceOf(RangeError);
    expect(e.message).toBe('playVisemes(timeline): options.format must be "plain", "azure" or "polly", not "ssml"');
  });
});
