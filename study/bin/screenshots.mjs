#!/usr/bin/env node
// `npm run screenshots` in study/: see scripts/screenshots.ts.
import { runTs } from './run-ts.mjs';

await runTs('scripts/screenshots.ts');
