// What the editor has selected: a type of its own, so the views, the state and the messages
// that point at a place (explain.ts) share it without importing one another.
import type { ChannelKind } from './edits.js';

/** What is selected: each kind addresses its thing by names where it can, so a selection survives undo. */
export type Selection =
  | { readonly kind: 'node'; readonly key: string; readonly address: string; readonly mirror?: boolean }
  | { readonly kind: 'musclePoint'; readonly muscle: string; readonly point: number }
  | { readonly kind: 'feature'; readonly feature: number }
  | { readonly kind: 'segment'; readonly id: string }
  | { readonly kind: 'group'; readonly group: string }
  | { readonly kind: 'muscle'; readonly muscle: string }
  | { readonly kind: 'channel'; readonly channel: ChannelKind; readonly index: number }
  | {
      readonly kind: 'influence';
      readonly channel: ChannelKind;
      readonly index: number;
      readonly muscle: string;
      readonly side?: string;
    }
  | { readonly kind: 'expression'; readonly index: number }
  | { readonly kind: 'overlay'; readonly index: number };
