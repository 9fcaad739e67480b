// Redrawing from markup without replacing the DOM: the new markup is parsed once, then copied
// onto the elements already shown, attribute by attribute, so a drag that moves a few paths
// changes a few `d` attributes (and the browser restyles only those) instead of rebuilding
// the whole drawing every frame.

const template = document.createElement('template');

/** Makes `target`'s children equal to the SVG markup `markup` (the children of an <svg>). */
export function patchSvg(target: Element, markup: string): void {
  template.innerHTML = `<svg xmlns="http://www.w3.org/2000/svg">${markup}</svg>`;
  const source = template.content.firstElementChild!;
  patchChildren(target, source);
}

function patchChildren(target: Element, source: Element): void {
  const a = target.children,
    b = source.children;
  // the same shape: patch in place; otherwise take the new children
  if (a.length !== b.length) {
    target.replaceChildren(...[...b]);
    return;
  }
  if (target.childElementCount === 0 && target.textContent !== source.textContent)
    target.textContent = source.textContent;
  for (let i = 0; i < b.length; i++) {
    const x = a[i]!,
      y = b[i]!;
    if (x.tagName !== y.tagName) {
      x.replaceWith(y.cloneNode(true));
      continue;
    }
    patchAttributes(x, y);
    patchChildren(x, y);
  }
}

function patchAttributes(x: Element, y: Element): void {
  for (const attr of [...x.attributes]) if (!y.hasAttribute(attr.name)) x.removeAttribute(attr.name);
  for (const attr of y.attributes) if (x.getAttribute(attr.name) !== attr.value) x.setAttribute(attr.name, attr.value);
}
