// The built-in faces by name: BUILT_IN_FACES lists them, the default first; getBuiltInFace
// gives each (the default at once, the others from their own module), compiled once; they are
// different drawings with the same channels and theme slots; a name that is not one rejects.
// The named identities among them are the default face as other people (createFace(name)).
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  BUILT_IN_FACES,
  createFace,
  evaluate,
  getBuiltInFace,
  getDefaultFace,
  NAMED_IDENTITIES,
} from '../../src/index.js';
import type { Face, FaceDefinition } from '../../src/index.js';
import { DRAWN_FACES, faceDir, readBuiltInFace } from './built-in-face-files.js';

/** Every theme slot a definition's colours name. */
function themeSlots(def: FaceDefinition): string[] {
  const slots = new Set<string>();
  const walk = (v: unknown): void => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (v && typeof v === 'object') {
      const o = v as Record<string, unknown>;
      if (typeof o.rgb === 'number' && typeof o.theme === 'string') slots.add(o.theme);
      for (const [k, x] of Object.entries(o)) if (k !== 'loc') walk(x);
    }
  };
  walk(def);
  return [...slots].sort();
}

describe('built-in faces', () => {
  it('lists "default" first, then the second face, then the named identities', () => {
    expect(BUILT_IN_FACES).toEqual(['default', 'rosa', 'ada', 'kofi', 'mei', 'arjun', 'elena', 'tom']);
    expect(Object.isFrozen(BUILT_IN_FACES)).toBe(true);
    expect(DRAWN_FACES).toEqual(['default', 'rosa']);
    for (const name of DRAWN_FACES) expect(existsSync(join(faceDir(name), 'index.json')), name).toBe(true);
    // each name that is not drawn in files of its own is a named identity, and rosa is one too
    expect(Object.keys(NAMED_IDENTITIES).sort()).toEqual(BUILT_IN_FACES.filter((n) => n !== 'default').sort());
  });

  it('gives a named identity as createFace(name), compiled once', async () => {
    const ada = await getBuiltInFace('ada');
    expect(await getBuiltInFace('ada')).toBe(ada);
    expect(evaluate(ada, { joy: 0.5 })).toEqual(evaluate(await createFace('ada'), { joy: 0.5 }));
  });

  it('gives the default face as getDefaultFace() does, and each face compiled once', async () => {
    expect(await getBuiltInFace('default')).toBe(getDefaultFace());
    const rosa = await getBuiltInFace('rosa');
    expect(await getBuiltInFace('rosa')).toBe(rosa);
  });

  it('rejects a name that is not a built-in face with a TypeError naming the choices', async () => {
    for (const bad of ['nobody', '', 'Default', null, 3] as unknown[]) {
      await expect(getBuiltInFace(bad as 'default')).rejects.toThrow(TypeError);
    }
    await expect(getBuiltInFace('nobody' as 'default')).rejects.toThrow(
      'getBuiltInFace(name): name must be one of "default", "rosa", "ada", "kofi", "mei", "arjun", "elena", "tom"; got "nobody"',
    );
  });

  it('has faces with the same emotions, actions, expressions and theme slots, drawn differently', async () => {
    const faces: Face[] = await Promise.all(DRAWN_FACES.map((n) => getBuiltInFace(n)));
    const [first, ...others] = faces as [Face, ...Face[]];
    for (const face of others) {
      expect(face.emotions).toEqual(first.emotions);
      expect(face.actions).toEqual(first.actions);
      expect(face.expressions).toEqual(first.expressions);
      expect(themeSlots(face.definition)).toEqual(themeSlots(first.definition));
      // not the first drawing recoloured: the head, eyes, brows, nose and mouth are elsewhere
      const a = evaluate(first, {}),
        b = evaluate(face, {});
      for (const id of [
        'head_crown',
        'head_cheek',
        'head_jaw',
        'lid_upper',
        'lid_lower',
        'brow_line',
        'nose_tip',
        'nose_wing',
        'lip_upper',
        'lip_lower',
      ]) {
        expect(b.segments[id]!.points, id).not.toEqual(a.segments[id]!.points);
      }
      // and its own hair
      expect(face.definition.overlays[0]!.url).not.toBe(first.definition.overlays[0]!.url);
    }
  });

  it('are the faces their Facedata files describe', async () => {
    for (const name of DRAWN_FACES) {
      const built = await getBuiltInFace(name),
        read = readBuiltInFace(name).face;
      expect(evaluate(built, { joy: 0.5, surprise: 0.25 }), name).toEqual(evaluate(read, { joy: 0.5, surprise: 0.25 }));
    }
  });
});
