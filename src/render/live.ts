// The live renderer: builds the scene's elements once in an <svg>, then per frame writes only
// the dynamic attributes (`d`, `opacity`, `display`, `transform`) whose text changed since the
// last write. Same scene and path code as the string renderer, so for one frame both give the
// same path data.
//
// The debug drawing (scene-debug.ts) is added when it is available: at once where it was
// provided (the full module does so), otherwise it is loaded on demand, when debug is switched
// on or the face has a muscle group with visible="true", and drawn once it has loaded.
import type { Face, Frame } from '../core/types.js';
import type { FaceView } from './view.js';
import { type Dyn, type SceneElement, createDynValues } from './svg-element.js';
import { type SceneOptions, buildScene, evaluateDyn, viewBoxOf } from './svg-scene.js';
import type { Attr } from './color.js';
import { SMALL_FACE } from './plan.js';

type DebugDrawing = Pick<typeof import('./scene-debug.js'), 'debugElement' | 'evaluateDebugDyn'>;
let debugDrawing: DebugDrawing | undefined;

/** Makes the debug drawing available without loading it (every renderer then builds it at once). */
export function provideDebugDrawing(drawing: DebugDrawing): void {
  debugDrawing = drawing;
}

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

const SVG_NS = 'http://www.w3.org/2000/svg';

export interface LiveRendererOptions extends SceneOptions {
  /** Draw every muscle, its tension and the feature nodes (toggle later with setDebug). */
  readonly debug?: boolean;
}

/**
 * The SVG view of a face: update() writes only the attributes whose value changed; setDebug
 * shows or hides the debug drawing (muscle groups with visible="true" always show); destroy()
 * removes the renderer's elements and listeners from the <svg> (the <svg> stays); bounds are
 * the viewBox it sets when the <svg> has none.
 */
export interface LiveRenderer extends FaceView {
  readonly element: SVGSVGElement;
  /** The <g class="grimace-face"> holding everything the renderer drew. */
  readonly root: SVGGElement;
}

export interface SvgViewOptions {
  /** Draw every muscle, its tension and the feature nodes (toggle later with setDebug). */
  readonly debug?: boolean;
  /** Prefix of the view's ids (clip paths, filters): unique in the page. */
  readonly idPrefix?: string;
}

/** The face in a new <svg> of its own (not yet in the page), themed by the page's CSS. */
export function createSvgView(doc: Document, face: Face, options: SvgViewOptions = {}): LiveRenderer {
  return createLiveRenderer(doc.createElementNS(SVG_NS, 'svg') as SVGSVGElement, face, options, true);
}

interface Entry {
  /** Null for a lazy element not drawn yet: created after `anchor` when first visible. */
  el: Element | null;
  readonly scene: SceneElement;
  readonly anchor: Element | null;
  readonly dyn: Dyn;
  /** evaluateDyn, or the debug drawing's evaluateDebugDyn. */
  readonly evaluate: typeof evaluateDyn;
  /** Inside a debug-only subtree: not computed while debug is off. */
  readonly debugOnly: boolean;
  done: boolean;
  /**
   * The nodes the entry's geometry is made of (a segment's, or a feature outline's), and the
   * frame values it was last drawn from: the opacities or the fill offset, whether the frame
   * was symmetric, then x, y of each node (and of its mirror half, in a mirrored feature, unless
   * the frame was symmetric). When none changed, the entry is skipped without building its path
   * string.
   */
  readonly nodes: Int32Array | null;
  readonly mirrored: boolean;
  readonly last: Float64Array | null;
  d: string | null;
  /** A segment's paint for the size shown (plan-size.ts), when not its own. */
  paint?: Attr[];
  opacity: string | null;
  transform: string | null;
  hidden: boolean;
}

/**
 * Draws `face` into `svg` (appending one <g class="grimace-face">). Colours default to 'css'
 * mode, so `--grimace-<theme>` custom properties on the page theme the face. Sets the viewBox
 * to faceBounds(face) only if the <svg> has none. Nothing is drawn until the first update.
 */
export function createLiveRenderer(
  svg: SVGSVGElement,
  face: Face,
  options: LiveRendererOptions = {},
  sized = false,
): LiveRenderer {
  const scene = buildScene(face, { ...options, colorMode: options.colorMode ?? 'css' });
  const doc = svg.ownerDocument;
  const root = doc.createElementNS(SVG_NS, 'g') as SVGGElement;
  root.setAttribute('class', 'grimace-face');
  const entries: Entry[] = [];
  const debugEls: Element[] = [];
  const cleanups: (() => void)[] = [];
  let debug = !!options.debug;
  let lastFrame: Frame | undefined;

  /** A scene element's DOM element, with its static attributes. */
  const create = (e: SceneElement): Element => {
    const el = doc.createElementNS(SVG_NS, e.tag);
    for (const [k, v] of e.attrs) el.setAttribute(k, v);
    return el;
  };
  /**
   * An entry for a scene element with a dyn: drawn into `el`, or (lazy, el null) created after `anchor` when first
   * visible.
   */
  const addEntry = (
    e: SceneElement,
    dyn: Dyn,
    el: Element | null,
    anchor: Element | null,
    evaluate: typeof evaluateDyn,
    debugOnly: boolean,
  ): void => {
    const nodes = inputNodes(face, dyn);
    const mirrored = isMirrored(face, dyn);
    entries.push({
      el,
      scene: e,
      anchor,
      dyn,
      evaluate,
      debugOnly,
      done: false,
      nodes,
      mirrored,
      last: nodes && new Float64Array(3 + (mirrored ? 4 : 2) * nodes.length),
      d: null,
      opacity: null,
      transform: null,
      hidden: el === null,
    });
  };
  let previous: Element | null = null;
  const build = (e: SceneElement, parent: Element, inDebug: boolean, evaluate: typeof evaluateDyn): void => {
    if (e.lazy && e.dyn) {
      addEntry(e, e.dyn, null, previous, evaluate, inDebug);
      return;
    }
    const el = create(e);
    previous = el;
    const debugOnly = inDebug || !!e.debugOnly;
    if (e.debugOnly) {
      debugEls.push(el);
      if (!debug) el.setAttribute('display', 'none');
    }
    const fallback = e.source?.fallback;
    if (fallback !== undefined) {
      // An overlay URL without extension: .svg first, once more as .png if that fails.
      const onError = (): void => {
        el.removeEventListener('error', onError);
        el.setAttribute('href', fallback);
      };
      el.addEventListener('error', onError);
      cleanups.push(() => el.removeEventListener('error', onError));
    }
    if (e.dyn) addEntry(e, e.dyn, el, null, evaluate, debugOnly);
    for (const c of e.children) build(c, el, debugOnly, evaluate);
    parent.appendChild(el);
  };
  for (const e of scene.elements) build(e, root, false, evaluateDyn);
  if (!svg.hasAttribute('viewBox')) {
    const b = scene.bounds;
    svg.setAttribute('viewBox', viewBoxOf(b));
  }
  svg.appendChild(root);

  const values = createDynValues();
  const write = (en: Entry, frame: Frame): void => {
    en.evaluate(face, frame, en.dyn, values);
    en.done = true;
    if (!values.visible) {
      if (!en.hidden) {
        en.el!.setAttribute('display', 'none');
        en.hidden = true;
      }
      return;
    }
    if (!en.el) {
      en.el = create(en.scene);
      if (en.paint) repaint(en.el, en.paint);
      en.anchor!.after(en.el);
      en.hidden = false;
    }
    const el = en.el;
    if (en.hidden) {
      el.removeAttribute('display');
      en.hidden = false;
    }
    if (values.d !== en.d) put(el, 'd', (en.d = values.d));
    if (values.opacity !== en.opacity) put(el, 'opacity', (en.opacity = values.opacity));
    if (values.transform !== en.transform) put(el, 'transform', (en.transform = values.transform));
  };

  let destroyed = false;
  let debugBuilt = false;
  const addDebug = (drawing: DebugDrawing): void => {
    if (debugBuilt || destroyed) return;
    debugBuilt = true;
    build(drawing.debugElement(scene), root, false, drawing.evaluateDebugDyn);
    if (lastFrame) renderer.update(lastFrame);
  };
  /**
   * Builds the debug drawing now if it is at hand; with `load`, loads it first if need be (a failed load is tried again
   * next time).
   */
  const wantDebug = (load: boolean): void => {
    const warn = options.onWarning ?? console.warn;
    if (debugBuilt) return;
    if (debugDrawing) addDebug(debugDrawing);
    else if (load) {
      import('./scene-debug.js')
        .then(
          (m) => addDebug((debugDrawing = m)),
          (e: unknown) => warn(`debug drawing: could not be loaded (${message(e)})`),
        )
        .catch((e: unknown) => warn(`debug drawing: ${message(e)}`));
    }
  };
  // A view of its own (createSvgView) draws its lines for the size it is shown at: the rule
  // (plan-size.ts) loads when the view is first shown small, and is asked again on each resize.
  const View = sized ? doc.defaultView?.ResizeObserver : undefined;
  // Observed only while in the page: a face taken out lets go (connected and update observe it again).
  let watch = (): void => {};
  if (View) {
    let painted = false,
      observing = false;
    const ro = new View(() => {
      if (!svg.isConnected) {
        ro.unobserve(svg);
        observing = false;
        return;
      }
      const r = svg.getBoundingClientRect(),
        b = scene.bounds;
      const px = Math.min(r.width / b.width, r.height / b.height) * b.width * (doc.defaultView!.devicePixelRatio || 1);
      // A large face draws as defined: the rule is not loaded until the face is shown small.
      if (px > 0 && (px < SMALL_FACE || painted))
        import('./plan-size.js').then(
          (m) => {
            painted = true;
            if (!destroyed) m.sizeEntries(face, px, scene.ctx, entries, repaint);
          },
          () => {},
        );
    });
    watch = () => {
      if (observing || destroyed || !svg.isConnected) return;
      observing = true;
      ro.observe(svg);
    };
    cleanups.push(() => ro.disconnect());
  }
  const renderer: LiveRenderer = {
    element: svg,
    root,
    bounds: scene.bounds,
    // A frame of a fade is drawn like any other: only what changed is written.
    update(frame: Frame): void {
      if (destroyed) return;
      watch();
      lastFrame = frame;
      for (const en of entries) {
        if (en.debugOnly && !debug) continue; // computed when debug is switched on
        if (sameInputs(en, frame) && en.done) continue;
        write(en, frame);
      }
    },
    connected: watch,
    // The colours are var(--grimace-*): the page's CSS themes them without a redraw.
    refreshTheme(): void {},
    setDebug(on: boolean): void {
      if (destroyed || on === debug) return;
      debug = on;
      if (on) wantDebug(true);
      for (const el of debugEls) {
        if (on) el.removeAttribute('display');
        else el.setAttribute('display', 'none');
      }
      if (on && lastFrame) for (const en of entries) if (en.debugOnly) write(en, lastFrame);
    },
    destroy(): void {
      if (destroyed) return;
      destroyed = true;
      for (const c of cleanups) c();
      cleanups.length = 0;
      entries.length = 0;
      debugEls.length = 0;
      root.remove();
      lastFrame = undefined;
    },
  };
  wantDebug(debug || face.groups.some((g) => g.visible));
  return renderer;
}

/** Sets the attribute, or removes it for null. */
function put(el: Element, name: string, value: string | null): void {
  if (value === null) el.removeAttribute(name);
  else el.setAttribute(name, value);
}

function isMirrored(face: Face, dyn: Dyn): boolean {
  return dyn.kind === 'mirror' || ((dyn.kind === 'segment' || dyn.kind === 'outline') && dyn.mirrored);
}

/** The nodes an entry's drawing depends on; null for entries that are not checked (debug). */
function inputNodes(face: Face, dyn: Dyn): Int32Array | null {
  if (dyn.kind === 'segment' || dyn.kind === 'mirror') return face.segments[dyn.segment]!.nodes;
  if (dyn.kind === 'outline') {
    const list: number[] = [];
    for (const s of face.features[dyn.feature]!.segments) list.push(...face.segments[s]!.nodes);
    return Int32Array.from(new Set(list)); // neighbouring segments share their end nodes: compare each once
  }
  if (dyn.kind === 'fill') return new Int32Array(0);
  return null;
}

/**
 * Compares the entry's inputs in `frame` with those it was last drawn from and records them;
 * true when all are the same. (No closures or arrays: this runs for every entry every frame.)
 */
function sameInputs(en: Entry, frame: Frame): boolean {
  const { nodes, last, dyn } = en;
  if (!nodes || !last) return false;
  let a = 0,
    b = 0;
  if (dyn.kind === 'segment' || dyn.kind === 'mirror') {
    a = frame.opacities[dyn.segment]!;
    b = frame.mirrorOpacities[dyn.segment]!;
  } else if (dyn.kind === 'fill') {
    a = frame.fillOffsets[2 * dyn.fill]!;
    b = frame.fillOffsets[2 * dyn.fill + 1]!;
  }
  let same = last[0] === a && last[1] === b;
  last[0] = a;
  last[1] = b;
  // A symmetric frame's mirror halves are the reflections of their halves: comparing these is
  // enough, once the entry was last drawn from a symmetric frame too (last[2] records that).
  const reflection = en.mirrored && frame.symmetric;
  if (last[2] !== (reflection ? 1 : 0)) same = false;
  last[2] = reflection ? 1 : 0;
  let k = 3;
  for (let half = 0; half < (en.mirrored && !reflection ? 2 : 1); half++) {
    const xy = half === 0 ? frame.nodes : frame.mirrorNodes;
    for (let i = 0; i < nodes.length; i++, k += 2) {
      const x = xy[2 * nodes[i]!]!,
        y = xy[2 * nodes[i]! + 1]!;
      if (last[k] !== x || last[k + 1] !== y) {
        same = false;
        last[k] = x;
        last[k + 1] = y;
      }
    }
  }
  return same;
}

/** Sets a segment path's paint attributes afresh (a brush's stroke comes and goes with its size). */
function repaint(el: Element, attrs: readonly Attr[]): void {
  for (const n of ['stroke', 'stroke-width', 'stroke-linecap', 'stroke-linejoin', 'stroke-opacity', 'style'])
    el.removeAttribute(n);
  for (const [k, v] of attrs) el.setAttribute(k, v);
}
