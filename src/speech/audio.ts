// The audio mouth: the 15 viseme weights from the sound itself, for a voice with no timeline (a
// microphone, WebRTC, an MP3). Pure math on an AnalyserNode's getFloatFrequencyData output (dB per
// bin, bin k at k · sampleRate / fftSize), one call per animation frame:
//   loudness  the power of the speech band (100–4000 Hz) in dB, between `floorDb` (closed) and
//             `fullDb` (open wide), opens the mouth;
//   shape     the power above 1500 Hz against the power below 1000 Hz: front vowels (ee, eh) put
//             their second formant high, rounded ones (oo, oh) keep everything low, so a bright
//             spectrum widens the mouth (E, ih), a dark one rounds it (oh, ou), between is aa;
//   smoothing the openness rises within `attack` and falls to closed within `release` seconds
//             (exponential, so fast syllables still move it), and the shape eases over 40 ms.
// It cannot tell consonants apart: the mouth only opens, closes and rounds. DOM-free.
import { checkArray } from '../core/check.js';
import { VISEMES, visemeIndex } from '../facedata/visemes.js';

/** The audio mouth's levels (dB, as getFloatFrequencyData gives them) and times (seconds). */
export interface AudioMouthOptions {
  /** Speech-band level at which the mouth starts to open. Default −65 dB. */
  readonly floorDb?: number;
  /** Speech-band level at which it is fully open. Default −20 dB. */
  readonly fullDb?: number;
  /** Time to open (95% of the way). Default 0.05 s. */
  readonly attack?: number;
  /** Time from open to closed in silence. Default 0.15 s. */
  readonly release?: number;
}

/** What createAudioMouth makes: one update per frame, and a reset for a new sound. */
export interface AudioMouth {
  /** The weights (VISEMES order, summing to 1) after `dtSeconds` more of this spectrum, written into `out`. */
  update(
    frequencyDb: Float32Array | Float64Array,
    sampleRate: number,
    dtSeconds: number,
    out: Float64Array,
  ): Float64Array;
  /** Closes the mouth at once, as before any sound. */
  reset(): void;
}

/** The defaults of AudioMouthOptions. */
export const AUDIO_MOUTH_DEFAULTS: Required<AudioMouthOptions> = Object.freeze({
  floorDb: -65,
  fullDb: -20,
  attack: 0.05,
  release: 0.15,
});

/** The bands, in Hz: the speech band for loudness, and the low and high bands whose ratio gives the shape. */
export const AUDIO_BANDS = Object.freeze({ speech: [100, 4000], low: [100, 1000], high: [1500, 4000] } as const);

/**
 * The shape scale, in dB of high-band power over low-band power: at `pivotDb` the mouth is aa,
 * `spanDb` above it fully wide, `spanDb` below fully round.
 */
export const AUDIO_SHAPE = Object.freeze({ pivotDb: -25, spanDb: 10, seconds: 0.04 });

/** Below this smoothed openness the mouth is shut (sil 1): the exponential release ends exactly. */
const SHUT = 0.02;
const WHO = 'audioMouth.update(frequencyDb, sampleRate, dtSeconds, out)';
const I = {
  sil: visemeIndex('sil'),
  aa: visemeIndex('aa'),
  E: visemeIndex('E'),
  ih: visemeIndex('ih'),
  oh: visemeIndex('oh'),
  ou: visemeIndex('ou'),
};

/** Makes an audio mouth (closed until sound comes). */
export function createAudioMouth(options: AudioMouthOptions = {}): AudioMouth {
  const o = { ...AUDIO_MOUTH_DEFAULTS, ...options };
  for (const key of ['floorDb', 'fullDb', 'attack', 'release'] as const) {
    if (typeof o[key] !== 'number' || !Number.isFinite(o[key]))
      throw new RangeError(`createAudioMouth(options): options.${key} must be a finite number, not ${String(o[key])}`);
  }
  if (!(o.fullDb > o.floorDb))
    throw new RangeError(
      `createAudioMouth(options): options.fullDb (${o.fullDb}) must be above options.floorDb (${o.floorDb})`,
    );
  if (!(o.attack > 0 && o.release > 0))
    throw new RangeError('createAudioMouth(options): options.attack and options.release must be > 0 seconds');
  // exponential time constants: 95% of the way in `attack`; from 1 down to SHUT in `release`
  const tauOpen = o.attack / 3,
    tauClose = o.release / Math.log(1 / SHUT);

  let open = 0,
    shape = 0; // smoothed openness (0…1) and roundness (−1 wide … 1 round)

  return {
    update(frequencyDb, sampleRate, dtSeconds, out) {
      if (!(frequencyDb instanceof Float32Array || frequencyDb instanceof Float64Array)) {
        throw new TypeError(
          `${WHO}: frequencyDb must be a Float32Array from AnalyserNode.getFloatFrequencyData, not ${frequencyDb === null ? 'null' : typeof frequencyDb}`,
        );
      }
      if (typeof sampleRate !== 'number' || !(sampleRate > 0) || sampleRate === Infinity)
        throw new RangeError(`${WHO}: sampleRate must be a number of Hz > 0, not ${String(sampleRate)}`);
      if (typeof dtSeconds !== 'number' || !(dtSeconds >= 0) || dtSeconds === Infinity)
        throw new RangeError(`${WHO}: dtSeconds must be a number of seconds ≥ 0, not ${String(dtSeconds)}`);
      checkArray(WHO, 'out', out, VISEMES.length, 'one weight per viseme, in VISEMES order');

      // band powers: bin k is at k · sampleRate / fftSize, and fftSize is twice the bin count
      const hzPerBin = sampleRate / (2 * frequencyDb.length);
      let speech = 0,
        low = 0,
        high = 0;
      const first = Math.max(1, Math.ceil(AUDIO_BANDS.speech[0] / hzPerBin)),
        last = Math.min(frequencyDb.length - 1, Math.floor(AUDIO_BANDS.speech[1] / hzPerBin));
      for (let k = first; k <= last; k++) {
        const db = frequencyDb[k]!;
        if (!(db > -400)) continue; // −Infinity (digital silence) and NaN carry no power
        const p = Math.pow(10, db / 10),
          f = k * hzPerBin;
        speech += p;
        if (f < AUDIO_BANDS.low[1]) low += p;
        else if (f >= AUDIO_BANDS.high[0]) high += p;
      }
      const levelDb = speech > 0 ? 10 * Math.log10(speech) : -Infinity;
      const target = Math.min(1, Math.max(0, (levelDb - o.floorDb) / (o.fullDb - o.floorDb)));

      open += (target - open) * (1 - Math.exp(-dtSeconds / (target > open ? tauOpen : tauClose)));
      if (target > 0 && low + high > 0) {
        // the shape follows only while there is sound: a closing mouth keeps the shape it had
        const ratioDb = 10 * Math.log10((high + 1e-30) / (low + 1e-30));
        const round = Math.min(1, Math.max(-1, (AUDIO_SHAPE.pivotDb - ratioDb) / AUDIO_SHAPE.spanDb));
        shape += (round - shape) * (1 - Math.exp(-dtSeconds / AUDIO_SHAPE.seconds));
      }

      const a = open <= SHUT ? 0 : (open - SHUT) / (1 - SHUT);
      const rounded = Math.max(0, shape),
        wide = Math.max(0, -shape);
      out.fill(0);
      out[I.sil] = 1 - a;
      out[I.aa] = a * (1 - rounded - wide);
      // wide open is E, barely open ih; round and open is oh, round and barely open ou
      out[I.oh] = a * rounded * a;
      out[I.ou] = a * rounded * (1 - a);
      out[I.E] = a * wide * a;
      out[I.ih] = a * wide * (1 - a);
      return out;
    },
    reset() {
      open = 0;
      shape = 0;
    },
  };
}
