// The editor's state: ONE editable face definition with its undo history, plus what is not
// part of the face (the selection, the preview's emotion set, the identity the identity panel
// shows, view options). Every view renders
// from it: a change notifies the views, which each redraw what they show from the definition.
// An edit that would not compile is refused with its message, so the history only holds faces
// that draw. Pure (no DOM): the Node tests drive it directly.
import { compileFace, type FaceDefinition } from '../../src/index.js';
import type { CompiledFace } from '../../src/tools.js';
import { History } from './history.js';
import { explainRefusal } from './explain.js';
import type { Selection } from './selection.js';
import { channelDefs, overlayPaths } from './edits.js';
import { fitIdentity, type Identity } from './identity.js';

export type { Selection } from './selection.js';

export type ChangeKind = 'face' | 'selection' | 'preview' | 'identity' | 'view';
export type Listener = (kinds: ReadonlySet<ChangeKind>) => void;

export interface EditResult {
  readonly ok: boolean;
  /** Why an edit was refused (the face did not compile), in a person's words. */
  readonly error?: string;
  /** What the refusal is about, to select it. */
  readonly where?: Selection;
}

export class EditorState {
  readonly history: History<FaceDefinition>;
  #face: CompiledFace;
  #selection: Selection | undefined;
  #preview: Record<string, number> = {};
  #identity: Identity = {};
  /** The file names the face was read from (the split the writer can keep). */
  names: readonly string[];
  /** The definition as last saved or opened: the work is unsaved while the present differs. */
  #saved: FaceDefinition | undefined;
  debug = true;
  #listeners = new Set<Listener>();
  #pending = new Set<ChangeKind>();
  #batch = 0;

  /** `dirty`: the definition holds work not saved yet (restored from the browser's storage). */
  constructor(
    definition: FaceDefinition,
    names: readonly string[] = definition.files,
    { dirty = false }: { dirty?: boolean } = {},
  ) {
    this.#face = compileFace(definition);
    this.history = new History(definition);
    this.names = names;
    this.#saved = dirty ? undefined : definition;
  }

  get definition(): FaceDefinition {
    return this.history.present;
  }

  /** The definition compiled (compiled once per change). */
  get face(): CompiledFace {
    return this.#face;
  }

  get selection(): Selection | undefined {
    return this.#selection;
  }

  get preview(): Readonly<Record<string, number>> {
    return this.#preview;
  }

  /** Who the identity panel shows (morph values, styles, colours), fitted to the face: not part of the face until saved as one. */
  get identity(): Identity {
    return this.#identity;
  }

  get dirty(): boolean {
    return this.definition !== this.#saved;
  }

  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  /**
   * Applies an edit. `mergeKey`: consecutive edits with the same key (until seal()) are one
   * undo step. Refused, with the message, when the result does not compile.
   */
  edit(label: string, change: (def: FaceDefinition) => FaceDefinition, mergeKey?: string): EditResult {
    const next = change(this.definition);
    if (next === this.definition) return { ok: true };
    let face: CompiledFace;
    try {
      face = compileFace(next);
    } catch (e) {
      const { text, where } = explainRefusal(e instanceof Error ? e.message : String(e), next);
      return { ok: false, error: text, ...(where && { where }) };
    }
    this.#face = face;
    this.history.commit(next, label, mergeKey);
    this.#keepSelection();
    this.#notify('face');
    return { ok: true };
  }

  seal(): void {
    this.history.seal();
  }

  undo(): boolean {
    return this.#move(() => this.history.undo());
  }

  redo(): boolean {
    return this.#move(() => this.history.redo());
  }

  #move(step: () => boolean): boolean {
    if (!step()) return false;
    this.#face = compileFace(this.definition);
    this.#keepSelection();
    this.#notify('face');
    return true;
  }

  /** Opens another face: the history starts over. */
  open(definition: FaceDefinition, names: readonly string[] = definition.files): void {
    const face = compileFace(definition);
    this.#face = face;
    this.history.reset(definition);
    this.names = names;
    this.#saved = definition;
    this.#selection = undefined;
    this.#preview = {};
    this.#identity = {};
    this.#notify('face', 'selection', 'preview', 'identity');
  }

  /** The present is saved (downloaded): no longer unsaved. */
  markSaved(): void {
    this.#saved = this.definition;
    this.#notify('view');
  }

  select(selection: Selection | undefined): void {
    this.#selection = selection;
    this.#notify('selection');
  }

  setPreview(set: Record<string, number>): void {
    this.#preview = Object.fromEntries(
      Object.entries(set).filter(([k, v]) => v > 0 && this.#face.channelIndex.has(k.replace(/\.(left|right)$/, ''))),
    );
    this.#notify('preview');
  }

  /** The identity to show; what the face lacks is dropped, values are clamped to their morphs' ranges. */
  setIdentity(identity: Identity): void {
    this.#identity = fitIdentity(this.definition, identity);
    this.#notify('identity');
  }

  setDebug(on: boolean): void {
    this.debug = on;
    this.#notify('view');
  }

  /** Runs `fn` with the notifications held back, then sends them once. */
  batch(fn: () => void): void {
    this.#batch++;
    try {
      fn();
    } finally {
      if (--this.#batch === 0) this.#flush();
    }
  }

  #notify(...kinds: ChangeKind[]): void {
    for (const k of kinds) this.#pending.add(k);
    if (this.#batch === 0) this.#flush();
  }

  #flush(): void {
    if (this.#pending.size === 0) return;
    const kinds = new Set(this.#pending);
    this.#pending.clear();
    for (const l of this.#listeners) l(kinds);
  }

  /** Drops a selection that the present definition no longer has, and preview names it lacks. */
  #keepSelection(): void {
    const s = this.#selection;
    if (s && !selectionExists(this.definition, s)) {
      this.#selection = undefined;
      this.#pending.add('selection');
    }
    const preview = Object.fromEntries(
      Object.entries(this.#preview).filter(([k]) => this.#face.channelIndex.has(k.replace(/\.(left|right)$/, ''))),
    );
    if (Object.keys(preview).length !== Object.keys(this.#preview).length) {
      this.#preview = preview;
      this.#pending.add('preview');
    }
    const identity = fitIdentity(this.definition, this.#identity);
    if (JSON.stringify(identity) !== JSON.stringify(this.#identity)) {
      this.#identity = identity;
      this.#pending.add('identity');
    }
  }
}

/** Whether the definition still has what the selection names. */
export function selectionExists(def: FaceDefinition, s: Selection): boolean {
  const muscles = def.muscleGroups.flatMap((g) => g.muscles);
  switch (s.kind) {
    case 'node':
      return def.features.some((f) => f.segments.some((seg) => seg.spline.points.some((p) => p.node === s.key)));
    case 'musclePoint':
      return muscles.some((m) => m.id === s.muscle && m.spline.points.length > s.point);
    case 'feature':
      return s.feature < def.features.length;
    case 'segment':
      return def.features.some((f) => f.segments.some((seg) => seg.id === s.id));
    case 'group':
      return def.muscleGroups.some((g) => g.id === s.group);
    case 'muscle':
      return muscles.some((m) => m.id === s.muscle);
    case 'channel':
      return s.index < channelDefs(def, s.channel).length;
    case 'influence':
      return (
        s.index < channelDefs(def, s.channel).length &&
        channelDefs(def, s.channel)[s.index]!.influences.some((i) => i.muscle === s.muscle && i.side === s.side)
      );
    case 'expression':
      return s.index < def.expressions.length;
    case 'overlay':
      return s.index < overlayPaths(def).length;
  }
}
