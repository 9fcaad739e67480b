// The identity panel: who the face is, beside what it shows. A slider per morph of the face
// (grouped as the library's parameter table groups them), a choice per kind of style, the
// identity's colours, a Random button (a new seed), the person drawn with the preview's
// expression, and the person saved as Facedata (a face of its own, through the editor's save)
// or as the short string, shown, copyable, and read back when one is pasted.
import { compileFace, parseIdentity, renderSVG, type FaceDefinition } from '../../src/index.js';
import type { EditorState } from './state.js';
import { h, hex, perFrame } from './dom.js';
import {
  codeStep,
  identityControls,
  identityText,
  isNeutral,
  personDefinition,
  randomIdentity,
  snapIdentity,
  type Identity,
  type IdentityControls,
} from './identity.js';

export interface IdentityPanel {
  render(): void;
}

/** What the panel needs from the editor: its save (of any definition) and its messages. */
export interface IdentityHost {
  save(definition: FaceDefinition, name: string): Promise<void>;
  note(message: string): void;
}

/** A new seed for Random: eight letters and digits from the browser's random numbers. */
function newSeed(): string {
  return Array.from(
    crypto.getRandomValues(new Uint8Array(8)),
    (b) => '0123456789abcdefghijklmnopqrstuvwxyz'[b % 36],
  ).join('');
}

export function createIdentityPanel(root: HTMLElement, state: EditorState, host: IdentityHost): IdentityPanel {
  let built: { def: FaceDefinition; controls: IdentityControls } | undefined;
  const sliders = new Map<string, HTMLInputElement>();
  const selects = new Map<string, HTMLSelectElement>();
  const colors = new Map<string, HTMLInputElement>();
  const face = h('div', { class: 'id-face', role: 'img', 'aria-label': 'The person' });
  const code = h('input', {
    type: 'text',
    id: 'identity-code',
    class: 'id-code',
    spellcheck: 'false',
    autocomplete: 'off',
    'aria-describedby': 'identity-code-help identity-error',
  });
  const error = h('p', { id: 'identity-error', class: 'id-error', role: 'alert', hidden: true });
  const seedNote = h('p', { class: 'hint', id: 'identity-seed' });
  /** The seed the identity came from (Random), until something else changes it. */
  let seed = '';
  /** The string field holds what the person is typing: renders leave it alone until it is read. */
  let typing = false;

  const set = (identity: Identity, from = ''): void => {
    seed = from;
    typing = false;
    showError(undefined);
    // at the short string's steps: the person shown is the one the string gives back
    state.setIdentity(snapIdentity(state.definition, identity));
  };

  function build(def: FaceDefinition): void {
    const controls = identityControls(def);
    built = { def, controls };
    sliders.clear();
    selects.clear();
    colors.clear();
    const groups = controls.groups.map((g) =>
      h(
        'fieldset',
        { class: 'id-group' },
        h('legend', {}, g.name),
        ...g.parameters.map((p) => {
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
            set({ ...state.identity, values: { ...state.identity.values, [p.id]: input.valueAsNumber } });
          });
          sliders.set(p.id, input);
          return h('div', { class: 'id-slider' }, h('label', { for: id }, p.label), input, out);
        }),
      ),
    );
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
        set({ ...state.identity, styles });
      });
      selects.set(c.kind, select);
      return h('div', { class: 'id-choice' }, h('label', { for: id }, c.label), select);
    });
    const colorRows = controls.colors.map((c) => {
      const id = `id-color-${c.slot}`;
      const input = h('input', { type: 'color', id, value: c.color, 'data-slot': c.slot });
      input.addEventListener('input', () => {
        const chosen = Number.parseInt(input.value.slice(1), 16);
        const next = { ...state.identity.colors, [c.slot]: chosen };
        if (input.value.toLowerCase() === c.color.toLowerCase()) delete next[c.slot];
        set({ ...state.identity, colors: next });
      });
      colors.set(c.slot, input);
      return h('div', { class: 'id-choice' }, h('label', { for: id }, c.label), input);
    });
    const none = !controls.groups.length && !controls.choices.length;
    root.replaceChildren(
      h(
        'div',
        { class: 'id-person' },
        face,
        h(
          'div',
          { class: 'id-buttons' },
          h(
            'button',
            {
              type: 'button',
              id: 'identity-random',
              class: 'primary',
              onclick: () => {
                const s = newSeed();
                set(randomIdentity(state.definition, s), s);
              },
            },
            'Random',
          ),
          h('button', { type: 'button', id: 'identity-neutral', onclick: () => set({}) }, 'As drawn'),
          h('button', { type: 'button', id: 'identity-save', onclick: () => void saveFacedata() }, 'Save as Facedata'),
        ),
        seedNote,
        h('label', { for: 'identity-code', class: 'id-code-label' }, 'Short string'),
        h(
          'div',
          { class: 'id-code-row' },
          code,
          h('button', { type: 'button', id: 'identity-copy', onclick: () => void copy() }, 'Copy'),
          h('button', { type: 'button', id: 'identity-apply', onclick: () => read() }, 'Use'),
        ),
        h(
          'p',
          { class: 'hint', id: 'identity-code-help' },
          'For share links and study files: ',
          h('code', {}, 'identity="…"'),
          ' on the element, or paste one here and press Enter.',
        ),
        error,
      ),
      h(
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
      ),
    );
  }

  /** The person drawn with the preview's expression, at most once a frame. */
  let lastDrawn = '';
  const draw = perFrame(() => {
    const key = JSON.stringify([state.identity, state.preview]);
    if (key === lastDrawn && face.dataset.face === String(state.history.depth.past)) return;
    lastDrawn = key;
    try {
      const person = compileFace(personDefinition(state.definition, state.identity));
      face.innerHTML = renderSVG(person, state.preview, { width: 220, idPrefix: 'identity-face-' });
      face.dataset.face = String(state.history.depth.past);
      // what it shows, for a test (or a tool) to wait for: the identity and the expression drawn
      face.dataset.drawn = key;
    } catch (e) {
      showError(`This person cannot be drawn: ${e instanceof Error ? e.message : String(e)}`);
    }
  });

  function showError(message: string | undefined): void {
    error.textContent = message ?? '';
    error.hidden = message === undefined;
    code.setAttribute('aria-invalid', String(message !== undefined));
  }

  /** Reads the pasted string; what names no one leaves the person as it was, and says why. */
  function read(): void {
    typing = false;
    const text = code.value.trim();
    if (!text) return set({});
    showError(undefined);
    try {
      const identity = /^seed:/i.test(text) ? randomIdentity(state.definition, text.slice(5)) : parseIdentity(text);
      set(identity, /^seed:/i.test(text) ? text.slice(5) : '');
    } catch (e) {
      showError(`${e instanceof Error ? e.message : String(e)} The person stays as it was.`);
    }
  }
  code.addEventListener('input', () => {
    typing = true;
  });
  code.addEventListener('change', () => {
    if (typing) read();
  });
  code.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      read();
    }
  });

  async function copy(): Promise<void> {
    try {
      await navigator.clipboard.writeText(code.value);
      host.note('The short string is on the clipboard.');
    } catch {
      code.select();
      host.note('Copy the selected string (Ctrl+C).');
    }
  }

  async function saveFacedata(): Promise<void> {
    const name = seed ? `person-${seed}.xml` : isNeutral(state.identity) ? 'person.xml' : 'person-custom.xml';
    await host.save(personDefinition(state.definition, state.identity), name);
  }

  function render(): void {
    if (built?.def !== state.definition) {
      // a new face, or an edit: the controls are made again only when what they offer changed
      const next = identityControls(state.definition);
      if (!built || JSON.stringify(next) !== JSON.stringify(built.controls)) build(state.definition);
      else built = { def: state.definition, controls: next };
    }
    const identity = state.identity;
    for (const p of built!.controls.groups.flatMap((g) => g.parameters)) {
      const input = sliders.get(p.id)!;
      const v = identity.values?.[p.id] ?? 0;
      // a slider within half a code step of its value stays where it was put (the value is its step)
      if (Math.abs(input.valueAsNumber - v) > codeStep(p) / 2 + 1e-9) input.value = String(v);
      (input.nextElementSibling as HTMLOutputElement).textContent = String(Math.round(input.valueAsNumber * 100) / 100);
    }
    for (const c of built!.controls.choices) selects.get(c.kind)!.value = identity.styles?.[c.kind] ?? c.fallback;
    for (const c of built!.controls.colors) {
      const rgb = identity.colors?.[c.slot];
      colors.get(c.slot)!.value = rgb === undefined ? c.color : hex(rgb);
    }
    const text = identityText(identity);
    if (!typing && error.hidden) code.value = text;
    code.dataset.identity = text;
    seedNote.textContent = seed
      ? `From the seed “${seed}”: the element's identity="seed:${seed}" is the same person.`
      : '';
    draw();
  }

  return { render };
}
