// @ts-check
// Run by stack-overflow.test.ts in a plain Node process, against the built dist/: vitest's
// module wrappers (a getter call per imported name) would add frames of their own near the
// stack's end. Calls quatlab k = 1 … 3000 frames above the bottom of the JS stack, nearest
// first, in one descent (deep-stack.mjs, nearestFirst), and prints what came out, then
// whether everything works again at a normal depth.
import { core } from '../../dist/core/wasm.js';
import * as quatlab from '../../dist/index.js';
import { RETURNED, isStackOverflow, nearestFirst } from './deep-stack.mjs';

const { Quaternion, QuatError, QuaternionBuffer } = quatlab;
await quatlab.init();

/** What a call's outcome is named (read at a normal depth, after the descent). @param {unknown} kept */
function outcome(kept) {
  if (kept === RETURNED) return 'result';
  if (kept instanceof QuatError) return kept.code;
  if (isStackOverflow(kept)) return 'stack overflow';
  return `raw ${String(kept)}`;
}

const calls = {
  parseNumber: () => quatlab.parseNumber('1'),
  normalize: () => Quaternion.fromWXYZ(0, 0, 0, 0).normalize(),
  fromEuler: () => Quaternion.fromEuler([0, 0, 1]),
  traceSlerp: () => quatlab.traceSlerp(Quaternion.identity(), Quaternion.fromAxisAngle([1, 0, 0], 1), 0.5),
  checkAnswer: () => quatlab.checkAnswer(quatlab.generateExercise('multiply', { seed: 3 }), '1 + i'),
  // A genuine trap: wasm-bindgen's allocator aborts ('unreachable') on an impossible size.
  trap: () => /** @type {any} */ (core()).__wbindgen_malloc(2 ** 32 - 8, 8),
};

/** Whether each call of the list works at a normal depth ('ok', or what went wrong). */
function health() {
  /** @type {Record<string, string>} */
  const result = {};
  const check = (/** @type {string} */ name, /** @type {() => boolean} */ f) => {
    try {
      result[name] = f() ? 'ok' : 'wrong value';
    } catch (e) {
      result[name] = `${e instanceof QuatError ? e.code : 'raw'}: ${String(e)}`;
    }
  };
  check('parseNumber', () => quatlab.parseNumber('√2/2') === Math.SQRT1_2);
  check('normalize', () => Quaternion.fromWXYZ(0, 0, 0, 2).normalize().z === 1);
  check('fromEuler', () => Math.abs(Quaternion.fromEuler([0, 0, Math.PI / 2]).z - Math.SQRT1_2) < 1e-15);
  check('traceSlerp', () => quatlab.traceSlerp(Quaternion.identity(), Quaternion.fromAxisAngle([1, 0, 0], 1), 0.5).method === 'slerp');
  check('error message', () => {
    try {
      Quaternion.fromWXYZ(0, 0, 0, 0).inverse();
      return false;
    } catch (e) {
      return e instanceof QuatError && /zero/i.test(e.message);
    }
  });
  check('checkAnswer', () => quatlab.checkAnswer(quatlab.generateExercise('multiply', { seed: 3 }), '0').correct === false);
  return result;
}

const which = /** @type {keyof typeof calls} */ (process.argv[2]);
const buffer = new QuaternionBuffer(2);
buffer.array().set([0, 0, 0, 1, 0, 0, 1, 0]);
/** @type {unknown[]} what the call k frames above the end gave, at [k - 1] */
const kept = new Array(3000).fill(null);
nearestFirst(kept, calls[which]);
/** @type {Record<string, number>} */
const outcomes = {};
for (const o of kept.map((k) => (k === null ? 'not called' : outcome(k)))) outcomes[o] = (outcomes[o] ?? 0) + 1;
// The first call at a normal depth may settle a restart the stack cut short (and say so).
let firstCall;
try {
  firstCall = String(Quaternion.identity().norm());
} catch (e) {
  firstCall = e instanceof QuatError ? e.code : `raw: ${String(e)}`;
}
let bufferAfter;
try {
  bufferAfter = Array.from(buffer.array()).join(' ');
} catch (e) {
  bufferAfter = e instanceof QuatError ? e.code : `raw: ${String(e)}`;
}
console.log(JSON.stringify({ outcomes, firstCall, health: health(), bufferAfter }));
