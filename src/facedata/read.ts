// Facedata XML files to one FaceDefinition: every element checked, every ref resolved,
// every default filled in, and every problem collected before anything is thrown.
//
// The XML scanner (xml.ts) gives each file's element tree; the readers in read/ turn its parts
// into definitions on one ReadContext: muscles, features, channels (emotions, actions,
// visemes, expressions), overlays; the references between them are checked once every file is read.

import { clip, FacedataError, type FacedataProblem } from './errors.js';
import { own, type FACEDATA_PARTS } from './schema.js';
import type { FaceDefinition } from './types.js';
import { parseXml, type XmlElement } from './xml.js';
import { readAction, readEmotion, readExpression, readViseme, resolveExpression } from './read/channels.js';
import { ReadContext } from './read/context.js';
import { readFeature } from './read/features.js';
import { readMuscleGroup } from './read/muscles.js';
import { readOverlay, readUnderlays } from './read/overlays.js';
import { checkPendingRefs } from './read/refs.js';
import { checkMoves, readMorph, readStyle } from './read/identity.js';

/**
 * A Facedata file to read: its XML, or `{ xml, url }`, where `url` names it in errors and resolves its overlays'
 * relative URLs.
 */
export type FacedataSource = string | { readonly xml: string; readonly url?: string };

/**
 * Reads Facedata files, in order, as one face. IDs are global across the files; a point's
 * `ref` names a point defined before it (possibly in an earlier file); muscles may be named
 * before or after they are defined. Throws a FacedataError listing the problems (the first
 * MAX_PROBLEMS of them, with the total), or a TypeError when `sources` is not an array of XML
 * strings and { xml, url? } objects.
 */
export function readFacedata(sources: readonly FacedataSource[]): FaceDefinition {
  const r = new ReadContext();
  const files = checkSources(sources).map(({ xml, url }, i) => {
    const file = url ?? `#${i + 1}`;
    r.url = url;
    const root = parseXml(xml, file, r.problems);
    if (root) for (const el of r.check(root)) own(TOP_LEVEL, el.name)?.(r, el);
    else r.incomplete = true;
    return file;
  });
  return finish(r, files);
}

const SOURCE_FORMS = 'an XML string or an object { xml: string, url?: string }';

/** The sources as { xml, url }; a TypeError naming the first that is neither form. */
function checkSources(sources: unknown): { xml: string; url: string | undefined }[] {
  if (!Array.isArray(sources)) {
    throw new TypeError(`Facedata sources must be an array, each item ${SOURCE_FORMS}; got ${describe(sources)}`);
  }
  const files: { xml: string; url: string | undefined }[] = [];
  // A for loop, not forEach: a hole in the array is a missing source, not one to skip.
  for (let i = 0; i < sources.length; i++) {
    const source: unknown = sources[i];
    if (typeof source === 'string') {
      files.push({ xml: source, url: undefined });
      continue;
    }
    const bytes = source instanceof Uint8Array || source instanceof ArrayBuffer;
    if (typeof source !== 'object' || source === null || bytes || Array.isArray(source)) {
      throw new TypeError(
        `Facedata source ${i} (sources[${i}]) must be ${SOURCE_FORMS}; got ${describe(source)}${bytes ? ' (decode it first, e.g. new TextDecoder().decode(bytes))' : ''}`,
      );
    }
    const { xml, url } = source as { xml?: unknown; url?: unknown };
    if (typeof xml !== 'string') {
      throw new TypeError(`Facedata source ${i} (sources[${i}]) must be ${SOURCE_FORMS}; its xml is ${describe(xml)}`);
    }
    if (url !== undefined && typeof url !== 'string') {
      throw new TypeError(
        `Facedata source ${i} (sources[${i}]) has a url that is ${describe(url)}; a url is a string, or left out`,
      );
    }
    files.push({ xml, url });
  }
  return files;
}

/** What a wrong argument is, for a TypeError: its type, never its (possibly huge) content. */
function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (value instanceof Uint8Array) return `a ${value.constructor.name} of bytes`;
  if (value instanceof ArrayBuffer) return 'an ArrayBuffer';
  if (typeof value === 'object')
    return `an object${value.constructor && value.constructor !== Object ? ` (${clip(String(value.constructor.name), 30)})` : ''}`;
  // number, string, boolean, bigint, symbol, function
  return typeof value === 'undefined' ? 'undefined' : `a ${typeof value}`;
}

/** What reads each part of a face, and where it goes: one entry per element the schema allows in <facedata>. */
const TOP_LEVEL: { readonly [part in keyof typeof FACEDATA_PARTS]: (r: ReadContext, el: XmlElement) => void } = {
  musclegroup: (r, el) => r.muscleGroups.push(readMuscleGroup(r, el)),
  feature: (r, el) => r.features.push(readFeature(r, el)),
  emotion: (r, el) => r.emotions.push(readEmotion(r, el)),
  action: (r, el) => r.actions.push(readAction(r, el)),
  viseme: (r, el) => r.visemes.push(readViseme(r, el)),
  expression: (r, el) => r.expressions.push(readExpression(r, el)),
  overlay: (r, el) => r.overlays.push(readOverlay(r, el)),
  underlays: (r, el) => {
    for (const group of readUnderlays(r, el)) r.underlays.push(group); // not push(...): a hostile file may hold 50,000
  },
  morph: (r, el) => r.morphs.push(readMorph(r, el)),
  style: (r, el) => r.styles.push(readStyle(r, el)),
};

/** The face read, or a FacedataError with its problems in file order (`files` in reading order). */
function finish(r: ReadContext, files: string[]): FaceDefinition {
  if (!r.incomplete) {
    checkPendingRefs(r);
    checkMoves(r);
  }
  const expressions = r.expressions.map((e) => resolveExpression(r, e));
  if (r.problems.total > 0) {
    const fileOrder = new Map(files.map((file, i) => [file, i + 1]));
    const order = (p: FacedataProblem): number => fileOrder.get(p.file) ?? 0;
    const sorted = [...r.problems.kept].sort((a, b) => order(a) - order(b) || a.line - b.line || a.column - b.column);
    throw new FacedataError(sorted, r.problems.total);
  }
  return {
    muscleGroups: r.muscleGroups,
    features: r.features,
    emotions: r.emotions,
    actions: r.actions,
    visemes: r.visemes,
    expressions,
    overlays: r.overlays,
    underlays: r.underlays,
    ...(r.morphs.length > 0 && { morphs: r.morphs }),
    ...(r.styles.length > 0 && { styles: r.styles }),
    files,
  };
}
