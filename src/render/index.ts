// The renderer's public pieces.
export type { PathSink } from './path.js';
export { SVGPathBuilder, formatNumber, pathData } from './path.js';
export type { CurveType } from './curve.js';
export { writeCurve, writeCurvePath } from './curve.js';
export type { BrushOptions, BrushOutline, BrushWidths } from './brush.js';
export { brushNormals, brushOutline, brushOutlineInto, writeBrushOutline } from './brush.js';
export type { ColorMode } from './color.js';
export { hexColor, isSafeCssColor } from './color.js';
export { isAllowedImageUrl, overlaySource, resolveUrl } from './url.js';
export type { Bounds, Dyn, DynValues, Scene, SceneElement, SceneOptions } from './scene.js';
export { buildScene, evaluateDyn, faceBounds, neutralFrame, writeFeatureOutline, writeSegmentBrush, writeSegmentStroke } from './scene.js';
export type { RenderOptions } from './svg-string.js';
export { escapeXml, renderSVG, renderSVGFrame, renderScene } from './svg-string.js';
export type { LiveRenderer, LiveRendererOptions } from './live.js';
export { createLiveRenderer } from './live.js';
