// compileFace's argument: a FaceDefinition, as readFacedata makes one. A definition built by
// hand (or by a tool) can carry anything, so before compiling, everything compileFace and the
// stages after it rely on is checked here: the lists, every number finite and within the
// reader's bound, every muscle and channel named exists, every spline has its points, every
// nodenum is in range, ids are names. The first problem is a TypeError with its path:
//   compileFace(definition): definition.features[0].segments[2].spline.points must be …
// Labels, locations, underlays and files are not read by compilation or rendering, so only their
// types are checked; styles are checked as features and overlays are, morphs not at all (only
// applyIdentity reads them, and checks them itself). The shape is a table (SHAPES), so that the light entry, which has
// compileFace, carries little code for it.
import { DRAW_COMMANDS, POINT_COUNT, type FaceDefinition } from '../facedata/types.js';
import { MAX_MAGNITUDE } from '../facedata/xml/limits.js';
import { CONTROL, fail, isFace } from './check.js';

const FN = 'compileFace(definition)';
/** The reader's limit on numbers: a hand-built definition is held to it too. */
const MAGNITUDE = MAX_MAGNITUDE;

/**
 * Each object's fields and their kinds: a kind in CHECKS, the name of another shape, `[shape`
 * for a list of it; `?` first: may be left out.
 */
const SHAPES: Readonly<Record<string, Readonly<Record<string, string>>>> = {
  definition: {
    muscleGroups: '[group',
    features: '[feature',
    emotions: '[emotion',
    actions: '[action',
    visemes: '?[viseme',
    expressions: '[expression',
    overlays: '[overlay',
    underlays: '[object',
    files: '[string',
    styles: '?[style',
  },
  group: { id: 'name', color: 'color', width: 'num', alpha: 'num', zindex: 'num', visible: 'bool', muscles: '[muscle' },
  muscle: { id: 'muscleId', group: 'string', label: '?string', initTension: 'num', spline: 'spline' },
  spline: { type: 'splineType', points: '[point' },
  point: { x: 'num', y: 'num', node: 'string' },
  feature: {
    stroked: 'bool',
    filled: 'bool',
    mirrored: 'bool',
    static: 'bool',
    zindex: 'num',
    segments: '[segment',
    fills: '[fill',
  },
  segment: {
    id: 'name',
    label: '?string',
    color: 'color',
    width: 'num',
    alpha: 'num',
    spline: 'spline',
    brush: '?brush',
    alphaMapping: '?alphaMapping',
    muscles: '[nodeMuscle',
  },
  brush: { startWidth: 'num', maxWidth: 'num', endWidth: 'num', color: 'color', alpha: 'num' },
  alphaMapping: { muscle: 'muscleRef', mapping: 'mapping' },
  nodeMuscle: { muscle: 'muscleRef', node: '?nodenum', weight: 'num' },
  fill: { id: '?name', commands: '[command', muscles: '[fillMuscle' },
  fillMuscle: { muscle: 'muscleRef', weight: 'num' },
  emotion: { id: 'string', label: 'channel', influences: '[influence' },
  action: { id: 'channel', label: '?string', influences: '[influence' },
  viseme: { id: 'channel', label: '?string', influences: '[influence' },
  influence: { muscle: 'muscleRef', priority: 'num', mapping: 'mapping', side: '?side' },
  expression: { id: 'expressionId', label: '?string', set: '[entry' },
  entry: { channel: 'channelRef', side: '?side', value: 'num' },
  overlay: {
    id: 'name',
    url: 'string',
    baseUrl: '?string',
    x: 'num',
    y: 'num',
    scale: 'num',
    alpha: 'num',
    width: '?num',
    height: '?num',
    tint: '?color',
  },
  color: { rgb: 'rgb', theme: '?string' },
  style: { kind: 'name', id: 'name', label: '?string', isDefault: 'bool', features: '[feature', overlays: '[overlay' },
  sine: { x0: 'num', x1: 'num', y0: 'num', y1: 'num' },
  gauss: { mean: 'num', variance: 'num', value: 'num' },
  polynomial: { x0: 'num', terms: '[term' },
  term: { exponent: 'num', value: 'num' },
  object: {},
};

/** Walks one definition: what it has defined so far (muscles, channels, expressions), for its references. */
class Walk {
  readonly muscles = new Set<string>();
  readonly channels = new Set<string>();
  readonly expressions = new Set<string>();
  /** The node count of the segment being checked (its spline comes before its muscles). */
  nodes = 0;
  /**
   * `themes`: receives the theme slots of the definition's colours (its styles' too), each with its first colour, in
   * the order found.
   */
  constructor(readonly themes?: Map<string, number>) {}

  value(v: unknown, kind: string, at: string): void {
    if (kind[0] === '?') {
      if (v !== undefined) this.value(v, kind.slice(1), at);
    } else if (kind[0] === '[') {
      if (!Array.isArray(v)) fail(FN, at, `an array (of ${kind.slice(1)}s)`, v);
      for (let i = 0; i < v.length; i++) this.value(v[i], kind.slice(1), `${at}[${i}]`);
    } else if (kind in SHAPES) this.object(v, kind, at);
    else this.leaf(v, kind, at);
  }

  object(v: unknown, kind: string, at: string): void {
    if (v === null || typeof v !== 'object' || Array.isArray(v))
      fail(FN, at, `${kind === 'definition' ? 'a FaceDefinition (from readFacedata)' : `an object (a ${kind})`}`, v);
    const o = v as Readonly<Record<string, unknown>>;
    const shape = SHAPES[kind]!;
    for (const k in shape) this.value(o[k], shape[k]!, `${at}.${k}`);
    if (kind === 'color' && o.theme !== undefined && !this.themes?.has(o.theme as string))
      this.themes?.set(o.theme as string, o.rgb as number);
    if (kind === 'spline') {
      const type = o.type as keyof typeof POINT_COUNT,
        count = POINT_COUNT[type],
        points = o.points as unknown[];
      if (points.length !== count) fail(FN, `${at}.points`, `${count} points for a ${type}`, points);
      this.nodes = type === 'joiner' ? 6 : count;
    }
  }

  leaf(v: unknown, kind: string, at: string): void {
    const s = typeof v === 'string' ? v : undefined;
    switch (kind) {
      case 'num':
        if (typeof v !== 'number' || !(v >= -MAGNITUDE && v <= MAGNITUDE))
          fail(FN, at, `a finite number within ±${MAGNITUDE}`, v);
        return;
      case 'bool':
        if (typeof v !== 'boolean') fail(FN, at, 'true or false', v);
        return;
      case 'string':
        if (s === undefined) fail(FN, at, 'a string', v);
        return;
      case 'rgb':
        if (!Number.isInteger(v) || (v as number) < 0 || (v as number) > 0xffffff)
          fail(FN, at, 'an integer from 0 to 0xFFFFFF', v);
        return;
      case 'side':
        if (v !== 'left' && v !== 'right') fail(FN, at, "'left', 'right' (or left out)", v);
        return;
      case 'splineType':
        if (s === undefined || !Object.hasOwn(POINT_COUNT, s))
          fail(FN, at, `one of ${Object.keys(POINT_COUNT).join(', ')}`, v);
        return;
      case 'nodenum':
        if (!Number.isInteger(v) || (v as number) < 0 || (v as number) >= this.nodes)
          fail(FN, at, `a nodenum from 0 to ${this.nodes - 1} (or left out: every node)`, v);
        return;
      case 'muscleRef':
        if (s === undefined || !this.muscles.has(s)) fail(FN, at, 'the id of a muscle the definition defines', v);
        return;
      case 'channelRef':
        if (s === undefined || !this.channels.has(s))
          fail(FN, at, 'the name of an emotion, action or viseme the definition defines', v);
        return;
      case 'mapping': {
        const type = (v as { type?: unknown } | null)?.type;
        if (type !== 'sine' && type !== 'gauss' && type !== 'polynomial')
          fail(FN, `${at}.type`, "'sine', 'gauss' or 'polynomial'", type);
        this.object(v, type, at);
        return;
      }
      case 'command': {
        const op = (v as { op?: unknown } | null)?.op;
        if (typeof op !== 'string' || !Object.hasOwn(DRAW_COMMANDS, op))
          fail(FN, `${at}.op`, `one of ${Object.keys(DRAW_COMMANDS).join(', ')}`, op);
        for (const k of DRAW_COMMANDS[op]!)
          this.value((v as Record<string, unknown>)[k], k === 'color' ? 'color' : 'num', `${at}.${k}`);
        return;
      }
    }
    // Names: ids written into the SVG as attributes, and the channel and expression names of
    // emotion sets. Refused (not cleaned) when they hold control characters: a cleaned name
    // would name something else.
    if (s === undefined || s === '' || CONTROL.test(s)) fail(FN, at, 'a non-empty name without control characters', v);
    const set =
      kind === 'muscleId'
        ? this.muscles
        : kind === 'channel'
          ? this.channels
          : kind === 'expressionId'
            ? this.expressions
            : undefined;
    if (set) {
      if (set.has(s) || (kind === 'expressionId' && this.channels.has(s)))
        fail(
          FN,
          at,
          `unique (no other ${kind === 'muscleId' ? 'muscle' : 'emotion, action, viseme or expression'} is called so)`,
          v,
        );
      set.add(s);
    }
  }
}

/** Throws a TypeError naming the first problem; returns the definition typed. */
export function checkDefinition(definition: unknown, themes?: Map<string, number>): FaceDefinition {
  if (isFace(definition))
    fail(
      FN,
      'definition',
      'a FaceDefinition (from readFacedata)',
      definition,
      'a compiled Face (it is compiled already: use it as it is)',
    );
  new Walk(themes).object(definition, 'definition', 'definition');
  return definition as FaceDefinition;
}
