// The face editor (demo/editor.html): one EditorState, and views that each render from it
// after every change: canvas with handles, outline, inspector, emotions table, preview
// sliders and strip, checks. This file makes them from their modules and wires them together:
// the messages, the toolbar, opening, saving, the keys and the browser's storage.
import { getDefaultFace, type FaceDefinition } from '../../src/index.js';
import { moodForFace } from '../../src/tools.js';
import { EditorState } from './state.js';
import { createCanvas } from './canvas.js';
import { createViews } from './views.js';
import { createMessages, showUnrestored } from './messages.js';
import { createToolbar } from './toolbar.js';
import { createAutosave } from './autosave.js';
import { createOpen, wireOpening } from './opening.js';
import { createSave, wireSaving } from './saving.js';
import { wireUndoKeys } from './keys.js';
import { openBuiltin, restore, type Opened } from './io.js';
import { $ } from './dom.js';
import { channelKeys, parseLink, toEmotionSet } from '../state.js';

const messages = createMessages($('#messages'));
const { report } = messages;

/** The face to start with: the work kept in the browser, else the built-in face (else the one compiled in). */
async function firstFace(stored: (Opened & { dirty?: boolean }) | undefined): Promise<Opened & { dirty?: boolean }> {
  if (stored) return stored;
  try {
    return await openBuiltin();
  } catch {
    const def = getDefaultFace().definition as FaceDefinition;
    return { definition: def, names: ['face.xml'] };
  }
}

/** A share link of the demo (#joy=75&AU12.left=60, as the study kit's links give): the preview shows it. */
function previewFromLink(state: EditorState): void {
  if (location.hash.length <= 1) return;
  const keys = channelKeys(state.face.channels);
  const link = parseLink(location.hash, keys);
  const set = toEmotionSet(link.values, keys);
  state.setPreview(
    Object.keys(set).length || !link.mood ? set : moodForFace(state.face, link.mood.valence, link.mood.arousal),
  );
}

async function start(): Promise<void> {
  const { stored, unrestored } = restore();
  showUnrestored(unrestored);
  const first = await firstFace(stored);
  const state = new EditorState(first.definition, first.names, { dirty: first.dirty ?? false });
  // the work survives a reload, its undo history does not: said where it is missed
  if (stored)
    report(
      "Your work was restored from this browser's storage. The undo history starts afresh after a reload: the steps before it cannot be undone.",
      [],
      'note',
    );

  // (under the canvas, not above it: a line above would move the handles between two clicks)
  const canvasNote = $('#canvas-note');
  const canvas = createCanvas($('#canvas'), state, messages.reportEdit, (m) => {
    canvasNote.textContent = m;
  });
  const toolbar = createToolbar(state, stored !== undefined);
  const autosave = createAutosave(state, report);
  // (the identity panel's save is the toolbar's: a person is saved like any face)
  const save = createSave(state, autosave.keep, report);
  const views = createViews(
    state,
    canvas,
    messages.reportEdit,
    { save: (definition, name) => save('one', definition, name), note: (message) => report(message, [], 'note') },
    () => toolbar.render(),
  );
  state.subscribe((kinds) => {
    if (kinds.has('face') || kinds.has('view')) autosave.schedule();
  });

  const open = createOpen(
    state,
    (opened) => {
      toolbar.restored = false;
      state.open(opened.definition, opened.names);
      canvas.fit();
      messages.clear();
      autosave.keep();
    },
    report,
  );
  wireOpening(state, open);
  wireSaving(state, save, report);
  wireUndoKeys(state);

  previewFromLink(state);
  views.renderAll();
  if (!stored) autosave.keep();
  (window as unknown as { editor: EditorState }).editor = state;
  requestAnimationFrame(() => {
    document.documentElement.dataset.ready = 'true';
  });
}

start().catch((e) => report(`The editor could not start: ${e instanceof Error ? e.message : String(e)}`));
