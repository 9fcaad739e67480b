// The theme panel: a colour picker per themable colour of the face (skin first, with the
// element's named tones), a button back to the face's own colours, and the debug drawing switch.
import { type GrimaceFaceElement, SKIN_TONES } from '../../src/index.js';
import { THEME_LABELS, orderThemes, themeDefaults } from '../state.js';
import { $ } from './dom.js';
import type { DemoModel } from './model.js';

export interface ThemePanel {
  /** One colour picker per themable colour of the face, showing what the face shows (the face changed). */
  build(): void;
  /** Whether the face shows its muscles and nodes. */
  debug(): boolean;
}

export interface ThemeEvents {
  /** The colours changed (every <grimace-face> has them already). */
  recoloured(): void;
  /** Something the snippet says changed. */
  refresh(): void;
}

function allFaces(): GrimaceFaceElement[] {
  return [...document.querySelectorAll<GrimaceFaceElement>('grimace-face')];
}

/** `faceEl`: the big face (the debug drawing is its own). */
export function createThemePanel(model: DemoModel, faceEl: GrimaceFaceElement, on: ThemeEvents): ThemePanel {
  const grid = $('#theme-grid');
  const debugInput = $<HTMLInputElement>('#debug');

  /** Gives one face the page's theme: the named tone and the picked colours. */
  function themeFace(el: GrimaceFaceElement): void {
    if (model.skinTone) el.setAttribute('skin', model.skinTone);
    else el.removeAttribute('skin');
    for (const name of [...el.style].filter((p) => p.startsWith('--grimace-'))) {
      if (!model.themed[name]) el.style.removeProperty(name);
    }
    for (const [name, value] of Object.entries(model.themed)) el.style.setProperty(name, value);
  }

  function setProperty(name: string, value: string | undefined): void {
    model.setColour(name, value);
    for (const el of allFaces()) {
      if (value === undefined) el.style.removeProperty(name);
      else el.style.setProperty(name, value);
    }
    on.recoloured();
    on.refresh();
  }

  /** Gives every face the theme, after `change` changed the named tone. */
  function retheme(change: () => void): void {
    change();
    for (const el of allFaces()) themeFace(el);
    on.recoloured();
    build();
    on.refresh();
  }

  function build(): void {
    const defaults = themeDefaults(model.face.definition);
    grid.replaceChildren(
      ...orderThemes(Object.keys(defaults)).flatMap((slot) => {
        const property = `--grimace-${slot}`;
        const id = `theme-${slot}`;
        const label = document.createElement('label');
        label.htmlFor = id;
        label.textContent = THEME_LABELS[slot] ?? slot[0]!.toUpperCase() + slot.slice(1);
        const row = document.createElement('div');
        row.className = 'row';
        const picker = document.createElement('input');
        picker.type = 'color';
        picker.id = id;
        picker.dataset.slot = slot;
        picker.value = model.shownColour(slot, defaults);
        picker.addEventListener('input', () => setProperty(property, picker.value));
        if (slot === 'skin' && Object.keys(SKIN_TONES).length) {
          const select = document.createElement('select');
          select.id = 'skin-tone';
          select.setAttribute('aria-label', 'Skin tone');
          select.append(new Option('Named tone…', ''), ...Object.keys(SKIN_TONES).map((n) => new Option(n, n)));
          select.value = model.skinTone;
          select.addEventListener('change', () => retheme(() => model.setSkinTone(select.value)));
          row.append(select);
        }
        row.append(picker);
        return [label, row];
      }),
    );
  }

  debugInput.addEventListener('change', () => {
    faceEl.toggleAttribute('debug', debugInput.checked);
    on.refresh();
  });
  $('#theme-reset').addEventListener('click', () => retheme(() => model.resetTheme()));

  return { build, debug: () => debugInput.checked };
}
