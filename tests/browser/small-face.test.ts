// <grimace-face> drawn small: the SVG view draws its lines for the size it is shown at (the
// rule in src/render/plan-size.ts, loaded when the view is laid out), and again after a resize.
import { describe, expect, it } from 'vitest';
import { usePage } from './harness.js';

const { page } = usePage('<main id="box"></main>');

/** The drawn width of the head's outline (a line) and the brow (a brush: its added stroke), in face units. */
const widths = () =>
  page.evaluate(() => {
    const svg =
      document.querySelector('#box grimace-face')!.shadowRoot?.querySelector('svg') ??
      document.querySelector('#box svg')!;
    const head = svg.querySelector('[data-segment="head_crown"]')!,
      brow = svg.querySelector('[data-segment="brow_line"]')!;
    return { head: Number(head.getAttribute('stroke-width')), brow: Number(brow.getAttribute('stroke-width') ?? 0) };
  });

describe('a small face', () => {
  it('widens its thin lines at 40 px and draws them as defined again at 400 px', async () => {
    await page.evaluate(() => {
      const el = document.createElement('grimace-face');
      el.setAttribute('emotions', 'anger:1');
      el.style.cssText = 'display:block;width:40px;height:48px';
      document.getElementById('box')!.append(el);
    });
    // at 40 px (one device pixel each) a face unit is about 0.09 px: a line is at least 1 px
    await expect.poll(async () => (await widths()).head).toBeGreaterThan(8);
    expect((await widths()).brow).toBeGreaterThan(0);
    await page.evaluate(() => {
      (document.querySelector('#box grimace-face') as HTMLElement).style.cssText =
        'display:block;width:400px;height:480px';
    });
    await expect.poll(async () => (await widths()).head).toBe(4);
    expect((await widths()).brow).toBe(0);
  });

  it('captures a small face drawn for its size', async () => {
    const head = await page.evaluate(async () => {
      const el = document.querySelector('#box grimace-face') as any;
      const width = async (w: number) => {
        const text = await (await el.capture('svg', { width: w })).text();
        return Number(/data-segment="head_crown"[^>]*stroke-width="([\d.]+)"/.exec(text)?.[1]);
      };
      return { small: await width(40), large: await width(400) };
    });
    expect(head.small).toBeGreaterThan(8);
    expect(head.large).toBe(4);
  });

  it('taken out of the page, made small and put back, is drawn small though its frame did not change', async () => {
    await page.evaluate(() => {
      const el = document.createElement('grimace-face');
      el.setAttribute('emotions', 'anger:1');
      el.style.cssText = 'display:block;width:400px;height:480px';
      document.getElementById('box')!.replaceChildren(el);
    });
    await expect.poll(async () => (await widths()).head).toBe(4);
    await page.evaluate(
      () =>
        new Promise<void>((done) => {
          const el = document.querySelector('#box grimace-face') as HTMLElement;
          const svg = el.shadowRoot!.querySelector('svg')!;
          // The face's own size watch lets go when it is told the face left the page; this one, made
          // after it, is told in the same step, after it.
          const out = new ResizeObserver(([entry]) => {
            if (svg.isConnected || entry!.contentRect.width > 0) return;
            out.disconnect();
            done();
          });
          out.observe(svg);
          el.remove();
          el.style.cssText = 'display:block;width:40px;height:48px';
          (window as unknown as { removed: HTMLElement }).removed = el;
        }),
    );
    await page.evaluate(() =>
      document.getElementById('box')!.append((window as unknown as { removed: HTMLElement }).removed),
    );
    await expect.poll(async () => (await widths()).head).toBeGreaterThan(8);
  });
});
