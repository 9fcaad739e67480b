// The geometry rules (geometry-rules.ts) over a whole face: each channel at several intensities
// and exaggerations, the jump sweep, pairs of emotions, gaze in every direction and visemes over
// every expression; what the face editor and the suite run.
import type { EmotionSet, Face } from './types.js';
import { evaluate } from './evaluate.js';
import { gazeSet, hasGaze } from './gaze.js';
import { ruleChecker, type RuleChecker, type RuleSegments } from './geometry-rules.js';

/** One broken rule: the channel (or set) and intensity it breaks at, and what breaks. */
export interface RuleViolation {
  /** The emotion set that breaks the rule. */
  readonly set: EmotionSet;
  /**
   * The channel swept (an emotion label or action id), the pair as "a + b", or a channel at 1
   * looking somewhere as "joy + gaze 1, -0.5" (", exaggeration 2" when only that breaks it;
   * "neutral + gaze …" for gaze alone).
   */
  readonly channel: string;
  /** Its intensity (for a pair, each at this intensity). */
  readonly intensity: number;
  readonly rule: 'shape' | 'jump';
  readonly message: string;
}

/** What checkGeometryRules sweeps. */
export interface FaceCheckOptions {
  /** Channels to sweep (default: every emotion and action of the face). */
  readonly channels?: readonly string[];
  /** Also every pair of these emotions at 0.75 and 1 (default: the face's emotions). */
  readonly pairs?: readonly string[];
  /** Intensities the shape rules are checked at (default 0.1, 0.25, 0.5, 0.75, 0.9, 1). */
  readonly levels?: readonly number[];
  /** Steps of the jump sweep from 0 to 1 (default 40; 0 sweeps nothing). */
  readonly steps?: number;
  /**
   * Exaggerations each channel's levels are checked at (default [1]; the gaze and viseme
   * checks take 1 and 2 always): [1, 2] also checks every channel at its furthest.
   */
  readonly exaggerations?: readonly number[];
  readonly segments?: RuleSegments;
  /** At most this many violations per channel (default 1: the first, the lowest intensity). */
  readonly perChannel?: number;
  /**
   * For a face with gaze (AU61–AU64): each channel at 1 is also checked looking in every
   * direction of this grid (x and y each over these values, −1…1), plain and at exaggeration 2
   * (default −1, 0, 1: the nine directions; [] checks no gaze).
   */
  readonly gaze?: readonly number[];
  /**
   * Visemes, each at 1 over every emotion and named expression of the face at 0.5 and 1 (and
   * over none), at exaggeration 1 and 2: speech over any expression (default: the face's
   * visemes among `channels`; [] checks none).
   */
  readonly visemes?: readonly string[];
}

/**
 * Checks every rule over a face's channels: each alone at several intensities (and the jump
 * sweep from 0 to 1), and pairs of emotions. Returns the violations found, each naming the
 * channel and the intensity, lowest intensity first within a channel.
 */
export function checkGeometryRules(face: Face, options: FaceCheckOptions = {}): RuleViolation[] {
  const checker = ruleChecker(face, options.segments);
  const channels = options.channels ?? face.channels;
  const pairs = options.pairs ?? face.emotions;
  const levels = options.levels ?? [0.1, 0.25, 0.5, 0.75, 0.9, 1];
  const perChannel = options.perChannel ?? 1;
  const out: RuleViolation[] = [];
  const steps = options.steps ?? 40;
  const exaggerations = options.exaggerations ?? [1];
  for (const channel of channels) {
    const found: RuleViolation[] = [];
    levels: for (const exaggeration of exaggerations) {
      const named = exaggeration === 1 ? channel : `${channel}, exaggeration ${exaggeration}`;
      for (const v of levels) {
        const set = { [channel]: v };
        for (const message of checker.broken(evaluate(face, set, { exaggeration })))
          found.push({ set, channel: named, intensity: v, rule: 'shape', message });
        if (found.length >= perChannel) break levels;
      }
    }
    for (const message of steps > 0 ? checker.jumps({ [channel]: 1 }, { steps }) : []) {
      const i = Number(message.slice(0, message.indexOf('/')));
      found.push({
        set: { [channel]: i / steps },
        channel,
        intensity: i / steps,
        rule: 'jump',
        message: `jumps at ${message}`,
      });
      break;
    }
    found.sort((a, b) => a.intensity - b.intensity);
    out.push(...found.slice(0, perChannel));
  }
  if (hasGaze(face)) out.push(...gazeViolations(face, checker, channels, options.gaze ?? [-1, 0, 1]));
  out.push(...visemeViolations(face, checker, options.visemes ?? channels.filter((c) => face.visemes.includes(c))));
  for (let i = 0; i < pairs.length; i++) {
    for (let j = i + 1; j < pairs.length; j++) {
      const a = pairs[i]!,
        b = pairs[j]!;
      for (const v of [0.75, 1]) {
        const set = { [a]: v, [b]: v };
        const messages = checker.broken(evaluate(face, set));
        if (messages.length) {
          out.push({ set, channel: `${a} + ${b}`, intensity: v, rule: 'shape', message: messages[0]! });
          break;
        }
      }
    }
  }
  return out;
}

/**
 * The rules over visemes × expressions × exaggeration: each viseme at 1 with nothing, with each
 * emotion and each named expression at 0.5 and 1, at exaggeration 1 and 2; the first violation per viseme.
 */
function visemeViolations(face: Face, checker: RuleChecker, visemes: readonly string[]): RuleViolation[] {
  const out: RuleViolation[] = [];
  const moods = ['', ...face.emotions, ...face.expressions];
  for (const viseme of visemes) {
    search: for (const mood of moods) {
      for (const v of mood ? [0.5, 1] : [0]) {
        const set = { ...(mood && { [mood]: v }), [viseme]: 1 };
        const broken = brokenAtEither(face, checker, set);
        if (broken) {
          const channel = `${mood ? `${mood} ${v} + ` : ''}${viseme}${broken.named}`;
          out.push({ set, channel, intensity: 1, rule: 'shape', message: broken.message });
          break search;
        }
      }
    }
  }
  return out;
}

/**
 * The rules over gaze × channels × exaggeration: every channel at 1 (and none), looking in each
 * direction of the grid, at exaggeration 1 and 2; the first violation per channel.
 */
function gazeViolations(
  face: Face,
  checker: RuleChecker,
  channels: readonly string[],
  grid: readonly number[],
): RuleViolation[] {
  const out: RuleViolation[] = [];
  for (const channel of ['', ...channels]) {
    search: for (const x of grid) {
      for (const y of grid) {
        const set = { ...(channel && { [channel]: 1 }), ...gazeSet(x, y) };
        const broken = brokenAtEither(face, checker, set);
        if (broken) {
          const named = `${channel || 'neutral'} + gaze ${x}, ${y}${broken.named}`;
          out.push({ set, channel: named, intensity: 1, rule: 'shape', message: broken.message });
          break search;
        }
      }
    }
  }
  return out;
}

/**
 * The first rule `set` breaks at exaggeration 1, else at 2: its message, and what the channel's name adds for it
 * ('' or ", exaggeration 2").
 */
function brokenAtEither(
  face: Face,
  checker: RuleChecker,
  set: EmotionSet,
): { message: string; named: string } | undefined {
  for (const exaggeration of [1, 2]) {
    const [message] = checker.broken(evaluate(face, set, { exaggeration }));
    if (message !== undefined) return { message, named: exaggeration === 1 ? '' : ', exaggeration 2' };
  }
  return undefined;
}
