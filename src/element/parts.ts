// The parts of a Grimace that load on first use (part.ts): gaze and life (life-controller.ts) with the first lookAt or
// setLife, speech (speech-controller.ts) with the first speak, playVisemes or lipSyncAudio. Once loaded, a part is
// driven each frame before the state steps, suspended with the face and destroyed with it.
import type { LifeController } from './life-controller.js';
import type { Part, PartHost } from './part.js';
import type { SpeechController } from './speech-controller.js';

/** A call forwarded to a part. `ifLoaded`: only to a part loaded already (turning it off loads nothing). */
type Use<C> = (call: (c: C) => unknown, ifLoaded?: boolean) => Promise<void>;

export interface Parts extends Part {
  /** Whether a part has loaded: a loaded part keeps the face in the loop. */
  readonly any: boolean;
  readonly life: Use<LifeController>;
  readonly speech: Use<SpeechController>;
}

/** The parts of the face `host` describes; `seed` makes its life its own. */
export function createParts(host: PartHost, seed: string): Parts {
  const loaded: Part[] = [];
  let suspended = false;
  let destroyed = false;
  const load = async <C extends Part>(module: Promise<(host: PartHost, seed: string) => C>): Promise<C> => {
    const c = (await module)(host, seed);
    loaded.push(c);
    return c;
  };
  let life: Promise<LifeController> | undefined;
  let speech: Promise<SpeechController> | undefined;
  /** Forwards a call to a part once it has loaded (the face may have been suspended or destroyed meanwhile). */
  const use = async <C extends Part>(part: Promise<C> | undefined, call: (c: C) => unknown): Promise<void> => {
    if (!part) return;
    const c = await part;
    if (destroyed) return;
    c.suspend(suspended);
    await call(c);
  };
  return {
    get any() {
      return loaded.length > 0;
    },
    life: (call, ifLoaded) =>
      use(ifLoaded ? life : (life ??= load(import('./life-controller.js').then((m) => m.createLifeController))), call),
    speech: (call, ifLoaded) =>
      use(
        ifLoaded ? speech : (speech ??= load(import('./speech-controller.js').then((m) => m.createSpeechController))),
        call,
      ),
    drive(now) {
      let living = false;
      for (const c of loaded) living = c.drive(now) || living;
      return living;
    },
    suspend(on) {
      suspended = on;
      for (const c of loaded) c.suspend(on);
    },
    destroy() {
      destroyed = true;
      for (const c of loaded) c.destroy();
    },
  };
}
