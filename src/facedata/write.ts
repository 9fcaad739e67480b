// FaceDefinition to Facedata XML: the reader's inverse. What readFacedata(writeFacedata(d))
// gives back equals d (source locations aside) and compiles to the same face.
//
// Three steps, each a small pure function: place every element in a file and an order (from
// the locations the reader recorded), build an element tree in that order (a shared node
// gets its id where it first appears and a ref after), and print the tree.
import type { FaceDefinition } from './types.js';
import { placeTopLevel, underlayRuns } from './write/elements.js';
import { NodeWriter, nodeNames } from './write/node-ids.js';
import { fileList, topLevelLocations } from './write/order.js';
import { print } from './write/print.js';
import { FN, type XmlNode } from './write/tree.js';

/** Options of `writeFacedata`. */
export interface WriteOptions {
  /**
   * `'one'` (the default): the whole face in one file. `'original'`: one file per file the face
   * was read from (`definition.files`, in order), each element in the file its `loc.file` names.
   */
  readonly split?: 'one' | 'original';
  /** The file's name when the face is written as one file (default `'facedata.xml'`). */
  readonly name?: string;
}

/** One written file: a name to save it under and its XML text. */
export interface FacedataFile {
  readonly name: string;
  readonly xml: string;
}

/**
 * Writes a face definition (readFacedata's result, or `face.definition`) as Facedata files.
 *
 * The output is valid against dtd/facedata.dtd (but for ids two kinds of element share: the
 * reader allows that, while XML IDs are one namespace per file), indented by two spaces and
 * stable (the same definition gives the same bytes). Numbers are the shortest decimals that read back as the
 * value rounded to 15 significant digits: every number a file can give (up to 15 digits) reads
 * back exactly, and arithmetic noise (0.1 + 0.2) is dropped. Attributes the reader would fill
 * in with a default are written out; labels, `side`, `nodenum` and the overlay extensions only
 * when the definition has them.
 *
 * With `split: 'original'`, an element goes to the file its location names. One without a
 * location in one of `definition.files` goes to the file of the element before it in its list
 * (the next one's, when none is before it; the last file, when no element of the list has a
 * location), and no element goes to an earlier file than the one before it, so the files read
 * in order give every list in its order. When no element at all has a location in one of the
 * files (the built-in face's `getDefaultFace().definition`, or one built in code), there is
 * nothing to split by and the face is written as one file. Names are the last part of each
 * file's URL (`facedata-N.xml` for a source given as a string).
 *
 * Throws a TypeError when a number is not finite or beyond the reader's ±1e6, a colour is not
 * one, a text holds a character XML cannot carry, or a shared node has two positions.
 */
export function writeFacedata(definition: FaceDefinition, options: WriteOptions = {}): FacedataFile[] {
  checkDefinitionArgument(definition);
  if (typeof options !== 'object' || options === null)
    throw new TypeError(
      `${FN}: options must be an object like { split: 'original' }; got ${options === null ? 'null' : typeof options}`,
    );
  const { split = 'one', name = 'facedata.xml' } = options;
  if (split !== 'one' && split !== 'original')
    throw new TypeError(`${FN}: options.split must be 'one' or 'original'; got ${String(split)}`);
  if (typeof name !== 'string' || name === '') throw new TypeError(`${FN}: options.name must be a non-empty string`);
  const files = fileList(definition);
  const placed = placeTopLevel(definition, files);
  const nodes = new NodeWriter(nodeNames(definition));
  const roots = files.map(() => [] as XmlNode[]);
  // Built in output order: the node writer gives a shared node its id where it first appears.
  for (const run of underlayRuns(placed)) roots[run.file]!.push(run.build(nodes));
  // Without a single location in one of its files there is nothing to split by.
  const located = topLevelLocations(definition).some((loc) => loc?.file && definition.files.includes(loc.file));
  if (split === 'one' || !located) return [{ name, xml: print(roots.flat()) }];
  return roots.map((children, i) => ({ name: files[i]!.name, xml: print(children) }));
}

/** The shape writeFacedata reads; what readFacedata returns has it. A Face is named as the easy mistake it is. */
function checkDefinitionArgument(definition: unknown): asserts definition is FaceDefinition {
  const d = definition as Partial<Record<string, unknown>> | null;
  if (typeof d !== 'object' || d === null)
    throw new TypeError(
      `${FN}: definition must be a FaceDefinition (from readFacedata, or a face's face.definition); got ${d === null ? 'null' : typeof d}`,
    );
  if ('definition' in d && typeof d.definition === 'object')
    throw new TypeError(`${FN}: definition must be a FaceDefinition; got a compiled Face: pass face.definition`);
  for (const key of [
    'files',
    'muscleGroups',
    'features',
    'emotions',
    'actions',
    'expressions',
    'overlays',
    'underlays',
  ]) {
    if (!Array.isArray(d[key]))
      throw new TypeError(`${FN}: definition must be a FaceDefinition (from readFacedata); its ${key} is not a list`);
  }
  for (const key of ['visemes', 'morphs', 'styles']) {
    if (d[key] !== undefined && !Array.isArray(d[key]))
      throw new TypeError(`${FN}: definition must be a FaceDefinition (from readFacedata); its ${key} is not a list`);
  }
}
