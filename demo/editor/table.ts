// The emotions table: muscles (rows, by group) × channels (columns: the emotions, then the
// actions). A cell holds the channel's influence on the muscle: a plot of its mapping y(t)
// over t ∈ [0, 1], its value at 1 (how far it pulls) and its priority; a one-sided influence
// is marked L or R. Click (or Enter) an empty cell to add an influence, a full one to edit it
// in the inspector; Delete removes it. The grid is one tab stop: the arrow keys move in it.
import type { FaceDefinition } from '../../src/index.js';
import { evaluateMapping } from '../../src/tools.js';
import type { EditorState } from './state.js';
import type { Report } from './inspector.js';
import { addInfluence, channelDefs, channelName, channels, removeInfluence, type ChannelRef } from './edits.js';
import { mappingPlot } from './plot.js';
import { h, num } from './dom.js';

export function createTable(root: HTMLElement, state: EditorState, report: Report): { render(): void } {
  let lastEmotions: unknown,
    lastActions: unknown,
    lastVisemes: unknown,
    lastMuscles = '';
  let focusRow = 0,
    focusCol = 0;
  const table = h('table', {
    class: 'influences',
    role: 'grid',
    'aria-label': 'Influences: muscles by emotions, actions and visemes',
  });
  root.append(table);

  const muscleList = (def: FaceDefinition) =>
    def.muscleGroups.flatMap((g) => g.muscles.map((m) => ({ group: g.id, id: m.id })));

  function build(): void {
    const def = state.definition;
    const cols = channels(def);
    const muscles = muscleList(def);
    const head = h(
      'tr',
      {},
      h('th', { scope: 'col' }, 'muscle'),
      ...cols.map((c) => h('th', { scope: 'col', class: c.kind }, channelName(def, c))),
    );
    const rows = muscles.map((m, r) =>
      h(
        'tr',
        {},
        h('th', { scope: 'row' }, h('span', { class: 'group' }, m.group + ' '), m.id),
        ...cols.map((c, k) => cell(def, c, m, r, k)),
      ),
    );
    table.replaceChildren(h('thead', {}, head), h('tbody', {}, ...rows));
    setFocusable(false);
  }

  function cell(
    def: FaceDefinition,
    c: ChannelRef,
    m: { group: string; id: string },
    r: number,
    k: number,
  ): HTMLElement {
    const name = channelName(def, c);
    const infl = channelDefs(def, c.kind)[c.index]!.influences.filter((i) => i.muscle === m.id);
    const b = h('button', {
      type: 'button',
      tabindex: -1,
      'data-row': r,
      'data-col': k,
      'data-channel': name,
      'data-muscle': m.id,
      class: infl.length ? 'cell full' : 'cell empty',
    });
    if (infl.length) {
      const first = infl[0]!;
      b.append(
        mappingPlot(first.mapping),
        h(
          'span',
          { class: 'nums' },
          `${num(evaluateMapping(first.mapping, 1))} p${num(first.priority)}${infl.length > 1 || first.side ? ` ${infl.map((i) => (i.side ? i.side[0]!.toUpperCase() : 'LR')).join('/')}` : ''}`,
        ),
      );
      b.setAttribute(
        'aria-label',
        `${name} on ${m.id}: ${first.mapping.type}, ${num(evaluateMapping(first.mapping, 1))} at full intensity, priority ${first.priority}. Enter edits, Delete removes.`,
      );
      b.addEventListener('click', () =>
        state.select({
          kind: 'influence',
          channel: c.kind,
          index: c.index,
          muscle: m.id,
          ...(first.side && { side: first.side }),
        }),
      );
    } else {
      b.append(h('span', { class: 'plus', 'aria-hidden': 'true' }, '+'));
      b.setAttribute('aria-label', `${name} on ${m.id}: none. Enter adds an influence.`);
      b.addEventListener('click', () => {
        const r2 = state.edit(`add influence ${name} → ${m.id}`, (d) => addInfluence(d, c, m.group, m.id));
        if (!r2.ok) report(r2.error!, r2.where && { label: 'Select it', run: () => state.select(r2.where) });
        else state.select({ kind: 'influence', channel: c.kind, index: c.index, muscle: m.id });
      });
    }
    b.addEventListener('keydown', (e) => {
      if ((e.key === 'Delete' || e.key === 'Backspace') && infl.length) {
        e.preventDefault();
        const d = state.definition;
        const i = channelDefs(d, c.kind)[c.index]!.influences.findIndex((x) => x.muscle === m.id);
        const r2 = state.edit(`remove influence ${name} → ${m.id}`, (x) => removeInfluence(x, c, i));
        if (!r2.ok) report(r2.error!, r2.where && { label: 'Select it', run: () => state.select(r2.where) });
      }
    });
    b.addEventListener('focus', () => {
      focusRow = r;
      focusCol = k;
    });
    return h('td', {}, b);
  }

  const cellAt = (r: number, k: number): HTMLButtonElement | null =>
    table.querySelector(`button[data-row="${r}"][data-col="${k}"]`);

  function setFocusable(focus: boolean): void {
    table.querySelectorAll('button[tabindex="0"]').forEach((b) => b.setAttribute('tabindex', '-1'));
    const b = cellAt(focusRow, focusCol) ?? cellAt(0, 0);
    if (!b) return;
    b.setAttribute('tabindex', '0');
    if (focus) b.focus();
  }

  table.addEventListener('keydown', (e) => {
    const moves: Record<string, [number, number]> = {
      ArrowUp: [-1, 0],
      ArrowDown: [1, 0],
      ArrowLeft: [0, -1],
      ArrowRight: [0, 1],
    };
    const d = moves[e.key];
    if (!d) return;
    const next = cellAt(focusRow + d[0], focusCol + d[1]);
    if (!next) return;
    e.preventDefault();
    focusRow += d[0];
    focusCol += d[1];
    setFocusable(true);
  });

  function render(): void {
    const def = state.definition;
    const ids = muscleList(def)
      .map((m) => m.id)
      .join(' ');
    if (
      def.emotions === lastEmotions &&
      def.actions === lastActions &&
      def.visemes === lastVisemes &&
      ids === lastMuscles
    ) {
      paintSelection();
      return;
    }
    const hadFocus = table.contains(document.activeElement);
    lastEmotions = def.emotions;
    lastActions = def.actions;
    lastVisemes = def.visemes;
    lastMuscles = ids;
    build();
    if (hadFocus) setFocusable(true);
    paintSelection();
  }

  function paintSelection(): void {
    const sel = state.selection;
    table.querySelectorAll('.cell.selected').forEach((b) => b.classList.remove('selected'));
    if (sel?.kind !== 'influence') return;
    const name = channelName(state.definition, { kind: sel.channel, index: sel.index });
    table
      .querySelector(`button[data-channel="${CSS.escape(name)}"][data-muscle="${CSS.escape(sel.muscle)}"]`)
      ?.classList.add('selected');
  }

  return { render };
}
