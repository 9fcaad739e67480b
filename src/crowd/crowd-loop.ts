// One frame of a crowd's face, for every loop that draws crowd faces: createCrowd's, a page
// band's and a worker's. Each steps its faces with stepFace and draws them with drawFace, so
// a face is stepped and drawn the same way wherever it is drawn.
import type { CanvasBox, CanvasRenderer } from '../render/canvas.js';
import type { FaceState } from '../element/state.js';
import type { CrowdLife } from './crowd-life.js';

/** A crowd face as the loops see it. `moved`: its picture is new this frame (drawn without the frame cache). */
export interface LoopFace {
  readonly state: FaceState;
  readonly life: CrowdLife;
  box: CanvasBox;
  moved: boolean;
}

/** What a face's step reports, to the loop that owns it. */
export interface StepEvents<M> {
  blinked(face: M, times: readonly number[]): void;
  spoken(face: M, seq: number): void;
  arrived(face: M): void;
}

/**
 * stepFace's flags: the face must be drawn again; it is still moving (a fade, or life), so the loop runs another frame.
 */
export const REPAINT = 1,
  MOVING = 2;

/**
 * Steps one face's life and fade to `now` (page pixel ratio `ratio`), reporting its events; returns REPAINT | MOVING
 * flags.
 */
export function stepFace<M extends LoopFace>(m: M, now: number, ratio: number, on: StepEvents<M>): number {
  let flags = 0;
  if (m.life.moving) {
    if (m.life.frame(now)) on.blinked(m, m.life.blinks);
    if (m.life.speech?.ended) on.spoken(m, m.life.speech.ended);
    if (m.life.lifted(m.box.height, ratio)) flags |= REPAINT; // breathing moved it
    if (m.life.moving) flags |= MOVING;
  }
  const progress = m.state.step(now);
  m.moved = progress === 'fading' || progress === 'overlay';
  if (progress === undefined) return flags;
  if (progress === 'arrived') on.arrived(m);
  else if (progress === 'fading') flags |= MOVING;
  return flags | REPAINT;
}

/** Draw counts: pictures drawn from the frame cache, and drawn anew. */
export interface DrawCounts {
  cached: number;
  drawn: number;
}

/**
 * Draws one face in `box` (the crowd's or band's CSS pixels) at ratio `ratio`. A picture new this
 * frame skips the cache (its key would be wasted work); a living face at rest between its blinks
 * and glances is a picture drawn before.
 */
export function drawFace(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  renderer: CanvasRenderer,
  m: LoopFace,
  box: CanvasBox,
  ratio: number,
  counts: DrawCounts,
): void {
  if (renderer.draw(ctx, m.state.frame, m.life.boxFor(box, ratio), ratio, m.moved) === 'cache') counts.cached++;
  else counts.drawn++;
}
