// Small DOM helpers of the demo page's views.

export const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`demo: ${selector} is missing from index.html`);
  return el;
};

/** A 0–100 % slider (the emotion and action sliders). */
export function percentSlider(id: string): HTMLInputElement {
  const input = document.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = '0';
  input.max = '100';
  input.step = '1';
  return input;
}
