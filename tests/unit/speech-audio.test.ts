// The audio mouth (src/speech/audio.ts) on synthetic spectra, as AnalyserNode.getFloatFrequencyData
// gives them: louder opens wider, silence closes within the release time, a quiet room stays shut,
// low-heavy spectra round the mouth and high-heavy ones widen it; and on generated audio run through
// the analyser's own arithmetic (Blackman window, FFT / fftSize, dB), so the default levels fit it.
import { describe, expect, it } from 'vitest';
import { AUDIO_MOUTH_DEFAULTS, createAudioMouth } from '../../src/speech/audio.js';
import { VISEMES, visemeIndex } from '../../src/facedata/visemes.js';

const RATE = 48_000,
  BINS = 1024,
  HZ = RATE / (2 * BINS),
  FRAME = 1 / 60;
const at = (v: string): number => visemeIndex(v);

/** A spectrum of `db` per bin from `fromHz` to `toHz` (several bands may be given), −120 dB elsewhere. */
function spectrum(...bands: [fromHz: number, toHz: number, db: number][]): Float32Array {
  const s = new Float32Array(BINS).fill(-120);
  for (const [from, to, db] of bands) for (let k = Math.ceil(from / HZ); k <= Math.floor(to / HZ); k++) s[k] = db;
  return s;
}

/** The weights after `seconds` of frames of one spectrum. */
function feed(
  mouth: ReturnType<typeof createAudioMouth>,
  s: Float32Array,
  seconds: number,
  out = new Float64Array(VISEMES.length),
): Float64Array {
  for (let t = 0; t < seconds - 1e-9; t += FRAME) mouth.update(s, RATE, FRAME, out);
  return out;
}

const openness = (w: Float64Array): number => 1 - w[at('sil')]!;
const sum = (w: Float64Array): number => w.reduce((a, b) => a + b, 0);

describe('createAudioMouth().update', () => {
  it('opens wider the louder the speech band, with weights that sum to 1', () => {
    const levels = [-90, -75, -65, -55].map((db) => feed(createAudioMouth(), spectrum([300, 3000, db]), 0.5));
    const open = levels.map(openness);
    expect(open[0]).toBe(0);
    for (let i = 1; i < open.length; i++) expect(open[i]!).toBeGreaterThan(open[i - 1]! + 0.1);
    for (const w of levels) expect(sum(w)).toBeCloseTo(1, 12);
  });

  it('closes fully within the release time of silence, and not at once', () => {
    const mouth = createAudioMouth(),
      out = new Float64Array(VISEMES.length);
    feed(mouth, spectrum([200, 3500, -50]), 0.5, out);
    expect(openness(out)).toBeGreaterThan(0.8);
    const silence = new Float32Array(BINS).fill(-Infinity);
    const release = AUDIO_MOUTH_DEFAULTS.release;
    feed(mouth, silence, release / 3, out);
    expect(openness(out)).toBeGreaterThan(0.1);
    feed(mouth, silence, release - release / 3 + FRAME, out);
    expect(out[at('sil')]).toBe(1);
    expect(sum(out)).toBe(1);
  });

  it('stays shut for a quiet room’s noise below the floor', () => {
    expect(feed(createAudioMouth(), spectrum([20, 20_000, -100]), 1)[at('sil')]).toBe(1);
  });

  it('opens within the attack time', () => {
    const out = feed(createAudioMouth(), spectrum([200, 3500, -50]), AUDIO_MOUTH_DEFAULTS.attack + FRAME);
    const full = feed(createAudioMouth(), spectrum([200, 3500, -50]), 1);
    expect(openness(out)).toBeGreaterThan(0.9 * openness(full));
  });

  it('rounds the mouth for a low-heavy spectrum and widens it for a high-heavy one', () => {
    const low = feed(createAudioMouth(), spectrum([150, 900, -50]), 0.5);
    const high = feed(createAudioMouth(), spectrum([150, 900, -75], [1800, 3600, -52]), 0.5);
    const round = (w: Float64Array): number => w[at('oh')]! + w[at('ou')]!;
    const wide = (w: Float64Array): number => w[at('E')]! + w[at('ih')]!;
    expect(round(low)).toBeGreaterThan(0.5);
    expect(wide(low)).toBe(0);
    expect(wide(high)).toBeGreaterThan(0.5);
    expect(round(high)).toBe(0);
    // in between (high band 25 dB under the low one, as an open vowel's), the open aa
    const mid = feed(createAudioMouth(), spectrum([150, 900, -50], [1500, 4000, -80]), 0.5);
    expect(mid[at('aa')]).toBeGreaterThan(Math.max(round(mid), wide(mid)));
  });

  it('keeps its shape while it closes, and reset() shuts it at once', () => {
    const mouth = createAudioMouth(),
      out = new Float64Array(VISEMES.length);
    feed(mouth, spectrum([150, 900, -50]), 0.5, out);
    feed(mouth, new Float32Array(BINS).fill(-Infinity), 0.05, out);
    expect(out[at('oh')]! + out[at('ou')]!).toBeCloseTo(openness(out), 4);
    mouth.reset();
    expect(mouth.update(new Float32Array(BINS).fill(-Infinity), RATE, FRAME, out)[at('sil')]).toBe(1);
  });

  it('refuses wrong arguments with the argument named', () => {
    const mouth = createAudioMouth(),
      out = new Float64Array(VISEMES.length),
      s = spectrum();
    expect(() => mouth.update([0, 1] as unknown as Float32Array, RATE, FRAME, out)).toThrow(
      /frequencyDb must be a Float32Array/,
    );
    expect(() => mouth.update(s, 0, FRAME, out)).toThrow(RangeError);
    expect(() => mouth.update(s, RATE, -1, out)).toThrow(/dtSeconds must be a number of seconds ≥ 0, not -1/);
    expect(() => mouth.update(s, RATE, FRAME, new Float64Array(3))).toThrow(TypeError);
    expect(() => createAudioMouth({ floorDb: -20, fullDb: -40 })).toThrow(RangeError);
  });
});

describe('createAudioMouth on generated audio, through the analyser’s arithmetic', () => {
  /** getFloatFrequencyData of one block (no smoothing): Blackman window, DFT / fftSize, dB; up to 5 kHz. */
  function analyse(samples: Float64Array): Float32Array {
    const n = samples.length,
      out = new Float32Array(n / 2).fill(-Infinity);
    for (let k = 1; (k * RATE) / n <= 5000; k++) {
      let re = 0,
        im = 0;
      for (let i = 0; i < n; i++) {
        const w = 0.42 - 0.5 * Math.cos((2 * Math.PI * i) / n) + 0.08 * Math.cos((4 * Math.PI * i) / n);
        re += samples[i]! * w * Math.cos((2 * Math.PI * k * i) / n);
        im -= samples[i]! * w * Math.sin((2 * Math.PI * k * i) / n);
      }
      out[k] = 20 * Math.log10(Math.hypot(re, im) / n);
    }
    return out;
  }
  /** A vowel-like tone: harmonics of 150 Hz up to 4 kHz falling 6 dB per octave, at an RMS in dBFS. */
  function voice(rmsDb: number, n = 2 * BINS): Float64Array {
    const s = new Float64Array(n);
    for (let h = 1; h * 150 < 4000; h++)
      for (let i = 0; i < n; i++) s[i]! += Math.sin((2 * Math.PI * 150 * h * i) / RATE) / h;
    const rms = Math.sqrt(s.reduce((a, x) => a + x * x, 0) / n);
    return s.map((x) => (x / rms) * 10 ** (rmsDb / 20));
  }

  it('opens most of the way for speech at −20 dBFS, less at −30 and −45, not at all at −75', () => {
    const open = [-20, -30, -45, -75].map((db) => openness(feed(createAudioMouth(), analyse(voice(db)), 0.5)));
    // loud speech is not yet fully open, so its syllables still show
    expect(open[0]).toBeGreaterThan(0.7);
    expect(open[0]).toBeLessThan(0.95);
    expect(open[1]).toBeLessThan(open[0]! - 0.15);
    expect(open[2]).toBeGreaterThan(0.1);
    expect(open[2]).toBeLessThan(open[1]! - 0.15);
    expect(open[3]).toBe(0);
  });
});
