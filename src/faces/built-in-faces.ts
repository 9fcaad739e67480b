// The built-in faces by name. The first, "default", is in the bundle (default-face.ts); the
// others are modules of their own, generated like it from facedata/faces/NAME/ by
// scripts/default-face.mjs and imported on first use, so a page that shows only the default
// face never loads them (the light entry's build makes each a file next to it). The named
// identities are the default face as people of the identity space (src/identity/named.ts),
// made by createFace on first use.
import { fail } from '../core/check.js';
import { compileFace } from '../core/compile.js';
import { expandDefinition, type CompactDefinition } from '../core/compact-format.js';
import { getDefaultFace } from './default-face.js';
import { createFace } from './create-face.js';
import type { Face } from '../core/types.js';

/** The named identities among the built-in faces (NAMED_IDENTITIES has their identity strings, and rosa's). */
const IDENTITIES = ['ada', 'kofi', 'mei', 'arjun', 'elena', 'tom'] as const;

/** The name of a built-in face. */
export type BuiltInFaceName = 'default' | 'rosa' | (typeof IDENTITIES)[number];

/**
 * The names of the built-in faces, the default first: "default" (the first face, short brown
 * hair), "rosa" (a woman with long hair, made with the face editor), then named identities,
 * the default face as other people (createFace(name)): ada, kofi, mei, arjun, elena, tom. They
 * have the same emotions, actions, expressions and theme slots.
 */
export const BUILT_IN_FACES: readonly BuiltInFaceName[] = Object.freeze(['default', 'rosa', ...IDENTITIES] as const);

/**
 * The built-in faces drawn in Facedata files of their own (facedata/, facedata/faces/NAME/):
 * "default" and "rosa". The others are named identities, the default face as other people.
 */
// Pure: the light entry, which does not export it, leaves it out.
export const DRAWN_FACES: readonly BuiltInFaceName[] = /* @__PURE__ */ Object.freeze(['default', 'rosa'] as const);

/** The modules of the faces other than the default (each a separate file in the light build). */
const MODULES: Record<'rosa', () => Promise<{ default: CompactDefinition }>> = {
  rosa: () => import('./face-rosa.js'),
};

const loading = new Map<string, Promise<Face>>();
const loaded = new Map<string, Face>();

/** True for the name of a built-in face. */
export function isBuiltInFace(name: unknown): name is BuiltInFaceName {
  return typeof name === 'string' && (BUILT_IN_FACES as readonly string[]).includes(name);
}

/**
 * A built-in face by name (see BUILT_IN_FACES), compiled once: the default at once, another
 * after its module has loaded. A name that is not one rejects with a TypeError.
 */
export function getBuiltInFace(name: BuiltInFaceName): Promise<Face> {
  if (!isBuiltInFace(name)) {
    try {
      fail('getBuiltInFace(name)', 'name', `one of ${BUILT_IN_FACES.map((n) => `"${n}"`).join(', ')}`, name);
    } catch (e) {
      return Promise.reject(e);
    }
  }
  if (name === 'default') return Promise.resolve(getDefaultFace());
  let face = loading.get(name);
  if (!face) {
    face = (
      name === 'rosa' ? MODULES[name]().then((m) => compileFace(expandDefinition(m.default))) : createFace(name)
    ).then((compiled) => {
      loaded.set(name, compiled);
      return compiled;
    });
    face.catch(() => loading.delete(name)); // a failed load (the network) is tried again next time
    loading.set(name, face);
  }
  return face;
}

/** The built-in face by name if it is compiled already (the default always is, on request), else undefined. */
export function builtInFaceIfLoaded(name: BuiltInFaceName): Face | undefined {
  return name === 'default' ? getDefaultFace() : loaded.get(name);
}
