// The researcher page's plots, as SVG and tables built from the summary: a confusion heat map,
// recognition by emotion and intensity, answers per blend, response-time boxes. Every number
// drawn is also written as text, so the page reads without the colours.
import { h, s } from './dom.js';
import type { Spread, StimulusSummary, Summary } from '../analysis/summary.js';

const TINTS: Record<string, string> = {
  joy: '#e0a100',
  surprise: '#1f9e9a',
  fear: '#7d57c1',
  sadness: '#3b7dd8',
  disgust: '#5b9a3a',
  anger: '#d24b3e',
  contempt: '#a0607e',
};
const FALLBACK = ['#888888', '#b07a4f', '#4f7ab0', '#7ab04f', '#b04f7a'];

export function tint(label: string, i: number): string {
  return TINTS[label] ?? FALLBACK[i % FALLBACK.length]!;
}

const pct = (x: number): string => `${Math.round(x * 100)}%`;

/** The charts' width in CSS pixels: drawn at the size they are shown, so text stays 12 px on a phone. */
function chartWidth(): number {
  const main = document.querySelector('main');
  return Math.round(Math.min(640, Math.max(300, (main?.clientWidth ?? 640) - 40)));
}

/** A label that phones show in three letters (the whole word in its title). */
function shortLabel(label: string, short = label.slice(0, 3)): HTMLElement {
  return h(
    'span',
    { title: label },
    h('span', { class: 'long' }, label),
    h('span', { class: 'short', 'aria-hidden': 'true' }, short),
  );
}

/** A count that may be split by ties (summary.ts's rule): whole numbers as they are, else to two places. */
const num = (x: number): string => (Number.isInteger(x) ? String(x) : x.toFixed(2));

/** Rows: shown emotion; columns: answered label; cell: answers that picked it, shaded by share of the row. */
export function confusionTable(summary: Summary): HTMLElement {
  const { rows, n, picked } = summary.confusion;
  if (!rows.length) return h('p', { class: 'empty' }, 'No single-emotion stimuli answered yet.');
  const head = h(
    'tr',
    {},
    h('th', { scope: 'col' }, shortLabel('shown ↓ answered →', '↓ →')),
    ...summary.labels.map((l) => h('th', { scope: 'col' }, shortLabel(l))),
    h('th', { scope: 'col' }, 'n'),
  );
  const body = rows.map((r) =>
    h(
      'tr',
      {},
      h('th', { scope: 'row' }, r),
      ...summary.labels.map((l) => {
        const count = picked[r]![l]!;
        const share = n[r] ? count / n[r]! : 0;
        const shown = num(count);
        return h(
          'td',
          {
            'data-shown': r,
            'data-answered': l,
            'data-count': shown,
            class: r === l ? 'diagonal' : undefined,
            style: `--share: ${share.toFixed(3)}`,
            title: `${r} shown, ${l} answered: ${shown} of ${n[r]} (${pct(share)})`,
          },
          shown,
        );
      }),
      h('td', { class: 'n', 'data-row-total': r }, n[r] ?? 0),
    ),
  );
  return h('table', { class: 'heat' }, h('thead', {}, head), h('tbody', {}, ...body));
}

/** Grouped bars: for each emotion, the recognition rate at each intensity. */
export function recognitionChart(
  summary: Pick<Summary, 'recognition'>,
  title = 'Recognition rate by emotion and intensity',
): Element {
  const emotions = Object.keys(summary.recognition);
  if (!emotions.length) return h('p', { class: 'empty' }, 'No single-emotion stimuli answered yet.');
  const levels = [...new Set(emotions.flatMap((e) => Object.keys(summary.recognition[e]!)))].sort(
    (a, b) => Number(a) - Number(b),
  );
  const W = chartWidth();
  const H = 240;
  const left = 36;
  const bottom = 40;
  const group = (W - left) / emotions.length;
  const bar = Math.min(22, (group - 12) / levels.length);
  const y = (v: number): number => 10 + (H - bottom - 10) * (1 - v);
  const svg = s('svg', {
    viewBox: `0 0 ${W} ${H}`,
    width: W,
    height: H,
    class: 'chart',
    role: 'img',
    'aria-label': title,
  });
  for (const v of [0, 0.5, 1]) {
    svg.append(
      s('line', { x1: left, x2: W, y1: y(v), y2: y(v), class: 'grid' }),
      s('text', { x: left - 4, y: y(v) + 4, class: 'axis', 'text-anchor': 'end' }, pct(v)),
    );
  }
  emotions.forEach((e, i) => {
    const x0 = left + i * group + (group - bar * levels.length) / 2;
    levels.forEach((lvl, j) => {
      const cell = summary.recognition[e]![lvl];
      if (!cell) return;
      const x = x0 + j * bar;
      const r = s('rect', {
        x: x + 1,
        y: y(cell.rate),
        width: bar - 2,
        height: Math.max(0, y(0) - y(cell.rate)),
        fill: tint(e, i),
        'fill-opacity': 0.35 + (0.65 * (j + 1)) / levels.length,
      });
      r.append(s('title', {}, `${e} at ${lvl}: ${pct(cell.rate)} of ${cell.n}`));
      svg.append(r);
    });
    svg.append(
      s(
        'text',
        { x: left + i * group + group / 2, y: H - bottom + 16, class: 'axis', 'text-anchor': 'middle' },
        group < 70 ? e.slice(0, 3) : e,
      ),
    );
  });
  svg.append(s('text', { x: left, y: H - 6, class: 'axis' }, `light to dark: intensity ${levels.join(', ')}`));
  const table = h(
    'table',
    { class: 'small' },
    h('thead', {}, h('tr', {}, h('th', {}, 'emotion'), ...levels.map((l) => h('th', {}, l)))),
    h(
      'tbody',
      {},
      ...emotions.map((e) =>
        h(
          'tr',
          {},
          h('th', { scope: 'row' }, e),
          ...levels.map((l) => {
            const c = summary.recognition[e]![l];
            return h('td', { 'data-emotion': e, 'data-intensity': l }, c ? `${pct(c.rate)} (${c.n})` : '—');
          }),
        ),
      ),
    ),
  );
  return h('div', { class: 'plot' }, svg, h('details', {}, h('summary', {}, 'As a table'), table));
}

/** One stacked bar per blend: the share of answers picking each label. */
export function blendBars(summary: Summary): Element {
  if (!summary.blends.length) return h('p', { class: 'empty' }, 'No blends in this study.');
  const labels = summary.labels;
  const rows = summary.blends.map((b) => {
    const total = labels.reduce((n, l) => n + b.picked[l]!, 0);
    const segs = labels.map((l, i) => {
      const share = total ? b.picked[l]! / total : 0;
      return share > 0
        ? h(
            'span',
            {
              class: 'seg',
              style: `flex-grow: ${share}; background: ${tint(l, i)}`,
              title: `${l}: ${b.picked[l]} (${pct(share)})`,
            },
            share >= 0.12 ? l : '',
          )
        : null;
    });
    return h(
      'div',
      { class: 'blend', 'data-stimulus': b.id },
      h('span', { class: 'blend-name' }, b.id, h('small', {}, ` n=${b.n}`)),
      h('span', { class: 'stack' }, ...(total ? segs : [h('span', { class: 'seg none' }, 'no answers yet')])),
    );
  });
  const legend = h(
    'p',
    { class: 'legend' },
    ...labels.map((l, i) => h('span', {}, h('i', { style: `background: ${tint(l, i)}` }), l)),
  );
  const table = h(
    'table',
    { class: 'small blend-table' },
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col' }, 'blend'),
        h('th', { scope: 'col' }, 'n'),
        ...labels.map((l) => h('th', { scope: 'col' }, l)),
      ),
    ),
    h(
      'tbody',
      {},
      ...summary.blends.map((b) => {
        const total = labels.reduce((n, l) => n + b.picked[l]!, 0);
        return h(
          'tr',
          { 'data-stimulus': b.id },
          h('th', { scope: 'row' }, b.id),
          h('td', { class: 'num' }, b.n),
          ...labels.map((l) =>
            h(
              'td',
              { class: 'num', 'data-label': l },
              total ? `${num(b.picked[l]!)} (${pct(b.picked[l]! / total)})` : '—',
            ),
          ),
        );
      }),
    ),
  );
  return h('div', { class: 'blends' }, legend, ...rows, table);
}

/** Boxes from the first to the third quartile, a line at the median, per shown emotion and for blends. */
export function rtChart(rt: Record<string, Spread>): Element {
  const keys = Object.keys(rt).filter((k) => rt[k]!.n > 0);
  if (!keys.length) return h('p', { class: 'empty' }, 'No answers yet.');
  const max = Math.max(...keys.map((k) => rt[k]!.q3)) * 1.1 || 1;
  const W = chartWidth();
  const row = 26;
  const left = 80;
  const H = keys.length * row + 30;
  const x = (ms: number): number => left + (W - left - 30) * (ms / max);
  const svg = s('svg', {
    viewBox: `0 0 ${W} ${H}`,
    width: W,
    height: H,
    class: 'chart',
    role: 'img',
    'aria-label': 'Response times',
  });
  keys.forEach((k, i) => {
    const r = rt[k]!;
    const yy = i * row + 6;
    const g = s('g', {});
    g.append(
      s('text', { x: left - 6, y: yy + 14, class: 'axis', 'text-anchor': 'end' }, k),
      s('rect', {
        x: x(r.q1),
        y: yy,
        width: Math.max(1, x(r.q3) - x(r.q1)),
        height: row - 8,
        fill: tint(k, i),
        'fill-opacity': 0.4,
      }),
      s('line', { x1: x(r.median), x2: x(r.median), y1: yy, y2: yy + row - 8, class: 'median' }),
      s(
        'title',
        {},
        `${k}: median ${(r.median / 1000).toFixed(1)} s, quartiles ${(r.q1 / 1000).toFixed(1)}–${(r.q3 / 1000).toFixed(1)} s, n=${r.n}`,
      ),
    );
    svg.append(g);
  });
  for (let t = 0; t <= 4; t++) {
    const ms = (max / 4) * t;
    svg.append(
      s('text', { x: x(ms), y: H - 6, class: 'axis', 'text-anchor': 'middle' }, `${(ms / 1000).toFixed(1)} s`),
    );
  }
  const sec = (ms: number): string => `${(ms / 1000).toFixed(2)} s`;
  const table = h(
    'table',
    { class: 'small rt-table' },
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        ...['shown', 'n', 'first quartile', 'median', 'third quartile'].map((t) => h('th', { scope: 'col' }, t)),
      ),
    ),
    h(
      'tbody',
      {},
      ...keys.map((k) =>
        h(
          'tr',
          { 'data-rt': k },
          h('th', { scope: 'row' }, k),
          h('td', { class: 'num' }, rt[k]!.n),
          h('td', { class: 'num' }, sec(rt[k]!.q1)),
          h('td', { class: 'num', 'data-median': rt[k]!.median }, sec(rt[k]!.median)),
          h('td', { class: 'num' }, sec(rt[k]!.q3)),
        ),
      ),
    ),
  );
  return h('div', { class: 'plot' }, svg, table);
}

export function stimulusTable(summary: Summary): HTMLElement {
  const labels = summary.labels;
  const fmt = (st: StimulusSummary): string =>
    Object.entries(st.shown)
      .filter(([, v]) => v > 0)
      .map(([k, v]) => `${k} ${Math.round(v * 100)}%`)
      .join(', ') || (st.mood ? `mood: valence ${st.mood[0]}, arousal ${st.mood[1]}` : 'neutral');
  const faces = new Set(summary.stimuli.map((st) => st.face)).size > 1;
  const top = (st: StimulusSummary): string => {
    const best = Math.max(...labels.map((l) => st.picked[l]!));
    return best > 0 ? labels.filter((l) => st.picked[l] === best).join(', ') : '—';
  };
  // The intensity column only for studies that ask it.
  const intensity = summary.stimuli.some((st) => st.meanIntensity !== undefined);
  const heads = [
    'stimulus',
    'shown',
    ...(faces ? ['face'] : []),
    'answers',
    'recognised',
    'most picked',
    ...(intensity ? ['mean intensity'] : []),
    'median time',
    'open in',
  ];
  return h(
    'table',
    { class: 'stimuli' },
    h('thead', {}, h('tr', {}, ...heads.map((t) => h('th', { scope: 'col' }, t)))),
    h(
      'tbody',
      {},
      ...summary.stimuli.map((st) =>
        h(
          'tr',
          { 'data-stimulus': st.id },
          h('th', { scope: 'row' }, st.id),
          h('td', {}, fmt(st)),
          faces ? h('td', { 'data-face': st.face }, st.face) : null,
          h('td', { class: 'num', 'data-n': st.n }, st.n),
          h('td', { class: 'num' }, st.recognition === undefined ? '—' : st.n ? pct(st.recognition) : '—'),
          h('td', {}, top(st)),
          intensity
            ? h('td', { class: 'num' }, st.meanIntensity === undefined ? '—' : st.meanIntensity.toFixed(1))
            : null,
          h('td', { class: 'num' }, st.n ? `${(st.rt.median / 1000).toFixed(1)} s` : '—'),
          h(
            'td',
            {},
            st.demoLink ? h('a', { href: st.demoLink, target: '_blank', rel: 'noopener' }, 'demo') : '',
            ' ',
            st.editorLink ? h('a', { href: st.editorLink, target: '_blank', rel: 'noopener' }, 'editor') : '',
          ),
        ),
      ),
    ),
  );
}
