#!/usr/bin/env node
// @ts-check
// quatlab's one orchestrator:  node web/scripts/run.mjs <setup|build|test|start|bench|fuzz> [args]
//
// Plain Node with no dependencies, because `setup` is what runs `npm install`.
// Extra arguments go to the last tool of the command (vitest for `test`, vite for `start`).

import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { chromiumPath } from './chromium.mjs';
import { FIREFOX_HINT, firefoxPath } from './firefox.mjs';
import { WEBKIT_HINT, webkitInstalled } from './webkit.mjs';
import { buildWheel, systemPython } from './python-env.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const GENERATED = 'web/src/generated';
const WASM_TARGET = 'wasm32-unknown-unknown';
const SITE = 'web/site';
const isWindows = process.platform === 'win32';

// The wasm builds. Three modules (crate/src/bindings/mod.rs): the core (math, traces, bulk
// buffers), in a scalar and a SIMD build sharing one JS glue (checked identical below); the
// text module (reading typed text, exercise answers included) and the exercise module
// (generating exercises, checking answers the text module read), scalar only: they have no
// loops SIMD helps. One target dir for all four: cargo keeps the dependencies built with each
// RUSTFLAGS apart (their hash includes the flags), so the SIMD build compiles only the crates
// for the wasm target again, not the host's proc-macros (syn and the rest) a second dir
// built from scratch (~11 s here). Each build overwrites quatlab.wasm, which wasm-bindgen
// reads before the next build starts.
const WASM_DIR = 'target/wasm';
/** @typedef {{ name: string, glue: string, targetDir: string, rustflags: string, features: string[], out: string, opt: string[] }} Variant */
/** @type {Variant[]} */
const VARIANTS = [
  // opt: wasm-opt's passes. --converge (-O3 again until nothing changes) makes the core and
  // the text module ~100 bytes smaller gzipped, and the exercise module ~100 bigger.
  { name: 'scalar', glue: 'quatlab', targetDir: WASM_DIR, rustflags: '', features: [], out: 'quatlab_bg.wasm', opt: ['-O3', '--converge'] },
  { name: 'simd', glue: 'quatlab', targetDir: WASM_DIR, rustflags: '-C target-feature=+simd128', features: [], out: 'quatlab_simd_bg.wasm', opt: ['-O3', '--converge'] },
  { name: 'text', glue: 'quatlab_text', targetDir: WASM_DIR, rustflags: '', features: ['--no-default-features', '--features', 'text-exports'], out: 'quatlab_text_bg.wasm', opt: ['-O3', '--converge'] },
  { name: 'exercise', glue: 'quatlab_exercise', targetDir: WASM_DIR, rustflags: '', features: ['--no-default-features', '--features', 'exercise-exports'], out: 'quatlab_exercise_bg.wasm', opt: ['-O3'] },
];
const GLUES = [...new Set(VARIANTS.map((v) => v.glue))];

// How the pinned wasm-bindgen CLI is installed (.ci/run does the same). Only the
// `wasm-bindgen` binary, without TLS (its default feature builds rustls and ring, for the
// test runner's downloads, which quatlab does not use), unoptimized: it turns quatlab's
// .wasm into glue in 0.5 s instead of 0.1 s, and compiles with a quarter of the CPU time
// (1.4 min instead of 5.3 here). No --locked: a locked dependency of the CLI (webpki-roots) is not served by every
// registry mirror.
/** @param {string} version */
const WASM_BINDGEN_INSTALL = (version) => ['install', 'wasm-bindgen-cli', '--version', version, '--no-default-features', '--bin', 'wasm-bindgen'];
/** @type {EnvChanges} */
const WASM_BINDGEN_INSTALL_ENV = { CARGO_PROFILE_RELEASE_OPT_LEVEL: '0', CARGO_PROFILE_RELEASE_CODEGEN_UNITS: '16', CARGO_PROFILE_RELEASE_LTO: 'false', CARGO_PROFILE_RELEASE_DEBUG: '0' };

// rustc target_feature name -> binaryen flag. wasm-opt must be told every feature the input
// uses or it rejects the module; we ask rustc which ones it enables instead of guessing.
/** @type {Record<string, string>} */
const BINARYEN_FLAGS = {
  'bulk-memory': '--enable-bulk-memory',
  'bulk-memory-opt': '--enable-bulk-memory-opt',
  'call-indirect-overlong': '--enable-call-indirect-overlong',
  'multivalue': '--enable-multivalue',
  'mutable-globals': '--enable-mutable-globals',
  'nontrapping-fptoint': '--enable-nontrapping-float-to-int',
  'reference-types': '--enable-reference-types',
  'sign-ext': '--enable-sign-ext',
  'simd128': '--enable-simd',
  'relaxed-simd': '--enable-relaxed-simd',
  'exception-handling': '--enable-exception-handling',
  'tail-call': '--enable-tail-call',
  'extended-const': '--enable-extended-const',
};

// ---------------------------------------------------------------------------------------
// Small helpers

class Stop extends Error {} // a clear, expected failure: print the message, no stack trace

// Typed on the const, so that the checker knows code after a stop() call does not run.
/** @type {(msg: string) => never} */
const stop = (msg) => { throw new Stop(msg); };
/** @param {string} p relative to ROOT */
const abs = (p) => path.resolve(ROOT, p);
/** @param {string} p relative to ROOT */
const exists = (p) => fs.existsSync(abs(p));
const began = Date.now();
/**
 * A step's heading, with the minutes and seconds since the command began (the log says where the time went).
 * @param {string} msg
 */
const step = (msg) => {
  const t = Math.round((Date.now() - began) / 1000);
  console.log(`\n==> [${Math.floor(t / 60)}:${String(t % 60).padStart(2, '0')}] ${msg}`);
};
/** @param {string} msg */
const info = (msg) => console.log(`    ${msg}`);

// Put ~/.cargo/bin on PATH: a fresh rustup install or `cargo install` lands there, and
// non-login shells (CI, IDE tasks) often lack it.
const cargoBin = path.join(process.env.CARGO_HOME ?? path.join(os.homedir(), '.cargo'), 'bin');
if (fs.existsSync(cargoBin) && !(process.env.PATH ?? '').split(path.delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${path.delimiter}${process.env.PATH ?? ''}`;
}

/** @typedef {Record<string, string | undefined>} EnvChanges */

/**
 * process.env with `extra` applied; an `undefined` value removes the variable.
 * @param {EnvChanges} [extra]
 */
function withEnv(extra = {}) {
  const env = { ...process.env, ...extra };
  for (const [k, v] of Object.entries(env)) if (v === undefined) delete env[k];
  return env;
}

/**
 * Runs a command with inherited stdio; stops on a non-zero exit unless `allowFail`.
 * @param {string} cmd
 * @param {string[]} [args]
 * @param {{ env?: EnvChanges, allowFail?: boolean, hint?: string }} [options] hint: how to install a missing cmd
 * @returns {boolean} whether it exited 0
 */
function run(cmd, args = [], { env, allowFail = false, hint } = {}) {
  console.log(`    $ ${[cmd, ...args].join(' ')}`);
  const r = spawnSync(cmd, args, {
    cwd: ROOT,
    stdio: 'inherit',
    env: withEnv(env),
    shell: isWindows, // .cmd shims (npm, npx, node_modules/.bin/*) need a shell on Windows
  });
  if (/** @type {NodeJS.ErrnoException | undefined} */ (r.error)?.code === 'ENOENT') stop(`${cmd} not found.${hint ? ' ' + hint : ''}`);
  if (r.error) throw r.error;
  if (r.status !== 0 && !allowFail) stop(`\`${[path.basename(cmd), ...args].join(' ')}\` failed (exit ${r.status ?? r.signal}).`);
  return r.status === 0;
}

/**
 * {@link run} without waiting: resolves when the command exits 0, rejects with the same stop otherwise.
 * @param {string} cmd
 * @param {string[]} args
 * @returns {Promise<void>}
 */
function runAsync(cmd, args) {
  console.log(`    $ ${[cmd, ...args].join(' ')}`);
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { cwd: ROOT, stdio: 'inherit', env: withEnv(), shell: isWindows });
    child.on('error', reject);
    child.on('exit', (code, signal) => (code === 0 ? resolve() : reject(new Stop(`\`${[path.basename(cmd), ...args].join(' ')}\` failed (exit ${code ?? signal}).`))));
  });
}

/**
 * Runs a command quietly and returns its trimmed stdout, or null if it is missing or fails.
 * @param {string} cmd
 * @param {string[]} [args]
 * @param {EnvChanges} [env]
 * @returns {string | null}
 */
function capture(cmd, args = [], env) {
  const r = spawnSync(cmd, args, { cwd: ROOT, encoding: 'utf8', env: withEnv(env), shell: isWindows });
  return r.status === 0 ? r.stdout.trim() : null;
}

/**
 * A tool installed by npm into node_modules/.bin.
 * @param {string} name
 */
function npmBin(name) {
  const p = abs(`node_modules/.bin/${name}${isWindows ? '.cmd' : ''}`);
  if (!fs.existsSync(p)) stop(`${name} is not in node_modules/.bin: run \`node web/scripts/run.mjs setup\` (npm install).`);
  return p;
}

/** @param {string} p relative to ROOT */
const mtime = (p) => fs.statSync(abs(p)).mtimeMs;

/**
 * Every file below `dir` (relative to ROOT).
 * @param {string} dir
 * @returns {string[]}
 */
function filesUnder(dir) {
  if (!exists(dir)) return [];
  return fs.readdirSync(abs(dir), { recursive: true, withFileTypes: true })
    .filter((d) => d.isFile())
    .map((d) => path.relative(ROOT, path.join(d.parentPath ?? d.path, d.name)));
}

/** @param {number} n */
function formatBytes(n) {
  return n < 1024 ? `${n} B` : `${(n / 1024).toFixed(1)} KiB`;
}

// ---------------------------------------------------------------------------------------
// Prerequisites

function checkNode() {
  const major = Number(process.versions.node.split('.')[0]);
  if (major < 20) stop(`Node ${process.versions.node} is too old: quatlab needs Node >= 20 (https://nodejs.org).`);
}

function checkRust() {
  const hint = 'Install Rust via https://rustup.rs (it provides rustup and cargo).';
  if (capture('rustup', ['--version']) === null) stop(`rustup not found. ${hint}`);
  if (capture('cargo', ['--version']) === null) stop(`cargo not found. ${hint}`);
}

/** The CLI must match the `wasm-bindgen` crate exactly, so read the version from Cargo.lock. */
function wasmBindgenVersion() {
  if (!exists('Cargo.lock')) stop('Cargo.lock is missing: it pins the wasm-bindgen version (restore it from git).');
  const lock = fs.readFileSync(abs('Cargo.lock'), 'utf8');
  const m = lock.match(/\[\[package\]\]\s*name = "wasm-bindgen"\s*version = "([^"]+)"/);
  if (!m) stop('Cargo.lock has no `wasm-bindgen` package: is it a dependency of crate/Cargo.toml?');
  return m[1];
}

/** The installed Chromium the browser tests use (web/scripts/chromium.mjs), or a clear stop. */
function needChromium() {
  try {
    return chromiumPath();
  } catch (e) {
    return stop(/** @type {Error} chromiumPath throws only Errors */ (e).message);
  }
}

// ---------------------------------------------------------------------------------------
// Commands

function setup() {
  step('setup: checking prerequisites');
  checkNode();
  info(`node ${process.versions.node}`);

  // npm: install when node_modules is missing or older than the lockfile / package.json.
  // npm keeps node_modules/.package-lock.json; we touch it after a successful install.
  const marker = 'node_modules/.package-lock.json';
  const manifests = ['package.json', 'package-lock.json'].filter(exists);
  const stale = !exists(marker) || manifests.some((f) => mtime(f) > mtime(marker));
  if (stale) {
    step('setup: npm install');
    run('npm', ['install', '--no-audit', '--no-fund'], { hint: 'npm comes with Node: https://nodejs.org' });
    if (exists(marker)) { const now = new Date(); fs.utimesSync(abs(marker), now, now); }
  } else {
    info('node_modules up to date');
  }

  checkRust();
  const targets = capture('rustup', ['target', 'list', '--installed']) ?? '';
  if (!targets.split('\n').includes(WASM_TARGET)) {
    step(`setup: adding Rust target ${WASM_TARGET}`);
    run('rustup', ['target', 'add', WASM_TARGET]);
  } else {
    info(`rust target ${WASM_TARGET} installed`);
  }

  const want = wasmBindgenVersion();
  const have = capture('wasm-bindgen', ['--version'])?.split(/\s+/)[1] ?? null;
  if (have !== want) {
    step(`setup: installing wasm-bindgen-cli ${want} (found ${have ?? 'none'}; takes a few minutes on 2 cores)`);
    run('cargo', WASM_BINDGEN_INSTALL(want), { env: WASM_BINDGEN_INSTALL_ENV });
    const now = capture('wasm-bindgen', ['--version']);
    if (now?.split(/\s+/)[1] !== want) {
      stop(`wasm-bindgen on PATH reports "${now}", want ${want}: is ${cargoBin} first on PATH?`);
    }
  } else {
    info(`wasm-bindgen ${have} matches Cargo.lock`);
  }
}

/** Cargo -> wasm-bindgen -> wasm-opt, for every variant, into web/src/generated/. */
/**
 * The exercise type names, answer kinds, mistake and remark codes and the parse errors'
 * reasons as TypeScript unions and lists, generated from the Rust tables (`cargo run --example exercise_tables`) so that the
 * two languages cannot drift: web/src/generated/exercise-codes.{js,d.ts}, which
 * web/src/core/exercise-types.ts and web/src/core/errors.ts import. A native build of the crate, shared with `cargo test`.
 */
function writeExerciseCodes() {
  const outputs = ['js', 'd.ts'].map((ext) => `${GENERATED}/exercise-codes.${ext}`);
  const inputs = [...filesUnder('crate/src'), ...filesUnder('crate/examples'), 'web/scripts/run.mjs'];
  if (outputs.every(exists) && Math.min(...outputs.map(mtime)) > Math.max(...inputs.filter(exists).map(mtime))) return;
  const args = ['run', '-q', '-p', 'quatlab', '--example', 'exercise_tables'];
  step(`exercise codes: cargo ${args.join(' ')} -> ${outputs.join(', ')}`);
  const r = spawnSync('cargo', args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], env: withEnv(), shell: isWindows });
  if (r.status !== 0) stop('cargo run --example exercise_tables failed (see above)');
  /** @type {{ types: string[], answerKinds: string[], mistakes: string[], remarks: string[], parseReasons: string[] }} */
  const tables = JSON.parse(r.stdout);
  /** @type {[string, string, string, string[]][]} the union, the list, where it comes from, the names */
  const lists = [
    ['ExerciseType', 'EXERCISE_TYPE_NAMES', 'Kind::ALL', tables.types],
    ['AnswerKind', 'ANSWER_KIND_NAMES', 'AnswerKind::ALL', tables.answerKinds],
    ['MistakeCode', 'MISTAKE_CODE_NAMES', 'Mistake::ALL', tables.mistakes],
    ['RemarkCode', 'REMARK_CODE_NAMES', 'RemarkCode::ALL', tables.remarks],
    ['ParseReason', 'PARSE_REASON_NAMES', 'Reason::ALL (crate/src/error.rs)', tables.parseReasons],
  ];
  const head = '// Generated by web/scripts/run.mjs from the Rust tables (crate/examples/exercise_tables.rs): do not edit.\n';
  const quoted = (/** @type {string[]} */ names) => names.map((n) => `'${n}'`);
  const js = lists.map(([, list, from, names]) => `/** ${from}, in its order. */\nexport const ${list} = Object.freeze([${quoted(names).join(', ')}]);\n`);
  const dts = lists.map(([union, list, from, names]) =>
    `/** ${from}. */\nexport type ${union} =\n${quoted(names).map((n) => `  | ${n}`).join('\n')};\n/** ${from}, in its order. */\nexport declare const ${list}: readonly ${union}[];\n`);
  fs.mkdirSync(abs(GENERATED), { recursive: true });
  fs.writeFileSync(abs(outputs[0]), head + js.join('\n'));
  fs.writeFileSync(abs(outputs[1]), head + dts.join('\n'));
  info(`wrote ${outputs.join(', ')}`);
}

async function buildWasm() {
  await buildVariants();
  // After the variants: under `npm test` the native build it needs is made meanwhile, beside them (startNativeTestBuild).
  writeExerciseCodes();
}

async function buildVariants() {
  const inputs = [...filesUnder('crate/src'), 'Cargo.toml', 'Cargo.lock', 'crate/Cargo.toml', 'web/scripts/run.mjs'];
  const outputs = [...GLUES.flatMap((g) => [`${g}.js`, `${g}.d.ts`]), ...VARIANTS.map((v) => v.out)].map((f) => `${GENERATED}/${f}`);
  const newestInput = Math.max(...inputs.filter(exists).map(mtime));
  if (outputs.every(exists) && Math.min(...outputs.map(mtime)) > newestInput) {
    step(`wasm: ${GENERATED}/ is newer than the crate sources; skipping cargo, wasm-bindgen and wasm-opt`);
    return;
  }

  const wasmOpt = npmBin('wasm-opt');
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'quatlab-wasm-'));
  /** wasm-bindgen's output folder for a variant. @param {Variant} v */
  const outDir = (v) => path.join(tmp, v.name);
  /** wasm-opt's output for a variant. @param {Variant} v */
  const optimized = (v) => path.join(outDir(v), v.out);
  // Each variant's wasm-opt runs while cargo builds the next one: both end in long
  // single-threaded steps (LTO, the optimizer), and this puts them on the two cores.
  /** @type {Promise<void>[]} */
  const optimizing = [];
  for (const v of VARIANTS) {
    const flags = [v.rustflags && `RUSTFLAGS="${v.rustflags}"`, ...v.features].filter(Boolean).join(' ');
    step(`wasm (${v.name}): cargo build --release${flags ? ` ${flags}` : ''}`);
    // Set RUSTFLAGS explicitly (even empty) so a value from the caller's shell can't leak in,
    // and unset CARGO_ENCODED_RUSTFLAGS: when set at all (even empty) cargo ignores RUSTFLAGS.
    const env = { RUSTFLAGS: v.rustflags, CARGO_ENCODED_RUSTFLAGS: undefined };
    run('cargo', ['build', '--release', '--target', WASM_TARGET, '-p', 'quatlab', '--target-dir', v.targetDir, ...v.features], { env });

    step(`wasm (${v.name}): wasm-bindgen --target web`);
    const built = path.join(v.targetDir, WASM_TARGET, 'release', 'quatlab.wasm');
    run('wasm-bindgen', ['--target', 'web', '--out-dir', outDir(v), '--out-name', v.glue, built]);

    step(`wasm (${v.name}): wasm-opt ${v.opt.join(' ')}`);
    const cfg = capture('rustc', ['--print', 'cfg', '--target', WASM_TARGET, ...v.rustflags.split(' ').filter(Boolean)]);
    const features = [...(cfg ?? '').matchAll(/target_feature="([^"]+)"/g)].map((m) => m[1]);
    const unknown = features.filter((f) => !BINARYEN_FLAGS[f]);
    if (unknown.length) info(`warning: no wasm-opt flag known for rustc feature(s) ${unknown.join(', ')}`);
    info(`rustc enables: ${features.join(' ')}`);
    // The producers and target_features sections say which tools and features made the file:
    // nothing a browser reads, ~250 bytes gzipped of each module's 40 KB (issue 22). Stripped
    // after optimizing: the optimizer reads the features from that section.
    const opt = [...v.opt, ...features.map((f) => BINARYEN_FLAGS[f]).filter(Boolean), path.join(outDir(v), `${v.glue}_bg.wasm`), '-o', optimized(v)];
    optimizing.push(runAsync(wasmOpt, opt).then(() => runAsync(wasmOpt, [optimized(v), '--strip-producers', '--strip-target-features', '-o', optimized(v)])));
  }
  step('wasm: waiting for wasm-opt');
  await Promise.all(optimizing);

  const [scalar, simd] = VARIANTS;
  if (fs.readFileSync(optimized(scalar)).equals(fs.readFileSync(optimized(simd)))) {
    info('warning: the scalar and SIMD .wasm are byte-identical: did RUSTFLAGS reach cargo?');
  }

  fs.mkdirSync(abs(GENERATED), { recursive: true });
  for (const g of GLUES) {
    // Builds that share a glue must have generated the same one (it would differ if the
    // bindings had `#[cfg(target_feature = "simd128")]` exports).
    const [first, ...others] = VARIANTS.filter((v) => v.glue === g);
    step(`wasm: ${g}.js${others.length ? `: checking that the ${[first, ...others].map((v) => v.name).join(' and ')} glue are identical` : ''}`);
    for (const other of others) {
      for (const f of [`${g}.js`, `${g}.d.ts`]) {
        if (!fs.readFileSync(path.join(outDir(first), f)).equals(fs.readFileSync(path.join(outDir(other), f)))) {
          stop(`wasm-bindgen generated different ${f} for the ${first.name} and ${other.name} builds; we ship only one.\n` +
            `    Compare: diff -u ${path.join(outDir(first), f)} ${path.join(outDir(other), f)}\n` +
            '    Make the exported API identical in both builds (no cfg(target_feature) on #[wasm_bindgen] items).');
        }
      }
    }
    // The glue's own default, `new URL('<name>_bg.wasm', import.meta.url)`, would make every
    // bundler emit (or inline) another copy of the wasm: init() always passes the file itself.
    const gluePath = path.join(outDir(first), `${g}.js`);
    const glue = fs.readFileSync(gluePath, 'utf8');
    const glueDefault = `module_or_path = new URL('${g}_bg.wasm', import.meta.url);`;
    if (!glue.includes(glueDefault)) stop(`the wasm-bindgen glue no longer contains ${glueDefault}; update run.mjs`);
    // After a trap the instance is broken for good (web/src/core/wasm.ts): the glue gets a
    // way to replace it with a fresh one of the module it compiled.
    // All or nothing: the new instance is made and started before it replaces the old one,
    // and if starting it fails (a stack overflow half-way), the old one is put back, so the
    // glue never holds an undefined or half-started instance (plain assignments in the
    // catch: no call there that a full stack could cut short).
    // The memory views the glue caches (which ones depends on the exports' types) are reset
    // when the old instance is put back.
    const caches = [...glue.matchAll(/^let (cached\w+Memory0) = null;$/gm)].map((m) => m[1]);
    const reinit = '\n// Added by run.mjs: a fresh instance of the same module, after a trap (all or nothing).\n' +
      'export function __quatlab_reinit() {\n' +
      '  const instance = new WebAssembly.Instance(wasmModule, __wbg_get_imports());\n' +
      '  const oldInstance = wasmInstance, oldWasm = wasm;\n' +
      '  try { return __wbg_finalize_init(instance, wasmModule); }\n' +
      `  catch (error) { wasmInstance = oldInstance; wasm = oldWasm; ${caches.map((c) => `${c} = null; `).join('')}throw error; }\n` +
      '}\n';
    for (const needed of ['function __wbg_get_imports()', 'function __wbg_finalize_init(instance, module)', 'let cachedUint8ArrayMemory0 = null;']) {
      if (!glue.includes(needed)) stop(`the wasm-bindgen glue no longer contains ${needed}; update run.mjs`);
    }
    if (!/^let wasmModule, wasmInstance, wasm;$/m.test(glue)) stop('the wasm-bindgen glue no longer declares `let wasmModule, wasmInstance, wasm;`; update run.mjs');
    fs.writeFileSync(abs(`${GENERATED}/${g}.js`), glue.replace(glueDefault, "throw new Error('quatlab: init() passes the .wasm to load');") + reinit);
    const types = fs.readFileSync(path.join(outDir(first), `${g}.d.ts`), 'utf8');
    fs.writeFileSync(abs(`${GENERATED}/${g}.d.ts`), `${types}\n/** A fresh instance of the module loaded, after a trap (added by run.mjs). */\nexport function __quatlab_reinit(): InitOutput;\n`);
  }
  for (const v of VARIANTS) fs.copyFileSync(optimized(v), abs(`${GENERATED}/${v.out}`));
  fs.rmSync(tmp, { recursive: true, force: true });
  info(`wrote ${outputs.join(', ')}`);
}

/** KaTeX's fonts subset to the characters quatlab's TeX uses, for tex.ts to inline (skipped when up to date). */
function buildFonts() {
  step('fonts: KaTeX fonts subset to web/scripts/katex-glyphs.mjs -> web/src/generated-fonts/');
  run(process.execPath, ['web/scripts/katex-fonts.mjs']);
}

/** tsc: web/src/**.ts -> dist/ (JS + .d.ts), then copy the generated glue and .wasm. */
function buildTs() {
  step('ts: tsc -p tsconfig.build.json -> dist/');
  fs.rmSync(abs('dist'), { recursive: true, force: true }); // no stale outputs of deleted sources
  run(npmBin('tsc'), ['-p', 'tsconfig.build.json']);
  // tsc does not copy the generated glue (it is excluded: index.ts resolves it through its .d.ts).
  fs.cpSync(abs(GENERATED), abs('dist/generated'), { recursive: true });
  info('copied web/src/generated/ -> dist/generated/');
}

/** The custom elements: dist/elements.js and dist/quatlab-embed.js (Vite library builds). */
function buildElements() {
  step('elements: vite build -> dist/elements.js, dist/quatlab-embed.js, dist/embed.html');
  run(process.execPath, ['web/scripts/build-elements.mjs']);
  step('elements: tsc -p tsconfig.elements.json -> dist/elements.d.ts, dist/embed.d.ts');
  run(npmBin('tsc'), ['-p', 'tsconfig.elements.json']);
  step('elements: custom-elements manifest (from the TSDoc) -> dist/custom-elements.json');
  run(process.execPath, ['web/scripts/reference.mjs', 'dist/custom-elements.json']);
}

/** The notebook widget (dist/quatlab-widget.js), the Python classes from the manifest, the wheel. */
function buildNotebook() {
  step('notebook: vite build -> dist/quatlab-widget.js; python/src/quatlab/_elements.py from custom-elements.json');
  run(process.execPath, ['web/scripts/build-notebook.mjs']);
  if (!systemPython()) {
    info('SKIPPED the Python wheel: no python3 (3.9+, with venv) found; set QUATLAB_PYTHON to one');
    return;
  }
  step('notebook: uv build --wheel python/ -> dist/python/');
  info(`wrote ${path.relative(ROOT, buildWheel(info))}`);
}

function reportSizes() {
  step('sizes (raw / gzip -9)');
  const files = [...VARIANTS.map((v) => `dist/generated/${v.out}`), ...GLUES.map((g) => `dist/generated/${g}.js`), 'dist/index.js', 'dist/elements.js', 'dist/quatlab-embed.js'];
  for (const f of files.filter(exists)) {
    const bytes = fs.readFileSync(abs(f));
    info(`${f.padEnd(36)} ${formatBytes(bytes.length).padStart(10)} / ${formatBytes(zlib.gzipSync(bytes, { level: 9 }).length).padStart(10)}`);
  }
}

/** The docs site as static files: every web/site/*.html -> dist-site/ (web/site/vite.config.mjs). */
function buildSite() {
  step('site: vite build web/site -> dist-site/');
  run(npmBin('vite'), ['build', '--config', `${SITE}/vite.config.mjs`, '--logLevel', 'warn']);
}

async function build({ site = true } = {}) {
  setup();
  await buildWasm();
  buildFonts();
  buildTs();
  buildElements();
  buildNotebook();
  // `start` serves the site from source, so it need not build the static copy.
  if (site) buildSite();
  reportSizes();
}

/**
 * Starts `cargo test --no-run` (the native crate, its tests and the example that writes the
 * exercise codes) in the background, its output in tmp/cargo-test-build.log: the wasm builds
 * end in long single-threaded steps (LTO, wasm-opt), and this fills the other core. The
 * later cargo steps wait for its lock on target/ and find their work done; a failure shows
 * again when `cargo test` runs.
 */
function startNativeTestBuild() {
  fs.mkdirSync(abs('tmp'), { recursive: true });
  const log = fs.openSync(abs('tmp/cargo-test-build.log'), 'w');
  const child = spawn('cargo', ['test', '--workspace', '--no-run'], { cwd: ROOT, stdio: ['ignore', log, log], env: withEnv(), shell: isWindows });
  fs.closeSync(log);
  child.on('error', () => {}); // no cargo: the build stops on it by itself, with a hint
  process.on('exit', () => child.exitCode === null && child.kill());
  info('started in the background: cargo test --workspace --no-run (log: tmp/cargo-test-build.log)');
}

/** @param {string[]} extra arguments for vitest */
async function test(extra) {
  needChromium(); // before the build, to fail early; vitest.config.ts checks again for direct `npx vitest`
  startNativeTestBuild();
  await build();
  /** @type {{ name: string, ok: boolean, seconds: number, failures: string[] }[]} */
  const suites = [];
  /**
   * Runs one suite, timed; a vitest suite also writes its results as JSON, from which the
   * failed tests are named again in the summary at the end.
   * @param {string} name
   * @param {() => boolean} go
   * @param {string} [results] the JSON file a vitest suite writes
   */
  const suite = (name, go, results) => {
    const t0 = Date.now();
    if (results) fs.rmSync(abs(results), { force: true });
    const ok = go();
    suites.push({ name, ok, seconds: Math.round((Date.now() - t0) / 1000), failures: ok || !results ? [] : failedTests(results) });
  };
  // Extra arguments (e.g. a file filter) go to every vitest run; a filter may match no file in one.
  const filter = extra.length ? ['--passWithNoTests', ...extra] : [];
  /**
   * A vitest run of these projects (under `wrap`, e.g. xvfb-run, if given), and the file of its results.
   * @param {string[]} projects
   * @param {string[]} [wrap]
   * @returns {[() => boolean, string]}
   */
  const vitest = (projects, wrap = []) => {
    const results = `tmp/test-results/${projects.join('-')}.json`;
    const args = [npmBin('vitest'), 'run', ...projects.flatMap((p) => ['--project', p]), '--reporter=default', '--reporter=json', `--outputFile.json=${results}`, ...filter];
    const [cmd, ...rest] = [...wrap, ...args];
    return [() => run(cmd, rest, { allowFail: true }), results];
  };
  // Run every suite even if one fails, so one run shows every failure.
  step('test: cargo test --workspace (native)');
  suite('cargo test', () => run('cargo', ['test', '--workspace'], { allowFail: true }));
  step('test: tsc --noEmit (type-checks the API, the elements, the site and the tests)');
  suite('tsc', () => run(npmBin('tsc'), ['--noEmit', '-p', 'tsconfig.json'], { allowFail: true }));
  step('test: tsc -p tsconfig.scripts.json (type-checks the Node build and dev scripts, web/**/*.mjs)');
  suite('tsc (scripts)', () => run(npmBin('tsc'), ['-p', 'tsconfig.scripts.json'], { allowFail: true }));
  step('test: vitest run (projects: node, chromium)');
  suite('vitest node + chromium', ...vitest(['node', 'chromium']));
  // After the others, not beside them: it builds apps and runs its own Chromium, and two
  // cores shared with the browser tests would make both slow and flaky.
  step('test: vitest run --project packaging (npm pack -> Vite, webpack, Node, plain HTML, strict CSP)');
  suite('packaging tests', ...vitest(['packaging']));
  // After packaging too: JupyterLab and its kernel want the cores to themselves.
  step('test: vitest run --project notebook (the wheel in a venv: JupyterLab in Chromium, the docs notebook run, MyST)');
  suite('notebook tests', ...vitest(['notebook']));
  const skipped = testOtherBrowsers(suite, vitest);
  step('test: summary');
  for (const s of suites) {
    info(`${s.ok ? 'passed' : 'FAILED'}  ${s.name.padEnd(24)} ${String(s.seconds).padStart(4)} s`);
    for (const f of s.failures) info(`        ${f}`);
  }
  const failed = suites.filter((s) => !s.ok).map((s) => s.name);
  if (failed.length) stop(`${failed.join(', ')} failed (the failed tests are listed just above; their output further up).`);
  step(`test: all passed${skipped.length ? `, but the ${skipped.join(' and ')} tests were SKIPPED (see above)` : ''}`);
}

/**
 * The failed tests in a vitest JSON report, each with the first lines of its error (or the
 * file, when it failed to load).
 * @param {string} file
 * @returns {string[]}
 */
function failedTests(file) {
  if (!exists(file)) return ['(no results written: vitest stopped before reporting)'];
  /** @type {{ testResults: { name: string, status: string, message?: string, assertionResults: { fullName: string, status: string, duration?: number, failureMessages: string[] }[] }[] }} */
  const report = JSON.parse(fs.readFileSync(abs(file), 'utf8'));
  const short = (/** @type {string} */ m) => m.split('\n').slice(0, 3).map((l) => l.trim()).filter(Boolean).join(' | ').slice(0, 400);
  return report.testResults.flatMap((f) => {
    const where = path.relative(ROOT, f.name);
    // The time says a timeout, whose message in the report is only "STACK_TRACE_ERROR".
    const after = (/** @type {number | undefined} */ ms) => (ms === undefined ? '' : ` (after ${(ms / 1000).toFixed(1)} s)`);
    const tests = f.assertionResults.filter((t) => t.status === 'failed').map((t) => `${where} > ${t.fullName}${after(t.duration)}: ${short(t.failureMessages[0] ?? '')}`);
    return tests.length || f.status !== 'failed' ? tests : [`${where}: ${short(f.message ?? 'failed')}`];
  });
}

/**
 * The firefox and webkit projects (tests/other-browsers/), headful under xvfb-run when there
 * is no display. A browser that is missing is skipped loudly, unless QUATLAB_REQUIRE_BROWSERS
 * is set (CI sets it): then it fails the run. Returns what was skipped.
 * @param {(name: string, go: () => boolean, results?: string) => void} suite runs and records one suite
 * @param {(projects: string[], wrap?: string[]) => [() => boolean, string]} vitest a vitest run, and its results file
 * @returns {string[]}
 */
function testOtherBrowsers(suite, vitest) {
  const noDisplay = process.platform === 'linux' && !process.env.DISPLAY;
  const xvfb = noDisplay && capture('sh', ['-c', 'command -v xvfb-run']);
  /** @type {string[]} */
  const skipped = [];
  for (const [project, name, installed, hint] of /** @type {const} */ ([['firefox', 'Firefox ESR', !!firefoxPath(), FIREFOX_HINT], ['webkit', 'WebKitGTK', webkitInstalled(), WEBKIT_HINT]])) {
    const missing = !installed ? `${name} is not installed` : noDisplay && !xvfb ? `there is no display and no xvfb-run for ${name}` : null;
    if (missing) {
      if (process.env.QUATLAB_REQUIRE_BROWSERS) stop(`${missing}, and QUATLAB_REQUIRE_BROWSERS is set. ${hint}`);
      step(`test: SKIPPED the ${name} tests: ${missing}.\n    ${hint}\n    (CI runs them: QUATLAB_REQUIRE_BROWSERS=1 makes a missing browser fail npm test.)`);
      skipped.push(name);
      continue;
    }
    step(`test: vitest run --project ${project} (${name}: derivation, 3D view pixels, exercise check, hide and a student's words, embed page, strict CSP)`);
    suite(`${name} tests`, ...vitest([project], xvfb ? ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24'] : []));
  }
  return skipped;
}

/** @param {string[]} extra arguments for vite */
async function start(extra) {
  await build({ site: false });
  const port = process.env.PORT ?? '5173';
  step(`start: serving ${SITE}/ at http://localhost:${port}/ (Ctrl+C to stop)`);
  // --strictPort: fail rather than silently move to another port than the one printed.
  run(npmBin('vite'), [SITE, '--config', `${SITE}/vite.config.mjs`, '--port', port, '--strictPort', ...extra]);
}

/** @param {string[]} extra arguments for bench.mjs */
async function bench(extra) {
  await build();
  step('bench: node web/bench/bench.mjs');
  run(process.execPath, ['web/bench/bench.mjs', ...extra]);
}

/**
 * The API fuzz suite at length: 1,000,000 calls (QUATLAB_FUZZ_CALLS, QUATLAB_FUZZ_SEED to change),
 * and the expression-tree property of the answer reader: 200,000 trees (QUATLAB_EXPRESSION_RUNS).
 * @param {string[]} extra arguments for vitest
 */
async function fuzz(extra) {
  await build({ site: false });
  const calls = process.env.QUATLAB_FUZZ_CALLS ?? '1000000';
  step(`fuzz: ${calls} calls (tests/node/fuzz.test.ts, the last tenth past 2 GiB in fuzz-high.test.ts)`);
  run(npmBin('vitest'), ['run', '--project', 'node', 'tests/node/fuzz.test.ts', 'tests/node/fuzz-high.test.ts', ...extra], { env: { QUATLAB_FUZZ_CALLS: calls } });
  const trees = process.env.QUATLAB_EXPRESSION_RUNS ?? '200000';
  step(`fuzz: ${trees} expression trees (tests/node/expressions.test.ts)`);
  run(npmBin('vitest'), ['run', '--project', 'node', 'tests/node/expressions.test.ts', ...extra], { env: { QUATLAB_EXPRESSION_RUNS: trees } });
}

// ---------------------------------------------------------------------------------------

// `build` takes options, not the extra arguments (which it has no tool to pass to).
/** @type {Record<string, (extra: string[]) => void | Promise<void>>} */
const COMMANDS = { setup, build: () => build(), test, start, bench, fuzz };
const [cmd, ...extra] = process.argv.slice(2);
if (!COMMANDS[cmd]) {
  console.error(`usage: node web/scripts/run.mjs <${Object.keys(COMMANDS).join('|')}> [args for vitest/vite/bench]`);
  process.exit(2);
}
const t0 = performance.now();
try {
  await COMMANDS[cmd](extra);
  console.log(`\n${cmd}: done in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
} catch (e) {
  if (!(e instanceof Stop)) throw e;
  console.error(`\n${cmd} failed: ${e.message}`);
  process.exit(1);
}
