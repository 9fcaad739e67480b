// applyIdentity: a face definition with morph targets and styles becomes one person's face,
// a plain definition that compileFace compiles as any other. Pure and DOM-free.
import { clip } from '../facedata/errors.js';
import { resolveStyles } from '../facedata/styles.js';
import type {
  Color,
  DrawCommand,
  FaceDefinition,
  FeatureDef,
  FillDef,
  MuscleGroupDef,
  OverlayDef,
  PointDef,
  SegmentDef,
} from '../facedata/types.js';

/** Who the face is: morph values, styles and colours. Every part may be left out. */
export interface Identity {
  /** Morph values by morph id; missing = 0. Values are clamped to the morph's [min, max]. */
  readonly values?: Readonly<Record<string, number>>;
  /** The chosen style per kind (`{ hair: 'bun', beard: 'none' }`); missing kind = its default; 'none' = nothing. */
  readonly styles?: Readonly<Record<string, string>>;
  /**
   * Fallback colours of theme slots by name (`{ skin: 0x8D5524, hair: 0x2B1B10, iris: 0x3C6E9F }`), 24-bit RGB; CSS
   * still overrides them.
   */
  readonly colors?: Readonly<Record<string, number>>;
}

const FN = 'applyIdentity(definition, identity)';

/**
 * A new definition: the chosen styles' features and overlays merged in (after the face's own,
 * in the styles' order), the morphs applied at their values, the colours set as the fallbacks
 * of their theme slots. The result has no morphs or styles left: it is one person's face.
 * With `identity = {}` it compiles to the same face as `definition` does. Unknown morph, kind,
 * style or colour slot names throw a TypeError naming them, as do values that are not numbers.
 */
export function applyIdentity(definition: FaceDefinition, identity: Identity): FaceDefinition {
  if (definition === null || typeof definition !== 'object' || !Array.isArray(definition.features)) {
    throw new TypeError(`${FN}: definition must be a FaceDefinition (from readFacedata or expandDefinition)`);
  }
  if (identity === null || typeof identity !== 'object')
    throw new TypeError(
      `${FN}: identity must be an object like { values, styles, colors }; got ${identity === null ? 'null' : typeof identity}`,
    );
  const unknown = Object.keys(identity).filter((k) => k !== 'values' && k !== 'styles' && k !== 'colors');
  if (unknown.length)
    throw new TypeError(`${FN}: identity has ${names(unknown)}; an identity has values, styles and colors`);
  const values = record(identity.values, 'values');
  const styles = record(identity.styles, 'styles');
  const colors = record(identity.colors, 'colors');
  checkMorphs(definition);
  checkStyles(definition, styles);
  const morphValues = checkValues(definition, values);
  const recolor = colorMap(definition, colors);

  // morphs: of a face without styles
  const { morphs: _morphs, ...drawn } = resolveStyles(definition, styles as Record<string, string>);
  const moves = collectMoves(definition, drawn, morphValues);
  if (moves.empty && recolor.size === 0) return drawn;
  return transform(drawn, moves, recolor);
}

/** An optional part of the identity: a plain object, or absent. */
function record(v: unknown, name: string): Readonly<Record<string, unknown>> {
  if (v === undefined) return {};
  if (v === null || typeof v !== 'object' || Array.isArray(v))
    throw new TypeError(
      `${FN}: identity.${name} must be an object (by name) or left out; got ${v === null ? 'null' : Array.isArray(v) ? 'an array' : typeof v}`,
    );
  return v as Readonly<Record<string, unknown>>;
}

/** Names in a message: quoted and clipped, the first few, and how many more. */
function names(list: readonly string[], max = 12): string {
  const shown = list
    .slice(0, max)
    .map((n) => JSON.stringify(clip(n)))
    .join(', ');
  return list.length > max ? `${shown} and ${list.length - max} more` : shown || 'none';
}

/** Each kind of move's fields: n a number, i a whole number from 0, s a name; `?` first: may be left out. */
const MOVE_FIELDS: Readonly<Record<string, Readonly<Record<string, string>>>> = {
  node: { segment: 's', node: 'i', dx: 'n', dy: 'n' },
  muscle: { muscle: 's', point: '?i', dx: 'n', dy: 'n' },
  fill: { fill: 's', dx: 'n', dy: 'n', grow: 'n' },
  overlay: { overlay: 's', dx: 'n', dy: 'n', dwidth: 'n', dheight: 'n' },
  tension: { muscle: 's', value: 'n' },
};
const FIELD_KINDS: Readonly<Record<string, readonly [(v: unknown) => boolean, string]>> = {
  n: [(v) => typeof v === 'number' && Number.isFinite(v), 'a finite number'],
  i: [(v) => Number.isInteger(v) && (v as number) >= 0, 'a whole number from 0'],
  s: [(v) => typeof v === 'string' && v !== '', 'a name'],
};

/** compileFace does not read morphs, so their shape is checked here, where they are used. */
function checkMorphs(def: FaceDefinition): void {
  const morphs: unknown = def.morphs;
  if (morphs === undefined) return;
  const bad = (at: string, what: string, v: unknown): never => {
    throw new TypeError(
      `${FN}: definition.${at} must be ${what}; got ${typeof v === 'string' ? JSON.stringify(v) : v === null ? 'null' : typeof v === 'object' ? 'an object' : String(v)}`,
    );
  };
  if (!Array.isArray(morphs)) bad('morphs', 'a list of morphs (or left out)', morphs);
  (morphs as unknown[]).forEach((m, i) => {
    const at = `morphs[${i}]`;
    if (m === null || typeof m !== 'object') bad(at, 'a morph { id, min, max, moves }', m);
    const { id, min, max, moves } = m as Record<string, unknown>;
    if (typeof id !== 'string' || id === '') bad(`${at}.id`, 'a name', id);
    if (!FIELD_KINDS.n![0](min)) bad(`${at}.min`, 'a finite number', min);
    if (!FIELD_KINDS.n![0](max) || !((min as number) < (max as number) && (min as number) <= 0 && (max as number) >= 0))
      bad(`${at}.max`, `a number above min (${String(min)}), with 0 from min to max`, max);
    if (!Array.isArray(moves)) bad(`${at}.moves`, 'a list of moves', moves);
    (moves as unknown[]).forEach((move, k) => {
      const kind = (move as { kind?: unknown } | null)?.kind;
      const fields =
        typeof kind === 'string' && Object.hasOwn(MOVE_FIELDS, kind)
          ? MOVE_FIELDS[kind]!
          : bad(
              `${at}.moves[${k}].kind`,
              Object.keys(MOVE_FIELDS)
                .map((n) => `'${n}'`)
                .join(', '),
              kind,
            );
      for (const [name, type] of Object.entries(fields)) {
        const v = (move as Record<string, unknown>)[name];
        if (type[0] === '?' && v === undefined) continue;
        const [ok, what] = FIELD_KINDS[type.slice(-1)]!;
        if (!ok(v)) bad(`${at}.moves[${k}].${name}`, what, v);
      }
    });
  });
}

function checkStyles(def: FaceDefinition, chosen: Readonly<Record<string, unknown>>): void {
  const byKind = new Map<string, string[]>();
  const defaults = new Set<string>();
  for (const s of def.styles ?? []) {
    let ids = byKind.get(s.kind);
    if (!ids) byKind.set(s.kind, (ids = []));
    ids.push(s.id);
    if (s.isDefault && defaults.has(s.kind))
      throw new TypeError(
        `${FN}: definition.styles has two defaults of kind ${JSON.stringify(s.kind)} (the second: ${JSON.stringify(s.id)}); a kind has at most one`,
      );
    if (s.isDefault) defaults.add(s.kind);
  }
  const unknownKinds = Object.keys(chosen).filter((k) => !byKind.has(k));
  if (unknownKinds.length)
    throw new TypeError(
      `${FN}: identity.styles names ${unknownKinds.length > 1 ? 'kinds' : 'a kind'} of style this face does not have: ${names(unknownKinds)} (it has ${names([...byKind.keys()])})`,
    );
  for (const [kind, id] of Object.entries(chosen)) {
    const ids = byKind.get(kind)!;
    if (typeof id !== 'string' || (id !== 'none' && !ids.includes(id))) {
      throw new TypeError(
        `${FN}: identity.styles.${kind} is ${typeof id === 'string' ? JSON.stringify(clip(id)) : String(id)}, which is not a ${kind} style of this face (${names(ids, 20)}, or "none")`,
      );
    }
  }
}

/** Each morph's value, clamped to its range; the morphs at 0 left out. */
function checkValues(def: FaceDefinition, values: Readonly<Record<string, unknown>>): Map<string, number> {
  const morphs = new Map((def.morphs ?? []).map((m) => [m.id, m] as const));
  const unknown = Object.keys(values).filter((k) => !morphs.has(k));
  if (unknown.length)
    throw new TypeError(
      `${FN}: identity.values names ${unknown.length > 1 ? 'morphs' : 'a morph'} this face does not have: ${names(unknown)} (it has ${names([...morphs.keys()])})`,
    );
  const out = new Map<string, number>();
  for (const [id, v] of Object.entries(values)) {
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new TypeError(
        `${FN}: identity.values.${id} is ${typeof v === 'number' ? String(v) : typeof v}; a morph value is a finite number`,
      );
    const m = morphs.get(id)!;
    const clamped = v < m.min ? m.min : v > m.max ? m.max : v;
    if (clamped !== 0) out.set(id, clamped);
  }
  return out;
}

/** The theme slots of every colour of the face (styles included) and the fallbacks to set. */
function colorMap(def: FaceDefinition, colors: Readonly<Record<string, unknown>>): Map<string, number> {
  const out = new Map<string, number>();
  if (Object.keys(colors).length === 0) return out;
  const slots = new Set<string>();
  const add = (c: Color | undefined): void => {
    if (c?.theme !== undefined) slots.add(c.theme);
  };
  for (const g of def.muscleGroups) add(g.color);
  const features = [...def.features, ...(def.styles ?? []).flatMap((s) => s.features)];
  for (const f of features) {
    for (const s of f.segments) {
      add(s.color);
      add(s.brush?.color);
    }
    for (const fl of f.fills) for (const c of fl.commands) if ('color' in c) add(c.color);
  }
  for (const o of [...def.overlays, ...(def.styles ?? []).flatMap((s) => s.overlays)]) add(o.tint);
  const unknown = Object.keys(colors).filter((k) => !slots.has(k));
  if (unknown.length)
    throw new TypeError(
      `${FN}: identity.colors names ${unknown.length > 1 ? 'theme slots' : 'a theme slot'} this face does not have: ${names(unknown)} (it has ${names([...slots])})`,
    );
  for (const [slot, rgb] of Object.entries(colors)) {
    if (!Number.isInteger(rgb) || (rgb as number) < 0 || (rgb as number) > 0xffffff)
      throw new TypeError(
        `${FN}: identity.colors.${slot} is ${String(rgb)}; a colour is an integer from 0 to 0xFFFFFF (24-bit RGB, like 0x8D5524)`,
      );
    out.set(slot, rgb as number);
  }
  return out;
}

/** The sums of the moves of every morph at its value, per target. */
interface Moves {
  readonly empty: boolean;
  /** Node key → [dx, dy]. */
  readonly nodes: Map<string, [number, number]>;
  /** Muscle id → [dx, dy] per point of its spline. */
  readonly musclePoints: Map<string, Float64Array>;
  /** Muscle id → the rise of its tension at rest. */
  readonly tensions: Map<string, number>;
  /** Fill id → [dx, dy, grow]. */
  readonly fills: Map<string, [number, number, number]>;
  /** Overlay id → [dx, dy, dwidth, dheight]. */
  readonly overlays: Map<string, [number, number, number, number]>;
}

/** A joiner's nodenum (0, 1, 4, 5) as the index of its point in the file (A, R0, R3, B). */
const JOINER_POINT = [0, 1, -1, -1, 2, 3];

function collectMoves(def: FaceDefinition, drawn: FaceDefinition, values: ReadonlyMap<string, number>): Moves {
  const segments = new Map<string, SegmentDef>();
  for (const f of drawn.features) for (const s of f.segments) if (!segments.has(s.id)) segments.set(s.id, s);
  const muscles = new Map(drawn.muscleGroups.flatMap((g) => g.muscles.map((m) => [m.id, m] as const)));
  const moves: Moves = {
    empty: true,
    nodes: new Map(),
    musclePoints: new Map(),
    tensions: new Map(),
    fills: new Map(),
    overlays: new Map(),
  };
  const sum = <T extends number[]>(map: Map<string, T>, key: string, zero: () => T, add: readonly number[]): void => {
    let acc = map.get(key);
    if (!acc) map.set(key, (acc = zero()));
    for (let i = 0; i < add.length; i++) acc[i]! += add[i]!;
  };
  for (const morph of def.morphs ?? []) {
    const v = values.get(morph.id);
    if (v === undefined) continue;
    for (const m of morph.moves) {
      // A move whose target is not drawn (a style not chosen) does nothing.
      if (m.kind === 'node') {
        const s = segments.get(m.segment);
        const index = s?.spline.type === 'joiner' ? (JOINER_POINT[m.node] ?? -1) : m.node;
        const p = s?.spline.points[index];
        if (p) sum(moves.nodes, p.node, () => [0, 0], [v * m.dx, v * m.dy]);
      } else if (m.kind === 'muscle') {
        const muscle = muscles.get(m.muscle);
        if (!muscle) continue;
        const n = muscle.spline.points.length;
        let acc = moves.musclePoints.get(m.muscle);
        if (!acc) moves.musclePoints.set(m.muscle, (acc = new Float64Array(2 * n)));
        for (let k = 0; k < n; k++) {
          if (m.point !== undefined && m.point !== k) continue;
          acc[2 * k]! += v * m.dx;
          acc[2 * k + 1]! += v * m.dy;
        }
      } else if (m.kind === 'tension') {
        if (muscles.has(m.muscle)) moves.tensions.set(m.muscle, (moves.tensions.get(m.muscle) ?? 0) + v * m.value);
      } else if (m.kind === 'fill') {
        sum(moves.fills, m.fill, () => [0, 0, 0], [v * m.dx, v * m.dy, v * m.grow]);
      } else {
        sum(moves.overlays, m.overlay, () => [0, 0, 0, 0], [v * m.dx, v * m.dy, v * m.dwidth, v * m.dheight]);
      }
    }
  }
  const empty =
    !moves.nodes.size && !moves.musclePoints.size && !moves.tensions.size && !moves.fills.size && !moves.overlays.size;
  return { ...moves, empty };
}

function transform(def: FaceDefinition, moves: Moves, recolor: ReadonlyMap<string, number>): FaceDefinition {
  const color = (c: Color): Color =>
    c.theme !== undefined && recolor.has(c.theme) ? { rgb: recolor.get(c.theme)!, theme: c.theme } : c;
  const point = (p: PointDef): PointDef => {
    const d = moves.nodes.get(p.node);
    return d ? { ...p, x: p.x + d[0], y: p.y + d[1] } : p;
  };
  const segment = (s: SegmentDef): SegmentDef => ({
    ...s,
    color: color(s.color),
    spline: { ...s.spline, points: s.spline.points.map(point) },
    ...(s.brush && { brush: { ...s.brush, color: color(s.brush.color) } }),
  });
  const feature = (f: FeatureDef): FeatureDef => ({
    ...f,
    segments: f.segments.map(segment),
    fills: f.fills.map((fl) => fill(fl, moves, color)),
  });
  const muscleGroup = (g: MuscleGroupDef): MuscleGroupDef => ({
    ...g,
    color: color(g.color),
    muscles: g.muscles.map((m) => {
      const d = moves.musclePoints.get(m.id);
      const rise = moves.tensions.get(m.id) ?? 0;
      if (!d && rise === 0) return m;
      const points = d
        ? m.spline.points.map((p, k) => ({ ...p, x: p.x + d[2 * k]!, y: p.y + d[2 * k + 1]! }))
        : m.spline.points;
      return { ...m, initTension: m.initTension + rise, spline: { ...m.spline, points } };
    }),
  });
  const overlay = (o: OverlayDef): OverlayDef => {
    const d = moves.overlays.get(o.id);
    const moved = d
      ? {
          ...o,
          x: o.x + d[0],
          y: o.y + d[1],
          ...(o.width !== undefined && { width: Math.max(0, o.width + d[2]) }),
          ...(o.height !== undefined && { height: Math.max(0, o.height + d[3]) }),
        }
      : o;
    return o.tint ? { ...moved, tint: color(o.tint) } : moved;
  };
  return {
    ...def,
    muscleGroups: def.muscleGroups.map(muscleGroup),
    features: def.features.map(feature),
    overlays: def.overlays.map(overlay),
  };
}

/**
 * A fill moved by the mirror rule (its left half one way, its right half the other) and grown about each command's
 * centre.
 */
function fill(f: FillDef, moves: Moves, color: (c: Color) => Color): FillDef {
  const d = f.id === undefined ? undefined : moves.fills.get(f.id);
  const [dx, dy, grow] = d ?? [0, 0, 0];
  const g = Math.max(0, 1 + grow);
  const shift = (x: number): number => (x < 0 ? x + dx : x > 0 ? x - dx : x);
  const commands = f.commands.map((c): DrawCommand => {
    switch (c.op) {
      case 'beginFill':
      case 'lineStyle':
        return { ...c, color: color(c.color) };
      case 'endFill':
        return c;
      case 'moveTo':
      case 'lineTo':
        return d ? { ...c, x: shift(c.x), y: c.y + dy } : c;
      case 'curveTo':
        return d
          ? {
              ...c,
              controlX: shift(c.controlX),
              controlY: c.controlY + dy,
              anchorX: shift(c.anchorX),
              anchorY: c.anchorY + dy,
            }
          : c;
      case 'drawCircle':
        return d ? { ...c, x: shift(c.x), y: c.y + dy, radius: c.radius * g } : c;
      case 'drawEllipse':
      case 'drawRect': {
        if (!d) return c;
        // x, y is the top-left corner: the centre moves, the size grows about it.
        const cx = shift(c.x + c.width / 2),
          cy = c.y + c.height / 2 + dy;
        const width = c.width * g,
          height = c.height * g;
        return { ...c, x: cx - width / 2, y: cy - height / 2, width, height };
      }
    }
    return c;
  });
  return { ...f, commands };
}
