// Facedata: reading the XML format into a FaceDefinition, and writing one back.

export { readFacedata, type FacedataSource } from './read.js';
export { writeFacedata, type WriteOptions, type FacedataFile } from './write.js';
export { fetchSources, applyUrlPrefix, type LoadOptions } from './load.js';
export { FacedataError, formatProblem, type FacedataProblem } from './errors.js';
export { LIMITS } from './xml.js';
export * from './types.js';
