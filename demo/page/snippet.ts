// The export card's snippet: the HTML and the JavaScript call that reproduce the face, and its
// Copy button.
import { active, channelKeys, snippet } from '../state.js';
import { $ } from './dom.js';
import type { DemoModel } from './model.js';

export interface Snippet {
  show(): void;
}

/** What the snippet says beside the model: the settings of the page's controls. */
export interface SnippetSettings {
  debug(): boolean;
  /** Seconds. */
  fade(): number;
  /** Percent. */
  exaggeration(): number;
}

export function createSnippet(model: DemoModel, settings: SnippetSettings): Snippet {
  const code = $('#snippet code');
  const copyButton = $<HTMLButtonElement>('#copy');
  copyButton.addEventListener('click', async () => {
    const text = code.textContent ?? '';
    try {
      await navigator.clipboard.writeText(text);
    } catch {
      const range = document.createRange();
      range.selectNodeContents(code);
      getSelection()?.removeAllRanges();
      getSelection()?.addRange(range);
      document.execCommand('copy');
    }
    copyButton.textContent = 'Copied';
    setTimeout(() => (copyButton.textContent = 'Copy'), 1500);
  });

  function theme() {
    // setMood sets emotions only: the snippet offers it only when the face is the mood's set alone.
    const moodOnly =
      model.mood && active(model.values, channelKeys(model.actions)).length === 0 ? model.mood : undefined;
    return {
      properties: { ...model.themed },
      skin: model.skinTone || undefined,
      debug: settings.debug(),
      fade: settings.fade(),
      ...model.linkFace,
      exaggeration: settings.exaggeration(),
      mood: moodOnly,
    };
  }

  return {
    show() {
      code.textContent = snippet(model.values, model.keys, theme());
    },
  };
}
