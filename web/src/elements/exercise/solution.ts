// What the element shows of each exercise type besides the core's prompt and part words:
// its title, hints and worked solution, one record per type, assembled (EXERCISE_WORDS).
// Each record is the type's solution.ts in web/src/exercise-types/<type>/ (the two Euler
// types share euler/), beside its core part, words.ts; the record's interface is
// TypeSolution (exercise-types/solution.ts). Each worked-solution step has the id that a
// diagnosis points at (`data-step`), so the student's wrong step can be marked.
import type { Exercise, ExerciseType } from '../../index.js';
import type { SolutionStep, TypeSolution } from '../../exercise-types/solution.js';
import { axisAngleToQuaternionSolution } from '../../exercise-types/axis-angle-to-quaternion/solution.js';
import { multiplySolution } from '../../exercise-types/multiply/solution.js';
import { inverseSolution } from '../../exercise-types/inverse/solution.js';
import { rotateVectorSolution } from '../../exercise-types/rotate-vector/solution.js';
import { composeSolution } from '../../exercise-types/compose/solution.js';
import { toMatrixSolution } from '../../exercise-types/to-matrix/solution.js';
import { slerpSolution } from '../../exercise-types/slerp/solution.js';
import { quaternionToAxisAngleSolution } from '../../exercise-types/quaternion-to-axis-angle/solution.js';
import { eulerToQuaternionSolution, quaternionToEulerSolution } from '../../exercise-types/euler/solution.js';

/** A worked solution's step (TeX), and the record of what the element shows of a type. */
export type { SolutionStep, TypeSolution } from '../../exercise-types/solution.js';
export { rotationDerivation } from '../../exercise-types/rotate-vector/solution.js';

/**
 * Each exercise type's title, hints and worked solution, one record per type (adding a type:
 * its Rust record, its folder in web/src/exercise-types/ and one line here and in TYPE_WORDS,
 * core/exercise-type-words.ts; tsc fails for a type without one).
 */
export const EXERCISE_WORDS: Record<ExerciseType, TypeSolution> = {
  'axis-angle-to-quaternion': axisAngleToQuaternionSolution,
  'multiply': multiplySolution,
  'inverse': inverseSolution,
  'rotate-vector': rotateVectorSolution,
  'compose': composeSolution,
  'to-matrix': toMatrixSolution,
  'slerp': slerpSolution,
  'quaternion-to-axis-angle': quaternionToAxisAngleSolution,
  'euler-to-quaternion': eulerToQuaternionSolution,
  'quaternion-to-euler': quaternionToEulerSolution,
};

/** The steps of an exercise's worked solution (rotate-vector shows {@link rotationDerivation}). */
export function solutionSteps(ex: Exercise): SolutionStep[] {
  return EXERCISE_WORDS[ex.type].steps(ex);
}

/** What a wrong part that no known mistake explains is not, and where to look. */
export function unmatchedWords(ex: Exercise, part: string): string {
  const { unmatchedParts, unmatched } = EXERCISE_WORDS[ex.type];
  return (unmatchedParts && Object.hasOwn(unmatchedParts, part) ? unmatchedParts[part] : undefined) ?? unmatched ?? 'Not the quaternion of this rotation, and not one of the usual slips: check the unit axis, half the angle, and which part is the cosine.';
}
