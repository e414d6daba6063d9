// The TS API against three.js (an independent implementation) on random inputs, and every
// error code through the public API.
import fc from 'fast-check';
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { ERROR_CODES, QuatError, Quaternion, buildInfo, deriveProduct, deriveRotation, init, interpolateInto, nlerp, slerp, toDegrees, traceSlerp, type EulerOrder, type QuatErrorCode } from '../../web/src/index.js';
import { coord, quat } from './arbitraries.js';

beforeAll(() => init());

const unitQuat = quat.map((q) => q.normalize());
const vec = fc.tuple(coord, coord, coord);
const unitInterval = fc.double({ min: 0, max: 1, noNaN: true });

const three = (q: Quaternion) => new THREE.Quaternion(q.x, q.y, q.z, q.w);

function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tolerance: number, what: string) {
  expect(actual.length, `${what}: length`).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    expect(Math.abs(actual[i] - expected[i]), `${what}: component ${i} of [${Array.from(actual)}] vs [${Array.from(expected)}]`).toBeLessThanOrEqual(tolerance);
  }
}

function expectError(f: () => unknown, code: QuatErrorCode, mentions?: string) {
  let error: unknown;
  try {
    f();
  } catch (e) {
    error = e;
  }
  expect(error, `expected QuatError ${code}`).toBeInstanceOf(QuatError);
  expect((error as QuatError).code).toBe(code);
  expect((error as QuatError).message.length, 'the message says something').toBeGreaterThan(10);
  if (mentions !== undefined) expect((error as QuatError).message).toContain(mentions);
}

describe('operations against three.js', () => {
  it('mul is the Hamilton product three.js multiplyQuaternions computes', () => {
    fc.assert(
      fc.property(quat, quat, (a, b) => {
        const t = new THREE.Quaternion().multiplyQuaternions(three(a), three(b));
        expectClose(a.mul(b).toArray('xyzw'), t.toArray(), 1e-12 * (1 + a.norm() * b.norm()), 'a·b');
      }),
    );
  });

  it('rotate is q p q⁻¹ and matches applyQuaternion, for any non-zero q', () => {
    fc.assert(
      fc.property(quat, vec, (q, v) => {
        const t = new THREE.Vector3(...v).applyQuaternion(three(q.normalize()));
        const scale = 1 + Math.hypot(...v);
        expectClose(q.rotate(v), t.toArray(), 1e-12 * scale, 'rotate');
        // The literal product q (0, v) q⁻¹, through the API's own operations.
        const r = q.mul(Quaternion.fromScalarVector(0, v)).mul(q.inverse());
        expect(Math.abs(r.w), 'real part of q p q⁻¹ is 0').toBeLessThan(1e-12 * scale);
        expectClose([r.x, r.y, r.z], t.toArray(), 1e-11 * scale, 'q p q⁻¹ by products');
      }),
    );
  });

  it('toMatrix4 equals three.js makeRotationFromQuaternion (column-major)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = new THREE.Matrix4().makeRotationFromQuaternion(three(q));
        expectClose(q.toMatrix4(), m.elements, 1e-12, 'matrix');
      }),
    );
  });

  it('fromMatrix4 inverts toMatrix4 and agrees with setFromRotationMatrix', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const back = Quaternion.fromMatrix4(q.toMatrix4());
        expect(back.sameRotation(q, 1e-9), `${back} is the rotation ${q}`).toBe(true);
        expect(back.w, 'w ≥ 0').toBeGreaterThanOrEqual(0);
        const t = new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().fromArray(q.toMatrix4()));
        expect(back.sameRotation(Quaternion.fromXYZW(t.x, t.y, t.z, t.w), 1e-9)).toBe(true);
      }),
    );
  });

  it('fromAxisAngle matches setFromAxisAngle; toAxisAngle gives a unit axis and an angle in [0, π]', () => {
    fc.assert(
      fc.property(vec.filter((v) => Math.hypot(...v) > 1e-3), fc.double({ min: -7, max: 7, noNaN: true }), (axis, angle) => {
        const q = Quaternion.fromAxisAngle(axis, angle);
        const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis).normalize(), angle);
        expectClose(q.toArray('xyzw'), t.toArray(), 1e-12, 'axis-angle');
        const { axis: n, angle: a } = q.toAxisAngle();
        expect(Math.abs(Math.hypot(...n) - 1)).toBeLessThan(1e-12);
        expect(a).toBeGreaterThanOrEqual(0);
        expect(a).toBeLessThanOrEqual(Math.PI);
        expect(Quaternion.fromAxisAngle(n, a).sameRotation(q)).toBe(true);
      }),
    );
  });

  it('degrees are converted at the edge', () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    expect(q.equals(Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 1e-15)).toBe(true);
    expectClose(q.rotate([1, 0, 0]), [0, 1, 0], 1e-15, '90° about z takes x to y');
  });

  it('toDegrees undoes the degree conversion; NaN, ±∞ and an overflow are NOT_FINITE', () => {
    for (const degrees of [0, 90, -45, 359.5, 1e300]) expect(toDegrees((degrees * Math.PI) / 180), `${degrees}°`).toBeCloseTo(degrees, 9);
    for (const bad of [NaN, Infinity, 1e307]) expect(() => toDegrees(bad), String(bad)).toThrow(expect.objectContaining({ code: 'NOT_FINITE' }));
    expect(() => toDegrees('1' as unknown as number)).toThrow(expect.objectContaining({ code: 'INVALID_ARGUMENT' }));
  });

  it('angleTo is the angle of the turn between two rotations, and matches three.js angleTo', () => {
    fc.assert(
      fc.property(quat, quat, (a, b) => {
        const angle = a.angleTo(b);
        expect(angle).toBeGreaterThanOrEqual(0);
        expect(angle).toBeLessThanOrEqual(Math.PI);
        // three.js: 2·acos(|a·b|) of unit inputs, which keeps ~8 digits near 0 and π.
        expect(Math.abs(angle - three(a.normalize()).angleTo(three(b.normalize()))), `${a} to ${b}`).toBeLessThan(1e-6);
        // By a second route: the angle of the turn b a⁻¹ itself.
        expect(Math.abs(angle - b.mul(a.inverse()).toAxisAngle().angle)).toBeLessThan(1e-9);
      }),
    );
    const z = (deg: number) => Quaternion.fromAxisAngle([0, 0, 1], deg, 'deg');
    expect(z(0).angleTo(z(270)), '270° is 90° the short way').toBeCloseTo(Math.PI / 2, 14);
    expect(z(30).angleTo(z(30).scale(-2)), 'q and −2q are the same rotation').toBe(0);
    expect(() => z(0).angleTo(Quaternion.fromWXYZ(0, 0, 0, 0))).toThrow(expect.objectContaining({ code: 'ZERO_QUATERNION' }));
    expect(() => z(0).angleTo(null as unknown as Quaternion)).toThrow(expect.objectContaining({ code: 'INVALID_ARGUMENT' }));
  });

  it('interpolateInto writes slerp and nlerp into a Float64Array without making a quaternion', () => {
    fc.assert(
      fc.property(quat, quat, unitInterval, fc.boolean(), (a, b, u, shortest) => {
        const out = new Float64Array(4);
        expect(interpolateInto(out, 'slerp', a, b, u, { shortest })).toBe(out);
        expect([...out]).toEqual(slerp(a, b, u, { shortest }).toArray('wxyz'));
        interpolateInto(out, 'nlerp', a, b, u, { shortest });
        expect([...out]).toEqual(nlerp(a, b, u, { shortest }).toArray('wxyz'));
      }),
    );
    const out = new Float64Array([9, 9, 9, 9]);
    const q = Quaternion.identity();
    expect(() => interpolateInto(out, 'slerp', q, q, 2)).toThrow(expect.objectContaining({ code: 'OUT_OF_RANGE' }));
    expect([...out], 'left as it was on an error').toEqual([9, 9, 9, 9]);
    expect(() => interpolateInto(new Float64Array(3), 'slerp', q, q, 0)).toThrow(expect.objectContaining({ code: 'INVALID_ARGUMENT' }));
    expect(() => interpolateInto(out, 'lerp' as 'slerp', q, q, 0)).toThrow(expect.objectContaining({ code: 'INVALID_ARGUMENT' }));
  });

  it('slerp matches three.js slerpQuaternions (short way), nlerp stays unit', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitInterval, (a, b, u) => {
        const t = new THREE.Quaternion().slerpQuaternions(three(a), three(b), u);
        const r = slerp(a, b, u);
        expect(r.sameRotation(Quaternion.fromXYZW(t.x, t.y, t.z, t.w), 1e-6), `slerp ${r} vs three ${t.toArray()}`).toBe(true);
        expect(Math.abs(nlerp(a, b, u).norm() - 1)).toBeLessThan(1e-12);
      }),
    );
  });

  it('the slerp trace explains the short way and the fallback', () => {
    const a = Quaternion.fromAxisAngle([0, 0, 1], 0.2);
    const b = Quaternion.fromAxisAngle([0, 0, 1], 0.6).scale(-1);
    const short = traceSlerp(a, b, 0.5);
    expect(short.negated).toBe(true);
    expect(short.dot).toBeLessThan(0);
    expect(short.method).toBe('slerp');
    expect(Math.abs(short.omega - 0.2)).toBeLessThan(1e-12);
    const long = traceSlerp(a, b, 0.5, { shortest: false });
    expect(long.negated).toBe(false);
    expect(Math.abs(long.omega - (Math.PI - 0.2))).toBeLessThan(1e-12);
    expect(traceSlerp(a, a, 0.3).method).toBe('nlerp-fallback');
    expect(traceSlerp(a, a.scale(-1), 0.3, { shortest: false }).method).toBe('antipodal');
    expect(short.equalArcs, 'q₂ is nearer one way').toBe(false);
    // A half turn from 1: q₁·q₂ = 0, q₂ and −q₂ are 90° away each (the exercise's equal-arcs rule).
    expect(traceSlerp(Quaternion.identity(), Quaternion.fromWXYZ(0, 0, 0, 1), 0.5).equalArcs).toBe(true);
    expect(traceSlerp(Quaternion.identity(), Quaternion.fromWXYZ(1e-6, 0, 0, 1), 0.5).equalArcs, '1e-6 is not 0').toBe(false);
  });

  it('Euler angles: intrinsic orders mean what three.js Euler means, for all six Tait–Bryan orders', () => {
    const orders = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
    const angle = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(fc.constantFrom(...orders), angle, angle, angle, (order, a, b, c) => {
        const q = Quaternion.fromEuler([a, b, c], order);
        const byAxis: Record<string, number> = { [order[0]]: a, [order[1]]: b, [order[2]]: c };
        const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(byAxis.X, byAxis.Y, byAxis.Z, order));
        expect(q.sameRotation(Quaternion.fromXYZW(t.x, t.y, t.z, t.w), 1e-12), `${order} ${[a, b, c]}`).toBe(true);
        const back = q.toEuler(order);
        expect(Quaternion.fromEuler(back, order).sameRotation(q, 1e-9), 'toEuler round trip').toBe(true);
        // Extrinsic ABC with (a, b, c) is intrinsic CBA with (c, b, a).
        const reversed = [...order].reverse().join('') as EulerOrder;
        expect(Quaternion.fromEuler([a, b, c], order, 'extrinsic').sameRotation(Quaternion.fromEuler([c, b, a], reversed))).toBe(true);
      }),
    );
  });

  it('norms, inverse, conjugate, dot, add, sub, scale', () => {
    fc.assert(
      fc.property(quat, quat, coord, (a, b, k) => {
        expect(Math.abs(a.normSquared() - a.norm() ** 2)).toBeLessThan(1e-9 * a.normSquared());
        expect(Math.abs(a.mul(b).norm() - a.norm() * b.norm())).toBeLessThan(1e-12 * (1 + a.norm() * b.norm()));
        expect(a.mul(a.inverse()).equals(Quaternion.identity(), 1e-12), 'q q⁻¹ = 1').toBe(true);
        expect(a.inverse().equals(a.conjugate().scale(1 / a.normSquared()), 1e-12), 'q⁻¹ = q*/‖q‖²').toBe(true);
        expect(Math.abs(a.dot(b) - three(a).dot(three(b)))).toBeLessThan(1e-12 * (1 + a.norm() * b.norm()));
        expect(a.add(b).sub(b).equals(a, 1e-12)).toBe(true);
        expectClose(a.scale(k).toArray('wxyz'), a.toArray('wxyz').map((c) => c * k), 1e-12, 'scale');
        expect(a.normalize().isUnit()).toBe(true);
        expect(a.sameRotation(a.scale(-2.5)), 'q and −2.5q are the same rotation').toBe(true);
      }),
    );
  });

  it('constructors are named for their order', () => {
    const q = Quaternion.fromWXYZ(1, 2, 3, 4);
    expect(q.toArray('wxyz')).toEqual([1, 2, 3, 4]);
    expect(q.toArray('xyzw')).toEqual([2, 3, 4, 1]);
    expect(Quaternion.fromXYZW(2, 3, 4, 1).equals(q)).toBe(true);
    expect(Quaternion.fromScalarVector(1, [2, 3, 4]).equals(q)).toBe(true);
    expect(q.toString()).toBe('1 + 2i + 3j + 4k');
    expect(Quaternion.fromWXYZ(0.5, -0.25, 0, -1).toString()).toBe('0.5 - 0.25i + 0j - 1k');
    expect(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg').toString(4)).toBe('0.7071 + 0i + 0j + 0.7071k');
  });
});

describe('deriveRotation', () => {
  it('has every step id, and the result matches rotate for random inputs', () => {
    fc.assert(
      fc.property(quat, vec, (q, v) => {
        const d = deriveRotation(q, v);
        expect(d.steps.map((s) => s.id)).toEqual([
          'q', 'p', 'conjugate', 'norm-squared', 'inverse', 'qp', 'qpq-inverse', 'result', 'matrix-check', 'qpq-conjugate',
        ]);
        expectClose(d.result, q.rotate(v), 1e-12 * (1 + Math.hypot(...v)), 'derivation result');
      }),
    );
    const d = deriveRotation({ axis: [0, 0, 2], angle: 90, unit: 'deg' }, [1, 0, 0]);
    expect(d.steps.slice(0, 2).map((s) => s.id)).toEqual(['axis', 'half-angle']);
    const half = d.steps[1];
    expect(half.id === 'half-angle' && Math.abs(half.half - Math.PI / 4) < 1e-15, 'θ/2 in radians').toBe(true);
  });
});

describe('deriveRotation with { halfAngle: true }', () => {
  it('splits v about the axis and turns v⊥ by θ/2 twice, as three.js turns it', () => {
    fc.assert(
      fc.property(quat, vec, (q, v) => {
        const d = deriveRotation(q, v, { halfAngle: true });
        expect(d.steps.map((s) => s.id).slice(6, 11)).toEqual(['qpq-inverse', 'split', 'left-half', 'right-half', 'result']);
        const [split, left, right] = d.steps.slice(7, 10);
        if (split.id !== 'split' || left.id !== 'left-half' || right.id !== 'right-half') throw new Error('step order');
        // Two routes (the trace's products and three.js's) each round a few times at the scale
        // of 1 + ‖v‖: a few ulps of it apart (1e-12 alone failed at 1.0000000000010002e-12).
        const tol = 1e-11 * (1 + Math.hypot(...v));
        const axis = new THREE.Vector3(...split.axis);
        const halfTurn = new THREE.Quaternion().setFromAxisAngle(axis, split.angle / 2);
        const once = new THREE.Vector3(...split.perpendicular).applyQuaternion(halfTurn);
        expectClose([left.perpendicular.x, left.perpendicular.y, left.perpendicular.z], once.toArray(), tol, 'q p⊥ = v⊥ turned θ/2');
        const twice = once.clone().applyQuaternion(halfTurn);
        expectClose([right.perpendicular.x, right.perpendicular.y, right.perpendicular.z], twice.toArray(), tol, '… and θ/2 again');
        expect(Math.abs(left.parallel.w + Math.sin(split.angle / 2) * split.dot), 'real part −sin(θ/2) n·v').toBeLessThanOrEqual(tol);
        expectClose([right.product.x, right.product.y, right.product.z], d.result, tol, 'right-half product is r');
      }),
    );
    expect(deriveRotation(Quaternion.identity(), [1, 0, 0]).steps.some((s) => s.id === 'split'), 'only on request').toBe(false);
    expectError(() => deriveRotation(Quaternion.identity(), [1, 0, 0], { halfAngle: 'yes' as unknown as boolean }), 'INVALID_ARGUMENT', 'options.halfAngle');
  });
});

describe('deriveProduct', () => {
  it('the terms add up to the product, which matches three.js', () => {
    fc.assert(
      fc.property(quat, quat, (a, b) => {
        const t = deriveProduct(a, b);
        const [s, x, y, z] = [t.scalarProduct - t.dot, ...[0, 1, 2].map((i) => t.cross[i] + t.leftScalarRightVector[i] + t.rightScalarLeftVector[i])];
        const three = new THREE.Quaternion(a.x, a.y, a.z, a.w).multiply(new THREE.Quaternion(b.x, b.y, b.z, b.w));
        const scale = 1e-12 * (1 + a.norm() * b.norm());
        expectClose([t.product.w, t.product.x, t.product.y, t.product.z], [three.w, three.x, three.y, three.z], scale, 'product');
        expectClose([s, x, y, z], [t.product.w, t.product.x, t.product.y, t.product.z], scale, 'terms sum');
      }),
    );
    expectError(() => deriveProduct(Quaternion.identity(), 'q' as unknown as Quaternion), 'INVALID_ARGUMENT');
    expectError(() => deriveProduct(Quaternion.fromWXYZ(1e200, 0, 0, 0), Quaternion.fromWXYZ(1e200, 0, 0, 0)), 'NOT_FINITE');
  });
});

describe('errors', () => {
  it('the TS code list matches the core, code for code', async () => {
    const { error_code_name } = await import('../../web/src/generated/quatlab.js');
    ERROR_CODES.forEach((code, i) => expect(error_code_name(i + 1)).toBe(code));
    expect(error_code_name(ERROR_CODES.length + 1), 'no code beyond the list').toBe('');
  });

  it('every error code is raised by the API, with a message that names the bad value', () => {
    const zero = Quaternion.fromWXYZ(0, 0, 0, 0);
    expectError(() => zero.inverse(), 'ZERO_QUATERNION', '(0, 0, 0, 0)');
    expectError(() => zero.normalize(), 'ZERO_QUATERNION');
    expectError(() => zero.rotate([1, 0, 0]), 'ZERO_QUATERNION');
    expectError(() => Quaternion.fromAxisAngle([0, 0, 0], 1), 'ZERO_AXIS', '(0, 0, 0)');
    expectError(() => Quaternion.fromWXYZ(NaN, 0, 0, 0), 'NOT_FINITE', 'NaN');
    expectError(() => Quaternion.fromXYZW(0, Infinity, 0, 1), 'NOT_FINITE', 'Infinity');
    expectError(() => Quaternion.fromWXYZ(1e300, 0, 0, 0).mul(Quaternion.fromWXYZ(1e300, 0, 0, 0)), 'NOT_FINITE', 'overflow');
    expectError(() => Quaternion.identity().rotate([NaN, 0, 0]), 'NOT_FINITE', 'NaN');
    expectError(() => slerp(Quaternion.identity(), Quaternion.identity(), 1.5), 'OUT_OF_RANGE', '1.5');
    expectError(() => nlerp(Quaternion.identity(), Quaternion.identity(), -0.5), 'OUT_OF_RANGE', '-0.5');
    expectError(() => Quaternion.fromMatrix4([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]), 'NOT_A_ROTATION', 'orthonormal');
    expectError(() => Quaternion.fromMatrix4([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 'NOT_A_ROTATION', 'determinant');
    expectError(() => Quaternion.fromMatrix4([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]), 'NOT_A_ROTATION', 'translation');
    expectError(() => Quaternion.fromMatrix4([1, 2, 3]), 'INVALID_ARGUMENT', '[1,2,3]');
    expectError(() => Quaternion.fromEuler([0, 0, 0], 'XYW' as EulerOrder), 'INVALID_ARGUMENT', 'XYW');
    expectError(() => Quaternion.identity().toEuler('XYZ', 'sideways' as 'intrinsic'), 'INVALID_ARGUMENT', 'sideways');
    expectError(() => Quaternion.identity().rotate([1, 2] as unknown as [number, number, number]), 'INVALID_ARGUMENT');
    expectError(() => Quaternion.fromAxisAngle([0, 0, 1], 1, 'grad' as 'deg'), 'INVALID_ARGUMENT', 'grad');
    expectError(() => deriveRotation({ axis: [0, 0, 0], angle: 1 }, [1, 0, 0]), 'ZERO_AXIS');
    expectError(() => traceSlerp(Quaternion.identity(), zero, 0.5), 'ZERO_QUATERNION');
  });

  it('no input slips past as a coerced value, an exception of another type or an overflow', () => {
    expectError(() => Quaternion.fromWXYZ('1' as unknown as number, 0, 0, 0), 'INVALID_ARGUMENT', '"1"');
    expectError(() => Quaternion.fromXYZW(0, 0, 0, null as unknown as number), 'INVALID_ARGUMENT');
    expectError(() => Quaternion.identity().rotate(['1', 0, 0] as unknown as [number, number, number]), 'INVALID_ARGUMENT');
    expectError(() => Quaternion.fromWXYZ(1e300, 1e300, 0, 0).normSquared(), 'NOT_FINITE');
    expect(Quaternion.fromWXYZ(1e300, 1e300, 0, 0).norm()).toBeCloseTo(Math.SQRT2 * 1e300, -285);
    expectError(() => Quaternion.identity().toString(0), 'OUT_OF_RANGE');
    expect(Quaternion.identity().toString(3)).toBe('1 + 0i + 0j + 0k');
  });

  it('after an error the API keeps working', () => {
    expectError(() => Quaternion.fromWXYZ(0, 0, 0, 0).inverse(), 'ZERO_QUATERNION');
    expect(Quaternion.fromWXYZ(2, 0, 0, 0).inverse().equals(Quaternion.fromWXYZ(0.5, 0, 0, 0))).toBe(true);
  });
});

describe('init', () => {
  it('is idempotent: a second call resolves to the same instance', async () => {
    const first = init();
    const second = init({ simd: false });
    expect(second, 'the same memoized promise').toBe(first);
    await second;
    expect(buildInfo().initialized).toBe(true);
  });
});
