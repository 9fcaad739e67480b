// The identity panel's controls for one face: a slider per morph (in the table's groups), a
// choice per kind of style and a colour per slot; and the controls set to show an identity.
import type { EditorState } from './state.js';
import { h, hex } from './dom.js';
import { codeStep, type Identity, type IdentityControls } from './identity.js';

/** The inputs made for a face, by morph id, style kind and colour slot. */
export interface ControlInputs {
  readonly sliders: Map<string, HTMLInputElement>;
  readonly selects: Map<string, HTMLSelectElement>;
  readonly colors: Map<string, HTMLInputElement>;
}

/** Sets the identity the person chose (a control changed). */
type Choose = (identity: Identity) => void;

/** The controls' column (`.id-controls`) and its inputs; each input changes the state's identity through `choose`. */
export function buildControls(
  controls: IdentityControls,
  state: EditorState,
  choose: Choose,
): { readonly element: HTMLElement; readonly inputs: ControlInputs } {
  const inputs: ControlInputs = { sliders: new Map(), selects: new Map(), colors: new Map() };
  const groups = controls.groups.map((g) =>
    h('fieldset', { class: 'id-group' }, h('legend', {}, g.name), ...g.parameters.map((p) => slider(p))),
  );
  function slider(p: IdentityControls['groups'][number]['parameters'][number]): HTMLElement {
    const id = `id-${p.id}`;
    const input = h('input', {
      type: 'range',
      id,
      min: p.min,
      max: p.max,
      step: (p.max - p.min) / 100,
      value: 0,
      'data-morph': p.id,
    });
    const out = h('output', { for: id }, '0');
    input.addEventListener('input', () => {
      out.textContent = input.value;
      choose({ ...state.identity, values: { ...state.identity.values, [p.id]: input.valueAsNumber } });
    });
    inputs.sliders.set(p.id, input);
    return h('div', { class: 'id-slider' }, h('label', { for: id }, p.label), input, out);
  }
  const choices = controls.choices.map((c) => {
    const id = `id-style-${c.kind}`;
    const select = h(
      'select',
      { id, 'data-kind': c.kind },
      ...c.options.map((o) => h('option', { value: o.id }, o.id === c.fallback ? `${o.label} (default)` : o.label)),
    );
    select.addEventListener('change', () => {
      const styles = { ...state.identity.styles, [c.kind]: select.value };
      if (select.value === c.fallback) delete styles[c.kind];
      choose({ ...state.identity, styles });
    });
    inputs.selects.set(c.kind, select);
    return h('div', { class: 'id-choice' }, h('label', { for: id }, c.label), select);
  });
  const colorRows = controls.colors.map((c) => {
    const id = `id-color-${c.slot}`;
    const input = h('input', { type: 'color', id, value: c.color, 'data-slot': c.slot });
    input.addEventListener('input', () => {
      const chosen = Number.parseInt(input.value.slice(1), 16);
      const next = { ...state.identity.colors, [c.slot]: chosen };
      if (input.value.toLowerCase() === c.color.toLowerCase()) delete next[c.slot];
      choose({ ...state.identity, colors: next });
    });
    inputs.colors.set(c.slot, input);
    return h('div', { class: 'id-choice' }, h('label', { for: id }, c.label), input);
  });
  const none = !controls.groups.length && !controls.choices.length;
  const element = h(
    'div',
    { class: 'id-controls' },
    none
      ? h(
          'p',
          { class: 'hint' },
          'This face has no identity parameters (no <morph> or <style> in its Facedata): only its colours can change. docs/face-authoring.md says how to add them.',
        )
      : '',
    ...groups,
    ...(choices.length || colorRows.length
      ? [
          h(
            'fieldset',
            { class: 'id-group id-discrete' },
            h('legend', {}, 'styles and colours'),
            ...choices,
            ...colorRows,
          ),
        ]
      : []),
  );
  return { element, inputs };
}

/** Sets the controls to show the identity. */
export function showIdentity(controls: IdentityControls, inputs: ControlInputs, identity: Identity): void {
  for (const p of controls.groups.flatMap((g) => g.parameters)) {
    const input = inputs.sliders.get(p.id)!;
    const v = identity.values?.[p.id] ?? 0;
    // a slider within half a code step of its value stays where it was put (the value is its step)
    if (Math.abs(input.valueAsNumber - v) > codeStep(p) / 2 + 1e-9) input.value = String(v);
    (input.nextElementSibling as HTMLOutputElement).textContent = String(Math.round(input.valueAsNumber * 100) / 100);
  }
  for (const c of controls.choices) inputs.selects.get(c.kind)!.value = identity.styles?.[c.kind] ?? c.fallback;
  for (const c of controls.colors) {
    const rgb = identity.colors?.[c.slot];
    inputs.colors.get(c.slot)!.value = rgb === undefined ? c.color : hex(rgb);
  }
}
