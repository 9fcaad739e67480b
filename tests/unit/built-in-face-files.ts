// The built-in faces as the tests read them: from their Facedata files (facedata/ for the
// default, facedata/faces/NAME/ for the others, each in its index.json order) and their
// compact module (src/faces/generated/), which getBuiltInFace decodes.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DRAWN_FACES, parseFacedata } from '../../src/index.js';
import type { BuiltInFaceName, Face, FacedataSource } from '../../src/index.js';
import type { CompactDefinition } from '../../src/core/compact-format.js';

export interface BuiltInFaceFiles {
  readonly dir: string;
  readonly files: string[];
  readonly sources: FacedataSource[];
  readonly face: Face;
}

/** The folder a built-in face's Facedata is in. */
export const faceDir = (name: BuiltInFaceName): string =>
  name === 'default' ? 'facedata' : join('facedata/faces', name);

/**
 * The built-in faces drawn in Facedata files of their own (the default, rosa), which the
 * per-face tests sweep: the others are named identities, the default face as other people,
 * which the identity tests check (tests/unit/identity-faces.test.ts).
 */
export { DRAWN_FACES };

/** A built-in face read and compiled from its files. */
export function readBuiltInFace(name: BuiltInFaceName): BuiltInFaceFiles {
  const dir = faceDir(name);
  const { files } = JSON.parse(readFileSync(join(dir, 'index.json'), 'utf8')) as { files: string[] };
  const sources = files.map((f) => ({ xml: readFileSync(join(dir, f), 'utf8'), url: f }));
  return { dir, files, sources, face: parseFacedata(sources) };
}

/** The compact definition scripts/default-face.mjs generated for the face (`full`: with its morphs and every style). */
export async function compactOf(name: BuiltInFaceName, full = false): Promise<CompactDefinition> {
  const file = (name === 'default' ? 'default-face' : `face-${name}`) + (full ? '-full' : '');
  return ((await import(`../../src/faces/generated/${file}.ts`)) as { default: CompactDefinition }).default;
}
