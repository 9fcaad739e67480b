// compileFace: the face definition becomes flat index arrays, so evaluation is loops over
// numbers. The definition is checked first (check-definition.ts: a hand-built one can carry
// anything); past that check every name resolves, so compiling cannot fail.
//
// Two concepts are settled here, once, so no later stage needs to know them:
// - static features: their nodes get no muscles (and their fills none), so every frame draws
//   them at rest; a node a static feature shares with a moving one is given its own copy.
// - sides: each node, segment and muscle gets the side it rests on (types.ts: LEFT, RIGHT,
//   MIDLINE); mirrored features list their nodes, whose mirror half evaluate writes.
import type { ChannelValueDef, FaceDefinition, InfluenceDef, NodeMuscleDef, SplineDef } from '../facedata/types.js';
import {
  type CompiledFeature,
  type CompiledFill,
  type CompiledGroup,
  type CompiledInfluence,
  type CompiledMuscle,
  type CompiledSegment,
  type Face,
  LEFT,
  MIDLINE,
  RIGHT,
} from './types.js';
import { registerFace } from './check.js';
import { checkDefinition } from './check-definition.js';
import { resolveStyles } from '../facedata/styles.js';
import { evaluateMapping } from './mapping.js';
import { joinerControl, splineAt } from './spline.js';

/** Sparse node → muscle weights, in the compressed layout evaluation walks. */
export interface NodeMuscles {
  readonly start: Int32Array; // node n's entries are [start[n], start[n+1])
  readonly muscle: Int32Array;
  readonly weight: Float64Array;
}

/** Joiner segments whose control points R1, R2 are derived after the nodes move. */
export interface Joiner {
  readonly a: number;
  readonly r0: number;
  readonly r1: number;
  readonly r2: number;
  readonly r3: number;
  readonly b: number;
}

/** A Face with what evaluation needs and the public type leaves out (each node's muscles). */
export interface CompiledFace extends Face {
  readonly nodeMuscles: NodeMuscles;
  readonly joiners: readonly Joiner[];
  /** The joiners of mirrored features (derived again in the mirror half). */
  readonly mirrorJoiners: readonly Joiner[];
  /** Per node: the side it rests on. */
  readonly nodeSides: Int8Array;
  /** The nodes of mirrored features, each once. */
  readonly mirrorNodeList: Int32Array;
}

/** Points closer to x = 0 than this lie on the midline. */
const MIDLINE_EPS = 1e-9;
export const sideOf = (x: number): number => (x > MIDLINE_EPS ? LEFT : x < -MIDLINE_EPS ? RIGHT : MIDLINE);

/**
 * Compiles a face definition (from readFacedata, or built by hand) into a Face. Throws a TypeError naming the first
 * problem of a definition that is not one.
 */
export function compileFace(definition: FaceDefinition): CompiledFace {
  // The check walks every colour: it records the theme slots on the way. A face with styles
  // draws the default ones (applyIdentity chooses others).
  const themeSlots = new Map<string, number>();
  const face = compile(resolveStyles(checkDefinition(definition, themeSlots)), themeSlots);
  registerFace(face);
  return face;
}

function compile(def: FaceDefinition, themeSlots: ReadonlyMap<string, number>): CompiledFace {
  const muscleIndex = new Map<string, number>();
  const muscleDefs = def.muscleGroups.flatMap((g) => g.muscles);
  muscleDefs.forEach((m, i) => muscleIndex.set(m.id, i));

  const emotions = def.emotions.map((e) => e.label);
  const actions = def.actions.map((a) => a.id);
  const visemeDefs = def.visemes ?? [];
  const visemes = visemeDefs.map((v) => v.id);
  const channels = [...emotions, ...actions, ...visemes];
  const channelIndex = new Map(channels.map((name, i) => [name, i] as const));
  const influences: CompiledInfluence[][] = muscleDefs.map(() => []);
  const addInfluences = (list: readonly InfluenceDef[], channel: number): void => {
    for (const inf of list) {
      const sides = inf.side === 'left' ? 1 : inf.side === 'right' ? 2 : 3;
      influences[muscleIndex.get(inf.muscle)!]!.push({ channel, sides, priority: inf.priority, mapping: inf.mapping });
    }
  };
  def.emotions.forEach((e, i) => addInfluences(e.influences, i));
  [...def.actions, ...visemeDefs].forEach((a, i) => addInfluences(a.influences, emotions.length + i));
  const muscles: CompiledMuscle[] = muscleDefs.map((m, i) =>
    compileMuscle(m.id, m.group, m.initTension, m.spline, influences[i]!),
  );
  let mi = 0;
  const groups: CompiledGroup[] = def.muscleGroups.map((g) => ({
    id: g.id,
    color: g.color,
    width: g.width,
    alpha: g.alpha,
    visible: g.visible,
    muscles: g.muscles.map(() => mi++),
  }));

  const expressionValues = new Map<string, Float64Array>();
  for (const e of def.expressions) expressionValues.set(e.id, setValues(e.set, channelIndex, channels.length));

  // Nodes: one per distinct point key (per static feature, its own), plus two derived control
  // points per joiner.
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
  const mirrorJoiners: Joiner[] = [];
  const mirrorNodes = new Set<number>();
  def.features.forEach((f, fi) => {
    const segIdx: number[] = [];
    for (const s of f.segments) {
      const pts = s.spline.points.map((p) => nodeOf(f.static ? `static ${fi} ${p.node}` : p.node, p.x, p.y));
      let nodes: number[] = pts;
      if (s.spline.type === 'joiner') {
        const [a, r0, r3, b] = pts as [number, number, number, number];
        const r1 = newNode(0, 0),
          r2 = newNode(0, 0);
        nodes = [a, r0, r1, r2, r3, b];
        joiners.push({ a, r0, r1, r2, r3, b });
        if (f.mirrored) mirrorJoiners.push(joiners[joiners.length - 1]!);
      }
      if (!f.static) addNodeMuscles(s.muscles, nodes, s.spline.type === 'joiner', muscleIndex, nodeWeights);
      if (f.mirrored) for (const n of nodes) mirrorNodes.add(n);
      const alphaMuscle = s.alphaMapping ? muscleIndex.get(s.alphaMapping.muscle)! : -1;
      segIdx.push(segments.length);
      segments.push({
        id: s.id,
        feature: fi,
        type: s.spline.type,
        nodes: Int32Array.from(nodes),
        color: s.color,
        width: s.width,
        ...(s.brush && {
          brush: {
            startWidth: s.brush.startWidth,
            maxWidth: s.brush.maxWidth,
            endWidth: s.brush.endWidth,
            color: s.brush.color,
          },
        }),
        alphaMuscle,
        ...(s.alphaMapping && { alphaMapping: s.alphaMapping.mapping, keepSmall: s.alphaMapping.keepSmall }),
        baseOpacity: clamp01(s.brush ? s.brush.alpha : s.alpha),
        side: sideOf(s.spline.points.reduce((sum, p) => sum + p.x, 0)),
      });
    }
    const fillIdx: number[] = [];
    for (const fl of f.fills) {
      fillIdx.push(fills.length);
      const muscles = f.static ? [] : fl.muscles;
      fills.push({
        commands: fl.commands,
        feature: fi,
        muscles: Int32Array.from(muscles, (m) => muscleIndex.get(m.muscle)!),
        weights: Float64Array.from(muscles, (m) => m.weight),
      });
    }
    features.push({
      index: fi,
      stroked: f.stroked,
      filled: f.filled,
      mirrored: f.mirrored,
      zindex: f.zindex,
      segments: segIdx,
      fills: fillIdx,
    });
  });

  const initialNodes = Float64Array.from(initial);
  for (const j of joiners) deriveJoiner(initialNodes, j);
  const nodeSides = new Int8Array(nodeWeights.length);
  for (let n = 0; n < nodeSides.length; n++) nodeSides[n] = sideOf(initialNodes[2 * n]!);
  // A joiner's derived points take the side of the point they continue.
  for (const j of joiners) {
    nodeSides[j.r1] = nodeSides[j.r0]!;
    nodeSides[j.r2] = nodeSides[j.r3]!;
  }

  const drawOrder = features.map((_, i) => i).sort((a, b) => features[a]!.zindex - features[b]!.zindex || a - b);
  return {
    definition: def,
    emotions,
    actions,
    visemes,
    channels,
    channelIndex,
    expressions: [...expressionValues.keys()],
    expressionValues,
    muscles,
    groups,
    nodeCount: nodeWeights.length,
    initialNodes,
    segments,
    fills,
    features,
    drawOrder,
    overlays: def.overlays.map(({ loc: _loc, ...o }) => o),
    muscleIndex,
    themeSlots,
    nodeMuscles: packNodeMuscles(nodeWeights),
    joiners,
    mirrorJoiners,
    nodeSides,
    mirrorNodeList: Int32Array.from([...mirrorNodes].sort((a, b) => a - b)),
  };
}

/** An expression's entries as values at intensity 1: [left side of each channel, right side of each]. */
function setValues(
  set: readonly ChannelValueDef[],
  channelIndex: ReadonlyMap<string, number>,
  count: number,
): Float64Array {
  const out = new Float64Array(2 * count);
  // Plain entries first, then side entries override their side (as in an emotion set).
  for (const pass of [false, true]) {
    for (const e of set) {
      if ((e.side !== undefined) !== pass) continue;
      const c = channelIndex.get(e.channel)!;
      const v = clamp01(e.value);
      if (e.side !== 'right') out[c] = v;
      if (e.side !== 'left') out[count + c] = v;
    }
  }
  return out;
}

function compileMuscle(
  id: string,
  group: string,
  initTension: number,
  spline: SplineDef,
  influences: CompiledInfluence[],
): CompiledMuscle {
  let type = spline.type;
  let points = Float64Array.from(spline.points.flatMap((p) => [p.x, p.y]));
  if (type === 'joiner') {
    // A, R0, R3, B → the cubic R0, R1, R2, R3 it draws.
    const j = new Float64Array(8);
    const [ax, ay, r0x, r0y, r3x, r3y, bx, by] = points as unknown as number[] as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ];
    j[0] = r0x;
    j[1] = r0y;
    j[6] = r3x;
    j[7] = r3y;
    joinerControl(ax, ay, r0x, r0y, r3x, r3y, j, 2);
    joinerControl(bx, by, r3x, r3y, r0x, r0y, j, 4);
    points = j;
    type = 'cubicbezier';
  }
  const t = type as CompiledMuscle['type'];
  const rest = new Float64Array(2);
  splineAt(t, points, 0, initTension, rest, 0);
  return {
    id,
    group,
    initTension,
    type: t,
    points,
    rest,
    side: sideOf(rest[0]!),
    influences,
    oneSided: influences.some((i) => i.sides !== 3),
    range: tensionRange(initTension, influences),
  };
}

/** The lowest and highest tension any one influence gives the muscle, sampled over 0…1, and its rest. */
function tensionRange(rest: number, influences: readonly CompiledInfluence[]): [number, number] {
  let lo = rest,
    hi = rest;
  for (const inf of influences) {
    for (let k = 1; k <= RANGE_STEPS; k++) {
      const t = rest + evaluateMapping(inf.mapping, k / RANGE_STEPS);
      if (t < lo) lo = t;
      if (t > hi) hi = t;
    }
  }
  return [lo, hi];
}
const RANGE_STEPS = 64;

function addNodeMuscles(
  defs: readonly NodeMuscleDef[],
  nodes: number[],
  joiner: boolean,
  muscleIndex: ReadonlyMap<string, number>,
  weights: Map<number, number>[],
): void {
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
  weights.forEach((w, n) => {
    start[n] = total;
    total += w.size;
  });
  start[weights.length] = total;
  const muscle = new Int32Array(total),
    weight = new Float64Array(total);
  let k = 0;
  for (const w of weights)
    for (const [mi, wt] of w) {
      muscle[k] = mi;
      weight[k++] = wt;
    }
  return { start, muscle, weight };
}

export function deriveJoiner(nodes: Float64Array, j: Joiner): void {
  const x = (n: number) => nodes[2 * n]!,
    y = (n: number) => nodes[2 * n + 1]!;
  joinerControl(x(j.a), y(j.a), x(j.r0), y(j.r0), x(j.r3), y(j.r3), nodes, 2 * j.r1);
  joinerControl(x(j.b), y(j.b), x(j.r3), y(j.r3), x(j.r0), y(j.r0), nodes, 2 * j.r2);
}

export const clamp01 = (v: number): number => (v < 0 ? 0 : v > 1 ? 1 : v);
