// What a Grimace shows: its state, drawn by one view (the live SVG, or the canvas once its module has loaded), placed
// in the container (placement.ts) and labelled (label.ts). A new state or a new renderer swaps the view.
import type { FaceView } from '../render/view.js';
import type { GrimaceOptions, RendererKind } from './grimace-types.js';
import { writeLabel } from './label.js';
import { placementStyle, type Placement } from './placement.js';
import type { FaceState } from './state.js';
import { drawnView, loadCanvasViews, type CanvasViews } from './view-factory.js';

export interface Shown {
  readonly state: FaceState;
  readonly view: FaceView;
  /** The canvas view's module while the face is drawn on a canvas (null: SVG). */
  readonly canvas: CanvasViews | null;
  readonly place: Placement;
  /** Whether the face is drawn with its muscles and nodes (view.setDebug). */
  debug: boolean;
  /** A view of `state`, drawn and placed, not yet in the page. Throws for a face that cannot be drawn. */
  build(state: FaceState): FaceView;
  /** Shows `state` in `view` (from build) in place of the current ones. */
  swap(state: FaceState, view: FaceView): void;
  /** Loads the renderer's module if need be, then draws the face anew (`redraw`), unless `kind` is no longer wanted. */
  setRenderer(kind: RendererKind, redraw: () => void): Promise<void>;
  /** Changes the placement by `change` and applies it to `view` (default: the one shown). */
  layout(change?: Partial<Placement>, view?: FaceView): void;
  /** Labels the face with its emotion set (on the picture or the options' labelTarget). */
  label(): void;
}

/** Shows `state` in `container`, placed at `place`; `id` makes the SVG's ids unique in the page. */
export function createShown(
  container: Element | ShadowRoot,
  options: GrimaceOptions,
  state: FaceState,
  place: Placement,
  id: string,
): Shown {
  let builds = 0;
  /** The renderer asked for last (setRenderer may still be loading it). */
  let wanted: RendererKind = 'svg';
  /** The aria-label written last: any other is the page's own. */
  let written: string | null = null;
  const shown = {
    state,
    canvas: null,
    place,
    debug: options.debug ?? false,
    build(s) {
      const doc = (container as Node).ownerDocument ?? document;
      const view = drawnView(doc, s, shown.canvas, { debug: shown.debug, idPrefix: `${id}-${++builds}-` }, options);
      shown.layout({}, view);
      return view;
    },
    swap(s, view) {
      const old = shown.view;
      shown.state = s;
      shown.view = view;
      if (old.element.parentNode) old.element.replaceWith(view.element);
      else container.appendChild(view.element);
      old.destroy();
      shown.label();
    },
    async setRenderer(kind, redraw) {
      wanted = kind;
      // Back to SVG at once; to the canvas once its module has loaded.
      const canvas = kind === 'canvas' ? await loadCanvasViews() : null;
      if (wanted !== kind || !canvas === !shown.canvas) return;
      shown.canvas = canvas;
      redraw();
    },
    layout(change = {}, view = shown.view) {
      shown.place = { ...shown.place, ...change };
      if (!shown.canvas) view.element.setAttribute('preserveAspectRatio', 'xMidYMid meet');
      Object.assign(view.element.style, placementStyle(shown.place, view.bounds));
    },
    label() {
      const { labelTarget } = options;
      const target = labelTarget === undefined ? shown.view.element : labelTarget;
      written = writeLabel(target, written, shown.state.getEmotion());
    },
  } as { -readonly [K in keyof Shown]: Shown[K] };
  shown.view = shown.build(state);
  container.appendChild(shown.view.element);
  shown.label();
  return shown;
}
