// A face of a worker crowd (a Member) as it moves between bands: where each of its changes goes,
// what a band gets to start drawing it, and what is settled when it joins another band. The page
// keeps its state (checked, answering getEmotion) and life (settings and clock); a worker band
// runs its own copies, a page band draws the page's.
import type { CanvasBox } from '../render/canvas.js';
import type { FaceState } from '../element/state.js';
import type { BandFace } from './crowd-protocol.js';
import type { CrowdCall, CrowdFaceHooks, CrowdFaceOptions } from './crowd-types.js';
import { contentOrigin, crowdTheme } from './crowd-page.js';
import { crowdFace, faceSeed, newCrowdFace } from './crowd-face.js';
import { isOverlayCall } from './crowd-life.js';
import { type Band, type Member, faceId } from './crowd-bands.js';

/** Ends a state's fade where it was going (the page's copy of a face a worker fades). */
const settle = (state: FaceState): void => void state.step(Infinity);

/** What a worker crowd gives the faces it adds. */
export interface MemberHost {
  /** The crowd's element: the faces' colours and where their boxes start on the page. */
  readonly element: HTMLElement;
  /** Whether the crowd is paused now (a new face's life clock starts stopped). */
  readonly paused: boolean;
  nextId(): number;
  /** The face was moved or resized: the bands are placed again. */
  moved(): void;
  follow: CrowdFaceHooks['follow'];
  removed(member: Member): void;
}

/** A new face of a worker crowd (its options checked by newCrowdFace), with no band yet. */
export function newMember(o: CrowdFaceOptions, host: MemberHost): Member {
  const { box, face, state, life } = newCrowdFace(o);
  life.setPaused(host.paused, performance.now());
  const id = host.nextId();
  const api = crowdFace(face, state, life, faceSeed(id), box, {
    changed: (call) => send(member, call),
    moved(next) {
      member.box = next;
      host.moved();
    },
    origin: () => contentOrigin(host.element),
    follow: host.follow,
    removed: () => host.removed(member),
  });
  const member: Member = {
    id,
    api,
    state,
    life,
    moved: false,
    face,
    box,
    own: o.theme,
    theme: crowdTheme(host.element, face, o.theme),
    band: null,
    seq: 0,
    awaiting: 0,
    queued: [],
    start: { emotions: state.getEmotion(), exaggeration: state.exaggeration },
  };
  return member;
}

/** A fade has ended: the face's emotionset event. */
export function arrived(m: Member): void {
  m.awaiting = 0;
  m.api.dispatchEvent(new CustomEvent('emotionset', { detail: { emotions: m.state.getEmotion() } }));
}

/** A change made in the page's copy of the face, sent on to where the face is drawn. */
function send(m: Member, call: CrowdCall): void {
  if (isOverlayCall(call)) {
    // Made in the page's copy already; a band not yet placed gets it with the face.
    m.band?.call(m, call, m.seq);
    return;
  }
  const seq = ++m.seq;
  m.awaiting = 0;
  if (m.band?.inWorker === false) {
    m.band.call(m, call, seq);
    return;
  }
  if (m.state.isFading) m.awaiting = seq;
  if (!m.band) {
    m.queued.push({ seq, call }); // for a worker band, once placed
    return;
  }
  // A fade: its worker says when it ends, and the page's copy of the state goes to its
  // target at once (it is not drawn; a page band taking the face over shows the target).
  settle(m.state);
  m.band.call(m, call, seq);
}

/**
 * What `band` gets to draw the face, its box given in the band's pixels: where it was added (then its queued changes)
 * if it is new, else its target; its life goes on where it was (the page's copy of its clock at `now`), a gaze fade at
 * its end.
 */
export function bandFace(m: Member, box: CanvasBox, now: number): BandFace {
  const start = m.band === null ? m.start : { emotions: m.state.getEmotion(), exaggeration: m.state.exaggeration };
  return {
    id: m.id,
    faceId: faceId(m.face),
    box,
    theme: m.theme,
    ...start,
    life: m.life.settings,
    lifeMs: m.life.elapsed(now),
    lifeFrozen: m.life.frozen,
    gaze: m.life.gaze,
    speech: m.life.speech?.call ?? null,
  };
}

/** The face is drawn by `band` now (laid out with it): a fade it was in is settled, or handed to the band. */
export function join(m: Member, band: Band): void {
  const from = m.band;
  m.band = band;
  if (!band.inWorker) m.life.stale = true;
  if (from) {
    // Moved mid-fade: it is shown at its target now.
    if (from.inWorker ? m.awaiting !== 0 : m.state.isFading) {
      settle(m.state);
      arrived(m);
    }
  } else if (band.inWorker) {
    // Placed for the first time: the worker makes the changes made so far, from the start.
    settle(m.state);
    for (const q of m.queued) band.call(m, q.call, q.seq);
  } else m.awaiting = 0; // the page's ticker steps its state, changes and all
  m.queued.length = 0;
}
