// Facedata: reading the XML format into a FaceDefinition.

export { readFacedata, type FacedataSource } from './read.js';
export { fetchSources, applyUrlPrefix, type LoadOptions } from './load.js';
export { FacedataError, formatProblem, type FacedataProblem } from './errors.js';
export { LIMITS } from './xml.js';
export * from './types.js';
