#!/usr/bin/env node
// `npm run bench` in study/: see scripts/bench.ts.
import { runTs } from './run-ts.mjs';

await runTs('scripts/bench.ts');
