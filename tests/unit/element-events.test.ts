// The typed events (events.ts): listeners on the target given, `detail` carrying the data, and only `error` kept
// from bubbling out of a shadow root.
import { describe, expect, it } from 'vitest';
import { TypedEvents } from '../../src/element/events.js';

interface Map {
  done: CustomEvent<{ n: number }>;
  error: CustomEvent<Error>;
}
class Source extends TypedEvents<Map> {
  say<K extends keyof Map>(type: K, detail: Map[K]['detail']): void {
    this.emit(type, detail);
  }
}

describe('typed events', () => {
  it('dispatches on the target given, with the data in detail; every event but error bubbles and is composed', () => {
    const target = new EventTarget();
    const source = new Source(target);
    const seen: [string, unknown, boolean, boolean][] = [];
    const listen = (e: Event): void => {
      const c = e as CustomEvent;
      seen.push([c.type, c.detail, c.bubbles, c.composed]);
    };
    source.addEventListener('done', (e) => listen(e));
    target.addEventListener('error', listen);
    const error = new Error('bad');
    source.say('done', { n: 1 });
    source.say('error', error);
    expect(seen).toEqual([
      ['done', { n: 1 }, true, true],
      ['error', error, false, false],
    ]);
  });

  it('removes a listener as the target does', () => {
    const source = new Source(new EventTarget());
    let heard = 0;
    const listener = (): void => void heard++;
    source.addEventListener('done', listener);
    source.say('done', { n: 1 });
    source.removeEventListener('done', listener);
    source.say('done', { n: 2 });
    expect(heard).toBe(1);
  });
});
