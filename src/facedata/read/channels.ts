// The channels a page sets: <emotion>s (named by label), <action>s and <viseme>s (by id), each a
// list of influences on muscles, and <expression>s, named sets of channels checked once every file is read.

import { EmotionsSyntaxError, isSideKey, parseEmotions } from '../emotion-syntax.js';
import type { ActionDef, ChannelValueDef, EmotionDef, ExpressionDef, InfluenceDef, VisemeDef } from '../types.js';
import { VISEMES, visemeIndex } from '../visemes.js';
import type { XmlElement } from '../xml.js';
import { show } from './attrs.js';
import { RESERVED } from '../names.js';
import { where, type PendingExpression, type ReadContext } from './context.js';
import { readMapping } from './mappings.js';
import { muscleRef } from './refs.js';

export function readEmotion(r: ReadContext, el: XmlElement): EmotionDef {
  const children = r.check(el);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  r.defineId(el, a.str('id'));
  const label = a.str('label') ?? id;
  if (label === RESERVED && a.has('label')) r.report(el, `has label "${RESERVED}", which is reserved`);
  else nameChannel(r, el, label, 'label');
  return { id, label, influences: readInfluences(r, children), loc: el.loc };
}

/** Extension: a FACS action unit (or any other action), a channel named by its id. */
export function readAction(r: ReadContext, el: XmlElement): ActionDef {
  const children = r.check(el);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  if (r.defineId(el, a.str('id'))) nameChannel(r, el, id, 'id');
  const label = a.str('label');
  return { id, ...(label !== undefined && { label }), influences: readInfluences(r, children), loc: el.loc };
}

/** Extension: a viseme, a channel named by its id, which must be one of the 15 (VISEMES). */
export function readViseme(r: ReadContext, el: XmlElement): VisemeDef {
  const children = r.check(el);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  if (a.has('id') && visemeIndex(id) < 0)
    r.report(el, `has id ${show(id)}, which is not a viseme (${VISEMES.join(', ')})`);
  else if (r.defineId(el, a.str('id'))) nameChannel(r, el, id, 'id');
  const label = a.str('label');
  return { id, ...(label !== undefined && { label }), influences: readInfluences(r, children), loc: el.loc };
}

/** Extension: a named set of channels; its names are checked once every file is read. */
export function readExpression(r: ReadContext, el: XmlElement): PendingExpression {
  r.check(el);
  const a = r.attrs(el);
  const id = a.str('id') ?? '';
  if (r.defineId(el, a.str('id'))) nameChannel(r, el, id, 'id');
  const label = a.str('label');
  let set: Record<string, number> | undefined;
  try {
    set = parseEmotions(a.str('set') ?? '');
  } catch (e) {
    if (!(e instanceof EmotionsSyntaxError)) throw e;
    r.report(
      el,
      `has set=${show(a.str('set') ?? '')}: ${e.message.replace(/^emotions: /, '') /* anchored literal: constant time */}`,
    );
  }
  return { def: { id, ...(label !== undefined && { label }), set: [], loc: el.loc }, el, set };
}

/** Pages set channels and expressions by name, so no two may share one (".left"/".right" are the sides). */
function nameChannel(r: ReadContext, el: XmlElement, name: string, attr: string): void {
  if (name === '') return;
  const earlier = r.channelNames.get(name);
  if (earlier)
    r.report(
      el,
      `has ${attr} ${show(name)}, which the <${earlier.name}> at ${where(earlier.loc)} already has${earlier.name === el.name ? '' : ' as its name'}`,
    );
  else if (isSideKey(name))
    r.report(el, `has ${attr} ${show(name)}; a name may not end in .left or .right, which name the sides`);
  else r.channelNames.set(name, el);
}

/** The expression with its set's names resolved to channels (and sides), once every file is read. */
export function resolveExpression(r: ReadContext, { def, el, set }: PendingExpression): ExpressionDef {
  const entries: ChannelValueDef[] = [];
  for (const key of Object.keys(set ?? {})) {
    // "AU12.left" is a side of AU12 when AU12 is a channel (endsWith, not a regex: plainly linear).
    const suffix = key.endsWith('.left') ? 'left' : key.endsWith('.right') ? 'right' : undefined;
    const base = suffix && key.slice(0, -(suffix.length + 1));
    const channel = base && isChannel(r, base) ? base : key;
    const side = channel === base ? suffix : undefined;
    if (!isChannel(r, channel)) {
      const what =
        r.channelNames.get(channel)?.name === 'expression'
          ? 'another expression (an expression is made of emotions, actions and visemes)'
          : 'no emotion, action or viseme of this face';
      if (!r.incomplete) r.report(el, `has set entry ${show(key)}, which names ${what}`);
      continue;
    }
    entries.push({ channel, ...(side && { side }), value: set![key]! });
  }
  return { ...def, set: entries };
}

function isChannel(r: ReadContext, name: string): boolean {
  const el = r.channelNames.get(name);
  return el !== undefined && el.name !== 'expression';
}

/**
 * A later influence on the same muscle and side replaces the earlier one (2009 files rely on this); Map.set keeps its
 * position.
 */
function readInfluences(r: ReadContext, children: readonly XmlElement[]): InfluenceDef[] {
  const influences = new Map<string, InfluenceDef>();
  for (const add of children) {
    const influence = readInfluence(r, add);
    if (influence) influences.set(`${influence.group}\0${influence.muscle}\0${influence.side ?? ''}`, influence);
  }
  return [...influences.values()];
}

function readInfluence(r: ReadContext, el: XmlElement): InfluenceDef | undefined {
  const [mappingEl] = r.check(el);
  const a = r.attrs(el);
  const ref = muscleRef(r, el, a);
  const priority = a.num('priority', 1);
  if (priority <= 0) r.report(el, `has priority ${priority}; a priority must be greater than 0`);
  const side = a.str('side');
  if (side !== undefined && side !== 'left' && side !== 'right')
    r.report(el, `has side=${show(side)}; a side is "left" or "right" (the face's own)`);
  const mapping = mappingEl && readMapping(r, mappingEl);
  return mapping && { ...ref, priority, mapping, ...((side === 'left' || side === 'right') && { side }), loc: el.loc };
}
