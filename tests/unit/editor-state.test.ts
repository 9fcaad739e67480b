// The face editor's state (demo/editor/state.ts, history.ts, edits.ts) and the node identity
// helpers it edits through (src/core/node-identity.ts): one definition with an undo history,
// edits that share what they do not change, and nodes addressed across compiles.
import { describe, expect, it } from 'vitest';
import { evaluate, getDefaultFace } from '../../src/index.js';
import type { FaceDefinition } from '../../src/index.js';
import { History } from '../../demo/editor/history.js';
import { EditorState } from '../../demo/editor/state.js';
import { describePath, explainRefusal } from '../../demo/editor/explain.js';
import { addInfluence, changeSplineType, removeInfluence, setIn } from '../../demo/editor/edits.js';
import {
  moveNodes,
  nodeKeyAt,
  nodePosition,
  nodeUses,
  nodenumOf,
  pointOfNodenum,
  setMusclePoint,
  setNodePosition,
} from '../../src/core/node-identity.js';

const DEF = getDefaultFace().definition;

describe('History', () => {
  it('commits, undoes and redoes, and a new commit drops the redo steps', () => {
    const h = new History(0);
    expect(h.commit(1, 'a')).toBe(true);
    expect(h.commit(2, 'b')).toBe(true);
    expect([h.present, h.canUndo, h.canRedo, h.undoLabel]).toEqual([2, true, false, 'b']);
    expect(h.undo()).toBe(true);
    expect([h.present, h.redoLabel]).toEqual([1, 'b']);
    expect(h.undo()).toBe(true);
    expect(h.undo()).toBe(false);
    expect(h.present).toBe(0);
    expect(h.redo()).toBe(true);
    expect(h.present).toBe(1);
    h.commit(5, 'c');
    expect(h.canRedo).toBe(false);
    expect(h.depth).toEqual({ past: 2, future: 0 });
  });

  it('ignores a commit of the present value', () => {
    const h = new History('x');
    expect(h.commit('x', 'same')).toBe(false);
    expect(h.canUndo).toBe(false);
  });

  it('merges commits with the same key until sealed: a drag is one step', () => {
    const h = new History(0);
    for (let i = 1; i <= 10; i++) h.commit(i, 'drag', 'drag 1');
    expect(h.depth.past).toBe(1);
    h.seal();
    h.commit(11, 'drag', 'drag 1');
    expect(h.depth.past).toBe(2);
    h.commit(12, 'other', 'drag 2');
    expect(h.depth.past).toBe(3);
    h.undo();
    h.undo();
    expect(h.present).toBe(10);
    h.undo();
    expect(h.present).toBe(0);
  });

  it('does not merge after an undo, and keeps at most `limit` steps', () => {
    const h = new History(0, { limit: 3 });
    h.commit(1, 'a', 'k');
    h.undo();
    h.commit(2, 'b', 'k');
    expect([h.present, h.depth.past]).toEqual([2, 1]);
    for (let i = 3; i < 10; i++) h.commit(i, 'n');
    expect(h.depth.past).toBe(3);
    h.reset(42);
    expect([h.present, h.canUndo, h.canRedo]).toEqual([42, false, false]);
  });
});

describe('node identity', () => {
  it('maps a spline point to its node number and back (a joiner has A, R0, R3, B given)', () => {
    expect([0, 1, 2, 3].map((p) => nodenumOf('joiner', p))).toEqual([0, 1, 4, 5]);
    expect([0, 1, 2, 3, 4, 5].map((n) => pointOfNodenum('joiner', n))).toEqual([0, 1, -1, -1, 2, 3]);
    expect(nodenumOf('cubicbezier', 3)).toBe(3);
  });

  it('moves a shared node once, in every segment that uses it, and shares what it did not change', () => {
    const shared = [...nodeUses(DEF)].find(
      ([, uses]) => new Set(uses.map((u) => u.segmentId)).size > 1 && !uses[0]!.static,
    )!;
    expect(shared).toBeDefined();
    const [key, uses] = shared;
    const at = nodePosition(DEF, key)!;
    const moved = moveNodes(DEF, [key, key], 3, -2);
    expect(nodePosition(moved, key)).toEqual({ x: at.x + 3, y: at.y - 2 });
    for (const u of uses)
      expect(moved.features[u.feature]!.segments[u.segment]!.spline.points[u.point]).toMatchObject({
        x: at.x + 3,
        y: at.y - 2,
      });
    // features that do not use the node are the same objects
    const using = new Set(uses.map((u) => u.feature));
    DEF.features.forEach((f, i) => {
      if (!using.has(i)) expect(moved.features[i]).toBe(f);
    });
    expect(moved.emotions).toBe(DEF.emotions);
    // and the compiled face has the node there in every segment
    const seg = uses[0]!;
    expect(nodeKeyAt(moved, seg.segmentId, seg.nodenum)).toBe(key);
  });

  it('leaves the definition alone for an unknown key, and moves a muscle point', () => {
    expect(setNodePosition(DEF, 'no such node', 1, 1)).toBe(DEF);
    const m = DEF.muscleGroups[0]!.muscles[0]!;
    const next = setMusclePoint(DEF, m.id, 1, 5, 6);
    expect(next.muscleGroups[0]!.muscles[0]!.spline.points[1]).toMatchObject({ x: 5, y: 6 });
    expect(next.features).toBe(DEF.features);
  });
});

describe('EditorState', () => {
  const lipCorner = (): string => nodeKeyAt(DEF, 'lip_upper', 3)!;

  it('moves a node, and undo gives back exactly the face it had', () => {
    const state = new EditorState(DEF);
    const before = evaluate(state.face, { joy: 0.5 });
    const key = lipCorner();
    const p = nodePosition(DEF, key)!;
    for (let i = 1; i <= 5; i++)
      expect(state.edit('drag', (d) => setNodePosition(d, key, p.x - i, p.y + i), 'drag 1').ok).toBe(true);
    state.seal();
    expect(state.history.depth.past).toBe(1);
    expect(state.dirty).toBe(true);
    expect(evaluate(state.face, { joy: 0.5 }).segments.lip_upper!.points[3]).not.toEqual(
      before.segments.lip_upper!.points[3],
    );
    expect(state.undo()).toBe(true);
    expect(state.definition).toBe(DEF);
    expect(state.dirty).toBe(false);
    expect(evaluate(state.face, { joy: 0.5 })).toEqual(before);
    expect(state.redo()).toBe(true);
    expect(nodePosition(state.definition, key)).toEqual({ x: p.x - 5, y: p.y + 5 });
  });

  it('refuses an edit whose face does not compile, and keeps the face', () => {
    const state = new EditorState(DEF);
    const face = state.face;
    const r = state.edit('bad', (d) => setIn(d, ['features', 0, 'segments', 0, 'width'], Number.NaN));
    expect(r.ok).toBe(false);
    // in a person's words: the place as the outline names it, what it must be, and what to do
    const id = DEF.features[0]!.segments[0]!.id;
    expect(r.error).toBe(
      `This change was not made: segment "${id}", width must be a finite number within ±1000000, and would be NaN. Change the value, or undo.`,
    );
    expect(r.error).not.toMatch(/compileFace|definition\./);
    expect(r.where).toEqual({ kind: 'segment', id });
    expect(state.face).toBe(face);
    expect(state.history.canUndo).toBe(false);
  });

  it('names every kind of place a refusal can be about, as the outline does', () => {
    const joy = DEF.emotions.findIndex((e) => e.label === 'joy');
    const muscle = DEF.emotions[joy]!.influences[0]!.muscle;
    const g = DEF.muscleGroups[0]!,
      m = g.muscles[0]!;
    expect(describePath(DEF, `emotions[${joy}].influences[0].mapping.y1`)).toEqual({
      place: `emotion "joy", its influence on "${muscle}", mapping, y1`,
      where: { kind: 'channel', channel: 'emotions', index: joy },
    });
    expect(describePath(DEF, 'muscleGroups[0].muscles[0].initTension')).toEqual({
      place: `muscle "${m.id}", rest tension`,
      where: { kind: 'muscle', muscle: m.id },
    });
    expect(describePath(DEF, 'overlays[0].x')).toEqual({
      place: 'overlay "hair", x',
      where: { kind: 'overlay', index: 0 },
    });
    expect(explainRefusal('writeFacedata: something odd', DEF)).toEqual({
      text: 'This change was not made: something odd',
    });
  });

  it('adds and removes an influence, and the emotion changes with it', () => {
    const state = new EditorState(DEF);
    const joy = { kind: 'emotions', index: DEF.emotions.findIndex((e) => e.label === 'joy') } as const;
    // a muscle joy does not pull
    const m = DEF.muscleGroups
      .flatMap((g) => g.muscles)
      .find((x) => !DEF.emotions[joy.index]!.influences.some((i) => i.muscle === x.id))!;
    const before = evaluate(state.face, { joy: 1 }).muscles[m.id]!.tension;
    expect(state.edit('add', (d) => addInfluence(d, joy, m.group, m.id)).ok).toBe(true);
    expect(evaluate(state.face, { joy: 1 }).muscles[m.id]!.tension).not.toBe(before);
    const i = state.definition.emotions[joy.index]!.influences.findIndex((x) => x.muscle === m.id);
    state.edit('remove', (d) => removeInfluence(d, joy, i));
    expect(evaluate(state.face, { joy: 1 }).muscles[m.id]!.tension).toBe(before);
  });

  it('drops a selection the definition no longer has (after undo), and notifies once per batch', () => {
    const state = new EditorState(DEF);
    const seen: string[][] = [];
    state.subscribe((k) => seen.push([...k].sort()));
    const joy = { kind: 'emotions', index: 0 } as const;
    const m = DEF.muscleGroups
      .flatMap((g) => g.muscles)
      .find((x) => !DEF.emotions[0]!.influences.some((i) => i.muscle === x.id))!;
    expect(state.edit('add', (d) => addInfluence(d, joy, m.group, m.id)).ok).toBe(true);
    state.select({ kind: 'influence', channel: 'emotions', index: 0, muscle: m.id });
    state.undo();
    expect(state.selection).toBeUndefined();
    seen.length = 0;
    state.batch(() => {
      state.setPreview({ joy: 0.5, nosuch: 1 });
      state.setDebug(false);
    });
    expect(seen).toEqual([['preview', 'view']]);
    expect(state.preview).toEqual({ joy: 0.5 });
  });

  it("changes a segment's spline type, keeping its ends and giving new points fresh node keys", () => {
    const seg = DEF.features.flatMap((f) => f.segments).find((s) => s.spline.type === 'cubicbezier')!;
    const line = changeSplineType(DEF, seg, 'line');
    expect(line.spline.points).toEqual([seg.spline.points[0], seg.spline.points[3]]);
    const quad = changeSplineType(DEF, line, 'quadraticbezier');
    expect(quad.spline.points).toHaveLength(3);
    expect(quad.spline.points[1]!.node).toMatch(/^editor_/);
    expect(quad.muscles.every((m) => m.node === undefined || m.node < 3)).toBe(true);
  });

  it('opens another face with a fresh history, and restores unsaved work as unsaved', () => {
    const state = new EditorState(DEF);
    state.edit('x', (d) => setIn(d, ['features', 0, 'zindex'], 9));
    const other: FaceDefinition = { ...DEF, files: ['other.xml'] };
    state.open(other, ['other.xml']);
    expect([state.history.canUndo, state.dirty, state.names]).toEqual([false, false, ['other.xml']]);
    expect(new EditorState(DEF, ['a.xml'], { dirty: true }).dirty).toBe(true);
  });
});
