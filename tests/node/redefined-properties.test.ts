// Issue 19, item 3: a quaternion cannot be changed behind the API's back. A property
// redefined on an instance changes what the script that did it reads, never what quatlab
// computes or shows; methods called on anything their class did not make throw
// INVALID_ARGUMENT (not a TypeError); a buffer's count is read-only.
import { beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, QuaternionBuffer, Vector3Buffer, deriveProduct, deriveRotation, init, interpolateInto, nlerp, slerp, stereographic, traceSlerp } from '../../web/src/index.js';
import { outcome } from './thrown.js';

beforeAll(() => init());

const make = () => Quaternion.fromAxisAngle([1, 2, 3], 0.7);
const other = () => Quaternion.fromAxisAngle([0, 0, 1], 2);

/** What quatlab computes and shows from q (as JSON, to compare). */
function uses(q: Quaternion): string {
  return JSON.stringify({
    string: Quaternion.prototype.toString.call(q),
    array: q.toArray('wxyz'),
    storage: q.toArray('xyzw'),
    json: q.toJSON(),
    mul: q.mul(other()),
    mulBy: other().mul(q),
    slerp: slerp(q, other(), 0.4),
    nlerp: nlerp(other(), q, 0.4),
    trace: traceSlerp(q, other(), 0.4).result,
    into: Array.from(interpolateInto(new Float64Array(4), 'nlerp', q, other(), 0.4)),
    stereographic: stereographic(q),
    derive: deriveRotation(q, [1, 0, 0]).result,
    product: deriveProduct(q, other()).product,
    norm: q.norm(),
    equals: q.equals(make()),
  });
}

describe('redefined properties', () => {
  it("Object.defineProperty(q, 'w' | 'x' | 'y' | 'z', …) changes nothing quatlab computes or shows", () => {
    const clean = uses(make());
    for (const name of ['w', 'x', 'y', 'z']) {
      const q = make();
      Object.defineProperty(q, name, { value: 1e300 });
      expect((q as unknown as Record<string, number>)[name], 'the script reads what it wrote').toBe(1e300);
      expect(uses(q), name).toBe(clean);
      const getter = make();
      Object.defineProperty(getter, name, { get: () => NaN });
      expect(uses(getter), `${name} as a getter`).toBe(clean);
    }
  });

  it("q.toString() is the quaternion's own, even with a component redefined", () => {
    const q = make();
    const shown = q.toString();
    Object.defineProperty(q, 'w', { value: 1e300 });
    expect(q.toString()).toBe(shown);
  });
});


describe('foreign receivers', () => {
  const receivers: [string, unknown][] = [
    ['{}', {}],
    ['{ w, x, y, z }', { w: 1, x: 0, y: 0, z: 0 }],
    ['Object.create(Quaternion.prototype)', Object.create(Quaternion.prototype)],
    ['null', null],
    ['undefined', undefined],
    ['a QuaternionBuffer', undefined],
  ];

  it('every Quaternion method and getter on something not made by Quaternion throws INVALID_ARGUMENT', () => {
    const buffer = new QuaternionBuffer(1);
    receivers[5][1] = buffer;
    const wrong: string[] = [];
    for (const name of Object.getOwnPropertyNames(Quaternion.prototype)) {
      if (name === 'constructor') continue;
      const descriptor = Object.getOwnPropertyDescriptor(Quaternion.prototype, name)!;
      const f = (descriptor.get ?? descriptor.value) as (...args: unknown[]) => unknown;
      for (const [label, receiver] of receivers) {
        const got = outcome(() => f.call(receiver, Quaternion.identity(), 0));
        if (got !== 'INVALID_ARGUMENT') wrong.push(`${name} on ${label}: ${got}`);
      }
    }
    buffer.free();
    expect(wrong).toEqual([]);
  });

  it('every buffer method and count on something not made by its class throws INVALID_ARGUMENT', () => {
    const wrong: string[] = [];
    for (const cls of [QuaternionBuffer, Vector3Buffer]) {
      for (const name of ['array', 'free', 'handle', 'count']) {
        let proto: object | null = cls.prototype;
        let descriptor: PropertyDescriptor | undefined;
        while (proto && !descriptor) {
          descriptor = Object.getOwnPropertyDescriptor(proto, name);
          proto = Object.getPrototypeOf(proto) as object | null;
        }
        const f = (descriptor?.get ?? descriptor?.value) as ((...args: unknown[]) => unknown) | undefined;
        for (const receiver of [{}, Object.create(cls.prototype), Quaternion.identity(), null]) {
          const got = f ? outcome(() => f.call(receiver)) : 'missing';
          if (got !== 'INVALID_ARGUMENT') wrong.push(`${cls.name}.${name} on ${String(receiver)}: ${got}`);
        }
      }
    }
    expect(wrong).toEqual([]);
  });
});

describe('buffer.count', () => {
  it('cannot be written or redefined; the buffer keeps its count', () => {
    const b = new QuaternionBuffer(2);
    expect(() => {
      (b as unknown as { count: number }).count = 1000;
    }).toThrow(TypeError); // the script's own write, in strict mode
    expect(() => Object.defineProperty(b, 'count', { value: 1000 })).toThrow(TypeError);
    expect(b.count).toBe(2);
    expect(b.array().length).toBe(8);
    b.free();
  });
});
