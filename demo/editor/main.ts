// The face editor (demo/editor.html): one EditorState, and views that each render from it
// after every change: canvas with handles, outline, inspector, emotions table, preview
// sliders and strip, checks. This file makes them and wires the toolbar, the keys and the
// browser's storage; each view is a module of its own.
import { DRAWN_FACES, type FaceDefinition, getDefaultFace } from '../../src/index.js';
import { findMuscle, moodForFace, nodePosition } from '../../src/tools.js';
import { EditorState, type ChangeKind } from './state.js';
import { createCanvas } from './canvas.js';
import { createOutline } from './outline.js';
import { createInspector } from './inspector.js';
import { createTable } from './table.js';
import { createPreview } from './preview.js';
import { createChecks } from './checks.js';
import { createIdentityPanel } from './identity-panel.js';
import {
  OpenError,
  download,
  downloadAll,
  facedataFiles,
  forgetUnrestored,
  imageBaseOf,
  openBuiltin,
  openFiles,
  openUrls,
  restore,
  snippet,
  store,
  withImageFiles,
  type Opened,
  type Unrestored,
} from './io.js';
import { $, h, perFrame } from './dom.js';
import { channelKeys, parseLink, toEmotionSet } from '../state.js';

const messages = $('#messages');
/** Shows a message (an error of an edit, of opening a face, a note), with a button to what it is about. */
function report(
  message: string,
  problems: readonly { file: string; line: number; column: number; message: string }[] = [],
  kind: 'error' | 'note' = 'error',
  action?: { readonly label: string; readonly run: () => void },
): void {
  // the same message again (a field left with the value it refused): kept, so that a click on
  // its button, which left the field, still lands
  const shown = messages.querySelector<HTMLElement>('.message');
  if (shown?.dataset.text === message && !problems.length) return;
  messages.replaceChildren(
    h(
      'div',
      { class: `message ${kind}`, role: kind === 'error' ? 'alert' : 'status', 'data-text': message },
      h('p', {}, message),
      problems.length
        ? h('ul', {}, ...problems.map((p) => h('li', {}, `${p.file}:${p.line}:${p.column}: ${p.message}`)))
        : '',
      action
        ? h('button', { type: 'button', class: 'link', 'data-action': 'go', onclick: action.run }, action.label)
        : '',
      h('button', { type: 'button', class: 'link', onclick: () => messages.replaceChildren() }, 'Dismiss'),
    ),
  );
}
/** An edit's message: an error pointing at what it is about. */
const reportEdit = (message: string, action?: { readonly label: string; readonly run: () => void }): void =>
  report(message, [], 'error', action);

/**
 * Work kept in the browser that could not be restored: said, kept (set aside, so no edit stores
 * over it) and offered for download, until the person forgets it.
 */
function showUnrestored(list: readonly Unrestored[]): void {
  const box = $('#unrestored');
  box.hidden = list.length === 0;
  box.replaceChildren(
    ...list.map((u) =>
      h(
        'div',
        { class: 'message error', role: 'alert', 'data-key': u.key },
        h(
          'p',
          {},
          `The work kept in this browser on ${new Date(u.at).toLocaleString()} could not be restored: ${u.reason ?? "it does not read as the editor's work"}. ` +
            `It is kept as it was (${u.text.length} characters), and the editor opened another face: download it to keep it or to mend it by hand.`,
        ),
        h(
          'button',
          {
            type: 'button',
            class: 'link',
            'data-action': 'download',
            onclick: () =>
              download({
                name: `grimace-face-editor-work-${u.at.replace(/[:.]/g, '-')}.json`,
                blob: new Blob([u.text], { type: 'application/json' }),
              }),
          },
          'Download it',
        ),
        h(
          'button',
          {
            type: 'button',
            class: 'link',
            'data-action': 'forget',
            onclick: () => {
              forgetUnrestored([u.key]);
              showUnrestored(list.filter((x) => x !== u));
            },
          },
          'Forget it',
        ),
      ),
    ),
  );
}

async function start(): Promise<void> {
  const { stored, unrestored } = restore();
  showUnrestored(unrestored);
  let first: Opened & { dirty?: boolean };
  if (stored) first = stored;
  else {
    try {
      first = await openBuiltin();
    } catch {
      const def = getDefaultFace().definition as FaceDefinition;
      first = { definition: def, names: ['face.xml'] };
    }
  }
  const state = new EditorState(first.definition, first.names, { dirty: first.dirty ?? false });
  // the work survives a reload, its undo history does not: said where it is missed
  let restoredWork = stored !== undefined;
  if (restoredWork)
    report(
      "Your work was restored from this browser's storage. The undo history starts afresh after a reload: the steps before it cannot be undone.",
      [],
      'note',
    );

  // (under the canvas, not above it: a line above would move the handles between two clicks)
  const canvasNote = $('#canvas-note');
  const canvas = createCanvas($('#canvas'), state, reportEdit, (m) => {
    canvasNote.textContent = m;
  });
  const outline = createOutline($('#outline'), state);
  const inspector = createInspector($('#inspector'), state, reportEdit);
  const table = createTable($('#table'), state, reportEdit);
  const preview = createPreview($('#preview-sliders'), $('#strip'), state);
  const checks = createChecks($('#checks'), state, new URL('build/editor-checks.js', location.href).href);
  // (its save is the toolbar's, below: a person is saved like any face)
  const identityPanel = createIdentityPanel($('#identity'), state, {
    save: (definition, name) => save('one', definition, name),
    note: (message) => report(message, [], 'note'),
  });

  const undoButton = $<HTMLButtonElement>('#undo'),
    redoButton = $<HTMLButtonElement>('#redo');
  const debugBox = $<HTMLInputElement>('#debug');
  const title = $('#face-title');
  const selectionStatus = $('#selection-status');
  const unsaved = $('#unsaved');

  function toolbar(): void {
    undoButton.disabled = !state.history.canUndo;
    redoButton.disabled = !state.history.canRedo;
    undoButton.title = state.history.undoLabel
      ? `Undo: ${state.history.undoLabel} (Ctrl+Z)`
      : restoredWork
        ? 'Nothing to undo: the work was restored after a reload, and the undo history starts afresh then'
        : 'Nothing to undo';
    redoButton.title = state.history.redoLabel ? `Redo: ${state.history.redoLabel} (Ctrl+Shift+Z)` : 'Nothing to redo';
    debugBox.checked = state.debug;
    title.textContent = state.names.join(', ');
    unsaved.hidden = !state.dirty;
    document.documentElement.dataset.dirty = String(state.dirty);
    document.documentElement.dataset.revision = String(state.history.depth.past);
    // what is selected, and where a node is, for screen readers (the canvas is one control)
    const sel = state.selection;
    let text = '';
    if (sel?.kind === 'node') {
      const p = nodePosition(state.definition, sel.key);
      text = `${sel.address}${sel.mirror ? ' (mirror half)' : ''} at ${p ? `${sel.mirror ? -p.x : p.x}, ${p.y}` : '?'}`;
    } else if (sel?.kind === 'musclePoint') {
      const p = findMuscle(state.definition, sel.muscle)?.muscle.spline.points[sel.point];
      text = `muscle ${sel.muscle} point ${sel.point}${p ? ` at ${p.x}, ${p.y}` : ''}`;
    }
    if (selectionStatus.textContent !== text) selectionStatus.textContent = text;
  }

  // The work goes to the browser's storage once the edits pause (and when the page is left).
  let storeTimer: ReturnType<typeof setTimeout> | undefined;
  const keep = (): void => {
    clearTimeout(storeTimer);
    storeTimer = undefined;
    const problem = store({ definition: state.definition, names: [...state.names], dirty: state.dirty });
    if (problem) report(problem);
    document.documentElement.dataset.stored = String(state.history.depth.past);
  };

  // Each view renders from the state; the canvas and the small faces once per frame at most.
  const drawFrame = perFrame(() => {
    canvas.render();
    preview.renderStrip();
  });
  const pending = new Set<ChangeKind>();
  const renderViews = perFrame(() => {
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
    toolbar();
  });
  state.subscribe((kinds) => {
    for (const k of kinds) pending.add(k);
    drawFrame();
    renderViews();
    if (kinds.has('face') || kinds.has('view')) {
      clearTimeout(storeTimer);
      storeTimer = setTimeout(keep, 250);
    }
  });

  function use(opened: Opened): void {
    restoredWork = false;
    state.open(opened.definition, opened.names);
    canvas.fit();
    messages.replaceChildren();
    keep();
  }
  // Opens can overlap (a slow fetch, then files picked): the one asked for last is the one shown.
  let opening = 0;
  async function open(what: () => Promise<Opened>, confirmLoss = true): Promise<void> {
    if (confirmLoss && state.dirty && !confirm('Open another face? The changes to this one have not been saved.'))
      return;
    const mine = ++opening;
    try {
      const opened = await what();
      if (mine === opening) use(opened);
    } catch (e) {
      if (mine !== opening) return;
      if (e instanceof OpenError)
        report(
          `The face could not be opened; the face you had stays. ${e.problems.length ? '' : e.message}`,
          e.problems,
        );
      else report(`The face could not be opened: ${e instanceof Error ? e.message : String(e)}`);
    }
  }

  // ---- toolbar
  // the built-in faces: the default in facedata/, the others in facedata/faces/NAME/
  const builtinName = $<HTMLSelectElement>('#builtin-name');
  builtinName.replaceChildren(...DRAWN_FACES.map((name) => h('option', { value: name }, name)));
  $('#open-builtin').addEventListener('click', () => {
    const name = builtinName.value;
    void open(() =>
      openBuiltin(new URL(name === 'default' ? 'facedata/' : `facedata/faces/${name}/`, location.href).href),
    );
  });
  const fileInput = $<HTMLInputElement>('#open-files');
  fileInput.addEventListener('change', () => {
    const files = [...(fileInput.files ?? [])];
    fileInput.value = '';
    if (files.length) void open(() => openFiles(files, imageBaseOf(state.definition)));
  });
  $('#open-url-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const urls = $<HTMLInputElement>('#open-url').value.trim().split(/\s+/).filter(Boolean);
    if (urls.length) void open(() => openUrls(urls));
  });
  document.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) {
      e.preventDefault();
      document.body.classList.add('dropping');
    }
  });
  document.addEventListener('dragleave', (e) => {
    if (!e.relatedTarget) document.body.classList.remove('dropping');
  });
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dropping');
    const files = [...(e.dataTransfer?.files ?? [])];
    if (files.length) void open(() => openFiles(files, imageBaseOf(state.definition)));
  });
  undoButton.addEventListener('click', () => state.undo());
  redoButton.addEventListener('click', () => state.redo());
  debugBox.addEventListener('change', () => state.setDebug(debugBox.checked));

  const snippetEl = $('#snippet');
  /** Saves the face (or, from the identity panel, a person: a face of its own, which leaves the face being edited unsaved as it was). */
  async function save(split: 'one' | 'original', face?: FaceDefinition, name?: string): Promise<void> {
    try {
      const { definition, images, problems } = await withImageFiles(face ?? state.definition);
      const files = facedataFiles(definition, split, name);
      await downloadAll([...files, ...images]);
      snippetEl.textContent = snippet(files);
      if (!face) {
        state.markSaved();
        keep();
      }
      const saved = `Saved ${[...files, ...images].map((f) => f.name).join(', ')}.`;
      if (problems.length) report(`${saved} ${problems.join(' ')}`);
      else report(saved, [], 'note');
    } catch (e) {
      report(`The face could not be written: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  $('#save-one').addEventListener('click', () => void save('one'));
  $('#save-split').addEventListener('click', () => void save('original'));
  $('#copy-snippet').addEventListener('click', async () => {
    const text = snippet(facedataFiles(state.definition, 'original'));
    snippetEl.textContent = text;
    try {
      await navigator.clipboard.writeText(text);
      report('The snippet is on the clipboard.', [], 'note');
    } catch {
      getSelection()?.selectAllChildren(snippetEl);
      report('Copy the selected snippet (Ctrl+C).', [], 'note');
    }
  });

  // ---- keys: undo and redo anywhere but in a text field (which has its own)
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const t = e.target as HTMLElement;
    if (
      (t instanceof HTMLInputElement && (t.type === 'text' || t.type === 'number')) ||
      t instanceof HTMLTextAreaElement
    )
      return;
    const k = e.key.toLowerCase();
    if (k === 'z' && !e.shiftKey) {
      e.preventDefault();
      state.undo();
    } else if ((k === 'z' && e.shiftKey) || k === 'y') {
      e.preventDefault();
      state.redo();
    }
  });

  addEventListener('beforeunload', (e) => {
    if (storeTimer !== undefined) keep();
    if (!state.dirty) return;
    e.preventDefault();
    e.returnValue = '';
  });
  addEventListener('pagehide', () => {
    if (storeTimer !== undefined) keep();
  });

  // A share link of the demo (#joy=75&AU12.left=60, as the study kit's links give): the preview shows it.
  if (location.hash.length > 1) {
    const keys = channelKeys(state.face.channels);
    const link = parseLink(location.hash, keys);
    const set = toEmotionSet(link.values, keys);
    state.setPreview(
      Object.keys(set).length || !link.mood ? set : moodForFace(state.face, link.mood.valence, link.mood.arousal),
    );
  }
  for (const k of ['face', 'selection', 'preview', 'identity', 'view'] as const) pending.add(k);
  canvas.render();
  preview.renderStrip();
  renderViews();
  if (!stored) keep();
  (window as unknown as { editor: EditorState }).editor = state;
  requestAnimationFrame(() => {
    document.documentElement.dataset.ready = 'true';
  });
}

start().catch((e) => report(`The editor could not start: ${e instanceof Error ? e.message : String(e)}`));
