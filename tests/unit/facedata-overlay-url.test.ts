// Overlay URLs: the reader refuses, at the overlay's place, every URL the renderers would leave
// out, by the renderers' own rule (facedata/image-url.ts).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { FacedataError, readFacedata, type FacedataSource } from '../../src/facedata/index.js';
import { isAllowedImageUrl } from '../../src/facedata/image-url.js';
import { overlaySource } from '../../src/render/url.js';

const FILE = 'tests/fixtures/invalid/overlay-urls.xml';

function problems(sources: readonly FacedataSource[]): FacedataError['errors'] {
  try {
    readFacedata(sources);
  } catch (e) {
    if (e instanceof FacedataError) return e.errors;
    throw e;
  }
  return [];
}

describe('overlay URLs at read', () => {
  const xml = readFileSync(FILE, 'utf8');
  const lines = xml.split('\n');
  // Where each <overlay> is, read off the fixture: one per line.
  const overlays = lines.flatMap((text, i) => {
    const id = /<overlay id="([^"]+)"/.exec(text)?.[1];
    return id ? [{ id, line: i + 1, column: text.indexOf('<overlay') + 1 }] : [];
  });

  it('each refused kind is a problem at its <overlay>, file:line:column; the allowed one is not', () => {
    const found = problems([{ xml, url: 'overlay-urls.xml' }]);
    const refused = overlays.filter((o) => o.id !== 'allowed');
    expect(refused.length).toBeGreaterThan(10);
    expect(found.map((p) => `${p.file}:${p.line}:${p.column} <${p.element}>`)).toEqual(
      refused.map((o) => `overlay-urls.xml:${o.line}:${o.column} <overlay>`),
    );
    for (const p of found)
      expect(p.message).toMatch(
        /^has url=".*", which is not allowed \(only http:, https:, relative paths and data:image\//,
      );
    expect(found[0]!.message).toBe(
      'has url="javascript:alert(1)", which is not allowed (only http:, https:, relative paths and data:image/png|jpeg|gif|webp|svg+xml)',
    );
  });

  it('the reader and the renderer judge every URL alike', () => {
    for (const o of overlays) {
      const one = `<facedata>${lines[o.line - 1]}</facedata>`;
      const readerRefuses = problems([{ xml: one, url: 'https://faces.example/f/face.xml' }]).length > 0;
      const url = /url="([^"]*)"/
        .exec(lines[o.line - 1]!)![1]!
        .replace(/&#x([0-9a-f]+);/gi, (_, h: string) => String.fromCodePoint(parseInt(h, 16)))
        .replace(/&#(\d+);/g, (_, d: string) => String.fromCodePoint(Number(d)))
        .replace(/&lt;/g, '<')
        .replace(/&gt;/g, '>')
        .trim();
      const rendererRefuses = 'error' in overlaySource(url, 'https://faces.example/f/face.xml');
      expect([o.id, readerRefuses], o.id).toEqual([o.id, rendererRefuses]);
    }
  });

  it('a relative URL is judged as resolved against its file, and the message says so', () => {
    const overlay = '<facedata>\n  <overlay id="hair" url="hair.png"/>\n</facedata>';
    expect(problems([{ xml: overlay, url: 'https://faces.example/f/face.xml' }])).toEqual([]);
    expect(problems([{ xml: overlay, url: 'faces/face.xml' }])).toEqual([]);
    expect(isAllowedImageUrl('file:///faces/hair.png')).toBe(false);
    expect(problems([{ xml: overlay, url: 'file:///faces/face.xml' }])).toEqual([
      {
        file: 'file:///faces/face.xml',
        line: 2,
        column: 3,
        element: 'overlay',
        message:
          'has url="hair.png" (against its file\'s URL: "file:///faces/hair.png"), which is not allowed (only http:, https:, relative paths and data:image/png|jpeg|gif|webp|svg+xml)',
      },
    ]);
  });
});
