/**
 * quatlab: quaternion math for teaching and for the web, computed by a Rust core compiled
 * to WebAssembly.
 *
 * Conventions: Hamilton (i² = j² = k² = ijk = −1), right-handed, active rotation of
 * vectors by q p q⁻¹. Shown w + xi + yj + zk; stored x, y, z, w in buffers. Angles are
 * radians unless a unit is named. Matrices are 16 numbers, column-major.
 *
 * @example
 * import { init, Quaternion } from 'quatlab';
 * await init();
 * const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
 * q.rotate([1, 0, 0]); // ≈ [0, 1, 0]
 *
 * @packageDocumentation
 */
export { QuatError, type QuatErrorCode, ERROR_CODES, PARSE_REASONS, type ParseReason, type ParseDetail } from './core/errors.js';
export { init, buildInfo, simdSupported, type InitOptions, type WasmSource } from './core/wasm.js';
export {
  Quaternion,
  DEFAULT_TOLERANCE,
  type Vec3,
  type AngleUnit,
  type EulerOrder,
  type EulerFrame,
  type ComponentOrder,
  type EulerOptions,
  type EulerAnglesByAxis,
  toDegrees,
} from './core/quaternion.js';
export { type QuaternionLike, type Vector3Like } from './core/args.js';
export { type Vector3Out, type QuaternionOut } from './core/out.js';
export { squad, composeMatrix4, decomposeMatrix4, MAX_SQUAD_KEYS } from './core/ops.js';
export { slerp, nlerp, interpolateInto, traceSlerp, type SlerpTrace, type InterpolationOptions, type Wxyz } from './core/interpolate.js';
export {
  deriveRotation,
  deriveProduct,
  type RotationDerivation,
  type RotationStep,
  type RotationStepId,
  type HamiltonTerms,
  type HalfTurn,
  type DeriveOptions,
  type AxisAngleInput,
} from './core/derivation.js';
export { stereographic, inverseStereographic } from './core/stereographic.js';
export {
  QuaternionBuffer,
  Vector3Buffer,
  Matrix4Buffer,
  multiplyBuffers,
  rotateBuffer,
  slerpBuffers,
  composeMatrixBuffer,
  normalizeBuffer,
} from './core/buffers.js';
export { parseNumber, parseAngle, parseNumbers, parseVector, parseQuaternion, parseMatrix, type ParsedAngle } from './core/parse.js';
export {
  generateExercise,
  checkAnswer,
  previewAnswer,
  explain,
  randomSeed,
  EXERCISE_TYPES,
  MAX_ANSWER_LENGTH,
  type Exercise,
  type ExerciseType,
  type ExerciseMode,
  type ExerciseOptions,
  type ExercisePart,
  type GivenValue,
  type AnswerKind,
  type AnswerPreview,
  type CheckResult,
  type PartResult,
  type Diagnosis,
  type Remark,
  type RemarkCode,
  type MistakeCode,
} from './core/exercise.js';
