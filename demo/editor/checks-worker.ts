// The geometry rules run off the main thread: the editor posts the definition after an edit,
// this worker compiles it and checks every channel (src/core/geometry-rules.ts), and posts the
// violations back with the request's id (the editor drops answers to older requests).
import { compileFace, type FaceDefinition } from '../../src/index.js';
import { checkGeometryRules, hasGaze } from '../../src/tools.js';

interface Request {
  id: number;
  definition: FaceDefinition;
}

/** Every channel in steps of 0.05 from 0 to 1: a rule can break between coarser levels (sadness's lips did, from 0.52 to 0.68). */
const LEVELS = Array.from({ length: 20 }, (_, i) => (i + 1) / 20);

self.addEventListener('message', (e: MessageEvent<Request>) => {
  const { id, definition } = e.data;
  try {
    const t0 = performance.now();
    const face = compileFace(definition);
    const violations = checkGeometryRules(face, { levels: LEVELS });
    const gaze = hasGaze(face);
    self.postMessage({ id, violations, ms: performance.now() - t0, gaze });
  } catch (err) {
    self.postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
});
