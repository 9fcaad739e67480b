// One reading of a set of Facedata files: the problems found so far, the namespaces of ids and
// names across the files, the references to check at the end, and the parts of the face read.
// The readers of each part (muscles.ts, features.ts, channels.ts, overlays.ts) work on it.

import { clip, ProblemList } from '../errors.js';
import { own, SPEC, type ElementSpec } from '../schema.js';
import type {
  ActionDef,
  EmotionDef,
  ExpressionDef,
  FeatureDef,
  MorphDef,
  MorphMoveDef,
  MuscleGroupDef,
  OverlayDef,
  PointDef,
  SourceLocation,
  StyleDef,
  UnderlayGroupDef,
  VisemeDef,
} from '../types.js';
import type { XmlElement } from '../xml.js';
import { Attrs, show } from './attrs.js';
import { ID, RESERVED } from '../names.js';

export function where(loc: SourceLocation): string {
  return `${loc.file}:${loc.line}:${loc.column}`;
}

const KNOWN = new WeakMap<ElementSpec, ReadonlySet<string>>();
const NOTHING: ReadonlySet<string> = new Set();

/** The attributes a spec allows, made once per spec (check() runs for every element). */
function knownAttributes(spec: ElementSpec | undefined): ReadonlySet<string> {
  if (!spec) return NOTHING;
  let known = KNOWN.get(spec);
  if (!known) KNOWN.set(spec, (known = new Set([...(spec.required ?? []), ...(spec.optional ?? [])])));
  return known;
}

/** An expression as read, before its set's names can be checked against every file's channels. */
export interface PendingExpression {
  readonly def: ExpressionDef;
  readonly el: XmlElement;
  readonly set: Record<string, number> | undefined;
}

export class ReadContext {
  readonly problems = new ProblemList();
  /**
   * Ids by element kind (musclegroup, muscle, spline, point, segment, emotion, overlay): each
   * kind is one namespace across all files. Nothing names an id of one kind where another is
   * meant, and results are keyed by kind (segments[id], muscles[id]), so a segment may share
   * its id with a muscle group.
   */
  readonly ids = new Map<string, Map<string, XmlElement>>();
  readonly points = new Map<string, PointDef>();
  readonly muscleGroup = new Map<string, string>();
  /** Channel names (emotion labels, action and viseme ids) and expression names: one namespace, as pages use them. */
  readonly channelNames = new Map<string, XmlElement>();
  readonly underlayIds = new Map<string, XmlElement>();
  readonly pendingPoints: { el: XmlElement; ref: string }[] = [];
  readonly pendingMuscles: { el: XmlElement; group: string; muscle: string }[] = [];
  /** Morph moves, whose targets may be defined later (identity.ts checks them at the end). */
  readonly pendingMoves: { el: XmlElement; move: MorphMoveDef }[] = [];
  /** The default style of each kind. */
  readonly defaultStyles = new Map<string, XmlElement>();
  /** A file could not be parsed: refs into it would only add noise, so they are not checked. */
  incomplete = false;
  private anonymous = 0;
  /** The URL of the file being read, if it has one: its overlays' URLs are relative to it. */
  url: string | undefined;

  readonly muscleGroups: MuscleGroupDef[] = [];
  readonly features: FeatureDef[] = [];
  readonly emotions: EmotionDef[] = [];
  readonly actions: ActionDef[] = [];
  readonly visemes: VisemeDef[] = [];
  readonly expressions: PendingExpression[] = [];
  readonly overlays: OverlayDef[] = [];
  readonly underlays: UnderlayGroupDef[] = [];
  readonly morphs: MorphDef[] = [];
  readonly styles: StyleDef[] = [];

  report(el: XmlElement, message: string): void {
    this.problems.add({ ...el.loc, element: clip(el.name), message });
  }

  /** Typed access to the element's attributes, reporting bad values here. */
  attrs(el: XmlElement): Attrs {
    return new Attrs(el, this);
  }

  /** Checks an element's attributes and children against its spec; returns the allowed children. */
  check(el: XmlElement, spec: ElementSpec | undefined = own(SPEC, el.name)): XmlElement[] {
    const required = spec?.required ?? [];
    const known = knownAttributes(spec);
    for (const name of el.attrs.keys()) {
      if (!known.has(name)) this.report(el, `has an unknown attribute ${clip(name)}`);
    }
    const missing = required.filter((name) => !el.attrs.has(name));
    if (missing.length > 0) this.report(el, `needs attribute${missing.length > 1 ? 's' : ''} ${missing.join(', ')}`);

    const allowed = spec?.children ?? {};
    const counts = new Map<string, number>();
    const kept: XmlElement[] = [];
    for (const child of el.children) {
      const range = own(allowed, child.name);
      if (!range) {
        this.report(
          child,
          own(SPEC, child.name) || child.name === 'values'
            ? `is not allowed inside <${el.name}>`
            : 'is not a Facedata element',
        );
        continue;
      }
      const count = (counts.get(child.name) ?? 0) + 1;
      counts.set(child.name, count);
      if (count > range[1]) {
        this.report(child, `is one too many: <${el.name}> holds ${range[1] === 1 ? 'one' : range[1]} <${child.name}>`);
        continue;
      }
      kept.push(child);
    }
    for (const [name, [min]] of Object.entries(allowed)) {
      if ((counts.get(name) ?? 0) < min) this.report(el, `needs ${min === 1 ? 'a' : `at least ${min}`} <${name}>`);
    }
    return kept;
  }

  /** Registers an id of el's kind; false (and a problem naming both places) when taken or malformed. */
  defineId(el: XmlElement, id: string | undefined): boolean {
    if (id === undefined) return false;
    if (!ID.test(id)) {
      this.report(el, `has id ${show(id)}, which is not a name (letters, digits, _ . -; starting with a letter or _)`);
      return false;
    }
    if (id === RESERVED) {
      // Ids are keys of the geometry (and labels of getEmotion()): this one would set a prototype there.
      this.report(el, `has id "${RESERVED}", which is reserved`);
      return false;
    }
    let ids = this.ids.get(el.name);
    if (!ids) this.ids.set(el.name, (ids = new Map()));
    const earlier = ids.get(id);
    if (earlier) {
      this.report(el, `has id ${show(id)}, which the <${earlier.name}> at ${where(earlier.loc)} already has`);
      return false;
    }
    ids.set(id, el);
    return true;
  }

  /** The element of another kind with this id, for messages like "names a <segment>, not a <point>". */
  otherKind(id: string, kind: string): XmlElement | undefined {
    for (const [name, ids] of this.ids) if (name !== kind && ids.has(id)) return ids.get(id);
    return undefined;
  }

  /** A key for the nodes of a spline whose owner has no id. */
  anonymousOwner(): string {
    return `~${++this.anonymous}`;
  }
}
