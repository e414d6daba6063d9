// Results written into the caller's own object (the optional `out` of `Quaternion.rotate` and
// `Quaternion.mul`, and `interpolateInto`'s):
// no object is made per call, as in three.js (`v.applyQuaternion(q)` changes v) and gl-matrix
// (`vec3.transformQuat(out, v, q)`). An app that keeps its results saves an allocation a call.
import { describe } from './args.js';
import { QuatError } from './errors.js';
import { isStackOverflow } from './wasm.js';

/**
 * Where a vector result can be written: an array, `Float32Array` or `Float64Array` of at least
 * 3 numbers (x, y, z at 0, 1, 2; the rest left alone), or an object with writable `x`, `y`, `z`
 * (a `THREE.Vector3`, a plain object). A `Float32Array` takes a result rounded to f32; one
 * beyond its range (±3.4e38, which would be ±∞) is `NOT_FINITE`, the array left as it was.
 */
export type Vector3Out = number[] | Float32Array | Float64Array | { x: number; y: number; z: number };

/**
 * Where a quaternion result can be written: an object with writable `w`, `x`, `y`, `z` (a
 * `THREE.Quaternion`, a plain object), by name; or a `Float64Array` of at least 4, in display
 * order w, x, y, z (as `interpolateInto` has always written; not three.js's x, y, z, w, so
 * other arrays are refused rather than guessed). A `Quaternion` is immutable: no out.
 */
export type QuaternionOut = Float64Array | { w: number; x: number; y: number; z: number };

/** Writes the quaternion r[0..3] (w, x, y, z) into `out` and returns it; else INVALID_ARGUMENT, as {@link intoVector3}. */
export function intoQuaternion<T extends QuaternionOut>(out: T, r: Float64Array): T {
  try {
    if (typeof out === 'object' && out !== null && !Array.isArray(out) && !ArrayBuffer.isView(out)) {
      const o = out as { w: number; x: number; y: number; z: number };
      o.w = r[0];
      o.x = r[1];
      o.y = r[2];
      o.z = r[3];
      return out;
    }
    if (out instanceof Float64Array && out.length >= 4) {
      out[0] = r[0];
      out[1] = r[1];
      out[2] = r[2];
      out[3] = r[3];
      return out;
    }
  } catch (error) {
    throw unwritable(error);
  }
  throw new QuatError('INVALID_ARGUMENT', `out must be an object with w, x, y, z (a THREE.Quaternion) or a Float64Array of at least 4 (w, x, y, z); got ${describe(out)}`);
}

/** Whether `out` is a {@link QuaternionOut} by its kind (before anything is computed); never throws. */
export function isQuaternionOut(out: unknown): boolean {
  try {
    return out instanceof Float64Array ? out.length >= 4 : isNamed(out);
  } catch {
    return false; // instanceof asks a Proxy for its prototype: a revoked one throws
  }
}

/** Whether `out` is written by name: an object, but no array or typed array (which would take w… as stray properties). */
export function isNamed(out: unknown): boolean {
  try {
    return typeof out === 'object' && out !== null && !Array.isArray(out) && !ArrayBuffer.isView(out);
  } catch {
    return false; // Array.isArray of a revoked Proxy throws
  }
}

/**
 * Writes the vector r[0], r[1], r[2] into `out` and returns `out`; else INVALID_ARGUMENT (for
 * an `out` that is none of {@link Vector3Out}, or that refuses a write: a frozen array, a
 * Quaternion, a setter that throws; the components written before it stay written).
 */
export function intoVector3<T extends Vector3Out>(out: T, r: Float64Array): T {
  // An array here, the rest apart: small enough for V8 to inline into a caller's loop.
  try {
    if (Array.isArray(out) && out.length >= 3) {
      out[0] = r[0];
      out[1] = r[1];
      out[2] = r[2];
      return out;
    }
  } catch (error) {
    throw unwritable(error);
  }
  return intoOther(out, r);
}

function intoOther<T extends Vector3Out>(out: T, r: Float64Array): T {
  // A finite result beyond ±3.4e38 would be ±∞ in f32: refused, with out left as it was.
  if (out instanceof Float32Array && ![r[0], r[1], r[2]].every((c) => Number.isFinite(Math.fround(c)))) {
    throw new QuatError('NOT_FINITE', `the vector (${r[0]}, ${r[1]}, ${r[2]}) does not fit a Float32Array (beyond ±3.4e38)`);
  }
  try {
    if ((out instanceof Float64Array || out instanceof Float32Array) && out.length >= 3) {
      out[0] = r[0];
      out[1] = r[1];
      out[2] = r[2];
      return out;
    }
    if (isNamed(out)) {
      const o = out as { x: number; y: number; z: number };
      o.x = r[0];
      o.y = r[1];
      o.z = r[2];
      return out;
    }
  } catch (error) {
    throw unwritable(error);
  }
  throw new QuatError('INVALID_ARGUMENT', `out must be an array, Float32Array or Float64Array of at least 3 numbers, or { x, y, z }; got ${describe(out)}`);
}

/** What to throw for an error a write into `out` threw: a full stack as it is (as everywhere, wasm.ts), else INVALID_ARGUMENT. */
function unwritable(error: unknown): unknown {
  if (isStackOverflow(error)) return error;
  return new QuatError('INVALID_ARGUMENT', `out could not be written (${error instanceof Error ? error.message : 'it threw'})`);
}
