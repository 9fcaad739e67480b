// The face drawn large (with the debug drawing when on), and a handle over every feature node
// and every muscle spline point (handles.ts says which). A handle is an SVG element with
// `data-node` naming its segment and node number ("lid_upper:3"; a muscle point:
// "muscle:jaw:1"); a shared node has one handle, which lists every use in `data-uses`. Mirrored
// features get a handle on each half; moving the mirror one moves the node mirrored. Drag with
// the pointer (canvas-drag.ts), or focus the canvas and use the keys (canvas-keys.ts).
import { evaluate, faceBounds, renderSVG } from '../../src/index.js';
import type { EditorState } from './state.js';
import { s } from './dom.js';
import { patchSvg } from './patch.js';
import type { Report } from './inspector.js';
import { collectHandles, isSelected, round1, type Handle } from './handles.js';
import { wireDrag } from './canvas-drag.js';
import { wireCanvasKeys } from './canvas-keys.js';

export interface Canvas {
  render(): void;
  /** Fits the view to the face (after opening another face). */
  fit(): void;
  readonly svg: SVGSVGElement;
}

/** A handle's element: a circle for a node, a square for a muscle point, named and labelled. */
function handleElement(h: Handle): SVGElement {
  const el = h.kind === 'node' ? s('circle', { r: 3.2 }) : s('rect', { width: 5, height: 5, x: -2.5, y: -2.5 });
  el.setAttribute('class', `handle ${h.kind === 'node' ? 'node' : 'muscle-point'}${h.mirror ? ' mirror' : ''}`);
  el.setAttribute('data-node', h.address);
  el.setAttribute('data-uses', h.uses);
  if (h.mirror) el.setAttribute('data-half', 'mirror');
  el.setAttribute('aria-label', h.label);
  el.append(s('title', {}, document.createTextNode(`${h.label}${h.uses.includes(' ') ? ` (shared: ${h.uses})` : ''}`)));
  return el;
}

/** Puts a handle's element where the handle is, writing only what moved (an attribute written is a repaint, even with the same value). */
function placeHandle(el: SVGElement, h: Handle): void {
  el.classList.toggle('faint', h.faint);
  const set = (name: string, value: string): void => {
    if (el.getAttribute(name) !== value) el.setAttribute(name, value);
  };
  if (h.kind === 'node') {
    set('cx', String(round1(h.x)));
    set('cy', String(round1(h.y)));
  } else set('transform', `translate(${round1(h.x)} ${round1(h.y)})`);
}

export function createCanvas(
  root: HTMLElement,
  state: EditorState,
  report: Report,
  note: (message: string) => void = () => {},
): Canvas {
  const svg = s('svg', {
    class: 'canvas',
    tabindex: 0,
    role: 'application',
    'aria-label':
      'Face canvas. n and Shift+n select the next and previous node, m the muscle points, the arrow keys move it by 1 unit (Shift: 10), Escape clears the selection.',
  });
  const faceLayer = s('g', { class: 'face-layer' });
  const handleLayer = s('g', { class: 'handle-layer' });
  svg.append(faceLayer, handleLayer);
  root.append(svg);

  let handles: Handle[] = [];
  let byId = new Map<string, SVGElement>();
  let signature = '';
  let lastDefinition: unknown, lastPreview: unknown, lastDebug: boolean | undefined;

  function fit(): void {
    const b = faceBounds(state.face);
    const m = 12;
    svg.setAttribute('viewBox', `${b.x - m} ${b.y - m} ${b.width + 2 * m} ${b.height + 2 * m}`);
  }

  function drawFace(): void {
    const text = renderSVG(state.face, state.preview, { debug: state.debug, idPrefix: 'cv' });
    // the drawing's children, without its own <svg> element (the canvas keeps one view box)
    patchSvg(faceLayer, text.slice(text.indexOf('>') + 1, text.lastIndexOf('</svg>')));
  }

  /** The handles' elements, made again only when the set of handles changed. */
  function buildHandles(): void {
    const sig = handles.map((h) => h.id + h.uses).join(' ');
    if (sig === signature) return;
    signature = sig;
    byId = new Map();
    handleLayer.replaceChildren(
      ...handles.map((h) => {
        const el = handleElement(h);
        byId.set(h.id, el);
        return el;
      }),
    );
  }

  function render(): void {
    const def = state.definition;
    if (def !== lastDefinition || state.preview !== lastPreview || state.debug !== lastDebug) {
      lastDefinition = def;
      lastPreview = state.preview;
      lastDebug = state.debug;
      if (!svg.hasAttribute('viewBox')) fit();
      drawFace();
      handles = collectHandles(state.definition, evaluate(state.face, state.preview), state.debug);
      buildHandles();
      for (const h of handles) placeHandle(byId.get(h.id)!, h);
    }
    paintSelection();
  }

  function paintSelection(): void {
    const sel = state.selection;
    for (const h of handles) byId.get(h.id)?.classList.toggle('selected', isSelected(h, sel));
  }

  wireDrag(
    { svg, handleLayer, handles: () => handles, handleOf: (el) => handles.find((x) => byId.get(x.id) === el) },
    state,
    report,
    note,
  );
  wireCanvasKeys(svg, () => handles, state, report);

  return { render, fit, svg };
}
