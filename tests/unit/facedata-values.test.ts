// Attribute value parsing: numbers, colours (incl. themable), booleans.
import { describe, expect, it } from 'vitest';
import { parseBoolean, parseColor, parseNumber } from '../../src/facedata/values.js';

describe('parseNumber', () => {
  it('reads decimal numbers', () => {
    expect(['0', '12', '-3.5', '+2', '.5', '1.', '1e3', '2.5E-2', '-0'].map(parseNumber)).toEqual([
      0, 12, -3.5, 2, 0.5, 1, 1000, 0.025, -0,
    ]);
  });

  it('rejects what is not a finite decimal number', () => {
    for (const text of [
      '',
      ' ',
      'NaN',
      'Infinity',
      '-Infinity',
      '1e999',
      '-1e999',
      '0x10',
      '1_000',
      '12px',
      '1,5',
      '1 2',
      '.',
      'e3',
      '--1',
    ]) {
      expect(parseNumber(text), JSON.stringify(text)).toBeUndefined();
    }
  });
});

describe('parseColor', () => {
  it('reads 0x (1 to 6 digits, as Flash did) and #RRGGBB', () => {
    expect(parseColor('0xF1C27D')).toEqual({ rgb: 0xf1c27d });
    expect(parseColor('0x0')).toEqual({ rgb: 0 });
    expect(parseColor('0Xabc')).toEqual({ rgb: 0xabc });
    expect(parseColor('#0a0B0c')).toEqual({ rgb: 0x0a0b0c });
  });

  it('reads themable colours: name:0xRRGGBB', () => {
    expect(parseColor('skin:0xF1C27D')).toEqual({ rgb: 0xf1c27d, theme: 'skin' });
    expect(parseColor('eye-2:#112233')).toEqual({ rgb: 0x112233, theme: 'eye-2' });
  });

  it('rejects anything else', () => {
    for (const text of [
      '',
      'red',
      '0x',
      '0x1234567',
      '#FFF',
      '#GGGGGG',
      '0xF1C27D ',
      'Skin:0x0',
      '2x:0x0',
      'skin:',
      ':0x0',
      'a:b:0x0',
      'skin:red',
      'red" onload="x',
    ]) {
      expect(parseColor(text), JSON.stringify(text)).toBeUndefined();
    }
  });
});

describe('parseBoolean', () => {
  it('reads exactly true and false', () => {
    expect([parseBoolean('true'), parseBoolean('false')]).toEqual([true, false]);
    expect(['TRUE', 'yes', '1', '', 'False'].map(parseBoolean)).toEqual([
      undefined,
      undefined,
      undefined,
      undefined,
      undefined,
    ]);
  });
});
