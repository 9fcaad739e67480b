// The action units panel: one row per action of the face, with a left / both / right choice and
// a slider, the count of those the face shows, and a button that clears them.
import { channelKeys, shownValue, sideKey, type Side } from '../state.js';
import { $, percentSlider } from './dom.js';
import type { DemoModel } from './model.js';

export interface ActionsPanel {
  /** One row per action of the face (the face changed). */
  build(): void;
  /** Shows the values and the sides chosen. */
  show(): void;
  /** Opens the panel (a link that sets actions). */
  openWhenSet(): void;
}

const SIDE_TEXT: Record<Side, string> = {
  left: "on the face's left",
  both: 'on both sides',
  right: "on the face's right",
};

const SIDE_OPTIONS = [
  ['left', 'L', "the face's left (on your right)"],
  ['both', 'both', 'both sides'],
  ['right', 'R', "the face's right (on your left)"],
] as const;

/** `changed`: a slider moved or the actions were cleared (the model holds the values). */
export function createActionsPanel(model: DemoModel, changed: () => void): ActionsPanel {
  const card = $<HTMLDetailsElement>('#actions-card');
  const list = $('#action-list');
  const count = $('#action-count');
  $('#actions-clear').addEventListener('click', () => {
    for (const k of channelKeys(model.actions)) model.set(k, 0);
    changed();
  });

  function show(): void {
    for (const row of list.querySelectorAll<HTMLElement>('.au')) {
      const id = row.dataset.action!;
      const side = model.sides[id] ?? 'both';
      const v = model.values[sideKey(id, side)] ?? 0;
      const input = row.querySelector<HTMLInputElement>('input[type="range"]')!;
      if (input.valueAsNumber !== v) input.value = String(v);
      input.style.setProperty('--fill', `${v}%`);
      const shown = shownValue(model.values, id);
      input.setAttribute('aria-valuetext', `${v} % ${SIDE_TEXT[side]}; the face shows ${shown.label}`);
      row.querySelector('output')!.textContent = shown.text;
      row.classList.toggle('active', shown.on);
      for (const radio of row.querySelectorAll<HTMLInputElement>('input[type="radio"]'))
        radio.checked = radio.value === side;
    }
    const n = model.actions.filter((id) => shownValue(model.values, id).on).length;
    count.textContent = n ? `${n} active` : '';
  }

  /** A left / both / right choice for the action's slider. */
  function sideChoice(id: string, safe: string): HTMLElement {
    const group = document.createElement('div');
    group.className = 'sides';
    group.setAttribute('role', 'radiogroup');
    group.setAttribute('aria-label', `${id}: which side the slider sets`);
    for (const [side, short, title] of SIDE_OPTIONS) {
      const option = document.createElement('label');
      option.title = title;
      const radio = document.createElement('input');
      radio.type = 'radio';
      radio.name = `side-${safe}`;
      radio.value = side;
      radio.className = 'visually-hidden';
      radio.setAttribute('aria-label', title);
      radio.checked = (model.sides[id] ?? 'both') === side;
      radio.addEventListener('change', () => {
        if (!radio.checked) return;
        model.setSide(id, side);
        show();
      });
      const span = document.createElement('span');
      span.textContent = short;
      span.setAttribute('aria-hidden', 'true');
      option.append(radio, span);
      group.append(option);
    }
    return group;
  }

  return {
    build() {
      const labelOf = new Map(model.face.definition.actions.map((a) => [a.id, a.label]));
      card.hidden = model.actions.length === 0;
      list.replaceChildren(
        ...model.actions.map((id) => {
          const safe = id.replace(/[^\w-]/g, '_');
          const row = document.createElement('div');
          row.className = 'au';
          row.dataset.action = id;
          const inputId = `action-${safe}`;
          const name = document.createElement('label');
          name.className = 'au-name';
          name.htmlFor = inputId;
          const code = document.createElement('b');
          code.textContent = id;
          const text = labelOf.get(id);
          name.append(code, ...(text && text !== id ? [' ', text] : []));
          name.title = text && text !== id ? `${id} ${text}` : id;
          const output = document.createElement('output');
          output.htmlFor.add(inputId);
          const input = percentSlider(inputId);
          input.addEventListener('input', () => {
            model.set(sideKey(id, model.sides[id] ?? 'both'), input.valueAsNumber);
            changed();
          });
          row.append(name, output, sideChoice(id, safe), input);
          return row;
        }),
      );
    },
    show,
    openWhenSet() {
      if (model.actions.some((id) => shownValue(model.values, id).on)) card.open = true;
    },
  };
}
