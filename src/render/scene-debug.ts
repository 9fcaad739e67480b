// The debug drawing of a scene, as the 2009 Facemap tool showed it: every muscle's path with
// a dot at its current tension, and dots at every feature node. Muscle groups with
// visible="true" are drawn always, the rest only with the debug option. Kept out of svg-scene.ts
// so the live renderer loads it on demand (the element's bundle does not carry it); the
// string renderer imports it directly. This file imports from svg-element.ts only what it draws with,
// so the file loaded on demand stays small.
import { splineAt } from '../core/spline.js';
import type { Face, Frame } from '../core/types.js';
import { type Attr, lineAttrs, paint } from './color.js';
import { writeCurvePath } from './curve.js';
import { writeEllipse } from './fill.js';
import { SVGPathBuilder, type PathSink, formatNumber } from './path.js';
import { type Dyn, type DynValues, type SceneElement, createDynValues, el } from './svg-element.js';
import type { Scene } from './svg-scene.js';
import { drawnTension } from '../core/evaluate.js';

/** <g class="grimace-debug">: the muscle groups, then the node dots. */
export function debugElement(scene: Scene): SceneElement {
  const { face, bounds, ctx } = scene;
  const dot = Math.max(bounds.width, bounds.height) / 200;
  const groups: SceneElement[] = face.groups.map((g) => {
    const children: SceneElement[] = [];
    for (const mi of g.muscles) {
      const cm = face.muscles[mi]!;
      const d = new SVGPathBuilder();
      writeCurvePath(d, cm.type, cm.points);
      children.push(
        el('path', [
          ['data-muscle', cm.id],
          ['fill', 'none'],
          ['d', d.toString()],
        ]),
      );
      children.push(
        el(
          'circle',
          [['r', formatNumber(Math.max(dot * 1.5, g.width))], ['stroke', 'none'], paint('fill', g.color, ctx)],
          [],
          { dyn: { kind: 'tension', muscle: mi } },
        ),
      );
    }
    const attrs: Attr[] = [['class', 'grimace-muscle-group'], ['data-group', g.id], paint('stroke', g.color, ctx)];
    lineAttrs(g.width, attrs);
    if (g.alpha < 1) attrs.push(['opacity', formatNumber(Math.max(0, g.alpha), 3)]);
    return el('g', attrs, children, { debugOnly: !g.visible });
  });
  const nodes = el(
    'path',
    [
      ['class', 'grimace-nodes'],
      ['fill', '#e0218a'],
      ['stroke', 'none'],
    ],
    [],
    { dyn: { kind: 'nodes', radius: dot }, debugOnly: true },
  );
  return el('g', [['class', 'grimace-debug']], [...groups, nodes]);
}

/** True for the Dyn kinds of the debug drawing (evaluated by evaluateDebugDyn). */
export function isDebugDyn(dyn: Dyn): boolean {
  return dyn.kind === 'tension' || dyn.kind === 'nodes';
}

const builder = new SVGPathBuilder();
const point = new Float64Array(2); // a muscle's point at its tension, reused

/** Computes the dynamic attributes of a debug Dyn ('tension', 'nodes') for `frame` into `out`. */
export function evaluateDebugDyn(face: Face, frame: Frame, dyn: Dyn, out: DynValues = createDynValues()): DynValues {
  out.visible = true;
  out.d = out.opacity = out.transform = null;
  if (dyn.kind === 'tension') {
    const m = face.muscles[dyn.muscle]!;
    splineAt(m.type, m.points, 0, drawnTension(face, frame, dyn.muscle), point, 0);
    out.transform = 'translate(' + formatNumber(point[0]!) + ',' + formatNumber(point[1]!) + ')';
  } else if (dyn.kind === 'nodes') {
    builder.reset();
    writeNodeDots(builder, face, frame, dyn.radius);
    out.d = builder.toString();
  }
  return out;
}

/** Small dots at every feature node (mirrored features: both halves). */
export function writeNodeDots(sink: PathSink, face: Face, frame: Frame, radius: number): void {
  const { nodes, mirrorNodes } = frame;
  for (const s of face.segments) {
    const mirrored = face.features[s.feature]!.mirrored;
    for (const n of s.nodes) {
      writeEllipse(sink, nodes[2 * n]!, nodes[2 * n + 1]!, radius, radius);
      if (mirrored) writeEllipse(sink, mirrorNodes[2 * n]!, mirrorNodes[2 * n + 1]!, radius, radius);
    }
  }
}
