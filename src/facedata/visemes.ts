// The viseme set: the 15 mouth shapes of the Oculus/MPEG-4 family, in one order used by the face
// data (<viseme id>, which the reader checks against it), the speech engine's weight arrays and the
// timelines. A fact of the format, so it sits with the format's names; imports nothing.

/** The 15 visemes, each a channel of the face: silence, then consonant groups, then vowels. */
export const VISEMES = [
  'sil',
  'PP',
  'FF',
  'TH',
  'DD',
  'kk',
  'CH',
  'SS',
  'nn',
  'RR',
  'aa',
  'E',
  'ih',
  'oh',
  'ou',
] as const;

export type Viseme = (typeof VISEMES)[number];

/** A viseme's index in VISEMES, or −1 for a name that is not one. */
export const visemeIndex = (name: string): number => (VISEMES as readonly string[]).indexOf(name);
