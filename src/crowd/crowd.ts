// Many faces on one canvas: createCrowd(canvas) draws any number of faces, each in a box of
// its own, with the canvas renderer and its shared frame cache, in the page's one animation
// loop. Each face has the emotion API of Grimace (setEmotion with fades, setMood,
// setExaggeration, getEmotion) and an `emotionset` event, and life and gaze of its own
// (setLife, lookAt, a `blink` event), which pause while the canvas is off screen or the page
// hidden, and speech (playVisemes: a timeline played on the crowd's clock); the canvas has role="img" and a label that
// says how many faces it shows (a page can
// give its own).
import { type CanvasBox, type CanvasRenderer, createCanvasRenderer } from '../render/canvas.js';
import { sharedFrameCache } from '../render/frame-cache.js';
import { clearToBox, displayRatio } from '../element/canvas-box.js';
import { FaceState } from '../element/state.js';
import { sharedTicker, type TickerClient } from '../element/ticker.js';
import { CrowdLife } from './crowd-life.js';
import { MOVING, REPAINT, type StepEvents, drawFace, stepFace } from './crowd-loop.js';
import type { Crowd, CrowdFace, CrowdOptions } from './crowd-types.js';
import { checkCrowdOptions, contentOrigin, countLabel, crowdTheme, watchPage } from './crowd-page.js';
import { blinked, crowdFace, faceSeed, newCrowdFace, spoken } from './crowd-face.js';

export type * from './crowd-types.js';

/** A crowd drawn on `canvas` (its CSS size is the drawing's size; the pixels follow it). */
export function createCrowd(canvas: HTMLCanvasElement, options: CrowdOptions = {}): Crowd {
  if (!canvas || typeof canvas.getContext !== 'function')
    throw new TypeError('createCrowd(canvas, options): canvas must be a <canvas> element');
  checkCrowdOptions('createCrowd(canvas, options)', options);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('createCrowd: no 2D canvas context');
  const cache = options.cache ?? sharedFrameCache;
  const members: Member[] = [];
  let dirty = true;
  let destroyed = false;
  const counts = { frames: 0, cached: 0, drawn: 0 };
  let added = 0;
  const ratio = (): number => options.pixelRatio ?? displayRatio(canvas);
  const labelCount = countLabel(canvas);
  const label = (): void => labelCount(members.length);

  interface Member {
    readonly api: CrowdFace;
    readonly state: FaceState;
    readonly life: CrowdLife;
    readonly renderer: CanvasRenderer;
    box: CanvasBox;
    readonly theme: Readonly<Record<string, string>> | undefined;
    /** Its picture is new this frame (a fade's step, or its life moved): drawn without the frame cache. */
    moved: boolean;
  }

  const events: StepEvents<Member> = {
    blinked: (m, times) => blinked(m.api, times),
    spoken: (m, seq) => spoken(m.api, seq),
    arrived: (m) => m.api.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: m.state.getEmotion() } })),
  };
  const client: TickerClient = {
    tick: (now) => {
      if (destroyed) return false;
      let flags = 0;
      const pr = ratio();
      for (const m of members) flags |= stepFace(m, now, pr, events);
      const painted = dirty || (flags & REPAINT) !== 0;
      if (painted) paint();
      // After a repaint, one more frame in the loop: a face set without a fade in the next
      // frame (by a requestAnimationFrame callback that runs before this loop) is painted in
      // that frame, not one frame later (leaving and re-joining the loop painted every other frame).
      return painted || (flags & MOVING) !== 0 || members.some((m) => m.state.isFading || m.life.moving);
    },
  };
  const wake = (): void => {
    dirty = true;
    if (!destroyed) sharedTicker().add(client);
  };

  function paint(): void {
    dirty = false;
    const pr = ratio();
    clearToBox(canvas, pr);
    counts.frames++;
    for (const m of members) drawFace(ctx!, m.renderer, m, m.box, pr, counts);
  }

  const resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => wake()) : null;
  resize?.observe(canvas);
  // Paused, its faces' clocks stop and the crowd leaves the loop.
  const page = watchPage(
    canvas,
    () => members,
    () => wake(),
  );

  const crowd: Crowd = {
    canvas,
    get faces() {
      return members.map((m) => m.api);
    },
    add(o) {
      if (destroyed) throw new Error('crowd.add: the crowd was destroyed');
      const { box, face, state, life } = newCrowdFace(o);
      life.setPaused(page.paused, performance.now());
      const renderer = createCanvasRenderer(face, {
        cache,
        theme: crowdTheme(canvas, face, o.theme),
        onChange: wake,
        onWarning: (m) => console.warn(`grimace-face crowd: ${m}`),
      });
      const api = crowdFace(face, state, life, faceSeed(++added), box, {
        changed: () => wake(),
        moved(next) {
          member.box = next;
          wake();
        },
        origin: () => contentOrigin(canvas),
        follow: page.follow,
        removed() {
          const i = members.indexOf(member);
          if (i < 0) return;
          members.splice(i, 1);
          renderer.destroy();
          label();
          wake();
        },
      });
      const member: Member = { api, state, life, renderer, box, theme: o.theme, moved: false };
      members.push(member);
      label();
      wake();
      return api;
    },
    refreshTheme() {
      for (const m of members) m.renderer.setTheme(crowdTheme(canvas, m.state.face, m.theme));
      wake();
    },
    get stats() {
      return { ...counts };
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      for (const m of members) m.api.stopSpeaking(); // their timelines' promises resolve
      sharedTicker().remove(client);
      resize?.disconnect();
      page.destroy();
      for (const m of members) m.renderer.destroy();
      members.length = 0;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, canvas.width, canvas.height);
    },
  };
  return crowd;
}
