// The identity generator (src/identity), loaded on first use by create-face.ts: the light
// entry's build makes this a file of its own (scripts/build-config.mjs `lazy`).
export { identityDefinition, seedDefinition } from '../identity/index.js';
