// lipSyncAudio's source: a media element or a stream through Web Audio into the audio mouth.
import { createAudioMouth } from '../../speech/audio.js';
import { MAX_STEP_MS, type Playing, type SpeechHooks } from './playing.js';

/** One AudioContext for the page's lip sync, and each media element's one source node. */
let context: AudioContext | undefined;
const mediaNodes = new WeakMap<HTMLMediaElement, AudioNode>();

/** Audio through Web Audio into the audio mouth: loudness and spectrum, per frame. */
export function listened(hooks: SpeechHooks, source: HTMLMediaElement | MediaStream, done: () => void): Playing {
  const ctx = (context ??= new AudioContext());
  void ctx.resume().catch(() => {});
  const media = source instanceof MediaStream ? null : source;
  const stream = media ? null : (source as MediaStream);
  let node: AudioNode;
  if (media) {
    // A media element is routed through one source node for good (the platform allows one):
    // it stays connected to the speakers after lip sync stops.
    node = mediaNodes.get(media) ?? ctx.createMediaElementSource(media);
    if (!mediaNodes.has(media)) {
      mediaNodes.set(media, node);
      node.connect(ctx.destination);
    }
  } else node = ctx.createMediaStreamSource(stream!); // not to the speakers: a microphone would echo
  const analyser = ctx.createAnalyser();
  analyser.fftSize = 1024;
  analyser.smoothingTimeConstant = 0; // the audio mouth smooths on its own
  node.connect(analyser);
  const spectrum = new Float32Array(analyser.frequencyBinCount);
  const audioMouth = createAudioMouth();
  const wake = (): void => hooks.wake();
  media?.addEventListener('play', wake);
  let last = -1,
    time = 0;
  return {
    kind: 'audio',
    started: true,
    cues: [],
    next: 0,
    done,
    frame(now, out) {
      if (stream && !stream.active) return -1; // every track has ended: so has the speech
      const dt = last < 0 ? 0 : Math.min(Math.max(now - last, 0), MAX_STEP_MS) / 1000;
      last = now;
      time += dt;
      analyser.getFloatFrequencyData(spectrum);
      audioMouth.update(spectrum, ctx.sampleRate, dt, out);
      return time;
    },
    running: () => !media?.paused,
    suspend: () => void (last = -1),
    release() {
      media?.removeEventListener('play', wake);
      if (media) node.disconnect(analyser);
      else node.disconnect();
    },
  };
}
