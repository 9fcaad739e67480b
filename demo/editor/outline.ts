// The outline of the face: features → segments → nodes; muscle groups → muscles; emotions,
// actions and expressions; overlays (the hair). Every item is a button that selects its thing; the branches are
// <details>, so the whole tree works with the keyboard. Rebuilt only when the structure
// changes (moving a node does not), keeping which branches are open.
import type { FaceDefinition } from '../../src/index.js';
import { nodeAddress, nodenumOf } from '../../src/tools.js';
import type { EditorState, Selection } from './state.js';
import { h } from './dom.js';
import { overlayPaths } from './edits.js';

const keyOf = (s: Selection): string => JSON.stringify(s);

function structure(def: FaceDefinition): string {
  return JSON.stringify([
    def.features.map((f) => [
      f.zindex,
      f.segments.map((s) => [s.id, s.spline.type, s.spline.points.map((p) => p.node)]),
    ]),
    def.muscleGroups.map((g) => [g.id, g.muscles.map((m) => m.id)]),
    def.emotions.map((e) => e.label),
    def.actions.map((a) => a.id),
    (def.visemes ?? []).map((v) => v.id),
    def.expressions.map((e) => e.id),
    overlayPaths(def).map(({ overlay }) => overlay.id),
  ]);
}

export function createOutline(root: HTMLElement, state: EditorState): { render(): void } {
  let signature = '';
  let shown = '';
  const items = new Map<string, HTMLButtonElement>();

  const item = (label: string, sel: Selection, extra = ''): HTMLButtonElement => {
    const b = h(
      'button',
      { type: 'button', class: 'item', 'data-select': keyOf(sel) },
      h('span', { class: 'name' }, label),
    );
    if (extra) b.append(h('span', { class: 'extra' }, extra));
    b.addEventListener('click', () => state.select(sel));
    items.set(keyOf(sel), b);
    return b;
  };
  const branch = (
    id: string,
    summary: HTMLElement | string,
    children: HTMLElement[],
    open: Set<string>,
  ): HTMLElement => {
    const d = h('details', { 'data-branch': id });
    if (open.has(id)) d.open = true;
    d.append(h('summary', {}, summary), h('div', { class: 'children' }, ...children));
    return d;
  };

  function build(def: FaceDefinition): void {
    const open = new Set([...root.querySelectorAll<HTMLDetailsElement>('details[open]')].map((d) => d.dataset.branch!));
    if (signature === '') open.add('features');
    items.clear();
    const features = def.features.map((f, fi) =>
      branch(
        `f${fi}`,
        item(
          `${fi + 1}. ${f.segments.map((x) => x.id).join(', ') || 'fills'}`,
          { kind: 'feature', feature: fi },
          `z ${f.zindex}`,
        ),
        f.segments.map((seg) => {
          const nodes = seg.spline.points.map((p, pi) => {
            const n = nodenumOf(seg.spline.type, pi);
            return item(`node ${n}`, { kind: 'node', key: p.node, address: nodeAddress(seg.id, n) }, p.node);
          });
          return branch(`s:${seg.id}`, item(seg.id, { kind: 'segment', id: seg.id }, seg.spline.type), nodes, open);
        }),
        open,
      ),
    );
    const groups = def.muscleGroups.map((g) =>
      branch(
        `g:${g.id}`,
        item(g.id, { kind: 'group', group: g.id }, `${g.muscles.length}`),
        g.muscles.map((m) => item(m.id, { kind: 'muscle', muscle: m.id })),
        open,
      ),
    );
    const emotions = def.emotions.map((e, i) =>
      item(e.label, { kind: 'channel', channel: 'emotions', index: i }, `${e.influences.length}`),
    );
    const actions = def.actions.map((a, i) =>
      item(a.id, { kind: 'channel', channel: 'actions', index: i }, a.label ?? ''),
    );
    const visemes = (def.visemes ?? []).map((v, i) =>
      item(v.id, { kind: 'channel', channel: 'visemes', index: i }, v.label ?? ''),
    );
    const expressions = def.expressions.map((e, i) => item(e.id, { kind: 'expression', index: i }));
    const overlays = overlayPaths(def).map(({ overlay }, i) =>
      item(overlay.id, { kind: 'overlay', index: i }, 'image'),
    );
    root.replaceChildren(
      h(
        'div',
        { class: 'tree' },
        branch('features', 'Features', features, open),
        branch('muscles', 'Muscle groups', groups, open),
        branch('emotions', 'Emotions', emotions, open),
        branch('actions', 'Actions', actions, open),
        ...(visemes.length ? [branch('visemes', 'Visemes', visemes, open)] : []),
        branch('expressions', 'Expressions', expressions, open),
        branch('overlays', 'Overlays', overlays, open),
      ),
    );
  }

  function render(): void {
    const sig = structure(state.definition);
    if (sig !== signature) {
      build(state.definition);
      signature = sig;
    }
    for (const b of items.values()) b.removeAttribute('aria-current');
    const sel = state.selection;
    if (!sel) return;
    // a node selected on the canvas may be addressed through another segment: match by key
    const match =
      sel.kind === 'node'
        ? ([...items.entries()].find(([k]) => {
            const s = JSON.parse(k) as Selection;
            return s.kind === 'node' && s.key === sel.key && s.address === sel.address;
          }) ??
          [...items.entries()].find(([k]) => {
            const s = JSON.parse(k) as Selection;
            return s.kind === 'node' && s.key === sel.key;
          }))
        : [...items.entries()].find(([k]) => k === keyOf(sel));
    if (match) {
      const b = match[1];
      b.setAttribute('aria-current', 'true');
      // open the branches and scroll to it only when the selection changed (not on every edit)
      if (match[0] === shown) return;
      shown = match[0];
      for (let d = b.closest('details'); d; d = d.parentElement?.closest('details') ?? null) {
        if (d.querySelector(':scope > summary')?.contains(b)) continue;
        d.open = true;
      }
      b.scrollIntoView({ block: 'nearest' });
    }
  }

  return { render };
}
