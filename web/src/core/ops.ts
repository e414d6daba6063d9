// The operations of app developers that are functions rather than methods: squad through
// many keys, and translation–rotation–scale matrices (three.js Matrix4.compose/decompose).
import { describe, num, quat, type QuaternionLike, type Vector3Like, vector3 } from './args.js';
import { QuatError } from './errors.js';
import { Quaternion, resultQuaternion } from './quaternion.js';
import { matrixElements } from './quaternion-text.js';
import { check, core, results } from './wasm.js';

/** The most keys {@link squad} takes. */
export const MAX_SQUAD_KEYS = 1 << 20;

/**
 * Shoemake's spherical quadrangle interpolation (squad) through `keys` at t ∈ [0, keys.length − 1]:
 * key i at t = i, smooth between (C¹: the angular velocity is continuous across the keys), with
 * the control points s_i = q_i exp(−(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4) (s = q at the
 * first and last key). The keys need not be unit (they are normalized) nor sign-aligned (each
 * key is negated where it is on the far side of the one before: the same rotation, the short
 * way); at t = i the aligned key i is returned (q_i or −q_i).
 * @param keys - 1 to 1,048,576 Quaternions or `{ x, y, z, w }` objects (a `THREE.Quaternion`).
 * @throws QuatError `OUT_OF_RANGE` for t outside [0, keys.length − 1]; `INVALID_ARGUMENT` for no
 *   keys, too many, or a key that is no quaternion; `ZERO_QUATERNION`; `NOT_FINITE`.
 */
export function squad(keys: readonly QuaternionLike[], t: number): Quaternion {
  if (!Array.isArray(keys) || keys.length === 0 || keys.length > MAX_SQUAD_KEYS) {
    throw new QuatError('INVALID_ARGUMENT', `keys must be an array of 1 to ${MAX_SQUAD_KEYS} quaternions, got ${describe(keys)}`);
  }
  const read = keys.map((k, i) => quat(`keys[${i}]`, k));
  const zero = read.findIndex((k) => k.w === 0 && k.x === 0 && k.y === 0 && k.z === 0);
  if (zero >= 0) throw new QuatError('ZERO_QUATERNION', `keys[${zero}] is the zero quaternion, which is no rotation`);
  num('t', t);
  const wasm = core();
  const address = wasm.squad_keys(read.length) >>> 0;
  check(address === 0 ? wasm.last_error_code() : 0);
  // Made after the reservation, which may have grown memory.
  const area = new Float64Array(wasm.memory.buffer, address, 4 * read.length);
  read.forEach((k, i) => area.set([k.w, k.x, k.y, k.z], 4 * i));
  return resultQuaternion(wasm.q_squad(read.length, t));
}

/**
 * The 4×4 matrix M = T R S (scale, then rotate, then translate) as 16 numbers, column-major:
 * three.js `Matrix4.compose`, `Matrix4.elements` order. The rotation is normalized first;
 * scales may be negative or zero.
 * @param scale - default [1, 1, 1].
 * @throws QuatError `ZERO_QUATERNION`; `NOT_FINITE`; `INVALID_ARGUMENT`.
 */
export function composeMatrix4(translation: Vector3Like, rotation: QuaternionLike, scale: Vector3Like = [1, 1, 1]): number[] {
  const t = vector3('translation', translation);
  const q = quat('rotation', rotation);
  if (q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0) throw new QuatError('ZERO_QUATERNION', 'rotation is the zero quaternion, which is no rotation');
  const s = vector3('scale', scale);
  check(core().q_compose_matrix4(t[0], t[1], t[2], q.w, q.x, q.y, q.z, s[0], s[1], s[2]));
  return Array.from(results());
}

/**
 * The translation, rotation (unit, w ≥ 0) and scale of an affine 4×4 matrix M = T R S given as
 * 16 numbers, column-major: three.js `Matrix4.decompose`. The scales are the lengths of the first
 * three columns; a reflection (negative determinant) gets a negative x scale, as in three.js.
 * @throws QuatError `NOT_A_ROTATION` if the last row is not (0, 0, 0, 1), a scale is 0, or the
 *   columns are not perpendicular (a shear), within 1e-6; `NOT_FINITE`; `INVALID_ARGUMENT` if it is not 16 numbers.
 */
export function decomposeMatrix4(m16: ArrayLike<number>): { translation: [number, number, number]; rotation: Quaternion; scale: [number, number, number] } {
  let length: unknown;
  try {
    length = typeof m16 === 'object' && m16 !== null ? m16.length : undefined;
  } catch {
    length = undefined;
  }
  if (length !== 16) throw new QuatError('INVALID_ARGUMENT', `a 4×4 matrix is 16 numbers (column-major), got ${describe(m16)}`);
  const wasm = core();
  results().set(matrixElements(m16));
  check(wasm.q_decompose_matrix4());
  const r = results(); // again: the call may have grown memory, which detaches the old view
  return {
    translation: [r[0], r[1], r[2]],
    rotation: new Quaternion(r[3], r[4], r[5], r[6]),
    scale: [r[7], r[8], r[9]],
  };
}
