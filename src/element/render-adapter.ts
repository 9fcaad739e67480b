// Everything the API needs from the renderer (src/render/), in one place.
export { createSvgView, type SvgViewOptions } from '../render/live.js';
export type { Bounds } from '../render/scene.js';
export type { FaceView } from '../render/view.js';
