// The attributes' typings are generated from the element's one table of them: the files in
// the tree are what the generator writes now (run `npm run build` after changing the table).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { attributeTable, attributeTypings } from '../../scripts/attribute-types.mjs';
import { GrimaceFaceElement } from '../../src/element/element.js';

const root = join(import.meta.dirname, '../..');

describe('the attribute table', () => {
  it('gives the typings in the tree, which are not stale', () => {
    for (const [file, text] of Object.entries(attributeTypings(root))) {
      expect(readFileSync(join(root, file), 'utf8'), `${file} is stale: run npm run build`).toBe(text);
    }
  });

  it('gives the observed attributes and a property for each', () => {
    const table: { name: string; property: string }[] = attributeTable(root);
    expect(GrimaceFaceElement.observedAttributes).toEqual([...table.map((a) => a.name), 'aria-label']);
    for (const a of table)
      expect(Object.getOwnPropertyDescriptor(GrimaceFaceElement.prototype, a.property)?.set, a.property).toBeTypeOf(
        'function',
      );
  });
});
