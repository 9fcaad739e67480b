// What the editor has selected: a type of its own, so the views, the state and the messages
// that point at a place (explain.ts) share it without importing one another.
import type { FaceDefinition, OverlayDef } from '../../src/index.js';
import type { ChannelKind } from './edits.js';
import type { Path } from './fields.js';

/** What is selected: each kind addresses its thing by names where it can, so a selection survives undo. */
export type Selection =
  | { readonly kind: 'node'; readonly key: string; readonly address: string; readonly mirror?: boolean }
  | { readonly kind: 'musclePoint'; readonly muscle: string; readonly point: number }
  | { readonly kind: 'feature'; readonly feature: number }
  | { readonly kind: 'segment'; readonly id: string }
  | { readonly kind: 'group'; readonly group: string }
  | { readonly kind: 'muscle'; readonly muscle: string }
  | { readonly kind: 'channel'; readonly channel: ChannelKind; readonly index: number }
  | { readonly kind: 'influence'; readonly channel: ChannelKind; readonly index: number; readonly muscle: string; readonly side?: string }
  | { readonly kind: 'expression'; readonly index: number }
  | { readonly kind: 'overlay'; readonly index: number; readonly style?: number };

/** Where an overlay is: the face's own (`overlays`), or a style's (the built-in face's hair is its default hair style). */
export function overlayPath(s: { readonly index: number; readonly style?: number }): Path {
  return s.style === undefined ? ['overlays', s.index] : ['styles', s.style, 'overlays', s.index];
}

/** The overlay a selection names, if the definition has it. */
export function overlayAt(def: FaceDefinition, s: { readonly index: number; readonly style?: number }): OverlayDef | undefined {
  return s.style === undefined ? def.overlays[s.index] : def.styles?.[s.style]?.overlays[s.index];
}
