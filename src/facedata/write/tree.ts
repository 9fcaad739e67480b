// The element tree the writer builds and prints: a node is a name, its attributes in the DTD's
// order and its children.
import type { Color } from '../types.js';

/** The writer's name in its messages. */
export const FN = 'writeFacedata(definition, options)';

export type AttrValue = string | number | boolean | Color;

export interface XmlNode {
  readonly name: string;
  /** In the DTD's order; undefined values are left out. */
  readonly attrs: Readonly<Record<string, AttrValue | undefined>>;
  readonly children: readonly XmlNode[];
  /** Printed on one line with its children (a mapping reads best so). */
  readonly inline: boolean;
}

export function element(
  name: string,
  attrs: XmlNode['attrs'],
  children: readonly XmlNode[] = [],
  inline = false,
): XmlNode {
  return { name, attrs, children, inline };
}
