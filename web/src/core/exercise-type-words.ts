// What the core says of each exercise type, one record per type, assembled: each record is
// the type's words.ts in web/src/exercise-types/<type>/ (the two Euler types share euler/),
// beside its element part, solution.ts (assembled in elements/exercise/solution.ts). The
// record's interface is TypeWords (exercise-types/words.ts). A type missing here is a tsc error.
import type { ExerciseType } from './exercise-types.js';
import type { TypeWords } from '../exercise-types/words.js';
import { axisAngleToQuaternionWords } from '../exercise-types/axis-angle-to-quaternion/words.js';
import { multiplyWords } from '../exercise-types/multiply/words.js';
import { inverseWords } from '../exercise-types/inverse/words.js';
import { rotateVectorWords } from '../exercise-types/rotate-vector/words.js';
import { composeWords } from '../exercise-types/compose/words.js';
import { toMatrixWords } from '../exercise-types/to-matrix/words.js';
import { slerpWords } from '../exercise-types/slerp/words.js';
import { quaternionToAxisAngleWords } from '../exercise-types/quaternion-to-axis-angle/words.js';
import { eulerToQuaternionWords, quaternionToEulerWords } from '../exercise-types/euler/words.js';

export type { AnswerWords, ExerciseWords, TypeWords } from '../exercise-types/words.js';

/** The words of each type, in the order of the Rust table (Kind::ALL). */
export const TYPE_WORDS: Record<ExerciseType, TypeWords> = {
  'axis-angle-to-quaternion': axisAngleToQuaternionWords,
  multiply: multiplyWords,
  inverse: inverseWords,
  'rotate-vector': rotateVectorWords,
  compose: composeWords,
  'to-matrix': toMatrixWords,
  slerp: slerpWords,
  'quaternion-to-axis-angle': quaternionToAxisAngleWords,
  'euler-to-quaternion': eulerToQuaternionWords,
  'quaternion-to-euler': quaternionToEulerWords,
};
