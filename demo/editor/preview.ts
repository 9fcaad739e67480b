// The preview while editing: a slider per emotion and per action (the set the canvas shows),
// and a strip of small faces, each emotion at 0.5 and 1, drawn again after every edit so a
// change to a muscle shows what it does to every emotion at once. Clicking a small face shows
// that set on the canvas.
import { renderSVG } from '../../src/index.js';
import type { EditorState } from './state.js';
import { h } from './dom.js';
import { patchSvg } from './patch.js';

/** Time per frame for the small faces (ms), and the least time between two passes over the strip. */
const BUDGET_MS = 4,
  PASS_MS = 120;

export function createPreview(
  sliderRoot: HTMLElement,
  stripRoot: HTMLElement,
  state: EditorState,
): { render(): void; renderStrip(): void } {
  let channelsKey = '';
  let lastFace: unknown;
  const inputs = new Map<string, HTMLInputElement>();

  function buildSliders(): void {
    const face = state.face;
    inputs.clear();
    const row = (name: string, title = name) => {
      const id = `pv-${name.replace(/[^\w-]/g, '_')}`;
      const input = h('input', { type: 'range', id, min: 0, max: 100, step: 1, value: 0, 'data-channel': name });
      const out = h('output', { for: id }, '0');
      input.addEventListener('input', () => {
        out.textContent = input.value;
        const set: Record<string, number> = {};
        for (const [k, el] of inputs) if (el.valueAsNumber > 0) set[k] = el.valueAsNumber / 100;
        state.setPreview(set);
      });
      inputs.set(name, input);
      return h('div', { class: 'pv-slider' }, h('label', { for: id, title }, name), input, out);
    };
    const reset = h('button', { type: 'button', onclick: () => state.setPreview({}) }, 'Neutral');
    sliderRoot.replaceChildren(
      h('div', { class: 'pv-emotions' }, ...face.emotions.map((e) => row(e))),
      h(
        'details',
        { class: 'pv-actions' },
        h('summary', {}, `Actions (${face.actions.length})`),
        h(
          'div',
          { class: 'pv-grid' },
          ...face.actions.map((a) => row(a, state.definition.actions.find((x) => x.id === a)?.label ?? a)),
        ),
      ),
      ...(face.visemes.length
        ? [
            h(
              'details',
              { class: 'pv-visemes' },
              h('summary', {}, `Visemes (${face.visemes.length})`),
              h(
                'div',
                { class: 'pv-grid' },
                ...face.visemes.map((v) => row(v, state.definition.visemes?.find((x) => x.id === v)?.label ?? v)),
              ),
            ),
          ]
        : []),
      reset,
    );
  }

  function render(): void {
    const key = [...state.face.channels].join(' ');
    if (key !== channelsKey) {
      channelsKey = key;
      buildSliders();
    }
    for (const [k, el] of inputs) {
      const v = Math.round((state.preview[k] ?? 0) * 100);
      if (el.valueAsNumber !== v) {
        el.value = String(v);
        (el.nextElementSibling as HTMLOutputElement).textContent = String(v);
      }
    }
  }

  /** The strip's small faces, each with the face it shows now. */
  let cells: { el: HTMLButtonElement; emotion: string; value: number; prefix: string; face: unknown }[] = [];
  let stripKey = '';
  let queued = false;
  /** When the current pass over the strip began, whether it is still going, whether a pass waits. */
  let passStart = -Infinity,
    passing = false,
    waiting = false;

  /**
   * Draws the small faces that do not show the present face yet, as many as fit in a few
   * milliseconds of this frame, and the rest in the next frames; while edits stream in (a drag)
   * a new pass starts at most every PASS_MS, so the strip follows within about a tenth of a
   * second and the big face gets most of each frame.
   */
  function renderStrip(): void {
    const face = state.face;
    if (face === lastFace && !cells.some((c) => c.face !== face)) return;
    // a new pass over the strip starts at most every PASS_MS while the edits stream in (a drag)
    const wait = passStart + PASS_MS - performance.now();
    if (!passing && wait > 0) {
      if (!waiting) {
        waiting = true;
        setTimeout(() => {
          waiting = false;
          lastFace = undefined;
          renderStrip();
        }, wait);
      }
      return;
    }
    if (!passing) passStart = performance.now();
    passing = true;
    lastFace = face;
    const key = face.emotions.join(' ');
    if (key !== stripKey) {
      stripKey = key;
      cells = face.emotions.flatMap((e, i) =>
        [0.5, 1].map((v) => {
          const el = h('button', {
            type: 'button',
            class: 'strip-face',
            'data-emotion': e,
            'data-value': v,
            title: `${e} ${v * 100} %: show on the canvas`,
          });
          el.addEventListener('click', () => state.setPreview({ [e]: v }));
          return { el, emotion: e, value: v, prefix: `st${i}${v === 1 ? 'b' : 'a'}`, face: undefined as unknown };
        }),
      );
      stripRoot.replaceChildren(...cells.map((c) => c.el));
    }
    const t0 = performance.now();
    for (const c of cells) {
      if (c.face === face) continue;
      if (performance.now() - t0 > BUDGET_MS && stripRoot.dataset.drawn === 'true') break;
      const text = renderSVG(face, { [c.emotion]: c.value }, { width: 72, idPrefix: c.prefix });
      let svg = c.el.querySelector('svg');
      if (!svg) {
        c.el.innerHTML = text;
        c.el.append(h('span', {}, `${c.emotion} ${c.value === 1 ? '1' : '½'}`));
        svg = c.el.querySelector('svg')!;
      } else {
        svg.setAttribute('viewBox', /viewBox="([^"]*)"/.exec(text)?.[1] ?? '');
        patchSvg(svg, text.slice(text.indexOf('>') + 1, text.lastIndexOf('</svg>')));
      }
      c.face = face;
    }
    const stale = cells.some((c) => c.face !== state.face);
    if (!cells.some((c) => c.face !== face)) passing = false;
    stripRoot.dataset.drawn = 'true';
    stripRoot.dataset.current = String(!stale);
    if (stale && !queued) {
      queued = true;
      requestAnimationFrame(() => {
        queued = false;
        lastFace = undefined;
        renderStrip();
      });
    }
  }

  return { render, renderStrip };
}
