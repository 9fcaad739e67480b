// The writer's last step: the element tree as XML text, two spaces an indent, numbers, colours
// and text checked as they are written.
import { LIMITS, NOT_XML_CHAR } from '../xml.js';
import { THEME_NAME } from '../names.js';
import type { Color } from '../types.js';
import { element, FN, type AttrValue, type XmlNode } from './tree.js';

const INDENT = '  ';

export function print(children: readonly XmlNode[]): string {
  const lines = ['<?xml version="1.0" encoding="UTF-8"?>'];
  printNode(element('facedata', {}, children), '', '', lines);
  return lines.join('\n') + '\n';
}

/** Appends the node's lines; `path` names its ancestors for error messages. */
function printNode(node: XmlNode, indent: string, path: string, lines: string[]): void {
  const where = `${path}<${node.name}${typeof node.attrs.id === 'string' ? ` id="${node.attrs.id}"` : ''}>`;
  const open = `${indent}<${node.name}${attributes(node, where)}`;
  if (node.children.length === 0) lines.push(`${open}/>`);
  else if (node.inline) lines.push(`${open}>${node.children.map((c) => inlineNode(c, where)).join('')}</${node.name}>`);
  else {
    lines.push(`${open}>`);
    for (const child of node.children) printNode(child, indent + INDENT, where, lines);
    lines.push(`${indent}</${node.name}>`);
  }
}

function inlineNode(node: XmlNode, path: string): string {
  const where = `${path}<${node.name}>`;
  const open = `<${node.name}${attributes(node, where)}`;
  return node.children.length === 0
    ? `${open}/>`
    : `${open}>${node.children.map((c) => inlineNode(c, where)).join('')}</${node.name}>`;
}

function attributes(node: XmlNode, where: string): string {
  let text = '';
  for (const [name, value] of Object.entries(node.attrs)) {
    if (value !== undefined) text += ` ${name}="${attributeText(value, `${where} ${name}`)}"`;
  }
  return text;
}

function attributeText(value: AttrValue, where: string): string {
  if (typeof value === 'number') return numberText(value, where);
  if (typeof value === 'boolean') return String(value);
  if (typeof value === 'string') return escapeAttribute(value, where);
  return formatColor(value, where);
}

/**
 * The shortest decimal that reads back as the value rounded to 15 significant digits: a
 * decimal of up to 15 digits survives the trip through a double exactly, so what a file said
 * comes back as it was, and the noise of arithmetic beyond that goes. No "e+" (not an NMTOKEN).
 */
export function numberText(value: number, where = 'a number'): string {
  if (typeof value !== 'number' || !Number.isFinite(value) || Math.abs(value) > LIMITS.magnitude) {
    throw new TypeError(`${FN}: ${where} is ${String(value)}; a number must be finite and within ±${LIMITS.magnitude}`);
  }
  if (Object.is(value, -0)) return '-0';
  return String(Number(value.toPrecision(15))).replace('e+', 'e');
}

/** 0xRRGGBB, or theme:0xRRGGBB for a themable colour. */
function formatColor(color: Color, where: string): string {
  const { rgb, theme } = color;
  if (!Number.isInteger(rgb) || rgb < 0 || rgb > 0xffffff)
    throw new TypeError(`${FN}: ${where} has rgb ${String(rgb)}; a colour is an integer from 0 to 0xFFFFFF`);
  if (theme !== undefined && !THEME_NAME.test(theme))
    throw new TypeError(
      `${FN}: ${where} has theme ${JSON.stringify(theme)}; a theme name is lower case letters, digits and hyphens`,
    );
  const hex = `0x${rgb.toString(16).toUpperCase().padStart(6, '0')}`;
  return theme === undefined ? hex : `${theme}:${hex}`;
}

const ESCAPES: Readonly<Record<string, string>> = {
  '&': '&amp;',
  '<': '&lt;',
  '>': '&gt;',
  '"': '&quot;',
  '\t': '&#9;',
  '\n': '&#10;',
  '\r': '&#13;',
};

/**
 * The value as a double-quoted attribute; tab, LF and CR as references, which XML keeps (literal ones it reads as
 * spaces).
 */
function escapeAttribute(value: string, where: string): string {
  const bad = value.search(NOT_XML_CHAR);
  if (bad >= 0) {
    const code = value.codePointAt(bad)!.toString(16).toUpperCase().padStart(4, '0');
    throw new TypeError(`${FN}: ${where} holds the character U+${code}, which XML cannot carry`);
  }
  return value.replace(/[&<>"\t\n\r]/g, (c) => ESCAPES[c]!);
}
