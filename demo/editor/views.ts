// The editor's views, each rendering from the state after a change of the kinds it shows: the
// canvas and the small faces once per frame at most, the panels once per frame after the
// changes of that frame.
import type { ChangeKind, EditorState } from './state.js';
import type { Canvas } from './canvas.js';
import { createOutline } from './outline.js';
import { createInspector } from './inspector.js';
import { createTable } from './table.js';
import { createPreview } from './preview.js';
import { createChecks } from './checks.js';
import { createIdentityPanel, type IdentityHost } from './identity-panel.js';
import type { Report } from './inspector.js';
import { $, perFrame } from './dom.js';

export interface Views {
  /** Renders every view now, as after a change of every kind. */
  renderAll(): void;
}

export function createViews(
  state: EditorState,
  canvas: Canvas,
  reportEdit: Report,
  identityHost: IdentityHost,
  after: (kinds: ReadonlySet<ChangeKind>) => void,
): Views {
  const outline = createOutline($('#outline'), state);
  const inspector = createInspector($('#inspector'), state, reportEdit);
  const table = createTable($('#table'), state, reportEdit);
  const preview = createPreview($('#preview-sliders'), $('#strip'), state);
  const checks = createChecks($('#checks'), state, new URL('build/editor-checks.js', location.href).href);
  const identityPanel = createIdentityPanel($('#identity'), state, identityHost);

  const drawFrame = perFrame(() => {
    canvas.render();
    preview.renderStrip();
  });
  const pending = new Set<ChangeKind>();
  const renderPanels = perFrame(() => {
    const kinds = new Set(pending);
    pending.clear();
    if (kinds.has('face') || kinds.has('selection')) {
      outline.render();
      inspector.render();
      table.render();
    }
    if (kinds.has('face') || kinds.has('preview')) preview.render();
    if (kinds.has('face')) checks.render();
    if (kinds.has('face') || kinds.has('identity') || kinds.has('preview')) identityPanel.render();
    after(kinds);
  });
  state.subscribe((kinds) => {
    for (const k of kinds) pending.add(k);
    drawFrame();
    renderPanels();
  });
  return {
    renderAll(): void {
      for (const k of ['face', 'selection', 'preview', 'identity', 'view'] as const) pending.add(k);
      canvas.render();
      preview.renderStrip();
      renderPanels();
    },
  };
}
