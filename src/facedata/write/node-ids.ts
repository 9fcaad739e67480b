// Shared nodes in the written file: which need an id, and the point that carries it (the first
// in output order) against the refs after it.
import { ID, RESERVED } from '../names.js';
import type { FaceDefinition, FeatureDef, PointDef, SplineDef } from '../types.js';
import { element, FN, type XmlNode } from './tree.js';

// The reader's id syntax (names.ts): a node key that is one was written as an id.
export const isId = (key: string): boolean => ID.test(key) && key !== RESERVED;

/**
 * The id to write for each node that needs one: its own key when that is an id, and for an
 * anonymous key that several segment points share (a hand-built definition, or the built-in
 * face's, has those; the reader's never) a new one named after its first point ("lip.3").
 * Muscle points are not nodes, so only segments count.
 */
export function nodeNames(d: FaceDefinition): Map<string, string> {
  const names = new Map<string, string>();
  for (const p of allSplines(d).flatMap((s) => s.points)) if (isId(p.node)) names.set(p.node, p.node);
  const uses = new Map<string, { count: number; first: string }>();
  for (const s of allFeatures(d).flatMap((f) => f.segments)) {
    s.spline.points.forEach((p, i) => {
      const use = uses.get(p.node);
      if (use) use.count++;
      else uses.set(p.node, { count: 1, first: `${s.id}.${i}` });
    });
  }
  const ids = allIds(d);
  for (const [key, { count, first }] of uses) {
    if (count < 2 || names.has(key)) continue;
    const base = isId(first) ? first : 'node';
    let id = base;
    for (let k = 2; ids.has(id) || !isId(id); k++) id = `${base}_${k}`;
    ids.add(id);
    names.set(key, id);
  }
  return names;
}

/** Every id the file may hold (a generated node id must be none of them: XML IDs are one namespace). */
function allIds(d: FaceDefinition): Set<string> {
  return new Set([
    ...d.muscleGroups.flatMap((g) => [g.id, ...g.muscles.map((m) => m.id)]),
    ...allFeatures(d).flatMap((f) => [
      ...f.segments.map((s) => s.id),
      ...f.fills.flatMap((fl) => (fl.id === undefined ? [] : [fl.id])),
    ]),
    ...[
      ...d.emotions,
      ...d.actions,
      ...(d.visemes ?? []),
      ...d.expressions,
      ...d.overlays,
      ...(d.morphs ?? []),
      ...(d.styles ?? []),
    ].map((e) => e.id),
    ...(d.styles ?? []).flatMap((s) => s.overlays.map((o) => o.id)),
    ...allSplines(d).flatMap((s) => [...(s.id === undefined ? [] : [s.id]), ...s.points.map((p) => p.node)]),
  ]);
}

function allSplines(d: FaceDefinition): SplineDef[] {
  return [
    ...d.muscleGroups.flatMap((g) => g.muscles.map((m) => m.spline)),
    ...allFeatures(d).flatMap((f) => f.segments.map((s) => s.spline)),
  ];
}

/** The features outside styles and in them. */
function allFeatures(d: FaceDefinition): FeatureDef[] {
  return [...d.features, ...(d.styles ?? []).flatMap((s) => s.features)];
}

/** Writes points in output order: a named node's first point carries id, x and y, the rest a ref. */
export class NodeWriter {
  private readonly written = new Map<string, PointDef>();
  constructor(private readonly names: ReadonlyMap<string, string>) {}

  point(p: PointDef, isNode: boolean): XmlNode {
    const id = isNode || isId(p.node) ? this.names.get(p.node) : undefined;
    if (id === undefined) return element('point', { x: p.x, y: p.y });
    const first = this.written.get(p.node);
    if (!first) {
      this.written.set(p.node, p);
      return element('point', { id, x: p.x, y: p.y });
    }
    if (!sameNumber(first.x, p.x) || !sameNumber(first.y, p.y)) {
      throw new TypeError(
        `${FN}: node ${JSON.stringify(p.node)} is at (${first.x}, ${first.y}) and at (${p.x}, ${p.y}); the points of one node share one position`,
      );
    }
    return element('point', { ref: id });
  }
}

const sameNumber = (a: number, b: number): boolean => a === b || (Number.isNaN(a) && Number.isNaN(b));
