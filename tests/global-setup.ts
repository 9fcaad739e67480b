// Runs once before any test file: builds the demo bundle (and the built-in face module it
// imports) for the demo's browser tests. Two test files serve the demo, and files run two at a
// time; building in each would have them rewrite the same files while the other serves them.
// @ts-expect-error: a plain .mjs script without type declarations
import { buildDemo } from '../scripts/serve.mjs';

export default async function setup(): Promise<void> {
  await buildDemo();
}
