// The preset buttons: the primary emotions, their blends, the face's other emotions and named
// expressions. Their faces are drawn on one canvas over the grid (a crowd: createCrowd, with the
// page's frame cache), each in the place of its button's `.preset-face` box. The buttons and
// their labels stay HTML (focus, keyboard, aria-pressed); the canvas is only pixels (aria-hidden,
// and it lets clicks through).
import { createCrowd, type CrowdFace, type Face } from '../../src/index.js';
import { presets, sameValues, sidedPercents, toEmotionSet, type Percents, type Preset } from '../state.js';
import { $ } from './dom.js';
import type { DemoModel } from './model.js';

export interface Presets {
  /** The buttons and their faces, for the face and the exaggeration (percent) (the face changed). */
  build(exaggeration: number): void;
  /** Marks the button whose values the face shows. */
  show(): void;
  /** The exaggeration (percent) on every preset's face. */
  setExaggeration(percent: number): void;
  /** The page's theme on the faces: the named tone's colours, then the picked ones. */
  theme(): void;
}

/** The face's named expressions, each as its values at intensity 1. */
function expressionPresets(face: Face) {
  const labelOf = new Map(face.definition.expressions.map((e) => [e.id, e.label]));
  return face.expressions.flatMap((name) => {
    const sided = face.expressionValues.get(name);
    return sided ? [{ name, label: labelOf.get(name), values: sidedPercents(sided, face.channels) }] : [];
  });
}

/** Where a preset's face goes on the canvas (CSS pixels), or undefined while its box has no size. */
function spotBox(spot: HTMLElement, origin: DOMRect) {
  const r = spot.getBoundingClientRect();
  return r.width > 0 && r.height > 0
    ? { x: r.left - origin.left, y: r.top - origin.top, width: r.width, height: r.height }
    : undefined;
}

/** `pick`: a preset's button was clicked. */
export function createPresets(model: DemoModel, pick: (values: Percents) => void): Presets {
  const grid = $('#preset-grid');
  const canvas = document.createElement('canvas');
  canvas.className = 'preset-faces';
  canvas.setAttribute('aria-hidden', 'true');
  grid.append(canvas);
  const crowd = createCrowd(canvas);
  let list: Preset[] = presets(model.labels);
  let faces: { face: CrowdFace; spot: HTMLElement }[] = [];

  /** Puts each face back over its button (the grid's layout changed). */
  function place(): void {
    const origin = canvas.getBoundingClientRect();
    for (const { face, spot } of faces) {
      const box = spotBox(spot, origin);
      if (box) face.setBox(box);
    }
  }
  new ResizeObserver(place).observe(grid);

  function button(preset: Preset, index: number): HTMLButtonElement {
    const el = document.createElement('button');
    el.type = 'button';
    el.className = preset.primary ? 'preset primary-emotion' : 'preset';
    el.dataset.index = String(index);
    el.dataset.preset = preset.name;
    el.dataset.kind = preset.kind;
    const spot = document.createElement('span');
    spot.className = 'preset-face';
    spot.setAttribute('aria-hidden', 'true');
    const caption = document.createElement('span');
    caption.textContent = preset.caption;
    el.append(spot, caption);
    el.addEventListener('click', () => pick(preset.values));
    return el;
  }

  return {
    build(exaggeration) {
      list = presets(model.labels, expressionPresets(model.face));
      for (const { face } of faces) face.remove();
      faces = [];
      const buttons = list.map(button);
      const of = (kind: string) => buttons.filter((b) => b.dataset.kind === kind);
      const rows = { primaries: of('primary'), blends: of('blend'), expressions: of('expression') };
      for (const [name, row] of Object.entries(rows)) {
        const el = grid.querySelector<HTMLElement>(`.preset-row.${name}`)!;
        el.replaceChildren(...row);
        el.hidden = row.length === 0;
        (el.previousElementSibling as HTMLElement).hidden =
          row.length === 0 || (name === 'primaries' && rows.blends.length === 0 && rows.expressions.length === 0);
      }
      // The faces, once the buttons are laid out (a box of no size yet is placed when the grid resizes).
      const origin = canvas.getBoundingClientRect();
      faces = list.map((preset, index) => {
        const spot = buttons[index]!.querySelector<HTMLElement>('.preset-face')!;
        const face = crowd.add({
          ...(spotBox(spot, origin) ?? { x: 0, y: 0, width: 1, height: 1 }),
          face: model.face,
          emotions: toEmotionSet(preset.values, model.keys),
          exaggeration: exaggeration / 100,
        });
        return { face, spot };
      });
      canvas.dataset.exaggeration = String(exaggeration / 100);
      canvas.dataset.faces = String(faces.length);
    },
    show() {
      for (const el of grid.querySelectorAll<HTMLButtonElement>('.preset')) {
        const preset = list[Number(el.dataset.index)];
        el.setAttribute('aria-pressed', String(!!preset && sameValues(preset.values, model.values, model.keys)));
      }
    },
    setExaggeration(percent) {
      for (const { face } of faces) face.setExaggeration(percent / 100, 0);
      canvas.dataset.exaggeration = String(percent / 100);
    },
    theme() {
      for (const name of [...canvas.style].filter((p) => p.startsWith('--grimace-'))) canvas.style.removeProperty(name);
      for (const [slot, value] of Object.entries(model.tone()))
        if (value) canvas.style.setProperty(`--grimace-${slot}`, value);
      for (const [name, value] of Object.entries(model.themed)) canvas.style.setProperty(name, value);
      crowd.refreshTheme();
    },
  };
}
