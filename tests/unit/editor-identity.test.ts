// The editor's identity panel, its pure parts (demo/editor/identity.ts) and the state it keeps
// (demo/editor/state.ts): what a face offers (its own morphs too), an identity fitted to a face,
// the string that says it (the short code, or the readable spelling for morphs the code has no
// place for) and the person as a face of its own.
import { describe, expect, it } from 'vitest';
import {
  compileFace,
  createFace,
  formatIdentity,
  getDefaultFace,
  identityFromSeed,
  IDENTITY_PARAMETERS,
  parseIdentity,
  readFacedata,
  renderSVG,
} from '../../src/index.js';
import type { FaceDefinition, MorphDef, StyleDef } from '../../src/index.js';
import {
  fitIdentity,
  identityControls,
  identityText,
  personDefinition,
  randomIdentity,
  snapIdentity,
} from '../../demo/editor/identity.js';
import { EditorState } from '../../demo/editor/state.js';
import { readBuiltInFace } from './built-in-face-files.js';

/** The built-in face as the editor opens it: from its files, with every morph and style. */
const DEF = readFacedata(readBuiltInFace('default').sources);
const loc = { file: 'own.xml', line: 1, column: 1 };
/** The built-in face with a morph and a kind of style of its own, which the library's tables do not know. */
const OWN: FaceDefinition = {
  ...DEF,
  morphs: [
    ...(DEF.morphs ?? []),
    { id: 'freckles', label: 'freckle spread', min: 0, max: 2, moves: [], loc } as MorphDef,
  ],
  styles: [
    ...(DEF.styles ?? []),
    ...['cap', 'beanie'].map((id): StyleDef => ({
      kind: 'hat',
      id,
      isDefault: false,
      features: [],
      overlays: [],
      loc,
    })),
  ],
};

describe('identity controls', () => {
  it("offers a slider per morph, grouped as the table groups them, the face's own last, and a choice per kind of style", () => {
    const c = identityControls(OWN);
    const ids = c.groups.flatMap((g) => g.parameters.map((p) => p.id));
    expect(ids).toEqual([...IDENTITY_PARAMETERS.map((p) => p.id), 'freckles']);
    expect(c.groups.at(-1)).toEqual({
      name: 'other',
      parameters: [{ id: 'freckles', label: 'freckle spread', min: 0, max: 2 }],
    });
    expect(c.groups[0]!.name).toBe('face');
    expect(c.choices.map((x) => x.kind).sort()).toEqual(
      [...new Set([...(DEF.styles ?? []).map((x) => x.kind), 'hat'])].sort(),
    );
    // a kind without a default draws nothing unless chosen
    expect(c.choices.find((x) => x.kind === 'hat')).toEqual({
      kind: 'hat',
      label: 'hat',
      fallback: 'none',
      options: [
        { id: 'none', label: 'none' },
        { id: 'cap', label: 'cap' },
        { id: 'beanie', label: 'beanie' },
      ],
    });
    expect(c.colors.map((x) => x.slot)).toEqual(['skin', 'hair', 'iris']);
  });

  it('a face without morphs or styles offers none (its colours only)', () => {
    const { morphs: _, styles: __, ...plain } = DEF;
    const c = identityControls(plain);
    expect(c.groups).toEqual([]);
    expect(c.choices).toEqual([]);
    expect(c.colors.length).toBeGreaterThan(0);
  });
});

describe('an identity fitted to a face', () => {
  it('drops what the face lacks, clamps values to their range, leaves zeros out', () => {
    expect(
      fitIdentity(OWN, {
        values: { face_width: 3, jaw: 0, freckles: -1, nope: 1 },
        styles: { hat: 'cap', hats: 'top', beard: 'mohawk' },
        colors: { skin: 0x8d5524, nope: 1 },
      }),
    ).toEqual({ values: { face_width: 1 }, styles: { hat: 'cap' }, colors: { skin: 0x8d5524 } });
  });

  it('keeps the person a seed gives, and the editor state keeps it fitted through edits and a new face', () => {
    const seeded = identityFromSeed('ada@example.org');
    // the seed's person, as far as the face has its parameters and styles (all of them, for the built-in face)
    expect(formatIdentity(randomIdentity(DEF, 'ada@example.org'))).toBe(formatIdentity(fitIdentity(DEF, seeded)));
    expect(Object.keys(randomIdentity(DEF, 'ada@example.org').values ?? {}).length).toBeGreaterThan(10);
    // the face's own morph gets a value from the seed too, the same each time
    const own = randomIdentity(OWN, 'ada@example.org');
    expect(own.values!['freckles']).toBe(randomIdentity(OWN, 'ada@example.org').values!['freckles']);
    expect(own.values!['freckles']).toBeGreaterThan(0);
    const state = new EditorState(OWN);
    state.setIdentity({ values: { freckles: 5 } });
    expect(state.identity).toEqual({ values: { freckles: 2 } });
    state.open(DEF);
    expect(state.identity).toEqual({});
  });
});

describe('the identity as text, and the person as a face', () => {
  it('writes the short code when it says everything, else the readable spelling, and either reads back', () => {
    const person = snapIdentity(DEF, { values: { face_width: 0.4 }, styles: { hair: 'bun' } });
    const text = identityText(person);
    expect(text).toMatch(/^~1/);
    expect(snapIdentity(DEF, parseIdentity(text))).toEqual(person);
    expect(identityText(snapIdentity(DEF, parseIdentity(text)))).toBe(text);
    const custom = identityText(fitIdentity(OWN, { values: { face_width: 0.5, freckles: 1.25 } }));
    expect(custom).toBe('face_width:0.5 freckles:1.25');
    expect(fitIdentity(OWN, parseIdentity(custom))).toEqual({ values: { face_width: 0.5, freckles: 1.25 } });
  });

  it('makes the person a face of its own: the identity applied, no morphs or styles left to apply again', () => {
    const identity = identityFromSeed('kofi@example.org');
    const def = personDefinition(DEF, identity);
    expect(def.morphs).toBeUndefined();
    expect(def.styles).toBeUndefined();
    const drawn = renderSVG(compileFace(def), { joy: 0.5 }, { idPrefix: 'p' });
    expect(drawn).not.toBe(renderSVG(getDefaultFace(), { joy: 0.5 }, { idPrefix: 'p' }));
    // compiled again (as a saved file would be): the same person, not the defaults applied over it
    expect(renderSVG(compileFace(personDefinition(def, {})), { joy: 0.5 }, { idPrefix: 'p' })).toBe(drawn);
  });

  it("draws the built-in face's person as createFace does (the ink a deep skin tone needs too)", async () => {
    // every path with its colours (the overlays' images are files here, data: URLs in createFace's face)
    const paths = (svg: string): string[] => svg.match(/<path [^>]*>/g) ?? [];
    for (const seed of ['kofi@example.org', 'ada@example.org']) {
      const identity = identityFromSeed(seed);
      const mine = paths(renderSVG(compileFace(personDefinition(DEF, identity)), { fear: 0.7 }, { idPrefix: 'p' }));
      expect(mine.length).toBeGreaterThan(20);
      expect(mine).toEqual(paths(renderSVG(await createFace(identity), { fear: 0.7 }, { idPrefix: 'p' })));
    }
    const deep = personDefinition(DEF, { colors: { skin: 0x4e2c1d } });
    expect(renderSVG(compileFace(deep), {}, { idPrefix: 'p' })).toContain('#140c08');
  });
});
