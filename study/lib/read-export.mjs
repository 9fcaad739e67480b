// Reading the study kit's exports back, in plain JavaScript for plain Node (no build, no
// TypeScript): `import { readExport } from 'grimace-study/read-export'`. A JSON or CSV export
// (answers) becomes rows whose `shown` and `answered` are emotion sets ({ joy: 0.75 }), the
// library's shape, ready for `evaluate` or a statistics script.

/**
 * CSV text → records (RFC 4180: quoted cells, doubled quotes, CRLF or LF). Cells keep the
 * export's formula guard (a leading ' on text that starts with = + - @ tab or CR).
 * @param {string} text
 * @returns {Record<string, string>[]}
 */
export function parseCsv(text) {
  const table = [];
  let row = [];
  let cell = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        cell += '"';
        i++;
      } else if (c === '"') quoted = false;
      else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') {
      row.push(cell);
      cell = '';
    } else if (c === '\n' || c === '\r') {
      if (c === '\r' && text[i + 1] === '\n') i++;
      row.push(cell);
      table.push(row);
      row = [];
      cell = '';
    } else cell += c;
  }
  if (cell || row.length) table.push([...row, cell]);
  const [head = [], ...body] = table;
  return body.map((r) => Object.fromEntries(head.map((h, i) => [h, r[i] ?? ''])));
}

/**
 * The export's emotion-set cells ("joy:0.75 surprise:0.5", what the library's formatEmotions
 * writes) → { joy: 0.75, surprise: 0.5 }.
 * @param {string} text
 * @returns {Record<string, number>}
 */
function emotionCell(text) {
  const out = {};
  for (const part of text.trim().split(/\s+/)) {
    if (!part) continue;
    const at = part.lastIndexOf(':');
    const value = Number(part.slice(at + 1));
    if (at <= 0 || !Number.isFinite(value)) throw new Error(`not an emotion set: ${JSON.stringify(text.slice(0, 60))}`);
    out[part.slice(0, at)] = value;
  }
  return out;
}

/**
 * A JSON or CSV export of answers → one row per answer: what was shown and what was answered,
 * as emotion sets.
 * @param {string} text
 * @returns {import('./read-export.d.mts').ReadBack[]}
 */
export function readExport(text) {
  const t = text.trimStart();
  if (t.startsWith('{') || t.startsWith('[')) {
    const doc = JSON.parse(t);
    const rows = Array.isArray(doc) ? doc : doc.answers;
    return rows.map((r) => ({
      stimulusId: r.stimulus_id,
      kind: r.kind,
      participant: r.participant,
      version: r.study_version,
      practice: r.practice === true,
      shown: r.shown,
      identity: r.identity ?? '',
      answered: r.answered,
      rtMs: r.rt_ms,
      demoLink: r.demo_link,
    }));
  }
  return parseCsv(text).map((r) => ({
    stimulusId: r.stimulus_id,
    kind: r.kind,
    participant: r.participant,
    version: Number(r.study_version),
    practice: r.practice === 'true',
    shown: emotionCell(r.emotions ?? ''),
    identity: r.identity ?? '',
    answered: emotionCell(r.answered ?? ''),
    rtMs: Number(r.rt_ms),
    demoLink: r.demo_link,
  }));
}
