// The demo's pure helpers (demo/state.ts), in Node: the hash, the snippet, the presets.
import { describe, expect, it } from 'vitest';
import {
  describe as describeValues, emotionsAttribute, formatHash, orderLabels, parseHash, presets, slug, snippet, themeDefaults,
} from '../../demo/state.js';

const LABELS = orderLabels(['joy', 'sadness', 'surprise', 'fear', 'anger', 'disgust']);

describe('demo state', () => {
  it('orders the sliders joy, surprise, fear, sadness, disgust, anger, then unknown labels', () => {
    expect(LABELS).toEqual(['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger']);
    expect(orderLabels(['zest', 'anger', 'awe'])).toEqual(['anger', 'zest', 'awe']);
  });

  it('round-trips the hash, clamping and ignoring what the face does not know', () => {
    const values = parseHash('#joy=75&surprise=50', LABELS);
    expect(values).toEqual({ joy: 75, surprise: 50, fear: 0, sadness: 0, disgust: 0, anger: 0 });
    expect(formatHash(values, LABELS)).toBe('#joy=75&surprise=50');
    expect(parseHash('#JOY=120&fear=-3&awe=50&anger=33.6%&sadness=x', LABELS))
      .toEqual({ joy: 100, surprise: 0, fear: 0, sadness: 0, disgust: 0, anger: 34 });
    expect(formatHash(parseHash('', LABELS), LABELS)).toBe('');
  });

  it('describes, names and formats an expression', () => {
    const values = { joy: 75, surprise: 50 };
    expect(describeValues(values, LABELS)).toBe('joy 75%, surprise 50%');
    expect(describeValues({}, LABELS)).toBe('neutral');
    expect(slug(values, LABELS)).toBe('joy75-surprise50');
    expect(emotionsAttribute(values, LABELS)).toBe('joy:0.75 surprise:0.5');
  });

  it('writes the HTML and the JavaScript call that reproduce the face', () => {
    expect(snippet({ anger: 100 }, LABELS, { properties: { '--grimace-hair': '#222222' }, skin: 'tan', fade: 0.6 })).toBe([
      '<!-- HTML -->',
      '<grimace-face emotions="anger:1" skin="tan" style="--grimace-hair: #222222"></grimace-face>',
      '',
      '// JavaScript (fading over 0.6 s)',
      "const face = document.querySelector('grimace-face');",
      'face.setEmotion({ anger: 1 }, 0.6);',
    ].join('\n'));
    expect(snippet({}, LABELS, { properties: {} })).toContain('<grimace-face></grimace-face>');
    expect(snippet({}, LABELS, { properties: {} })).toContain('face.resetEmotion();');
  });

  it('has the six primaries and their fifteen pairwise blends as presets', () => {
    const list = presets(LABELS);
    expect(list).toHaveLength(21);
    expect(list.filter((p) => p.primary).map((p) => p.name)).toEqual(LABELS);
    expect(list[6]).toMatchObject({ name: 'joy + surprise', values: { joy: 100, surprise: 100, fear: 0 } });
  });

  it('finds the themable colours of a face definition with their defaults', () => {
    const def = { features: [{ color: { rgb: 0x3b2a20, theme: 'line' }, fills: [{ color: { rgb: 0xf4c9a6, theme: 'skin' } }] }],
      overlays: [{ tint: { rgb: 0x5a3825, theme: 'hair' } }, { color: { rgb: 0 } }] };
    expect(themeDefaults(def)).toEqual({ line: '#3b2a20', skin: '#f4c9a6', hair: '#5a3825' });
  });
});
