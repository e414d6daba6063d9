/**
 * Registers quatlab's custom elements: `<quatlab-rotation>`, `<quatlab-slerp>`,
 * `<quatlab-exercise>` and `<quatlab-hypersphere>`. Loading it twice is harmless.
 *
 * @packageDocumentation
 */
import { QuatlabRotation } from './elements/rotation/rotation-element.js';
import { QuatlabSlerp } from './elements/slerp/slerp-element.js';
import { QuatlabExercise } from './elements/exercise/exercise-element.js';
import { QuatlabHypersphere } from './elements/hypersphere/hypersphere-element.js';

export { QuatlabRotation, QuatlabSlerp, QuatlabExercise, QuatlabHypersphere };
export type { RotationChangeDetail } from './elements/rotation/rotation-element.js';
export type { SlerpChangeDetail } from './elements/slerp/slerp-element.js';
export type { ExerciseAnswerDetail, SubmitResult } from './elements/exercise/exercise-element.js';
export type { HypersphereChangeDetail, HypersphereMode, HyperspherePoints } from './elements/hypersphere/hypersphere-element.js';
// The embed links every element's Copy link / Copy embed code makes, for pages that build their own.
export { embedUrl, embedCode, embedPageUrl, mountEmbed, type EmbedCodeOptions } from './elements/shared/share.js';

const ELEMENTS: [string, CustomElementConstructor][] = [
  ['quatlab-rotation', QuatlabRotation],
  ['quatlab-slerp', QuatlabSlerp],
  ['quatlab-exercise', QuatlabExercise],
  ['quatlab-hypersphere', QuatlabHypersphere],
];

for (const [name, element] of ELEMENTS) {
  // A page may load quatlab twice (two bundles, a course page and a widget): keep the first.
  if (!customElements.get(name)) customElements.define(name, element);
}

declare global {
  interface HTMLElementTagNameMap {
    'quatlab-rotation': QuatlabRotation;
    'quatlab-slerp': QuatlabSlerp;
    'quatlab-exercise': QuatlabExercise;
    'quatlab-hypersphere': QuatlabHypersphere;
  }
}
