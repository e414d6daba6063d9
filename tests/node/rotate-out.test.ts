// Issue 22, speed: `q.rotate(v, out)` writes into the caller's array, typed array or
// { x, y, z } (a THREE.Vector3) instead of making a new array, as three.js and gl-matrix do.
// The same numbers as `q.rotate(v)`, bit for bit; core errors leave `out` as it was; an `out`
// that is none of those, or refuses a write, is INVALID_ARGUMENT (a full stack is thrown as it is).
import fc from 'fast-check';
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, QuatError, init, type Vector3Out } from '../../web/src/index.js';

beforeAll(() => init());

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const quat = fc
  .tuple(coord, coord, coord, coord)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => Quaternion.fromWXYZ(w, x, y, z));
const vec = fc.tuple(coord, coord, coord);

/** The code of the QuatError f throws, or the class of what else it throws, or 'ok'. */
function outcome(f: () => unknown): string {
  try {
    f();
    return 'ok';
  } catch (e) {
    return e instanceof QuatError ? e.code : (e as Error).constructor.name;
  }
}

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
