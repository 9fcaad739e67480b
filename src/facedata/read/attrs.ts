// Typed access to one element's attributes: numbers, booleans and colours as Facedata writes
// them. A bad value is reported at the element and replaced by the fallback.

import type { Color } from '../types.js';
import { COLOR_FORMS, parseBoolean, parseColor, parseNumber, trimXmlSpace } from '../values.js';
import { LIMITS, type XmlElement } from '../xml.js';
import { quote } from '../errors.js';

const BLACK: Color = { rgb: 0 };

/** Shows an attribute value in a message without letting a huge one swamp it. */
export const show = (value: string): string => quote(value);

export interface Reporter {
  report(el: XmlElement, message: string): void;
}

export class Attrs {
  constructor(
    private readonly el: XmlElement,
    private readonly reporter: Reporter,
  ) {}

  has(name: string): boolean {
    return this.el.attrs.has(name);
  }

  str(name: string): string | undefined {
    return this.el.attrs.get(name);
  }

  num(name: string, fallback = 0): number {
    const text = this.str(name);
    if (text === undefined) return fallback;
    const value = parseNumber(trimXmlSpace(text));
    if (value === undefined) this.reporter.report(this.el, `attribute ${name}=${show(text)} is not a number`);
    else if (Math.abs(value) > LIMITS.magnitude) {
      this.reporter.report(
        this.el,
        `attribute ${name}=${show(text)} is out of range: numbers must lie within ±${LIMITS.magnitude}`,
      );
      return fallback;
    }
    return value ?? fallback;
  }

  bool(name: string, fallback = false): boolean {
    const text = this.str(name);
    if (text === undefined) return fallback;
    const value = parseBoolean(trimXmlSpace(text));
    if (value === undefined) this.reporter.report(this.el, `attribute ${name}=${show(text)} is not true or false`);
    return value ?? fallback;
  }

  color(name: string, fallback: Color = BLACK): Color {
    const text = this.str(name);
    if (text === undefined) return fallback;
    const value = parseColor(trimXmlSpace(text));
    if (value === undefined)
      this.reporter.report(this.el, `attribute ${name}=${show(text)} is not a colour (${COLOR_FORMS})`);
    return value ?? fallback;
  }
}
