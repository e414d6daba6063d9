// Bulk f32 kernels over WASM-resident buffers against three.js loops over the same data.
import fc from 'fast-check';
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  QuatError,
  QuaternionBuffer,
  Vector3Buffer,
  buildInfo,
  init,
  multiplyBuffers,
  rotateBuffer,
  slerpBuffers,
} from '../../web/src/index.js';

beforeAll(() => init());

function randomUnitQuaternions(buffer: QuaternionBuffer, rng: () => number) {
  const a = buffer.array();
  const q = new THREE.Quaternion();
  for (let i = 0; i < buffer.count; i++) {
    q.set(rng() - 0.5, rng() - 0.5, rng() - 0.5, rng() - 0.5).normalize();
    a.set([q.x, q.y, q.z, q.w], i * 4);
  }
}

function maxDifference(a: Float32Array, b: ArrayLike<number>) {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

describe('bulk operations', () => {
  it('runs the SIMD build by default in Node', () => {
    expect(buildInfo().simd).toBe(true);
  });

  it('multiplyBuffers, rotateBuffer and slerpBuffers match three.js on random unit data', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 300 }), fc.integer(), fc.double({ min: 0, max: 1, noNaN: true }), (count, seed, u) => {
        let s = seed >>> 0;
        const rng = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32);
        const a = new QuaternionBuffer(count);
        const b = new QuaternionBuffer(count);
        const out = new QuaternionBuffer(count);
        const v = new Vector3Buffer(count);
        const rotated = new Vector3Buffer(count);
        try {
          randomUnitQuaternions(a, rng);
          randomUnitQuaternions(b, rng);
          v.array().set(Array.from({ length: count * 3 }, () => rng() * 4 - 2));
          const [qa, qb, expected, ev, ex] = [new THREE.Quaternion(), new THREE.Quaternion(), new Float32Array(count * 4), new THREE.Vector3(), new Float32Array(count * 3)];

          multiplyBuffers(a, b, out);
          for (let i = 0; i < count; i++) {
            qa.fromArray(a.array(), i * 4).multiply(qb.fromArray(b.array(), i * 4)).toArray(expected, i * 4);
          }
          expect(maxDifference(out.array(), expected), 'a·b per element').toBeLessThan(1e-6);

          rotateBuffer(a, v, rotated);
          for (let i = 0; i < count; i++) ev.fromArray(v.array(), i * 3).applyQuaternion(qa.fromArray(a.array(), i * 4)).toArray(ex, i * 3);
          expect(maxDifference(rotated.array(), ex), 'q v q⁻¹ per element').toBeLessThan(1e-5);

          slerpBuffers(a, b, u, out);
          for (let i = 0; i < count; i++) {
            qa.fromArray(a.array(), i * 4).slerp(qb.fromArray(b.array(), i * 4), u);
            // three.js may return −q of ours; both are the same rotation.
            const sign = Math.sign(qa.dot(new THREE.Quaternion().fromArray(out.array(), i * 4))) || 1;
            expected.set([qa.x * sign, qa.y * sign, qa.z * sign, qa.w * sign], i * 4);
          }
          expect(maxDifference(out.array(), expected), 'slerp per element (f32, polynomial)').toBeLessThan(2e-6);
        } finally {
          for (const buffer of [a, b, out, v, rotated]) buffer.free();
        }
      }),
      { numRuns: 40 },
    );
  });

  it('works in place (out is an input)', () => {
    const a = new QuaternionBuffer(2);
    a.array().set([0, 0, 0.6, 0.8, 1, 0, 0, 0]);
    const expected = [0, 0, 0.96, 0.28, 0, 0, 0, -1]; // (0.8 + 0.6k)² and i²
    multiplyBuffers(a, a, a);
    expect(maxDifference(a.array(), expected), 'in-place square').toBeLessThan(1e-6);
    const v = new Vector3Buffer(2);
    v.array().set([1, 0, 0, 0, 1, 0]);
    const q = new QuaternionBuffer(2);
    q.array().set([0, 0, Math.SQRT1_2, Math.SQRT1_2, 0, 0, 0, 1]);
    rotateBuffer(q, v, v);
    expect(maxDifference(v.array(), [0, 1, 0, 0, 1, 0]), 'in-place rotate').toBeLessThan(1e-6);
    for (const b of [a, v, q]) b.free();
  });

  it('array() views are re-acquired after wasm memory grows', () => {
    const small = new QuaternionBuffer(1);
    small.array().set([1, 2, 3, 4]);
    const before = small.array();
    const big = new QuaternionBuffer(4_000_000); // 64 MB: forces memory.grow
    expect(before.length, 'the old view detached when memory grew').toBe(0);
    expect(Array.from(small.array()), 'the data survived, in a fresh view').toEqual([1, 2, 3, 4]);
    big.free();
    small.free();
  });

  it('free() is idempotent, Symbol.dispose frees, and a freed buffer refuses use', () => {
    for (const a of [new QuaternionBuffer(2), new Vector3Buffer(3)]) {
      a.free();
      a.free();
      expect(() => a.array()).toThrowError(/was freed/);
    }
    const b = new QuaternionBuffer(2);
    b[Symbol.dispose]();
    expect(() => multiplyBuffers(b, b, b)).toThrowError(QuatError);
  });

  it('rejects mismatched counts, wrong kinds, bad counts and bad u', () => {
    const [a, b] = [new QuaternionBuffer(2), new QuaternionBuffer(3)];
    const v = new Vector3Buffer(2);
    const code = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return `${(e as QuatError).code}: ${(e as QuatError).message}`;
      }
      return 'no error';
    };
    expect(code(() => multiplyBuffers(a, b, a))).toMatch(/^INVALID_ARGUMENT: .*2.*3/);
    expect(code(() => multiplyBuffers(a, v as unknown as QuaternionBuffer, a))).toMatch(/^INVALID_ARGUMENT: b must be a QuaternionBuffer/);
    expect(code(() => rotateBuffer(b, v, v))).toMatch(/^INVALID_ARGUMENT: .*3.*2/);
    expect(code(() => slerpBuffers(a, a, 1.01, a))).toMatch(/^OUT_OF_RANGE: .*1\.01/);
    expect(code(() => slerpBuffers(a, a, NaN, a))).toMatch(/^NOT_FINITE/);
    expect(code(() => new QuaternionBuffer(-1))).toMatch(/^INVALID_ARGUMENT: .*-1/);
    expect(code(() => new Vector3Buffer(1.5))).toMatch(/^INVALID_ARGUMENT/);
    for (const x of [a, b, v]) x.free();
  });
});
