// The demo page's one state: which face shows (a custom one, a person or a built-in face), its
// channels, the values per key, the side each action slider sets, the mood pad's point and the
// theme picked. No DOM: the views read it and render, and the page's start-up module changes it.
import { type BuiltInFaceName, type Face, getDefaultFace, moodToEmotions, SKIN_TONES } from '../../src/index.js';
import {
  channelKeys,
  fromEmotionSet,
  orderLabels,
  sameValues,
  sideKey,
  type Mood,
  type Percents,
  type Side,
} from '../state.js';

/** A face of the user's own, read from Facedata files, and the files' names. */
export interface CustomFace {
  readonly face: Face;
  readonly names: string[];
}

/** The element's named tones, looked up by the name a <select> gives. */
const TONES: Readonly<Record<string, Readonly<Record<string, string | undefined>> | undefined>> = SKIN_TONES;

export class DemoModel {
  // Set by the face picker, the link and the pad; the rest changes through the methods below.
  /** The built-in face picked (the face picker, the link's `face=`): its name and the face. */
  builtIn: { name: BuiltInFaceName; face: Face } = { name: 'default', face: getDefaultFace() };
  /** The person shown (a link's `identity=`, as written there), a face made with createFace; undefined = none. */
  person: { text: string; face: Face } | undefined;
  /** Where the pad's marker is: the last mood used (dimmed once something else changed the face). */
  padPoint: Mood = { valence: 0, arousal: 0 };
  /** The face every <grimace-face> on the page shows; undefined = the built-in one. */
  #custom: CustomFace | undefined;
  /** The emotion labels, in slider order. */
  #labels: string[] = [];
  /** The action ids, in document order. */
  #actions: string[] = [];
  /** Every key the values hold: each emotion and action, and their sides (see state.ts). */
  #keys: string[] = [];
  #values: Percents = {};
  /** Which side each action's slider sets. */
  readonly #sides: Record<string, Side> = {};
  /** The mood pad's point when it was the last thing used (the emotions are its set); else undefined. */
  #mood: Mood | undefined;
  /**
   * Custom properties the user picked. They go on every face's own style, as a page author's
   * would: that beats the element's named tones (`skin="tan"`), as its documentation says.
   */
  readonly #themed: Record<string, string> = {};
  /** The named skin tone picked ('' = none). */
  #skinTone = '';

  constructor() {
    this.#useChannels(getDefaultFace());
    this.#values = Object.fromEntries(this.#keys.map((k) => [k, 0]));
  }

  // What the views read; the methods below change it.
  get custom(): CustomFace | undefined {
    return this.#custom;
  }

  get labels(): readonly string[] {
    return this.#labels;
  }

  get actions(): readonly string[] {
    return this.#actions;
  }

  get keys(): readonly string[] {
    return this.#keys;
  }

  get values(): Readonly<Percents> {
    return this.#values;
  }

  get mood(): Mood | undefined {
    return this.#mood;
  }

  get skinTone(): string {
    return this.#skinTone;
  }

  /** Which side each action's slider sets (absent: both). */
  get sides(): Readonly<Record<string, Side>> {
    return this.#sides;
  }

  /** The colours picked, by custom property. */
  get themed(): Readonly<Record<string, string>> {
    return this.#themed;
  }

  get face(): Face {
    return this.#custom?.face ?? this.person?.face ?? this.builtIn.face;
  }

  /** What a link or the snippet names: the built-in face, or the person, or nothing for a face of the user's own. */
  get linkFace(): { face?: string; identity?: string } {
    return this.#custom ? {} : this.person ? { identity: this.person.text } : { face: this.builtIn.name };
  }

  /** Takes these values for every key (a key left out is 0), from the mood `from` if any; each action's slider shows the side set. */
  show(next: Percents, from?: Mood): void {
    this.#values = Object.fromEntries(this.#keys.map((k) => [k, next[k] ?? 0]));
    this.#mood = from;
    for (const id of this.#actions) this.#sides[id] = this.#sideShowing(id);
  }

  /** One key set by hand (a slider): the mood pad no longer says what the face shows. */
  set(key: string, percent: number): void {
    this.#values[key] = percent;
    this.#mood = undefined;
  }

  /** A set the face chose itself (Random): its values at this face's keys; the sides stay. */
  showSet(set: Readonly<Record<string, number>>): void {
    this.#values = fromEmotionSet(set, this.#keys);
    this.#mood = undefined;
  }

  /** The side an action's slider sets from now on. */
  setSide(action: string, side: Side): void {
    this.#sides[action] = side;
  }

  /** The emotions of a mood, at the keys of this face. */
  moodValues(mood: Mood): Percents {
    return fromEmotionSet(moodToEmotions(mood.valence, mood.arousal), this.#labels);
  }

  /** The mood's emotion set; the actions stay as they are. */
  valuesForMood(mood: Mood): Percents {
    const kept = Object.fromEntries(channelKeys(this.#actions).map((k) => [k, this.#values[k] ?? 0]));
    return { ...this.moodValues(mood), ...kept };
  }

  /** The face changed: its channels are taken, with the values the keys they share had; the mood stays while the emotions are its set. */
  useFace(custom: CustomFace | undefined): void {
    this.#custom = custom;
    const kept = this.#values;
    this.#useChannels(this.face);
    this.#values = Object.fromEntries(this.#keys.map((k) => [k, kept[k] ?? 0]));
    for (const id of Object.keys(this.#sides)) if (!this.#actions.includes(id)) delete this.#sides[id];
    if (this.#mood && !sameValues(this.moodValues(this.#mood), this.#values, channelKeys(this.#labels)))
      this.#mood = undefined;
  }

  /** A named tone, for `tone` ('' = none), by slot. */
  tone(tone = this.#skinTone): Readonly<Record<string, string | undefined>> {
    return (tone && TONES[tone]) || {};
  }

  /** The colour a slot shows now: the picked one, else the named tone's, else the face's default. */
  shownColour(slot: string, defaults: Record<string, string>): string {
    return this.themed[`--grimace-${slot}`] ?? this.tone()[slot] ?? defaults[slot]!;
  }

  /** Picks a colour for a custom property (`--grimace-hair`); undefined drops the pick. */
  setColour(property: string, value: string | undefined): void {
    if (value === undefined) delete this.#themed[property];
    else this.#themed[property] = value;
  }

  /** Drops every colour picked and the named tone. */
  resetTheme(): void {
    for (const name of Object.keys(this.#themed)) delete this.#themed[name];
    this.setSkinTone('');
  }

  /**
   * Picks the named tone ('' = none). A tone sets skin (and some set line and hair) colours; the
   * colours picked for those slots are dropped so that the tone shows.
   */
  setSkinTone(tone: string): void {
    this.#skinTone = tone;
    for (const slot of Object.keys(this.tone(tone))) delete this.#themed[`--grimace-${slot}`];
  }

  #useChannels(face: Face): void {
    this.#labels = orderLabels(face.emotions);
    this.#actions = [...face.actions];
    this.#keys = [...channelKeys(this.#labels), ...channelKeys(this.#actions)];
  }

  /**
   * The side an action's slider had best show for values that came from elsewhere (a preset, a
   * link): the one key set alone (a wink's left), else the choice as it was.
   */
  #sideShowing(id: string): Side {
    const set = (['both', 'left', 'right'] as const).filter((side) => (this.#values[sideKey(id, side)] ?? 0) > 0);
    return set.length === 1 ? set[0]! : (this.#sides[id] ?? 'both');
  }
}
