// The answer controls under a face: the question (one label, several, or a rating per label),
// the optional intensity and comment. Native radio buttons and checkboxes, so the keyboard,
// screen readers and touch all work as users expect; digits pick a label in "single" mode.
import { h } from './dom.js';
import type { Question, Scale } from '../study/types.js';
import { fill, TEXTS, type TextKey } from '../study/texts.js';

export interface AnswerForm {
  readonly element: HTMLElement;
  /** The answer's fields, or a message saying what is still missing. */
  read(): { response: unknown; intensity?: number; text?: string } | string;
  disable(): void;
  enable(): void;
  focusFirst(): void;
  focusFirstMissing(): void;
}

interface Settings {
  question: Question;
  intensity?: Scale & { prompt: string };
  freeText?: { prompt: string; maxLength: number };
}

let forms = 0;

function scaleGroup(
  name: string,
  legend: string,
  scale: Scale,
  cls: string,
  labelId?: string,
): { el: HTMLDivElement; value: () => number | undefined } {
  const options = [];
  for (let v = scale.min; v <= scale.max; v++) {
    const text =
      v === scale.min && scale.minText
        ? `${v}: ${scale.minText}`
        : v === scale.max && scale.maxText
          ? `${v}: ${scale.maxText}`
          : String(v);
    options.push(
      h(
        'label',
        { class: 'scale-option', title: text },
        h('input', { type: 'radio', name, value: v, 'aria-label': text }),
        h('span', {}, v),
      ),
    );
  }
  // A labelled radiogroup rather than a fieldset: a legend cannot be laid out beside its options.
  const id = `${name}-label`;
  const el = h(
    'div',
    { class: cls, role: 'radiogroup', 'aria-labelledby': id, ...(labelId && { 'data-label': labelId }) },
    h('span', { class: 'group-label', id }, legend),
    h('div', { class: 'scale' }, ...options),
  );
  return {
    el,
    value: () => {
      const c = el.querySelector<HTMLInputElement>('input:checked');
      return c ? Number(c.value) : undefined;
    },
  };
}

export function answerForm(
  settings: Settings,
  trial: { readonly prompt?: string },
  texts: Readonly<Record<string, string>> = TEXTS,
): AnswerForm {
  const t = (key: TextKey, values?: Record<string, string | number>): string => fill(texts[key] ?? TEXTS[key], values);
  const q = settings.question;
  const n = ++forms;
  const prompt = trial.prompt ?? q.prompt;
  const parts: HTMLElement[] = [];
  let readResponse: () => unknown;
  let missing: () => HTMLElement | null;

  if (q.type === 'rating') {
    const { min, max, minText, maxText } = q.scale;
    const groups = q.labels.map((l) => scaleGroup(`r${n}-${l}`, q.labelText[l]!, q.scale, 'rating', l));
    parts.push(
      h(
        'fieldset',
        { class: 'question ratings' },
        h('legend', {}, prompt),
        h('p', { class: 'hint' }, `${min} = ${minText ?? 'not at all'} … ${max} = ${maxText ?? 'very much'}`),
        ...groups.map((g) => g.el),
      ),
    );
    readResponse = () => {
      const ratings: Record<string, number> = {};
      for (const [i, g] of groups.entries()) {
        const v = g.value();
        if (v === undefined) return t('rateEvery', { label: q.labelText[q.labels[i]!]! });
        ratings[q.labels[i]!] = v;
      }
      return { ratings };
    };
    missing = () => groups.find((g) => g.value() === undefined)?.el.querySelector('input') ?? null;
  } else {
    const type = q.type === 'single' ? 'radio' : 'checkbox';
    const inputs = q.labels.map((l) => h('input', { type, name: `q${n}`, value: l }));
    const options = q.labels.map((l, i) =>
      h(
        'label',
        { class: 'choice' },
        inputs[i]!,
        h('span', {}, q.labelText[l]!),
        q.type === 'single' && i < 9 ? h('kbd', { 'aria-hidden': 'true' }, i + 1) : null,
      ),
    );
    parts.push(
      h(
        'fieldset',
        { class: `question ${q.type}` },
        h('legend', {}, prompt),
        h('div', { class: 'choices' }, ...options),
      ),
    );
    readResponse = () => {
      const chosen = inputs.filter((i) => i.checked).map((i) => i.value);
      if (!chosen.length) return q.type === 'single' ? t('chooseOne') : t('chooseSome');
      return q.type === 'single' ? { choice: chosen[0] } : { choices: chosen };
    };
    missing = () => inputs[0] ?? null;
  }

  const intensity =
    settings.intensity && scaleGroup(`i${n}`, settings.intensity.prompt, settings.intensity, 'intensity');
  if (intensity) parts.push(intensity.el);
  let text: HTMLTextAreaElement | undefined;
  if (settings.freeText) {
    text = h('textarea', { id: `t${n}`, maxlength: settings.freeText.maxLength, rows: 2 });
    parts.push(h('div', { class: 'field comment' }, h('label', { for: `t${n}` }, settings.freeText.prompt), text));
  }
  const element = h('div', { class: 'answer' }, ...parts);

  element.addEventListener('keydown', (ev) => {
    const target = ev.target as HTMLElement;
    if (target instanceof HTMLTextAreaElement) return;
    // Enter on a radio button or checkbox sends the answer, as it does in a text field.
    if (ev.key === 'Enter' && target instanceof HTMLInputElement) {
      ev.preventDefault();
      target.form?.requestSubmit();
      return;
    }
    if (q.type === 'single' && /^[1-9]$/.test(ev.key) && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
      const input = element.querySelectorAll<HTMLInputElement>('.choices input')[Number(ev.key) - 1];
      if (input && !(target instanceof HTMLInputElement && target.type === 'text')) {
        input.checked = true;
        input.focus();
        ev.preventDefault();
      }
    }
  });

  const all = (): NodeListOf<HTMLInputElement | HTMLTextAreaElement> => element.querySelectorAll('input, textarea');
  return {
    element,
    read() {
      const r = readResponse();
      if (typeof r === 'string') return r;
      const out: { response: unknown; intensity?: number; text?: string } = { response: r };
      if (intensity) {
        const v = intensity.value();
        if (v === undefined) return t('sayIntensity');
        out.intensity = v;
      }
      if (text && text.value.trim()) out.text = text.value.trim();
      return out;
    },
    disable: () => all().forEach((i) => (i.disabled = true)),
    enable: () => all().forEach((i) => (i.disabled = false)),
    focusFirst: () => element.querySelector<HTMLInputElement>('input')?.focus(),
    focusFirstMissing: () => {
      if (typeof readResponse() === 'string') missing()?.focus();
      else intensity?.el.querySelector('input')?.focus();
    },
  };
}
