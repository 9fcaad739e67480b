// Everything the API needs from the renderer (src/render/), in one place.
export { createLiveRenderer, type LiveRenderer } from '../render/live.js';
export type { Bounds } from '../render/scene.js';
