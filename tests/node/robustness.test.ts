// The reproducers of an adversarial review (issue 11): what a script can pass to the core
// breaks neither the call nor the core for the rest of the page.
import { beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, QuatError, QuaternionBuffer, Vector3Buffer, decomposeMatrix4, deriveProduct, deriveRotation, init, multiplyBuffers, nlerp, parseNumber, parseQuaternion, rotateBuffer, slerp, slerpBuffers, traceSlerp } from '../../web/src/index.js';
import { core } from '../../web/src/core/wasm.js';
import { thrown } from './thrown.js';

beforeAll(() => init());

/** The code of what `f` threw ('no error' if nothing; the class name if not a QuatError). */
function outcome(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    return e instanceof QuatError ? e.code : `${(e as Error).constructor.name}: ${(e as Error).message}`;
  }
  return 'no error';
}

/** The core still computes: 90° about z takes x to y, and the zero quaternion has no inverse. */
function expectHealthyCore() {
  const r = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg').rotate([1, 0, 0]);
  expect(r[0]).toBeCloseTo(0, 12);
  expect(r[1]).toBeCloseTo(1, 12);
  expect(outcome(() => Quaternion.fromWXYZ(0, 0, 0, 0).inverse())).toBe('ZERO_QUATERNION');
  expect(traceSlerp(Quaternion.identity(), Quaternion.fromAxisAngle([1, 0, 0], 1), 0.5).method).toBe('slerp');
}

describe('buffer sizes', () => {
  it('refuses sizes whose length would wrap (4 · 2³⁰, 3 · 1431655766) with OUT_OF_RANGE', () => {
    for (const make of [() => new QuaternionBuffer(2 ** 30), () => new Vector3Buffer(1431655766), () => new QuaternionBuffer(2 ** 32), () => new Vector3Buffer(2 ** 40)]) {
      const error = thrown(make);
      expect(error.code).toBe('OUT_OF_RANGE');
      expect(error.message).toMatch(/does not fit in wasm memory/);
    }
    expectHealthyCore();
  });

  it('names a forged buffer (the prototype without the object) and a freed one, and never writes through them', () => {
    const forged = Object.create(QuaternionBuffer.prototype) as QuaternionBuffer;
    const a = new QuaternionBuffer(2);
    expect(outcome(() => multiplyBuffers(forged, a, a))).toBe('INVALID_ARGUMENT');
    expect(outcome(() => multiplyBuffers(a, a, { count: 2 } as unknown as QuaternionBuffer))).toBe('INVALID_ARGUMENT');
    expect(outcome(() => rotateBuffer(a, null as unknown as Vector3Buffer, null as unknown as Vector3Buffer))).toBe('INVALID_ARGUMENT');
    expect(outcome(() => slerpBuffers(a, a, 0.5 as unknown as number, 7 as unknown as QuaternionBuffer))).toBe('INVALID_ARGUMENT');
    expect(outcome(() => slerpBuffers(a, a, '0.5' as unknown as number, a))).toBe('INVALID_ARGUMENT');
    for (const count of [-1, 1.5, NaN, Infinity, '3', 3n, null, undefined, Symbol('n'), {}]) {
      expect(outcome(() => new QuaternionBuffer(count as number)), String(typeof count)).toBe('INVALID_ARGUMENT');
    }
    a.free();
    expectHealthyCore();
  });
});

describe('views and freed memory', () => {
  // A view kept after free() reads as empty and never shows another buffer: buffer-memory.test.ts.
  it('a buffer never viewed is returned at free(): the same memory is used again', () => {
    const before = core().buffer_address(0); // 0: the address of no buffer
    expect(before).toBe(0);
    const counts = new Set<number>();
    for (let i = 0; i < 1000; i++) {
      const b = new QuaternionBuffer(1000);
      counts.add(core().memory.buffer.byteLength);
      b.free();
    }
    expect(counts.size, 'memory did not grow over 1000 allocations of 16 KB').toBe(1);
  });
});

describe('a trap restarts the core', () => {
  it('a trap is CORE_RESET; the core works again and the buffers of the old instance say they are gone', () => {
    const survivor = new QuaternionBuffer(1);
    // A genuine trap: wasm-bindgen's allocator aborts ('unreachable') on an impossible size.
    const trap = () => (core() as unknown as { __wbindgen_malloc(size: number, align: number): number }).__wbindgen_malloc(2 ** 32 - 8, 8);
    const error = thrown(trap);
    expect(error.code).toBe('CORE_RESET');
    expect(error.message).toMatch(/crashed \(RuntimeError: .*\) and was restarted/);
    expectHealthyCore();
    expect(deriveProduct(Quaternion.fromWXYZ(0, 1, 0, 0), Quaternion.fromWXYZ(0, 0, 1, 0)).product).toEqual({ w: 0, x: 0, y: 0, z: 1 });
    expect(outcome(() => survivor.array())).toBe('CORE_RESET');
    expect(outcome(() => multiplyBuffers(survivor, survivor, survivor))).toBe('CORE_RESET');
    survivor.free(); // harmless
    const fresh = new QuaternionBuffer(1);
    fresh.array().set([0, 0, 0, 1]);
    multiplyBuffers(fresh, fresh, fresh);
    expect(Array.from(fresh.array())).toEqual([0, 0, 0, 1]);
    fresh.free();
    // Parsers run in the text module, which has a guard of its own.
    expect(parseNumber('√2/2')).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('with wasm memory full, traces fail softly (OUT_OF_RANGE) and work again once memory is freed', () => {
    const held: QuaternionBuffer[] = [];
    // Fill memory: the largest buffer that fits, again and again, down to 16 bytes.
    for (let count = 2 ** 27; count >= 1; ) {
      try {
        held.push(new QuaternionBuffer(count));
      } catch (e) {
        expect((e as QuatError).code).toBe('OUT_OF_RANGE');
        count = Math.floor(count / 2);
      }
    }
    const q = Quaternion.fromAxisAngle([0, 0, 1], 1);
    for (let i = 0; i < 200; i++) {
      for (const call of [() => traceSlerp(Quaternion.identity(), q, 0.5), () => deriveRotation(q, [1, 2, 3]), () => deriveProduct(q, q)]) {
        expect(['no error', 'OUT_OF_RANGE', 'CORE_RESET']).toContain(outcome(call));
      }
    }
    for (const b of held) b.free();
    expectHealthyCore();
    expect(deriveRotation(q, [1, 0, 0]).result[1]).toBeCloseTo(Math.sin(1), 12);
  });
});

describe('arguments that are not what the types say are INVALID_ARGUMENT, naming the argument', () => {
  const q = new Quaternion(Math.cos(0.5), 0, 0, Math.sin(0.5));
  const cyclic = Object.create(null) as Record<string, unknown>;
  cyclic.self = cyclic;
  const cases: [string, () => unknown, RegExp][] = [
    ['q.mul(null)', () => q.mul(null as unknown as Quaternion), /other must be a Quaternion, got null/],
    ['q.add(undefined)', () => q.add(undefined as unknown as Quaternion), /other/],
    ['q.dot({})', () => Quaternion.identity().dot({} as Quaternion), /other must be a Quaternion, got \{\}/],
    ['q.scale(2n)', () => q.scale(2n as unknown as number), /k must be a number, got 2n/],
    ['q.scale("2")', () => q.scale('2' as unknown as number), /k must be a number/],
    ['fromAxisAngle(axis, Symbol())', () => Quaternion.fromAxisAngle([0, 0, 1], Symbol() as unknown as number), /angle must be a number, got a Symbol/],
    ['fromAxisAngle(axis, 1, "grad")', () => Quaternion.fromAxisAngle([0, 0, 1], 1, 'grad' as 'deg'), /angle unit/],
    ['fromScalarVector("1", v)', () => Quaternion.fromScalarVector('1' as unknown as number, [0, 0, 0]), /scalar part/],
    ['fromMatrix4 with a string', () => Quaternion.fromMatrix4(['1', 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] as unknown as number[]), /matrix element 0/],
    ['slerp(a, b, 0.5, null)', () => slerp(q, q, 0.5, null as unknown as undefined), /options must be an object/],
    ['nlerp(a, b, 0.5, { shortest: "no" })', () => nlerp(q, q, 0.5, { shortest: 'no' as unknown as boolean }), /options.shortest/],
    ['slerp(a, null, 0.5)', () => slerp(q, null as unknown as Quaternion, 0.5), /to must be a Quaternion/],
    ['traceSlerp(a, b, 1n)', () => traceSlerp(q, q, 1n as unknown as number), /u must be a number/],
    ['deriveRotation(q, [1, 2, "3"])', () => deriveRotation(q, [1, 2, '3'] as unknown as [number, number, number]), /vector/],
    ['deriveRotation({ axis, angle: null })', () => deriveRotation({ axis: [0, 0, 1], angle: null as unknown as number }, [1, 0, 0]), /angle must be a number/],
    ['deriveProduct(q, 5)', () => deriveProduct(q, 5 as unknown as Quaternion), /b must be a Quaternion/],
    ['isUnit("x")', () => q.isUnit('x' as unknown as number), /tolerance/],
    ['equals(q, -1)', () => q.equals(q, -1), /tolerance/],
    ['a parser given a cyclic object without prototype', () => parseNumber(cyclic as unknown as string), /must be a string, got an object/],
    ['a parser given a Symbol', () => parseQuaternion(Symbol() as unknown as string), /must be a string, got a Symbol/],
  ];
  it.each(cases)('%s', (_, call, message) => {
    const error = thrown(call);
    expect(error.code).toBe('INVALID_ARGUMENT');
    expect(error.message).toMatch(message);
  });
});

describe('no NaN or ∞ comes back silently', () => {
  it('overflowing results are NOT_FINITE', () => {
    const huge = Quaternion.fromWXYZ(1e200, 0, 0, 0);
    expect(outcome(() => huge.dot(huge))).toBe('NOT_FINITE');
    expect(outcome(() => Quaternion.fromWXYZ(Number.MAX_VALUE, Number.MAX_VALUE, 0, 0).norm())).toBe('NOT_FINITE');
    expect(outcome(() => deriveRotation(Quaternion.identity(), [1e200, 1e200, 1e200]))).toBe('NOT_FINITE');
    expect(outcome(() => deriveRotation(Quaternion.fromWXYZ(1e170, 0, 0, 0), [1e-200, 0, 0]))).toBe('NOT_FINITE');
    expect(outcome(() => new Quaternion(NaN, 0, 0, 0))).toBe('NOT_FINITE');
    expect(outcome(() => new Quaternion('1' as unknown as number, 0, 0, 0))).toBe('INVALID_ARGUMENT');
    // The constructor skips its check only for the core's own finite results, by a token no
    // caller can make: whatever is passed as a fifth argument, NaN is refused.
    for (const token of [Symbol('trusted'), Symbol.for('trusted'), true, {}, 'trusted']) {
      expect(outcome(() => new (Quaternion as unknown as new (...a: unknown[]) => Quaternion)(NaN, 0, 0, 0, token))).toBe('NOT_FINITE');
    }
  });

  it('a revoked Proxy as an argument is INVALID_ARGUMENT (describing it for the message threw a TypeError)', () => {
    const { proxy, revoke } = Proxy.revocable({}, {});
    revoke();
    const q = Quaternion.identity();
    const outcome = (f: () => unknown) => {
      try {
        f();
        return 'ok';
      } catch (e) {
        return e instanceof QuatError ? e.code : (e as Error).constructor.name;
      }
    };
    const calls = [() => q.mul(proxy as never), () => q.rotate(proxy as never), () => slerp(q, proxy as never, 0.5), () => q.dot(proxy as never), () => Quaternion.fromMatrix4(proxy as never)];
    expect(calls.map(outcome)).toEqual(calls.map(() => 'INVALID_ARGUMENT'));
    // A matrix whose element getter throws: a raw Error came out of both before.
    const throwing = new Proxy(new Array<number>(16).fill(0), { get: (t, k) => (k === '3' ? (() => { throw new Error('no'); })() : t[k as unknown as number]) });
    expect([() => Quaternion.fromMatrix4(throwing), () => decomposeMatrix4(throwing)].map(outcome)).toEqual(['INVALID_ARGUMENT', 'INVALID_ARGUMENT']);
  });

  it('quaternions are immutable: a write is refused and changes nothing', () => {
    const q = Quaternion.fromWXYZ(1, 0, 0, 0);
    expect(() => {
      (q as { w: number }).w = NaN;
    }).toThrow(TypeError);
    expect(() => Object.assign(q, { x: 5 })).toThrow(TypeError);
    expect(q.norm()).toBe(1);
    expect(q.toArray('wxyz')).toEqual([1, 0, 0, 0]);
    expect(JSON.parse(JSON.stringify(q)), 'still plain data').toEqual({ w: 1, x: 0, y: 0, z: 0 });
  });
});
