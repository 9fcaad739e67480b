// compileFace: the face definition becomes flat index arrays, so evaluation is loops over
// numbers. The definition is already validated (every name resolves), so this cannot fail.
import type { FaceDefinition, NodeMuscleDef, SplineDef } from '../facedata/types.js';
import type { CompiledFeature, CompiledFill, CompiledInfluence, CompiledMuscle, CompiledSegment, Face } from './types.js';
import { joinerControl, splineAt } from './spline.js';

/** Sparse node → muscle weights, in the compressed layout evaluation walks. */
export interface NodeMuscles {
  readonly start: Int32Array; // node n's entries are [start[n], start[n+1])
  readonly muscle: Int32Array;
  readonly weight: Float64Array;
}

/** Joiner segments whose control points R1, R2 are derived after the nodes move. */
export interface Joiner {
  readonly a: number; readonly r0: number; readonly r1: number;
  readonly r2: number; readonly r3: number; readonly b: number;
}

export interface CompiledFace extends Face {
  readonly nodeMuscles: NodeMuscles;
  readonly joiners: readonly Joiner[];
}

export function compileFace(def: FaceDefinition): CompiledFace {
  const muscleIndex = new Map<string, number>();
  const muscleDefs = def.muscleGroups.flatMap((g) => g.muscles);
  muscleDefs.forEach((m, i) => muscleIndex.set(m.id, i));

  const emotions = def.emotions.map((e) => e.label);
  const emotionIndex = new Map(emotions.map((label, i) => [label, i] as const));
  const influences: CompiledInfluence[][] = muscleDefs.map(() => []);
  def.emotions.forEach((e, ei) => {
    for (const inf of e.influences) {
      influences[muscleIndex.get(inf.muscle)!]!.push({ emotion: ei, priority: inf.priority, mapping: inf.mapping });
    }
  });
  const muscles: CompiledMuscle[] = muscleDefs.map((m, i) => compileMuscle(m.id, m.group, m.initTension, m.spline, influences[i]!));

  // Nodes: one per distinct point key, plus two derived control points per joiner.
  const nodeKeys = new Map<string, number>();
  const initial: number[] = [];
  const nodeWeights: Map<number, number>[] = [];
  const newNode = (x: number, y: number): number => {
    initial.push(x, y);
    nodeWeights.push(new Map());
    return nodeWeights.length - 1;
  };
  const nodeOf = (key: string, x: number, y: number): number => {
    let n = nodeKeys.get(key);
    if (n === undefined) nodeKeys.set(key, (n = newNode(x, y)));
    return n;
  };

  const segments: CompiledSegment[] = [];
  const fills: CompiledFill[] = [];
  const features: CompiledFeature[] = [];
  const joiners: Joiner[] = [];
  def.features.forEach((f, fi) => {
    const segIdx: number[] = [];
    for (const s of f.segments) {
      const pts = s.spline.points.map((p) => nodeOf(p.node, p.x, p.y));
      let nodes: number[] = pts;
      if (s.spline.type === 'joiner') {
        const [a, r0, r3, b] = pts as [number, number, number, number];
        const r1 = newNode(0, 0), r2 = newNode(0, 0);
        nodes = [a, r0, r1, r2, r3, b];
        joiners.push({ a, r0, r1, r2, r3, b });
      }
      addNodeMuscles(s.muscles, nodes, s.spline.type === 'joiner', muscleIndex, nodeWeights);
      const alphaMuscle = s.alphaMapping ? muscleIndex.get(s.alphaMapping.muscle)! : -1;
      segIdx.push(segments.length);
      segments.push({
        id: s.id, def: s, feature: fi, type: s.spline.type, nodes: Int32Array.from(nodes),
        alphaMuscle, baseOpacity: clamp01(s.brush ? s.brush.alpha : s.alpha),
      });
    }
    const fillIdx: number[] = [];
    for (const fl of f.fills) {
      fillIdx.push(fills.length);
      fills.push({
        def: fl, feature: fi,
        muscle: fl.muscle ? muscleIndex.get(fl.muscle.muscle)! : -1,
        weight: fl.muscle ? fl.muscle.weight : 0,
      });
    }
    features.push({ def: f, index: fi, segments: segIdx, fills: fillIdx });
  });

  const initialNodes = Float64Array.from(initial);
  for (const j of joiners) deriveJoiner(initialNodes, j);

  const drawOrder = features.map((_, i) => i).sort((a, b) => features[a]!.def.zindex - features[b]!.def.zindex || a - b);
  return {
    definition: def, emotions, muscles, nodeCount: nodeWeights.length, initialNodes,
    segments, fills, features, drawOrder, muscleIndex, emotionIndex,
    nodeMuscles: packNodeMuscles(nodeWeights), joiners,
  };
}

function compileMuscle(id: string, group: string, initTension: number, spline: SplineDef, influences: CompiledInfluence[]): CompiledMuscle {
  let type = spline.type;
  let points = Float64Array.from(spline.points.flatMap((p) => [p.x, p.y]));
  if (type === 'joiner') {
    // A, R0, R3, B → the cubic R0, R1, R2, R3 it draws.
    const j = new Float64Array(8);
    const [ax, ay, r0x, r0y, r3x, r3y, bx, by] = points as unknown as number[] as [number, number, number, number, number, number, number, number];
    j[0] = r0x; j[1] = r0y; j[6] = r3x; j[7] = r3y;
    joinerControl(ax, ay, r0x, r0y, r3x, r3y, j, 2);
    joinerControl(bx, by, r3x, r3y, r0x, r0y, j, 4);
    points = j;
    type = 'cubicbezier';
  }
  const t = type as CompiledMuscle['type'];
  const rest = new Float64Array(2);
  splineAt(t, points, 0, initTension, rest, 0);
  return { id, group, initTension, type: t, points, rest, influences };
}

function addNodeMuscles(defs: readonly NodeMuscleDef[], nodes: number[], joiner: boolean, muscleIndex: ReadonlyMap<string, number>, weights: Map<number, number>[]): void {
  for (const m of defs) {
    const mi = muscleIndex.get(m.muscle)!;
    // No nodenum: the muscle moves every node of the segment (a joiner's R1, R2 are derived).
    const targets = m.node === undefined ? nodes.filter((_, k) => !joiner || (k !== 2 && k !== 3)) : [nodes[m.node]!];
    // Naming the same muscle again on a node replaces its weight there.
    for (const n of targets) weights[n]!.set(mi, m.weight);
  }
}

function packNodeMuscles(weights: Map<number, number>[]): NodeMuscles {
  const start = new Int32Array(weights.length + 1);
  let total = 0;
  weights.forEach((w, n) => { start[n] = total; total += w.size; });
  start[weights.length] = total;
  const muscle = new Int32Array(total), weight = new Float64Array(total);
  let k = 0;
  for (const w of weights) for (const [mi, wt] of w) { muscle[k] = mi; weight[k++] = wt; }
  return { start, muscle, weight };
}

export function deriveJoiner(nodes: Float64Array, j: Joiner): void {
  const x = (n: number) => nodes[2 * n]!, y = (n: number) => nodes[2 * n + 1]!;
  joinerControl(x(j.a), y(j.a), x(j.r0), y(j.r0), x(j.r3), y(j.r3), nodes, 2 * j.r1);
  joinerControl(x(j.b), y(j.b), x(j.r3), y(j.r3), x(j.r0), y(j.r0), nodes, 2 * j.r2);
}

export const clamp01 = (v: number): number => (v < 0 ? 0 : v > 1 ? 1 : v);
