// Issue 22, speed: `q.rotate(v, out)`, `q.mul(r, out)` and `interpolateInto(out, …)` write into
// the caller's object (an array, typed array or { x, y, z } for a vector; { w, x, y, z } or a
// Float64Array w, x, y, z for a quaternion) instead of making a new one, as three.js and
// gl-matrix do. The same numbers as the calls that make one, bit for bit; core errors leave
// `out` as it was; an `out` that is none of those, or refuses a write, is INVALID_ARGUMENT (a
// full stack is thrown as it is).
import fc from 'fast-check';
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, init, interpolateInto, slerp, nlerp, type QuaternionOut, type Vector3Out } from '../../web/src/index.js';
import { coord, quat } from './arbitraries.js';
import { outcome } from './thrown.js';

beforeAll(() => init());

const vec = fc.tuple(coord, coord, coord);


describe('q.rotate(v, out)', () => {
  it('writes what q.rotate(v) returns into each kind of out, returns out, and agrees with three.js', () => {
    fc.assert(
      fc.property(quat, vec, (q, v) => {
        const expected = q.rotate(v);
        const outs: Vector3Out[] = [[0, 0, 0], new Float64Array(3), new THREE.Vector3(), { x: 0, y: 0, z: 0 }];
        for (const out of outs) {
          expect(q.rotate(v, out)).toBe(out);
          const got = out instanceof Float64Array || Array.isArray(out) ? Array.from(out) : [(out as THREE.Vector3).x, (out as THREE.Vector3).y, (out as THREE.Vector3).z];
          expect(got).toEqual(expected);
        }
        const f32 = q.rotate(v, new Float32Array(3));
        expect(Array.from(f32)).toEqual(expected.map(Math.fround));
        const t = new THREE.Vector3(...v).applyQuaternion(new THREE.Quaternion(q.x, q.y, q.z, q.w).normalize());
        const scale = 1 + Math.hypot(...v);
        for (const [i, c] of [t.x, t.y, t.z].entries()) expect(Math.abs(expected[i] - c)).toBeLessThanOrEqual(1e-12 * scale);
      }),
      { numRuns: 300 },
    );
  });

  it('rotates in place (out = v), leaves the elements past the third alone, and takes a Float32Array v', () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    const v3 = new THREE.Vector3(1, 0, 0);
    expect(q.rotate(v3, v3)).toBe(v3);
    expect([v3.x, v3.y, v3.z].map((c) => Math.round(c * 1e12) / 1e12)).toEqual([0, 1, 0]);
    const a = [1, 0, 0];
    expect(q.rotate(a, a)).toBe(a);
    expect(a.map((c) => Math.round(c * 1e12) / 1e12)).toEqual([0, 1, 0]);
    const long = [0, 0, 0, 7, 8];
    q.rotate([1, 0, 0], long);
    expect(long.slice(3)).toEqual([7, 8]);
    expect(Array.from(q.rotate(new Float32Array([1, 0, 0]), new Float64Array(4)))).toEqual([...q.rotate([1, 0, 0]), 0]);
  });

  it('a core error leaves out as it was', () => {
    const out = [5, 6, 7];
    const failing: [string, () => unknown][] = [
      ['ZERO_QUATERNION', () => Quaternion.fromWXYZ(0, 0, 0, 0).rotate([1, 0, 0], out)],
      ['NOT_FINITE', () => Quaternion.identity().rotate([NaN, 0, 0], out)],
      ['NOT_FINITE', () => Quaternion.fromWXYZ(1, 1, 0, 0).rotate([Number.MAX_VALUE, Number.MAX_VALUE, 0], out)],
      ['INVALID_ARGUMENT', () => Quaternion.identity().rotate('v' as never, out)],
    ];
    // Found by the fuzz suite: a finite f64 result beyond f32's range would be ±∞ in a Float32Array.
    const f32 = new Float32Array([5, 6, 7]);
    expect(outcome(() => Quaternion.identity().rotate([1e300, 1, 1], f32))).toBe('NOT_FINITE');
    expect(outcome(() => Quaternion.identity().rotate([1, 1, -1e39], f32))).toBe('NOT_FINITE');
    expect(Array.from(f32)).toEqual([5, 6, 7]);
    expect(Array.from(Quaternion.identity().rotate([1e38, 1e-50, 1], f32))).toEqual([Math.fround(1e38), 0, 1]);
    for (const [code, f] of failing) {
      expect(outcome(f)).toBe(code);
      expect(out).toEqual([5, 6, 7]);
    }
  });

  it('an out that is no vector, or refuses a write, is INVALID_ARGUMENT', () => {
    const { proxy: revoked, revoke } = Proxy.revocable([0, 0, 0], {});
    revoke();
    const bad: [string, unknown][] = [
      ['null', null],
      ['a number', 5],
      ['a string', 'xyz'],
      ['a function', () => 0],
      ['an array of 2', [0, 0]],
      ['a Float32Array of 2', new Float32Array(2)],
      ['an Int32Array', new Int32Array(3)],
      ['a DataView', new DataView(new ArrayBuffer(24))],
      ['a frozen array', Object.freeze([0, 0, 0])],
      ['a frozen { x, y, z }', Object.freeze({ x: 0, y: 0, z: 0 })],
      ['a Quaternion (immutable)', Quaternion.identity()],
      ['a revoked Proxy', revoked],
      ['a Proxy whose set throws', new Proxy([0, 0, 0], { set: () => { throw new Error('no'); } })],
      ['a setter that throws a string', { set x(_: number) { throw 'no'; }, y: 0, z: 0 }],
    ];
    const q = Quaternion.fromAxisAngle([1, 2, 3], 0.5);
    const wrong = bad.map(([label, out]) => [label, outcome(() => q.rotate([1, 0, 0], out as Vector3Out))]).filter(([, got]) => got !== 'INVALID_ARGUMENT');
    expect(wrong).toEqual([]);
    expect(Array.isArray(q.rotate([1, 0, 0], undefined as never)), 'undefined is no out: a new array').toBe(true);
  });

  it('a full stack in an out setter is thrown as it is, and the core works after', () => {
    const deep = (): number => deep() + 1;
    const out = { set x(_: number) { deep(); }, y: 0, z: 0 };
    expect(outcome(() => Quaternion.identity().rotate([1, 0, 0], out))).toBe('RangeError');
    expect(Quaternion.identity().rotate([1, 2, 3], [0, 0, 0])).toEqual([1, 2, 3]);
  });
});

/** The w, x, y, z an out holds. */
const wxyz = (out: QuaternionOut): number[] => (out instanceof Float64Array ? Array.from(out.subarray(0, 4)) : [out.w, out.x, out.y, out.z]);
const outs = (): QuaternionOut[] => [new THREE.Quaternion(), { w: 0, x: 0, y: 0, z: 0 }, new Float64Array(4), {} as QuaternionOut];

/** Quaternion outs that are refused, each with its label. */
function badQuaternionOuts(): [string, unknown][] {
  const { proxy: revoked, revoke } = Proxy.revocable({}, {});
  revoke();
  return [
    ['null', null],
    ['a number', 1],
    ['an array (no order is guessed)', [0, 0, 0, 0]],
    ['a Float32Array (no order is guessed)', new Float32Array(4)],
    ['a Float64Array of 3', new Float64Array(3)],
    ['a frozen { w, x, y, z }', Object.freeze({ w: 0, x: 0, y: 0, z: 0 })],
    ['a Quaternion (immutable)', Quaternion.identity()],
    ['a revoked Proxy', revoked],
    ['a setter that throws', { set w(_: number) { throw new Error('no'); } }],
  ];
}

describe('q.mul(r, out)', () => {
  it('writes what q.mul(r) returns into a THREE.Quaternion, a plain object or a Float64Array (w, x, y, z), and agrees with three.js', () => {
    fc.assert(
      fc.property(quat, quat, (a, b) => {
        const expected = a.mul(b).toArray('wxyz');
        for (const out of outs()) {
          expect(a.mul(b, out)).toBe(out);
          expect(wxyz(out)).toEqual(expected);
        }
        const t = new THREE.Quaternion().multiplyQuaternions(new THREE.Quaternion(a.x, a.y, a.z, a.w), new THREE.Quaternion(b.x, b.y, b.z, b.w));
        const scale = 1 + Math.hypot(a.w, a.x, a.y, a.z) * Math.hypot(b.w, b.x, b.y, b.z);
        for (const [i, c] of [t.w, t.x, t.y, t.z].entries()) expect(Math.abs(expected[i] - c)).toBeLessThanOrEqual(1e-13 * scale);
      }),
      { numRuns: 300 },
    );
  });

  it('takes a THREE.Quaternion as the other factor and as out, the same one too', () => {
    const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    const t = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
    const expected = q.mul(t as unknown as Quaternion).toArray('wxyz');
    expect(wxyz(q.mul(t as unknown as Quaternion, t))).toEqual(expected);
  });

  it('a core error leaves out as it was; another out is INVALID_ARGUMENT', () => {
    const out = { w: 5, x: 6, y: 7, z: 8 };
    const huge = Quaternion.fromWXYZ(1e300, 0, 0, 0);
    expect(outcome(() => huge.mul(huge, out))).toBe('NOT_FINITE');
    expect(outcome(() => huge.mul('r' as never, out))).toBe('INVALID_ARGUMENT');
    expect(out).toEqual({ w: 5, x: 6, y: 7, z: 8 });
    const q = Quaternion.fromAxisAngle([1, 2, 3], 0.5);
    const wrong = badQuaternionOuts().map(([label, bad]) => [label, outcome(() => q.mul(q, bad as QuaternionOut))]).filter(([, got]) => got !== 'INVALID_ARGUMENT');
    expect(wrong).toEqual([]);
  });
});

describe('interpolateInto(out, method, a, b, u)', () => {
  it('writes what slerp and nlerp return into each kind of out, and slerp agrees with three.js', () => {
    fc.assert(
      fc.property(quat, quat, fc.double({ min: 0, max: 1, noNaN: true }), (p, r, u) => {
        const [a, b] = [p.normalize(), r.normalize()];
        for (const [method, f] of [['slerp', slerp], ['nlerp', nlerp]] as const) {
          const expected = f(a, b, u).toArray('wxyz');
          for (const out of outs()) {
            expect(interpolateInto(out, method, a, b, u)).toBe(out);
            expect(wxyz(out), method).toEqual(expected);
          }
        }
        const t = new THREE.Quaternion().slerpQuaternions(new THREE.Quaternion(a.x, a.y, a.z, a.w), new THREE.Quaternion(b.x, b.y, b.z, b.w), u);
        const got = wxyz(interpolateInto(new THREE.Quaternion(), 'slerp', a, b, u));
        // three.js's slerp takes the short way too, and agrees to ~1e-7 near its own lerp fallback.
        for (const [i, c] of [t.w, t.x, t.y, t.z].entries()) expect(Math.abs(got[i] - c)).toBeLessThanOrEqual(1e-6);
      }),
      { numRuns: 200 },
    );
  });

  it('a core error leaves out as it was; another out is INVALID_ARGUMENT', () => {
    const q = Quaternion.identity();
    const out = new THREE.Quaternion(1, 2, 3, 4);
    expect(outcome(() => interpolateInto(out, 'slerp', q, q, 2))).toBe('OUT_OF_RANGE');
    expect(outcome(() => interpolateInto(out, 'slerp', q, Quaternion.fromWXYZ(0, 0, 0, 0), 0.5))).toBe('ZERO_QUATERNION');
    expect(outcome(() => interpolateInto(out, 'slerp', q, q, 0.5, { shortest: 'no' as never }))).toBe('INVALID_ARGUMENT');
    expect(out.toArray()).toEqual([1, 2, 3, 4]);
    const wrong = badQuaternionOuts().map(([label, bad]) => [label, outcome(() => interpolateInto(bad as QuaternionOut, 'slerp', q, q, 0.5))]).filter(([, got]) => got !== 'INVALID_ARGUMENT');
    expect(wrong).toEqual([]);
  });
});
