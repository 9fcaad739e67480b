// The inspector: what the selection is, as a form. Coordinates, spline type, stroke style and
// brush widths, colours and their theme names, zindex, fills, alpha mappings, muscles and
// their weights, influences with the plot of their mapping. Every input is an edit (typing in
// one field is one undo step); the form is rebuilt when the selection or the shape of what it
// shows changes, and otherwise only its values are refreshed, so focus stays where it is.
import type { FaceDefinition } from '../../src/index.js';
import type { EditorState } from './state.js';
import type { Field } from './fields.js';
import { sections } from './inspector-sections.js';
import { h } from './dom.js';

/** Shows a message; `action`: a button in it that takes the person to what it is about. */
export type Report = (message: string, action?: { readonly label: string; readonly run: () => void }) => void;

export function createInspector(root: HTMLElement, state: EditorState, report: Report): { render(): void } {
  let shape = '';
  let refreshers: (() => void)[] = [];
  let extras: { host: HTMLElement; make: () => HTMLElement | undefined }[] = [];
  let selectionKey = '';

  const edit = (label: string, change: (d: FaceDefinition) => FaceDefinition, mergeKey?: string): void => {
    let r;
    try {
      r = state.edit(label, change, mergeKey);
    } catch (e) {
      report(e instanceof Error ? e.message : String(e));
      return;
    }
    if (!r.ok) report(r.error!, r.where && { label: 'Select it', run: () => state.select(r.where) });
  };

  function fieldRow(f: Field, mergeBase: string, title: string): HTMLElement {
    const id = `f-${mergeBase.replace(/[^\w-]/g, '_')}-${f.label.replace(/[^\w-]/g, '_')}`;
    const label = h('label', { for: id }, f.label);
    let input: HTMLInputElement | HTMLSelectElement | HTMLOutputElement;
    if (f.type === 'readonly') {
      input = h('output', { id });
      refreshers.push(() => {
        input.textContent = String(f.get(state.definition));
      });
    } else if (f.type === 'select') {
      input = h('select', { id }, ...f.options!.map(([v, t]) => h('option', { value: v }, t)));
    } else {
      input = h('input', {
        id,
        type:
          f.type === 'checkbox' ? 'checkbox' : f.type === 'color' ? 'color' : f.type === 'number' ? 'number' : 'text',
        ...(f.step !== undefined && { step: f.step }),
      });
    }
    if (f.type !== 'readonly') {
      const el = input as HTMLInputElement | HTMLSelectElement;
      const key = `${mergeBase}:${f.label}`;
      // while typing, a value that is not one yet ("-", "0.") only marks the field; the
      // message shows when the field is left with it (change)
      const apply = (final: boolean) => {
        const value = el instanceof HTMLInputElement && el.type === 'checkbox' ? el.checked : el.value;
        let problem: string | undefined;
        try {
          const next = f.set!(state.definition, value);
          const r = state.edit(`${f.label}`, () => next, key);
          if (!r.ok) problem = r.error;
        } catch (e) {
          problem = e instanceof Error ? e.message : String(e);
        }
        if (problem === undefined) {
          el.removeAttribute('aria-invalid');
          el.removeAttribute('title');
          return;
        }
        el.setAttribute('aria-invalid', 'true');
        el.setAttribute('title', problem);
        if (final) report(`${title}, ${f.label}: ${problem}`, { label: `Go to ${f.label}`, run: () => el.focus() });
      };
      const immediate = f.type === 'checkbox' || f.type === 'select';
      if (immediate) el.addEventListener('change', () => apply(true));
      else {
        el.addEventListener('input', () => apply(false));
        el.addEventListener('change', () => {
          if (el.getAttribute('aria-invalid') === 'true') apply(true);
        });
      }
      el.addEventListener('change', () => state.seal());
      el.addEventListener('blur', () => state.seal());
      refreshers.push(() => {
        if (document.activeElement === el && f.type !== 'checkbox' && f.type !== 'select') return;
        const v = f.get(state.definition);
        if (el instanceof HTMLInputElement && el.type === 'checkbox') el.checked = v === true;
        else if (el.value !== String(v)) el.value = String(v);
      });
    }
    return h('div', { class: `field ${f.type}` }, label, input);
  }

  function render(): void {
    const sel = state.selection;
    const def = state.definition;
    const key = sel ? JSON.stringify(sel) : '';
    const list = sel ? sections(def, sel, { state, edit }) : [];
    const nextShape =
      key + '|' + list.map((s) => s.title + ':' + s.fields.map((f) => f.label + f.type).join(',')).join(';');
    if (nextShape !== shape || key !== selectionKey) {
      const focused =
        document.activeElement instanceof HTMLElement && root.contains(document.activeElement)
          ? document.activeElement.id
          : '';
      shape = nextShape;
      selectionKey = key;
      refreshers = [];
      extras = [];
      if (!sel || list.length === 0) {
        root.replaceChildren(
          h(
            'p',
            { class: 'note' },
            'Select a node on the face (or with n on the canvas), or anything in the outline or the emotions table.',
          ),
        );
        return;
      }
      root.replaceChildren(
        ...list.map((s) => {
          const host = h('div', { class: 'extra-host' });
          if (s.extra) extras.push({ host, make: s.extra });
          return h(
            'section',
            {},
            h('h3', {}, s.title),
            h('div', { class: 'fields' }, ...s.fields.map((f) => fieldRow(f, `${key}:${s.title}`, s.title))),
            host,
          );
        }),
      );
      if (focused) document.getElementById(focused)?.focus();
    }
    for (const r of refreshers) r();
    for (const x of extras) {
      // keep the focus on the same control when the content is made again
      const focusables = (): HTMLElement[] => [...x.host.querySelectorAll<HTMLElement>('button, select, input')];
      const active = document.activeElement as HTMLElement | null;
      const at = active && x.host.contains(active) ? focusables().indexOf(active) : -1;
      const values = focusables().map((e) =>
        e instanceof HTMLSelectElement || e instanceof HTMLInputElement ? e.value : '',
      );
      const el = x.make();
      x.host.replaceChildren(...(el ? [el] : []));
      focusables().forEach((e, i) => {
        if (
          (e instanceof HTMLSelectElement || e instanceof HTMLInputElement) &&
          values[i] !== undefined &&
          values[i] !== ''
        )
          e.value = values[i]!;
      });
      if (at >= 0) (focusables()[at] ?? focusables()[focusables().length - 1])?.focus();
    }
  }

  return { render };
}
