// Study files for the tests: the shipped example, and a small one of each question type.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { STUDY_DIR } from '../../src/paths.js';

export const EXAMPLE_PATH = join(STUDY_DIR, 'examples/grimace-2009.json');
export const EXAMPLE = readFileSync(EXAMPLE_PATH, 'utf8');

/** A short study: three faces and one check, one label each, an intensity and a comment. */
export function smallStudy(overrides: Record<string, unknown> = {}): string {
  return JSON.stringify(
    {
      id: 'small',
      title: 'A small study',
      consent: { text: 'You will see four faces.\n\nWe store your answers under a random id.' },
      demographics: [{ id: 'age', label: 'Age', type: 'number', min: 16, max: 120, required: true }],
      question: { type: 'single', labels: ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'] },
      intensity: { min: 1, max: 5 },
      freeText: { maxLength: 100 },
      stimuli: [
        { id: 'joy-75', emotions: { joy: 0.75 } },
        { id: 'fear-100', emotions: { fear: 1 }, fade: 0.3 },
        { id: 'joy+surprise', emotions: { joy: 0.75, surprise: 0.75 } },
      ],
      attentionChecks: [{ id: 'check', after: 2, prompt: 'Attention check: choose anger.', answer: 'anger' }],
      end: { completionCode: 'C0DE' },
      ...overrides,
    },
    null,
    2,
  );
}
