// stereographic / inverseStereographic through the public API: against the definition
// v / (1 + w) computed here, round trips, named edge cases and the errors.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { QuatError, Quaternion, init, inverseStereographic, slerp, stereographic } from '../../web/src/index.js';

beforeAll(() => init({ text: false }));

const coord = fc.double({ min: -1, max: 1, noNaN: true });
const unitQuat = fc
  .tuple(coord, coord, coord, coord)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => Quaternion.fromWXYZ(w, x, y, z).normalize());

function expectNear(actual: readonly number[], expected: readonly number[], tolerance: number, what: string) {
  for (let i = 0; i < expected.length; i++) {
    expect(Math.abs(actual[i] - expected[i]), `${what}: [${actual}] vs [${expected}]`).toBeLessThanOrEqual(tolerance);
  }
}

function codeOf(f: () => unknown): string | undefined {
  try {
    f();
  } catch (e) {
    expect(e, 'throws a QuatError').toBeInstanceOf(QuatError);
    return (e as QuatError).code;
  }
  return undefined;
}

describe('stereographic projection', () => {
  it('is v / (1 + w) and round-trips, over 10⁵ random unit quaternions away from −1', () => {
    // A boolean property (no expect per run: 10⁵ runs); fast-check reports the counterexample.
    const worst = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((c, i) => Math.abs(c - b[i])));
    fc.assert(
      fc.property(unitQuat, (q) => {
        if (1 + q.w <= 1e-3) return true;
        const p = stereographic(q);
        const d = [q.x / (1 + q.w), q.y / (1 + q.w), q.z / (1 + q.w)];
        const back = inverseStereographic(p).toArray('wxyz');
        return worst(p, d) <= 1e-12 * (1 + Math.hypot(...d)) && worst(back, q.toArray('wxyz')) <= 1e-12;
      }),
      { numRuns: 100_000 },
    );
  }, 120_000);

  it('points round-trip through the unit quaternions', () => {
    const c = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(c, c, c), (p) => {
        const q = inverseStereographic(p);
        expect(Math.abs(q.norm() - 1), 'a unit quaternion').toBeLessThan(1e-15);
        expectNear(stereographic(q), p, 1e-12 * (1 + Math.hypot(...p)), 'p → q → p');
      }),
    );
  });

  it('takes 1 to the origin, pure unit quaternions to themselves, a great circle through 1 to a line', () => {
    expect(stereographic(Quaternion.identity())).toEqual([0, 0, 0]);
    expect(inverseStereographic([0, 0, 0]).toArray('wxyz')).toEqual([1, 0, 0, 0]);
    expectNear(stereographic(Quaternion.fromWXYZ(0, 0.6, 0, -0.8)), [0.6, 0, -0.8], 1e-15, 'pure unit');
    // The circle through 1 and k (rotations about z) projects onto the z axis: tan(θ/4).
    const q = slerp(Quaternion.identity(), Quaternion.fromWXYZ(0, 0, 0, 1), 0.3);
    expectNear(stereographic(q), [0, 0, Math.tan((0.3 * Math.PI) / 4)], 1e-15, '1–k circle');
  });

  it('normalizes a non-unit q first; −0 is not −1; near −1 is far out but finite', () => {
    expectNear(stereographic(Quaternion.fromWXYZ(3, 0, 0, 3)), [0, 0, Math.SQRT1_2 / (1 + Math.SQRT1_2)], 1e-15, '3 + 3k');
    expect(stereographic(Quaternion.fromWXYZ(-0, 1, 0, 0))).toEqual([1, 0, 0]);
    expect(stereographic(Quaternion.fromWXYZ(1, -0, 0, -0)).map(Math.abs)).toEqual([0, 0, 0]);
    const far = stereographic(Quaternion.fromWXYZ(-Math.sqrt(1 - 1e-12), 1e-6, 0, 0));
    expect(far[0], 'near −1 projects to ≈ 2/1e-6 along x').toBeCloseTo(2e6, -1);
  });

  it('is finite where 1 + w rounds to 0 but v does not (only −1 exactly has no image)', () => {
    // Normalized, −1 + 10⁻⁸ i has w = −1 in f64, yet v (1 − w) / ‖v‖² = 2·10⁸ i.
    const p = stereographic(Quaternion.fromWXYZ(-1, 1e-8, 0, 0));
    expect(Math.abs(p[0] - 2e8) / 2e8, `−1 + 10⁻⁸ i ↦ 2·10⁸ i, got [${p}]`).toBeLessThan(1e-7);
    expect(p[1] === 0 && p[2] === 0, `on the x axis: [${p}]`).toBe(true);
    const q = stereographic(Quaternion.fromWXYZ(-2, 1e-10, 0, 0));
    expect(Math.abs(q[0] - 4e10) / 4e10, `−2 + 10⁻¹⁰ i ↦ 4·10¹⁰ i, got [${q}]`).toBeLessThan(1e-7);
  });

  it('far points (‖p‖ ≥ 2·10⁸, where the quaternion has w = −1 in f64) round-trip', () => {
    for (const r of [2e8, 5e8, 1e10, 3.7e12, 1e20, 1e150, 1e300]) {
      for (const dir of [[1, 0, 0], [0.6, -0.8, 0], [1 / 3, 2 / 3, -2 / 3]]) {
        const p = dir.map((c) => c * r);
        expectNear(stereographic(inverseStereographic(p as [number, number, number])), p, 1e-12 * r, `‖p‖ = ${r}`);
      }
    }
  });

  it('throws OUT_OF_RANGE at −1, NOT_FINITE for NaN and ∞, INVALID_ARGUMENT for a non-quaternion', () => {
    expect(codeOf(() => stereographic(Quaternion.fromWXYZ(-1, 0, 0, 0)))).toBe('OUT_OF_RANGE');
    expect(codeOf(() => stereographic(Quaternion.fromWXYZ(-2, -0, 0, 0))), '−2 is −1 once normalized').toBe('OUT_OF_RANGE');
    expect(codeOf(() => stereographic({ w: Number.NaN, x: 0, y: 0, z: 0 } as Quaternion))).toBe('NOT_FINITE');
    expect(codeOf(() => stereographic(Quaternion.fromWXYZ(0, 0, 0, 0)))).toBe('ZERO_QUATERNION');
    expect(codeOf(() => inverseStereographic([Number.POSITIVE_INFINITY, 0, 0]))).toBe('NOT_FINITE');
    expect(codeOf(() => inverseStereographic([1, 2] as unknown as [number, number, number]))).toBe('INVALID_ARGUMENT');
    expect(codeOf(() => stereographic('1' as unknown as Quaternion))).toBe('INVALID_ARGUMENT');
    try {
      stereographic(Quaternion.fromWXYZ(-1, 0, 0, 0));
    } catch (e) {
      expect((e as Error).message, 'the message names the value').toMatch(/−1/);
    }
  });
});
