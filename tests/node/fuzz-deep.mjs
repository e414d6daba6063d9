// @ts-check
// The fuzz suite's deep-stack attack (run by fuzz.test.ts in a plain Node process, against
// dist/: vitest's module wrappers catch a stack overflow in their own getters and would add
// errors of their own). Each call runs k frames above the bottom of the JS stack, k drawn
// from 0 … 3000, with arguments drawn from valid and hostile ones. What may come out: a
// result, a QuatError with a documented code (CORE_RESET included: an overflow inside a wasm
// call, such as the parser's recursion, leaves that instance's stack pointer lowered, and it
// is replaced), or the engine's stack overflow itself; and
// after each call, at a normal depth, the core computes a known rotation (the first call
// there may say CORE_RESET, settling a restart the stack cut short).
// Usage: node tests/node/fuzz-deep.mjs <calls> <seed>; prints { calls, outcomes, bad }.
import * as quatlab from '../../dist/index.js';
import { dive, isStackOverflow, stackDepth } from './deep-stack.mjs';

const { Quaternion, QuatError, QuaternionBuffer, Vector3Buffer, ERROR_CODES } = quatlab;
/** The API with its argument types off: the point is to pass what they refuse. */
const loose = /** @type {any} */ (quatlab);
const Q = /** @type {any} */ (Quaternion);
await quatlab.init();

const calls = Number(process.argv[2] ?? 1000);
let state = Number(process.argv[3] ?? 1) >>> 0;
const random = () => (state = (Math.imul(state, 1664525) + 1013904223) >>> 0) / 2 ** 32;
/** @template T @param {readonly T[]} list @returns {T} */
const pick = (list) => list[Math.floor(random() * list.length)];

const quaternions = () => [Quaternion.identity(), Quaternion.fromWXYZ(0.5, -0.5, 0.5, 0.5), Quaternion.fromAxisAngle([0, 0, 1], 2), Quaternion.fromWXYZ(0, 0, 0, 0)];
const hostile = [null, undefined, '', 'x', NaN, Infinity, -1, 2 ** 40, {}, [], Symbol('s'), 3n, Object.create(Quaternion.prototype), { w: 1, x: 0, y: 0, z: 0 }];
const texts = ['1', '√2/2', '1 + i', '(1, 2, 3)', '90°', '1 0 0 0', '[[1,0,0],[0,1,0],[0,0,1]]', 'nonsense', '('.repeat(500), '1'.repeat(3000)];
const exercise = quatlab.generateExercise('multiply', { seed: 3 });
const buffers = () => [new QuaternionBuffer(2), new QuaternionBuffer(2), new Vector3Buffer(2)];

/** Each target: a name and a thunk of drawn arguments. @type {[string, () => () => unknown][]} */
const targets = [
  ['fromWXYZ', () => { const a = [random(), pick([0, 1, NaN, 'x']), 0, 1]; return () => Q.fromWXYZ(...a); }],
  ['fromAxisAngle', () => { const axis = pick([[0, 0, 1], [0, 0, 0], 'z']); return () => Q.fromAxisAngle(axis, 1, pick(['rad', 'deg', 'grad'])); }],
  ['fromEuler', () => { const order = pick(['XYZ', 'ZYZ', 'nope']); return () => Q.fromEuler([1, 2, 3], order); }],
  ['method', () => {
    const q = pick(quaternions());
    const name = pick(['mul', 'add', 'normalize', 'inverse', 'rotate', 'toMatrix4', 'toEuler', 'angleTo', 'sameRotation', 'toString', 'norm']);
    const arg = pick([...quaternions(), ...hostile, [1, 0, 0]]);
    return () => /** @type {any} */ (q)[name](arg);
  }],
  ['slerp', () => { const [a, b] = [pick(quaternions()), pick([...quaternions(), ...hostile])]; return () => loose.slerp(a, b, random(), pick([undefined, { shortest: false }, null])); }],
  ['traceSlerp', () => { const [a, b] = [pick(quaternions()), pick(quaternions())]; return () => quatlab.traceSlerp(a, b, random()); }],
  ['deriveRotation', () => { const r = pick([...quaternions(), { axis: [0, 0, 1], angle: 1 }, ...hostile]); return () => quatlab.deriveRotation(r, [1, 0, 0]); }],
  ['deriveProduct', () => { const [a, b] = [pick(quaternions()), pick(quaternions())]; return () => quatlab.deriveProduct(a, b); }],
  ['stereographic', () => { const q = pick([...quaternions(), ...hostile]); return () => quatlab.stereographic(q); }],
  ['parse', () => { const t = pick(texts); const f = pick(['parseNumber', 'parseAngle', 'parseVector', 'parseQuaternion']); return () => /** @type {any} */ (quatlab)[f](t); }],
  ['parseMatrix', () => { const t = pick(texts); return () => quatlab.parseMatrix(t, 3); }],
  ['generateExercise', () => { const type = pick([...quatlab.EXERCISE_TYPES, 'nope']); return () => loose.generateExercise(type, { seed: 5 }); }],
  ['checkAnswer', () => { const t = pick(texts); return () => quatlab.checkAnswer(exercise, t); }],
  ['explain', () => { const code = pick(['full-angle', 'negated', 'nope']); return () => loose.explain(code, exercise); }],
  ['buffers', () => {
    const [a, b, v] = buffers();
    const f = pick(['multiply', 'rotate', 'view', 'free']);
    return () => {
      try {
        if (f === 'multiply') quatlab.multiplyBuffers(a, b, a);
        else if (f === 'rotate') quatlab.rotateBuffer(a, v, v);
        else if (f === 'view') a.array().fill(0.5);
        else a.free();
      } finally {
        for (const x of [a, b, v]) x.free();
      }
    };
  }],
];

function healthy() {
  for (let attempt = 0; attempt < 2; attempt++) {
    try {
      const [x, y, z] = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2).rotate([1, 0, 0]);
      return Math.abs(x) < 1e-12 && Math.abs(y - 1) < 1e-12 && z === 0 && quatlab.parseNumber('1') === 1;
    } catch (e) {
      if (!(e instanceof QuatError && e.code === 'CORE_RESET') || attempt > 0) return false;
    }
  }
  return false;
}

/** @type {Record<string, number>} */
const outcomes = {};
/** @type {string[]} */
const bad = [];
for (let i = 0; i < calls; i++) {
  const [name, draw] = pick(targets);
  let thunk;
  try {
    thunk = draw();
  } catch {
    continue; // a drawn quaternion or buffer could not be made: not a call
  }
  const k = Math.floor(random() * (random() < 0.8 ? 400 : 3001)); // mostly where the stack runs out
  let outcome;
  try {
    dive(0, stackDepth() - k, thunk);
    outcome = 'result';
  } catch (e) {
    if (e instanceof QuatError && ERROR_CODES.includes(e.code)) outcome = e.code;
    else if (isStackOverflow(e)) outcome = 'stack overflow';
    else outcome = `raw ${String(e)}`;
  }
  outcomes[outcome] = (outcomes[outcome] ?? 0) + 1;
  if (outcome.startsWith('raw')) bad.push(`${name} at k = ${k}: ${outcome}`);
  if (!healthy()) bad.push(`after ${name} at k = ${k}: the core no longer computes`);
  if (bad.length > 20) break;
}
console.log(JSON.stringify({ calls, outcomes, bad }));
