// composeMatrixBuffer, bit for bit: both wasm builds must write exactly the f32 results of
// three.js's `Matrix4.compose` operations in its order (x2 = x + x, xx = x·x2, …,
// (1 − (yy + zz))·sx), each rounded to f32 (Math.fround after each f64 operation is the f32
// operation: f64 has more than twice f32's precision). Shared by the SIMD and scalar tests.
import { expect } from 'vitest';
import { Matrix4Buffer, QuaternionBuffer, Vector3Buffer, composeMatrixBuffer } from '../../web/src/index.js';

const f = Math.fround;

/** The f32 matrix of one element, as three.js computes it (column-major). */
function reference(p: ArrayLike<number>, q: ArrayLike<number>, s: ArrayLike<number>): number[] {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  const [x2, y2, z2] = [f(x + x), f(y + y), f(z + z)];
  const [xx, xy, xz] = [f(x * x2), f(x * y2), f(x * z2)];
  const [yy, yz, zz] = [f(y * y2), f(y * z2), f(z * z2)];
  const [wx, wy, wz] = [f(w * x2), f(w * y2), f(w * z2)];
  const [sx, sy, sz] = [s[0], s[1], s[2]];
  return [
    f(f(1 - f(yy + zz)) * sx), f(f(xy + wz) * sx), f(f(xz - wy) * sx), 0,
    f(f(xy - wz) * sy), f(f(1 - f(xx + zz)) * sy), f(f(yz + wx) * sy), 0,
    f(f(xz + wy) * sz), f(f(yz - wx) * sz), f(f(1 - f(xx + yy)) * sz), 0,
    p[0], p[1], p[2], 1,
  ];
}

/** A fixed-seed generator (xorshift32) of f32 values in [-scale, scale]. */
function floats(seed: number) {
  let state = seed >>> 0 || 1;
  return (scale: number) => {
    state ^= state << 13; state >>>= 0;
    state ^= state >>> 17;
    state ^= state << 5; state >>>= 0;
    return f(((state / 2 ** 32) * 2 - 1) * scale);
  };
}

/** Inputs with the awkward values mixed in: ±0 components, zero and negative scales, non-unit quaternions. */
function inputs(n: number, seed: number) {
  const next = floats(seed);
  const special = [0, -0, 1, -1, 0.5, -2, 1e-20, 3e5];
  const pick = (i: number, scale: number) => (i % 5 === 3 ? special[(i * 7) % special.length] : next(scale));
  const p = Float32Array.from({ length: 3 * n }, (_, i) => pick(i + seed, 100));
  const s = Float32Array.from({ length: 3 * n }, (_, i) => pick(i + 2 * seed, 4));
  const q = new Float32Array(4 * n);
  for (let e = 0; e < n; e++) {
    const c = [next(1), next(1), next(1), next(1)];
    const norm = e % 3 === 0 ? 1 : Math.hypot(...c) || 1; // every third one left non-unit
    for (let k = 0; k < 4; k++) q[4 * e + k] = e % 7 === 2 && k === e % 4 ? (e % 2 ? -0 : 0) : f(c[k] / norm);
  }
  return { p, q, s };
}

/** Checks every count 0..9 (the 4-lane groups and every tail length) and a long buffer. */
export function checkComposeBits(): void {
  for (const n of [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 1027]) {
    const { p, q, s } = inputs(n, n + 1);
    using pb = new Vector3Buffer(n);
    using qb = new QuaternionBuffer(n);
    using sb = new Vector3Buffer(n);
    using out = new Matrix4Buffer(n);
    pb.array().set(p); qb.array().set(q); sb.array().set(s);
    out.array().fill(Number.NaN); // nothing left unwritten
    composeMatrixBuffer(pb, qb, sb, out);
    const got = new Uint32Array(out.array().slice().buffer);
    const want = new Uint32Array(Float32Array.from({ length: 16 * n }, (_, i) => {
      const e = i >> 4;
      return reference(p.subarray(3 * e), q.subarray(4 * e), s.subarray(3 * e))[i & 15];
    }).buffer);
    for (let i = 0; i < 16 * n; i++) {
      if (got[i] !== want[i]) {
        const e = i >> 4;
        expect.fail(`count ${n}, matrix ${e}, element ${i & 15}: got bits ${got[i].toString(16)} (${out.array()[i]}), ` +
          `want ${want[i].toString(16)}; p ${Array.from(p.subarray(3 * e, 3 * e + 3))} q ${Array.from(q.subarray(4 * e, 4 * e + 4))} s ${Array.from(s.subarray(3 * e, 3 * e + 3))}`);
      }
    }
  }
}
