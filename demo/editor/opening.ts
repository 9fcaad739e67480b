// Opening a face: from the built-in ones, from files picked or dropped, from addresses. Opens can
// overlap (a slow fetch, then files picked): the one asked for last is the one shown.
import { DRAWN_FACES } from '../../src/index.js';
import type { EditorState } from './state.js';
import { OpenError, imageBaseOf, openBuiltin, openFiles, openUrls, type Opened } from './io.js';
import type { Messages } from './messages.js';
import { $, h } from './dom.js';

export type Open = (what: () => Promise<Opened>, confirmLoss?: boolean) => Promise<void>;

/** An open that shows what it opened through `use`, or says why it could not, keeping the face. */
export function createOpen(state: EditorState, use: (opened: Opened) => void, report: Messages['report']): Open {
  let opening = 0;
  return async (what, confirmLoss = true) => {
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
  };
}

/** The toolbar's ways to open a face, and files dropped on the page. */
export function wireOpening(state: EditorState, open: Open): void {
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
  wireDrop(state, open);
}

function wireDrop(state: EditorState, open: Open): void {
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
}
