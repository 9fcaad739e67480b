// When the `emotions` and `mood` attributes arrive at the face, and when the element says so.
// The attributes wait for a face that is loading (it may know other names), and an emotion
// set given through the API since stays; while several steps arrive at one expression (the
// first connection, a face that has loaded) one `emotionset` is held and said after the
// face's `loadcomplete`.
import type { Grimace } from './grimace.js';
import { parseEmotions, parseMood } from './emotions-attr.js';

/** Reports a bad value of the attribute `name` (once per value). */
type Report = (name: 'emotions' | 'mood', e: unknown) => void;

export interface EmotionsController {
  /** The page set the emotions through the API: a face that loads keeps them. */
  api(): void;
  /**
   * Applies the attributes to the face; a bad one is reported and changes nothing. Absent
   * attributes mean neutral when one was removed (`removed`), and leave the face alone
   * otherwise (a face that has just loaded keeps what setEmotion() gave it).
   */
  apply(grimace: Grimace, fadeTime: number, removed?: boolean): void;
  /** Applies attributes that waited for a load that ended otherwise (dropped, or a face set). */
  retry(grimace: Grimace): void;
  /** A face has loaded (or failed to): the attributes apply to it, before its loadcomplete. */
  loaded(grimace: Grimace, ok: boolean): void;
  /** Holds the emotionset events until release(). */
  hold(): void;
  /** Stops holding: the last emotionset held, if any. */
  release(): Event | null | undefined;
  /** Dispatches `event` through `send`, or holds it. */
  dispatch(event: Event, send: (event: Event) => boolean): boolean;
}

/** The controller of `host`'s `emotions` and `mood` attributes. */
export function emotionsController(host: Element, report: Report): EmotionsController {
  /** The attributes wait for a face that is loading. */
  let deferred = false;
  /** The emotions were last set through the API (setEmotion, setMood, …), not the attributes. */
  let byApi = false;
  /** The last emotionset held (null: none yet; undefined: not holding). */
  let held: Event | null | undefined;
  /** The events held are released by the loaded face's loadcomplete. */
  let untilLoad = false;

  const c: EmotionsController = {
    api() {
      byApi = true;
    },
    apply(grimace, fadeTime, removed) {
      byApi = false; // the attribute is the latest word now
      deferred = !grimace.isReady();
      if (deferred) return;
      const text = host.getAttribute('emotions');
      const mood = host.getAttribute('mood');
      if (text === null && mood === null && !removed) return;
      try {
        const set = parseEmotions(text ?? '');
        if (Object.keys(set).length > 0 || !mood?.trim()) {
          grimace.setEmotion(set, fadeTime);
          return;
        }
      } catch (e) {
        report('emotions', e);
        return;
      }
      // The emotion set is empty: the mood shows (a bad one was reported when it was set).
      try {
        const [valence, arousal] = parseMood(mood);
        grimace.setMood(valence, arousal, fadeTime);
      } catch (e) {
        report('mood', e);
      }
    },
    retry(grimace) {
      if (deferred && grimace.isReady()) c.apply(grimace, 0, true);
    },
    loaded(grimace, ok) {
      // Applied before the loaded face's loadcomplete, its emotionset is said after it.
      if (ok && held === undefined) {
        held = null;
        untilLoad = true;
      }
      if (deferred && byApi)
        deferred = false; // an API call came after the attribute: it stays
      else if (deferred) c.apply(grimace, 0, true);
      else if (ok && !byApi) c.apply(grimace, 0);
    },
    hold() {
      held = null;
    },
    release() {
      const event = held;
      held = undefined;
      return event;
    },
    dispatch(event, send) {
      if (held !== undefined && event.type === 'emotionset') {
        held = event;
        return true;
      }
      if (untilLoad && event.type === 'loadcomplete') {
        untilLoad = false;
        const last = c.release();
        const result = send(event);
        if (last) send(last);
        return result;
      }
      return send(event);
    },
  };
  return c;
}
