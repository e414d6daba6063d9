// three.js's objects where the API takes a quaternion or a vector: a THREE.Quaternion wherever a
// Quaternion is (typed as QuaternionLike: this file type-checks only if the signatures take it),
// a THREE.Vector3 or a Float32Array wherever a vector is; and a quaternion with w ≠ 0 refused
// where a vector is, rather than its w dropped without a word.
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  Quaternion, composeMatrix4, deriveProduct, deriveRotation, init, inverseStereographic, nlerp, slerp, squad, stereographic, traceSlerp,
} from '../../web/src/index.js';
import { thrown } from './thrown.js';

const tq = new THREE.Quaternion(0.1, -0.5, 0.3, 0.8).normalize();
const tr = new THREE.Quaternion(-0.7, 0.2, 0.1, 0.4).normalize();
let q: Quaternion;
let r: Quaternion;
beforeAll(async () => {
  await init();
  q = Quaternion.fromXYZW(tq.x, tq.y, tq.z, tq.w);
  r = Quaternion.fromXYZW(tr.x, tr.y, tr.z, tr.w);
});
const wxyz = (p: { w: number; x: number; y: number; z: number }) => [p.w, p.x, p.y, p.z];

describe('a THREE.Quaternion where a Quaternion is, with its own component order', () => {
  it('gives what the same Quaternion gives, in every function that takes one', () => {
    expect(wxyz(q.mul(tr))).toEqual(wxyz(q.mul(r)));
    expect(wxyz(q.add(tr))).toEqual(wxyz(q.add(r)));
    expect(wxyz(q.sub(tr))).toEqual(wxyz(q.sub(r)));
    expect(q.dot(tr)).toBe(q.dot(r));
    expect(q.equals(tq)).toBe(true);
    expect(q.sameRotation(tq)).toBe(true);
    expect(q.angleTo(tr)).toBe(q.angleTo(r));
    expect(wxyz(q.rotateTowards(tr, 0.1))).toEqual(wxyz(q.rotateTowards(r, 0.1)));
    expect(Quaternion.angularVelocity(tq, tr, 0.5)).toEqual(Quaternion.angularVelocity(q, r, 0.5));
    expect(wxyz(slerp(tq, tr, 0.3))).toEqual(wxyz(slerp(q, r, 0.3)));
    expect(wxyz(nlerp(tq, tr, 0.3))).toEqual(wxyz(nlerp(q, r, 0.3)));
    expect(traceSlerp(tq, tr, 0.3).result).toEqual(traceSlerp(q, r, 0.3).result);
    expect(wxyz(squad([tq, tr, tq], 1.5))).toEqual(wxyz(squad([q, r, q], 1.5)));
    expect(composeMatrix4([1, 2, 3], tq, [2, 2, 2])).toEqual(composeMatrix4([1, 2, 3], q, [2, 2, 2]));
    expect(stereographic(tq)).toEqual(stereographic(q));
    expect(deriveProduct(tq, tr).product).toEqual(deriveProduct(q, r).product);
    expect(deriveRotation(tq, [1, 0, 0]).result).toEqual(deriveRotation(q, [1, 0, 0]).result);
  });
});

describe('a THREE.Vector3 or a Float32Array where a vector is', () => {
  it('deriveRotation (the vector and the axis) and inverseStereographic take them', () => {
    const byArrays = deriveRotation({ axis: [0, 0, 2], angle: 90, unit: 'deg' }, [1, 2, 3]);
    expect(deriveRotation({ axis: new THREE.Vector3(0, 0, 2), angle: 90, unit: 'deg' }, new THREE.Vector3(1, 2, 3)).result).toEqual(byArrays.result);
    expect(deriveRotation({ axis: new Float32Array([0, 0, 2]), angle: 90, unit: 'deg' }, new Float32Array([1, 2, 3])).result).toEqual(byArrays.result);
    const p = [0.1, 0.25, 0.5];
    expect(wxyz(inverseStereographic(new THREE.Vector3(...p)))).toEqual(wxyz(inverseStereographic(p)));
    expect(wxyz(inverseStereographic(new Float32Array([0.5, 0.25, 0.125])))).toEqual(wxyz(inverseStereographic([0.5, 0.25, 0.125])));
  });

  it('a quaternion is taken as a vector only if it is pure (w = 0); with w ≠ 0 it is refused, naming w', () => {
    const turn = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    expect(turn.rotate(Quaternion.fromWXYZ(0, 1, 0, 0))).toEqual(turn.rotate([1, 0, 0]));
    expect(turn.rotate(new THREE.Vector4(1, 0, 0, 0))).toEqual(turn.rotate([1, 0, 0]));
    for (const [what, v] of [['a Quaternion', Quaternion.fromWXYZ(5, 1, 0, 0)], ['a THREE.Quaternion', new THREE.Quaternion(1, 0, 0, 5)], ['a THREE.Vector4', new THREE.Vector4(1, 0, 0, 5)]] as const) {
      const e = thrown(() => turn.rotate(v as never));
      expect(e.code, what).toBe('INVALID_ARGUMENT');
      expect(e.message, what).toContain('got a quaternion with w = 5');
    }
    expect(thrown(() => deriveRotation(turn, Quaternion.fromWXYZ(1, 1, 0, 0) as never)).code).toBe('INVALID_ARGUMENT');
  });
});

describe('Euler angles by axis name: a THREE.Euler as three.js means it', () => {
  it('fromEuler(new THREE.Euler(x, y, z, order)) is three.js setFromEuler, for the six orders, its own order or the same one passed', () => {
    const orders = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
    for (const order of orders) {
      for (let i = 0; i < 20; i++) {
        const e = new THREE.Euler(Math.sin(i) * 3, Math.cos(3 * i) * 1.5, Math.sin(7 * i + 1) * 3, order);
        const t = new THREE.Quaternion().setFromEuler(e);
        for (const q of [Quaternion.fromEuler(e), Quaternion.fromEuler(e, order)]) {
          expect(q.sameRotation(t, 1e-12), `${order} ${e.x} ${e.y} ${e.z}`).toBe(true);
        }
      }
    }
    // Degrees by name too, and a plain { x, y, z }.
    expect(Quaternion.fromEuler({ x: 0, y: 0, z: 90 }, 'ZYX', { unit: 'deg' }).sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg'), 1e-12)).toBe(true);
  });

  it('an order other than the angles\' own, or one that turns about an axis twice, is refused by name', () => {
    const conflict = thrown(() => Quaternion.fromEuler(new THREE.Euler(0.1, 0.2, 0.3, 'XYZ'), 'ZYX'));
    expect([conflict.code, conflict.message]).toEqual(['INVALID_ARGUMENT', `the Euler angles' own order "XYZ" is not the order passed, "ZYX": pass one of them`]);
    const proper = thrown(() => Quaternion.fromEuler({ x: 0.1, y: 0.2, z: 0.3 }, 'ZXZ'));
    expect(proper.code).toBe('INVALID_ARGUMENT');
    expect(proper.message).toContain('ZXZ');
    // In sequence order, ZXZ takes an array.
    expect(() => Quaternion.fromEuler([0.1, 0.2, 0.3], 'ZXZ')).not.toThrow();
  });
});
