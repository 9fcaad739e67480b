// Attribute values: numbers, colours and booleans as Facedata writes them.
// Each parser returns undefined for bad input; the caller knows the element and reports it.

import type { Color } from './types.js';

// Decimal notation only: hex, '', 'NaN' and 'Infinity' are not numbers in Facedata.
const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

export function parseNumber(text: string): number | undefined {
  if (!NUMBER.test(text)) return undefined;
  const value = Number(text);
  // '1e999' passes the pattern but overflows to Infinity.
  return Number.isFinite(value) ? value : undefined;
}

export function parseBoolean(text: string): boolean | undefined {
  if (text === 'true') return true;
  if (text === 'false') return false;
  return undefined;
}

/** A theme name in `skin:0xF1C27D`; it becomes the CSS custom property `--grimace-skin`. */
const THEMED = /^([a-z][a-z0-9-]*):(.*)$/;
// 0x with 1–6 digits, as Flash read it (0x0 is black); #RRGGBB as in CSS.
const HEX = /^(?:0[xX]([0-9a-fA-F]{1,6})|#([0-9a-fA-F]{6}))$/;

export function parseColor(text: string): Color | undefined {
  const themed = THEMED.exec(text);
  const hex = HEX.exec(themed ? (themed[2] ?? '') : text);
  if (!hex) return undefined;
  const rgb = parseInt(hex[1] ?? hex[2] ?? '', 16);
  return themed ? { rgb, theme: themed[1] ?? '' } : { rgb };
}

export const COLOR_FORMS = '0xRRGGBB, #RRGGBB or name:0xRRGGBB';
