// A participant's sequence of trials: practice trials first, then every stimulus of their
// condition `repeat` times, grouped in blocks (the order's list, shuffled or in a Latin square's
// row, then stimuli without a block), shuffled within each block by a seed made of
// the study's seed and the participant's id, with the attention checks put in after their
// number of stimulus trials. Each trial gets an opaque token (random hex from the same seed)
// that the page sends back instead of anything naming the stimulus. Pure: the same study and
// id always give the same sequence.
import { hashSeed, randomSequence, shuffled } from './random.js';
import type { Stimulus, Study, Trial } from './types.js';

/** A participant's place in the design: their between-subject condition and Latin-square row. */
export interface Assignment {
  readonly condition?: string;
  /** The participant's arrival index within their condition (0, 1, …): picks the Latin square's row. */
  readonly index?: number;
}

/**
 * Row `r` of a balanced Latin square (Williams) of n: 0, 1, n−1, 2, n−2, … shifted by r. Each
 * order appears once in the first n rows, and each block follows every other equally often; for
 * an odd n that takes 2n rows (the second n reversed).
 */
export function latinSquareRow(n: number, r: number): number[] {
  const first: number[] = [0];
  for (let lo = 1, hi = n - 1; first.length < n;) {
    first.push(lo++);
    if (first.length < n) first.push(hi--);
  }
  const cycle = n % 2 === 0 ? n : 2 * n;
  const k = ((r % cycle) + cycle) % cycle;
  const row = first.map((b) => (b + k) % n);
  return k >= n ? row.reverse() : row;
}

export function planTrials(study: Study, participantId: string, assignment: Assignment = {}): Trial[] {
  const random = randomSequence(hashSeed(`${study.order.seed}\u0000${participantId}`));
  const blocks = study.order.blocks;
  const blockNames =
    study.order.counterbalance === 'latin'
      ? latinSquareRow(blocks.length, assignment.index ?? 0).map((i) => blocks[i]!)
      : study.order.shuffleBlocks
        ? shuffled(blocks, random)
        : [...blocks];
  const mine = study.stimuli.filter((s) => s.condition === undefined || s.condition === assignment.condition);
  const main = mine.filter((s) => !s.practice);
  const groups: Stimulus[][] = blockNames.map((b) => main.filter((s) => s.block === b));
  groups.push(main.filter((s) => s.block === undefined || !blocks.includes(s.block)));

  const shown: Omit<Trial, 'position' | 'token'>[] = [];
  for (const group of groups) {
    const showings = group.flatMap((s) => Array.from({ length: s.repeat }, (_, r) => ({ s, repetition: r + 1 })));
    const ordered = study.order.randomize ? shuffled(showings, random) : showings;
    for (const { s, repetition } of ordered) {
      shown.push({
        kind: 'stimulus',
        stimulusId: s.id,
        repetition,
        emotions: s.emotions,
        ...(s.mood && { mood: s.mood }),
        exaggeration: s.exaggeration,
        face: s.face,
        size: s.size,
        fade: s.fade,
        timing: s.timing,
        ...(s.block !== undefined && { block: s.block }),
      });
    }
  }
  // Practice trials first, in the file's order, each once.
  const practice = mine
    .filter((s) => s.practice)
    .map((s) => ({
      kind: 'stimulus' as const,
      stimulusId: s.id,
      repetition: 1,
      emotions: s.emotions,
      ...(s.mood && { mood: s.mood }),
      exaggeration: s.exaggeration,
      face: s.face,
      size: s.size,
      fade: s.fade,
      timing: s.timing,
      practice: true as const,
    }));
  // Checks go in from the back, so each one's `after` counts stimulus trials only.
  const checks = [...study.attentionChecks].sort((a, b) => b.after - a.after);
  for (const c of checks) {
    shown.splice(c.after, 0, {
      kind: 'check',
      stimulusId: c.id,
      repetition: 1,
      emotions: c.emotions,
      exaggeration: 1,
      face: c.face,
      size: c.size,
      fade: 0,
      timing: { iti: 0, fixation: 0, mask: 0 },
      prompt: c.prompt,
    });
  }
  shown.unshift(...practice);
  const token = (): string =>
    Array.from({ length: 3 }, () =>
      Math.floor(random() * 0x10000)
        .toString(16)
        .padStart(4, '0'),
    ).join('');
  return shown.map((t, position) => ({ position, token: token(), ...t }));
}

/**
 * A trial as stored by this kit or an earlier one: an earlier plan said "builtin" for the
 * default face and had no tokens or timing; those get their meaning now (the token: the
 * position in hex).
 */
export function storedTrial(t: Trial): Trial {
  const raw = t as Omit<Trial, 'face'> & { face: unknown };
  return {
    ...t,
    face: raw.face === 'builtin' ? { builtin: 'default' } : t.face,
    token: t.token ?? t.position.toString(16),
    timing: t.timing ?? { iti: 0, fixation: 0, mask: 0 },
  };
}
