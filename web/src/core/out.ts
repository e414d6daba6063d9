// Results written into the caller's own object (the optional `out` of `Quaternion.rotate`):
// no object is made per call, as in three.js (`v.applyQuaternion(q)` changes v) and gl-matrix
// (`vec3.transformQuat(out, v, q)`). An app that keeps its results saves an allocation a call.
import { describe } from './args.js';
import { QuatError } from './errors.js';
import { isStackOverflow } from './wasm.js';

/**
 * Where a vector result can be written: an array, `Float32Array` or `Float64Array` of at least
 * 3 numbers (x, y, z at 0, 1, 2; the rest left alone), or an object with writable `x`, `y`, `z`
 * (a `THREE.Vector3`, a plain object).
 */
export type Vector3Out = number[] | Float32Array | Float64Array | { x: number; y: number; z: number };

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
  try {
    if ((out instanceof Float64Array || out instanceof Float32Array) && out.length >= 3) {
      out[0] = r[0];
      out[1] = r[1];
      out[2] = r[2];
      return out;
    }
    if (typeof out === 'object' && out !== null && !Array.isArray(out) && !ArrayBuffer.isView(out)) {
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
