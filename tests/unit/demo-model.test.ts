// The demo page's state (demo/page/model.ts) and the pure helpers its views use (demo/state.ts),
// in Node: what a preset or a link, a slider, a change of face and a skin tone do to it.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { getDefaultFace, parseFacedata } from '../../src/index.js';
import { DemoModel } from '../../demo/page/model.js';
import { moodWheel, shownValue, TINTS } from '../../demo/state.js';

const minimal = () => ({
  face: parseFacedata([readFileSync(new URL('../fixtures/minimal.xml', import.meta.url), 'utf8')]),
  names: ['minimal.xml'],
});

describe('DemoModel', () => {
  it('starts with the built-in face: its emotions in slider order, its actions, every key at 0', () => {
    const model = new DemoModel();
    expect(model.face).toBe(getDefaultFace());
    expect(model.labels.slice(0, 3)).toEqual(['joy', 'surprise', 'fear']);
    expect(model.actions).toEqual([...getDefaultFace().actions]);
    expect(model.keys).toContain('AU12.left');
    expect(Object.values(model.values).every((v) => v === 0)).toBe(true);
    expect(model.linkFace).toEqual({ face: 'default' });
  });

  it('shows values at its own keys, and an action slider on the one side set alone', () => {
    const model = new DemoModel();
    model.setSide('AU1', 'right');
    model.show({ joy: 60, 'AU12.left': 40, AU1: 20, 'AU1.left': 30, nonsense: 5 }, { valence: 0.5, arousal: 0 });
    expect(model.values.joy).toBe(60);
    expect(model.values['AU12.left']).toBe(40);
    expect('nonsense' in model.values).toBe(false);
    expect(model.sides.AU12).toBe('left');
    // two keys of AU1 are set: its slider stays on the side it was
    expect(model.sides.AU1).toBe('right');
    expect(model.mood).toEqual({ valence: 0.5, arousal: 0 });
    model.set('joy', 10);
    expect(model.values.joy).toBe(10);
    expect(model.mood).toBeUndefined();
  });

  it('takes a mood’s emotions and keeps the actions', () => {
    const model = new DemoModel();
    model.show({ AU12: 50, fear: 80 });
    const next = model.valuesForMood({ valence: 0.8, arousal: 0 });
    expect(next.AU12).toBe(50);
    expect(next.joy).toBeGreaterThan(0);
    expect(next.fear).toBe(0);
  });

  it('keeps the values of the keys a new face shares, drops the rest, and keeps a mood only while the values are its set', () => {
    const model = new DemoModel();
    const mood = { valence: 0.8, arousal: 0.6 };
    model.show({ ...model.valuesForMood(mood), AU12: 50 }, mood);
    model.setSide('AU12', 'left');
    model.useFace(minimal());
    expect(model.labels).toEqual(['joy']);
    expect(model.actions).toEqual([]);
    expect(Object.keys(model.values).sort()).toEqual(['joy', 'joy.left', 'joy.right']);
    expect(model.values.joy).toBeGreaterThan(0);
    expect(model.sides).toEqual({});
    // the face's one emotion still shows the mood's joy
    expect(model.mood).toEqual(mood);
    expect(model.linkFace).toEqual({});

    // back to the built-in face: the mood's other emotions are 0 there, so the face no longer shows it
    model.useFace(undefined);
    expect(model.moodValues(mood).surprise).toBeGreaterThan(0);
    expect(model.values.surprise).toBe(0);
    expect(model.mood).toBeUndefined();
  });

  it('names the person in a link, and a custom face before both', () => {
    const model = new DemoModel();
    model.person = { text: 'seed:ada', face: getDefaultFace() };
    expect(model.linkFace).toEqual({ identity: 'seed:ada' });
    model.useFace(minimal());
    expect(model.linkFace).toEqual({});
  });

  it('shows a picked colour over the named tone, and the tone over the default; a tone drops the picks of its slots', () => {
    const model = new DemoModel();
    const defaults = { skin: '#111111', hair: '#222222', iris: '#333333' };
    expect(model.shownColour('skin', defaults)).toBe('#111111');
    model.setColour('--grimace-hair', '#abcdef');
    model.setColour('--grimace-iris', '#fedcba');
    model.setSkinTone('brown');
    expect(model.shownColour('skin', defaults)).toBe(model.tone().skin);
    // brown sets skin, line and hair: the hair picked goes, the iris stays
    expect(model.themed).toEqual({ '--grimace-iris': '#fedcba' });
    expect(model.shownColour('hair', defaults)).toBe(model.tone().hair);
    expect(model.shownColour('iris', defaults)).toBe('#fedcba');
    model.setSkinTone('');
    expect(model.tone()).toEqual({});
    model.resetTheme();
    expect(model.themed).toEqual({});
    expect(model.shownColour('iris', defaults)).toBe('#333333');
  });
});

describe('slider readouts and the mood wheel', () => {
  it('reads a channel as one value, or as its two sides when they differ', () => {
    expect(shownValue({ AU12: 60 }, 'AU12')).toEqual({ text: '60 %', label: '60 %', on: true });
    expect(shownValue({ AU12: 0 }, 'AU12')).toEqual({ text: '0 %', label: '0 %', on: false });
    expect(shownValue({ AU12: 30, 'AU12.left': 60 }, 'AU12')).toEqual({
      text: 'L 60 · R 30',
      label: 'left 60 %, right 30 %',
      on: true,
    });
  });

  it('colours the pad with each tinted emotion at its angle, wrapping between the last and the first', () => {
    expect(moodWheel(['joy'])).toBeUndefined();
    expect(moodWheel(['contempt', 'joy'])).toBeUndefined();
    // joy at 90° − 7.8° = 82.2°, sadness at 90° − 207.5° = 242.5°; 0° lies 117.5° past sadness of
    // the 199.7° from sadness round to joy: 41 % sadness
    const wrap = `color-mix(in srgb, ${TINTS.sadness} 41%, ${TINTS.joy})`;
    expect(moodWheel(['sadness', 'joy'])).toBe(
      `conic-gradient(${wrap} 0deg, ${TINTS.joy} 82.2deg, ${TINTS.sadness} 242.5deg, ${wrap} 360deg)`,
    );
  });
});
