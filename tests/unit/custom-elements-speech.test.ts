// Speech as editors and frameworks see the element: the custom-elements manifest (generated
// from the source) has the four methods and the three events, with their detail types.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain .mjs script without type declarations
import { customElementsManifest } from '../../scripts/custom-elements.mjs';

const root = join(import.meta.dirname, '../..');

describe('speech in the generated descriptions', () => {
  const manifest = customElementsManifest(root) as {
    modules: {
      declarations?: {
        tagName?: string;
        members?: { name: string; description?: string }[];
        events?: { name: string; type: { text: string } }[];
      }[];
    }[];
  };
  const element = manifest.modules.flatMap((m) => m.declarations ?? []).find((d) => d.tagName === 'grimace-face')!;

  it('the manifest has speak, stopSpeaking, playVisemes and lipSyncAudio, with their docs', () => {
    for (const name of ['speak', 'stopSpeaking', 'playVisemes', 'lipSyncAudio']) {
      expect(element.members).toContainEqual(
        expect.objectContaining({ name, description: expect.stringMatching(/\w/) }),
      );
    }
  });

  it('the manifest has the speech events with their details', () => {
    expect(element.events).toEqual(
      expect.arrayContaining([
        expect.objectContaining({ name: 'grimace-speechstart', type: { text: 'CustomEvent<SpeechDetail>' } }),
        expect.objectContaining({ name: 'grimace-speechend', type: { text: 'CustomEvent<SpeechDetail>' } }),
        expect.objectContaining({ name: 'grimace-viseme', type: { text: 'CustomEvent<VisemeDetail>' } }),
      ]),
    );
  });
});
