// Where things are. This file is either study/src/paths.ts or bundled into study/.build/*.mjs
// by the launchers: one level below study/ either way.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const STUDY_DIR = join(dirname(fileURLToPath(import.meta.url)), '..');
export const REPO_DIR = join(STUDY_DIR, '..');
