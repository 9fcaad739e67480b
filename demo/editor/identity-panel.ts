// The identity panel: who the face is, beside what it shows. A slider per morph of the face
// (grouped as the library's parameter table groups them), a choice per kind of style, the
// identity's colours, a Random button (a new seed), the person drawn with the preview's
// expression, and the person saved as Facedata (a face of its own, through the editor's save)
// or as the short string, shown, copyable, and read back when one is pasted.
// This module lays the panel out and keeps its parts in step; the controls, the short string and
// the person drawn are modules of their own.
import type { FaceDefinition } from '../../src/index.js';
import type { EditorState } from './state.js';
import { h } from './dom.js';
import {
  identityControls,
  isNeutral,
  personDefinition,
  randomIdentity,
  snapIdentity,
  type Identity,
  type IdentityControls,
} from './identity.js';
import { buildControls, showIdentity, type ControlInputs } from './identity-controls.js';
import { createCodeField } from './identity-code.js';
import { createPersonView } from './identity-person.js';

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
  let built: { def: FaceDefinition; controls: IdentityControls; inputs: ControlInputs } | undefined;
  /** The seed the identity came from (Random), until something else changes it. */
  let seed = '';
  const code = createCodeField(state, (identity, from) => set(identity, from), host.note);
  const person = createPersonView(state, code.showError);
  const seedNote = h('p', { class: 'hint', id: 'identity-seed' });

  function set(identity: Identity, from = ''): void {
    seed = from;
    code.reset();
    // at the short string's steps: the person shown is the one the string gives back
    state.setIdentity(snapIdentity(state.definition, identity));
  }

  async function saveFacedata(): Promise<void> {
    const name = seed ? `person-${seed}.xml` : isNeutral(state.identity) ? 'person.xml' : 'person-custom.xml';
    await host.save(personDefinition(state.definition, state.identity), name);
  }

  /** The person, its buttons and its short string. */
  function personColumn(): HTMLElement {
    return h(
      'div',
      { class: 'id-person' },
      person.element,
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
      code.row(),
      h(
        'p',
        { class: 'hint', id: 'identity-code-help' },
        'For share links and study files: ',
        h('code', {}, 'identity="…"'),
        ' on the element, or paste one here and press Enter.',
      ),
      code.error,
    );
  }

  function build(def: FaceDefinition): void {
    const controls = identityControls(def);
    const { element, inputs } = buildControls(controls, state, (identity) => set(identity));
    built = { def, controls, inputs };
    root.replaceChildren(personColumn(), element);
  }

  function render(): void {
    if (built?.def !== state.definition) {
      // a new face, or an edit: the controls are made again only when what they offer changed
      const next = identityControls(state.definition);
      if (!built || JSON.stringify(next) !== JSON.stringify(built.controls)) build(state.definition);
      else built = { ...built, def: state.definition, controls: next };
    }
    showIdentity(built!.controls, built!.inputs, state.identity);
    code.show(state.identity);
    seedNote.textContent = seed
      ? `From the seed “${seed}”: the element's identity="seed:${seed}" is the same person.`
      : '';
    person.draw();
  }

  return { render };
}
