// Which built-in face shows: the picker of built-in faces (each loaded on first use), a person of
// the built-in face (a link's `identity=`), the button back to the built-in face, and the name of
// the face showing.
import { BUILT_IN_FACES, type BuiltInFaceName, createFace, type Face, getBuiltInFace } from '../../src/index.js';
import { $ } from './dom.js';
import type { Errors } from './errors.js';
import type { CustomFace, DemoModel } from './model.js';

export interface FacePicker {
  /** Shows a person of the built-in face (`seed:ada`, a named identity or parameters); false when the text names no one (the face stays). */
  pickPerson(text: string): Promise<boolean>;
  /** Shows a built-in face (loaded on first use); false when it could not be loaded (the face stays). */
  pickBuiltIn(name: BuiltInFaceName): Promise<boolean>;
  /** Shows which face the model has. */
  show(): void;
}

/** `showFace`: the face changed in the model (undefined: no face of the user's own), for the page to show it. */
export function createFacePicker(
  model: DemoModel,
  errors: Errors,
  showFace: (custom: CustomFace | undefined) => void,
): FacePicker {
  const picker = $<HTMLSelectElement>('#face-picker');
  const nameEl = $('#face-name');
  const builtinButton = $<HTMLButtonElement>('#builtin');

  async function pickPerson(text: string): Promise<boolean> {
    let face: Face;
    try {
      face = await createFace(text);
    } catch (e) {
      errors.show(
        `The link's identity “${text.length > 60 ? `${text.slice(0, 60)}…` : text}” names no one; the face stays as it was.`,
        [],
        e,
      );
      return false;
    }
    errors.clear();
    model.person = { text, face };
    showFace(undefined);
    return true;
  }

  async function pickBuiltIn(name: BuiltInFaceName): Promise<boolean> {
    try {
      model.builtIn = { name, face: await getBuiltInFace(name) };
      model.person = undefined;
    } catch (e) {
      errors.show(`The built-in face “${name}” could not be loaded; the face stays as it was.`, [], e);
      picker.value = model.builtIn.name;
      return false;
    }
    errors.clear();
    showFace(undefined);
    return true;
  }

  picker.replaceChildren(
    ...BUILT_IN_FACES.map((name) =>
      Object.assign(document.createElement('option'), { value: name, textContent: name }),
    ),
  );
  picker.value = model.builtIn.name;
  picker.addEventListener('change', () => void pickBuiltIn(picker.value as BuiltInFaceName));

  builtinButton.addEventListener('click', () => {
    errors.clear();
    model.person = undefined;
    showFace(undefined);
  });

  return {
    pickPerson,
    pickBuiltIn,
    show() {
      const { custom, person, builtIn } = model;
      nameEl.textContent = custom
        ? custom.names.join(' + ')
        : person
          ? `a person of the built-in face (${person.text})`
          : builtIn.name === 'default'
            ? 'the built-in face'
            : `the built-in face “${builtIn.name}”`;
      picker.value = builtIn.name;
      builtinButton.hidden = !custom && !person;
    },
  };
}
