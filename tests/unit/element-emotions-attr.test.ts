import { describe, expect, it } from 'vitest';
import {
  describeEmotions,
  EmotionsSyntaxError,
  formatEmotions,
  parseEmotions,
  parseFadeTime,
} from '../../src/element/emotions-attr.js';

describe('parseEmotions', () => {
  it('reads name:value pairs separated by spaces', () => {
    expect(parseEmotions('joy:0.75 surprise:0.5')).toEqual({ joy: 0.75, surprise: 0.5 });
  });
  it('takes = as well as :, commas and semicolons, and spaces around the colon', () => {
    expect(parseEmotions(' joy=0.75,surprise : .5; ;anger:1\n\tfear: 0 ')).toEqual({
      joy: 0.75,
      surprise: 0.5,
      anger: 1,
      fear: 0,
    });
  });
  it('reads percentages', () => {
    expect(parseEmotions('joy:75% surprise=50%')).toEqual({ joy: 0.75, surprise: 0.5 });
    expect(parseEmotions('joy:100%')).toEqual({ joy: 1 });
    expect(parseEmotions('joy:12.5%')).toEqual({ joy: 0.125 });
  });
  it('is neutral for an empty or blank string', () => {
    expect(parseEmotions('')).toEqual({});
    expect(parseEmotions('  ,; ')).toEqual({});
  });
  it('keeps the order given', () => {
    expect(Object.keys(parseEmotions('surprise:1 joy:1'))).toEqual(['surprise', 'joy']);
  });
  it('says exactly what is wrong', () => {
    const cases: [string, string][] = [
      ['joy:lots', 'emotions: "joy:lots" — the value must be a number like 0.75 or a percentage like 75%'],
      ['joy', 'emotions: "joy" — an entry is a name and a value, like "joy:0.75"'],
      ['joy:', 'emotions: "joy:" — the value is missing (like "joy:0.75" or "joy:75%")'],
      [':0.5', 'emotions: ":0.5" — the emotion name is missing before the ":" (like "joy:0.75")'],
      ['joy:1.5', 'emotions: "joy:1.5" — the value must be between 0 and 1 (or 0% and 100%)'],
      ['joy:-0.1', 'emotions: "joy:-0.1" — the value must be between 0 and 1 (or 0% and 100%)'],
      ['joy:150%', 'emotions: "joy:150%" — a percentage must be between 0% and 100%'],
      ['joy:NaN', 'emotions: "joy:NaN" — the value must be a number like 0.75 or a percentage like 75%'],
      ['joy:0x1', 'emotions: "joy:0x1" — the value must be a number like 0.75 or a percentage like 75%'],
      ['joy:0.5:1', 'emotions: "joy:0.5:1" — the value must be a number like 0.75 or a percentage like 75%'],
      ['joy:0.2 joy:0.3', 'emotions: "joy:0.3" — "joy" is given twice'],
      ['__proto__:1', 'emotions: "__proto__:1" — "__proto__" is not an emotion name'],
    ];
    for (const [text, message] of cases) {
      let error: unknown;
      try {
        parseEmotions(text);
      } catch (e) {
        error = e;
      }
      expect(error, text).toBeInstanceOf(EmotionsSyntaxError);
      expect(error).toBeInstanceOf(SyntaxError);
      expect((error as Error).message).toBe(message);
    }
  });
  it('clips a huge token in the message', () => {
    expect(() => parseEmotions('joy:' + 'x'.repeat(10_000))).toThrow(/^emotions: "joy:x{56}…" — /);
  });
});

describe('formatEmotions', () => {
  it('writes the active emotions, round-tripping', () => {
    const set = { joy: 0.75, surprise: 0.5, anger: 0, fear: 1 / 3 };
    const text = formatEmotions(set);
    expect(text).toBe(`joy:0.75 surprise:0.5 fear:${1 / 3}`);
    expect(parseEmotions(text)).toEqual({ joy: 0.75, surprise: 0.5, fear: 1 / 3 });
  });
  it('is empty for neutral', () => {
    expect(formatEmotions({})).toBe('');
    expect(formatEmotions({ joy: 0 })).toBe('');
  });
});

describe('describeEmotions', () => {
  it('gives names and percentages, or "neutral"', () => {
    expect(describeEmotions({ joy: 0.75, surprise: 0.5 })).toBe('joy 75%, surprise 50%');
    expect(describeEmotions({})).toBe('neutral');
    expect(describeEmotions({ joy: 0 })).toBe('neutral');
    expect(describeEmotions({ joy: 0.001 })).toBe('joy 1%');
    expect(describeEmotions({ anger: 1 })).toBe('anger 100%');
  });
});

describe('parseFadeTime', () => {
  it('reads seconds and CSS times', () => {
    expect(parseFadeTime('0.5')).toBe(0.5);
    expect(parseFadeTime(' 2 ')).toBe(2);
    expect(parseFadeTime('0.25s')).toBe(0.25);
    expect(parseFadeTime('300ms')).toBe(0.3);
    expect(parseFadeTime('0')).toBe(0);
  });
  it('refuses the rest', () => {
    for (const t of ['', 'slow', '-1', 'NaN', '1e999', '1 s', '5min', '61', '1e305', '60001ms']) {
      expect(() => parseFadeTime(t), t).toThrow(TypeError);
    }
    expect(() => parseFadeTime('slow')).toThrow(
      'fade: "slow" — the fade time must be a number of seconds from 0 to 60, like 0.5 (or a CSS time like 0.5s or 500ms)',
    );
    expect(() => parseFadeTime('1e305')).toThrow(
      'fade: "1e305" — the fade time must be a number of seconds from 0 to 60, like 0.5 (or a CSS time like 0.5s or 500ms)',
    );
  });
});
