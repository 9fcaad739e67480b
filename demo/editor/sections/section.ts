// What the inspector shows for a selection: sections of fields, and what a section maker is given.
import type { FaceDefinition } from '../../../src/index.js';
import type { EditorState } from '../state.js';
import type { Field } from '../fields.js';

export interface Section {
  readonly title: string;
  readonly fields: readonly Field[];
  /** Content besides the fields (buttons, lists, the plot), made again on every render. */
  readonly extra?: () => HTMLElement | undefined;
}

export interface SectionContext {
  readonly state: EditorState;
  /** Makes an edit, reporting why when it is refused. */
  readonly edit: (label: string, change: (d: FaceDefinition) => FaceDefinition, mergeKey?: string) => void;
}
