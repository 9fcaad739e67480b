// The software a study ran with, stored with the study and shown to the researcher.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { REPO_DIR, STUDY_DIR } from './paths.js';

function versionOf(dir: string): string {
  const pkg = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')) as { name: string; version: string };
  return `${pkg.name}@${pkg.version}`;
}

export function softwareVersions(): Record<string, string> {
  return { kit: versionOf(STUDY_DIR), face: versionOf(REPO_DIR), node: process.version };
}
