// Node identity across compiles: a tool (the face editor) addresses a node by its segment and
// node number, or by its key (PointDef.node: the point's id, the ref it names, or a generated
// key), and changes the definition, which is then compiled again. Points with the same key are
// one node: moving it moves every point that uses it, in every segment. Pure functions on plain
// definitions; a changed definition shares every part it did not change with the old one.
import type { FaceDefinition, FeatureDef, MuscleDef, PointDef, SegmentDef, SplineType } from '../facedata/types.js';

/**
 * The node number (nodenum) of a spline's given point: a joiner's four points are its nodes A, R0, R3, B (0, 1, 4, 5).
 */
export function nodenumOf(type: SplineType, point: number): number {
  return type === 'joiner' ? [0, 1, 4, 5][point]! : point;
}

/** The given point of a node number, or -1 for a joiner's derived control points (2, 3). */
export function pointOfNodenum(type: SplineType, nodenum: number): number {
  return type === 'joiner' ? ([0, 1, -1, -1, 2, 3][nodenum] ?? -1) : nodenum;
}

/** One place a node is used: a point of a segment. */
export interface NodeUse {
  readonly feature: number;
  /** Index into the feature's segments. */
  readonly segment: number;
  readonly segmentId: string;
  /** Index into the spline's given points. */
  readonly point: number;
  readonly nodenum: number;
  readonly mirrored: boolean;
  readonly static: boolean;
}

/** Every feature node of a definition by key, each with its uses in document order. */
export function nodeUses(def: FaceDefinition): Map<string, NodeUse[]> {
  const out = new Map<string, NodeUse[]>();
  def.features.forEach((f, fi) =>
    f.segments.forEach((s, si) =>
      s.spline.points.forEach((p, pi) => {
        const use: NodeUse = {
          feature: fi,
          segment: si,
          segmentId: s.id,
          point: pi,
          nodenum: nodenumOf(s.spline.type, pi),
          mirrored: f.mirrored,
          static: f.static,
        };
        const list = out.get(p.node);
        if (list) list.push(use);
        else out.set(p.node, [use]);
      }),
    ),
  );
  return out;
}

/** The address of a node as segment and node number ("lid_upper:3"), the form the editor's handles carry. */
export const nodeAddress = (segmentId: string, nodenum: number): string => `${segmentId}:${nodenum}`;

/** The key of the node at a segment's node number, or undefined (no such segment, or a derived joiner point). */
export function nodeKeyAt(def: FaceDefinition, segmentId: string, nodenum: number): string | undefined {
  for (const f of def.features) {
    for (const s of f.segments) {
      if (s.id !== segmentId) continue;
      const p = s.spline.points[pointOfNodenum(s.spline.type, nodenum)];
      return p?.node;
    }
  }
  return undefined;
}

/** Where a node is (its first point), or undefined. */
export function nodePosition(def: FaceDefinition, key: string): { x: number; y: number } | undefined {
  for (const f of def.features)
    for (const s of f.segments) for (const p of s.spline.points) if (p.node === key) return { x: p.x, y: p.y };
  return undefined;
}

/**
 * The definition with the node `key` at (x, y), in every point that uses it (in styles too). Parts that do not
 * use it are the old objects; the definition itself is returned when nothing uses the key.
 */
export function setNodePosition(def: FaceDefinition, key: string, x: number, y: number): FaceDefinition {
  const movePoints = (points: readonly PointDef[]): readonly PointDef[] => {
    if (!points.some((p) => p.node === key)) return points;
    return points.map((p) => (p.node === key ? { ...p, x, y } : p));
  };
  const moveFeatures = (list: readonly FeatureDef[]): readonly FeatureDef[] => {
    let changed = false;
    const features = list.map((f): FeatureDef => {
      let fChanged = false;
      const segments = f.segments.map((s): SegmentDef => {
        const points = movePoints(s.spline.points);
        if (points === s.spline.points) return s;
        fChanged = true;
        return { ...s, spline: { ...s.spline, points } };
      });
      if (!fChanged) return f;
      changed = true;
      return { ...f, segments };
    });
    return changed ? features : list;
  };
  const features = moveFeatures(def.features);
  // A style's features may share the face's nodes (a beard on the chin): they move with them.
  let stylesChanged = false;
  const styles = def.styles?.map((st) => {
    const moved = moveFeatures(st.features);
    if (moved === st.features) return st;
    stylesChanged = true;
    return { ...st, features: moved };
  });
  if (features === def.features && !stylesChanged) return def;
  return stylesChanged ? { ...def, features, styles: styles! } : { ...def, features };
}

/** The definition with every node in `keys` moved by (dx, dy), once each. */
export function moveNodes(def: FaceDefinition, keys: Iterable<string>, dx: number, dy: number): FaceDefinition {
  let out = def;
  for (const key of new Set(keys)) {
    const p = nodePosition(out, key);
    if (p) out = setNodePosition(out, key, p.x + dx, p.y + dy);
  }
  return out;
}

/** The address of a muscle's spline point ("muscle:jaw:1"). */
export const musclePointAddress = (muscleId: string, point: number): string => `muscle:${muscleId}:${point}`;

/** A muscle by id, with its group's index and its own. */
export function findMuscle(
  def: FaceDefinition,
  muscleId: string,
): { group: number; index: number; muscle: MuscleDef } | undefined {
  for (let g = 0; g < def.muscleGroups.length; g++) {
    const list = def.muscleGroups[g]!.muscles;
    const index = list.findIndex((m) => m.id === muscleId);
    if (index >= 0) return { group: g, index, muscle: list[index]! };
  }
  return undefined;
}

/** The definition with point `point` of a muscle's spline at (x, y). */
export function setMusclePoint(
  def: FaceDefinition,
  muscleId: string,
  point: number,
  x: number,
  y: number,
): FaceDefinition {
  const found = findMuscle(def, muscleId);
  if (!found || !found.muscle.spline.points[point]) return def;
  const { group, index, muscle } = found;
  const points = muscle.spline.points.map((p, i) => (i === point ? { ...p, x, y } : p));
  const muscles = def.muscleGroups[group]!.muscles.map((m, i) =>
    i === index ? { ...muscle, spline: { ...muscle.spline, points } } : m,
  );
  return { ...def, muscleGroups: def.muscleGroups.map((g, i) => (i === group ? { ...g, muscles } : g)) };
}
