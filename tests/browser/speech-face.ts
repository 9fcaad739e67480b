// A test face for speech (not a built-in one), and what the speech tests do in its pages: one
// segment per viseme, which that viseme's channel (an action named as the viseme) moves 10
// units down, so the mouth drawn can be read back as weights; a lid that AU45 shuts (blinks
// during speech) and a smile that joy lifts (speech during joy, emoji cues).
import { VISEMES } from '../../src/facedata/visemes.js';

const line = (y: number): string => `<spline type="line"><point x="0" y="${y}"/><point x="10" y="${y}"/></spline>`;
const influence = (muscle: string): string =>
  `<addinfluence group="g" muscle="${muscle}"><mapping type="sine"><values x0="0" x1="1" y0="0" y1="1"/></mapping></addinfluence>`;
const moved = ['lid', 'smile', ...VISEMES.map((v) => `v_${v}`)];

export const SPEECH_FACE_XML = `<?xml version="1.0" encoding="UTF-8"?>
<facedata>
  <musclegroup id="g" color="0x336699" width="1" alpha="0.5" visible="false">
    ${moved.map((m) => `<muscle id="m_${m}">${line(0).replace('x="10" y="0"', 'x="0" y="10"')}</muscle>`).join('\n    ')}
  </musclegroup>
  <feature stroked="true">
    ${moved.map((m, i) => `<segment id="${m}" color="0x000000" width="2" alpha="1">${line(i * 20)}<addmuscle group="g" muscle="m_${m}" nodenum="0" weight="1"/><addmuscle group="g" muscle="m_${m}" nodenum="1" weight="1"/></segment>`).join('\n    ')}
  </feature>
  <emotion id="e1" label="joy">${influence('m_smile')}</emotion>
  <emotion id="e2" label="anger">${influence('m_smile')}</emotion>
  <action id="AU45" label="blink">${influence('m_lid')}</action>
  ${VISEMES.map((v) => `<action id="${v}" label="${v}">${influence(`m_v_${v}`)}</action>`).join('\n  ')}
</facedata>`;

/**
 * Installed in a page (page.evaluate(SPEECH_PAGE_HELPERS)): `makeFace(attrs)` a <grimace-face>
 * showing the test face; `mouth(el)` the 15 viseme weights as drawn (0…1 each, from the
 * segments' movement), `lid(el)` and `smile(el)` likewise; `drawn(el)` the viseme drawn most
 * ('closed' when none shows); `record(el)` the speech events in order.
 */
export const SPEECH_PAGE_HELPERS = `(() => {
  const VISEMES = ${JSON.stringify(VISEMES)};
  const w = window;
  w.VISEMES = VISEMES;
  w.makeFace = (attrs = {}) => {
    const el = document.createElement('grimace-face');
    el.style.cssText = 'display:block;width:200px;height:240px';
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.append(el);
    el.setFace(w.speechFace ??= w.G.parseFacedata([${JSON.stringify(SPEECH_FACE_XML)}]));
    return el;
  };
  const rest = (i) => i * 20;
  const moved = (el, id, i) => (el.getGeometry().segments[id].points[0][1] - rest(i)) / 10;
  w.lid = (el) => moved(el, 'lid', 0);
  w.smile = (el) => moved(el, 'smile', 1);
  w.mouth = (el) => VISEMES.map((v, i) => moved(el, 'v_' + v, i + 2));
  w.drawn = (el) => {
    const m = w.mouth(el);
    let best = 0;
    for (let i = 1; i < m.length; i++) if (m[i] > m[best]) best = i;
    return m[best] > 0.01 ? VISEMES[best] : 'closed';
  };
  w.record = (el) => {
    const log = [];
    for (const type of ['grimace-speechstart', 'grimace-viseme', 'grimace-speechend']) {
      el.addEventListener(type, (e) => log.push(type === 'grimace-viseme' ? 'viseme:' + e.detail.viseme : type.slice(8) + ':' + e.detail.source));
    }
    return log;
  };
  /** A WAV of \`seconds\` (8 kHz, 16-bit mono): a 440 Hz tone for the first \`tone\` seconds, then silence; as an <audio> ready to play or seek. */
  w.silentAudio = async (seconds, tone = 0) => {
    const n = Math.round(8000 * seconds), buf = new DataView(new ArrayBuffer(44 + 2 * n));
    for (let i = 0; i < Math.round(8000 * tone); i++) buf.setInt16(44 + 2 * i, Math.round(16000 * Math.sin(2 * Math.PI * 440 * i / 8000)), true);
    const text = (at, s) => [...s].forEach((c, i) => buf.setUint8(at + i, c.charCodeAt(0)));
    text(0, 'RIFF'); buf.setUint32(4, 36 + 2 * n, true); text(8, 'WAVEfmt '); buf.setUint32(16, 16, true);
    buf.setUint16(20, 1, true); buf.setUint16(22, 1, true); buf.setUint32(24, 8000, true); buf.setUint32(28, 16000, true);
    buf.setUint16(32, 2, true); buf.setUint16(34, 16, true); text(36, 'data'); buf.setUint32(40, 2 * n, true);
    const audio = new Audio(URL.createObjectURL(new Blob([buf], { type: 'audio/wav' })));
    audio.preload = 'auto';
    await new Promise((resolve, reject) => { audio.oncanplaythrough = resolve; audio.onerror = () => reject(new Error('the WAV did not load')); audio.load(); });
    return audio;
  };
  /** Sets the audio's time and waits until it is there. */
  w.seek = (audio, t) => new Promise((resolve) => { audio.addEventListener('seeked', resolve, { once: true }); audio.currentTime = t; });
})()`;
