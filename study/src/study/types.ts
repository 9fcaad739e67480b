// The study file as the rest of the kit sees it: read, checked, with defaults filled in.
// Emotion sets are the library's shape ({ joy: 0.75 }), so stimuli go to <grimace-face> as they are.

export type EmotionSet = Record<string, number>;

/**
 * A face: a built-in one by name (the library's BUILT_IN_FACES; the file's "builtin" means
 * "default"), Facedata files beside the study file, loaded in order as one face, or a person
 * of the built-in face (the file's `identity`, read into its short code: identity.ts).
 */
export type FaceSource =
  { readonly builtin: string } | { readonly facedata: readonly string[] } | { readonly identity: string };

/** How a participation ended: every trial answered, too many attention checks failed, or consent declined. */
export type Outcome = 'complete' | 'failedChecks' | 'declined';

export type QuestionType = 'single' | 'multiple' | 'rating';

export interface Scale {
  readonly min: number;
  readonly max: number;
  readonly minText?: string;
  readonly maxText?: string;
}

export interface Question {
  readonly type: QuestionType;
  readonly prompt: string;
  readonly labels: readonly string[];
  /** Label → the text shown for it (every label has one). */
  readonly labelText: Readonly<Record<string, string>>;
  /** The rating scale ("rating" only; 0–4 by default). */
  readonly scale: Scale;
}

export interface Demographic {
  readonly id: string;
  readonly label: string;
  readonly type: 'text' | 'number' | 'choice';
  readonly options?: readonly string[];
  readonly min?: number;
  readonly max?: number;
  readonly required: boolean;
}

export interface Stimulus {
  readonly id: string;
  readonly emotions: EmotionSet;
  /** [valence, arousal], shown through the element's `mood` when `emotions` is empty. */
  readonly mood?: readonly [number, number];
  readonly exaggeration: number;
  readonly face: FaceSource;
  readonly size: number;
  /** Seconds; 0 = a still face. */
  readonly fade: number;
  readonly repeat: number;
  readonly block?: string;
  /** Timed presentation (milliseconds): see Timing. */
  readonly timing: Timing;
  /** A practice trial: shown first, recorded, left out of the results. */
  readonly practice: boolean;
  /** Shown only in this between-subject condition. */
  readonly condition?: string;
}

/** Milliseconds of a trial's parts: blank (iti), fixation cross, face (exposure: until answered when absent), mask. */
export interface Timing {
  readonly iti: number;
  readonly fixation: number;
  readonly exposure?: number;
  readonly mask: number;
}

export interface AttentionCheck {
  readonly id: string;
  readonly after: number;
  readonly prompt: string;
  readonly answer: string;
  readonly emotions: EmotionSet;
  readonly face: FaceSource;
  readonly size: number;
}

export interface Study {
  readonly id: string;
  readonly title: string;
  readonly description: string;
  readonly consent: {
    readonly text: string;
    readonly agree: string;
    readonly decline: string;
    readonly declined: string;
  };
  /** The URL parameters a panel's link carries, stored with the participant. */
  readonly panel: { readonly params: readonly string[] };
  readonly demographics: readonly Demographic[];
  readonly question: Question;
  readonly intensity?: Scale & { readonly prompt: string };
  readonly freeText?: { readonly prompt: string; readonly maxLength: number };
  readonly stimuli: readonly Stimulus[];
  readonly order: {
    readonly randomize: boolean;
    readonly seed: string;
    readonly blocks: readonly string[];
    readonly shuffleBlocks: boolean;
    readonly counterbalance: 'none' | 'latin';
  };
  /** Between-subject conditions (empty: none). */
  readonly conditions: readonly string[];
  /** The page's language (BCP 47). */
  readonly lang: string;
  /** Every fixed text of the participant page, by key (texts.ts: the English defaults, then the file's). */
  readonly texts: Readonly<Record<string, string>>;
  readonly attentionChecks: readonly AttentionCheck[];
  readonly end: {
    readonly text: string;
    /** Completion codes per outcome (`completionCode` in the file is `codes.complete`). */
    readonly codes: Partial<Readonly<Record<Outcome, string>>>;
    readonly allowedFailedChecks: number;
    /** A URL template: {code}, {outcome}, {PARAM} per panel parameter. */
    readonly redirect?: string;
    readonly redirectText: string;
  };
}

/**
 * One face shown to one participant, at one position of their sequence: what a stimulus says
 * about the face (an attention check gives the same, with a still face at exaggeration 1).
 */
export interface Trial extends Pick<
  Stimulus,
  'emotions' | 'mood' | 'exaggeration' | 'face' | 'size' | 'fade' | 'block' | 'timing'
> {
  readonly position: number;
  /** Opaque: what the page sends back to say which trial it answers (never the stimulus id). */
  readonly token: string;
  readonly kind: 'stimulus' | 'check';
  /** The stimulus's or attention check's id. */
  readonly stimulusId: string;
  /** Which showing of a repeated stimulus this is (1-based). */
  readonly repetition: number;
  /** An attention check's own instruction (replaces the question's prompt). */
  readonly prompt?: string;
  readonly practice?: true;
}
