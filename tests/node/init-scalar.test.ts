// The scalar build, forced: it must compute what the SIMD build computes.
import { expect, it } from 'vitest';
import { Quaternion, QuaternionBuffer, buildInfo, init, multiplyBuffers, simdSupported } from '../../web/src/index.js';

it('the scalar build loads when SIMD is turned off, and computes', async () => {
  expect(simdSupported(), 'Node 20 supports wasm SIMD (so the default test run uses the SIMD build)').toBe(true);
  await init({ simd: false });
  expect(buildInfo()).toEqual({ initialized: true, simd: false, text: true, exercises: true });
  expect(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg').rotate([1, 0, 0]).map((c) => Math.round(c * 1e12) / 1e12)).toEqual([0, 1, 0]);
  const a = new QuaternionBuffer(3);
  a.array().set([0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1]); // k, i, 1
  multiplyBuffers(a, a, a);
  expect(Array.from(a.array())).toEqual([0, 0, 0, -1, 0, 0, 0, -1, 0, 0, 0, 1]); // k² = i² = −1
  a.free();
});
