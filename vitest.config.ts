import { defineConfig } from 'vitest/config';

// One run for everything: Node unit tests and the Playwright browser tests (which drive
// Debian's Chromium from Node). Two cores: browser files run one at a time.
export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30_000,
    hookTimeout: 60_000,
    pool: 'forks',
    maxWorkers: 2,
  },
});
