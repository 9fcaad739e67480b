// The identity attribute as editors and frameworks see the element: the custom-elements
// manifest, the element's property typings and the JSX attributes (all generated from the
// element's attribute table) carry it.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { customElementsManifest } from '../../scripts/custom-elements.mjs';

const root = join(import.meta.dirname, '../..');

describe('identity in the generated descriptions', () => {
  const manifest = customElementsManifest(root) as {
    modules: {
      declarations?: { tagName?: string; attributes?: { name: string; description?: string; fieldName?: string }[] }[];
    }[];
  };
  const element = manifest.modules.flatMap((m) => m.declarations ?? []).find((d) => d.tagName === 'grimace-face')!;

  it('the manifest has the identity attribute, after facedata, described', () => {
    const names = element.attributes!.map((a) => a.name);
    expect(names.indexOf('identity')).toBe(names.indexOf('facedata') + 1);
    expect(element.attributes!.find((a) => a.name === 'identity')!.description).toMatch(
      /createFace\(identity\).*seed:ada/,
    );
  });

  it('the property typings and the JSX attributes have it as a string', () => {
    expect(readFileSync(join(root, 'src/element/attribute-properties.ts'), 'utf8')).toMatch(
      /get identity\(\): string;\n\s+set identity\(value: string \| null\);/,
    );
    expect(readFileSync(join(root, 'types/attributes.d.ts'), 'utf8')).toMatch(/\n  identity\?: string;/);
  });
});
