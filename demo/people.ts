// The people page (people.html): 48 people, each made from a seed (identityFromSeed) and drawn
// as an SVG string with an expression of its own, each a link that opens the demo with that
// person (`#identity=<short code>&joy=70`). The page's hash keeps the set's seed
// (`#seed=k3v9q2`), so a set can be shared; Reshuffle picks a new one. The faces are made a
// few per frame, so the page answers while it fills. Bundled by scripts/serve.mjs like demo.ts.
import {
  createFace,
  formatIdentity,
  hashSeed,
  identityFromSeed,
  renderSVG,
  type EmotionSet,
  type Face,
} from '../src/index.js';

/** How many people the page shows. */
export const PEOPLE = 48;
/** The expressions the people show: the basic six, at an intensity of their own. */
const EMOTIONS = ['joy', 'surprise', 'fear', 'sadness', 'disgust', 'anger'];
/** Time per frame for making and drawing faces (ms): the rest of the frame stays the page's. */
const BUDGET_MS = 12;

const $ = <T extends Element = HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`people demo: ${selector} is missing from people.html`);
  return el;
};

const grid = $('#people');
const statusEl = $('#status');
const reshuffle = $<HTMLButtonElement>('#reshuffle');

/** A number in [0, 1) from a text: integer hashing (the library's hashSeed), the same on every platform. */
const fraction = (text: string): number => hashSeed(text) / 2 ** 32;

/** A person of a set: their seed, an expression (one emotion, or neutral now and then). */
function personOf(setSeed: string, index: number): { seed: string; emotions: EmotionSet } {
  const seed = `${setSeed}-${index + 1}`;
  const emotion = EMOTIONS[Math.floor(fraction(`${seed}\u0000emotion`) * (EMOTIONS.length + 1))];
  const emotions: EmotionSet = emotion
    ? { [emotion]: Math.round((0.45 + 0.55 * fraction(`${seed}\u0000intensity`)) * 20) / 20 }
    : {};
  return { seed, emotions };
}

/** The demo's hash for a person and an expression: the same form as the demo's own links (demo/state.ts). */
function demoHash(code: string, emotions: EmotionSet): string {
  return `#identity=${encodeURIComponent(code)}${Object.entries(emotions)
    .map(([k, v]) => `&${k}=${Math.round(v * 100)}`)
    .join('')}`;
}

const describe = (emotions: EmotionSet): string =>
  Object.entries(emotions)
    .map(([k, v]) => `${k} ${Math.round(v * 100)} %`)
    .join(', ') || 'neutral';

/** A new set's seed: six letters and digits from the browser's random numbers. */
function newSetSeed(): string {
  const bytes = crypto.getRandomValues(new Uint8Array(6));
  return Array.from(bytes, (b) => '0123456789abcdefghijklmnopqrstuvwxyz'[b % 36]).join('');
}

function setSeedFromHash(): string | undefined {
  const seed = new URLSearchParams(location.hash.slice(1)).get('seed')?.trim();
  return seed && /^[\w-]{1,40}$/.test(seed) ? seed : undefined;
}

/** One person's list item: the face, and what it shows, as a link into the demo. */
function item(index: number, face: Face, code: string, seed: string, emotions: EmotionSet): HTMLLIElement {
  const li = document.createElement('li');
  li.className = 'person';
  const a = document.createElement('a');
  a.href = `./${demoHash(code, emotions)}`;
  a.dataset.identity = code;
  a.dataset.seed = seed;
  a.setAttribute('aria-label', `Person ${index + 1} (seed ${seed}), ${describe(emotions)}: open in the demo`);
  a.innerHTML = renderSVG(face, emotions, { width: 160, idPrefix: `person${index}-` });
  a.querySelector('svg')?.setAttribute('aria-hidden', 'true');
  const caption = document.createElement('span');
  caption.className = 'caption';
  caption.textContent = describe(emotions);
  a.append(caption);
  li.append(a);
  return li;
}

/** The fill in progress: a newer one (a reshuffle) stops it. */
let filling = 0;

/** Shows the set of `setSeed`: the people are made a few per frame, then the page says it is ready. */
async function show(setSeed: string): Promise<void> {
  const mine = ++filling;
  document.documentElement.dataset.ready = 'false';
  grid.dataset.set = setSeed;
  statusEl.textContent = `Making ${PEOPLE} people…`;
  const items: HTMLLIElement[] = [];
  let frameStart = performance.now();
  for (let i = 0; i < PEOPLE; i++) {
    const { seed, emotions } = personOf(setSeed, i);
    const identity = identityFromSeed(seed);
    const face = await createFace(identity);
    if (mine !== filling) return;
    items.push(item(i, face, formatIdentity(identity), seed, emotions));
    if (performance.now() - frameStart > BUDGET_MS) {
      // what is made so far shows; the rest follows in the next frames
      if (i < PEOPLE - 1) grid.replaceChildren(...items);
      await new Promise(requestAnimationFrame);
      if (mine !== filling) return;
      frameStart = performance.now();
    }
  }
  grid.replaceChildren(...items);
  statusEl.textContent = `${PEOPLE} people from the set “${setSeed}”. Each one opens in the demo with its expression.`;
  document.documentElement.dataset.ready = 'true';
}

/** Shows the set the hash names, or a new one (written into the hash, so that the link keeps it). */
function showFromHash(): void {
  let seed = setSeedFromHash();
  if (!seed) {
    seed = newSetSeed();
    history.replaceState(null, '', `#seed=${seed}`);
  }
  void show(seed).catch(failed);
}

function failed(e: unknown): void {
  statusEl.textContent = `The people could not be made: ${e instanceof Error ? e.message : String(e)}`;
  document.documentElement.dataset.ready = 'error';
}

reshuffle.addEventListener('click', () => {
  history.pushState(null, '', `#seed=${newSetSeed()}`);
  showFromHash();
});
// back and forward between sets (pushState itself fires no hashchange)
addEventListener('hashchange', showFromHash);
showFromHash();
