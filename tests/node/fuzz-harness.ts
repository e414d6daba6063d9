// The API fuzz harness of fuzz.test.ts and fuzz-high.test.ts (see fuzz.test.ts).
// The API's own fuzz suite (issue 11): every public function called with random and
// adversarial arguments. Each call must give a result of finite numbers or a QuatError with
// a documented code, never another exception; after each call the core still computes a
// known rotation. `npm test` runs 50,000 calls; `npm run fuzz` runs 1,000,000
// (QUATLAB_FUZZ_CALLS), both seeded (QUATLAB_FUZZ_SEED) so that a failure can be replayed.
//
// The attacks of issue 19 ride along: every call runs with wasm memory past 2 GiB (the
// buffers live above 2³¹); some run with Object.prototype polluted by an option name, or
// with a property of their quaternion arguments redefined, and must give what the clean
// call gives; methods are called on foreign receivers; and a share of calls runs near the
// end of the JS stack (fuzz-deep.mjs, in a plain Node process against dist/).
import fc from 'fast-check';
import { expect } from 'vitest';
import * as quatlab from '../../web/src/index.js';
import { ERROR_CODES, EXERCISE_TYPES, Quaternion, QuatError, QuaternionBuffer, Vector3Buffer } from '../../web/src/index.js';
import { core } from '../../web/src/core/wasm.js';

export const CALLS = Number(process.env.QUATLAB_FUZZ_CALLS ?? 50_000);
export const SEED = Number(process.env.QUATLAB_FUZZ_SEED ?? 20261215);


// ---------------------------------------------------------------------------------------
// Arguments

const specialNumbers = [
  NaN, Infinity, -Infinity, -0, 0, 1, -1, 0.5, 2, 3, 90, 180, 360, Math.PI,
  1e308, -1e308, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, -Number.MIN_VALUE,
  2.2250738585072014e-308, 1e-300, 1e-200, 1e154, 1e170, 1e200, 1e300,
  2 ** 30, 2 ** 31, 2 ** 32, 2 ** 53, 1431655766, -(2 ** 31), 1e-7, 1 + 1e-12,
];

/** Built once: texts too long to draw each time. */
const longTexts = [
  '1'.repeat(1_000_000),
  `${'('.repeat(100_000)}1${')'.repeat(100_000)}`,
  '('.repeat(100_000),
  `${'1 + '.repeat(50_000)}i`,
  `${'√'.repeat(100_000)}2`,
  '-'.repeat(200_000),
  `${'1e'.repeat(50_000)}`,
];

const textPieces = ['1', '0', '.5', '-', '−', '+', '*', '/', '(', ')', 'i', 'j', 'k', ' ', ',', '√', 'sqrt', 'π', 'pi', 'e', 'E', '°', 'deg', 'rad', 'x', '\u0000', '\u001e', '😀', '[', ']', '1e400', '1e-400', 'NaN', 'Infinity'];

function cyclicWithoutPrototype(): object {
  const o = Object.create(null) as Record<string, unknown>;
  o.self = o;
  o.w = o;
  return o;
}

function hostileValues(): unknown[] {
  const freed = new QuaternionBuffer(2);
  freed.free();
  const genuine = quatlab.generateExercise('multiply', { seed: 1 });
  return [
    null, undefined, Symbol('s'), 2n, -1n, true, false, '', ' ', {}, [], [[]], () => 1, new Date(0),
    cyclicWithoutPrototype(), Object.create(null), new Proxy({}, {}), new Map(), new Float32Array(16),
    new Float64Array(3), new ArrayBuffer(8), /x/, new Error('x'),
    Object.create(QuaternionBuffer.prototype), Object.create(Quaternion.prototype), freed,
    { w: 1, x: 0, y: 0, z: 0 }, { w: '1', x: 0, y: 0, z: 0 }, { w: NaN, x: 0, y: 0, z: 0 },
    { axis: [0, 0, 1], angle: 1 }, { axis: [0, 0, 0], angle: 1, unit: 'deg' }, { axis: 'z', angle: 1 },
    { shortest: false }, { shortest: 'yes' }, { seed: 1, level: 2 }, { seed: -1 }, { level: 9 }, { mode: 'steps' },
    { seed: 2 ** 40 }, { seed: 1.5 }, { level: '2' }, { length: 1e8 },
    // forged and JSON-revived exercises
    { type: 5, seed: 1, level: 1, mode: 'final', parts: [] },
    { parts: [{ answer: 7 }] },
    { type: { length: 1e8 }, seed: 1, level: 1, mode: 'final', parts: [] },
    { type: 'multiply', seed: 'x', level: 1, mode: 'final', parts: [] },
    { type: 'multiply', seed: 1, level: 1, mode: 'sideways', parts: [] },
    { type: 'rotate-vector', seed: 3, level: 2, mode: 'steps', parts: [{ answer: 'vector' }] },
    JSON.parse(JSON.stringify(genuine)),
    { ...genuine, parts: genuine.parts.map((p) => ({ ...p, solution: [0, 0, 0, 0] })) },
    genuine,
    ['1', '2'], ['1 + i', 5], Array(10_000).fill('1'),
    ...EXERCISE_TYPES, 'multiply', 'nope', 'wxyz', 'xyzw', 'XYZ', 'ZYZ', 'intrinsic', 'extrinsic', 'rad', 'deg',
    'negated', 'full-angle', 'cross-sign', 'constructor', '__proto__', 'toString',
  ];
}

const liveBuffers = () => [new QuaternionBuffer(0), new QuaternionBuffer(1), new QuaternionBuffer(3), new Vector3Buffer(1), new Vector3Buffer(3)];

/** What a parameter usually takes; a call draws that most of the time, and anything else otherwise. */
type Kind = 'num' | 'quat' | 'vec' | 'text' | 'unit' | 'order' | 'frame' | 'matrix' | 'options' | 'qbuffer' | 'vbuffer' | 'exercise' | 'answers' | 'type' | 'code' | 'count' | 'out';

function kinds(hostile: unknown[], buffers: unknown[], exercises: unknown[]): Record<Kind | 'any', fc.Arbitrary<unknown>> {
  const num = fc.oneof(fc.constantFrom(...specialNumbers), fc.double(), fc.integer({ min: -5, max: 400 }));
  const small = fc.constantFrom(-1, 0, 1, 2, 0.5, Math.SQRT1_2);
  const text = fc.oneof(
    { weight: 6, arbitrary: fc.array(fc.constantFrom(...textPieces), { maxLength: 12 }).map((p) => p.join('')) },
    { weight: 2, arbitrary: fc.string({ maxLength: 30 }) },
    { weight: 1, arbitrary: fc.constantFrom(...longTexts) },
  );
  const component = fc.oneof(num, small);
  const quat = fc.tuple(component, component, component, component).map(([w, x, y, z]) => {
    try {
      return Quaternion.fromWXYZ(w, x, y, z);
    } catch {
      return Quaternion.fromWXYZ(0.5, 0.5, 0.5, 0.5);
    }
  });
  const typical: Record<Kind, fc.Arbitrary<unknown>> = {
    num: component,
    quat,
    vec: fc.oneof(fc.array(num, { minLength: 3, maxLength: 3 }), fc.array(small, { minLength: 3, maxLength: 3 })),
    text,
    unit: fc.constantFrom('rad', 'deg', undefined),
    order: fc.constantFrom('XYZ', 'ZYX', 'XYX', 'ZYZ', 'YXZ', undefined),
    frame: fc.constantFrom('intrinsic', 'extrinsic', undefined),
    matrix: fc.oneof(fc.array(component, { minLength: 16, maxLength: 16 }), quat.map((q) => {
      try {
        return q.toMatrix4();
      } catch {
        return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]; // q = 0 has no matrix
      }
    })),
    options: fc.oneof(
      fc.constant(undefined),
      fc.record({ shortest: fc.boolean() }),
      fc.record({ halfAngle: fc.boolean() }),
      fc.record({ seed: fc.integer(), level: fc.integer({ min: 0, max: 4 }), mode: fc.constantFrom('final', 'steps') }, { requiredKeys: [] }),
    ),
    qbuffer: fc.constantFrom(...buffers.filter((b) => b instanceof QuaternionBuffer)),
    vbuffer: fc.constantFrom(...buffers.filter((b) => b instanceof Vector3Buffer)),
    exercise: fc.constantFrom(...exercises),
    answers: fc.oneof(text, fc.array(text, { maxLength: 4 })),
    type: fc.constantFrom(...EXERCISE_TYPES),
    code: fc.constantFrom('full-angle', 'cross-sign', 'reversed-order', 'transpose', 'negated', 'sin-cos-swapped', 'nope'),
    count: fc.oneof(fc.integer({ min: 0, max: 64 }), num),
    // issue 22: where rotate, mul and interpolateInto write (made fresh for each call)
    out: fc.constantFrom(
      () => [0, 0, 0], () => new Float32Array(3), () => new Float64Array(4), () => ({ x: 0, y: 0, z: 0 }), () => ({ w: 0, x: 0, y: 0, z: 0 }),
      () => Object.freeze([0, 0, 0]), () => Object.freeze({ w: 0, x: 0, y: 0, z: 0 }), () => [0, 0], () => new Int8Array(4),
    ).map((make) => make()),
  };
  const any = fc.oneof(
    { weight: 3, arbitrary: fc.constantFrom(...hostile) },
    { weight: 3, arbitrary: fc.oneof(...Object.values(typical)) },
    { weight: 1, arbitrary: fc.anything({ maxDepth: 2 }) },
  );
  return { ...typical, any };
}

// ---------------------------------------------------------------------------------------
// What is called: every public function and method (on real quaternions), with the kinds
// of its parameters.

type Target = [name: string, params: (Kind | 'any')[], call: (a: unknown[]) => unknown];
const call4 = (f: unknown) => (a: unknown[]) => (f as (...x: unknown[]) => unknown)(a[0], a[1], a[2], a[3]);
const fn = (name: keyof typeof quatlab, params: Kind[]): Target => [name, params, call4(quatlab[name])];
const method = ([name, params]: [string, Kind[]]): Target => [
  `q.${name}`,
  ['quat', ...params],
  (a) => {
    const q = Quaternion.made(a[0]) ? a[0] : Quaternion.fromWXYZ(0.5, -0.5, 0.5, 0.5);
    return (q as unknown as Record<string, (...x: unknown[]) => unknown>)[name](a[1], a[2], a[3]);
  },
];
const statics: [string, Kind[]][] = [
  ['fromWXYZ', ['num', 'num', 'num', 'num']], ['fromXYZW', ['num', 'num', 'num', 'num']], ['fromScalarVector', ['num', 'vec']],
  ['fromAxisAngle', ['vec', 'num', 'unit']], ['fromMatrix4', ['matrix']], ['fromEuler', ['vec', 'order', 'frame']], ['identity', []],
  // issue 22: the app developers' operations and conveniences
  ['fromArray', ['matrix', 'text']], ['fromUnitVectors', ['vec', 'vec']], ['fromBasis', ['vec', 'vec', 'vec']], ['lookRotation', ['vec', 'vec']],
  ['random', ['options']], ['fromRotationVector', ['vec']], ['angularVelocity', ['quat', 'quat', 'num']],
];
const methods: [string, Kind[]][] = [
  ['add', ['quat']], ['sub', ['quat']], ['mul', ['quat']], ['scale', ['num']], ['conjugate', []], ['normSquared', []], ['norm', []],
  ['normalize', []], ['inverse', []], ['dot', ['quat']], ['isUnit', ['num']], ['rotate', ['vec']], ['toAxisAngle', []],
  ['toMatrix4', []], ['toEuler', ['order', 'frame']], ['equals', ['quat', 'num']], ['sameRotation', ['quat', 'num']], ['angleTo', ['quat']],
  ['toArray', ['text']], ['toString', ['num']],
  ['rotateTowards', ['quat', 'num']], ['exp', []], ['log', []], ['pow', ['num']], ['toRotationVector', []], ['swingTwist', ['vec']],
  ['toMatrix3', []], ['toMatrix3ColumnMajor', []],
];

/** The components an out call wrote: the first ones of an array or typed array, else the named ones. */
function written(out: unknown, names: 'xyz' | 'wxyz'): unknown[] {
  const o = out as Record<string | number, unknown> & { length?: number };
  return Array.isArray(out) || ArrayBuffer.isView(out) ? [...names].map((_, i) => o[i]) : [...names].map((n) => o[n]);
}

/** A method (or getter) of a class's prototype called on whatever `a[0]` is; returns nothing (a view's data is not judged). */
const foreign = (cls: { prototype: object }, label: string, name: string): Target => [
  `foreign ${label}.${name}`,
  ['any', 'any', 'any'],
  (a) => {
    let proto: object | null = cls.prototype;
    let d: PropertyDescriptor | undefined;
    while (proto && !d) {
      d = Object.getOwnPropertyDescriptor(proto, name);
      proto = Object.getPrototypeOf(proto) as object | null;
    }
    (d!.get ?? (d!.value as (...x: unknown[]) => unknown)).call(a[0], a[1], a[2]);
  },
];
const foreignTargets: Target[] = [
  ...[...methods.map(([name]) => name), 'w', 'x', 'y', 'z', 'toJSON'].map((name) => foreign(Quaternion, 'Quaternion', name)),
  ...['array', 'handle', 'count', 'free'].flatMap((name) => [foreign(QuaternionBuffer, 'QuaternionBuffer', name), foreign(Vector3Buffer, 'Vector3Buffer', name)]),
];

const targets: Target[] = [
  ...statics.map(([name, params]): Target => [`Quaternion.${name}`, params, call4((Quaternion as unknown as Record<string, unknown>)[name])]),
  ...methods.map(method),
  ['new Quaternion', ['num', 'num', 'num', 'num'], (a) => new Quaternion(a[0] as number, a[1] as number, a[2] as number, a[3] as number)],
  ['new QuaternionBuffer', ['count'], (a) => new QuaternionBuffer(a[0] as number).free()],
  ['new Vector3Buffer', ['count'], (a) => new Vector3Buffer(a[0] as number).free()],
  fn('slerp', ['quat', 'quat', 'num', 'options']),
  fn('nlerp', ['quat', 'quat', 'num', 'options']),
  fn('traceSlerp', ['quat', 'quat', 'num', 'options']),
  ['interpolateInto', ['quat', 'quat', 'num', 'options'], (a) => quatlab.interpolateInto(new Float64Array(4), 'slerp', a[0] as Quaternion, a[1] as Quaternion, a[2] as number, a[3] as never)[0]],
  // (what an out call gives is what it wrote: whatever else the out held is the caller's)
  ['interpolateInto (out)', ['out', 'quat', 'quat', 'num'], (a) => written(quatlab.interpolateInto(a[0] as Float64Array, 'nlerp', a[1] as Quaternion, a[2] as Quaternion, a[3] as number), 'wxyz')],
  ['q.rotate (out)', ['quat', 'vec', 'out'], (a) => written((Quaternion.made(a[0]) ? a[0] : Quaternion.identity()).rotate(a[1] as number[], a[2] as number[]), 'xyz')],
  ['q.mul (out)', ['quat', 'quat', 'out'], (a) => written((Quaternion.made(a[0]) ? a[0] : Quaternion.identity()).mul(a[1] as Quaternion, a[2] as Float64Array), 'wxyz')],
  fn('toDegrees', ['num']),
  fn('deriveRotation', ['quat', 'vec', 'options']),
  fn('deriveProduct', ['quat', 'quat']),
  fn('stereographic', ['quat']),
  fn('inverseStereographic', ['vec']),
  fn('multiplyBuffers', ['qbuffer', 'qbuffer', 'qbuffer']),
  fn('rotateBuffer', ['qbuffer', 'vbuffer', 'vbuffer']),
  fn('slerpBuffers', ['qbuffer', 'qbuffer', 'num', 'qbuffer']),
  fn('parseNumber', ['text']),
  fn('parseAngle', ['text', 'unit']),
  fn('parseNumbers', ['text', 'count']),
  fn('parseVector', ['text']),
  fn('parseQuaternion', ['text', 'text']),
  fn('parseMatrix', ['text', 'count']),
  fn('generateExercise', ['type', 'options']),
  fn('checkAnswer', ['exercise', 'answers']),
  fn('previewAnswer', ['exercise', 'text', 'count']),
  fn('explain', ['code', 'exercise']),
  fn('randomSeed', []),
  ['squad', ['quat', 'quat', 'num'], (a) => quatlab.squad([a[0], a[1], a[0]] as Quaternion[], a[2] as number)],
  ['squad (any keys)', ['text', 'num'], (a) => quatlab.squad(a[0] as Quaternion[], a[1] as number)],
  fn('composeMatrix4', ['vec', 'quat', 'vec']),
  fn('decomposeMatrix4', ['matrix']),
  ['composeMatrixBuffer', ['vbuffer', 'qbuffer', 'vbuffer', 'count'], (a) => {
    const n = a[3];
    const out = new quatlab.Matrix4Buffer(Number.isInteger(n) && (n as number) >= 0 && (n as number) < 64 ? (n as number) : 1);
    try {
      return quatlab.composeMatrixBuffer(a[0] as Vector3Buffer, a[1] as QuaternionBuffer, a[2] as Vector3Buffer, out);
    } finally {
      out.free();
    }
  }],
  fn('normalizeBuffer', ['qbuffer', 'qbuffer']),
  ['new Matrix4Buffer', ['count'], (a) => new quatlab.Matrix4Buffer(a[0] as number).free()],
  ['QuaternionBuffer.from', ['matrix'], (a) => QuaternionBuffer.from(a[0] as number[]).free()],
  ['Vector3Buffer.from', ['vec'], (a) => Vector3Buffer.from(a[0] as number[]).free()],
  fn('buildInfo', []),
  fn('simdSupported', []),
];

/** The arguments of a call: each its kind 6 times in 7, anything otherwise; now and then one too few or one more. */
function argumentsFor(params: (Kind | 'any')[], kind: Record<Kind | 'any', fc.Arbitrary<unknown>>): fc.Arbitrary<unknown[]> {
  const each = params.map((p) => fc.oneof({ weight: 6, arbitrary: kind[p] }, { weight: 1, arbitrary: kind.any }));
  return fc.tuple(fc.tuple(...each), fc.integer({ min: 0, max: 19 }), kind.any).map(([args, shape, extra]) =>
    shape === 0 ? args.slice(0, -1) : shape === 1 ? [...args, extra] : args,
  );
}

// ---------------------------------------------------------------------------------------
// What must come back

/** Where a result holds a number that is not finite ('' if none). */
function nonFinite(value: unknown, depth = 0): string {
  if (value instanceof Quaternion) return nonFinite(value.toArray('wxyz'));
  if (typeof value === 'number') return Number.isFinite(value) ? '' : String(value);
  if (typeof value !== 'object' || value === null || depth > 6) return '';
  for (const [key, item] of Object.entries(value)) {
    const bad = nonFinite(item, depth + 1);
    if (bad) return `${key}: ${bad}`;
  }
  return '';
}

function coreHealthy(): boolean {
  const [x, y, z] = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2).rotate([1, 0, 0]);
  return Math.abs(x) < 1e-12 && Math.abs(y - 1) < 1e-12 && z === 0;
}

/** Every name read from an options or argument object in the public API, and values another library might leave there. */
const OPTION_NAMES = ['wasm', 'simd', 'text', 'textWasm', 'shortest', 'halfAngle', 'axis', 'angle', 'unit', 'frame', 'seed', 'level', 'mode', 'type', 'given', 'part', 'parsed'];
const POLLUTANTS: unknown[] = [false, true, 'deg', 'steps', 3, 0, 'multiply', [0, 0, 1], 'qp', new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0])];
type Attack = { kind: 'plain' } | { kind: 'polluted'; name: string; value: unknown } | { kind: 'redefined'; component: 'w' | 'x' | 'y' | 'z'; getter: boolean };
const attacks: fc.Arbitrary<Attack> = fc.oneof(
  { weight: 16, arbitrary: fc.constant({ kind: 'plain' as const }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('polluted' as const), name: fc.constantFrom(...OPTION_NAMES), value: fc.constantFrom(...POLLUTANTS) }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('redefined' as const), component: fc.constantFrom('w' as const, 'x' as const, 'y' as const, 'z' as const), getter: fc.boolean() }) },
);

/** What a call gave, as text to compare ('throws CODE' for a QuatError). */
function outcomeOf(call: (a: unknown[]) => unknown, args: unknown[]): string {
  try {
    const r = call(args);
    return `gives ${JSON.stringify(r instanceof Quaternion ? r.toArray('wxyz') : r, (_, v: unknown) => (typeof v === 'bigint' ? `${v}n` : v))}`;
  } catch (e) {
    return e instanceof QuatError ? `throws ${e.code}` : `throws ${String(e)}`;
  }
}

/** The arguments with each Quaternion replaced by a twin whose `component` is redefined (a value, or a getter). */
function redefined(args: unknown[], component: string, getter: boolean): unknown[] {
  return args.map((a) => {
    if (!Quaternion.made(a)) return a;
    const twin = Quaternion.fromWXYZ(...a.toArray('wxyz'));
    Object.defineProperty(twin, component, getter ? { get: () => NaN } : { value: 1e300 });
    return twin;
  });
}

/** Runs a call under an attack; throws if the attack changed what it gives. */
function attacked(attack: Attack, name: string, call: (a: unknown[]) => unknown, args: unknown[]): unknown {
  if (attack.kind === 'plain') return call(args);
  if (name.startsWith('new ') || name.startsWith('foreign ') || name.includes('Buffer') || name === 'randomSeed') return call(args);
  const clean = outcomeOf(call, args);
  // A call that gives another answer each time (a random seed) cannot be compared.
  if (outcomeOf(call, args) !== clean) return call(args);
  let under: string;
  if (attack.kind === 'polluted') {
    const proto = Object.prototype as Record<string, unknown>;
    proto[attack.name] = attack.value;
    try {
      under = outcomeOf(call, args);
    } finally {
      delete proto[attack.name];
    }
    if (under !== clean) throw new Error(`${name} changed with Object.prototype.${attack.name} = ${String(attack.value)}: ${clean} became ${under}`);
  } else {
    under = outcomeOf(call, redefined(args, attack.component, attack.getter));
    if (under !== clean) throw new Error(`${name} changed with a quaternion's ${attack.component} redefined: ${clean} became ${under}`);
  }
  return call(args);
}

// Memory past 2 GiB has a file of its own (fuzz-high.test.ts, a fresh instance): wasm memory
// never shrinks, and at that size V8 takes about 5 ms for each memory.grow(0) with which
// free() detaches a live view (0.6 µs at 16 MiB), so a whole run there spent half its time in
// free(). It takes a tenth of the calls.
export const HIGH_CALLS = Math.max(2_000, Math.round(CALLS / 10));

/** `calls` fuzzed calls (seed `seed`), with the live buffers above 2 GiB when `high`. */
export function fuzzRun(calls: number, seed: number, high: boolean): void {
  const outcomes = new Map<string, number>();
  const count = (key: string) => outcomes.set(key, (outcomes.get(key) ?? 0) + 1);
  // Two 1 GiB fillers (fresh pages, never written), so that the buffers made from here on
  // are placed above 2³¹.
  const fillers = high ? [new QuaternionBuffer(2 ** 30 / 16), new QuaternionBuffer(2 ** 30 / 16)] : [];
  const buffers = liveBuffers();
  if (high) expect(core().buffer_address(buffers[1].handle()) >>> 0, 'the live buffers are above 2 GiB').toBeGreaterThanOrEqual(2 ** 31);
  const exercises = EXERCISE_TYPES.flatMap((type) => [1, 2, 3].map((level) => quatlab.generateExercise(type, { seed: level * 7, level })));
  const hostile = hostileValues();
  const kind = kinds(hostile, buffers, [...exercises, ...hostile.filter((h) => typeof h === 'object')]);
  // Foreign receivers: one call in eleven, so that the API's own functions keep most of the calls.
  const target = fc.oneof({ weight: 10, arbitrary: fc.constantFrom(...targets) }, { weight: 1, arbitrary: fc.constantFrom(...foreignTargets) });
  const call = target.chain((target) => fc.tuple(fc.constant(target), argumentsFor(target[1], kind), attacks));
  fc.assert(
    fc.property(call, ([[name, , call], args, attack]) => {
      let result: unknown;
      try {
        result = attacked(attack, name, call, args);
      } catch (error) {
        if (!(error instanceof QuatError)) throw new Error(`${name} threw ${String(error)}`);
        if (!ERROR_CODES.includes(error.code)) throw new Error(`${name} threw the undocumented code ${error.code}`);
        if (error.code === 'CORE_RESET') throw new Error(`${name} crashed the core: ${error.message}`);
        count(error.code);
        if (!coreHealthy()) throw new Error(`after ${name}, the core no longer computes`);
        return;
      }
      const bad = nonFinite(result);
      if (bad) throw new Error(`${name} returned a non-finite number (${bad})`);
      if (!coreHealthy()) throw new Error(`after ${name}, the core no longer computes`);
      count('result');
    }),
    { numRuns: calls, seed },
  );
  for (const b of [...buffers, ...fillers]) b.free();
  const summary = [...outcomes].sort((a, b) => b[1] - a[1]).map(([k, n]) => `${k} ${n}`).join(', ');
  console.log(`fuzz${high ? ' (memory past 2 GiB)' : ''}: ${calls} calls (seed ${seed}) over ${targets.length} functions and ${foreignTargets.length} on foreign receivers: ${summary}`);
  expect([...outcomes.values()].reduce((a, b) => a + b, 0)).toBe(calls);
}
