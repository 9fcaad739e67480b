#!/usr/bin/env node
// `npm run study:copy -- --data DIR --to URL`: see src/copy-cli.ts.
import { runTs } from './run-ts.mjs';

await runTs('src/copy-cli.ts');
