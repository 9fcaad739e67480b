// Gaze and life as editors and frameworks see the element: the custom-elements manifest and
// the JSX attributes (both generated) carry the attributes, the methods and the blink event.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { customElementsManifest } from '../../scripts/custom-elements.mjs';

const root = join(import.meta.dirname, '../..');

describe('gaze and life in the generated descriptions', () => {
  const manifest = customElementsManifest(root) as {
    modules: {
      declarations?: {
        tagName?: string;
        attributes?: { name: string }[];
        members?: { name: string }[];
        events?: { name: string; type: { text: string } }[];
      }[];
    }[];
  };
  const element = manifest.modules.flatMap((m) => m.declarations ?? []).find((d) => d.tagName === 'grimace-face')!;

  it('the manifest has the gaze and alive attributes, lookAt and setLife, and the grimace-blink event', () => {
    expect(element.attributes!.map((a) => a.name)).toEqual(expect.arrayContaining(['gaze', 'alive']));
    expect(element.members!.map((m) => m.name)).toEqual(expect.arrayContaining(['lookAt', 'setLife']));
    expect(element.events).toContainEqual(
      expect.objectContaining({ name: 'grimace-blink', type: { text: 'CustomEvent<BlinkDetail>' } }),
    );
  });

  it('the JSX attributes have gaze and alive, and the events give ongrimace-blink', () => {
    const jsx = readFileSync(join(root, 'types/attributes.d.ts'), 'utf8');
    expect(jsx).toMatch(/\n  gaze\?: string;/);
    expect(jsx).toMatch(/\n  alive\?: boolean;/);
    expect(jsx).toContain('[K in keyof GrimaceEventMap as `on${K}`]');
  });
});
