import { type QuaternionLike, type Vector3Like, vector3 } from './args.js';
import { Quaternion, resultQuaternion } from './quaternion.js';
import { check, core, results } from './wasm.js';

/**
 * The stereographic projection of a unit quaternion q = (w, v) from −1 onto the 3-space of
 * pure quaternions: `[x, y, z]` = v / (1 + w). It takes 1 to the origin, the unit pure
 * quaternions (the unit sphere) to themselves and −1 to infinity; great circles of the
 * 3-sphere S³ become circles or lines. A non-unit q is normalized first.
 * @param q - a non-zero {@link Quaternion} (or `{ w, x, y, z }`).
 * @returns the point `[x, y, z]`.
 * Near −1 it computes v (1 − w) / ‖v‖², the same point, so that any q with a vector part
 * (−1 + 10⁻⁸ i goes to 2·10⁸ i) has its finite image.
 * @throws QuatError `OUT_OF_RANGE` where q / ‖q‖ is −1 exactly (it projects to infinity), or
 *   so near it (a vector part under ~10⁻³⁰⁸) that the point is beyond the largest number;
 *   `ZERO_QUATERNION`; `NOT_FINITE`; `INVALID_ARGUMENT`.
 */
export function stereographic(q: QuaternionLike): [number, number, number] {
  const c = Quaternion.components('q', q);
  check(core().q_stereographic(c.w, c.x, c.y, c.z));
  const r = results();
  return [r[0], r[1], r[2]];
}

/**
 * The inverse of {@link stereographic}: the unit quaternion
 * ((1 − ‖p‖²) / (1 + ‖p‖²), 2p / (1 + ‖p‖²)) that projects to the point p.
 * @param p - a finite point: `[x, y, z]`, a `Float32Array` of 3 or `{ x, y, z }` (the farther out, the nearer −1).
 * @throws QuatError `NOT_FINITE`; `INVALID_ARGUMENT`.
 */
export function inverseStereographic(p: Vector3Like): Quaternion {
  const [x, y, z] = vector3('point', p);
  return resultQuaternion(core().q_inverse_stereographic(x, y, z));
}

/**
 * {@link stereographic} for a per-frame drawing path, allocating nothing and throwing nothing:
 * (w, x, y, z), first multiplied by `m` on the `side` given (m p or p m) when there is one,
 * projected into `out` at `i`. False, with `out` unchanged, where the point is −1 (it projects
 * to infinity) or a number is not finite. Not exported by the package (index.ts): the
 * 3-sphere view's curves and marks draw through it, so that no element calls the raw core.
 */
export function stereographicInto(
  w: number,
  x: number,
  y: number,
  z: number,
  out: Float32Array | Float64Array,
  i: number,
  m?: { readonly w: number; readonly x: number; readonly y: number; readonly z: number },
  side: 'left' | 'right' = 'left',
): boolean {
  const wasm = core();
  const r = results();
  if (m) {
    const status = side === 'left' ? wasm.q_mul(m.w, m.x, m.y, m.z, w, x, y, z) : wasm.q_mul(w, x, y, z, m.w, m.x, m.y, m.z);
    if (status !== 0) return false;
    w = r[0];
    x = r[1];
    y = r[2];
    z = r[3];
  }
  if (wasm.q_stereographic(w, x, y, z) !== 0) return false;
  out[i] = r[0];
  out[i + 1] = r[1];
  out[i + 2] = r[2];
  return true;
}
