// Faces of people (createFace, randomFace): what they return and reject, the geometry rules on
// 1,000 generated faces at exaggeration 2, and 100 seeds giving 100 different people.
import { describe, expect, it } from 'vitest';
import {
  compileFace,
  createFace,
  evaluate,
  formatIdentity,
  getBuiltInFace,
  getDefaultFace,
  IDENTITY_CHOICES,
  IDENTITY_PARAMETERS,
  identityFromSeed,
  IdentitySyntaxError,
  NAMED_IDENTITIES,
  randomFace,
} from '../../src/index.js';
import type { Face, Geometry } from '../../src/index.js';
import { checkGeometryRules, type RuleViolation } from '../../src/core/rule-sweep.js';
import { ruleChecker } from '../../src/core/geometry-rules.js';
import { personDefinition } from '../../src/identity/index.js';
import { identityDefinition } from '../../src/faces/identity-faces.js';

const base = getDefaultFace();
/** The built-in face with its morph targets (facedata/identity.xml) and every style (facedata/styles.xml). */
const full = identityDefinition();
const hasMorphs = (full.morphs?.length ?? 0) > 0;
const hasStyles = (full.styles ?? []).some((s) => s.kind !== 'hair' || s.id !== 'short');
const faceOf = (seed: string): Face => compileFace(personDefinition(full, identityFromSeed(seed)));

describe('the built-in face carries the declared identity space', () => {
  it.skipIf(!hasMorphs)('a morph target for each parameter, over its range', () => {
    expect(full.morphs!.map((m) => [m.id, m.min, m.max]).sort()).toEqual(
      IDENTITY_PARAMETERS.map((p) => [p.id, p.min, p.max]).sort(),
    );
  });

  it.skipIf(!hasStyles)('a style for each option of each choice, the first the default (none: no default)', () => {
    for (const c of IDENTITY_CHOICES) {
      const styles = full.styles!.filter((s) => s.kind === c.kind);
      expect(styles.map((s) => s.id).sort(), c.kind).toEqual(c.options.filter((o) => o !== 'none').sort());
      expect(
        styles.filter((s) => s.isDefault).map((s) => s.id),
        c.kind,
      ).toEqual(c.options[0] === 'none' ? [] : [c.options[0]]);
    }
  });
});

describe('createFace and randomFace', () => {
  it('make a Face with the built-in face\'s channels, for a seed the same as createFace("seed:…")', async () => {
    const face = await randomFace('ada@example.org');
    expect(face.channels).toEqual(base.channels);
    expect(evaluate(face, { joy: 0.6 })).toEqual(evaluate(await createFace('seed:ada@example.org'), { joy: 0.6 }));
    expect(evaluate(face, { joy: 0.6 })).toEqual(
      evaluate(await createFace(identityFromSeed('ada@example.org')), { joy: 0.6 }),
    );
    expect(evaluate(face, { joy: 0.6 })).toEqual(
      evaluate(await createFace(formatIdentity(identityFromSeed('ada@example.org'))), { joy: 0.6 }),
    );
  });

  it('give the face as drawn for the empty identity', async () => {
    expect(evaluate(await createFace({}), { anger: 0.5 })).toEqual(evaluate(base, { anger: 0.5 }));
    expect(evaluate(await createFace(''), {})).toEqual(evaluate(base, {}));
  });

  it('take a named identity as getBuiltInFace does', async () => {
    for (const name of Object.keys(NAMED_IDENTITIES).filter((n) => n !== 'rosa')) {
      expect(evaluate(await createFace(name), { sadness: 0.5 }), name).toEqual(
        evaluate(await getBuiltInFace(name as 'ada'), { sadness: 0.5 }),
      );
    }
  });

  it.skipIf(!hasMorphs)('give rosa, the named identity, a face near the drawn rosa (facedata/faces/rosa)', async () => {
    const drawn = evaluate(await getBuiltInFace('rosa'), {});
    const named = evaluate(await createFace('rosa'), {});
    // her parameters were fitted to the drawn face: well under the default face's distance from it
    expect(distance(named, drawn)).toBeLessThan(0.8 * distance(evaluate(base, {}), drawn));
    expect((await createFace('rosa')).themeSlots.get('hair')).toBe(
      (await getBuiltInFace('rosa')).themeSlots.get('hair'),
    );
  });

  it('reject what is not an identity, naming it', async () => {
    await expect(createFace('jaw:2')).rejects.toThrow(IdentitySyntaxError);
    await expect(createFace('jaw:2')).rejects.toThrow('identity: "jaw:2" — jaw is from -1 to 1');
    await expect(createFace(3 as unknown as string)).rejects.toThrow(TypeError);
    await expect(createFace(null as unknown as string)).rejects.toThrow('createFace(identity): identity must be');
    await expect(randomFace(7 as unknown as string)).rejects.toThrow('randomFace(seed): seed must be a string');
  });
});

describe('the geometry rules on generated faces', () => {
  // The editor's check (checkGeometryRules) in full costs about 1.5 s a face on the built-in
  // face (every channel at six levels with the jump sweep, pairs, gaze, visemes over
  // expressions): 25 minutes for 1,000 faces, too long for `npm test`. So the suite checks, on
  // every one of the 1,000 faces, the face at rest and every emotion at 1 at exaggeration 1 and
  // 2 (its furthest); and on every 25th face and the named identities every channel (emotions,
  // actions, visemes) at 0.5 and 1 at exaggeration 2. The full check over 1,000 faces, at
  // exaggeration 1 and 2, is `node scripts/check-identities.mjs` (after `npm run build`).
  const say = (seed: string, v: RuleViolation[]): string[] =>
    v.map((x) => `${seed}: ${x.channel} at ${x.intensity}: ${x.message}`);

  it('hold for 1,000 seeds: at rest and every emotion at 1, exaggeration 1 and 2', () => {
    const found: string[] = [];
    for (let i = 0; i < 1000 && found.length < 10; i++) {
      const seed = `rules ${i}`;
      const face = faceOf(seed);
      const rules = ruleChecker(face);
      found.push(...rules.broken(rules.neutral).map((m) => `${seed}: at rest: ${m}`));
      found.push(
        ...say(
          seed,
          checkGeometryRules(face, {
            channels: face.emotions,
            pairs: [],
            gaze: [],
            visemes: [],
            levels: [1],
            steps: 0,
            exaggerations: [1, 2],
          }),
        ),
      );
    }
    expect(found).toEqual([]);
  });

  it('hold for every 25th seed and the named identities: every channel at 0.5 and 1, exaggeration 2', () => {
    const faces: [string, Face][] = [
      ...Array.from({ length: 40 }, (_, k) => [`rules ${k * 25}`, faceOf(`rules ${k * 25}`)] as [string, Face]),
      ...Object.entries(NAMED_IDENTITIES).map(
        ([name, text]) => [name, compileFace(personDefinition(full, text))] as [string, Face],
      ),
    ];
    const found = faces.flatMap(([name, face]) =>
      say(
        name,
        checkGeometryRules(face, { pairs: [], gaze: [], visemes: [], levels: [0.5, 1], steps: 0, exaggerations: [2] }),
      ),
    );
    expect(found).toEqual([]);
  });
});

/** The RMS distance (face units) between two faces' neutral geometry, over the segments both have, both halves. */
function distance(a: Geometry, b: Geometry): number {
  let sum = 0,
    n = 0;
  for (const [id, s] of Object.entries(a.segments)) {
    const t = b.segments[id];
    if (!t) continue;
    const pairs: [readonly (readonly number[])[], readonly (readonly number[])[]][] = [[s.points, t.points]];
    if (s.mirror && t.mirror) pairs.push([s.mirror.points, t.mirror.points]);
    for (const [p, q] of pairs) {
      p.forEach((pt, k) => {
        sum += (pt[0]! - q[k]![0]!) ** 2 + (pt[1]! - q[k]![1]!) ** 2;
        n++;
      });
    }
  }
  return Math.sqrt(sum / n);
}

describe.skipIf(!hasMorphs)('100 seeds, 100 people', () => {
  it('no two of them near-duplicates: their neutral geometry further apart than one typical parameter moved halfway', () => {
    // The threshold, from the face's own morphs (so it holds whatever their sizes): each
    // parameter alone moved from 0 to its end (half its range) moves the neutral geometry by some
    // RMS distance; half the median of those is one typical feature moved a quarter of its
    // range, about the smallest change of one feature that shows side by side. Two people closer
    // than that overall would read as one person drawn twice. (RMS over every node of both
    // halves, in face units; the test prints the closest pair.)
    const rest = evaluate(compileFace(personDefinition(full, {})), {});
    const single = IDENTITY_PARAMETERS.map((p) =>
      distance(rest, evaluate(compileFace(personDefinition(full, { values: { [p.id]: p.max } })), {})),
    ).sort((a, b) => a - b);
    const threshold = 0.5 * single[Math.floor(single.length / 2)]!;
    const neutral = Array.from({ length: 100 }, (_, i) => evaluate(faceOf(`people ${i}`), {}));
    let closest = { d: Infinity, i: -1, j: -1 };
    for (let i = 0; i < neutral.length; i++) {
      for (let j = i + 1; j < neutral.length; j++) {
        const d = distance(neutral[i]!, neutral[j]!);
        if (d < closest.d) closest = { d, i, j };
      }
    }
    console.log(
      `closest pair of 100: people ${closest.i} and ${closest.j}, ${closest.d.toFixed(2)} face units apart (threshold ${threshold.toFixed(2)})`,
    );
    expect(threshold).toBeGreaterThan(0);
    expect(closest.d).toBeGreaterThan(threshold);
  });
});
