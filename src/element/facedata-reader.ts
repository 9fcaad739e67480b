// What loadFacedata needs to read Facedata files: fetching and the XML reader (with its XML
// parser, the largest part of the full module). Grimace imports this module dynamically, so the
// light entry (dist/grimace-face.element.js) loads it only when a page calls loadFacedata.
export { fetchSources } from '../facedata/load.js';
export { readFacedata } from '../facedata/read.js';
