export type * from './types.js';
export { compileFace } from './compile.js';
export { createFrame, emotionValues, computeTensions, applyTensions, evaluateFrame, evaluate, toGeometry, musclePoint } from './evaluate.js';
export { evaluateMapping, sine, gauss, polynomial } from './mapping.js';
export { splineAt, joinerControl } from './spline.js';
