// The renderer's public pieces. Importing this module makes the debug drawing available to
// live renderers at once (the light element entry, which does not import it, loads it on
// demand; so does a bundle that tree-shakes this module away: the package marks it pure).
import { provideDebugDrawing } from './live.js';
import { debugElement, evaluateDebugDyn } from './scene-debug.js';

provideDebugDrawing({ debugElement, evaluateDebugDyn });

export type { PathSink } from './path.js';
export { SVGPathBuilder, formatNumber, pathData } from './path.js';
export type { CurveType } from './curve.js';
export { writeCurve, writeCurvePath } from './curve.js';
export type { BrushOptions, BrushOutline, BrushWidths } from './brush.js';
export { brushNormals, brushOutline, brushOutlineInto, writeBrushOutline } from './brush.js';
export type { ColorMode, Paint, Theme } from './color.js';
export { compileTheme, hexColor, isSafeCssColor } from './color.js';
export { isAllowedImageUrl, overlaySource, resolveUrl } from './url.js';
export type { Bounds } from './scene.js';
export {
  faceBounds,
  neutralFrame,
  segmentHalves,
  writeFeatureOutline,
  writeSegment,
  writeSegmentBrush,
  writeSegmentStroke,
} from './scene.js';
export type { FacePlan, FeaturePlan, FillPlan, OverlayPlan, SegmentPlan } from './plan.js';
export { facePlan } from './plan.js';
export type { Dyn, DynValues, SceneElement } from './svg-element.js';
export type { Scene, SceneOptions } from './svg-scene.js';
export { buildScene, evaluateDyn } from './svg-scene.js';
export { debugElement, evaluateDebugDyn, writeNodeDots } from './scene-debug.js';
export type { RenderOptions } from './svg-string.js';
export { buildDebugScene, escapeXml, evaluateAnyDyn, renderScene } from './svg-string.js';
export { renderSVG, renderSVGFrame } from './render-svg.js';
export type { CanvasBox, CanvasRenderer, CanvasRendererOptions } from './canvas.js';
export { createCanvasRenderer } from './canvas.js';
export { FrameCache, sharedFrameCache, type FrameCacheStats } from './frame-cache.js';
export type { LiveRenderer, LiveRendererOptions } from './live.js';
export { createLiveRenderer, provideDebugDrawing } from './live.js';
