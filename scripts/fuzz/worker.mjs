// A fuzz worker thread: loads the built library once, then checks the cases it is sent.
// The parent enforces the time limit (it terminates a worker that does not answer) and
// the memory limit (resourceLimits: the worker dies with ERR_WORKER_OUT_OF_MEMORY).
import { parentPort, workerData } from 'node:worker_threads';
import { checkCase } from './engine.mjs';

const lib = await import(workerData.lib);
parentPort.on('message', ({ sources }) => {
  const t0 = performance.now();
  const result = checkCase(lib, sources);
  parentPort.postMessage({ result, ms: performance.now() - t0 });
});
parentPort.postMessage({ ready: true });
