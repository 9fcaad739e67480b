// Which styles a face draws, in one place: compileFace draws the defaults, applyIdentity the
// chosen ones. Small, since compileFace is in the light entry.
import type { FaceDefinition } from './types.js';

/**
 * The definition as drawn with these styles: the features and overlays of each chosen style
 * (per kind: `chosen[kind]`, `'none'` for nothing, the kind's default when the kind is left
 * out) after the definition's own, in the styles' order, and no `styles` or `morphs` left (a
 * morph may move what is not drawn: written back, it would name nothing). A definition without
 * styles is returned as it is. Names are not checked here (applyIdentity does).
 */
export function resolveStyles(def: FaceDefinition, chosen: Readonly<Record<string, string>> = {}): FaceDefinition {
  if (!def.styles) return def;
  const { styles, morphs: _morphs, ...drawn } = def;
  const picked = styles.filter((s) => (Object.hasOwn(chosen, s.kind) ? chosen[s.kind] === s.id : s.isDefault));
  return {
    ...drawn,
    features: [...def.features, ...picked.flatMap((s) => s.features)],
    overlays: [...def.overlays, ...picked.flatMap((s) => s.overlays)],
  };
}
