// Which face the element's `facedata`, `identity` and `face` attributes ask for (chooseFace):
// facedata wins over identity, which wins over face; blank values count as absent.
import { describe, expect, it } from 'vitest';
import { chooseFace } from '../../src/element/face-source.js';

/** The choice for these attribute values (absent ones: null). */
const choose = (values: Partial<Record<'facedata' | 'identity' | 'face', string>>) =>
  chooseFace((name) => values[name] ?? null);

describe('chooseFace', () => {
  it('takes the Facedata URLs over an identity and a face, one space between them', () => {
    expect(choose({ facedata: '  a.xml\n\tb.xml ', identity: 'ada', face: 'rosa' })).toEqual([
      'facedata',
      'a.xml b.xml',
    ]);
  });

  it('takes the identity, trimmed, over a face when facedata is absent or blank', () => {
    expect(choose({ identity: ' seed:ada ', face: 'rosa' })).toEqual(['identity', 'seed:ada']);
    expect(choose({ facedata: ' \n ', identity: 'jaw:-0.2 hair:bun' })).toEqual(['identity', 'jaw:-0.2 hair:bun']);
  });

  it('takes the built-in face by name when neither facedata nor identity is given', () => {
    expect(choose({ facedata: '', identity: '  ', face: ' rosa ' })).toEqual(['face', 'rosa']);
    expect(choose({ face: 'ada' })).toEqual(['face', 'ada']);
  });

  it('shows the default face for no face, a blank one, or a name that is not a built-in face', () => {
    expect(choose({})).toEqual(['face', 'default']);
    expect(choose({ face: ' ' })).toEqual(['face', 'default']);
    expect(choose({ face: 'no-such-face' })).toEqual(['face', 'default']);
  });
});
