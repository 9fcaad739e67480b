// Opening and saving faces: the built-in face (read from facedata/ in index.json order, so it
// keeps its split into files), files from disk (a picker or a drop, several at once, read in
// order), or URLs; errors listed with file, line and column as the reader reports them, while
// the face on screen stays. Saving writes Facedata (src/facedata/write.ts) as one file or in
// the face's original split, and a snippet shows the face in a page. The work is kept in the
// browser's storage after every change, so a reload loses nothing.
import type { FaceDefinition, OverlayDef } from '../../src/facedata/types.js';
import { FacedataError, readFacedata, type FacedataProblem, type FacedataSource } from '../../src/index.js';
import { writeFacedata, type FacedataFile } from '../../src/facedata/write.js';
import { fetchSources } from '../../src/facedata/load.js';
import { compileFace } from '../../src/core/compile.js';

export interface Opened {
  readonly definition: FaceDefinition;
  /** The file names it was read from. */
  readonly names: string[];
}

/** What went wrong opening a face: the reader's located problems, or one message. */
export class OpenError extends Error {
  constructor(message: string, readonly problems: readonly FacedataProblem[] = []) {
    super(message);
  }
}

const baseName = (url: string): string => url.split(/[?#]/, 1)[0]!.split('/').pop() || url;

function read(sources: readonly FacedataSource[]): Opened {
  let definition: FaceDefinition;
  try {
    definition = readFacedata(sources);
    compileFace(definition); // a face that reads but does not compile is refused here too
  } catch (e) {
    if (e instanceof FacedataError) throw new OpenError(e.message, e.errors);
    throw new OpenError(e instanceof Error ? e.message : String(e));
  }
  return { definition, names: sources.map((s) => (typeof s === 'string' ? 'face.xml' : baseName(s.url ?? 'face.xml'))) };
}

/** The built-in face from the server's facedata/ folder, in its files. */
export async function openBuiltin(base = new URL('facedata/', location.href).href): Promise<Opened> {
  const index = await fetch(new URL('index.json', base));
  if (!index.ok) throw new OpenError(`${index.url}: HTTP ${index.status}`);
  const { files } = (await index.json()) as { files: string[] };
  return openUrls(files.map((f) => new URL(f, base).href));
}

/**
 * Files from disk (picker or drop), read in the order given. A file from disk has no URL for
 * its overlays' images to be found next to: they are looked for at `imageBase` (the folder of
 * the face that was open), so a face saved and opened again keeps its hair.
 */
export async function openFiles(files: readonly File[], imageBase = new URL('facedata/', location.href).href): Promise<Opened> {
  const sources = await Promise.all(files.map(async (f) => ({ xml: await f.text(), url: f.name })));
  const opened = read(sources);
  const overlays = opened.definition.overlays.map((o) => ({ ...o, baseUrl: new URL(o.baseUrl ?? '', imageBase).href }));
  return { ...opened, definition: { ...opened.definition, overlays } };
}

/** The folder a definition's overlay images are found in, if it has an absolute one. */
export function imageBaseOf(def: FaceDefinition): string | undefined {
  const base = def.overlays.find((o) => o.baseUrl && /^[a-z][\w+.-]*:/i.test(o.baseUrl))?.baseUrl;
  return base ? new URL('.', base).href : undefined;
}

/** URLs, fetched and read in order. */
export async function openUrls(urls: readonly string[]): Promise<Opened> {
  let sources: FacedataSource[];
  try {
    sources = await fetchSources(urls, { urlPrefix: location.href });
  } catch (e) {
    if (e instanceof FacedataError) throw new OpenError(e.message, e.errors);
    throw new OpenError(e instanceof Error ? e.message : String(e));
  }
  return read(sources);
}

/** The face as Facedata files: one file, or the split it was read from. */
export function facedataFiles(definition: FaceDefinition, split: 'one' | 'original', name = 'face.xml'): FacedataFile[] {
  return writeFacedata(definition, split === 'one' ? { split, name } : { split });
}

/** The file an overlay's image from disk (a data: URL) is saved as: its id, with the type's extension. */
export function overlayFileName(o: OverlayDef): string {
  return `${o.id}.${o.url.startsWith('data:image/png') ? 'png' : 'svg'}`;
}

/** An image file to save next to the Facedata. */
export interface ImageFile {
  readonly name: string;
  readonly blob: Blob;
}

/**
 * The definition as it is saved: every overlay whose image came from disk (a data: URL, see
 * "Replace image…" in the inspector) names a file instead, and that file is returned to be
 * saved next to the Facedata, so the saved face loads its images like the built-in one.
 */
export function withImageFiles(definition: FaceDefinition): { definition: FaceDefinition; images: ImageFile[] } {
  const images: ImageFile[] = [];
  const overlays = definition.overlays.map((o) => {
    if (!o.url.startsWith('data:')) return o;
    const name = overlayFileName(o);
    images.push({ name, blob: dataUrlBlob(o.url) });
    return { ...o, url: name };
  });
  return images.length ? { definition: { ...definition, overlays }, images } : { definition, images };
}

function dataUrlBlob(url: string): Blob {
  const comma = url.indexOf(',');
  const head = url.slice(5, comma), body = url.slice(comma + 1);
  const type = head.split(';')[0] || 'application/octet-stream';
  if (/;base64$/i.test(head)) return new Blob([Uint8Array.from(atob(body), (c) => c.charCodeAt(0))], { type });
  return new Blob([decodeURIComponent(body)], { type });
}

export function download(file: FacedataFile | ImageFile): void {
  const url = URL.createObjectURL('blob' in file ? file.blob : new Blob([file.xml], { type: 'application/xml' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = file.name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** HTML that shows the face from its saved files (served next to the page). */
export function snippet(files: readonly FacedataFile[]): string {
  const names = files.map((f) => f.name).join(' ').replace(/[&"<>]/g, (c) => `&#${c.charCodeAt(0)};`);
  return `<script type="module" src="grimace-face.element.js"></script>\n<grimace-face facedata="${names}"></grimace-face>`;
}

// ------------------------------------------------------------------------ the browser's storage

const KEY = 'grimace-face-editor/v1';

export interface Stored {
  readonly definition: FaceDefinition;
  readonly names: string[];
  readonly dirty: boolean;
}

export function store(value: Stored): string | undefined {
  try {
    localStorage.setItem(KEY, JSON.stringify(value));
    return undefined;
  } catch (e) {
    return `The work could not be kept in the browser's storage: ${e instanceof Error ? e.message : String(e)}`;
  }
}

/** The stored work, if there is some that still compiles. */
export function restore(): Stored | undefined {
  try {
    const text = localStorage.getItem(KEY);
    if (!text) return undefined;
    const value = JSON.parse(text) as Stored;
    compileFace(value.definition);
    return value;
  } catch {
    return undefined;
  }
}

export function forget(): void {
  try {
    localStorage.removeItem(KEY);
  } catch { /* storage unavailable: nothing kept */ }
}
