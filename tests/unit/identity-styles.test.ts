// The built-in face's styles (facedata/styles.xml and facedata/styles/*.svg): every style reads,
// applies and draws; beards and moustaches move with the mouth and keep off the lips' line; no
// hair style covers the brows or the forehead lines; and the geometry rules hold with each.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compileFace, evaluate, renderSVG } from '../../src/index.js';
import type { EmotionSet, FaceDefinition, Geometry, OverlayDef, StyleDef, Vec2 } from '../../src/index.js';
import { readFacedata } from '../../src/facedata/read.js';
import { applyIdentity } from '../../src/identity/apply.js';
import { ruleChecker } from '../../src/core/geometry-rules.js';
import { cubic, headPolygon, insidePolygon, sample, yAt } from '../../src/core/curve-measures.js';
import { checkGeometryRules } from '../../src/core/rule-sweep.js';
import { readBuiltInFace } from './built-in-face-files.js';

const { dir, sources } = readBuiltInFace('default');
const DEF: FaceDefinition = readFacedata(sources);
const STYLES: readonly StyleDef[] = DEF.styles ?? [];
const withStyle = (s: StyleDef): FaceDefinition => applyIdentity(DEF, { styles: { [s.kind]: s.id } });
const ofKind = (kind: string): StyleDef[] => STYLES.filter((s) => s.kind === kind);
const segmentIds = (s: StyleDef): string[] => s.features.flatMap((f) => f.segments.map((g) => g.id));

describe('the styles of the built-in face', () => {
  it('has the hair styles, beards and glasses the identity space names, and only the short hair by default', () => {
    expect(ofKind('hair').map((s) => s.id)).toEqual(
      expect.arrayContaining(['short', 'long', 'curly', 'bald', 'bun', 'buzz', 'bob', 'afro', 'ponytail', 'receding']),
    );
    expect(ofKind('beard').map((s) => s.id)).toEqual(
      expect.arrayContaining(['stubble', 'full', 'goatee', 'moustache']),
    );
    expect(ofKind('glasses').map((s) => s.id)).toEqual(expect.arrayContaining(['round', 'rectangular', 'cat_eye']));
    expect(STYLES.filter((s) => s.isDefault).map((s) => `${s.kind}=${s.id}`)).toEqual(['hair=short']);
    // hair and beards take the hair colour, glasses the frame colour of their own
    for (const s of [...ofKind('beard'), ...ofKind('glasses')]) {
      const themes = new Set(
        s.features.flatMap((f) => [
          ...f.segments.map((g) => g.color.theme),
          ...f.fills.flatMap((fill) => fill.commands.flatMap((c) => ('color' in c ? [c.color.theme] : []))),
        ]),
      );
      expect(themes.has(s.kind === 'beard' ? 'hair' : 'frame'), `${s.kind}=${s.id}`).toBe(true);
    }
  });

  it('draws nothing of a beard or glasses unless one is chosen', () => {
    const chosenOnly = new Set([...ofKind('beard'), ...ofKind('glasses')].flatMap(segmentIds));
    const plain = applyIdentity(DEF, {});
    expect(plain.features.flatMap((f) => f.segments.map((g) => g.id)).filter((id) => chosenOnly.has(id))).toEqual([]);
    expect(plain.overlays.map((o) => o.id)).toEqual(['hair']);
  });

  it.each(STYLES.map((s) => [`${s.kind}=${s.id}`, s] as const))(
    '%s applies, compiles and draws something of its own',
    (_, style) => {
      const face = compileFace(withStyle(style));
      const base = renderSVG(compileFace(applyIdentity(DEF, {})), { joy: 0.5 }, { idPrefix: 'f' });
      const svg = renderSVG(face, { joy: 0.5 }, { idPrefix: 'f' });
      if (style.isDefault) expect(svg).toBe(base);
      else expect(svg).not.toBe(base);
      for (const id of segmentIds(style))
        expect(
          face.segments.some((s) => s.id === id),
          id,
        ).toBe(true);
    },
  );
});

/** Poses in which the mouth moves: the emotions, and each viseme alone and with joy and anger. */
const PLAIN = compileFace(DEF);
const MOUTH_POSES: EmotionSet[] = [
  ...PLAIN.emotions.map((e) => ({ [e]: 1 })),
  ...PLAIN.visemes.flatMap((v) => [{ [v]: 1 }, { [v]: 1, joy: 0.75 }, { [v]: 1, anger: 0.75 }]),
];
const points = (g: Geometry, id: string): Vec2[] => g.segments[id]!.points;
const curve = (g: Geometry, id: string): Vec2[] => {
  const p = points(g, id);
  return p.length === 4 ? sample(p, 24) : p;
};

describe('beards and moustaches', () => {
  it.each(ofKind('beard').map((s) => [s.id, s] as const))(
    '%s moves with the mouth: a node of it goes down as the jaw opens, with the lower lip',
    (_, style) => {
      const face = compileFace(withStyle(style));
      const rest = evaluate(face, {});
      const opens: EmotionSet[] = [{ aa: 1 }, { surprise: 1 }];
      for (const open of opens) {
        const g = evaluate(face, open);
        const lip = points(g, 'lip_lower')[3]![1] - points(rest, 'lip_lower')[3]![1];
        expect(lip).toBeGreaterThan(10);
        const drop = Math.max(
          ...segmentIds(style).flatMap((id) => points(g, id).map((p, k) => p[1] - points(rest, id)[k]![1])),
        );
        // the edge under the lower lip (or, for a moustache, its tips at the corners, which the jaw lowers a little)
        expect(drop, JSON.stringify(open)).toBeGreaterThan(style.id === 'moustache' ? 0.15 * lip : 0.6 * lip);
      }
    },
  );

  it.each(ofKind('beard').map((s) => [s.id, s] as const))(
    "%s keeps above the upper lip: the lips' line always shows",
    (_, style) => {
      const face = compileFace(withStyle(style));
      const over = segmentIds(style).filter((id) => id.endsWith('_overlip'));
      expect(over).toHaveLength(1);
      for (const set of [{}, ...MOUTH_POSES]) {
        const g = evaluate(face, set);
        const lip = curve(g, 'lip_upper');
        for (const [x, y] of curve(g, over[0]!)) {
          const below = yAt(lip, x);
          if (below !== undefined) expect(y, `${JSON.stringify(set)} at x ${x.toFixed(1)}`).toBeLessThan(below - 2);
        }
      }
    },
  );
});

describe('glasses', () => {
  it.each(ofKind('glasses').map((s) => [s.id, s] as const))(
    '%s lies between the eyes and the brows in drawing order, and its lenses are clear',
    (_, style) => {
      const eyes = DEF.features.find((f) => f.segments.some((s) => s.id === 'lid_upper'))!.zindex;
      const brows = DEF.features.find((f) => f.segments.some((s) => s.id === 'brow_line'))!.zindex;
      for (const f of style.features) {
        expect(f.zindex).toBeGreaterThanOrEqual(eyes);
        expect(f.zindex).toBeLessThan(brows);
        for (const fill of f.fills)
          for (const c of fill.commands) if (c.op === 'beginFill') expect(c.alpha).toBeLessThanOrEqual(0.25);
      }
    },
  );
});

// ------------------------------------------------------------------------------ hair
/** The absolute path data of an SVG (M, L, C, Q, Z), as its points: end points and curve samples. */
function pathPoints(d: string): Vec2[] {
  const tokens = d.match(/[A-Za-z]|-?\d*\.?\d+(?:e-?\d+)?/g) ?? [];
  const out: Vec2[] = [];
  let i = 0,
    cmd = '',
    cur: Vec2 = [0, 0],
    start: Vec2 = [0, 0];
  const num = (): number => Number(tokens[i++]);
  const pt = (): Vec2 => [num(), num()];
  while (i < tokens.length) {
    if (/[A-Za-z]/.test(tokens[i]!)) cmd = tokens[i++]!;
    if (!'MLCQZ'.includes(cmd))
      throw new Error(`path command ${cmd} is not read by this test: draw with M, L, C, Q and Z`);
    if (cmd === 'Z') {
      cur = start;
      continue;
    }
    if (cmd === 'M') {
      cur = start = pt();
      out.push(cur);
      cmd = 'L';
      continue;
    }
    if (cmd === 'L') {
      cur = pt();
      out.push(cur);
      continue;
    }
    const ctrl = cmd === 'C' ? [pt(), pt()] : [pt()];
    const end = pt();
    const p: Vec2[] =
      cmd === 'C'
        ? [cur, ctrl[0]!, ctrl[1]!, end]
        : [
            cur,
            [cur[0] + (2 / 3) * (ctrl[0]![0] - cur[0]), cur[1] + (2 / 3) * (ctrl[0]![1] - cur[1])],
            [end[0] + (2 / 3) * (ctrl[0]![0] - end[0]), end[1] + (2 / 3) * (ctrl[0]![1] - end[1])],
            end,
          ];
    for (let k = 1; k <= 16; k++) out.push(cubic(p, k / 16));
    cur = end;
  }
  return out;
}

/** Every drawn point of an overlay's SVG, in face coordinates. */
function overlayPoints(o: OverlayDef): Vec2[] {
  const svg = readFileSync(join(dir, /\.svg$/.test(o.url) ? o.url : `${o.url}.svg`), 'utf8').replace(
    /<!--[\s\S]*?-->/g,
    '',
  );
  expect(svg, `${o.url}: shapes other than paths`).not.toMatch(
    /<(rect|circle|ellipse|line|polyline|polygon|image|use|text)\b/,
  );
  expect(svg, `${o.url}: transforms`).not.toMatch(/transform=/);
  const root = /<svg\b[^>]*>/.exec(svg)![0];
  const attr = (name: string): string | undefined => new RegExp(`\\s${name}="([^"]*)"`).exec(root)?.[1];
  const width = Number(attr('width')),
    height = Number(attr('height'));
  const [vx, vy, vw, vh] = (attr('viewBox') ?? `0 0 ${width} ${height}`).split(/[\s,]+/).map(Number) as [
    number,
    number,
    number,
    number,
  ];
  const sx = (o.width ?? width * o.scale) / vw,
    sy = (o.height ?? height * o.scale) / vh;
  return [...svg.matchAll(/\sd="([^"]*)"/g)]
    .flatMap((m) => pathPoints(m[1]!))
    .map(([x, y]): Vec2 => [o.x + (x - vx) * sx, o.y + (y - vy) * sy]);
}

describe('hair', () => {
  const head = DEF.features.find((f) => f.segments.some((s) => s.id === 'head_crown'))!.zindex;

  it.each(ofKind('hair').map((s) => [s.id, s] as const))(
    '%s keeps off the brows and the forehead lines: nothing over the face below y = -145 near the midline',
    (_, style) => {
      const drawnOver: Vec2[] = [
        ...style.overlays.flatMap(overlayPoints),
        // features under the head (hair behind it) are hidden by the head where they overlap it
        ...style.features
          .filter((f) => f.zindex >= head)
          .flatMap((f) => f.segments.flatMap((s) => s.spline.points.map((p): Vec2 => [p.x, p.y]))),
      ];
      const near = drawnOver.filter(([x]) => Math.abs(x) < 70);
      if (style.id !== 'bald') expect(near.length).toBeGreaterThan(0);
      expect(Math.max(...near.map(([, y]) => y), -Infinity)).toBeLessThan(-145);
    },
  );

  // The styles drawn here (not the default hair, whose moves are the morphs' own).
  it.each(
    ofKind('hair')
      .filter((s) => s.overlays.length && !s.isDefault)
      .map((s) => [s.id, s] as const),
  )('%s keeps off the forehead on every face the morphs make (each at its least and its most)', (_, style) => {
    for (const m of DEF.morphs ?? []) {
      for (const v of [m.min, m.max]) {
        const moved = applyIdentity(DEF, { styles: { hair: style.id }, values: { [m.id]: v } });
        const near = moved.overlays
          .filter((o) => style.overlays.some((so) => so.id === o.id))
          .flatMap(overlayPoints)
          .filter(([x]) => Math.abs(x) < 70);
        expect(Math.max(...near.map(([, y]) => y)), `${m.id} ${v}`).toBeLessThan(-145);
      }
    }
  });

  it('reads hair.svg as drawn: its lowest point near the midline is the fringe, just above y = -145', () => {
    const short = ofKind('hair').find((s) => s.id === 'short')!;
    const near = short.overlays.flatMap(overlayPoints).filter(([x]) => Math.abs(x) < 70);
    expect(Math.max(...near.map(([, y]) => y))).toBeGreaterThan(-165);
  });
});

/** The distance from a point to a closed polygon's outline. */
function distanceToOutline(polygon: readonly Vec2[], [x, y]: Vec2): number {
  let best = Infinity;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [ax, ay] = polygon[j]!,
      [bx, by] = polygon[i]!;
    const t = Math.max(
      0,
      Math.min(1, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / ((bx - ax) ** 2 + (by - ay) ** 2 || 1)),
    );
    best = Math.min(best, Math.hypot(x - ax - t * (bx - ax), y - ay - t * (by - ay)));
  }
  return best;
}

describe('styles on other faces', () => {
  // The morphs move the styles' nodes with the face under them (facedata/identity.xml); these
  // fail when a morph moves the head and not a beard along it, or the eyes and not the glasses.
  const headMorphs = (DEF.morphs ?? []).filter((m) =>
    m.moves.some((mv) => mv.kind === 'node' && /^head_/.test(mv.segment)),
  );

  it("identity.xml holds the styles' moves as scripts/style-moves.mjs computes them from the morphs", () => {
    const root = join(import.meta.dirname, '../..');
    expect(
      execFileSync(process.execPath, [join(root, 'scripts/style-moves.mjs'), '--check'], {
        cwd: root,
        encoding: 'utf8',
      }),
    ).toContain('up to date');
  });

  it('the morphs that move the head move the beards along its outline, inside it', () => {
    expect(headMorphs.map((m) => m.id)).toEqual(expect.arrayContaining(['face_width', 'jaw', 'chin']));
    for (const style of ofKind('beard').filter((s) => s.id !== 'moustache')) {
      const edges = segmentIds(style).filter((id) => /_edge_\d$|_chin$/.test(id));
      expect(edges.length, style.id).toBeGreaterThan(0);
      for (const m of headMorphs) {
        for (const v of [m.min, m.max]) {
          const face = compileFace(applyIdentity(DEF, { styles: { beard: style.id }, values: { [m.id]: v } }));
          const g = evaluate(face, {});
          const head = headPolygon((id) => g.segments[id]!.points);
          for (const id of edges) {
            const [a, , , b] = g.segments[id]!.points;
            for (const p of [a!, b!]) {
              expect(insidePolygon(head, p), `${style.id}, ${m.id} ${v}: ${id} at ${p}`).toBe(true);
              if (id.includes('_edge_'))
                expect(distanceToOutline(head, p), `${style.id}, ${m.id} ${v}: ${id}`).toBeLessThan(5);
            }
          }
          const rules = ruleChecker(face);
          const sets: EmotionSet[] = [{}, { aa: 1 }, { surprise: 1 }, { joy: 1 }];
          for (const set of sets)
            expect(rules.broken(evaluate(face, set)), `${style.id}, ${m.id} ${v}, ${JSON.stringify(set)}`).toEqual([]);
        }
      }
    }
  });

  it('the glasses follow the eyes: their rims keep round the eyes as the eyes move apart and grow', () => {
    for (const style of ofKind('glasses')) {
      const rim = segmentIds(style).filter((id) => id.includes('_rim_'));
      for (const m of (DEF.morphs ?? []).filter((mo) => ['eye_spacing', 'eye_size'].includes(mo.id))) {
        for (const v of [m.min, m.max]) {
          const g = evaluate(
            compileFace(applyIdentity(DEF, { styles: { glasses: style.id }, values: { [m.id]: v } })),
            {},
          );
          const xs = rim.flatMap((id) => g.segments[id]!.points.map((p) => p[0]));
          const [outer, inner] = [g.segments['lid_upper']!.points[0]![0], g.segments['lid_upper']!.points[3]![0]];
          expect(Math.min(...xs), `${style.id}, ${m.id} ${v}`).toBeLessThan(outer);
          expect(Math.max(...xs), `${style.id}, ${m.id} ${v}`).toBeGreaterThan(inner);
        }
      }
    }
  });
});

describe('the geometry rules', () => {
  // hair overlays draw no moving nodes; the styles with features are the ones the rules can see
  it.each(STYLES.filter((s) => s.features.length).map((s) => [`${s.kind}=${s.id}`, s] as const))(
    'hold with %s',
    (_, style) => {
      expect(checkGeometryRules(compileFace(withStyle(style)))).toEqual([]);
    },
  );

  it('hold with a beard, glasses and long hair at once', () => {
    expect(
      checkGeometryRules(
        compileFace(applyIdentity(DEF, { styles: { hair: 'long', beard: 'full', glasses: 'round' } })),
      ),
    ).toEqual([]);
  });
});
