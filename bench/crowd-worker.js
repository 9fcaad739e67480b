// A worker of the bench's two-thread crowd (bench/page.js crowdWorkers): it owns one canvas (a
// placeholder's OffscreenCanvas), evaluates and draws its share of the faces with the canvas
// renderer in its own animation frames, each face fading through the sweep as animate() does,
// and blits the hair the page made (workers cannot decode the SVG overlay). Reports its frame
// rate and script time once a second.
import * as G from '/dist/esm/index.js';

onmessage = ({ data }) => {
  const { canvas, first, count, columns, width, height, ratio, sweep, hair, hairAt } = data;
  const ctx = canvas.getContext('2d');
  const face = G.getDefaultFace();
  const faces = [];
  for (let i = 0; i < count; i++) {
    const k = ((first + i) * 7) % 64;
    faces.push({
      box: { x: (i % columns) * width, y: Math.floor(i / columns) * height, width, height },
      frame: G.createFrame(face),
      renderer: G.createCanvasRenderer(face, { cache: false, onWarning: () => {} }),
      k, from: {}, to: sweep[k], start: -1,
    });
  }
  let frames = 0, busy = 0, since = -1;
  const set = {};
  const loop = (now) => {
    const t0 = performance.now();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    for (const f of faces) {
      if (f.start < 0) f.start = now;
      let x = (now - f.start) / 500;
      if (x >= 1) { f.from = f.to; f.k = (f.k + 1) % 64; f.to = sweep[f.k]; f.start = now; x = 0; }
      const e = G.easeOut(x);
      for (const n in set) delete set[n];
      for (const n in f.from) set[n] = f.from[n] * (1 - e);
      for (const n in f.to) set[n] = (set[n] ?? 0) + f.to[n] * e;
      G.evaluateFrame(face, set, f.frame);
      f.renderer.draw(ctx, f.frame, f.box, ratio);
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(hair, Math.round((f.box.x + hairAt.x) * ratio), Math.round((f.box.y + hairAt.y) * ratio));
    }
    busy += performance.now() - t0;
    frames++;
    if (since < 0) since = now;
    else if (now - since >= 1000) {
      postMessage({ fps: (frames * 1000) / (now - since), scriptMs: busy / frames });
      frames = 0; busy = 0; since = now;
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
};
