import * as glue from '../generated/quatlab_text.js';
import { type QuaternionLike, type Vector3Like, describe, finite, flag, options as optionsOf, own, vector3 } from './args.js';
import { QuatError } from './errors.js';
import type { Wxyz } from './interpolate.js';
import { type AngleUnit, Quaternion, toRadians } from './quaternion.js';
import { decodeTape } from './tape.js';
import { textModule } from './wasm.js';

// The derivations are the text module's (crate/src/bindings/traces.rs): the core stays small.
// Each crosses as bytes (crate/src/tape.rs), decoded into an object here.
const derive_product = textModule.guard(function derive_product(...args: Parameters<typeof glue.derive_product>) {
  return decodeTape(glue.derive_product(...args));
});
const derive_rotation_axis_angle = textModule.guard(function derive_rotation_axis_angle(...args: Parameters<typeof glue.derive_rotation_axis_angle>) {
  return decodeTape(glue.derive_rotation_axis_angle(...args));
});
const derive_rotation_quaternion = textModule.guard(function derive_rotation_quaternion(...args: Parameters<typeof glue.derive_rotation_quaternion>) {
  return decodeTape(glue.derive_rotation_quaternion(...args));
});

type V3 = [number, number, number];

/** The terms of one Hamilton product q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v). */
export interface HamiltonTerms {
  left: Wxyz;
  right: Wxyz;
  /** s s′ */
  scalarProduct: number;
  /** v · v′ */
  dot: number;
  /** v × v′ */
  cross: V3;
  /** s v′ */
  leftScalarRightVector: V3;
  /** s′ v */
  rightScalarLeftVector: V3;
  /** (s s′ − v·v′, v × v′ + s v′ + s′ v) */
  product: Wxyz;
}

/** One multiplication of the half-angle derivation, on each part of v (unit q). */
export interface HalfTurn {
  /** The part that came from v∥. */
  parallel: Wxyz;
  /** The part that came from v⊥: a pure quaternion, v⊥ turned by `turn` about n. */
  perpendicular: Wxyz;
  /** Their sum: q p, or (q p) q⁻¹ = r. */
  product: Wxyz;
  /** θ/2, radians. */
  turn: number;
}

/** Options of {@link deriveRotation}. */
export interface DeriveOptions {
  /**
   * Add the steps `split`, `left-half` and `right-half` (after `qpq-inverse`): q p and
   * (q p) q⁻¹ worked on v∥ and v⊥ separately, which shows why the angle is halved. Default false.
   */
  halfAngle?: boolean;
}

/** The stable ids of the derivation steps, in order. */
export type RotationStepId = RotationStep['id'];

/** One step of the derivation of r = q p q⁻¹; `id` is stable (elements use it as `data-step`). */
export type RotationStep =
  /** n = axis/‖axis‖ (axis–angle input only). */
  | { id: 'axis'; given: V3; length: number; unit: V3 }
  /** θ/2, cos θ/2, sin θ/2, radians (axis–angle input only). */
  | { id: 'half-angle'; angle: number; half: number; cos: number; sin: number }
  /** q = (cos θ/2, sin θ/2 · n), or the quaternion given, not normalized (a non-unit q is ‖q‖ times such a unit quaternion). */
  | { id: 'q'; q: Wxyz; norm: number; unit: boolean }
  /** p = (0, v). */
  | { id: 'p'; p: Wxyz }
  /** q* = (s, −v). */
  | { id: 'conjugate'; conjugate: Wxyz }
  /** ‖q‖² = s² + x² + y² + z² (squares in that order), and ‖q‖. */
  | { id: 'norm-squared'; squares: [number, number, number, number]; normSquared: number; norm: number }
  /** q⁻¹ = q* / ‖q‖². */
  | { id: 'inverse'; inverse: Wxyz }
  /** q p, expanded: not a pure quaternion in general (its real part is −(vector of q)·v, −sin(θ/2) n·v for a unit q). */
  | ({ id: 'qp' } & HamiltonTerms)
  /** (q p) q⁻¹, expanded. */
  | ({ id: 'qpq-inverse' } & HamiltonTerms)
  /**
   * v = v∥ + v⊥ about the unit axis n of q̂ = q/‖q‖ = (cos θ/2, sin θ/2 · n), θ in radians
   * (`{ halfAngle: true }` only; for q = ±1 every axis fits and n = z). `dot` = n·v. `unit`
   * is q̂, which the two products below use; `normalized` says q is not unit (q̂ ≠ q).
   */
  | { id: 'split'; axis: V3; angle: number; dot: number; parallel: V3; perpendicular: V3; normalized: boolean; unit: Wxyz }
  /**
   * q̂ p = q̂ (0, v∥) + q̂ (0, v⊥) (q̂ = q for a unit q; else q p = ‖q‖ q̂ p): the first is
   * (−sin θ/2 · n·v, cos θ/2 · v∥), out of the pure quaternions; the second is v⊥ turned by θ/2.
   */
  | ({ id: 'left-half' } & HalfTurn)
  /** (q̂ p) q̂⁻¹ = q p q⁻¹ on the same two parts: (0, v∥) again, and v⊥ turned by θ/2 once more. */
  | ({ id: 'right-half' } & HalfTurn)
  /** r = (real, vector); `real` is 0 up to rounding (the residue). */
  | { id: 'result'; real: number; vector: V3; lengthBefore: number; lengthAfter: number }
  /** The same vector through the 4×4 matrix (column-major); the largest difference. */
  | { id: 'matrix-check'; matrix: number[]; vector: V3; maxDifference: number }
  /** For comparison: q p q* = ‖q‖² r, which scales unless q is unit. */
  | { id: 'qpq-conjugate'; product: Wxyz; vector: V3; scale: number };

/** The derivation of r = q p q⁻¹: inputs, result and every step. */
export interface RotationDerivation {
  q: Wxyz;
  vector: V3;
  result: V3;
  steps: RotationStep[];
}

/** A rotation given as axis and angle, for {@link deriveRotation}. */
export interface AxisAngleInput {
  /** The axis: `[x, y, z]`, a `Float32Array` of 3 or `{ x, y, z }`. */
  axis: Vector3Like;
  angle: number;
  /** Unit of `angle`; default 'rad'. */
  unit?: AngleUnit;
}

/** An object with a numeric w and no axis (a `THREE.Quaternion`), read as a quaternion. */
function isQuaternionLike(value: unknown): boolean {
  try {
    return typeof value === 'object' && value !== null && typeof (value as { w?: unknown }).w === 'number' && own(value, 'axis') === undefined;
  } catch {
    return false; // a throwing getter: read as { axis, angle }, which names what is wrong
  }
}

/**
 * Derives r = q p q⁻¹ step by step, with every intermediate value, computed by the core.
 * Steps: `axis`, `half-angle` (axis–angle input only), `q`, `p`, `conjugate`,
 * `norm-squared`, `inverse`, `qp`, `qpq-inverse`, (`split`, `left-half`, `right-half` with
 * `{ halfAngle: true }`), `result`, `matrix-check`, `qpq-conjugate`.
 * @param rotation - a non-zero {@link Quaternion} or `{ x, y, z, w }` (a `THREE.Quaternion`), or an {@link AxisAngleInput}.
 * @param v - the vector: `[x, y, z]`, a `Float32Array` of 3 or `{ x, y, z }` (a `THREE.Vector3`).
 * @param options - {@link DeriveOptions}.
 * @throws QuatError `ZERO_AXIS`, `ZERO_QUATERNION`, `NOT_FINITE`, `INVALID_ARGUMENT`.
 */
export function deriveRotation(rotation: QuaternionLike | AxisAngleInput, v: Vector3Like, options?: DeriveOptions): RotationDerivation {
  const [vx, vy, vz] = vector3('vector', v);
  const halfAngle = flag('options.halfAngle', optionsOf('options', options).halfAngle, false);
  textModule.get();
  let derivation: unknown;
  if (Quaternion.made(rotation) || isQuaternionLike(rotation)) {
    const q = Quaternion.components('rotation', rotation);
    derivation = derive_rotation_quaternion(q.w, q.x, q.y, q.z, vx, vy, vz, halfAngle);
  } else {
    if (typeof rotation !== 'object' || rotation === null) {
      throw new QuatError('INVALID_ARGUMENT', `rotation must be a Quaternion or { axis, angle }, got ${describe(rotation)}`);
    }
    // Own properties only: a polluted Object.prototype.unit must not turn radians into degrees.
    const [axis, angle, givenUnit] = [own(rotation, 'axis'), own(rotation, 'angle') as number, own(rotation, 'unit') as AngleUnit | undefined];
    const unit = givenUnit === undefined ? 'rad' : givenUnit;
    const [ax, ay, az] = vector3('axis', axis);
    derivation = derive_rotation_axis_angle(ax, ay, az, toRadians(angle, unit), vx, vy, vz, halfAngle);
  }
  if (derivation === undefined) throw textModule.error();
  return finite('the derivation of q p q⁻¹', derivation as RotationDerivation);
}

/**
 * The Hamilton product a b = (s s′ − v·v′, v × v′ + s v′ + s′ v) with each of its terms,
 * computed by the core (for showing a composition q₁q₂ step by step).
 * @param a - the left factor (s, v).
 * @param b - the right factor (s′, v′).
 * @throws QuatError `NOT_FINITE` (a non-finite component or an overflowing product), `INVALID_ARGUMENT`.
 */
export function deriveProduct(a: QuaternionLike, b: QuaternionLike): HamiltonTerms {
  const [p, q] = [Quaternion.components('a', a), Quaternion.components('b', b)];
  textModule.get();
  const terms: unknown = derive_product(p.w, p.x, p.y, p.z, q.w, q.x, q.y, q.z);
  if (terms === undefined) throw textModule.error();
  return finite('the product', terms as HamiltonTerms);
}
