// The share link: the page's hash says what the face shows (its face or person, the values, the
// mood pad's point, the exaggeration), written at every change and read at start and on a
// hashchange (demo/state.ts reads and writes its text).
import { BUILT_IN_FACES, type BuiltInFaceName } from '../../src/index.js';
import { active, channelKeys, formatLink, parseLink, sameValues, type Mood, type Percents } from '../state.js';
import type { FacePicker } from './face-picker.js';
import type { CustomFace, DemoModel } from './model.js';
import type { StageControls } from './stage.js';

export interface Link {
  /** Shows what a share link holds, fading over `fadeTime` seconds. */
  read(hash: string, fadeTime: number): void;
  /** Writes the link for what the page shows into the address bar (no history entry). */
  write(): void;
}

export interface LinkParts {
  readonly faces: FacePicker;
  readonly stage: StageControls;
  /** Shows an expression, fading over `fadeTime` seconds; `from` is the mood it came from. */
  apply(values: Percents, fadeTime: number, from?: Mood): void;
  /** The face changed in the model, for the page to show it. */
  showFace(custom: CustomFace | undefined): void;
}

export function createLink(model: DemoModel, { faces, stage, apply, showFace }: LinkParts): Link {
  function read(hash: string, fadeTime: number): void {
    const link = parseLink(hash, model.keys);
    // The link's face first (its channels are the ones the values name); a name that is not a
    // built-in face is ignored. A face of the user's own stays.
    const name = (BUILT_IN_FACES as readonly string[]).includes(link.face ?? 'default')
      ? ((link.face ?? 'default') as BuiltInFaceName)
      : 'default';
    // A person (identity=) is made first, then shown; one that names no one leaves the face as it was.
    if (!model.custom && link.identity && link.identity !== model.person?.text) {
      void faces.pickPerson(link.identity).then((ok) => {
        if (ok) read(hash, fadeTime);
      });
      return;
    }
    if (!model.custom && !link.identity && model.person) {
      model.person = undefined;
      showFace(undefined);
    }
    if (!model.custom && !model.person && name !== model.builtIn.name) {
      void faces.pickBuiltIn(name).then((ok) => {
        if (ok) read(hash, fadeTime);
      });
      return;
    }
    stage.setExaggeration(link.exaggeration, fadeTime);
    let next = link.values;
    let from: Mood | undefined;
    if (link.mood) {
      model.padPoint = link.mood;
      const moodValues = model.moodValues(link.mood);
      // A link with a mood and no emotions (typed by hand: #mood=0.6,-0.2) shows the mood's set.
      if (active(next, channelKeys(model.labels)).length === 0) next = { ...next, ...moodValues };
      // The pad says what the face shows only while the emotions are its set.
      if (sameValues(moodValues, next, channelKeys(model.labels))) from = link.mood;
    }
    apply(next, fadeTime, from);
  }

  return {
    read,
    write() {
      const hash = formatLink(
        { ...model.linkFace, values: model.values, mood: model.mood, exaggeration: stage.exaggeration() },
        model.keys,
      );
      if (hash !== location.hash && !(hash === '' && location.hash === '')) {
        history.replaceState(null, '', hash || location.pathname + location.search);
      }
    },
  };
}
