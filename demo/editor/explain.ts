// Why an edit was refused, in a person's words. The core and the writer refuse a definition
// with a message for programmers ("compileFace(definition): definition.features[3].segments[1]
// .width must be …; got …"); the editor says what is wrong, names the place as the outline does
// (segment "brow_line", muscle "jaw", emotion "joy") and offers to select it. Pure: the Node
// tests drive it.
import type { FaceDefinition } from '../../src/index.js';
import type { Selection } from './selection.js';
import { overlayPaths } from './edits.js';

export interface Refusal {
  /** What is wrong, where, and that the change was not made. */
  readonly text: string;
  /** The thing the message is about, to select it. */
  readonly where?: Selection;
}

// "name(arguments): rest": the function's name and its argument list (no parentheses inside).
const CALL = /^[\w.]+\([^()]*\): /;
// "path must be expected; got value": the path has no spaces; `[^]*?` stops at the last "; got ".
const MUST = /^(\S+) must be ([^]*); got ([^]*)$/;

/**
 * The message of a refused definition (from compileFace or writeFacedata), for the person
 * editing `def`: `lead` says what did not happen, `advice` what to do.
 */
export function explainRefusal(
  message: string,
  def: FaceDefinition,
  { lead = 'This change was not made', advice = 'Change the value, or undo.', would = 'would be' } = {},
): Refusal {
  const rest = message.replace(CALL, '').replace(/^writeFacedata: /, '');
  const m = MUST.exec(rest);
  if (!m) return { text: `${lead}: ${rest}` };
  const [, path, expected, got] = m as unknown as [string, string, string, string];
  const { place, where } = describePath(def, path.replace(/^definition\.?/, ''));
  return {
    text: `${lead}: ${place ? `${place} must be` : 'it must be'} ${expected}, and ${would} ${got}.${advice ? ` ${advice}` : ''}`,
    ...(where && { where }),
  };
}

/** A path into the definition ("features[3].segments[1].width") as the outline names its parts. */
export function describePath(def: FaceDefinition, path: string): { place: string; where?: Selection } {
  const keys = path.match(/[^.[\]]+/g) ?? [];
  let style: number | undefined; // the index of the style the path is in
  const words: string[] = [];
  let where: Selection | undefined;
  let at: unknown = def;
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i]!,
      next = keys[i + 1];
    const index = next !== undefined && /^\d+$/.test(next) ? Number(next) : undefined;
    const item =
      index === undefined
        ? undefined
        : ((at as Record<string, unknown[]> | undefined)?.[k]?.[index] as Record<string, unknown> | undefined);
    const name = (item?.id ?? item?.label) as string | undefined;
    switch (index === undefined ? '' : k) {
      case 'features':
        words.push(`feature ${index}`);
        where = { kind: 'feature', feature: index! };
        break;
      case 'segments':
        words.splice(0, words.length, `segment "${name}"`);
        where = { kind: 'segment', id: name! };
        break;
      case 'muscleGroups':
        words.push(`muscle group "${name}"`);
        where = { kind: 'group', group: name! };
        break;
      case 'muscles':
        if (where?.kind === 'segment') words.push(`its muscle ${index} ("${String(item?.muscle)}")`);
        else {
          words.splice(0, words.length, `muscle "${name}"`);
          where = { kind: 'muscle', muscle: name! };
        }
        break;
      case 'emotions':
      case 'actions':
      case 'visemes': {
        const channel = k as 'emotions' | 'actions' | 'visemes';
        words.push(`${channel.slice(0, -1)} "${String(channel === 'emotions' ? item?.label : item?.id)}"`);
        where = { kind: 'channel', channel, index: index! };
        break;
      }
      case 'influences':
        words.push(`its influence on "${String(item?.muscle)}"`);
        break;
      case 'expressions':
        words.push(`expression "${name}"`);
        where = { kind: 'expression', index: index! };
        break;
      case 'styles':
        words.push(`style "${name}"`);
        style = index;
        break;
      case 'overlays': {
        words.push(`overlay "${name}"`);
        const at = (style === undefined ? ['overlays', index] : ['styles', style, 'overlays', index]).join();
        where = { kind: 'overlay', index: overlayPaths(def).findIndex((o) => o.path.join() === at) };
        break;
      }
      case 'points':
        words.push(`point ${index}`);
        break;
      case 'fills':
        words.push(`fill ${index}`);
        break;
      case 'terms':
        words.push(`term ${index! + 1}`);
        break;
      default:
        words.push(index === undefined ? (FIELD_WORDS[k] ?? k) : `${k} ${index}`);
    }
    if (index !== undefined) {
      at = item;
      i++;
    } else {
      at = (at as Record<string, unknown> | undefined)?.[k];
    }
  }
  return { place: words.join(', '), ...(where && { where }) };
}

/** Field names as the inspector labels them. */
const FIELD_WORDS: Readonly<Record<string, string>> = {
  initTension: 'rest tension',
  startWidth: 'start width',
  maxWidth: 'max width',
  endWidth: 'end width',
  alphaMapping: 'alpha mapping',
  color: 'colour',
  rgb: 'value',
  spline: 'spline',
  baseUrl: 'image folder',
};
