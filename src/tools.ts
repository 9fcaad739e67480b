/**
 * `grimace-face/tools`: what tools that author faces need beyond the main entry — the face
 * editor uses it, and so can any other. Nodes and muscle points by identity, the geometry
 * rules, gaze as channel values, the mapping formulas, mood for one face, the name and value rules the reader applies,
 * the overlay-URL rule and theme colours. The main entry (`grimace-face`) has the rest: reading,
 * writing, compiling, evaluating and rendering.
 * @module
 */
export {
  findMuscle,
  moveNodes,
  musclePointAddress,
  nodeAddress,
  nodeKeyAt,
  nodePosition,
  nodeUses,
  nodenumOf,
  pointOfNodenum,
  setMusclePoint,
  setNodePosition,
  type NodeUse,
} from './core/node-identity.js';
export { checkGeometryRules, type FaceCheckOptions, type RuleViolation } from './core/rule-sweep.js';
export { GAZE_ACTIONS, gazeSet, hasGaze } from './core/gaze.js';
export { evaluateMapping } from './core/mapping.js';
export { moodForFace } from './core/mood.js';
export type { CompiledFace } from './core/compile.js';
export { fetchSources, type LoadOptions } from './facedata/load.js';
export { LIMITS, NOT_XML_CHAR } from './facedata/xml.js';
export { THEME_NAME, channelNameProblem } from './facedata/names.js';
export { DRAW_COMMANDS, POINT_COUNT } from './facedata/types.js';
export { hexColor, themeColors } from './render/color.js';
export { overlaySource } from './render/url.js';
// A face of one's own as one of its people (the editor's identity panel): the main entry's createFace does this for the
// built-in face.
export { applyIdentity } from './identity/apply.js';
export { lineForSkin } from './identity/parameters.js';
