// Opening and saving faces: the built-in face (read from facedata/ in index.json order, so it
// keeps its split into files), files from disk (a picker or a drop, several at once, read in
// order, with the overlay images among them), or URLs; errors listed with file, line and column
// as the reader reports them, while the face on screen stays. Saving writes Facedata
// (src/facedata/write.ts) as one file or in the face's original split, with every overlay image
// it names as a file next to it, and a snippet shows the face in a page. The work is kept in
// the browser's storage after every change, so a reload loses nothing.
import {
  compileFace,
  FacedataError,
  type FacedataFile,
  type FacedataProblem,
  type FacedataSource,
  type FaceDefinition,
  type OverlayDef,
  readFacedata,
  writeFacedata,
} from '../../src/index.js';
import { fetchSources, overlaySource } from '../../src/tools.js';
import { explainRefusal } from './explain.js';

export interface Opened {
  readonly definition: FaceDefinition;
  /** The file names it was read from. */
  readonly names: string[];
}

/** What went wrong opening a face: the reader's located problems, or one message. */
export class OpenError extends Error {
  constructor(
    message: string,
    readonly problems: readonly FacedataProblem[] = [],
  ) {
    super(message);
  }
}

const baseName = (url: string): string => url.split(/[?#]/, 1)[0]!.split('/').pop() || url;

function read(sources: readonly FacedataSource[]): Opened {
  let definition: FaceDefinition;
  try {
    definition = readFacedata(sources);
  } catch (e) {
    if (e instanceof FacedataError) throw new OpenError(e.message, e.errors);
    throw new OpenError(e instanceof Error ? e.message : String(e));
  }
  try {
    compileFace(definition); // a face that reads but does not compile is refused here too
  } catch (e) {
    throw new OpenError(
      explainRefusal(e instanceof Error ? e.message : String(e), definition, {
        lead: 'it does not make a face',
        advice: 'Mend that in the file and open it again.',
        would: 'is',
      }).text,
    );
  }
  return {
    definition,
    names: sources.map((s) => (typeof s === 'string' ? 'face.xml' : baseName(s.url ?? 'face.xml'))),
  };
}

/** The built-in face from the server's facedata/ folder, in its files. */
export async function openBuiltin(base = new URL('facedata/', location.href).href): Promise<Opened> {
  const index = await fetch(new URL('index.json', base));
  if (!index.ok) throw new OpenError(`${index.url}: HTTP ${index.status}`);
  const { files } = (await index.json()) as { files: string[] };
  return openUrls(files.map((f) => new URL(f, base).href));
}

/** Image files an overlay may show, by extension: what a picker or a drop may hold beside the Facedata. */
const IMAGE_TYPES: Readonly<Record<string, string>> = {
  svg: 'image/svg+xml',
  png: 'image/png',
  jpg: 'image/jpeg',
  jpeg: 'image/jpeg',
  gif: 'image/gif',
  webp: 'image/webp',
};
const extensionOf = (name: string): string => /\.([a-z0-9]+)$/i.exec(name)?.[1]!.toLowerCase() ?? '';
const isImageFile = (f: File): boolean => f.type.startsWith('image/') || extensionOf(f.name) in IMAGE_TYPES;

/**
 * Files from disk (picker or drop), read in the order given: the Facedata files, and the images
 * their overlays name (as the editor saves them: hair.svg next to the XML), which the face then
 * shows. An overlay whose image is not among the files is looked for at `imageBase` (the folder
 * of the face that was open), so a face saved and opened again without its images keeps its hair.
 */
export async function openFiles(
  files: readonly File[],
  imageBase = new URL('facedata/', location.href).href,
): Promise<Opened> {
  const images = files.filter(isImageFile),
    xml = files.filter((f) => !isImageFile(f));
  if (!xml.length)
    throw new OpenError(
      `${files.map((f) => f.name).join(', ')}: no Facedata among these files; open the face's XML files, with the images it names if you like.`,
    );
  const sources = await Promise.all(xml.map(async (f) => ({ xml: await f.text(), url: f.name })));
  const opened = read(sources);
  const byName = new Map(images.map((f) => [f.name, f]));
  const definition = await mapOverlays(opened.definition, async (o) => {
    const name = baseName(o.url);
    const file =
      byName.get(name) ?? (extensionOf(name) ? undefined : (byName.get(`${name}.svg`) ?? byName.get(`${name}.png`)));
    if (file) return { ...o, url: await readImage(file) };
    return { ...o, baseUrl: new URL(o.baseUrl ?? '', imageBase).href };
  });
  return { ...opened, definition };
}

/** The definition with every overlay mapped: its own and its styles' (the built-in face's hair is a style). */
async function mapOverlays(def: FaceDefinition, map: (o: OverlayDef) => Promise<OverlayDef>): Promise<FaceDefinition> {
  const overlays = await Promise.all(def.overlays.map(map));
  const styles =
    def.styles &&
    (await Promise.all(def.styles.map(async (s) => ({ ...s, overlays: await Promise.all(s.overlays.map(map)) }))));
  return { ...def, overlays, ...(styles && { styles }) };
}

/** An image file as a data: URL, of a type an overlay may show. */
export function readImage(file: File, types: readonly string[] = Object.values(IMAGE_TYPES)): Promise<string> {
  const type = file.type || IMAGE_TYPES[extensionOf(file.name)] || '';
  if (!types.includes(type)) {
    const names = [...new Set(types.map((t) => t.replace(/^image\/|\+xml$/g, '').toUpperCase()))];
    return Promise.reject(
      new Error(
        `${file.name}: an overlay image must be ${names.slice(0, -1).join(', ')}${names.length > 1 ? ' or ' : ''}${names[names.length - 1]}`,
      ),
    );
  }
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(String(reader.result).replace(/^data:[^;,]*/, `data:${type}`));
    reader.onerror = () => reject(reader.error ?? new Error(`${file.name} could not be read`));
    reader.readAsDataURL(file);
  });
}

/** The folder a definition's overlay images are found in, if it has an absolute one. */
export function imageBaseOf(def: FaceDefinition): string | undefined {
  const base = [...def.overlays, ...(def.styles ?? []).flatMap((s) => s.overlays)].find(
    (o) => o.baseUrl && /^[a-z][\w+.-]*:/i.test(o.baseUrl),
  )?.baseUrl;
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
export function facedataFiles(
  definition: FaceDefinition,
  split: 'one' | 'original',
  name = 'face.xml',
): FacedataFile[] {
  return writeFacedata(definition, split === 'one' ? { split, name } : { split });
}

/** The file an overlay's image is saved as: its id, with the extension of its type. */
export function overlayFileName(
  o: OverlayDef,
  type = o.url.startsWith('data:') ? o.url.slice(5, o.url.search(/[;,]/)) : '',
): string {
  const ext =
    Object.entries(IMAGE_TYPES).find(([, t]) => t === type.toLowerCase())?.[0] ??
    (extensionOf(baseName(o.url)) || 'svg');
  return `${o.id}.${ext}`;
}

/** An image file to save next to the Facedata. */
export interface ImageFile {
  readonly name: string;
  readonly blob: Blob;
}

/**
 * The definition as it is saved, with the image files to save next to it: every overlay image
 * the face has (its styles' too: the built-in face's hair is its default hair style), in the
 * definition's order, from a file of its own (a data: URL from "Replace image…" or from opened files,
 * or a relative URL such as the built-in face's hair) is saved as `ID.svg` (or .png …) and the
 * Facedata names that file, so the saved files make the whole face wherever they are put. An
 * image at an absolute http(s) URL stays where it is. `problems`: the images that could not be
 * read, each saying why and what to do; their overlays keep the URL they had.
 */
export async function withImageFiles(
  definition: FaceDefinition,
  fetchImage: typeof fetch = (u) => fetch(u),
): Promise<{ definition: FaceDefinition; images: ImageFile[]; problems: string[] }> {
  const problems: string[] = [];
  // each overlay's image, listed in the definition's order below (the fetches end in any order)
  const found = new Map<OverlayDef, ImageFile>();
  const saved = await mapOverlays(definition, async (o): Promise<OverlayDef> => {
    if (o.url.startsWith('data:')) {
      const name = overlayFileName(o);
      found.set(o, { name, blob: dataUrlBlob(o.url) });
      return { ...o, url: name };
    }
    if (/^[a-z][\w+.-]*:/i.test(o.url)) return o; // absolute: it loads from there
    const source = overlaySource(o.url, o.baseUrl);
    const cannot = (why: string): OverlayDef => {
      problems.push(
        `The image of the overlay "${o.id}" is not saved: ${why}. The saved Facedata still names it as "${o.url}": put that image next to the saved files.`,
      );
      return o;
    };
    if ('error' in source) return cannot(source.error);
    let response: Response | undefined,
      why = '';
    for (const href of [source.href, source.fallback]) {
      if (!href) continue;
      try {
        response = await fetchImage(href);
        if (response.ok) break;
        why = `${href} answered HTTP ${response.status}`;
      } catch (e) {
        why = `${href} could not be read (${e instanceof Error ? e.message : String(e)})`;
      }
      response = undefined;
    }
    if (!response) return cannot(why);
    const blob = await response.blob();
    const type = (response.headers.get('content-type') ?? blob.type).split(';')[0]!.trim();
    const name = overlayFileName({ ...o, url: baseName(response.url || source.href) }, type);
    found.set(o, { name, blob });
    return { ...o, url: name };
  });
  const images = [...definition.overlays, ...(definition.styles ?? []).flatMap((st) => st.overlays)].flatMap(
    (o) => found.get(o) ?? [],
  );
  return images.length ? { definition: saved, images, problems } : { definition, images, problems };
}

function dataUrlBlob(url: string): Blob {
  const comma = url.indexOf(',');
  const head = url.slice(5, comma),
    body = url.slice(comma + 1);
  const type = head.split(';')[0] || 'application/octet-stream';
  if (/;base64$/i.test(head)) return new Blob([Uint8Array.from(atob(body), (c) => c.charCodeAt(0))], { type });
  return new Blob([decodeURIComponent(body)], { type });
}

/** Time between two downloads of one save: Chromium drops the downloads of a burst past ten. */
const DOWNLOAD_GAP_MS = 150;

/** Downloads the files in order, a little apart, so that a face with many images (hair styles) arrives whole. */
export async function downloadAll(files: readonly (FacedataFile | ImageFile)[]): Promise<void> {
  for (const [i, f] of files.entries()) {
    if (i > 0) await new Promise((r) => setTimeout(r, DOWNLOAD_GAP_MS));
    download(f);
  }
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
  const names = files
    .map((f) => f.name)
    .join(' ')
    .replace(/[&"<>]/g, (c) => `&#${c.charCodeAt(0)};`);
  return `<script type="module" src="grimace-face.element.js"></script>\n<grimace-face facedata="${names}"></grimace-face>`;
}

// ------------------------------------------------------------------------ the browser's storage

const KEY = 'grimace-face-editor/v1';
/** Stored work that could not be restored is moved under this prefix (and a time), never overwritten. */
const UNRESTORED = 'grimace-face-editor/v1/unrestored/';

export interface Stored {
  readonly definition: FaceDefinition;
  readonly names: string[];
  readonly dirty: boolean;
}

/** Unrestorable work that could not be moved aside (the storage is full) stays under KEY: not stored over. */
let holding = false;

export function store(value: Stored): string | undefined {
  if (holding)
    return "The work is not kept in the browser's storage: it is full, and holds earlier work that could not be restored. Download that work and forget it (see the message above), or save this face.";
  try {
    localStorage.setItem(KEY, JSON.stringify(value));
    return undefined;
  } catch (e) {
    return `The work could not be kept in the browser's storage: ${e instanceof Error ? e.message : String(e)}`;
  }
}

/** Stored work that could not be restored: its text as it was kept, and why. */
export interface Unrestored {
  readonly key: string;
  readonly text: string;
  /** When it was set aside (ISO). */
  readonly at: string;
  readonly reason?: string;
}

/**
 * The stored work, if there is some that still makes a face. Work that does not (cut off, or
 * no longer compiling) is moved aside, as it was, so that the next edit does not overwrite it,
 * and returned in `unrestored` with every other such work kept before, to be offered for download.
 */
export function restore(): { stored?: Stored; unrestored: Unrestored[] } {
  let text: string | null = null;
  try {
    text = localStorage.getItem(KEY);
  } catch {
    return { unrestored: [] }; // storage unavailable: nothing kept
  }
  let stored: Stored | undefined;
  if (text) {
    let reason: string | undefined;
    try {
      const value = JSON.parse(text) as Stored;
      if (!value || typeof value !== 'object' || !value.definition) reason = 'it is not a face the editor kept';
      else {
        try {
          compileFace(value.definition);
          stored = value;
        } catch (e) {
          reason = explainRefusal(e instanceof Error ? e.message : String(e), value.definition, {
            lead: 'it no longer makes a face',
            advice: '',
            would: 'is',
          }).text.replace(/\.$/, '');
        }
      }
    } catch {
      reason = "it is cut off or damaged: it does not read as the editor's work";
    }
    if (!stored) setAside(text, reason!);
  }
  return { ...(stored && { stored }), unrestored: unrestored() };
}

function setAside(text: string, reason: string): void {
  try {
    const at = new Date().toISOString();
    localStorage.setItem(UNRESTORED + at, JSON.stringify({ text, reason }));
    localStorage.removeItem(KEY);
  } catch {
    holding = true; // the storage is full: the work stays under its own key, and is not stored over
  }
}

/** The work set aside so far, oldest first. */
export function unrestored(): Unrestored[] {
  const out: Unrestored[] = [];
  try {
    for (let i = 0; i < localStorage.length; i++) {
      const key = localStorage.key(i);
      if (!key?.startsWith(UNRESTORED)) continue;
      const { text, reason } = JSON.parse(localStorage.getItem(key) ?? '{}') as { text?: string; reason?: string };
      out.push({ key, text: text ?? '', at: key.slice(UNRESTORED.length), ...(reason && { reason }) });
    }
  } catch {
    /* storage unavailable */
  }
  return out.sort((a, b) => a.at.localeCompare(b.at));
}

/** Forgets work set aside (after it was downloaded, or when the person says so). */
export function forgetUnrestored(keys: readonly string[]): void {
  try {
    for (const k of keys) localStorage.removeItem(k);
  } catch {
    /* storage unavailable */
  }
}

export function forget(): void {
  try {
    localStorage.removeItem(KEY);
  } catch {
    /* storage unavailable: nothing kept */
  }
}
