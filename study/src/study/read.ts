// Reads a study file: JSON with positions (json-locate.ts), then the JSON Schema
// (schema/study.schema.json, via Ajv), then the checks a schema cannot say (unique ids, emotion
// names the face knows, labels an attention check can pass with). Every problem carries
// file:line:column, like the Facedata reader's; nothing is skipped silently.
import Ajv, { type ErrorObject } from 'ajv';
import { readFileSync } from 'node:fs';
import { BUILT_IN_FACES, DRAWN_FACES, emotionValues, getDefaultFace, NAMED_IDENTITIES } from 'grimace-face';
import { TEXTS } from './texts.js';
import { identityCode } from './identity.js';
import { JsonSyntaxError, parseLocated, type LocatedJson, type Position } from './json-locate.js';
import schema from '../../schema/study.schema.json' with { type: 'json' };
import type { AttentionCheck, Demographic, EmotionSet, FaceSource, Outcome, Question, Scale, Study } from './types.js';

export interface StudyProblem {
  readonly file: string;
  readonly line: number;
  readonly column: number;
  /** Where in the document: a JSON Pointer (`/stimuli/3/emotions`). */
  readonly path: string;
  readonly message: string;
}

export function formatStudyProblem(p: StudyProblem): string {
  return `${p.file}:${p.line}:${p.column}: ${p.message}`;
}

export class StudyFileError extends Error {
  override readonly name = 'StudyFileError';
  constructor(readonly errors: readonly StudyProblem[]) {
    super(errors.map(formatStudyProblem).join('\n'));
  }
}

const validate = new Ajv({ allErrors: true, strict: false }).compile(schema);

/** Reads and checks the study file at `path`. Throws StudyFileError. */
export function readStudyFile(path: string): { study: Study; source: string } {
  let source: string;
  try {
    source = readFileSync(path, 'utf8');
  } catch (e) {
    throw new StudyFileError([
      { file: path, line: 0, column: 0, path: '', message: `cannot read the study file: ${(e as Error).message}` },
    ]);
  }
  return { study: readStudy(source, path), source };
}

/** Reads and checks a study file's text; `file` names it in problems. Throws StudyFileError. */
export function readStudy(text: string, file = 'study.json'): Study {
  const read = locate(text, file);
  if (read.problems.length) throw new StudyFileError(sortProblems(read.problems));
  return read.study;
}

/** A report of one problem at a JSON Pointer of the study file (on its key with `onKey`). */
export type Report = (path: string, message: string, onKey?: boolean) => void;

/** The study as read, its problems so far, and a way to add more at their places. */
export interface LocatedStudy {
  readonly study: Study;
  readonly problems: StudyProblem[];
  readonly report: Report;
}

/** Reads the text as far as it can without the faces' files. Throws StudyFileError for bad JSON or schema problems. */
export function locate(text: string, file = 'study.json'): LocatedStudy {
  let doc: LocatedJson;
  try {
    doc = parseLocated(text);
  } catch (e) {
    if (e instanceof JsonSyntaxError) throw new StudyFileError([{ file, ...e.position, path: '', message: e.message }]);
    throw e;
  }
  const problems: StudyProblem[] = [];
  const report: Report = (path, message, onKey = false) => {
    const pos = (onKey && doc.keys.get(path)) || nearest(doc, path);
    problems.push({ file, line: pos.line, column: pos.column, path, message });
  };
  if (!validate(doc.value)) {
    schemaProblems(validate.errors ?? [], report);
    throw new StudyFileError(sortProblems(problems));
  }
  const raw = doc.value as unknown as RawStudy;
  const study = normalise(raw);
  checkMeaning(study, raw, report);
  return { study, problems, report };
}

export function sortProblems(list: StudyProblem[]): StudyProblem[] {
  return list.sort((a, b) => a.line - b.line || a.column - b.column);
}

/** The position of `path`, or of its closest ancestor that has one. */
function nearest(doc: LocatedJson, path: string): Position {
  for (let p = path; ; p = p.slice(0, p.lastIndexOf('/'))) {
    const pos = doc.values.get(p);
    if (pos) return pos;
    if (p === '') return { line: 1, column: 1 };
  }
}

/** `/stimuli/3/emotions` → `stimuli[3].emotions` (how people read it). */
export function readablePath(pointer: string): string {
  const parts = pointer
    .split('/')
    .slice(1)
    .map((s) => s.replace(/~1/g, '/').replace(/~0/g, '~'));
  return parts.reduce((out, s) => (/^\d+$/.test(s) ? `${out}[${s}]` : out ? `${out}.${s}` : s), '') || 'the study';
}

function schemaProblems(
  errors: readonly ErrorObject[],
  report: (path: string, message: string, onKey?: boolean) => void,
): void {
  const seen = new Set<string>();
  for (const e of errors) {
    const where = readablePath(e.instancePath);
    // A face is one of two shapes: one message for it, not one per branch of the oneOf.
    if (e.schemaPath.includes('/properties/face/oneOf')) {
      const face = e.instancePath.replace(/\/face\/.*$/, '/face');
      const key = `face ${face}`;
      if (!seen.has(key))
        report(
          face,
          `${readablePath(face)}: a face is a built-in face's name ("default", "rosa") or { "facedata": ["face.xml", …] }`,
        );
      seen.add(key);
      continue;
    }
    let path = e.instancePath;
    let message: string;
    let onKey = false;
    if (e.keyword === 'additionalProperties') {
      const name = String(e.params.additionalProperty);
      path = `${e.instancePath}/${name.replace(/~/g, '~0').replace(/\//g, '~1')}`;
      message = `${where}: unknown property ${JSON.stringify(name)}`;
      onKey = true;
    } else if (e.keyword === 'required') {
      message = `${where}: missing property ${JSON.stringify(e.params.missingProperty)}`;
    } else if (e.keyword === 'enum') {
      message = `${where}: must be one of ${(e.params.allowedValues as unknown[]).map((v) => JSON.stringify(v)).join(', ')}`;
    } else if (e.keyword === 'propertyNames') {
      continue; // reported by its "pattern" error with the name
    } else if (e.keyword === 'pattern' && e.propertyName !== undefined) {
      path = `${e.instancePath}/${e.propertyName}`;
      message = `${where}: ${JSON.stringify(e.propertyName)} is not an emotion, action or expression name`;
      onKey = true;
    } else if (e.keyword === 'pattern') {
      message = `${where}: must be a name of letters, digits and _ . : + - (up to 64 characters, starting with a letter or digit)`;
    } else {
      message = `${where}: ${e.message ?? 'is not valid'}`;
    }
    const key = `${path} ${message}`;
    if (!seen.has(key)) report(path, message, onKey);
    seen.add(key);
  }
}

// The file as the schema admits it: every optional part may be absent.
type RawFace = string | { facedata: string[] };
interface RawPresentation {
  face?: RawFace;
  /** A person of the built-in face: `seed:…`, a named identity, or parameters. */
  identity?: string;
  size?: number;
  fade?: number;
  repeat?: number;
  exposure?: number;
  fixation?: number;
  mask?: number;
  iti?: number;
}
interface RawStudy {
  id: string;
  title: string;
  description?: string;
  consent: { text: string; agree?: string; decline?: string; declined?: string };
  panel?: { params?: string[] };
  demographics?: (Omit<Demographic, 'required'> & { required?: boolean })[];
  question: {
    type: Question['type'];
    prompt?: string;
    labels: string[];
    labelText?: Record<string, string>;
    scale?: Scale;
  };
  intensity?: Partial<Scale> & { prompt?: string };
  freeText?: { prompt?: string; maxLength?: number };
  defaults?: RawPresentation;
  stimuli: (RawPresentation & {
    id: string;
    emotions?: EmotionSet;
    mood?: [number, number];
    exaggeration?: number;
    block?: string;
    practice?: boolean;
    condition?: string;
  })[];
  order?: {
    randomize?: boolean;
    seed?: string;
    blocks?: string[];
    shuffleBlocks?: boolean;
    counterbalance?: 'none' | 'latin';
  };
  conditions?: string[];
  lang?: string;
  texts?: Record<string, string>;
  attentionChecks?: (Omit<AttentionCheck, 'emotions' | 'face' | 'size'> & {
    emotions?: EmotionSet;
    face?: RawFace;
    identity?: string;
    size?: number;
  })[];
  end?: {
    text?: string;
    completionCode?: string;
    codes?: Partial<Record<Outcome, string>>;
    allowedFailedChecks?: number;
    redirect?: string;
    redirectText?: string;
  };
}

const PROMPTS: Record<Question['type'], string> = {
  single: 'Which emotion does this face show?',
  multiple: 'Which emotions does this face show? Choose all that apply.',
  rating: 'How much does this face show each emotion?',
};

/**
 * The file's face → the kit's: "builtin" is the default face, and a built-in face that is a
 * named identity (the default face as another person, "ada") is that person, so that the
 * export records who was shown.
 */
function faceSource(raw: RawFace | undefined, fallback: FaceSource): FaceSource {
  if (raw === undefined) return fallback;
  if (
    typeof raw === 'string' &&
    Object.hasOwn(NAMED_IDENTITIES, raw) &&
    !(DRAWN_FACES as readonly string[]).includes(raw)
  )
    return { identity: identityCode(raw) };
  if (typeof raw === 'string') return { builtin: raw === 'builtin' ? 'default' : raw };
  return { facedata: raw.facedata };
}

/**
 * A presentation's face: its `identity` (a person of the built-in face, as its short code) or
 * its `face`, else the fallback; the one written closest to the stimulus wins. An identity
 * that names no one stays as written: checkMeaning refuses it.
 */
function presentedFace(
  raw: { face?: RawFace | undefined; identity?: string | undefined },
  fallback: FaceSource,
): FaceSource {
  if (raw.identity === undefined) return faceSource(raw.face, fallback);
  try {
    return { identity: identityCode(raw.identity) };
  } catch {
    return { identity: raw.identity };
  }
}

const DEFAULT_FACE: FaceSource = { builtin: 'default' };

function normalise(raw: RawStudy): Study {
  const d = raw.defaults ?? {};
  const face = presentedFace(d, DEFAULT_FACE);
  const size = d.size ?? 300;
  const q = raw.question;
  return {
    id: raw.id,
    title: raw.title,
    description: raw.description ?? '',
    consent: {
      text: raw.consent.text,
      agree: raw.consent.agree ?? 'I agree, start',
      decline: raw.consent.decline ?? 'I do not agree',
      declined:
        raw.consent.declined ??
        'You have chosen not to take part. Nothing about you has been stored. You can close this page.',
    },
    panel: { params: raw.panel?.params ?? [] },
    demographics: (raw.demographics ?? []).map((x) => ({ ...x, required: x.required ?? false })),
    question: {
      type: q.type,
      prompt: q.prompt ?? PROMPTS[q.type],
      labels: q.labels,
      labelText: Object.fromEntries(q.labels.map((l) => [l, q.labelText?.[l] ?? l])),
      scale: q.scale ?? { min: 0, max: 4, minText: 'not at all', maxText: 'very much' },
    },
    ...(raw.intensity && {
      intensity: {
        prompt: 'How intense is the expression?',
        min: 1,
        max: 5,
        minText: 'weak',
        maxText: 'strong',
        ...raw.intensity,
      },
    }),
    ...(raw.freeText && {
      freeText: {
        prompt: raw.freeText.prompt ?? 'Anything to add? (optional)',
        maxLength: raw.freeText.maxLength ?? 500,
      },
    }),
    stimuli: raw.stimuli.map((s) => ({
      id: s.id,
      emotions: s.emotions ?? {},
      ...(s.mood && { mood: s.mood }),
      exaggeration: s.exaggeration ?? 1,
      face: presentedFace(s, face),
      size: s.size ?? size,
      fade: s.fade ?? d.fade ?? 0,
      repeat: s.repeat ?? d.repeat ?? 1,
      ...(s.block !== undefined && { block: s.block }),
      timing: {
        iti: s.iti ?? d.iti ?? 0,
        fixation: s.fixation ?? d.fixation ?? 0,
        ...((s.exposure ?? d.exposure) !== undefined && { exposure: (s.exposure ?? d.exposure)! }),
        mask: s.mask ?? d.mask ?? 0,
      },
      practice: s.practice ?? false,
      ...(s.condition !== undefined && { condition: s.condition }),
    })),
    order: {
      randomize: raw.order?.randomize ?? true,
      seed: raw.order?.seed ?? raw.id,
      blocks: raw.order?.blocks ?? [],
      shuffleBlocks: raw.order?.shuffleBlocks ?? false,
      counterbalance: raw.order?.counterbalance ?? 'none',
    },
    conditions: raw.conditions ?? [],
    lang: raw.lang ?? 'en',
    texts: { ...TEXTS, ...raw.texts },
    attentionChecks: (raw.attentionChecks ?? []).map(({ identity, ...c }) => ({
      ...c,
      emotions: c.emotions ?? {},
      face: presentedFace({ face: c.face, identity }, face),
      size: c.size ?? size,
    })),
    end: {
      text: raw.end?.text ?? 'Thank you: every answer is saved. You can close this page.',
      codes: { ...(raw.end?.completionCode && { complete: raw.end.completionCode }), ...raw.end?.codes },
      allowedFailedChecks: raw.end?.allowedFailedChecks ?? 0,
      ...(raw.end?.redirect && { redirect: raw.end.redirect }),
      redirectText: raw.end?.redirectText ?? 'Return to the panel',
    },
  };
}

/** What the built-in face says about an emotion set: undefined when it can show it, else why not. */
function builtinProblem(set: EmotionSet): string | undefined {
  try {
    emotionValues(getDefaultFace(), set);
    return undefined;
  } catch (e) {
    return (e as Error).message;
  }
}

const isDefaultFace = (f: FaceSource): boolean => 'builtin' in f && f.builtin === 'default';

/** Where a presentation's face is written: its own `identity` or `face`, else the defaults'. */
export function facePath(
  raw: { face?: unknown; identity?: unknown },
  own: string,
  defaults: { identity?: unknown } = {},
): string {
  if (raw.identity !== undefined) return `${own}/identity`;
  if (raw.face !== undefined) return `${own}/face`;
  return defaults.identity !== undefined ? '/defaults/identity' : '/defaults/face';
}

function checkMeaning(study: Study, raw: RawStudy, report: Report): void {
  // Names and paths are checked here; the faces' files and emotions when they load (faces.ts).
  const faceChecked = new Set<string>();
  const checkFace = (f: FaceSource, path: string): void => {
    if (faceChecked.has(path)) return;
    faceChecked.add(path);
    if ('identity' in f) return; // checked with its presentation, below
    if ('builtin' in f) {
      if (!(BUILT_IN_FACES as readonly string[]).includes(f.builtin))
        report(
          path,
          `${readablePath(path)}: ${JSON.stringify(f.builtin)} is not a built-in face; use one of ${BUILT_IN_FACES.map((n) => JSON.stringify(n)).join(', ')}, or { "facedata": [...] }`,
        );
      return;
    }
    f.facedata.forEach((u, i) => {
      if (
        /^[a-z][a-z0-9+.-]*:/i.test(u) ||
        u.startsWith('/') ||
        u.startsWith('\\') ||
        u.split(/[\\/]/).includes('..')
      ) {
        report(
          `${path}/facedata/${i}`,
          `${readablePath(path)}.facedata[${i}]: ${JSON.stringify(u.slice(0, 80))} must be a path beside the study file (relative, without "..", no URL), so that the face can be checked when the server starts`,
        );
      } else if (!/\.xml$/i.test(u))
        report(`${path}/facedata/${i}`, `${readablePath(path)}.facedata[${i}]: a Facedata file ends in .xml`);
    });
  };
  // A person: the identity must name one, and a presentation gives a face or a person, not both.
  const checkIdentity = (r: { face?: RawFace; identity?: string } | undefined, own: string): void => {
    if (r?.identity === undefined) return;
    if (r.face !== undefined)
      report(
        `${own}/identity`,
        `${readablePath(own)}: give "face" or "identity", not both (a person is a person of the built-in face)`,
      );
    try {
      identityCode(r.identity);
    } catch (e) {
      report(
        `${own}/identity`,
        `${readablePath(`${own}/identity`)}: ${JSON.stringify(r.identity.slice(0, 80))} names no one: ${(e as Error).message}; give "seed:" and any text, a named identity, or parameters such as "face_width:0.3 hair:bun"`,
      );
    }
  };
  checkIdentity(raw.defaults, '/defaults');
  raw.stimuli.forEach((s, i) => checkIdentity(s, `/stimuli/${i}`));
  raw.attentionChecks?.forEach((c, i) => checkIdentity(c, `/attentionChecks/${i}`));
  if (raw.defaults?.face !== undefined) checkFace(faceSource(raw.defaults.face, DEFAULT_FACE), '/defaults/face');
  study.stimuli.forEach((s, i) => {
    checkFace(s.face, facePath(raw.stimuli[i]!, `/stimuli/${i}`, raw.defaults));
    if (raw.stimuli[i]!.emotions && raw.stimuli[i]!.mood)
      report(
        `/stimuli/${i}/mood`,
        `stimuli[${i}]: give "emotions" or "mood", not both (which one shows would be a guess)`,
      );
  });
  study.attentionChecks.forEach((c, i) =>
    checkFace(c.face, facePath(raw.attentionChecks![i]!, `/attentionChecks/${i}`, raw.defaults)),
  );
  const ids = new Map<string, string>();
  const unique = (id: string, path: string): void => {
    const first = ids.get(id);
    if (first)
      report(
        path,
        `${readablePath(path)}: id ${JSON.stringify(id)} is already used by ${readablePath(first.replace(/\/id$/, ''))}`,
      );
    else ids.set(id, path);
  };
  study.stimuli.forEach((s, i) => {
    unique(s.id, `/stimuli/${i}/id`);
    if (isDefaultFace(s.face) && raw.stimuli[i]!.emotions) {
      const why = builtinProblem(s.emotions);
      if (why) report(`/stimuli/${i}/emotions`, `stimuli[${i}].emotions: the built-in face cannot show this: ${why}`);
    }
    if (s.block !== undefined && study.order.blocks.length && !study.order.blocks.includes(s.block)) {
      report(`/stimuli/${i}/block`, `stimuli[${i}].block: ${JSON.stringify(s.block)} is not in order.blocks`);
    }
  });
  const labels = study.question.labels;
  labels.forEach((l, i) => {
    if (labels.indexOf(l) !== i)
      report(`/question/labels/${i}`, `question.labels[${i}]: ${JSON.stringify(l)} is listed twice`);
  });
  for (const key of Object.keys(raw.question.labelText ?? {})) {
    if (!labels.includes(key))
      report(
        `/question/labelText/${key}`,
        `question.labelText: ${JSON.stringify(key)} is not one of question.labels`,
        true,
      );
  }
  study.order.blocks.forEach((b, i) => {
    if (!study.stimuli.some((s) => s.block === b))
      report(`/order/blocks/${i}`, `order.blocks[${i}]: no stimulus is in block ${JSON.stringify(b)}`);
  });
  const scales: [string, Scale | undefined][] = [
    ['/question/scale', raw.question.scale],
    ['/intensity', study.intensity],
  ];
  for (const [path, s] of scales) {
    if (s && s.min >= s.max) report(path, `${readablePath(path)}: min (${s.min}) must be below max (${s.max})`);
  }
  const trials = Math.min(
    ...(study.conditions.length ? study.conditions : [undefined]).map((c) =>
      study.stimuli
        .filter((s) => !s.practice && (c === undefined || s.condition === undefined || s.condition === c))
        .reduce((n, s) => n + s.repeat, 0),
    ),
  );
  study.attentionChecks.forEach((c, i) => {
    unique(c.id, `/attentionChecks/${i}/id`);
    if (!labels.includes(c.answer))
      report(
        `/attentionChecks/${i}/answer`,
        `attentionChecks[${i}].answer: ${JSON.stringify(c.answer)} is not one of question.labels`,
      );
    if (c.after > trials)
      report(
        `/attentionChecks/${i}/after`,
        `attentionChecks[${i}].after: ${c.after} is past the last of the ${trials} stimulus trials`,
      );
    if (isDefaultFace(c.face)) {
      const why = builtinProblem(c.emotions);
      if (why)
        report(
          `/attentionChecks/${i}/emotions`,
          `attentionChecks[${i}].emotions: the built-in face cannot show this: ${why}`,
        );
    }
  });
  if (raw.end?.completionCode !== undefined && raw.end.codes?.complete !== undefined)
    report('/end/completionCode', 'end: give "completionCode" or "codes.complete", not both');
  if (study.end.redirect) {
    for (const m of study.end.redirect.matchAll(/\{([^}]*)\}/g)) {
      if (!['code', 'outcome', ...study.panel.params].includes(m[1]!))
        report('/end/redirect', `end.redirect: {${m[1]}} is not {code}, {outcome} or a parameter in panel.params`);
    }
  }
  study.stimuli.forEach((s, i) => {
    if (s.condition !== undefined && !study.conditions.includes(s.condition))
      report(`/stimuli/${i}/condition`, `stimuli[${i}].condition: ${JSON.stringify(s.condition)} is not in conditions`);
    if (s.timing.mask > 0 && s.timing.exposure === undefined)
      report(`/stimuli/${i}`, `stimuli[${i}]: a mask follows a timed exposure: give "exposure" too`);
    if (s.practice && s.block !== undefined)
      report(`/stimuli/${i}/block`, `stimuli[${i}]: practice trials come first, in no block`);
  });
  if (study.stimuli.every((s) => s.practice)) report('/stimuli', 'stimuli: every stimulus is a practice trial');
  for (const c of study.conditions) {
    if (!study.stimuli.some((s) => !s.practice && (s.condition === undefined || s.condition === c)))
      report('/conditions', `conditions: condition ${JSON.stringify(c)} has no stimulus`);
  }
  if (study.order.counterbalance === 'latin' && study.order.blocks.length < 2)
    report('/order/counterbalance', 'order.counterbalance: a Latin square needs at least two blocks in order.blocks');
  if (study.order.counterbalance === 'latin' && study.order.shuffleBlocks)
    report('/order/shuffleBlocks', 'order: shuffle the blocks or counterbalance them, not both');
  for (const key of Object.keys(raw.texts ?? {})) {
    if (!(key in TEXTS))
      report(
        `/texts/${key}`,
        `texts: ${JSON.stringify(key)} is not a text of the participant page (see the list in study/README.md)`,
        true,
      );
  }
  const demoIds = new Set<string>();
  study.demographics.forEach((d, i) => {
    if (demoIds.has(d.id))
      report(`/demographics/${i}/id`, `demographics[${i}].id: ${JSON.stringify(d.id)} is used twice`);
    demoIds.add(d.id);
    if (d.type === 'choice' && !d.options?.length)
      report(`/demographics/${i}`, `demographics[${i}]: a "choice" needs "options"`);
    if (d.min !== undefined && d.max !== undefined && d.min > d.max)
      report(`/demographics/${i}/min`, `demographics[${i}]: min is above max`);
  });
}
