// What the inspector shows for each kind of selection: sections of fields (fields.ts) and of
// other content (lists, buttons, the plot of a mapping), one module per kind in sections/:
// coordinates of nodes and muscle points; a feature's flags, zindex and fills; a segment's
// spline type, colour and theme, width, brush widths, opacity and alpha mapping, the muscles
// moving it; muscle groups and muscles; channels with their influences; an influence's
// priority, side and mapping; expressions; overlays.
import type { FaceDefinition } from '../../src/index.js';
import type { Selection } from './selection.js';
import type { Section, SectionContext } from './sections/section.js';
import { musclePointSections, nodeSections } from './sections/points.js';
import { featureSections } from './sections/feature.js';
import { segmentSections } from './sections/segment.js';
import { groupSections, muscleSections } from './sections/muscles.js';
import { channelSections } from './sections/channel.js';
import { influenceSections } from './sections/influence.js';
import { expressionSections } from './sections/expression.js';
import { overlaySections } from './sections/overlay.js';

export type { Section, SectionContext } from './sections/section.js';

type SectionsOf<K extends Selection['kind']> = (
  def: FaceDefinition,
  sel: Extract<Selection, { kind: K }>,
  context: SectionContext,
) => Section[];

/** The sections of each kind of selection. */
const SECTIONS: { readonly [K in Selection['kind']]: SectionsOf<K> } = {
  node: nodeSections,
  musclePoint: musclePointSections,
  feature: featureSections,
  segment: segmentSections,
  group: groupSections,
  muscle: muscleSections,
  channel: channelSections,
  influence: influenceSections,
  expression: expressionSections,
  overlay: overlaySections,
};

export function sections(def: FaceDefinition, sel: Selection, context: SectionContext): Section[] {
  return (SECTIONS[sel.kind] as SectionsOf<Selection['kind']>)(def, sel, context);
}
