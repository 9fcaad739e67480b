#!/usr/bin/env node
// `npm run study -- --study FILE`: see src/cli.ts.
import { runTs } from './run-ts.mjs';

await runTs('src/cli.ts');
