#!/usr/bin/env node
// The styles' share of the identity morphs. A style's features and overlays sit on the face (a
// beard on the jaw and round the mouth, glasses round the eyes, hair over the skull), so every
// morph that moves the face under them must move them too. This script computes those moves from
// the morph's own moves and writes them at the end of each morph in facedata/identity.xml, in a
// block between "the styles (styles.xml) follow" and "/styles" (replaced when run again):
//
//   node scripts/style-moves.mjs [--check]
//
// Run it after changing a morph's moves on the head, the lips, the nose or the eyes, or a style's
// nodes; --check only says whether identity.xml is up to date (exit 1 when not).
// - beards: a node along the jaw moves as the nearest point of the head's outline (fully within
//   6 units of it, fading to nothing at 30); a node on the mouth's edges as the nearest lip node;
//   a node under the nose as the nose's underside (half of its sideways move);
// - glasses: the rims move and grow with the eye (its corners' mean move, its width's growth),
//   the bridge fades to nothing at the midline, the arms run from the rim's move to the head's;
// - hair: scaled about (0, -150) by the head's widening at the temple, and raised or lowered as
//   the short hair's overlay is, but never lowered so far that it comes below y = -146 near the
//   midline (it must not cover the brows and the forehead lines).
// The midline rule holds for the moves: an end on x = 0 moves only in y, its neighbour with it.
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { importTs } from './default-face.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const { readFacedata } = await importTs(root, 'src/facedata/read.ts');
const { applyIdentity } = await importTs(root, 'src/identity/apply.ts');
const idFile = join(root, 'facedata/identity.xml');
const BLOCK = /\t\t<!-- the styles \(styles\.xml\) follow[\s\S]*?<!-- \/styles -->\n/g;
const before = readFileSync(idFile, 'utf8');
let idXml = before.replace(BLOCK, '');

const files = JSON.parse(readFileSync(join(root, 'facedata/index.json'), 'utf8')).files;
const DEF = readFacedata(
  files.map((f) => ({ xml: f === 'identity.xml' ? idXml : readFileSync(join(root, 'facedata', f), 'utf8'), url: f })),
);
// every style drawn at once (each its own kind, each the default), to read all their nodes
const ALL = { ...DEF, styles: DEF.styles.map((s) => ({ ...s, kind: `${s.kind}_${s.id}`, isDefault: true })) };
const points = (def) =>
  new Map(def.features.flatMap((f) => f.segments.map((s) => [s.id, s.spline.points.map((p) => [p.x, p.y])])));
const base = points(applyIdentity(ALL, {}));
const bern = (t) => {
  const u = 1 - t;
  return [u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t];
};
const at = (ctrl, t) => {
  const b = bern(t);
  return [0, 1].map((c) => b.reduce((a, w, j) => a + w * ctrl[j][c], 0));
};
const fmt = (n) => String(+n.toFixed(2));
const styles = DEF.styles.filter((s) => !s.isDefault);

/** The lowest point of an overlay's SVG within |x| < 72, in face units (paths of M, L, C, Q, Z). */
function lowestNearMidline(o) {
  const svg = readFileSync(join(root, 'facedata', /\.svg$/.test(o.url) ? o.url : `${o.url}.svg`), 'utf8').replace(
    /<!--[\s\S]*?-->/g,
    '',
  );
  const vb = /viewBox="([^"]*)"/
    .exec(svg)[1]
    .trim()
    .split(/[\s,]+/)
    .map(Number);
  const face = ([x, y]) => [o.x + (x - vb[0]) * (o.width / vb[2]), o.y + (y - vb[1]) * (o.height / vb[3])];
  let low = -Infinity;
  for (const m of svg.matchAll(/\sd="([^"]*)"/g)) {
    const t = m[1].match(/[A-Za-z]|-?\d*\.?\d+/g);
    let i = 0,
      cur = [0, 0],
      cmd = '';
    const pt = () => [Number(t[i++]), Number(t[i++])];
    while (i < t.length) {
      if (/[A-Za-z]/.test(t[i])) cmd = t[i++];
      if (cmd === 'Z' || cmd === 'z') continue;
      const got = cmd === 'C' ? [pt(), pt(), pt()] : cmd === 'Q' ? [pt(), pt()] : [pt()];
      const end = got[got.length - 1];
      const ctrl = cmd === 'C' ? [cur, ...got] : cmd === 'Q' ? [cur, got[0], got[0], end] : [cur, cur, end, end];
      for (let k = cmd === 'M' ? 16 : 0; k <= 16; k++) {
        const [x, y] = face(at(ctrl, k / 16));
        if (Math.abs(x) < 72) low = Math.max(low, y);
      }
      cur = end;
      if (cmd === 'M') cmd = 'L';
    }
  }
  return low;
}
const lowest = new Map(styles.flatMap((s) => s.overlays.map((o) => [o.id, lowestNearMidline(o)])));

const blocks = new Map();
for (const morph of DEF.morphs ?? []) {
  const moved = points(applyIdentity(ALL, { values: { [morph.id]: 1 } }));
  const disp = (id) => base.get(id).map((p, k) => [moved.get(id)[k][0] - p[0], moved.get(id)[k][1] - p[1]]);
  const out = [];
  // the head's outline, sampled, with the displacement of each sample
  const head = ['head_crown', 'head_cheek', 'head_jaw'].flatMap((id) =>
    Array.from({ length: 121 }, (_, i) => ({ p: at(base.get(id), i / 120), d: at(disp(id), i / 120) })),
  );
  const nearHead = ([x, y]) =>
    head.reduce(
      (a, s) => {
        const d = Math.hypot(s.p[0] - x, s.p[1] - y);
        return d < a.dist ? { d: s.d, dist: d } : a;
      },
      { d: [0, 0], dist: Infinity },
    );
  const nodesOf = (ids) => ids.flatMap((id) => base.get(id).map((p, k) => ({ p, d: disp(id)[k] })));
  const lips = nodesOf(['lip_upper', 'lip_lower', 'lip_lower_edge']),
    nose = nodesOf(['nose_tip']);
  const nearest = (list, [x, y]) =>
    list.reduce((a, n) => (Math.hypot(n.p[0] - x, n.p[1] - y) < Math.hypot(a.p[0] - x, a.p[1] - y) ? n : a)).d;
  // the eye: its corners' mean move and its width's growth, about its centre
  const lid = base.get('lid_upper'),
    lidMove = disp('lid_upper');
  const shift = [(lidMove[0][0] + lidMove[3][0]) / 2, (lidMove[0][1] + lidMove[3][1]) / 2];
  const grow = (lidMove[3][0] - lidMove[0][0]) / (lid[3][0] - lid[0][0]);
  const centre = [(lid[0][0] + lid[3][0]) / 2, 4];
  const withEye = ([x, y]) => [shift[0] + grow * (x - centre[0]), shift[1] + grow * (y - centre[1])];
  // the hair: the short hair's overlay move, and the head's widening at the temple
  const shortHair = morph.moves.find((m) => m.kind === 'overlay' && m.overlay === 'hair');
  const widen = -disp('head_cheek')[0][0] / -base.get('head_cheek')[0][0];
  for (const s of styles) {
    const room = s.overlays.length ? Math.max(0, -146 - lowest.get(s.overlays[0].id)) : Infinity;
    const hairDy = shortHair ? Math.sign(shortHair.dy) * Math.min(Math.abs(shortHair.dy), room) : 0;
    const hairDx = shortHair?.dx ?? 0;
    for (const f of s.features) {
      for (const g of f.segments) {
        const p = base.get(g.id),
          n = p.length;
        const d = p.map((q, k) => {
          if (s.kind === 'hair') return [widen * q[0] + hairDx, widen * (q[1] + 150) + hairDy];
          if (s.kind === 'glasses') {
            const rim = withEye(q);
            if (g.id.endsWith('_bridge')) return rim.map((v) => (v * Math.abs(q[0])) / Math.abs(p[0][0]));
            if (g.id.endsWith('_arm')) {
              const h = nearHead(p[n - 1]).d,
                t = (q[0] - p[0][0]) / (p[n - 1][0] - p[0][0]);
              return [0, 1].map((c) => rim[c] * (1 - t) + h[c] * t);
            }
            return rim;
          }
          if (
            /_(underlip|corner|overlip)$/.test(g.id) ||
            (g.id === 'moustache_top' && k === n - 1) ||
            (g.id === 'goatee_side' && k > 0)
          )
            return nearest(lips, q);
          if (/_undernose$|^moustache_top$/.test(g.id) && q[1] < 112) {
            const v = nearest(nose, q);
            return [v[0] * 0.5, v[1]];
          }
          const h = nearHead(q),
            w = h.dist <= 6 ? 1 : h.dist >= 30 ? 0 : (30 - h.dist) / 24;
          return [h.d[0] * w, h.d[1] * w];
        });
        if (f.mirrored && !f.static) {
          if (p[0][0] === 0) {
            d[0][0] = 0;
            if (n > 2) d[1][1] = d[0][1];
          }
          if (p[n - 1][0] === 0) {
            d[n - 1][0] = 0;
            if (n > 2) d[n - 2][1] = d[n - 1][1];
          }
        }
        d.forEach(([dx, dy], k) => {
          if (Math.abs(dx) > 0.04 || Math.abs(dy) > 0.04)
            out.push(`\t\t<move segment="${g.id}" node="${k}" dx="${fmt(dx)}" dy="${fmt(dy)}"/>`);
        });
      }
    }
    for (const o of s.overlays) {
      // scaled about (0, -150) as the hair features are, and moved as the short hair is
      const dw = o.width * widen,
        dh = o.height * widen;
      const dx = -dw / 2 - (o.x + o.width / 2) * widen + hairDx,
        dy = (o.y + 150) * widen + hairDy;
      if (Math.abs(dw) > 0.04 || Math.abs(dx) > 0.04 || Math.abs(dy) > 0.04)
        out.push(
          `\t\t<move overlay="${o.id}" dx="${fmt(dx)}" dy="${fmt(dy)}" dwidth="${fmt(dw)}" dheight="${fmt(dh)}"/>`,
        );
    }
  }
  if (out.length) blocks.set(morph.id, out);
}

idXml = idXml.replace(/(<morph id="([\w-]+)"[\s\S]*?)(\t<\/morph>)/g, (all, body, id, end) => {
  const lines = blocks.get(id);
  if (!lines) return all;
  return `${body}\t\t<!-- the styles (styles.xml) follow: written by scripts/style-moves.mjs from the moves above -->\n${lines.join('\n')}\n\t\t<!-- /styles -->\n${end}`;
});
if (process.argv.includes('--check')) {
  if (idXml !== before) {
    console.error("facedata/identity.xml: the styles' moves are out of date; run node scripts/style-moves.mjs");
    process.exit(1);
  }
  console.log("facedata/identity.xml: the styles' moves are up to date");
} else {
  writeFileSync(idFile, idXml);
  console.log(
    `facedata/identity.xml: the styles follow ${[...blocks].map(([k, v]) => `${k} (${v.length})`).join(', ')}`,
  );
}
