// The writer's first step: which file each element goes to, and in what order, from the
// locations the reader recorded (writeFacedata's doc says the rules).
import type { FaceDefinition, SourceLocation } from '../types.js';

export interface OutputFile {
  readonly source: string;
  readonly name: string;
}

/** The definition's files; at least one. */
export function fileList(definition: FaceDefinition): OutputFile[] {
  const sources = definition.files.length > 0 ? definition.files : [''];
  const taken = new Set<string>();
  return sources.map((source, i) => ({ source, name: unique(fileName(source, i), taken) }));
}

export function topLevelLocations(d: FaceDefinition): (SourceLocation | undefined)[] {
  return [
    d.muscleGroups,
    d.features,
    d.emotions,
    d.actions,
    d.visemes ?? [],
    d.expressions,
    d.overlays,
    d.underlays,
    d.morphs ?? [],
    d.styles ?? [],
  ]
    .flat()
    .map((e) => e.loc);
}

/** The last part of a URL's path ("faces/joy.xml?v=2" → "joy.xml"); a string source (`#2`) has none. */
function fileName(source: string, index: number): string {
  const path = source.split(/[?#]/, 1)[0] ?? '';
  const last = path.slice(path.lastIndexOf('/') + 1);
  if (last === '') return `facedata-${index + 1}.xml`;
  try {
    return decodeURIComponent(last);
  } catch {
    return last; // a lone "%": the name as it is
  }
}

/** Two sources may end in the same name (a/face.xml, b/face.xml): the second becomes face-2.xml. */
function unique(name: string, taken: Set<string>): string {
  const dot = name.lastIndexOf('.');
  const [stem, ext] = dot > 0 ? [name.slice(0, dot), name.slice(dot)] : [name, ''];
  let candidate = name;
  for (let k = 2; taken.has(candidate); k++) candidate = `${stem}-${k}${ext}`;
  taken.add(candidate);
  return candidate;
}

/** An element's place: its file (an index into the output files) and its line and column there. */
export interface Placed<T> {
  readonly item: T;
  readonly file: number;
  readonly at: readonly [number, number];
}

/**
 * Places one list's elements (see writeFacedata for the rules), keeping the list's order: the
 * file never decreases along the list, and an element without a position of its own in its
 * file takes the position of its neighbour there.
 */
export function place<T extends { readonly loc?: SourceLocation }>(
  items: readonly T[],
  fileOf: (loc: SourceLocation | undefined) => number | undefined,
  fallback: number,
): Placed<T>[] {
  const own = items.map((item) => fileOf(item.loc));
  const first = own.find((f) => f !== undefined) ?? fallback;
  const files: number[] = [];
  const at: (readonly [number, number] | undefined)[] = [];
  items.forEach((item, i) => {
    const before = i > 0 ? files[i - 1]! : first;
    const file = Math.max(own[i] ?? before, before);
    files.push(file);
    at.push(
      own[i] === file ? [item.loc!.line, item.loc!.column] : i > 0 && files[i - 1] === file ? at[i - 1] : undefined,
    );
  });
  // Elements at the start of a file with no position: just before the next one (or at the end).
  for (let i = items.length - 1; i >= 0; i--) {
    at[i] ??= i + 1 < items.length && files[i + 1] === files[i] ? at[i + 1] : [Infinity, 0];
  }
  return items.map((item, i) => ({ item, file: files[i]!, at: at[i]! }));
}

/** Merges lists that are each in order into one: the earliest head first, ties to the earlier list. */
export function merge<T>(lists: readonly (readonly Placed<T>[])[]): Placed<T>[] {
  const heads = lists.map(() => 0);
  const out: Placed<T>[] = [];
  for (;;) {
    let best = -1;
    lists.forEach((list, k) => {
      const head = list[heads[k]!];
      if (head && (best < 0 || before(head, lists[best]![heads[best]!]!))) best = k;
    });
    if (best < 0) return out;
    out.push(lists[best]![heads[best]!++]!);
  }
}

function before(a: Placed<unknown>, b: Placed<unknown>): boolean {
  if (a.file !== b.file) return a.file < b.file;
  return a.at[0] < b.at[0] || (a.at[0] === b.at[0] && a.at[1] < b.at[1]);
}
