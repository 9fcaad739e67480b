export type * from './types.js';
export { compileFace } from './compile.js';
export {
  createFrame,
  emotionValues,
  computeTensions,
  applyTensions,
  evaluateFrame,
  evaluate,
  toGeometry,
} from './evaluate.js';
export { moodToEmotions, MOOD_ANGLES } from './mood.js';
