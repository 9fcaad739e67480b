import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

// Two projects. `quick` (npm run test:quick): the unit tests that need neither the build nor a
// browser nor PostgreSQL, for the edit-test loop. `full`: the rest: the tests of the built
// package, the Playwright browser tests (Debian's Chromium driven from Node) and the study
// kit's and the jsPsych plugin's. `npm test` runs both. Before `full`, tests/global-setup.ts checks for Chromium once,
// brings dist/ and the demo bundle up to date (only what changed) and starts one Chromium that
// every browser test file connects to, each in contexts of its own.
//
// Timeouts are outer bounds for a loaded machine, not speed checks: a test waits for the event
// or state it expects, and only a hang runs into them.
const NEEDS_BUILD = ['package-consumer', 'element-node', 'readme', 'size-budget', 'render-svg-output', 'start'].map(
  (f) => `tests/unit/${f}.test.ts`,
);
const STUDY_QUICK = [
  'study/tests/analysis.test.ts',
  'study/tests/study-file.test.ts',
  'jspsych/tests/read-trial.test.ts',
];
// The study kit imports the library by its package name, which resolves to dist/. The quick project
// tests the source, so that it runs on a fresh clone with no build: there `grimace-face` is src/index.ts.
const SOURCE_ENTRY = { find: /^grimace-face$/, replacement: fileURLToPath(new URL('src/index.ts', import.meta.url)) };

export default defineConfig({
  test: {
    environment: 'node',
    testTimeout: 120_000,
    hookTimeout: 180_000,
    expect: { poll: { timeout: 60_000 } },
    pool: 'forks',
    // Two cores: two test files at a time.
    maxWorkers: 2,
    projects: [
      {
        extends: true,
        resolve: { alias: [SOURCE_ENTRY] },
        test: { name: 'quick', include: ['tests/unit/**/*.test.ts', ...STUDY_QUICK], exclude: NEEDS_BUILD },
      },
      {
        extends: true,
        test: {
          name: 'full',
          include: [
            'tests/browser/**/*.test.ts',
            'study/tests/**/*.test.ts',
            'jspsych/tests/**/*.test.ts',
            ...NEEDS_BUILD,
          ],
          exclude: STUDY_QUICK,
          globalSetup: ['tests/global-setup.ts'],
        },
      },
    ],
  },
});
