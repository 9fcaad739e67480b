// The speech calls' arguments, checked where the speech code is (Grimace passes them on as given).
import { describe, fail } from '../../core/check.js';

export function checkOptions(who: string, options: unknown, keys: readonly string[]): Record<string, unknown> {
  if (options === undefined) return {};
  if (options === null || typeof options !== 'object')
    fail(who, 'options', `an object with ${keys.join(', ')}`, options);
  for (const k of Object.keys(options))
    if (!keys.includes(k)) fail(who, `options.${k}`, `one of ${keys.join(', ')}`, k);
  return options as Record<string, unknown>;
}

/** speak()'s arguments, checked: a string, a voice (a SpeechSynthesisVoice or a name), a rate of 0.1 to 10. */
export function checkSpeak(
  text: unknown,
  options: unknown,
): { voice: SpeechSynthesisVoice | string | undefined; rate: number } {
  const WHO = 'speak(text, options)';
  if (typeof text !== 'string') fail(WHO, 'text', 'a string', text);
  const { voice, rate = 1 } = checkOptions(WHO, options, ['voice', 'rate']);
  if (
    voice !== undefined &&
    typeof voice !== 'string' &&
    !(typeof voice === 'object' && voice !== null && typeof (voice as SpeechSynthesisVoice).name === 'string')
  ) {
    fail(WHO, 'options.voice', 'a voice of speechSynthesis.getVoices(), or its name or language', voice);
  }
  if (typeof rate !== 'number') fail(WHO, 'options.rate', 'a number from 0.1 to 10', rate);
  if (!(rate >= 0.1 && rate <= 10))
    throw new RangeError(`${WHO}: options.rate must be from 0.1 to 10; got ${describe(rate)}`);
  return { voice: voice as SpeechSynthesisVoice | string | undefined, rate };
}
