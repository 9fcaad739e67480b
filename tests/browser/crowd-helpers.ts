// The crowd tests' page helpers (window.T, given to page.evaluate once), shared by the life,
// speech and worker tests of both crowds: hosts, crowds of either kind, their pictures, waiting
// for a picture to hold still, and comparing pictures.

/** The two kinds of crowd: one canvas on the page (createCrowd), bands in workers (createWorkerCrowd). */
export const KINDS = ['page', 'workers'] as const;

/** In the page: window.T. */
export const CROWD_HELPERS = `
window.T = {
  wait: (ms) => new Promise((f) => setTimeout(f, ms)),
  /** Resolves once test() holds (true), or after a generous ms (false). */
  async until(test, ms = 45000) {
    const end = performance.now() + ms;
    while (!test()) { if (performance.now() > end) return false; await T.wait(10); }
    return true;
  },
  /** A host of the given size, in the page (top: its CSS top, for one placed off screen). */
  host(tag, width, height, top) {
    const el = document.createElement(tag);
    el.style.cssText = 'display:block;width:' + width + 'px;height:' + height + 'px' + (top === undefined ? '' : ';position:absolute;left:0;top:' + top + 'px');
    document.getElementById('box').append(el);
    return el;
  },
  /** A crowd of either kind over a new host: { crowd, el, frames() }. */
  crowd(kind, width, height, top, options) {
    const el = T.host(kind === 'page' ? 'canvas' : 'div', width, height, top);
    const crowd = kind === 'page' ? G.createCrowd(el, options) : G.createWorkerCrowd(el, { workers: 2, ...options });
    return { crowd, el, frames: () => T.frames(crowd) };
  },
  /** Repaints so far: a worker crowd's, of all its bands (each repaints only when one of its faces moves). */
  frames: (crowd) => crowd.stats.bands ? crowd.stats.bands.reduce((n, b) => n + b.frames, 0) : crowd.stats.frames,
  /** A crowd's picture (the canvas, or the bands drawn into one canvas), as pixels. */
  picture(crowd, width, height) {
    if (!crowd.canvases) return crowd.canvas.getContext('2d').getImageData(0, 0, width, height).data;
    const out = document.createElement('canvas');
    out.width = width; out.height = height;
    const ctx = out.getContext('2d');
    for (const c of crowd.canvases) ctx.drawImage(c, parseFloat(c.style.left), parseFloat(c.style.top), parseFloat(c.style.width), parseFloat(c.style.height));
    return ctx.getImageData(0, 0, width, height).data;
  },
  digest(data) { let d = 0; for (let i = 0; i < data.length; i++) d = (Math.imul(d, 31) + data[i]) | 0; return d; },
  /** The share of pixels that differ by more than 8 in some channel. */
  differ(a, b) { let n = 0; for (let i = 0; i < a.length; i += 4) { for (let c = 0; c < 4; c++) if (Math.abs(a[i + c] - b[i + c]) > 8) { n++; break; } } return n / (a.length / 4); },
  /** Resolves once the crowd's picture holds still over 150 ms (after at least one repaint since \`since\`). */
  async still(crowd, width, height, since) {
    await T.until(() => T.frames(crowd) > since);
    let last = T.digest(T.picture(crowd, width, height));
    for (const end = performance.now() + 30000; performance.now() < end;) {
      await T.wait(150);
      const now = T.digest(T.picture(crowd, width, height));
      if (now === last) return;
      last = now;
    }
  },
  /** Face i's cell (100 × 120) of a picture W wide. */
  cell(data, i, W, row = 0) { const out = []; for (let y = row * 120; y < row * 120 + 120; y++) for (let x = i * 100; x < i * 100 + 100; x++) for (let k = 0; k < 4; k++) out.push(data[(y * W + x) * 4 + k]); return out; },
};`;
