// Every relative link and image in README.md, docs/*.md and study/README.md points at a file that exists, and
// every #anchor at a heading of its page, as GitHub makes heading anchors: a page that moves or
// a heading that is renamed cannot leave a dead link behind.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ROOT, docPages } from '../readme-blocks.js';

/** The page's text outside fenced code blocks and inline code, line by line. */
function prose(text: string): string[] {
  let fenced = false;
  return text.split('\n').map((line) => {
    if (/^\s*```/.test(line)) {
      fenced = !fenced;
      return '';
    }
    return fenced ? '' : line.replace(/`[^`]*`/g, '``');
  });
}

/** GitHub's anchor for a heading: its text lowercased, punctuation dropped, spaces as hyphens. */
export function headingSlug(heading: string): string {
  return heading
    .replace(/\[([^\]]*)\]\([^)]*\)/g, '$1')
    .replace(/[`*]/g, '')
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{N}\s_-]/gu, '')
    .replace(/\s/g, '-');
}

function anchors(file: string): Set<string> {
  const seen = new Map<string, number>();
  const out = new Set<string>();
  let fenced = false;
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    if (/^\s*```/.test(line)) fenced = !fenced;
    const m = fenced ? null : /^#{1,6}\s+(.*?)\s*#*\s*$/.exec(line);
    if (!m) continue;
    const base = headingSlug(m[1]!);
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    out.add(n === 0 ? base : `${base}-${n}`);
  }
  return out;
}

describe('links in the README and docs/', () => {
  it('finds headings as GitHub names them', () => {
    expect(headingSlug('In a page: the `<grimace-face>` element')).toBe('in-a-page-the-grimace-face-element');
    expect(headingSlug('Many faces: the canvas renderer and crowds')).toBe('many-faces-the-canvas-renderer-and-crowds');
    expect(headingSlug('Actions, sides and named expressions (extensions)')).toBe(
      'actions-sides-and-named-expressions-extensions',
    );
  });

  it('the README stays a front page (at most 250 lines): the rest belongs in docs/', () => {
    expect(readFileSync(join(ROOT, 'README.md'), 'utf8').split('\n').length).toBeLessThanOrEqual(250);
  });

  const pages = [...docPages(), 'study/README.md'];
  it('there are pages besides the README', () => {
    expect(pages.length).toBeGreaterThan(5);
  });

  for (const page of pages) {
    it(`${page}: every relative link and #anchor resolves`, () => {
      const dead: string[] = [];
      let count = 0;
      prose(readFileSync(join(ROOT, page), 'utf8')).forEach((line, i) => {
        for (const m of line.matchAll(/!?\[[^\]]*\]\(([^)\s]+)(?:\s+"[^"]*")?\)/g)) {
          const target = m[1]!;
          if (/^[a-z][a-z0-9+.-]*:/i.test(target)) continue; // https:, mailto:: not ours to check
          count++;
          const [path, anchor] = target.split('#') as [string, string | undefined];
          const file = path === '' ? join(ROOT, page) : join(dirname(join(ROOT, page)), decodeURI(path));
          const where = `${page}:${i + 1}: ${target}`;
          if (!existsSync(file)) {
            dead.push(`${where} (no such file: ${relative(ROOT, file)})`);
          } else if (anchor !== undefined) {
            if (!file.endsWith('.md') || statSync(file).isDirectory())
              dead.push(`${where} (an anchor into a file that is not a page)`);
            else if (!anchors(file).has(anchor))
              dead.push(`${where} (no heading #${anchor} in ${relative(ROOT, file)})`);
          }
        }
      });
      expect(dead).toEqual([]);
      if (page === 'README.md') expect(count).toBeGreaterThan(10);
    });
  }
});
