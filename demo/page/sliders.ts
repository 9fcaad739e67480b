// The emotion sliders: one per emotion of the face, in slider order, each in its tint.
import { shownValue, TINTS } from '../state.js';
import { $, percentSlider } from './dom.js';
import type { DemoModel } from './model.js';

export interface Sliders {
  /** One slider per emotion of the face (the face changed). */
  build(): void;
  /** Shows the values. */
  show(): void;
}

/** `changed`: a slider moved (the model holds its value). */
export function createSliders(model: DemoModel, changed: () => void): Sliders {
  const slidersEl = $('#sliders');
  return {
    build() {
      slidersEl.replaceChildren(
        ...model.labels.map((label) => {
          const row = document.createElement('div');
          row.className = 'slider';
          row.dataset.emotion = label;
          if (TINTS[label]) row.style.setProperty('--tint', TINTS[label]);
          const id = `emotion-${label.replace(/[^\w-]/g, '_')}`;
          const name = document.createElement('label');
          name.htmlFor = id;
          name.textContent = label[0]!.toUpperCase() + label.slice(1);
          const input = percentSlider(id);
          input.value = String(model.values[label] ?? 0);
          const output = document.createElement('output');
          output.htmlFor.add(id);
          input.addEventListener('input', () => {
            model.set(label, input.valueAsNumber);
            changed();
          });
          row.append(name, input, output);
          return row;
        }),
      );
    },
    show() {
      for (const row of slidersEl.querySelectorAll<HTMLElement>('.slider')) {
        const label = row.dataset.emotion!;
        const v = model.values[label] ?? 0;
        const input = row.querySelector('input')!;
        if (input.valueAsNumber !== v) input.value = String(v);
        input.style.setProperty('--fill', `${v}%`);
        const shown = shownValue(model.values, label);
        input.setAttribute('aria-valuetext', shown.label);
        row.querySelector('output')!.textContent = shown.text;
        row.classList.toggle('active', shown.on);
      }
    },
  };
}
