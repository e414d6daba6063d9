// The core API in a real Chromium: init() fetches the .wasm next to the module, picks the
// SIMD build, and computes what Node computes.
import { beforeAll, describe, expect, it } from 'vitest';
import {
  QuatError,
  Quaternion,
  QuaternionBuffer,
  Vector3Buffer,
  buildInfo,
  deriveRotation,
  init,
  rotateBuffer,
  simdSupported,
  slerp,
} from '../../web/src/index.js';

beforeAll(() => init());

describe('quatlab in Chromium', () => {
  it('loaded the SIMD build, the text and the exercise module by fetching them (module-relative URLs)', () => {
    expect(simdSupported()).toBe(true);
    expect(buildInfo()).toEqual({ initialized: true, simd: true, text: true, exercises: true });
    const wasm = performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.endsWith('.wasm'));
    expect(wasm.some((n) => n.endsWith('/quatlab_simd_bg.wasm')), `fetched: ${wasm.join(', ')}`).toBe(true);
    expect(wasm.some((n) => n.endsWith('/quatlab_text_bg.wasm')), `fetched: ${wasm.join(', ')}`).toBe(true);
    expect(wasm.some((n) => n.endsWith('/quatlab_exercise_bg.wasm')), `fetched: ${wasm.join(', ')}`).toBe(true);
    expect(wasm.some((n) => n.endsWith('/quatlab_bg.wasm')), 'not the scalar build as well').toBe(false);
  });

  it('computes rotations, derivations and slerp', () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    const r = q.rotate([1, 0, 0]);
    expect(Math.abs(r[0]) + Math.abs(r[1] - 1) + Math.abs(r[2])).toBeLessThan(1e-15);
    expect(deriveRotation(q, [1, 0, 0]).steps.map((s) => s.id)).toContain('qpq-inverse');
    const half = slerp(Quaternion.identity(), q, 0.5);
    expect(half.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 45, 'deg'))).toBe(true);
  });

  it('throws QuatError with its code', () => {
    expect(() => Quaternion.fromAxisAngle([0, 0, 0], 1)).toThrowError(QuatError);
    try {
      Quaternion.fromAxisAngle([0, 0, 0], 1);
    } catch (e) {
      expect((e as QuatError).code).toBe('ZERO_AXIS');
    }
  });

  it('bulk-rotates in wasm memory', () => {
    const q = new QuaternionBuffer(1);
    const v = new Vector3Buffer(1);
    q.array().set([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    v.array().set([1, 0, 0]);
    rotateBuffer(q, v, v);
    const [x, y, z] = v.array();
    expect(Math.abs(x) + Math.abs(y - 1) + Math.abs(z)).toBeLessThan(1e-6);
    q.free();
    v.free();
  });

  it('can create a WebGL2 context (for the 3D widgets)', () => {
    expect(document.createElement('canvas').getContext('webgl2')).not.toBeNull();
  });
});
