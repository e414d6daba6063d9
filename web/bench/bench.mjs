// @ts-check
// `npm run bench`: quatlab beside three.js and gl-matrix, in one run, on the built dist/.
// Each timing is the best of several rounds (noise only ever adds time), the same for every
// library; the ratios are what to read.
import { readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { mat4, quat, vec3 } from 'gl-matrix';
import binaryen from 'binaryen';
import * as THREE from 'three';
import * as quatlab from '../../dist/index.js';
import loadCoreGlue from '../../dist/generated/quatlab.js';

const { Quaternion, QuaternionBuffer, Vector3Buffer, Matrix4Buffer, multiplyBuffers, rotateBuffer, slerpBuffers, composeMatrixBuffer, normalizeBuffer, slerp, interpolateInto } = quatlab;
const simd = !process.argv.includes('--scalar');
await quatlab.init({ simd });

// Each library's best of ROUNDS runs; `--rounds N` for more on a busy machine.
const roundsAt = process.argv.indexOf('--rounds');
const ROUNDS = roundsAt > 0 ? Math.max(1, Number.parseInt(process.argv[roundsAt + 1], 10) || 9) : 9;
let sink = 0; // results feed this so no engine can skip the work

/**
 * Best ms of `ROUNDS` runs of f, after one warm-up run.
 * @param {() => unknown} f
 * @returns {number}
 */
function time(f) {
  return timeEach({ f }).f;
}

/**
 * Best ms of `ROUNDS` runs of each function, after one warm-up run each, the runs taken in
 * turn (one of each per round): on a machine shared with other work, a busy spell then
 * slows every library alike instead of the one that happened to be running.
 * @param {Record<string, () => unknown>} fs
 * @returns {Record<string, number>}
 */
function timeEach(fs) {
  const entries = Object.entries(fs);
  for (const [, f] of entries) f();
  /** @type {Record<string, number>} */
  const best = Object.fromEntries(entries.map(([name]) => [name, Infinity]));
  for (let r = 0; r < ROUNDS; r++) {
    for (const [name, f] of entries) {
      const t0 = performance.now();
      f();
      best[name] = Math.min(best[name], performance.now() - t0);
    }
  }
  return best;
}

/**
 * @param {number} seed
 * @returns {() => number} uniform in [0, 1)
 */
function rng(seed) {
  let s = seed >>> 0;
  return () => (s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32;
}

// ---- single operations, through each library's public API ----
const N = 1_000_000;
const rand = rng(1);
const K = 1024; // a pool of inputs, so the engine cannot constant-fold
const pool = Array.from({ length: K }, () => {
  const t = new THREE.Quaternion(rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5).normalize();
  return { t, q: Quaternion.fromXYZW(t.x, t.y, t.z, t.w), g: quat.fromValues(t.x, t.y, t.z, t.w), v: /** @type {[number, number, number]} */ ([rand(), rand(), rand()]) };
});

// The boundary floor of a single call: the core's raw export, called with plain numbers
// (here a THREE.Quaternion's fields) and its result read from the scratch area into a new
// object, as any API over the export must at least do (no argument or status checks, no
// crash guard, no private fields). What quatlab's public call adds is the difference.
const raw = await loadCoreGlue(); // the instance init() loaded (the glue keeps one)
// (a view made per run: the bulk buffers below grow the memory, which detaches older views)
const scratch = () => new Float64Array(raw.memory.buffer, raw.scratch_ptr() >>> 0, 4);

// The engine's floor of any call into wasm: the same arithmetic written by hand in a wasm
// module of its own, with no checks at all (q assumed unit in rotate), called as the raw
// export is. No API over wasm can be faster than this in the same engine; slerp has none
// (wasm has no sin or acos to write it with in a few lines).
const BARE_WAT = `(module (memory (export "memory") 1)
  (func (export "mul") (param $aw f64) (param $ax f64) (param $ay f64) (param $az f64) (param $bw f64) (param $bx f64) (param $by f64) (param $bz f64)
    (f64.store offset=0 (i32.const 0) (f64.sub (f64.sub (f64.sub (f64.mul (local.get $aw) (local.get $bw)) (f64.mul (local.get $ax) (local.get $bx))) (f64.mul (local.get $ay) (local.get $by))) (f64.mul (local.get $az) (local.get $bz))))
    (f64.store offset=8 (i32.const 0) (f64.sub (f64.add (f64.add (f64.mul (local.get $aw) (local.get $bx)) (f64.mul (local.get $ax) (local.get $bw))) (f64.mul (local.get $ay) (local.get $bz))) (f64.mul (local.get $az) (local.get $by))))
    (f64.store offset=16 (i32.const 0) (f64.add (f64.add (f64.sub (f64.mul (local.get $aw) (local.get $by)) (f64.mul (local.get $ax) (local.get $bz))) (f64.mul (local.get $ay) (local.get $bw))) (f64.mul (local.get $az) (local.get $bx))))
    (f64.store offset=24 (i32.const 0) (f64.add (f64.sub (f64.add (f64.mul (local.get $aw) (local.get $bz)) (f64.mul (local.get $ax) (local.get $by))) (f64.mul (local.get $ay) (local.get $bx))) (f64.mul (local.get $az) (local.get $bw)))))
  (func (export "rotate") (param $w f64) (param $x f64) (param $y f64) (param $z f64) (param $vx f64) (param $vy f64) (param $vz f64)
    (local $tx f64) (local $ty f64) (local $tz f64)
    ;; t = 2 (u × v); v' = v + w t + u × t
    (local.set $tx (f64.mul (f64.const 2) (f64.sub (f64.mul (local.get $y) (local.get $vz)) (f64.mul (local.get $z) (local.get $vy)))))
    (local.set $ty (f64.mul (f64.const 2) (f64.sub (f64.mul (local.get $z) (local.get $vx)) (f64.mul (local.get $x) (local.get $vz)))))
    (local.set $tz (f64.mul (f64.const 2) (f64.sub (f64.mul (local.get $x) (local.get $vy)) (f64.mul (local.get $y) (local.get $vx)))))
    (f64.store offset=0 (i32.const 0) (f64.add (f64.add (local.get $vx) (f64.mul (local.get $w) (local.get $tx))) (f64.sub (f64.mul (local.get $y) (local.get $tz)) (f64.mul (local.get $z) (local.get $ty)))))
    (f64.store offset=8 (i32.const 0) (f64.add (f64.add (local.get $vy) (f64.mul (local.get $w) (local.get $ty))) (f64.sub (f64.mul (local.get $z) (local.get $tx)) (f64.mul (local.get $x) (local.get $tz)))))
    (f64.store offset=16 (i32.const 0) (f64.add (f64.add (local.get $vz) (f64.mul (local.get $w) (local.get $tz))) (f64.sub (f64.mul (local.get $x) (local.get $ty)) (f64.mul (local.get $y) (local.get $tx)))))))`;
const bareModule = binaryen.parseText(BARE_WAT);
const bare = /** @type {{ memory: WebAssembly.Memory, mul: (...q: number[]) => void, rotate: (...qv: number[]) => void }} */ (
  /** @type {unknown} */ (new WebAssembly.Instance(new WebAssembly.Module(Uint8Array.from(bareModule.emitBinary()))).exports)
);
bareModule.dispose();
const bareOut = new Float64Array(bare.memory.buffer, 0, 4);
{
  // The floor must compute what the others do: checked once here against three.js.
  const [a, b] = [pool[0].t, pool[1].t];
  const near = (/** @type {ArrayLike<number>} */ x, /** @type {number[]} */ y) => y.every((v, i) => Math.abs(v - x[i]) < 1e-12);
  const m = new THREE.Quaternion().multiplyQuaternions(a, b);
  bare.mul(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z);
  if (!near(bareOut, [m.w, m.x, m.y, m.z])) throw new Error('bench: the bare wasm mul disagrees with three.js');
  const r = new THREE.Vector3(...pool[0].v).applyQuaternion(a);
  bare.rotate(a.w, a.x, a.y, a.z, ...pool[0].v);
  if (!near(bareOut, [r.x, r.y, r.z])) throw new Error('bench: the bare wasm rotate disagrees with three.js');
}
// Where the '(kept)' rows keep their results: one per pool entry, per library.
/** @type {number[][]} */
const kept = Array.from({ length: K }, () => [0, 0, 0]);
const keptOut = Array.from({ length: K }, () => [0, 0, 0]);
const keptRaw = Array.from({ length: K }, () => [0, 0, 0]);
const keptThree = Array.from({ length: K }, () => new THREE.Vector3());
const keptGl = Array.from({ length: K }, () => vec3.create());
/** @type {{ w: number, x: number, y: number, z: number }[]} */
const keptQ = Array.from({ length: K }, () => ({ w: 0, x: 0, y: 0, z: 0 }));
const keptOutQ = Array.from({ length: K }, () => ({ w: 0, x: 0, y: 0, z: 0 }));
const keptRawQ = Array.from({ length: K }, () => ({ w: 0, x: 0, y: 0, z: 0 }));
const keptThreeQ = Array.from({ length: K }, () => new THREE.Quaternion());
const keptGlQ = Array.from({ length: K }, () => quat.create());
const single = {
  mul: {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 1) & 1023].t; raw.q_mul(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z); sink += { w: out[0], x: out[1], y: out[2], z: out[3] }.w; } },
    'bare wasm': () => { const out = bareOut; for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 1) & 1023].t; bare.mul(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z); sink += { w: out[0], x: out[1], y: out[2], z: out[3] }.w; } },
    quatlab: () => { for (let i = 0; i < N; i++) sink += pool[i & 1023].q.mul(pool[(i + 1) & 1023].q).w; },
    'quatlab (out)': () => { const o = { w: 0, x: 0, y: 0, z: 0 }; for (let i = 0; i < N; i++) sink += pool[i & 1023].q.mul(pool[(i + 1) & 1023].q, o).w; },
    three: () => { const o = new THREE.Quaternion(); for (let i = 0; i < N; i++) sink += o.multiplyQuaternions(pool[i & 1023].t, pool[(i + 1) & 1023].t).w; },
    'gl-matrix': () => { const o = quat.create(); for (let i = 0; i < N; i++) sink += quat.multiply(o, pool[i & 1023].g, pool[(i + 1) & 1023].g)[3]; },
  },
  // As 'rotate (kept)' below: each product kept where the app holds its quaternions.
  'mul (kept)': {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 1) & 1023].t; raw.q_mul(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z); sink += (keptRawQ[i & 1023] = { w: out[0], x: out[1], y: out[2], z: out[3] }).w; } },
    'bare wasm': () => { const out = bareOut; for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 1) & 1023].t; bare.mul(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z); sink += (keptRawQ[i & 1023] = { w: out[0], x: out[1], y: out[2], z: out[3] }).w; } },
    quatlab: () => { for (let i = 0; i < N; i++) sink += (keptQ[i & 1023] = pool[i & 1023].q.mul(pool[(i + 1) & 1023].q)).w; },
    'quatlab (out)': () => { for (let i = 0; i < N; i++) sink += pool[i & 1023].q.mul(pool[(i + 1) & 1023].q, keptOutQ[i & 1023]).w; },
    three: () => { for (let i = 0; i < N; i++) sink += keptThreeQ[i & 1023].multiplyQuaternions(pool[i & 1023].t, pool[(i + 1) & 1023].t).w; },
    'gl-matrix': () => { for (let i = 0; i < N; i++) sink += quat.multiply(keptGlQ[i & 1023], pool[i & 1023].g, pool[(i + 1) & 1023].g)[3]; },
  },
  rotate: {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const { t, v } = pool[i & 1023]; raw.q_rotate(t.w, t.x, t.y, t.z, v[0], v[1], v[2]); sink += [out[0], out[1], out[2]][0]; } },
    'bare wasm': () => { const out = bareOut; for (let i = 0; i < N; i++) { const { t, v } = pool[i & 1023]; bare.rotate(t.w, t.x, t.y, t.z, v[0], v[1], v[2]); sink += [out[0], out[1], out[2]][0]; } },
    quatlab: () => { for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += p.q.rotate(p.v)[0]; } },
    // rotate's `out`: written into an array the caller keeps, as three.js and gl-matrix do.
    'quatlab (out)': () => { const o = [0, 0, 0]; for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += p.q.rotate(p.v, o)[0]; } },
    three: () => { const o = new THREE.Vector3(); for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += o.fromArray(p.v).applyQuaternion(p.t).x; } },
    'gl-matrix': () => { const o = vec3.create(); for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += vec3.transformQuat(o, p.v, p.g)[0]; } },
  },
  // The same call with each result kept (stored where the app holds its vectors), as an app
  // does: a new array is then made for real (in the row above, V8 may drop it, as only [0] is read).
  'rotate (kept)': {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const { t, v } = pool[i & 1023]; raw.q_rotate(t.w, t.x, t.y, t.z, v[0], v[1], v[2]); sink += (keptRaw[i & 1023] = [out[0], out[1], out[2]])[0]; } },
    'bare wasm': () => { const out = bareOut; for (let i = 0; i < N; i++) { const { t, v } = pool[i & 1023]; bare.rotate(t.w, t.x, t.y, t.z, v[0], v[1], v[2]); sink += (keptRaw[i & 1023] = [out[0], out[1], out[2]])[0]; } },
    quatlab: () => { for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += (kept[i & 1023] = p.q.rotate(p.v))[0]; } },
    'quatlab (out)': () => { for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += p.q.rotate(p.v, keptOut[i & 1023])[0]; } },
    three: () => { for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += keptThree[i & 1023].fromArray(p.v).applyQuaternion(p.t).x; } },
    'gl-matrix': () => { for (let i = 0; i < N; i++) { const p = pool[i & 1023]; sink += vec3.transformQuat(keptGl[i & 1023], p.v, p.g)[0]; } },
  },
  slerp: {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 7) & 1023].t; raw.q_slerp(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, 0.3, 1); sink += { w: out[0], x: out[1], y: out[2], z: out[3] }.w; } },
    quatlab: () => { for (let i = 0; i < N; i++) sink += slerp(pool[i & 1023].q, pool[(i + 7) & 1023].q, 0.3).w; },
    'quatlab (out)': () => { const o = { w: 0, x: 0, y: 0, z: 0 }; for (let i = 0; i < N; i++) sink += interpolateInto(o, 'slerp', pool[i & 1023].q, pool[(i + 7) & 1023].q, 0.3).w; },
    three: () => { const o = new THREE.Quaternion(); for (let i = 0; i < N; i++) sink += o.slerpQuaternions(pool[i & 1023].t, pool[(i + 7) & 1023].t, 0.3).w; },
    'gl-matrix': () => { const o = quat.create(); for (let i = 0; i < N; i++) sink += quat.slerp(o, pool[i & 1023].g, pool[(i + 7) & 1023].g, 0.3)[3]; },
  },
  'slerp (kept)': {
    'raw export': () => { const out = scratch(); for (let i = 0; i < N; i++) { const a = pool[i & 1023].t, b = pool[(i + 7) & 1023].t; raw.q_slerp(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, 0.3, 1); sink += (keptRawQ[i & 1023] = { w: out[0], x: out[1], y: out[2], z: out[3] }).w; } },
    quatlab: () => { for (let i = 0; i < N; i++) sink += (keptQ[i & 1023] = slerp(pool[i & 1023].q, pool[(i + 7) & 1023].q, 0.3)).w; },
    'quatlab (out)': () => { for (let i = 0; i < N; i++) sink += interpolateInto(keptOutQ[i & 1023], 'slerp', pool[i & 1023].q, pool[(i + 7) & 1023].q, 0.3).w; },
    three: () => { for (let i = 0; i < N; i++) sink += keptThreeQ[i & 1023].slerpQuaternions(pool[i & 1023].t, pool[(i + 7) & 1023].t, 0.3).w; },
    'gl-matrix': () => { for (let i = 0; i < N; i++) sink += quat.slerp(keptGlQ[i & 1023], pool[i & 1023].g, pool[(i + 7) & 1023].g, 0.3)[3]; },
  },
};

// ---- bulk: 1M elements, quatlab's WASM-resident buffers vs JS loops over Float32Arrays ----
const M = 1_000_000;
const qa = new QuaternionBuffer(M), qb = new QuaternionBuffer(M), qo = new QuaternionBuffer(M);
const va = new Vector3Buffer(M), vo = new Vector3Buffer(M);
const vs = new Vector3Buffer(M), mo = new Matrix4Buffer(M);
{
  const r = rng(2), t = new THREE.Quaternion();
  for (const buffer of [qa, qb]) {
    const a = buffer.array();
    for (let i = 0; i < M; i++) t.set(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5).normalize().toArray(a, i * 4);
  }
  const v = va.array();
  for (let i = 0; i < v.length; i++) v[i] = r() * 2 - 1;
  const sc = vs.array();
  for (let i = 0; i < sc.length; i++) sc[i] = 0.5 + r();
}
// Plain Float32Array copies for the JS peers (same data).
const A = qa.array().slice(), B = qb.array().slice(), O = new Float32Array(M * 4);
const V = va.array().slice(), VO = new Float32Array(M * 3);
const S = vs.array().slice(), MO = new Float32Array(M * 16);

// @types/three types the flat helpers' arrays as number[]; three.js only indexes them, so
// the Float32Arrays above are what they get.
/** @typedef {Float32Array | number[]} Flat */
/**
 * @type {{
 *   multiplyQuaternionsFlat(dst: Flat, dstOffset: number, src0: Flat, srcOffset: number, src1: Flat, srcOffset1: number): Flat,
 *   slerpFlat(dst: Flat, dstOffset: number, src0: Flat, srcOffset: number, src1: Flat, srcOffset1: number, t: number): void,
 * }}
 */
const FlatQuaternion = THREE.Quaternion;

const bulk = {
  'multiply 1M': {
    quatlab: () => multiplyBuffers(qa, qb, qo),
    three: () => { for (let i = 0; i < M; i++) FlatQuaternion.multiplyQuaternionsFlat(O, i * 4, A, i * 4, B, i * 4); },
    'gl-matrix': () => {
      const a = quat.create(), b = quat.create(), o = quat.create();
      for (let i = 0, j = 0; i < M; i++, j += 4) {
        a[0] = A[j]; a[1] = A[j + 1]; a[2] = A[j + 2]; a[3] = A[j + 3];
        b[0] = B[j]; b[1] = B[j + 1]; b[2] = B[j + 2]; b[3] = B[j + 3];
        quat.multiply(o, a, b);
        O[j] = o[0]; O[j + 1] = o[1]; O[j + 2] = o[2]; O[j + 3] = o[3];
      }
    },
  },
  'rotate 1M': {
    quatlab: () => rotateBuffer(qa, va, vo),
    three: () => {
      const q = new THREE.Quaternion(), v = new THREE.Vector3();
      for (let i = 0; i < M; i++) v.fromArray(V, i * 3).applyQuaternion(q.fromArray(A, i * 4)).toArray(VO, i * 3);
    },
    'gl-matrix': () => {
      const q = quat.create(), v = vec3.create(), o = vec3.create();
      for (let i = 0; i < M; i++) {
        const j = i * 4, k = i * 3;
        q[0] = A[j]; q[1] = A[j + 1]; q[2] = A[j + 2]; q[3] = A[j + 3];
        v[0] = V[k]; v[1] = V[k + 1]; v[2] = V[k + 2];
        vec3.transformQuat(o, v, q);
        VO[k] = o[0]; VO[k + 1] = o[1]; VO[k + 2] = o[2];
      }
    },
  },
  'compose 1M': {
    quatlab: () => composeMatrixBuffer(va, qa, vs, mo),
    three: () => {
      const p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3(), m = new THREE.Matrix4();
      for (let i = 0; i < M; i++) m.compose(p.fromArray(V, i * 3), q.fromArray(A, i * 4), s.fromArray(S, i * 3)).toArray(MO, i * 16);
    },
    'gl-matrix': () => {
      const q = quat.create(), p = vec3.create(), s = vec3.create(), m = new Float32Array(16);
      for (let i = 0; i < M; i++) {
        const j = i * 4, k = i * 3;
        q[0] = A[j]; q[1] = A[j + 1]; q[2] = A[j + 2]; q[3] = A[j + 3];
        p[0] = V[k]; p[1] = V[k + 1]; p[2] = V[k + 2];
        s[0] = S[k]; s[1] = S[k + 1]; s[2] = S[k + 2];
        mat4.fromRotationTranslationScale(m, q, p, s);
        MO.set(m, i * 16);
      }
    },
  },
  'normalize 1M': {
    quatlab: () => normalizeBuffer(qa, qo),
    three: () => { const q = new THREE.Quaternion(); for (let i = 0; i < M; i++) q.fromArray(A, i * 4).normalize().toArray(O, i * 4); },
    'gl-matrix': () => {
      const q = quat.create();
      for (let i = 0, j = 0; i < M; i++, j += 4) {
        q[0] = A[j]; q[1] = A[j + 1]; q[2] = A[j + 2]; q[3] = A[j + 3];
        quat.normalize(q, q);
        O[j] = q[0]; O[j + 1] = q[1]; O[j + 2] = q[2]; O[j + 3] = q[3];
      }
    },
  },
  'slerp 1M': {
    quatlab: () => slerpBuffers(qa, qb, 0.3, qo),
    three: () => { for (let i = 0; i < M; i++) FlatQuaternion.slerpFlat(O, i * 4, A, i * 4, B, i * 4, 0.3); },
    'gl-matrix': () => {
      const a = quat.create(), b = quat.create(), o = quat.create();
      for (let i = 0, j = 0; i < M; i++, j += 4) {
        a[0] = A[j]; a[1] = A[j + 1]; a[2] = A[j + 2]; a[3] = A[j + 3];
        b[0] = B[j]; b[1] = B[j + 1]; b[2] = B[j + 2]; b[3] = B[j + 3];
        quat.slerp(o, a, b, 0.3);
        O[j] = o[0]; O[j + 1] = o[1]; O[j + 2] = o[2]; O[j + 3] = o[3];
      }
    },
  },
};

// The floor of a bulk row: one Float32Array copy of the same bytes (it reads half of them
// and writes the other half, as the kernel reads its inputs and writes its output), timed in
// turn with the libraries. It varies from run to run (13.6 to 29 GB/s seen here), so each
// row has its own. A kernel at its floor is memory-bound.
/** @type {Record<string, number>} MB moved (read + written) per 1M elements */
const MOVED = { 'multiply 1M': 48, 'rotate 1M': 40, 'compose 1M': 104, 'normalize 1M': 32, 'slerp 1M': 48 };

/** @type {Record<string, string>[]} */
const rows = [];
/**
 * Times every library on every operation of `group` and adds a row per operation (a bulk
 * row with its floor and quatlab's ratio to it).
 * @param {Record<string, Record<string, () => unknown>>} group operation → library → run
 * @param {boolean} perOp report ns per call (of N) rather than ms per run
 * @param {string} unit
 */
function run(group, perOp, unit) {
  for (const [name, impls] of Object.entries(group)) {
    const half = perOp ? 0 : (MOVED[name] * M) / 8; // floats: half of the bytes, 4 bytes each
    const [from, to] = [new Float32Array(half).fill(1), new Float32Array(half)];
    const { floorCopy, ...ms } = timeEach(perOp ? impls : { ...impls, floorCopy: () => to.set(from) });
    const floorMs = perOp ? undefined : floorCopy;
    /** @param {string} lib */
    const fmt = (lib) => (perOp ? `${((ms[lib] * 1e6) / N).toFixed(1)} ns` : `${ms[lib].toFixed(2)} ms`);
    rows.push({
      operation: name,
      unit,
      quatlab: fmt('quatlab'),
      'raw export': perOp ? fmt('raw export') : '',
      'bare wasm': ms['bare wasm'] === undefined ? '' : fmt('bare wasm'),
      'quatlab (out)': ms['quatlab (out)'] === undefined ? '' : fmt('quatlab (out)'),
      three: fmt('three'),
      'gl-matrix': fmt('gl-matrix'),
      'quatlab/three': (ms.quatlab / ms.three).toFixed(2),
      'quatlab/gl-matrix': (ms.quatlab / ms['gl-matrix']).toFixed(2),
      'quatlab (out)/three': ms['quatlab (out)'] === undefined ? '' : (ms['quatlab (out)'] / ms.three).toFixed(2),
      'raw export/three': ms['raw export'] === undefined ? '' : (ms['raw export'] / ms.three).toFixed(2),
      'bare wasm/three': ms['bare wasm'] === undefined ? '' : (ms['bare wasm'] / ms.three).toFixed(2),
      floor: floorMs === undefined ? '' : `${floorMs.toFixed(2)} ms`,
      'quatlab/floor': floorMs === undefined ? '' : (ms.quatlab / floorMs).toFixed(2),
    });
  }
}
console.log(`quatlab bench: Node ${process.version}, ${simd ? 'SIMD' : 'scalar'} wasm build, best of ${ROUNDS} rounds`);
// Bulk first: the millions of small objects the single-call loops allocate slow every
// library's later loops (the GC has more to do), which would blur the bulk ratios.
run(bulk, false, 'per 1M');
run(single, true, 'per call');
console.table(rows);
console.log(
  'Ratios < 1 mean quatlab is faster. Targets: single calls ≤ 1.5 of three.js; bulk ≤ 1.2 of the floor ' +
    '(one typed-array copy of the same bytes: ' + Object.entries(MOVED).map(([op, mb]) => `${op.replace(' 1M', '')} ${mb} MB`).join(', ') +
    ' per 1M), compose ≤ 0.25 of three.js. bare wasm/three: the engine\'s own floor of a call into wasm (see BARE_WAT).',
);
if (process.argv.includes('--json')) console.log(`bench-json ${JSON.stringify(rows)}`);

// ---- exercises: generateExercise + checkAnswer of a wrong answer (so that every mistake is
// recomputed and compared), per call, over the three levels ----
{
  const E = 300;
  /**
   * @param {quatlab.ExercisePart} part
   * @param {number[]} v
   */
  const written = (part, v) => {
    switch (part.answer) {
      case 'quaternion': return `${v[0]} + ${v[1]}i + ${v[2]}j + ${v[3]}k`;
      case 'number': return String(v[0]);
      case 'angle': return `${v[0]} rad`;
      case 'matrix': return [0, 1, 2].map((r) => v.slice(3 * r, 3 * r + 3).join(' ')).join('; ');
      default: return `(${v.join(', ')})`;
    }
  };
  const exerciseRows = quatlab.EXERCISE_TYPES.map((type) => {
    const ms = time(() => {
      for (let i = 0; i < E; i++) {
        const ex = quatlab.generateExercise(type, { seed: i, level: 1 + (i % 3) });
        sink += quatlab.checkAnswer(ex, ex.parts.map((p) => written(p, p.solution.map((x) => x + 0.5)))).score;
      }
    });
    return { exercise: type, 'generateExercise + checkAnswer': `${((ms * 1000) / E).toFixed(1)} µs` };
  });
  console.table(exerciseRows);
  console.log('Target: generateExercise + checkAnswer under 1 ms (1000 µs) per call.');
}

const sizes = [];
const generated = new URL('../../dist/generated/', import.meta.url);
for (const file of readdirSync(generated).filter((f) => f.endsWith('.wasm') || f.endsWith('.js'))) {
  const bytes = readFileSync(new URL(file, generated));
  sizes.push({ file: `dist/generated/${file}`, bytes: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length });
}
console.table(sizes);
for (const b of [qa, qb, qo, va, vo, vs, mo]) b.free();
if (Number.isNaN(sink)) console.log('(sink)');
