// The app-developer operations and conveniences (issue 22) against three.js where it has the
// operation, and against references written here where it does not.
import fc from 'fast-check';
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  Matrix4Buffer,
  QuatError,
  Quaternion,
  QuaternionBuffer,
  Vector3Buffer,
  composeMatrix4,
  composeMatrixBuffer,
  decomposeMatrix4,
  init,
  normalizeBuffer,
  slerp,
  squad,
} from '../../web/src/index.js';
import { thrown } from './thrown.js';
import { coord, quat } from './arbitraries.js';

beforeAll(() => init());

const vector = fc.tuple(coord, coord, coord).filter((v) => Math.hypot(...v) > 1e-3);
const unitQuat = quat.map((q) => q.normalize());
const three = (q: Quaternion) => new THREE.Quaternion(q.x, q.y, q.z, q.w);
const fromThree = (t: THREE.Quaternion) => Quaternion.fromXYZW(t.x, t.y, t.z, t.w);

function close(a: ArrayLike<number>, b: ArrayLike<number>, tol: number, what: string): void {
  expect(a.length, what).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i]), `${what} [${i}]: ${Array.from(a)} vs ${Array.from(b)}`).toBeLessThanOrEqual(tol);
}

describe('operations against three.js', () => {
  it('fromUnitVectors is setFromUnitVectors', () => {
    fc.assert(
      fc.property(vector, vector, (a, b) => {
        const va = new THREE.Vector3(...a).normalize(), vb = new THREE.Vector3(...b).normalize();
        const t = new THREE.Quaternion().setFromUnitVectors(va, vb);
        const q = Quaternion.fromUnitVectors(a, b);
        // three.js treats 1 + a·b < 1e-8 (within 0.008° of antiparallel) as antiparallel and
        // turns a half turn, which misses b by up to 1.4e-4; the core computes that band too.
        if (va.dot(vb) + 1 >= 1e-8) expect(q.sameRotation(fromThree(t), 1e-9), 'as three.js').toBe(true);
        const turned = q.rotate(va.toArray());
        expect(Math.hypot(...turned.map((c, i) => c - vb.getComponent(i))), 'a turned onto b').toBeLessThan(1e-12);
      }),
    );
    // Antiparallel: the same perpendicular axis as three.js.
    for (const a of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, 3], [-3, 0.5, 0.1]] as const) {
      const va = new THREE.Vector3(...a).normalize();
      const t = new THREE.Quaternion().setFromUnitVectors(va, va.clone().negate());
      const q = Quaternion.fromUnitVectors(a, [-a[0], -a[1], -a[2]]);
      expect(q.w).toBe(0);
      expect(q.sameRotation(fromThree(t), 1e-12), `${a}`).toBe(true);
    }
  });

  it('rotateTowards is rotateTowards', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 4, noNaN: true }), (a, b, step) => {
        const t = three(a).rotateTowards(three(b), step);
        expect(a.rotateTowards(b, step).sameRotation(fromThree(t), 1e-6)).toBe(true);
      }),
    );
  });

  it('composeMatrix4 and decomposeMatrix4 are Matrix4.compose and decompose', () => {
    const scale = fc.tuple(fc.double({ min: 0.1, max: 5, noNaN: true }), fc.double({ min: 0.1, max: 5, noNaN: true }), fc.double({ min: 0.1, max: 5, noNaN: true }));
    fc.assert(
      fc.property(vector, unitQuat, scale, fc.boolean(), (p, q, s, reflect) => {
        const sc: [number, number, number] = reflect ? [-s[0], s[1], s[2]] : s;
        const m = new THREE.Matrix4().compose(new THREE.Vector3(...p), three(q), new THREE.Vector3(...sc));
        close(composeMatrix4(p, q, sc), m.elements, 1e-12, 'compose');
        const tp = new THREE.Vector3(), tq = new THREE.Quaternion(), ts = new THREE.Vector3();
        m.decompose(tp, tq, ts);
        const d = decomposeMatrix4(m.elements);
        close(d.translation, tp.toArray(), 1e-12, 'translation');
        close(d.scale, ts.toArray(), 1e-9, 'scale');
        expect(d.rotation.sameRotation(fromThree(tq), 1e-9)).toBe(true);
        expect(d.rotation.w).toBeGreaterThanOrEqual(0);
      }),
    );
  });

  it('slerp matches three.js inside and returns its inputs exactly at the ends', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        // Component for component, -0 included (three.js r187 no longer returns its inputs at the ends).
        expect(slerp(a, b, 0).toArray()).toEqual(a.toArray());
        expect(slerp(a, b, 1, { shortest: false }).toArray()).toEqual(b.toArray());
        expect(slerp(a, b, 1).toArray()).toEqual((a.dot(b) < 0 ? b.scale(-1) : b).toArray());
        const t = new THREE.Quaternion().slerpQuaternions(three(a), three(b), 0.3);
        expect(slerp(a, b, 0.3).sameRotation(fromThree(t), 1e-6)).toBe(true);
      }),
    );
  });

  it('lookRotation is Object3D.lookAt for an object', () => {
    fc.assert(
      fc.property(vector, vector, (f, up) => {
        const vf = new THREE.Vector3(...f).normalize(), vu = new THREE.Vector3(...up).normalize();
        fc.pre(vf.clone().cross(vu).length() > 1e-3);
        const m = new THREE.Matrix4().lookAt(vf, new THREE.Vector3(), vu);
        const t = new THREE.Quaternion().setFromRotationMatrix(m);
        expect(Quaternion.lookRotation(f, up).sameRotation(fromThree(t), 1e-9)).toBe(true);
      }),
    );
  });
});

describe('operations against references', () => {
  it('fromBasis reads the columns; exp, log, pow and rotation vectors agree with axis-angle', () => {
    fc.assert(
      fc.property(unitQuat, vector, fc.double({ min: 0, max: 3.1, noNaN: true }), (q, axis, angle) => {
        const m = q.toMatrix3ColumnMajor();
        expect(Quaternion.fromBasis(m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)).sameRotation(q, 1e-9)).toBe(true);
        const n = Math.hypot(...axis);
        const v = axis.map((c) => (c / n) * angle);
        const r = Quaternion.fromAxisAngle(axis, angle);
        expect(Quaternion.fromRotationVector(v).sameRotation(r, 1e-12)).toBe(true);
        close(r.toRotationVector(), v, 1e-9, 'toRotationVector');
        expect(Quaternion.fromWXYZ(0, v[0] / 2, v[1] / 2, v[2] / 2).exp().equals(r, 1e-12)).toBe(true);
        expect(r.log().exp().equals(r, 1e-12)).toBe(true);
        expect(r.pow(0.5).mul(r.pow(0.5)).equals(r, 1e-12)).toBe(true);
        expect(r.pow(2).equals(r.mul(r), 1e-12)).toBe(true);
      }),
    );
  });

  it('log of a quaternion whose norm overflows is finite: ln ‖q‖ = ln 2 + 308 ln 10', () => {
    const l = Quaternion.fromWXYZ(1e308, 1e308, 1e308, 1e308).log();
    expect(l.w).toBeCloseTo(Math.LN2 + 308 * Math.LN10, 10);
    close([l.x, l.y, l.z], [1, 1, 1].map(() => Quaternion.fromWXYZ(1, 1, 1, 1).log().x), 1e-15, 'the angle of (1, 1, 1, 1)');
  });

  it('angularVelocity integrates back; swingTwist multiplies back with the twist about the axis', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0.01, max: 5, noNaN: true }), vector, (a, b, dt, axis) => {
        const w = Quaternion.angularVelocity(a, b, dt);
        expect(Quaternion.fromRotationVector(w.map((c) => c * dt)).mul(a).sameRotation(b, 1e-9)).toBe(true);
        const { swing, twist } = a.swingTwist(axis);
        expect(swing.mul(twist).equals(a, 1e-12)).toBe(true);
        const n = Math.hypot(...axis);
        const along = (twist.x * axis[0] + twist.y * axis[1] + twist.z * axis[2]) / n;
        expect(Math.abs(Math.hypot(twist.x, twist.y, twist.z) - Math.abs(along))).toBeLessThan(1e-9);
      }),
    );
  });

  it('squad passes through every key, sign-aligned, and the ends of t', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 6 }), (keys) => {
        keys.forEach((k, i) => expect(squad(keys, i).sameRotation(k, 1e-12), `key ${i}`).toBe(true));
        expect(squad(keys, 0).toArray()).toEqual(keys[0].toArray());
      }),
    );
    const id = Quaternion.identity();
    for (const t of [0, 0.5, 1, 2.25, 3]) expect(squad([id, id, id, id], t).equals(id, 1e-15)).toBe(true);
  });

  it('random({ seed }) is reproducible, unit and uniform (Kolmogorov–Smirnov on the angle)', () => {
    expect(Quaternion.random({ seed: 7 }).toArray()).toEqual(Quaternion.random({ seed: 7 }).toArray());
    expect(Quaternion.random().isUnit()).toBe(true);
    const n = 4000;
    const angles = Array.from({ length: n }, (_, s) => Quaternion.random({ seed: s }).toAxisAngle().angle).sort((a, b) => a - b);
    let d = 0;
    angles.forEach((t, i) => {
      const f = (t - Math.sin(t)) / Math.PI;
      d = Math.max(d, Math.abs(f - i / n), Math.abs((i + 1) / n - f));
    });
    expect(d).toBeLessThan(1.628 / Math.sqrt(n));
  });
});

describe('conveniences', () => {
  it('toArray() defaults to three.js order and fromArray reads it back; a THREE.Quaternion is a quaternion', () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    const t = new THREE.Quaternion().fromArray(q.toArray());
    expect(t.toArray()).toEqual(q.toArray('xyzw'));
    expect(Quaternion.fromArray(t.toArray()).equals(q)).toBe(true);
    expect(Quaternion.fromArray(new Float64Array(q.toArray('wxyz')), 'wxyz').equals(q)).toBe(true);
    expect(q.mul(t as unknown as Quaternion).equals(q.mul(q), 1e-15)).toBe(true);
    expect(slerp(q, t as unknown as Quaternion, 0.5).equals(q, 1e-15)).toBe(true);
    expect(thrown(() => Quaternion.fromArray([1, 2, 3])).code).toBe('INVALID_ARGUMENT');
  });

  it('vectors as any ArrayLike of 3 or { x, y, z }', () => {
    const q = Quaternion.fromAxisAngle(new Float32Array([0, 0, 1]), Math.PI / 2);
    expect(q.equals(Quaternion.fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI / 2))).toBe(true);
    close(q.rotate(new THREE.Vector3(1, 0, 0)), [0, 1, 0], 1e-15, 'rotate a Vector3');
    close(q.rotate(new Float32Array([1, 0, 0])), [0, 1, 0], 1e-15, 'rotate a Float32Array');
    expect(thrown(() => q.rotate({ x: 1, y: 0 } as never)).code).toBe('INVALID_ARGUMENT');
  });

  it('fromEuler and toEuler take { frame, unit } and still the positional frame', () => {
    const deg = Quaternion.fromEuler([90, 0, 0], 'XYZ', { unit: 'deg' });
    expect(deg.equals(Quaternion.fromEuler([Math.PI / 2, 0, 0]), 1e-15)).toBe(true);
    expect(Quaternion.fromEuler([0.1, 0.2, 0.3], 'XYZ', 'extrinsic').equals(Quaternion.fromEuler([0.1, 0.2, 0.3], 'XYZ', { frame: 'extrinsic' }))).toBe(true);
    close(deg.toEuler('XYZ', { unit: 'deg' }), [90, 0, 0], 1e-12, 'toEuler in degrees');
    // A unit alone in the frame's place is the unit (no frame is called 'deg'), in the default frame.
    expect(Quaternion.fromEuler([90, 0, 0], 'XYZ', 'deg').equals(deg)).toBe(true);
    close(deg.toEuler('XYZ', 'deg'), [90, 0, 0], 1e-12, 'toEuler in degrees, the unit alone');
  });

  it('toString(digits) rounds components too small to show', () => {
    const q = Quaternion.fromWXYZ(Math.SQRT1_2, 2.22e-16, -1e-17, Math.SQRT1_2);
    expect(q.toString(4)).toBe('0.7071 + 0i + 0j + 0.7071k');
    expect(q.toString()).toContain('2.22e-16i');
    // −0 (a conjugate's, a negative angle's) and a negative component rounded to 0 read "+ 0".
    expect(Quaternion.identity().conjugate().toString()).toBe('1 + 0i + 0j + 0k');
    expect(Quaternion.fromAxisAngle([0, 0, 1], -90, 'deg').toString(4)).toBe('0.7071 + 0i + 0j - 0.7071k');
    expect(thrown(() => q.toString('4' as never)).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => q.toString(0)).code).toBe('OUT_OF_RANGE');
  });

  it('toMatrix3 is row-major as printed; the column-major variant is three.js Matrix3', () => {
    const q = Quaternion.fromAxisAngle([1, 2, 3], 0.7);
    const m3 = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationFromQuaternion(three(q)));
    close(q.toMatrix3ColumnMajor(), m3.elements, 1e-15, 'column-major');
    close(q.toMatrix3(), m3.clone().transpose().elements, 1e-15, 'row-major');
  });

  it('QuaternionBuffer.from and Vector3Buffer.from copy typed arrays and objects', () => {
    const qs = [Quaternion.fromAxisAngle([0, 0, 1], 1), new THREE.Quaternion(0, 1, 0, 0)];
    using a = QuaternionBuffer.from(qs);
    using b = QuaternionBuffer.from(new Float32Array(a.array()));
    expect(a.count).toBe(2);
    expect(Array.from(b.array())).toEqual(Array.from(a.array()));
    using v = Vector3Buffer.from([new THREE.Vector3(1, 2, 3), [4, 5, 6]]);
    expect(Array.from(v.array())).toEqual([1, 2, 3, 4, 5, 6]);
    expect(thrown(() => QuaternionBuffer.from([1, 2, 3])).code).toBe('INVALID_ARGUMENT');
  });
});

describe('bulk for three.js apps', () => {
  it('composeMatrixBuffer writes what Matrix4.compose writes; normalizeBuffer normalizes', () => {
    const n = 7;
    const qs = Array.from({ length: n }, (_, i) => Quaternion.random({ seed: i }));
    using p = Vector3Buffer.from(Array.from({ length: n }, (_, i) => [i, -i, 2 * i]));
    using q = QuaternionBuffer.from(qs);
    using s = Vector3Buffer.from(Array.from({ length: n }, (_, i) => [1 + i, 0.5, 2]));
    using out = new Matrix4Buffer(n);
    composeMatrixBuffer(p, q, s, out);
    const m = out.array();
    for (let i = 0; i < n; i++) {
      const t = new THREE.Matrix4().compose(new THREE.Vector3(i, -i, 2 * i), three(qs[i]), new THREE.Vector3(1 + i, 0.5, 2));
      close(m.subarray(16 * i, 16 * i + 16), t.elements, 1e-5 * (1 + i), `matrix ${i}`);
    }
    // The same memory backs an InstancedMesh, with no copy.
    const mesh = new THREE.InstancedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial(), n);
    mesh.instanceMatrix = new THREE.InstancedBufferAttribute(out.array(), 16);
    const got = new THREE.Matrix4();
    mesh.getMatrixAt(3, got);
    expect(got.elements).toEqual(Array.from(m.subarray(48, 64)));
    const a = q.array();
    a.set([0, 0, 3, 4, 0, 0, 0, 0], 0);
    normalizeBuffer(q);
    close(a.subarray(0, 8), [0, 0, 0.6, 0.8, 0, 0, 0, 1], 1e-7, 'normalized (zero → identity)');
    expect(thrown(() => composeMatrixBuffer(p, q, s, q as never)).code).toBe('INVALID_ARGUMENT');
  });
});

describe('named edge cases and errors', () => {
  it('each has its QuatError code', () => {
    const id = Quaternion.identity();
    const codes: [() => unknown, string][] = [
      [() => Quaternion.fromUnitVectors([0, 0, 0], [1, 0, 0]), 'ZERO_AXIS'],
      [() => Quaternion.fromUnitVectors([NaN, 0, 0], [1, 0, 0]), 'NOT_FINITE'],
      [() => Quaternion.lookRotation([0, 0, 0]), 'ZERO_AXIS'],
      [() => Quaternion.fromBasis([1, 0, 0], [0, 1, 0], [0, 0, -1]), 'NOT_A_ROTATION'],
      [() => Quaternion.fromRotationVector([Infinity, 0, 0]), 'NOT_FINITE'],
      [() => Quaternion.angularVelocity(id, id, 0), 'OUT_OF_RANGE'],
      [() => Quaternion.random({ seed: -1 }), 'INVALID_ARGUMENT'],
      [() => Quaternion.fromWXYZ(0, 0, 0, 0).log(), 'ZERO_QUATERNION'],
      [() => Quaternion.fromWXYZ(800, 0, 0, 0).exp(), 'NOT_FINITE'],
      [() => id.pow(NaN), 'NOT_FINITE'],
      [() => id.rotateTowards(id, -1), 'OUT_OF_RANGE'],
      [() => id.swingTwist([0, 0, 0]), 'ZERO_AXIS'],
      [() => squad([], 0), 'INVALID_ARGUMENT'],
      [() => squad([id, id], 1.5), 'OUT_OF_RANGE'],
      [() => squad([id, Quaternion.fromWXYZ(0, 0, 0, 0)], 0), 'ZERO_QUATERNION'],
      [() => decomposeMatrix4([1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 'NOT_A_ROTATION'],
      [() => decomposeMatrix4([1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 'NOT_A_ROTATION'],
      [() => composeMatrix4([0, 0, 0], Quaternion.fromWXYZ(0, 0, 0, 0)), 'ZERO_QUATERNION'],
    ];
    for (const [f, code] of codes) {
      const e = thrown(f);
      expect(e).toBeInstanceOf(QuatError);
      expect(e.code, e.message).toBe(code);
    }
    // The zero key and the zero rotation are named; a unit as a 4th argument is not ignored.
    expect(thrown(() => squad([id, id, Quaternion.fromWXYZ(0, 0, 0, 0)], 0)).message).toContain('keys[2]');
    expect(thrown(() => composeMatrix4([0, 0, 0], { w: 0, x: 0, y: 0, z: 0 })).message).toContain('rotation');
    expect(thrown(() => (Quaternion.fromEuler as (...a: unknown[]) => Quaternion)([90, 0, 0], 'XYZ', 'intrinsic', 'deg')).message).toContain("{ unit: 'deg' }");
  });

  it('a 180° swing has the identity twist; antiparallel vectors a half turn', () => {
    const half = Quaternion.fromAxisAngle([1, 0, 0], Math.PI);
    const { swing, twist } = half.swingTwist([0, 0, 1]);
    expect(twist.equals(Quaternion.identity())).toBe(true);
    expect(swing.sameRotation(half, 1e-15)).toBe(true);
    close(Quaternion.fromUnitVectors([0, 0, 2], [0, 0, -1]).rotate([0, 0, 1]), [0, 0, -1], 1e-15, 'antiparallel');
  });
});
