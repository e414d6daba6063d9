// Loading the three wasm modules and calling them: the one place that touches the
// wasm-bindgen glue's loaders. The core (math, bulk buffers) is what a JS developer needs;
// the text module (reading typed text, the derivations' traces) is what the elements add; the exercise module
// (generating exercises, checking answers the text module read) only the exercises use.
// Three files, so that each stays small (crate/src/bindings/mod.rs).
import initCoreGlue, { type InitOutput, __quatlab_reinit as reinitCore, last_error_message as coreErrorMessage } from '../generated/quatlab.js';
import initTextGlue, {
  type InitOutput as TextOutput,
  __quatlab_reinit as reinitText,
  last_error_message as textErrorMessage,
} from '../generated/quatlab_text.js';
import initExerciseGlue, {
  type InitOutput as ExerciseOutput,
  __quatlab_reinit as reinitExercise,
  last_error_message as exerciseErrorMessage,
} from '../generated/quatlab_exercise.js';
import { options as optionsOf } from './args.js';
import { ERROR_CODES, PARSE_REASONS, type ParseDetail, QuatError } from './errors.js';
import { wasmFiles } from './wasm-files.js';

/** Where a .wasm comes from: a URL, a fetch `Response`, bytes, or a compiled module. */
export type WasmSource = string | URL | Request | Response | BufferSource | WebAssembly.Module;

/** Options of {@link init}. */
export interface InitOptions {
  /** The core .wasm to load instead of the one next to this module. */
  wasm?: WasmSource;
  /** Use the core's SIMD build; by default it is used where the engine validates SIMD (the embed bundle carries the scalar build only). */
  simd?: boolean;
  /**
   * Load the text module too: the parsers (`parseNumber` … `parseMatrix`), the reading of
   * exercise answers and the derivations (`deriveRotation`, `deriveProduct`, `traceSlerp`)
   * run in it. Default true; `false` loads the core only.
   */
  text?: boolean;
  /** The text module's .wasm to load instead of the one next to this module. */
  textWasm?: WasmSource;
  /**
   * Load the exercise module too (with the text module, which reads the answers): the
   * exercises (`generateExercise`, `checkAnswer` …) run in it. Default true where the text
   * module loads; `false` leaves it out (the elements load it only for exercises).
   */
  exercises?: boolean;
  /** The exercise module's .wasm to load instead of the one next to this module. */
  exerciseWasm?: WasmSource;
}

/** What every quatlab module exports for its scratch area and errors. */
interface RawModule {
  memory: WebAssembly.Memory;
  scratch_ptr(): number;
  stack_probe(): number;
  last_error_code(): number;
  last_error_position(): number;
  /** The text module only: the reason of a parse error (1 + its index in PARSE_REASONS, 0 for none), and its counts. */
  last_error_reason?(): number;
  last_error_count?(found: number): number;
}

/**
 * Whether `error` is the engine's "the JavaScript stack is full": a `RangeError` in V8 and
 * JavaScriptCore ("Maximum call stack size exceeded"), an `InternalError` in Firefox
 * ("too much recursion"), and V8's `SyntaxError` "Invalid regular expression: …: Maximum call
 * stack size exceeded" (a regular expression compiled when the stack is full). No regular
 * expression here: this runs when the stack is full.
 */
export function isStackOverflow(error: unknown): boolean {
  if (!(error instanceof Error)) return false;
  const message = String(error.message);
  if (error instanceof RangeError) return message.includes('call stack');
  if (error instanceof SyntaxError) return message.includes('Maximum call stack size exceeded') || message.endsWith(': Stack overflow');
  return error.name === 'InternalError' && message.includes('recursion');
}

/**
 * One loaded wasm module: its exports, its f64 scratch area and its last error.
 *
 * A trap (out of memory, a bug) leaves a wasm instance broken for good: its stack pointer
 * and heap are wherever the trap left them. So every call goes through a guard that, on a
 * trap, replaces the instance with a fresh one of the same compiled module and throws
 * `CORE_RESET`; the next call works, and no widget on the page stays broken. Buffers of the
 * old instance are gone ({@link Module.generation} tells them so).
 *
 * A full JavaScript stack is not a crash: a call made near the stack's end throws the
 * engine's own stack-overflow error (a `RangeError` in V8), unchanged, and the instance is
 * kept, its buffers with it. Only when that error unwound through wasm frames (the wasm
 * stack pointer, {@link RawModule.stack_probe}, is not where it rests between calls) is the
 * instance broken and replaced. Deciding and replacing are themselves calls that the full
 * stack can cut short: until they are done the module is held as unsettled (`exports`
 * undefined), so the next call, at whatever depth, settles it first; a replacement is built
 * completely before it is swapped in (the glue's `__quatlab_reinit` puts the old instance
 * back if starting the new one fails).
 */
class Module<E extends RawModule> {
  #exports: E | undefined;
  loading: Promise<void> | undefined;
  /** How many times the instance was replaced after a crash. */
  generation = 0;
  #scratch = new Float64Array(0);
  #scratchPtr = 0;
  #raw: E | undefined;
  #guarded: E | undefined;
  /** What `stack_probe()` gives while no wasm call is under way. */
  #stackAtRest = 0;
  /** A crash not yet settled: 'check' whether the instance is intact, or 'restart' it. */
  #unsettled: 'check' | 'restart' | undefined;

  constructor(
    readonly name: string,
    readonly notLoaded: string,
    readonly errorMessage: () => string,
    readonly reinit: () => E,
    /** Told the raw exports whenever they become usable, and undefined whenever they stop being. */
    readonly onSettled?: (raw: E | undefined) => void,
  ) {}

  /** The exports behind the guard; undefined before loading, and while a crash is unsettled. */
  get exports(): E | undefined {
    return this.#exports;
  }

  set exports(value: E | undefined) {
    this.#exports = value;
    this.onSettled?.(value === undefined ? undefined : this.#raw);
  }

  /** Takes a loaded (or fresh) instance: everything is computed first, then swapped in. */
  set(exports: E): void {
    const scratchPtr = exports.scratch_ptr() >>> 0;
    const stackAtRest = exports.stack_probe() >>> 0;
    const guarded = guardAll(exports, this);
    this.#raw = exports;
    this.#guarded = guarded;
    this.#scratchPtr = scratchPtr;
    this.#stackAtRest = stackAtRest;
    this.#scratch = new Float64Array(0);
    this.#unsettled = undefined;
    this.exports = guarded;
  }

  /**
   * Turns what a wasm call threw into the error to throw: a trap (or an error that unwound
   * through wasm frames) replaces the instance and becomes `CORE_RESET`; a stack overflow
   * in JavaScript is thrown as it is; anything else becomes `INVALID_ARGUMENT`.
   */
  crashed(error: unknown, where = 'a call'): unknown {
    if (error instanceof QuatError) return error;
    const trap = error instanceof WebAssembly.RuntimeError;
    const overflow = isStackOverflow(error);
    let restarted = false;
    if (trap || overflow || error instanceof RangeError) {
      // Unsettled from here: if the stack cuts what follows short, the next call settles it.
      this.exports = undefined;
      this.#unsettled = trap ? 'restart' : 'check';
      restarted = this.#settle();
    }
    if (overflow && !restarted) return error;
    const detail = `${error instanceof Error ? `${error.name}: ${error.message}` : 'an unknown error'}, in ${where}`;
    if (!restarted) return new QuatError('INVALID_ARGUMENT', `quatlab's ${this.name} could not take the arguments (${detail})`);
    return new QuatError(
      'CORE_RESET',
      `quatlab's ${this.name} crashed (${detail}) and was restarted: try again; quaternion and vector buffers made before are gone`,
    );
  }

  /** Settles an unsettled crash: keeps an intact instance, or replaces a broken one. Whether it replaced it. */
  #settle(): boolean {
    if (this.#unsettled === 'check') {
      if ((this.#raw!.stack_probe() >>> 0) === this.#stackAtRest) {
        this.#unsettled = undefined;
        this.exports = this.#guarded;
        return false;
      }
      this.#unsettled = 'restart';
    }
    this.set(this.reinit());
    this.generation++;
    return true;
  }

  /** `f` (a function of the wasm-bindgen glue) behind the guard. */
  guard<A extends unknown[], R>(f: (...args: A) => R): (...args: A) => R {
    return (...args) => {
      if (this.exports === undefined) this.get();
      try {
        return f(...args);
      } catch (error) {
        throw this.crashed(error, f.name || 'a call');
      }
    };
  }

  /** The raw exports; throws `NOT_INITIALIZED` before the module is loaded. */
  get(): E {
    // Small on purpose: it is inlined into every call (the rest is in #unavailable).
    return this.exports ?? this.#unavailable();
  }

  /** Why there are no exports: not loaded, or a crash the stack cut short (settled now). */
  #unavailable(): E {
    if (this.#unsettled === undefined) throw new QuatError('NOT_INITIALIZED', this.notLoaded);
    // A restart says so, as after a trap.
    if (this.#settle()) {
      throw new QuatError('CORE_RESET', `quatlab's ${this.name} crashed and was restarted: try again; quaternion and vector buffers made before are gone`);
    }
    return this.exports!;
  }

  /** The f64 results area of the last operation; the view is re-made after memory growth. */
  results(): Float64Array {
    // Growth detaches the old ArrayBuffer, which empties every view of it. Checking the
    // length is far cheaper than reading `memory.buffer` on every call (~20 ns).
    if (this.#scratch.length === 0) this.#scratch = new Float64Array(this.get().memory.buffer, this.#scratchPtr, 16);
    return this.#scratch;
  }

  /** The error the module recorded with status `code` (with its position in the text read, if any). */
  error(code: number = this.get().last_error_code()): QuatError {
    const raw = this.get();
    const position = raw.last_error_position();
    const message = showNumbers(this.guard(this.errorMessage)());
    return new QuatError(ERROR_CODES[code - 1] ?? 'INVALID_ARGUMENT', message, position >= 0 ? position : undefined, parseDetail(raw));
  }

  /** Throws the module's error unless `status` is 0 (success). */
  check(status: number): void {
    if (status !== 0) throw this.error(status);
  }
}

// The raw exports behind the guard: a function per export that passes its arguments on
// (wasm ignores the extra undefined ones; a fixed list, not ...rest, keeps calls cheap).
function guardAll<E extends RawModule>(raw: E, module: Module<E>): E {
  const guarded: Record<string, unknown> = {};
  for (const [name, value] of Object.entries(raw)) {
    if (typeof value !== 'function') {
      guarded[name] = value;
      continue;
    }
    const f = value as (...args: unknown[]) => unknown;
    guarded[name] = (a: unknown, b: unknown, c: unknown, d: unknown, e: unknown, g: unknown, h: unknown, i: unknown, j: unknown, k: unknown) => {
      try {
        return f(a, b, c, d, e, g, h, i, j, k);
      } catch (error) {
        throw module.crashed(error, name);
      }
    };
  }
  return guarded as E;
}

/**
 * The core's raw exports while they are usable (loaded, no crash unsettled), else undefined:
 * for the single operations' hot path, which calls them with nothing in between (not the
 * guard's wrapper, looked up among ~70 properties of a dictionary-mode object on every
 * call). A caller must do what the guard does:
 * take {@link hotCore} when this is undefined, and hand what a call throws to
 * {@link coreCrashed}.
 */
export let hot: InitOutput | undefined;

const coreModule = new Module<InitOutput>('core', 'quatlab is not initialized: call and await init() first', coreErrorMessage, reinitCore, (raw) => {
  hot = raw;
});

/** The core's raw exports when {@link hot} is undefined: settles an unsettled crash first, or throws `NOT_INITIALIZED` / `CORE_RESET` as every call does. */
export function hotCore(): InitOutput {
  coreModule.get();
  return hot!;
}

/** What to throw for an error thrown by a raw core call `name` (see {@link Module.crashed}: a trap restarts the core). */
export function coreCrashed(error: unknown, name: string): unknown {
  return coreModule.crashed(error, name);
}

/** The text module: the parsers, the reading of exercise answers, the derivations. */
export const textModule = new Module<TextOutput>(
  'text module',
  "quatlab's text module (the parsers and the derivations) is not loaded: call and await init() first (it loads unless init({ text: false }))",
  textErrorMessage,
  reinitText,
);

/** The exercise module: generating exercises and checking answers. */
export const exerciseModule = new Module<ExerciseOutput>(
  'exercise module',
  "quatlab's exercise module is not loaded: call and await init() first (it loads unless init({ exercises: false }) or init({ text: false }))",
  exerciseErrorMessage,
  reinitExercise,
);

/** A function of the core's wasm-bindgen glue behind the crash guard (see {@link Module}). */
export function coreCall<A extends unknown[], R>(f: (...args: A) => R): (...args: A) => R {
  return coreModule.guard(f);
}

/** How many times the core was restarted after a crash (buffers remember theirs). */
export function coreGeneration(): number {
  return coreModule.generation;
}

let simdLoaded = false;

// The smallest module that uses a v128 instruction (from wasm-feature-detect): if the
// engine validates it, it runs the SIMD build.
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
]);

/** Whether this engine supports WebAssembly SIMD (128-bit). */
export function simdSupported(): boolean {
  return typeof WebAssembly === 'object' && WebAssembly.validate(SIMD_PROBE);
}

function isNode(): boolean {
  const p = (globalThis as { process?: { versions?: { node?: string } } }).process;
  return typeof p?.versions?.node === 'string' && typeof (globalThis as { window?: unknown }).window === 'undefined';
}

/** A default .wasm (URL or bytes), or in Node a file: URL's bytes (Node's fetch cannot read file: URLs). */
async function fromFile(url: URL | Uint8Array): Promise<WasmSource> {
  if (isNode() && url instanceof URL && url.protocol === 'file:') {
    // The name is a variable so bundlers leave it alone.
    const fsName = 'node:fs/promises';
    const fs = (await import(/* @vite-ignore */ /* webpackIgnore: true */ fsName)) as {
      readFile(u: URL): Promise<Uint8Array>;
    };
    return fs.readFile(url);
  }
  return url;
}

/**
 * Loads quatlab's wasm: the core and, unless `{ text: false }`, the text module and, unless
 * `{ exercises: false }`, the exercise module (they load in parallel). Call it once before anything else; further calls share the loads
 * already made (so elements and apps that both call it share one instance), and a later
 * call without `{ text: false }` (or `{ exercises: false }`) adds the module left out. A failed load can be retried.
 *
 * In a browser it fetches the .wasm files next to this module (the core's SIMD build where
 * supported); in Node it reads the files. Pass `wasm` / `textWasm` / `exerciseWasm` to load from elsewhere.
 *
 * @param input - the core's {@link WasmSource}, or {@link InitOptions}.
 * @returns a promise that resolves once the modules asked for are ready.
 */
export function init(input?: WasmSource | InitOptions): Promise<void> {
  // Own properties only (a null-prototype copy): a polluted Object.prototype.textWasm must
  // not choose what is compiled.
  let options: InitOptions;
  try {
    options = optionsOf<InitOptions>('init options', isOptions(input) ? input : { wasm: input });
  } catch (error) {
    return Promise.reject(error);
  }
  const core = load(coreModule, () => loadCore(options));
  const text = options.text === false ? undefined : load(textModule, () => loadText(options));
  const exercises = options.text === false || options.exercises === false ? undefined : load(exerciseModule, () => loadExercises(options));
  // The same loads give the same promise, so that init() === init().
  if (joined?.core !== core || joined.text !== text || joined.exercises !== exercises) {
    joined = { core, text, exercises, promise: Promise.all([core, text, exercises]).then(() => undefined) };
  }
  return joined.promise;
}

let joined: { core: Promise<void>; text: Promise<void> | undefined; exercises: Promise<void> | undefined; promise: Promise<void> } | undefined;

/** A module's load, made once (and again after a failure). */
function load<E extends RawModule>(module: Module<E>, start: () => Promise<void>): Promise<void> {
  module.loading ??= start().catch((error: unknown) => {
    module.loading = undefined;
    throw error;
  });
  return module.loading;
}

function isOptions(input: unknown): input is InitOptions {
  return (
    typeof input === 'object' &&
    input !== null &&
    !(input instanceof URL) &&
    !(typeof Request !== 'undefined' && input instanceof Request) &&
    !(typeof Response !== 'undefined' && input instanceof Response) &&
    !(input instanceof WebAssembly.Module) &&
    !ArrayBuffer.isView(input) &&
    !(input instanceof ArrayBuffer)
  );
}

async function loadCore(options: InitOptions): Promise<void> {
  const simd = (options.simd ?? simdSupported()) && (options.wasm !== undefined || wasmFiles.simd !== undefined);
  const source = options.wasm ?? (await fromFile(await (simd && wasmFiles.simd ? wasmFiles.simd() : wasmFiles.scalar())));
  coreModule.set(await initCoreGlue({ module_or_path: source }));
  simdLoaded = options.wasm === undefined && simd;
}

async function loadText(options: InitOptions): Promise<void> {
  const source = options.textWasm ?? (await fromFile(await wasmFiles.text()));
  textModule.set(await initTextGlue({ module_or_path: source }));
}

async function loadExercises(options: InitOptions): Promise<void> {
  const source = options.exerciseWasm ?? (await fromFile(await wasmFiles.exercise()));
  exerciseModule.set(await initExerciseGlue({ module_or_path: source }));
}

/** What {@link init} loaded: the core (and whether its SIMD build runs), the text module and the exercise module. */
export function buildInfo(): { initialized: boolean; simd: boolean; text: boolean; exercises: boolean } {
  return { initialized: coreModule.exports !== undefined, simd: simdLoaded, text: textModule.exports !== undefined, exercises: exerciseModule.exports !== undefined };
}

/** The core's raw wasm exports; throws `NOT_INITIALIZED` before {@link init} resolved. */
export function core(): InitOutput {
  return coreModule.get();
}

/** The core's f64 results area of the last operation. */
export function results(): Float64Array {
  return coreModule.results();
}

/** The reason (and counts) of the module's last error, if it is a parse error with one. */
function parseDetail(raw: RawModule): ParseDetail | undefined {
  const reason = PARSE_REASONS[(raw.last_error_reason?.() ?? 0) - 1];
  if (!reason) return undefined;
  const [expected, got] = [raw.last_error_count?.(0) ?? -1, raw.last_error_count?.(1) ?? -1];
  return { reason, ...(expected >= 0 ? { expected, got } : {}) };
}

// The core writes each number of a message as \u0001 + the f64's 16 hex bits + \u0001, so
// that it is shown here exactly as JavaScript shows numbers (and the wasm needs no float
// formatting).
// No regular expression: near a full stack V8 may fail to compile one (a SyntaxError).
const MARK = '\u0001';
const bits = new DataView(new ArrayBuffer(8));

function showNumbers(message: string): string {
  let out = '';
  let from = 0;
  for (let at = message.indexOf(MARK); at >= 0; at = message.indexOf(MARK, from)) {
    const hex = message.slice(at + 1, at + 17);
    if (message[at + 17] !== MARK || hex.length !== 16 || ![...hex].every((c) => '0123456789abcdef'.includes(c))) {
      out += message.slice(from, at + 1);
      from = at + 1;
      continue;
    }
    bits.setBigUint64(0, BigInt(`0x${hex}`));
    out += message.slice(from, at) + String(bits.getFloat64(0));
    from = at + 18;
  }
  return out + message.slice(from);
}

/** The error the core recorded with status `code` (with its position in the text read, if any). */
export function lastError(code?: number): QuatError {
  return coreModule.error(code);
}

/** Throws the core's error unless `status` is 0 (success). */
export function check(status: number): void {
  if (status !== 0) throw coreModule.error(status);
}
