// The face editor in `npm run bench`: frames per second while a node is dragged along a path
// on the built-in face, with the preview strip on (every edit compiles the face again and draws
// the canvas, its handles and the 14 small faces). The drag is pointer events dispatched on
// the handle once per animation frame (a circle of 40 face units' diameter around the mouth
// corner); "main-thread time per frame" is from a message posted in the frame's callback,
// which arrives after style, layout and paint.
//   node bench/editor.mjs ["js to run in the page first"]   the drag alone (e.g. with the strip hidden)
import { launchChromium } from '../scripts/chromium.mjs';
import { startServer } from '../scripts/serve.mjs';
import { summarize } from './stats.mjs';

/** Runs the drag; returns [key, label, summary] rows. `frames` per round, `rounds` rounds. */
export async function benchEditor({ frames = 120, rounds = 3, setup = '' } = {}) {
  const server = await startServer({ port: 0, build: 'demo' });
  const browser = await launchChromium();
  const fps = [],
    costs = [],
    edits = [];
  try {
    for (let round = 0; round < rounds; round++) {
      const page = await browser.newPage({ viewport: { width: 1440, height: 1000 } });
      page.on('pageerror', (e) => {
        throw e;
      });
      await page.goto(`${server.url}editor.html`);
      await page.waitForSelector('html[data-ready="true"]');
      if (setup) await page.evaluate(setup);
      await page.waitForTimeout(500);
      const r = await page.evaluate(
        (n) =>
          new Promise((resolve) => {
            const handle = document.querySelector('.handle.node[data-node="lip_upper:3"]:not([data-half])');
            const box = handle.getBoundingClientRect();
            const x0 = box.x + box.width / 2,
              y0 = box.y + box.height / 2;
            const scale = document.querySelector('svg.canvas').getScreenCTM().a;
            const at = (type, x, y) =>
              handle.dispatchEvent(
                new PointerEvent(type, {
                  bubbles: true,
                  clientX: x,
                  clientY: y,
                  pointerId: 7,
                  isPrimary: true,
                  button: 0,
                  buttons: 1,
                }),
              );
            at('pointerdown', x0, y0);
            const times = [],
              cost = [];
            let i = 0;
            const channel = new MessageChannel();
            let start = 0;
            channel.port1.onmessage = () => cost.push(performance.now() - start);
            const step = (t) => {
              start = performance.now();
              times.push(t);
              const a = (2 * Math.PI * i) / 60;
              at('pointermove', x0 + 20 * scale * (Math.cos(a) - 1), y0 + 20 * scale * Math.sin(a));
              channel.port2.postMessage(0);
              if (++i < n) requestAnimationFrame(step);
              else {
                at('pointerup', x0, y0);
                const intervals = times.slice(1).map((v, k) => v - times[k]);
                resolve({ intervals, cost: cost.slice(2), edits: window.editor.history.depth.past });
              }
            };
            requestAnimationFrame(step);
          }),
        frames,
      );
      const intervals = r.intervals.slice(2);
      for (let k = 0; k + 20 <= intervals.length; k += 20)
        fps.push(1000 / (intervals.slice(k, k + 20).reduce((a, b) => a + b, 0) / 20));
      costs.push(...r.cost);
      edits.push(r.edits);
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return [
    [
      'editorDragFps',
      'editor: fps while dragging a node (built-in face, strip on)',
      { unit: 'fps', ...summarize(fps) },
    ],
    ['editorDragFrameCost', '  main-thread time per frame while dragging', { unit: 'ms', ...summarize(costs) }],
    // one drag is one undo step however many frames it took
    ['editorDragUndoSteps', '  undo steps per drag', { unit: '', ...summarize(edits) }],
  ];
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const { formatRow } = await import('./stats.mjs');
  for (const [, label, r] of await benchEditor({ setup: process.argv[2] ?? '' })) console.log(formatRow(label, r));
}
