// The mood pad: a point of valence and arousal, dragged or moved with the keys, coloured like the
// circumplex. Its marker stays where the last mood was, dimmed once something else changed the face.
import { moodAt, moodKey, moodText, moodWheel, type Mood } from '../state.js';
import { $ } from './dom.js';
import type { DemoModel } from './model.js';

export interface MoodPad {
  /** Colours the pad for the face's emotions (the face changed). */
  paint(): void;
  /** Shows the pad's point, and whether the face still shows its mood. */
  show(): void;
}

/** `use`: the pad was moved to this mood. */
export function createMoodPad(model: DemoModel, use: (mood: Mood) => void): MoodPad {
  const pad = $('#mood-pad');
  const thumb = $('#mood-thumb');
  const readout = $('#mood-readout');

  pad.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    e.preventDefault();
    pad.focus({ preventScroll: true });
    pad.setPointerCapture(e.pointerId);
    pad.classList.add('dragging');
    const move = (ev: PointerEvent): void => {
      const box = pad.getBoundingClientRect();
      use(moodAt(ev.clientX - box.left, ev.clientY - box.top, box.width, box.height));
    };
    move(e);
    const end = (): void => {
      pad.classList.remove('dragging');
      pad.removeEventListener('pointermove', move);
      pad.removeEventListener('pointerup', end);
      pad.removeEventListener('pointercancel', end);
    };
    pad.addEventListener('pointermove', move);
    pad.addEventListener('pointerup', end);
    pad.addEventListener('pointercancel', end);
  });

  pad.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const next = moodKey(model.padPoint, e.key, e.shiftKey);
    if (!next) return;
    e.preventDefault();
    use(next);
  });

  return {
    paint() {
      const wheel = moodWheel(model.labels);
      if (wheel) pad.style.setProperty('--wheel', wheel);
      else pad.style.removeProperty('--wheel');
    },
    show() {
      const { padPoint, mood } = model;
      thumb.style.left = `${((padPoint.valence + 1) / 2) * 100}%`;
      thumb.style.top = `${((1 - padPoint.arousal) / 2) * 100}%`;
      pad.classList.toggle('stale', !mood);
      const text = moodText(padPoint);
      pad.setAttribute('aria-valuenow', String(padPoint.valence));
      pad.setAttribute('aria-valuetext', mood ? text : `${text}; the sliders have changed since`);
      readout.textContent = mood ? text : 'Drag the dot, or focus the pad and use the arrow keys.';
    },
  };
}
