// The inspector's section for an overlay (an image over the face, the hair): where it goes, its
// size and tint, and its picture.
import type { FaceDefinition } from '../../../src/index.js';
import { LIMITS } from '../../../src/tools.js';
import type { Selection } from '../selection.js';
import { getIn, overlayPaths, setIn } from '../edits.js';
import { type Field, type Path, FieldError, colorFields, numberField, readonlyField } from '../fields.js';
import { h } from '../dom.js';
import { overlayFileName, readImage } from '../io.js';
import type { Section, SectionContext } from './section.js';

/** An overlay, and a button that replaces its image with a file. */
export function overlaySections(
  def: FaceDefinition,
  sel: Extract<Selection, { kind: 'overlay' }>,
  { edit }: SectionContext,
): Section[] {
  // An image over the face (the hair): where it goes, its size and tint, and its picture,
  // which "Replace image…" swaps for a file from disk (kept in the face as a data: URL
  // until it is saved: saving writes it as a file of its own next to the Facedata).
  const { overlay: o, path: p } = overlayPaths(def)[sel.index]!;
  const shown = (d: FaceDefinition): string => {
    const now = overlayPaths(d)[sel.index]?.overlay,
      u = now?.url ?? '';
    return u.startsWith('data:')
      ? `${u.slice(5, u.search(/[;,]/))} from a file (saved as ${overlayFileName(now!)})`
      : u;
  };
  return [
    {
      title: `Overlay ${o.id}`,
      fields: [
        readonlyField('image', shown),
        numberField('x', [...p, 'x']),
        numberField('y', [...p, 'y']),
        numberField('scale', [...p, 'scale'], 0.05),
        numberField('alpha', [...p, 'alpha'], 0.05),
        optionalNumber('width', [...p, 'width']),
        optionalNumber('height', [...p, 'height']),
        ...(o.tint ? colorFields('tint', [...p, 'tint']) : []),
      ],
      extra: () => {
        const input = h('input', {
          type: 'file',
          id: `overlay-file-${sel.index}`,
          accept: '.svg,.png,image/svg+xml,image/png',
          class: 'visually-hidden',
        });
        input.addEventListener('change', () => {
          const file = input.files?.[0];
          input.value = '';
          if (!file) return;
          void readImage(file, ['image/svg+xml', 'image/png']).then(
            (url) => edit(`replace ${o.id} image`, (d) => setIn(d, [...p, 'url'], url)),
            (e: unknown) =>
              edit(`replace ${o.id} image`, () => {
                throw e instanceof Error ? e : new Error(String(e));
              }),
          );
        });
        return h(
          'div',
          { class: 'row' },
          h('label', { class: 'button', for: `overlay-file-${sel.index}` }, 'Replace image…'),
          input,
        );
      },
    },
  ];
}

/** A number that may be left out (empty): an overlay's width and height (its natural size without them). */
function optionalNumber(label: string, path: Path): Field {
  return {
    label,
    type: 'number',
    step: 1,
    get: (d) => (getIn(d, path) as number | undefined) ?? '',
    set: (d, v) => {
      const text = String(v).trim();
      if (text === '') return setIn(d, path, undefined);
      const n = Number(text);
      if (!(n > 0) || n > LIMITS.magnitude)
        throw new FieldError(
          `"${text}" is not a size: type a number above 0 (face units), or leave it empty for the image's own size`,
        );
      return setIn(d, path, n);
    },
  };
}
