// The parts loaded on first use (parts.ts), over stand-ins for the gaze-and-life and speech modules: what loads
// when, and how calls, frames, suspension and destruction reach the parts loaded.
import { describe, expect, it, vi } from 'vitest';
import type { Part, PartHost } from '../../src/element/part.js';
import { createParts } from '../../src/element/parts.js';

interface FakePart extends Part {
  readonly calls: string[];
  moving: boolean;
}
const made: { kind: string; host: PartHost; seed: string; part: FakePart }[] = [];
function fakePart(kind: string) {
  return (host: PartHost, seed: string): FakePart => {
    const calls: string[] = [];
    const part: FakePart = {
      calls,
      moving: false,
      drive: (now) => (calls.push(`drive ${now}`), part.moving),
      suspend: (on) => void calls.push(`suspend ${on}`),
      destroy: () => void calls.push('destroy'),
    };
    made.push({ kind, host, seed, part });
    return part;
  };
}
vi.mock('../../src/element/life-controller.js', () => ({ createLifeController: fakePart('life') }));
vi.mock('../../src/element/speech-controller.js', () => ({ createSpeechController: fakePart('speech') }));

const host = { wake() {} } as unknown as PartHost;

describe('the parts loaded on first use', () => {
  it('loads nothing to turn a part off, and each part once, on its first call', async () => {
    made.length = 0;
    const parts = createParts(host, 'seed-1');
    const seen: unknown[] = [];
    await parts.life((c) => seen.push(c), true);
    await parts.speech((c) => seen.push(c), true);
    expect(seen).toEqual([]);
    expect(parts.any).toBe(false);
    expect(made).toEqual([]);

    await Promise.all([parts.life((c) => seen.push(c)), parts.life((c) => seen.push(c))]);
    expect(made.map((m) => [m.kind, m.host, m.seed])).toEqual([['life', host, 'seed-1']]);
    expect(seen).toEqual([made[0]!.part, made[0]!.part]);
    expect(parts.any).toBe(true);
    await parts.life((c) => seen.push(c), true); // loaded now: the call reaches it
    expect(seen).toHaveLength(3);
    expect(made).toHaveLength(1);
  });

  it('tells a part whether the face is suspended before each call, and drives every part loaded', async () => {
    made.length = 0;
    const parts = createParts(host, 'seed-2');
    await parts.life(() => {});
    parts.suspend(true);
    await parts.speech(() => {});
    const [life, speech] = made.map((m) => m.part) as [FakePart, FakePart];
    expect(life.calls).toEqual(['suspend false', 'suspend true']);
    expect(speech.calls).toEqual(['suspend true']);
    speech.moving = true;
    expect(parts.drive(16)).toBe(true);
    speech.moving = false;
    expect(parts.drive(32)).toBe(false);
    expect(life.calls.slice(2)).toEqual(['drive 16', 'drive 32']);
  });

  it('destroys the parts loaded with the face, and forwards no call after that', async () => {
    made.length = 0;
    const parts = createParts(host, 'seed-3');
    await parts.speech(() => {});
    parts.destroy();
    const called = vi.fn();
    await parts.speech(called);
    await parts.life(called);
    expect(called).not.toHaveBeenCalled();
    expect(made[0]!.part.calls).toEqual(['suspend false', 'destroy']);
  });
});
