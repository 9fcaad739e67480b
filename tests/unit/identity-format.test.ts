// Identities in Facedata (<morph>, <style>, <fill id>): read, checked with located errors,
// written back, valid against the DTD, carried by the compact form; and applyIdentity's
// semantics, on a small face of our own (written here, modelled on x < 0).
import { describe, expect, it } from 'vitest';
import {
  compileFace,
  evaluate,
  readFacedata,
  renderSVG,
  writeFacedata,
  type EmotionSet,
  type Face,
  type Vec2,
} from '../../src/index.js';
import { FacedataError } from '../../src/facedata/errors.js';
import type { DrawCommand, FaceDefinition, MorphDef, OverlayDef, StyleDef } from '../../src/facedata/types.js';
import { applyIdentity } from '../../src/identity/apply.js';
import {
  DRAW_OPS,
  expandDefinition,
  expandMorphs,
  MOVE_KINDS,
  SIDE_CODES,
  SPLINE_TYPES,
} from '../../src/core/compact-format.js';
// @ts-expect-error: a plain .mjs script without type declarations
import { compactDefinition } from '../../scripts/default-face.mjs';
import { dtdErrors } from './helpers/libxml2.js';
import { setNodePosition } from '../../src/core/node-identity.js';
import { identityDefinition } from '../../src/faces/identity-faces.js';
import { getDefaultFace } from '../../src/index.js';

const HAT =
  'data:image/svg+xml,%3Csvg%20xmlns=%22http://www.w3.org/2000/svg%22%20width=%22100%22%20height=%2250%22%3E%3Crect%20width=%22100%22%20height=%2250%22%20fill=%22%23ccc%22/%3E%3C/svg%3E';

const FACE = `<?xml version="1.0" encoding="UTF-8"?>
<facedata>
  <musclegroup id="g" color="0x000000" width="1" alpha="1" visible="false">
    <muscle id="lift" inittension="0"><spline type="line"><point x="-20" y="10"/><point x="-20" y="0"/></spline></muscle>
    <muscle id="jaw" inittension="0.1"><spline type="line"><point x="0" y="40"/><point x="0" y="60"/></spline></muscle>
  </musclegroup>
  <feature stroked="true" mirrored="true" zindex="1">
    <segment id="cheek" color="skin:0xF1C27D" width="2" alpha="1">
      <spline type="cubicbezier"><point id="c0" x="-40" y="0"/><point x="-40" y="30"/><point x="-20" y="50"/><point id="chin" x="0" y="50"/></spline>
      <addmuscle group="g" muscle="jaw" nodenum="3" weight="1"/>
    </segment>
    <segment id="lip" color="0x000000" width="1" alpha="1">
      <spline type="line"><point ref="chin"/><point x="-15" y="45"/></spline>
      <addmuscle group="g" muscle="lift" nodenum="1" weight="1"/>
    </segment>
  </feature>
  <feature filled="true" zindex="2">
    <fill id="iris"><draw><beginFill color="iris:0x3C6E9F" alpha="1"/><drawCircle x="-20" y="0" radius="5"/><drawCircle x="20" y="0" radius="5"/><endFill/></draw></fill>
    <fill id="mark"><draw><beginFill color="0x101010" alpha="1"/><drawEllipse x="-34" y="20" width="8" height="4"/><moveTo x="-4" y="30"/><lineTo x="4" y="30"/><curveTo controlX="0" controlY="34" anchorX="-4" anchorY="30"/><endFill/></draw></fill>
  </feature>
  <emotion id="joy"><addinfluence group="g" muscle="lift"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence></emotion>
  <morph id="width" label="face width">
    <move segment="cheek" node="0" dx="-10" dy="0"/>
    <move segment="lip" node="0" dx="0" dy="5"/>
    <move muscle="jaw" dx="0" dy="5"/>
    <move muscle="lift" point="1" dx="0" dy="-4"/>
    <move fill="iris" dx="-3" dy="1" grow="0.5"/>
    <move fill="mark" dx="-2" dy="0" grow="1"/>
    <move overlay="hat" dx="1" dy="2" dwidth="10" dheight="-4"/>
    <tension muscle="jaw" value="0.2"/>
  </morph>
  <morph id="age" min="0" max="1">
    <tension muscle="lift" value="0.3"/>
    <move segment="beard_line" node="1" dx="0" dy="3"/>
  </morph>
  <style kind="hair" id="cap" label="a cap" default="true">
    <overlay id="hat" url="${HAT}" x="-50" y="-80" width="100" height="50" tint="hair:0x5A3825"/>
  </style>
  <style kind="hair" id="bald"/>
  <style kind="beard" id="goatee">
    <feature stroked="true" mirrored="true" zindex="3">
      <segment id="beard_line" color="hair:0x5A3825" width="3" alpha="1">
        <spline type="line"><point ref="chin"/><point x="-10" y="60"/></spline>
        <addmuscle group="g" muscle="jaw" weight="1"/>
      </segment>
    </feature>
  </style>
</facedata>
`;

/** The picture, with a fixed id prefix: two renders of one face give the same bytes. */
const svg = (face: Face, set: EmotionSet = {}): string => renderSVG(face, set, { idPrefix: 't' });

const read = (xml: string, url = 'face.xml'): FaceDefinition => readFacedata([{ xml, url }]);
const def = read(FACE);

/** The messages of a FacedataError (file:line:column: <element> message). */
function problems(sources: { xml: string; url: string }[]): string[] {
  try {
    readFacedata(sources);
  } catch (e) {
    if (!(e instanceof FacedataError)) throw e;
    return e.errors.map((p) => `${p.file}:${p.line}: <${p.element}> ${p.message}`);
  }
  return [];
}

/** A face file around the test face's muscles and features, with `extra` added at the end. */
const withExtra = (extra: string): string => FACE.replace('</facedata>', `${extra}\n</facedata>`);
const lineOf = (xml: string, text: string): number => xml.slice(0, xml.indexOf(text)).split('\n').length;

/** Deep copy without source locations and base URLs, for comparing definitions read twice. */
function plain(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(plain);
  if (!v || typeof v !== 'object') return v;
  return Object.fromEntries(
    Object.entries(v)
      .filter(([k]) => k !== 'loc' && k !== 'baseUrl')
      .map(([k, x]) => [k, plain(x)]),
  );
}

const morph = (id: string): MorphDef => def.morphs!.find((m) => m.id === id)!;
const style = (id: string): StyleDef => def.styles!.find((s) => s.id === id)!;

describe('reading identities', () => {
  it('reads each kind of move, in document order, with the defaults filled in', () => {
    expect(def.morphs!.map((m) => [m.id, m.label, m.min, m.max])).toEqual([
      ['width', 'face width', -1, 1],
      ['age', undefined, 0, 1],
    ]);
    expect(morph('width').moves).toEqual([
      { kind: 'node', segment: 'cheek', node: 0, dx: -10, dy: 0 },
      { kind: 'node', segment: 'lip', node: 0, dx: 0, dy: 5 },
      { kind: 'muscle', muscle: 'jaw', dx: 0, dy: 5 },
      { kind: 'muscle', muscle: 'lift', point: 1, dx: 0, dy: -4 },
      { kind: 'fill', fill: 'iris', dx: -3, dy: 1, grow: 0.5 },
      { kind: 'fill', fill: 'mark', dx: -2, dy: 0, grow: 1 },
      { kind: 'overlay', overlay: 'hat', dx: 1, dy: 2, dwidth: 10, dheight: -4 },
      { kind: 'tension', muscle: 'jaw', value: 0.2 },
    ]);
    expect(morph('width').loc).toMatchObject({ file: 'face.xml', line: lineOf(FACE, '<morph id="width"') });
  });

  it('reads styles: kind, id, label, default, their features and overlays; and fill ids', () => {
    expect(def.styles!.map((s) => [s.kind, s.id, s.label, s.isDefault, s.features.length, s.overlays.length])).toEqual([
      ['hair', 'cap', 'a cap', true, 0, 1],
      ['hair', 'bald', undefined, false, 0, 0],
      ['beard', 'goatee', undefined, false, 1, 0],
    ]);
    expect(style('cap').overlays[0]).toMatchObject({
      id: 'hat',
      x: -50,
      y: -80,
      width: 100,
      height: 50,
      tint: { rgb: 0x5a3825, theme: 'hair' },
    });
    const beard = style('goatee').features[0]!.segments[0]!;
    expect(beard.spline.points[0]!.node).toBe('chin'); // a style's feature shares the face's nodes
    expect(beard.muscles).toEqual([{ group: 'g', muscle: 'jaw', weight: 1 }]);
    // what is in styles is not among the face's own parts
    expect(def.overlays).toEqual([]);
    expect(def.features.flatMap((f) => f.segments.map((s) => s.id))).toEqual(['cheek', 'lip']);
    expect(def.features[1]!.fills.map((f) => f.id)).toEqual(['iris', 'mark']);
  });

  it('leaves morphs and styles out of a face that has none (a 2009 file reads as before)', () => {
    const old = read(FACE.replace(/<morph[\s\S]*<\/style>\n/, '').replace(/ id="(iris|mark)"/g, ''));
    expect('morphs' in old).toBe(false);
    expect('styles' in old).toBe(false);
    expect(old.features[1]!.fills.every((f) => !('id' in f))).toBe(true);
  });

  it('lets a move name a target defined later, in another file', () => {
    const morphFile =
      '<facedata><morph id="m"><move segment="cheek" node="1" dx="1"/><move fill="iris" dy="1"/><move overlay="hat" dx="1"/><tension muscle="jaw" value="0.1"/></morph></facedata>';
    const both = readFacedata([
      { xml: morphFile, url: 'identity.xml' },
      { xml: FACE, url: 'face.xml' },
    ]);
    expect(both.morphs!.map((m) => m.id)).toEqual(['m', 'width', 'age']);
  });

  it("reports each problem at its element, in the user's words", () => {
    const bad = [
      '<morph id="m1"><move segment="nose" node="0" dx="1"/></morph>',
      '<morph id="m2"><move muscle="frown" dx="1"/><tension muscle="smile" value="1"/></morph>',
      '<morph id="m3"><move fill="freckles" dx="1"/><move overlay="glasses" dx="1"/></morph>',
      '<morph id="m4"><move segment="cheek" node="4" dx="1"/><move segment="lip" node="1.5" dx="1"/><move muscle="jaw" point="2" dx="1"/></morph>',
      '<morph id="m5" min="1" max="1"/>',
      '<morph id="m6" min="0.2" max="1"/>',
      '<morph id="width"/>',
      '<morph id="m7"><move segment="cheek" muscle="jaw" dx="1"/><move dx="1"/><move segment="cheek" dx="1"/><move fill="iris" node="0" dx="1"/></morph>',
      '<morph id="m8"><move fill="iris" dx="wide"/><tension muscle="jaw" value=""/></morph>',
      '<morph id="m9"><move segment="g" node="0" dx="1"/></morph>',
      '<style kind="hair" id="long" default="true"/>',
      '<style kind="hair" id="cap"/>',
      '<style kind="Hair" id="odd"/>',
      '<style kind="beard" id="none"/>',
    ].join('\n  ');
    const xml = withExtra(`  ${bad}`);
    const at = (text: string): string => `face.xml:${lineOf(xml, text)}`;
    const width = `face.xml:${lineOf(xml, '<morph id="width" label')}:3`,
      cap = `face.xml:${lineOf(xml, '<style kind="hair" id="cap" label')}:3`;
    // in file order (the targets are checked once every file is read, and sorted in with the rest)
    expect(problems([{ xml, url: 'face.xml' }])).toEqual([
      `${at('<morph id="m1"')}: <move> names segment "nose", which is not defined`,
      `${at('<morph id="m2"')}: <move> names muscle "frown", which is not defined`,
      `${at('<morph id="m2"')}: <tension> names muscle "smile", which is not defined`,
      `${at('<morph id="m3"')}: <move> names fill "freckles", which is not defined`,
      `${at('<morph id="m3"')}: <move> names overlay "glasses", which is not defined`,
      `${at('<morph id="m4"')}: <move> has node 4, but segment "cheek" is a cubicbezier with 4 nodes (0–3)`,
      `${at('<morph id="m4"')}: <move> attribute node="1.5" is not a node number (a whole number from 0)`,
      `${at('<morph id="m4"')}: <move> has point 2, but muscle "jaw" has 2 points (0–1)`,
      `${at('<morph id="m5"')}: <morph> has min 1 and max 1; min must be less than max`,
      `${at('<morph id="m6"')}: <morph> has the range 0.2 to 1, which leaves out 0 (the face as drawn); the range must hold 0`,
      `${at('<morph id="width"/>')}: <morph> has id "width", which the <morph> at ${width} already has`,
      `${at('<morph id="m7"')}: <move> names segment and muscle; a move names one target (segment, muscle, fill or overlay)`,
      `${at('<morph id="m7"')}: <move> needs a target: segment (with node), muscle, fill or overlay`,
      `${at('<morph id="m7"')}: <move> names a segment but no node: give its node number (node="0"), as nodenum in <addmuscle>`,
      `${at('<morph id="m7"')}: <move> has node, which a move of a fill does not take (it takes dx, dy, grow)`,
      `${at('<morph id="m8"')}: <move> attribute dx="wide" is not a number`,
      `${at('<morph id="m8"')}: <tension> attribute value="" is not a number`,
      `${at('<morph id="m9"')}: <move> names segment "g", which is a <musclegroup>, not a <segment>`,
      `${at('<style kind="hair" id="long"')}: <style> is a second default for the kind "hair": the <style> at ${cap} is its default already; a kind has at most one`,
      `${at('<style kind="hair" id="cap"/>')}: <style> has id "cap", which the <style> at ${cap} already has`,
      `${at('<style kind="Hair"')}: <style> has kind "Hair", which is not a kind name (lower-case letters, digits and _, starting with a letter)`,
      `${at('<style kind="beard" id="none"')}: <style> has id "none", which means no style of its kind; give the style another id`,
    ]);
  });

  it("refuses to change the size of an overlay drawn at its image's own size, and to move a joiner's derived nodes", () => {
    const xml = withExtra(`  <overlay id="sun" url="${HAT}" x="0" y="0"/>
  <feature><segment id="j" color="0x0" width="1" alpha="1"><spline type="joiner"><point x="-3" y="0"/><point x="-2" y="0"/><point x="-1" y="0"/><point x="0" y="0"/></spline></segment></feature>
  <morph id="m"><move overlay="sun" dx="1" dwidth="2"/><move overlay="sun" dx="1"/><move segment="j" node="2" dx="1"/><move segment="j" node="5" dx="1"/></morph>`);
    expect(problems([{ xml, url: 'face.xml' }]).map((p) => p.replace(/^face\.xml:\d+: /, ''))).toEqual([
      '<move> changes the size of overlay "sun", which gives no width and height (it is drawn at its image\'s own size); give the overlay width and height',
      '<move> has node 2: nodes 2 and 3 of a joiner are R1 and R2, derived from its other nodes, so they cannot be moved',
    ]);
  });
});

describe('writing identities', () => {
  it('writes morphs, styles and fill ids back: reading the file gives the same definition', () => {
    const [file] = writeFacedata(def);
    expect(file!.xml).toContain('<morph id="width" label="face width" min="-1" max="1">');
    expect(file!.xml).toContain('<move segment="cheek" node="0" dx="-10" dy="0"/>');
    expect(file!.xml).toContain('<move muscle="jaw" dx="0" dy="5"/>');
    expect(file!.xml).toContain('<tension muscle="jaw" value="0.2"/>');
    expect(file!.xml).toContain('<style kind="hair" id="cap" label="a cap" default="true">');
    expect(file!.xml).toContain('<fill id="iris">');
    const again = read(file!.xml);
    expect(plain(again)).toEqual(plain(def));
    // and again: the bytes are stable
    expect(writeFacedata(again)[0]!.xml).toBe(file!.xml);
  });

  it('writes files that are valid against the DTD, as is the test face', () => {
    expect(dtdErrors([{ name: 'face.xml', xml: FACE }])).toBe('');
    expect(dtdErrors([{ name: 'written.xml', xml: writeFacedata(def)[0]!.xml }])).toBe('');
  });

  it('splits as read: each morph and style goes back to its file', () => {
    const morphFile = '<facedata>\n<morph id="m"><move segment="cheek" node="1" dx="1"/></morph>\n</facedata>';
    const two = readFacedata([
      { xml: FACE, url: 'face.xml' },
      { xml: morphFile, url: 'identity.xml' },
    ]);
    const files = writeFacedata(two, { split: 'original' });
    expect(files.map((f) => f.name)).toEqual(['face.xml', 'identity.xml']);
    expect(files[1]!.xml).toContain('<morph id="m" min="-1" max="1">');
    expect(files[1]!.xml).not.toContain('<style');
    expect(plain(readFacedata(files.map((f) => ({ xml: f.xml, url: f.name }))))).toEqual(plain(two));
  });
});

describe('the compact form', () => {
  it('carries morphs, styles and fill ids (expandMorphs decodes the morphs)', () => {
    const compact = compactDefinition(def, '.', { SPLINE_TYPES, DRAW_OPS, SIDE_CODES, MOVE_KINDS });
    const expanded = expandDefinition(compact);
    const noLabels = (v: unknown): unknown =>
      JSON.parse(JSON.stringify(plain(v), (k, x) => (k === 'label' || k === 'node' ? undefined : x)));
    expect(noLabels(expandMorphs(compact))).toEqual(noLabels(def.morphs));
    expect(noLabels(expanded.styles)).toEqual(noLabels(def.styles));
    expect(expanded.features[1]!.fills.map((f) => f.id)).toEqual(['iris', 'mark']);
    // the style's feature shares the face's node, in the compact form too
    const chin = expanded.features[0]!.segments[0]!.spline.points[3]!.node;
    expect(expanded.styles![2]!.features[0]!.segments[0]!.spline.points[0]!.node).toBe(chin);
    expect(svg(compileFace(expanded), { joy: 0.5 })).toBe(svg(compileFace(def), { joy: 0.5 }));
  });
});

/** The definition with the default styles written plainly, as a face without styles would have them. */
const plainDefaults = (d: FaceDefinition): FaceDefinition => {
  const { styles, morphs: _m, ...rest } = d;
  const chosen = styles!.filter((s) => s.isDefault);
  return {
    ...rest,
    features: [...d.features, ...chosen.flatMap((s) => s.features)],
    overlays: [...d.overlays, ...chosen.flatMap((s) => s.overlays)],
  };
};

describe('compileFace on a face with styles', () => {
  it('draws the default styles, as if they were written plainly, and no other', () => {
    const face = compileFace(def);
    expect(face.overlays.map((o) => o.id)).toEqual(['hat']);
    expect(face.segments.map((s) => s.id)).toEqual(['cheek', 'lip']);
    // the definition compiled is the face as drawn: no styles, and no morphs naming what is not drawn
    expect(face.definition.styles).toBeUndefined();
    expect(face.definition.morphs).toBeUndefined();
    const written = compileFace(plainDefaults(def));
    const sets: EmotionSet[] = [{}, { joy: 1 }];
    for (const set of sets) expect(evaluate(face, set)).toEqual(evaluate(written, set));
    expect(svg(face, { joy: 0.7 })).toBe(svg(written, { joy: 0.7 }));
  });

  it('refuses a hand-built style that is not one, naming where', () => {
    const broken = {
      ...def,
      styles: [{ ...style('goatee'), features: [{ ...style('goatee').features[0]!, zindex: 'high' }] }],
    } as unknown as FaceDefinition;
    expect(() => compileFace(broken)).toThrow(/definition\.styles\[0\]\.features\[0\]\.zindex must be a finite number/);
  });
});

describe('applyIdentity', () => {
  const face0 = compileFace(def);
  const at = (d: FaceDefinition, segment: string, i: number): number[] => {
    for (const f of d.features)
      for (const s of f.segments) if (s.id === segment) return [s.spline.points[i]!.x, s.spline.points[i]!.y];
    throw new Error(`no segment ${segment}`);
  };
  const muscle = (d: FaceDefinition, id: string) => d.muscleGroups.flatMap((g) => g.muscles).find((m) => m.id === id)!;
  const commands = (d: FaceDefinition, fill: string): readonly DrawCommand[] =>
    d.features.flatMap((f) => f.fills).find((f) => f.id === fill)!.commands;
  const overlay = (d: FaceDefinition, id: string): OverlayDef | undefined => d.overlays.find((o) => o.id === id);

  it('with no identity gives the same face as compileFace: same geometry, same picture', () => {
    const same = applyIdentity(def, {});
    expect(same.styles).toBeUndefined();
    expect(same.morphs).toBeUndefined();
    const face = compileFace(same);
    expect(Array.from(face.initialNodes)).toEqual(Array.from(face0.initialNodes));
    const sets: EmotionSet[] = [{}, { joy: 0.6 }];
    for (const set of sets) expect(evaluate(face, set)).toEqual(evaluate(face0, set));
    expect(svg(face, { joy: 0.6 })).toBe(svg(face0, { joy: 0.6 }));
    // all morphs at 0 are no identity either
    expect(svg(compileFace(applyIdentity(def, { values: { width: 0, age: 0 } })))).toBe(svg(face0));
  });

  it('moves nodes, a shared node once everywhere, and the mirror half follows', () => {
    const d = applyIdentity(def, { values: { width: 1 } });
    expect(at(d, 'cheek', 0)).toEqual([-50, 0]);
    expect(at(d, 'cheek', 1)).toEqual([-40, 30]);
    // the chin is node 0 of the lip and node 3 of the cheek: moved once (by 5, not 10), in both
    expect(at(d, 'lip', 0)).toEqual([0, 55]);
    expect(at(d, 'cheek', 3)).toEqual([0, 55]);
    const g = evaluate(compileFace(d), {});
    expect(g.segments.cheek!.points[0]).toEqual([-50, 0]);
    const mirror = g.segments.cheek!.mirror?.points ?? g.segments.cheek!.points.map(([x, y]) => [-x, y]);
    expect(mirror[0]).toEqual([50, 0]);
  });

  it("is linear in the value, and clamps it to the morph's range", () => {
    expect(at(applyIdentity(def, { values: { width: 0.5 } }), 'cheek', 0)).toEqual([-45, 0]);
    expect(at(applyIdentity(def, { values: { width: -1 } }), 'cheek', 0)).toEqual([-30, 0]);
    expect(applyIdentity(def, { values: { width: 7 } })).toEqual(applyIdentity(def, { values: { width: 1 } }));
    // age is 0..1: below 0 it is 0, the face as drawn
    expect(svg(compileFace(applyIdentity(def, { values: { age: -1 } })))).toBe(svg(face0));
    expect(muscle(applyIdentity(def, { values: { age: 4 } }), 'lift').initTension).toBeCloseTo(0.3, 12);
  });

  it('moves muscle points (one, or every point) and raises tensions at rest', () => {
    const d = applyIdentity(def, { values: { width: 1 } });
    expect(muscle(d, 'jaw').spline.points.map((p) => [p.x, p.y])).toEqual([
      [0, 45],
      [0, 65],
    ]);
    expect(muscle(d, 'lift').spline.points.map((p) => [p.x, p.y])).toEqual([
      [-20, 10],
      [-20, -4],
    ]);
    expect(muscle(d, 'jaw').initTension).toBeCloseTo(0.3, 12);
    // a moved end changes how far the muscle pulls: joy moves the lip's end along the longer lift
    const lip = (x: FaceDefinition): Vec2 => evaluate(compileFace(x), { joy: 1 }).segments.lip!.points[1]!;
    expect(lip(def)[1] - 45).toBeCloseTo(-10, 9);
    expect(lip(d)[1] - 45).toBeCloseTo(-14, 9);
  });

  it("moves fills by the mirror rule and grows them about each command's centre", () => {
    const d = applyIdentity(def, { values: { width: 1 } });
    expect(commands(d, 'iris')).toEqual([
      { op: 'beginFill', color: { rgb: 0x3c6e9f, theme: 'iris' }, alpha: 1 },
      { op: 'drawCircle', x: -23, y: 1, radius: 7.5 }, // x < 0: by (dx, dy)
      { op: 'drawCircle', x: 23, y: 1, radius: 7.5 }, // x > 0: by (-dx, dy)
      { op: 'endFill' },
    ]);
    // an ellipse's centre (-30, 22) moves to (-32, 22), its size doubles about it; path points on x = 0 do not move sideways
    expect(commands(d, 'mark').slice(1, 5)).toEqual([
      { op: 'drawEllipse', x: -40, y: 18, width: 16, height: 8 },
      { op: 'moveTo', x: -6, y: 30 },
      { op: 'lineTo', x: 6, y: 30 },
      { op: 'curveTo', controlX: 0, controlY: 34, anchorX: -6, anchorY: 30 },
    ]);
  });

  it('moves and resizes overlays', () => {
    expect(overlay(applyIdentity(def, { values: { width: 1 } }), 'hat')).toMatchObject({
      x: -49,
      y: -78,
      width: 110,
      height: 46,
    });
    expect(overlay(applyIdentity(def, { values: { width: -0.5 } }), 'hat')).toMatchObject({
      x: -50.5,
      y: -81,
      width: 95,
      height: 52,
    });
  });

  it('draws the chosen style of each kind, the default when a kind is left out, nothing for "none"', () => {
    const ids = (d: FaceDefinition) => [
      d.overlays.map((o) => o.id),
      d.features.flatMap((f) => f.segments.map((s) => s.id)),
    ];
    expect(ids(applyIdentity(def, {}))).toEqual([['hat'], ['cheek', 'lip']]);
    expect(ids(applyIdentity(def, { styles: { hair: 'bald' } }))).toEqual([[], ['cheek', 'lip']]);
    expect(ids(applyIdentity(def, { styles: { hair: 'none', beard: 'goatee' } }))).toEqual([
      [],
      ['cheek', 'lip', 'beard_line'],
    ]);
    expect(ids(applyIdentity(def, { styles: { beard: 'goatee' } }))).toEqual([['hat'], ['cheek', 'lip', 'beard_line']]);
    // the chosen beard moves with the jaw, and with the morphs that name it; unchosen, those moves do nothing
    const bearded = applyIdentity(def, { styles: { beard: 'goatee' }, values: { age: 1 } });
    expect(at(bearded, 'beard_line', 1)).toEqual([-10, 63]);
    const g = evaluate(compileFace(bearded), { joy: 1 });
    expect(g.segments.beard_line!.points[0]).toEqual(g.segments.lip!.points[0]);
    expect(() => compileFace(applyIdentity(def, { values: { age: 1 } }))).not.toThrow();
  });

  it('sets the fallback colour of theme slots everywhere they are used, keeping the slot', () => {
    const d = applyIdentity(def, {
      styles: { beard: 'goatee' },
      colors: { hair: 0x112233, skin: 0x8d5524, iris: 0x446688 },
    });
    expect(overlay(d, 'hat')!.tint).toEqual({ rgb: 0x112233, theme: 'hair' });
    expect(d.features[2]!.segments[0]!.color).toEqual({ rgb: 0x112233, theme: 'hair' });
    expect(d.features[0]!.segments[0]!.color).toEqual({ rgb: 0x8d5524, theme: 'skin' });
    expect(d.features[0]!.segments[1]!.color).toEqual({ rgb: 0 }); // not themable: left as it is
    expect(commands(d, 'iris')[0]).toEqual({ op: 'beginFill', color: { rgb: 0x446688, theme: 'iris' }, alpha: 1 });
    const picture = svg(compileFace(d));
    expect(picture).toContain('#8d5524');
    expect(picture).not.toContain('#f1c27d');
    expect(compileFace(d).themeSlots.get('skin')).toBe(0x8d5524);
  });

  it('throws a TypeError naming unknown morphs, kinds, styles and slots, and bad values', () => {
    expect(() => applyIdentity(def, { values: { width: 1, nose: 1, chin: 2 } })).toThrow(TypeError);
    expect(() => applyIdentity(def, { values: { width: 1, nose: 1, chin: 2 } })).toThrow(
      /names morphs this face does not have: "nose", "chin" \(it has "width", "age"\)/,
    );
    expect(() => applyIdentity(def, { styles: { glasses: 'round' } })).toThrow(
      /names a kind of style this face does not have: "glasses" \(it has "hair", "beard"\)/,
    );
    expect(() => applyIdentity(def, { styles: { hair: 'mohawk' } })).toThrow(
      /identity\.styles\.hair is "mohawk", which is not a hair style of this face \("cap", "bald", or "none"\)/,
    );
    expect(() => applyIdentity(def, { styles: { hair: 'goatee' } })).toThrow(/not a hair style/);
    expect(() => applyIdentity(def, { colors: { lips: 0xff0000 } })).toThrow(
      /names a theme slot this face does not have: "lips"/,
    );
    expect(() => applyIdentity(def, { values: { width: Number.NaN } })).toThrow(
      /identity\.values\.width is NaN; a morph value is a finite number/,
    );
    expect(() => applyIdentity(def, { colors: { skin: -1 } })).toThrow(
      /identity\.colors\.skin is -1; a colour is an integer from 0 to 0xFFFFFF/,
    );
    expect(() => applyIdentity(def, null as never)).toThrow(TypeError);
    expect(() => applyIdentity(def, { value: { width: 1 } } as never)).toThrow(
      /identity has "value"; an identity has values, styles and colors/,
    );
    // a long name is clipped in the message
    expect(() => applyIdentity(def, { values: { ['x'.repeat(100_000)]: 1 } })).toThrow(
      /names a morph this face does not have: "x{40}…" \(it has/,
    );
    expect(() => applyIdentity(def, { styles: { hair: 'y'.repeat(100_000) } })).toThrow(
      /is "y{40}…", which is not a hair style/,
    );
    const face2009 = plainDefaults(def);
    expect(() => applyIdentity(face2009, { values: { width: 1 } })).toThrow(/it has none/);
    expect(applyIdentity(face2009, {})).toEqual(face2009);
  });

  it('refuses a hand-built morph that is not one', () => {
    const bad = (morphs: unknown) => () => applyIdentity({ ...def, morphs } as FaceDefinition, {});
    expect(bad([{ id: 'm', min: 1, max: 2, moves: [] }])).toThrow(
      /definition\.morphs\[0\]\.max must be a number above min \(1\), with 0 from min to max/,
    );
    expect(bad([{ id: 'm', min: -1, max: 1, moves: [{ kind: 'spin' }] }])).toThrow(
      /definition\.morphs\[0\]\.moves\[0\]\.kind must be 'node', 'muscle'/,
    );
    expect(
      bad([{ id: 'm', min: -1, max: 1, moves: [{ kind: 'node', segment: 'cheek', node: -1, dx: 0, dy: 0 }] }]),
    ).toThrow(/moves\[0\]\.node must be a whole number from 0; got -1/);
  });

  it('is pure: the definition given is not changed', () => {
    const before = JSON.stringify(def);
    applyIdentity(def, { values: { width: 1, age: 1 }, styles: { beard: 'goatee' }, colors: { skin: 0 } });
    expect(JSON.stringify(def)).toBe(before);
  });
});

describe("styles and the face's nodes", () => {
  it('moves a node a style shares with the face in the style too, so the face still saves', () => {
    const moved = setNodePosition(def, 'chin', 1, 52);
    expect(style('goatee').features[0]!.segments[0]!.spline.points[0]).toMatchObject({ x: 0, y: 50 });
    const beard = moved.styles!.find((st) => st.id === 'goatee')!.features[0]!.segments[0]!;
    expect(beard.spline.points[0]).toMatchObject({ x: 1, y: 52 });
    expect(moved.styles!.find((st) => st.id === 'cap')).toBe(style('cap')); // what does not use it is shared
    expect(plain(read(writeFacedata(moved)[0]!.xml))).toEqual(plain(moved));
  });
});

describe('the built-in face for identities (identityDefinition)', () => {
  it('has its styles, and with no identity is the built-in face exactly', () => {
    const full = identityDefinition();
    expect(full.styles!.filter((st) => st.isDefault).map((st) => [st.kind, st.id])).toContainEqual(['hair', 'short']);
    const face = compileFace(applyIdentity(full, {}));
    const sets: EmotionSet[] = [{}, { joy: 1 }, { anger: 0.6, surprise: 0.5 }];
    for (const set of sets) expect(svg(face, set)).toBe(svg(getDefaultFace(), set));
  });
});
