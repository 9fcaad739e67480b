// The element's own stylesheet in its shadow root: its default size, and [hidden].

const CSS =
  ':host{display:inline-block;width:300px;height:360px;vertical-align:middle;overflow:hidden}:host([hidden]){display:none}';

let sheet: CSSStyleSheet | undefined;
export function styleInto(root: ShadowRoot): void {
  if (typeof CSSStyleSheet === 'function' && 'adoptedStyleSheets' in root) {
    try {
      if (!sheet) {
        sheet = new CSSStyleSheet();
        sheet.replaceSync(CSS);
      }
      root.adoptedStyleSheets = [sheet];
      return;
    } catch {
      // no constructable stylesheets: fall through to a <style> element
    }
  }
  const style = root.ownerDocument.createElement('style');
  style.textContent = CSS;
  root.appendChild(style);
}
