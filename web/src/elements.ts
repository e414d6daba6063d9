/**
 * Registers quatlab's custom elements: `<quatlab-rotation>`, `<quatlab-slerp>`,
 * `<quatlab-exercise>`, `<quatlab-exercise-set>`, `<quatlab-hypersphere>` and `<quatlab-euler>` (the list: elements/registry.ts).
 * Loading it twice is harmless.
 *
 * @packageDocumentation
 */
import { QuatlabRotation } from './elements/rotation/rotation-element.js';
import { QuatlabSlerp } from './elements/slerp/slerp-element.js';
import { QuatlabExercise } from './elements/exercise/exercise-element.js';
import { QuatlabExerciseSet } from './elements/exercise-set/exercise-set-element.js';
import { QuatlabHypersphere } from './elements/hypersphere/hypersphere-element.js';
import { QuatlabEuler } from './elements/euler/euler-element.js';
import { ELEMENT_REGISTRY, type ElementTag, elementByTag } from './elements/registry.js';
import { QuatError } from './index.js';

export { QuatlabRotation, QuatlabSlerp, QuatlabExercise, QuatlabExerciseSet, QuatlabHypersphere, QuatlabEuler };
export type { RotationChangeDetail } from './elements/rotation/rotation-element.js';
export type { SlerpChangeDetail } from './elements/slerp/slerp-element.js';
export type { ExerciseAnswerDetail, SubmitResult } from './elements/exercise/exercise-element.js';
export type { ExerciseSetDetail, ExerciseSetExercise } from './elements/exercise-set/exercise-set-element.js';
export type { HypersphereChangeDetail, HypersphereMode, HyperspherePoints } from './elements/hypersphere/hypersphere-element.js';
export type { EulerChangeDetail, EulerSnippets } from './elements/euler/euler-element.js';
// The embed links every element's Copy link / Copy embed code makes, for pages that build their own.
export { embedUrl, embedCode, embedPageUrl, mountEmbed, type EmbedCodeOptions } from './elements/shared/share.js';

// The class of each tag in the registry (elements/registry.ts): tsc fails here if a
// registered element has no class, or none in HTMLElementTagNameMap below.
const ELEMENT_CLASSES = {
  'quatlab-rotation': QuatlabRotation,
  'quatlab-slerp': QuatlabSlerp,
  'quatlab-exercise': QuatlabExercise,
  'quatlab-exercise-set': QuatlabExerciseSet,
  'quatlab-hypersphere': QuatlabHypersphere,
  'quatlab-euler': QuatlabEuler,
} satisfies { [Tag in ElementTag]: new () => HTMLElementTagNameMap[Tag] };

for (const { tag } of ELEMENT_REGISTRY) {
  // A page may load quatlab twice (two bundles, a course page and a widget): keep the first.
  if (!customElements.get(tag)) customElements.define(tag, ELEMENT_CLASSES[tag]);
}

/**
 * Resolves once the element `tag` is defined: at once here, where every element is (the embed
 * in parts, dist/embed-parts/, loads the element's part first: the same call works with both).
 * Rejects for a tag that is not quatlab's, with a QuatError `INVALID_ARGUMENT` naming it.
 */
export function loadElement(tag: ElementTag | (string & {})): Promise<void> {
  return elementByTag(tag) ? Promise.resolve() : Promise.reject(new QuatError('INVALID_ARGUMENT', `not a quatlab element tag: ${typeof tag === 'string' ? JSON.stringify(tag) : `a ${typeof tag}`}`));
}

/** Resolves once every element is defined: at once here (see {@link loadElement}). */
export function loadElements(): Promise<void> {
  return Promise.resolve();
}

declare global {
  interface HTMLElementTagNameMap {
    'quatlab-rotation': QuatlabRotation;
    'quatlab-slerp': QuatlabSlerp;
    'quatlab-exercise': QuatlabExercise;
    'quatlab-exercise-set': QuatlabExerciseSet;
    'quatlab-hypersphere': QuatlabHypersphere;
    'quatlab-euler': QuatlabEuler;
  }
}
