// @ts-check
// What the bytes of each .wasm are (issue 22: each module ≤ 40 KB gzipped):
//   node web/scripts/wasm-bytes.mjs [--top N]
// Builds the scalar core, the text module and the exercise module as run.mjs does (cargo, wasm-bindgen, wasm-opt
// -O3), but keeps the function names (wasm-bindgen --keep-debug, wasm-opt -g), then sorts
// every function body into a part by its name and prints, per part, its raw bytes and what
// it costs gzipped: gzip -9 of the whole code and data minus gzip -9 of it without that part
// (so a part's shared patterns count where they are; the parts do not sum exactly).
// wasm-opt inlines a function called once into its caller, so much of a module's own code
// is counted under the export that calls it (`exercise_check` holds the checker).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const TARGET = 'wasm32-unknown-unknown';
// The features run.mjs passes to wasm-opt for the scalar builds (rustc's defaults).
const WASM_OPT_FEATURES = ['--enable-bulk-memory', '--enable-bulk-memory-opt', '--enable-mutable-globals', '--enable-sign-ext',
  '--enable-nontrapping-float-to-int', '--enable-multivalue', '--enable-reference-types', '--enable-call-indirect-overlong'];
const MODULES = [
  { name: 'core (scalar)', features: [] },
  { name: 'text', features: ['--no-default-features', '--features', 'text-exports'] },
  { name: 'exercise', features: ['--no-default-features', '--features', 'exercise-exports'] },
];
/** First match wins: [part, pattern over the demangled name]. */
const PARTS = /** @type {[string, RegExp][]} */ ([
  ['exercises', /exercise/],
  ['parser', /quatlab::parse|^parse_|last_error_(reason|count)|parsed_list_len/],
  ['traces', /quatlab::trace|^derive_|^trace_|bindings::(object|traced)/],
  ['bulk buffers', /quatlab::(bulk|buffers)|_buffers?\b|^buffer_|squad_keys/],
  ['serde, tape', /serde|quatlab::tape/],
  ['allocator', /dlmalloc|size_classes|__rdl_|__rust_(alloc|dealloc|realloc)|raw_vec|alloc::alloc/],
  ['libm', /libm|compiler_builtins|^hypot$|^(sin|cos|tan|atan2?|acos|asin|exp|log|pow|fmod)f?$/],
  ['panic', /panic|unwrap_failed|expect_failed|slice_(start|end)_index|index_out_of_bounds|rust_begin_unwind/],
  ['core::fmt', /fmt|Formatter|format_inner|count_chars|write_char|write_str/],
  ['wasm-bindgen glue', /wasm_bindgen|__wbindgen|__wbg|externref_table|__externref/],
]);
const OTHER = 'math and bindings';

const topArg = process.argv.indexOf('--top');
const top = topArg > 0 ? Number(process.argv[topArg + 1]) : 12;

/** @param {string} cmd @param {string[]} args @param {Record<string, string>} [env] */
function run(cmd, args, env = {}) {
  const r = spawnSync(cmd, args, { cwd: ROOT, stdio: ['ignore', 'inherit', 'inherit'], env: { ...process.env, ...env } });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} failed`);
}

/**
 * The function bodies (with their names) and the data segments of a module.
 * @param {Buffer} buf
 */
function sections(buf) {
  let p = 8;
  const uleb = () => {
    let r = 0, shift = 0, b;
    do { b = buf[p++]; r += (b & 0x7f) * 2 ** shift; shift += 7; } while (b & 0x80);
    return r;
  };
  const skipLimits = () => { const flags = buf[p++]; uleb(); if (flags & 1) uleb(); };
  let imported = 0;
  /** @type {{ index: number, bytes: Buffer }[]} */
  const bodies = [];
  /** @type {Map<number, string>} */
  const names = new Map();
  /** @type {Buffer} */
  let data = Buffer.alloc(0);
  while (p < buf.length) {
    const id = buf[p++];
    const size = uleb();
    const end = p + size;
    if (id === 2) { // imports: count the functions, which come first in the index space
      for (let n = uleb(); n > 0; n--) {
        for (let k = 0; k < 2; k++) { const len = uleb(); p += len; }
        const kind = buf[p++];
        if (kind === 0) { uleb(); imported++; } else if (kind === 1) { p++; skipLimits(); } else if (kind === 2) skipLimits(); else p += 2;
      }
    } else if (id === 10) {
      for (let n = uleb(), i = 0; i < n; i++) { const len = uleb(); bodies.push({ index: imported + i, bytes: buf.subarray(p, p + len) }); p += len; }
    } else if (id === 11) {
      data = buf.subarray(p, end);
    } else if (id === 0) {
      const len = uleb();
      if (buf.subarray(p, p + len).toString() === 'name') {
        p += len;
        while (p < end) {
          const sub = buf[p++];
          const subSize = uleb();
          const subEnd = p + subSize;
          if (sub === 1) for (let n = uleb(); n > 0; n--) { const index = uleb(); const l = uleb(); names.set(index, buf.subarray(p, p + l).toString()); p += l; }
          p = subEnd;
        }
      }
    }
    p = end;
  }
  return { bodies: bodies.map((b) => ({ name: names.get(b.index) ?? `function ${b.index}`, bytes: b.bytes })), data };
}

/** @param {Buffer[]} parts */
const gz = (parts) => zlib.gzipSync(Buffer.concat(parts), { level: 9 }).length;
/** @param {string} name */
const partOf = (name) => PARTS.find(([, re]) => re.test(name))?.[0] ?? OTHER;
/** @param {number} n */
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'quatlab-wasm-bytes-'));
for (const m of MODULES) {
  const dir = path.join(tmp, m.name.split(' ')[0]);
  run('cargo', ['build', '-q', '--release', '--target', TARGET, '-p', 'quatlab', '--target-dir', 'target/wasm', ...m.features], { RUSTFLAGS: '' });
  run('wasm-bindgen', ['--target', 'web', '--keep-debug', '--out-dir', dir, '--out-name', 'm', `target/wasm/${TARGET}/release/quatlab.wasm`]);
  const named = path.join(dir, 'named.wasm');
  const shipped = path.join(dir, 'shipped.wasm');
  const wasmOpt = path.join(ROOT, 'node_modules/.bin/wasm-opt');
  run(wasmOpt, ['-O3', '-g', ...WASM_OPT_FEATURES, path.join(dir, 'm_bg.wasm'), '-o', named]);
  run(wasmOpt, ['-O3', ...WASM_OPT_FEATURES, path.join(dir, 'm_bg.wasm'), '-o', shipped]);
  const file = fs.readFileSync(shipped);
  const { bodies, data } = sections(fs.readFileSync(named));
  /** @type {Map<string, Buffer[]>} */
  const byPart = new Map();
  for (const b of bodies) byPart.set(partOf(b.name), [...(byPart.get(partOf(b.name)) ?? []), b.bytes]);
  byPart.set('data (strings, tables)', [data]);
  const all = [...byPart.values()].flat();
  const whole = gz(all);
  console.log(`\n${m.name}: ${kb(file.length)} raw, ${kb(gz([file]))} gzipped as shipped; code + data ${kb(whole)} gzipped`);
  console.log(`  ${'part'.padEnd(24)} ${'raw'.padStart(9)} ${'gzipped'.padStart(9)}`);
  const rows = [...byPart].map(([part, bufs]) => ({ part, raw: bufs.reduce((s, b) => s + b.length, 0), gzipped: whole - gz(all.filter((b) => !bufs.includes(b))) }));
  for (const r of rows.sort((a, b) => b.gzipped - a.gzipped)) console.log(`  ${r.part.padEnd(24)} ${kb(r.raw).padStart(9)} ${kb(r.gzipped).padStart(9)}`);
  console.log(`  largest functions (raw bytes):`);
  for (const b of [...bodies].sort((x, y) => y.bytes.length - x.bytes.length).slice(0, top)) {
    console.log(`  ${String(b.bytes.length).padStart(7)}  ${partOf(b.name).padEnd(18)} ${b.name.replace(/\[[0-9a-f]{16}\]/g, '').replace(/::h[0-9a-f]{16}$/, '').slice(0, 100)}`);
  }
}
fs.rmSync(tmp, { recursive: true, force: true });
