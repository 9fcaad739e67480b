// Edits of a face definition: pure functions from a definition to a new one, sharing every
// part they do not change (so the undo history holds many versions cheaply, and views can tell
// by identity what changed). The node edits live in src/core/node-identity.ts; these are the
// editor's own.
import type {
  ActionDef,
  ChannelValueDef,
  EmotionDef,
  FaceDefinition,
  InfluenceDef,
  MappingDef,
  OverlayDef,
  SegmentDef,
  SplineType,
  VisemeDef,
} from '../../src/index.js';
import { POINT_COUNT } from '../../src/tools.js';

type Path = readonly (string | number)[];

/** `obj` with the value at `path` replaced (copies along the path only). */
export function setIn<T>(obj: T, path: Path, value: unknown): T {
  if (path.length === 0) return value as T;
  const [head, ...rest] = path as [string | number, ...Path];
  const cur = (obj as Record<string | number, unknown>)[head];
  const next = setIn(cur, rest, value);
  if (Object.is(next, cur)) return obj;
  if (Array.isArray(obj)) {
    const copy = obj.slice();
    copy[head as number] = next;
    return copy as T;
  }
  const copy = { ...(obj as object) } as Record<string | number, unknown>;
  if (next === undefined) delete copy[head];
  else copy[head] = next;
  return copy as T;
}

/** The value at `path`. */
export function getIn(obj: unknown, path: Path): unknown {
  let cur = obj;
  for (const k of path) cur = (cur as Record<string | number, unknown> | undefined)?.[k];
  return cur;
}

/**
 * Every overlay of the face with the path it is edited at: the face's own, then its styles' in
 * order (the built-in face's hair is its default hair style). An overlay selection's index counts in this list.
 */
export function overlayPaths(def: FaceDefinition): { readonly overlay: OverlayDef; readonly path: Path }[] {
  return [
    ...def.overlays.map((overlay, i) => ({ overlay, path: ['overlays', i] })),
    ...(def.styles ?? []).flatMap((s, si) =>
      s.overlays.map((overlay, i) => ({ overlay, path: ['styles', si, 'overlays', i] })),
    ),
  ];
}

export type ChannelKind = 'emotions' | 'actions' | 'visemes';

/** A channel of the definition: an emotion (by index), an action or a viseme. */
export interface ChannelRef {
  readonly kind: ChannelKind;
  readonly index: number;
}

/** The channels of one kind (a definition from before visemes has none of them). */
export function channelDefs(def: FaceDefinition, kind: ChannelKind): readonly (EmotionDef | ActionDef | VisemeDef)[] {
  return def[kind] ?? [];
}

/** The name pages use for a channel: an emotion's label, an action's or a viseme's id. */
export function channelName(def: FaceDefinition, c: ChannelRef): string {
  return c.kind === 'emotions' ? def.emotions[c.index]!.label : channelDefs(def, c.kind)[c.index]!.id;
}

/** Every channel, emotions first, as compileFace orders them. */
export function channels(def: FaceDefinition): ChannelRef[] {
  return [
    ...def.emotions.map((_, index): ChannelRef => ({ kind: 'emotions', index })),
    ...def.actions.map((_, index): ChannelRef => ({ kind: 'actions', index })),
    ...channelDefs(def, 'visemes').map((_, index): ChannelRef => ({ kind: 'visemes', index })),
  ];
}

/** The index of a channel's influence on a muscle (and side: undefined = both), or -1. */
export function influenceIndex(def: FaceDefinition, c: ChannelRef, muscle: string, side?: string): number {
  return channelDefs(def, c.kind)[c.index]!.influences.findIndex((i) => i.muscle === muscle && i.side === side);
}

/** A new influence's mapping: tension rising straight from 0 to 0.5 (visible, and easy to reshape). */
export const NEW_MAPPING: MappingDef = { type: 'polynomial', x0: 0, terms: [{ exponent: 1, value: 0.5 }] };

export function addInfluence(def: FaceDefinition, c: ChannelRef, group: string, muscle: string): FaceDefinition {
  const list = channelDefs(def, c.kind)[c.index]!.influences;
  if (list.some((i) => i.muscle === muscle && i.side === undefined)) return def;
  // located where its channel is, so the writer keeps it in the channel's file
  const inf: InfluenceDef = {
    group,
    muscle,
    priority: 1,
    mapping: NEW_MAPPING,
    loc: channelDefs(def, c.kind)[c.index]!.loc,
  };
  return setIn(def, [c.kind, c.index, 'influences'], [...list, inf]);
}

export function removeInfluence(def: FaceDefinition, c: ChannelRef, index: number): FaceDefinition {
  const list = channelDefs(def, c.kind)[c.index]!.influences;
  return setIn(
    def,
    [c.kind, c.index, 'influences'],
    list.filter((_, i) => i !== index),
  );
}

/** The same mapping in another type, keeping its shape roughly: the values at 0 and 1. */
export function convertMapping(m: MappingDef, type: MappingDef['type'], at: (x: number) => number): MappingDef {
  if (m.type === type) return m;
  const y0 = round(at(0)),
    y1 = round(at(1));
  switch (type) {
    case 'sine':
      return { type, x0: 0, x1: 1, y0, y1 };
    case 'polynomial':
      return {
        type,
        x0: 0,
        terms:
          y0 === 0
            ? [{ exponent: 1, value: y1 }]
            : [
                { exponent: 0, value: y0 },
                { exponent: 1, value: round(y1 - y0) },
              ],
      };
    case 'gauss':
      // a bump at 1 whose height there is y1
      return { type, mean: 1, variance: 0.1, value: round(y1 * Math.sqrt(2 * Math.PI * 0.1)) || 0.5 };
  }
}

const round = (v: number): number => Math.round(v * 1e6) / 1e6;

/** Generates node keys that no point of the definition uses. */
export function freshNodeKey(def: FaceDefinition, taken = new Set<string>()): string {
  const used = new Set(taken);
  for (const f of def.features) for (const s of f.segments) for (const p of s.spline.points) used.add(p.node);
  for (const g of def.muscleGroups) for (const m of g.muscles) for (const p of m.spline.points) used.add(p.node);
  let n = used.size;
  while (used.has(`editor_${n}`)) n++;
  return `editor_${n}`;
}

/**
 * A segment with another spline type: points are kept where the new type has room (the ends
 * stay the ends), new ones put on the straight line between, and node muscles whose nodenum
 * the new type lacks are dropped.
 */
export function changeSplineType(def: FaceDefinition, segment: SegmentDef, type: SplineType): SegmentDef {
  const old = segment.spline.points;
  const count = POINT_COUNT[type];
  if (segment.spline.type === type) return segment;
  const first = old[0]!,
    last = old[old.length - 1]!;
  const taken = new Set<string>();
  const points = Array.from({ length: count }, (_, i) => {
    if (i === 0) return first;
    if (i === count - 1) return last;
    const kept = old.length === count ? old[i] : undefined;
    if (kept) return kept;
    const t = i / (count - 1);
    const node = freshNodeKey(def, taken);
    taken.add(node);
    return { x: round(first.x + (last.x - first.x) * t), y: round(first.y + (last.y - first.y) * t), node };
  });
  const nodes = type === 'joiner' ? 6 : count;
  const muscles = segment.muscles.filter(
    (m) => m.node === undefined || (m.node < nodes && !(type === 'joiner' && (m.node === 2 || m.node === 3))),
  );
  return { ...segment, spline: { ...segment.spline, type, points }, muscles };
}

/** An expression's set as text ("AU1.left:0.4 AU14.right:0.5"). */
export function formatSet(set: readonly ChannelValueDef[]): string {
  return set.map((e) => `${e.channel}${e.side ? `.${e.side}` : ''}:${e.value}`).join(' ');
}
