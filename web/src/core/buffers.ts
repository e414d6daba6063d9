// WASM-resident f32 storage for bulk operations: the data never crosses the boundary.
//
// Rust owns each buffer and its length (crate/src/buffers.rs); this side holds a handle, so
// no size or pointer computed here is trusted by the kernels.
//
// Memory and views: free() returns a buffer's memory to the core at once. A view of it
// kept by mistake must then never show the next buffer placed there, so free() of a buffer
// whose view is live detaches every view of wasm memory (as memory growth does, with
// `memory.grow(0)`): the kept view reads as empty. Detaching, not views of a copy: a view
// is the way to write a buffer, and a copy would make writes go nowhere. The cost is that
// views of other buffers must be re-acquired with array() after a free(), as after any
// allocation. A buffer dropped without free() is returned when neither it nor any view of
// it is reachable.
import { describe, num, quat, type Vector3Like, vector3 } from './args.js';
import { QuatError } from './errors.js';
import { check, core, coreGeneration } from './wasm.js';

/** What holds a buffer's memory: the buffer itself, and every view made of it. */
interface Lease {
  readonly handle: number;
  readonly generation: number;
}

// A lease dropped by its buffer and all its views returns the memory (to the core instance
// it came from: after a reset the old instance is gone, and so is the memory).
const finalizer = new FinalizationRegistry<Lease>(({ handle, generation }) => {
  if (generation === coreGeneration()) core().buffer_release(handle);
});
const leaseOfView = new WeakMap<Float32Array, Lease>();

// The largest count the core can be asked for (a u32); larger ones cannot fit anyway.
const MAX_COUNT = 0xffff_ffff;

/** INVALID_ARGUMENT for a method called on something its class did not make. */
function foreign(what: string, receiver: unknown): QuatError {
  return new QuatError('INVALID_ARGUMENT', `${what} must be called on a buffer made by new QuaternionBuffer() or new Vector3Buffer(), got ${describe(receiver, true)}`);
}

abstract class WasmBuffer {
  readonly #count: number;
  #lease: Lease | undefined;
  #address: number;
  #length: number;
  #view = new Float32Array(0);

  protected constructor(count: unknown, stride: 3 | 4 | 16) {
    const what = new.target.name;
    if (typeof count !== 'number' || !Number.isSafeInteger(count) || count < 0) {
      throw new QuatError('INVALID_ARGUMENT', `${what} count must be a non-negative integer, got ${describe(count)}`);
    }
    if (count > MAX_COUNT) throw new QuatError('OUT_OF_RANGE', `${what} of ${count} elements does not fit in wasm memory`);
    const wasm = core();
    const handle = wasm.buffer_create(count, stride);
    check(handle === 0 ? wasm.last_error_code() : 0);
    this.#count = count;
    this.#length = count * stride;
    // Unsigned: above 2 GiB the raw i32 is negative.
    this.#address = wasm.buffer_address(handle) >>> 0;
    this.#lease = { handle, generation: coreGeneration() };
    finalizer.register(this.#lease, { ...this.#lease }, this.#lease);
    // Nothing about a buffer can be redefined (its state is in private fields anyway).
    Object.freeze(this);
  }

  /** How many quaternions or vectors the buffer holds (read-only). */
  get count(): number {
    if (!WasmBuffer.made(this)) throw foreign('count', this);
    return this.#count;
  }

  /**
   * The contents as a `Float32Array` view into wasm memory. Re-acquire it after any call
   * that may grow memory (allocating another buffer) or free a viewed buffer: a view made
   * before is detached (empty).
   * @throws QuatError `INVALID_ARGUMENT` after {@link free}; `CORE_RESET` if the core was
   *   restarted after a crash since the buffer was made.
   */
  array(): Float32Array {
    if (!WasmBuffer.made(this)) throw foreign('array()', this);
    const lease = this.live();
    const memory = core().memory;
    if (this.#view.buffer !== memory.buffer) {
      this.#view = new Float32Array(memory.buffer, this.#address, this.#length);
      leaseOfView.set(this.#view, lease);
    }
    return this.#view;
  }

  /** @internal The handle the core knows the buffer by. */
  handle(): number {
    if (!WasmBuffer.made(this)) throw foreign('handle()', this);
    return this.live().handle;
  }

  private live(): Lease {
    const lease = this.#lease;
    if (lease === undefined) throw new QuatError('INVALID_ARGUMENT', `${this.constructor.name} was freed`);
    if (lease.generation !== coreGeneration()) {
      throw new QuatError(
        'CORE_RESET',
        `${this.constructor.name} is gone: the core was restarted after a crash since it was made; make a new one`,
      );
    }
    return lease;
  }

  /**
   * Ends the buffer and returns its memory at once: it cannot be used afterwards (calling
   * free() twice is harmless). If a view from {@link array} is live, every view of wasm
   * memory is detached (a view kept by mistake reads as empty, never as another buffer's
   * data): re-acquire other buffers' views with array() afterwards. Detached rather than
   * handed out as copies, because writing through the view is how a buffer is filled.
   */
  free(): void {
    if (!WasmBuffer.made(this)) throw foreign('free()', this);
    const lease = this.#lease;
    if (lease === undefined) return;
    this.#lease = undefined;
    const view = this.#view;
    this.#view = new Float32Array(0);
    finalizer.unregister(lease);
    if (lease.generation !== coreGeneration()) return; // its instance, and memory, are gone
    const wasm = core();
    wasm.buffer_release(lease.handle);
    // A view of the current memory would show whatever is placed there next: detach it.
    if (view.length > 0 && view.buffer === wasm.memory.buffer) wasm.memory.grow(0);
  }

  /** @internal Whether `value` was made by this class (not merely given its prototype). */
  static made(value: unknown): value is WasmBuffer {
    return typeof value === 'object' && value !== null && #lease in value;
  }

  /** Frees the buffer at the end of a `using` block. */
  [Symbol.dispose](): void {
    this.free();
  }
}

/** `count` quaternions in wasm memory, f32, stored x, y, z, w (three.js and GPU order). */
export class QuaternionBuffer extends WasmBuffer {
  /**
   * @throws QuatError `INVALID_ARGUMENT` if count is not a non-negative integer;
   *   `OUT_OF_RANGE` if it does not fit in wasm memory.
   */
  constructor(count: number) {
    super(count, 4);
  }

  /**
   * A buffer holding a copy of `source`: flat numbers x, y, z, w per quaternion (a
   * `Float32Array`, three.js arrays), or an array of Quaternions or `{ x, y, z, w }` objects
   * (`THREE.Quaternion`s).
   * @throws QuatError `INVALID_ARGUMENT` for a length that is not a multiple of 4 or an element
   *   that is no number / quaternion; `OUT_OF_RANGE` if it does not fit in wasm memory.
   */
  static from(source: ArrayLike<number> | readonly { x: number; y: number; z: number; w: number }[]): QuaternionBuffer {
    return filled(source, 4, (n) => new QuaternionBuffer(n), (item, i) => {
      const q = quat(`source[${i}]`, item);
      return [q.x, q.y, q.z, q.w];
    });
  }
}

/** `count` 3D vectors in wasm memory, f32, stored x, y, z. */
export class Vector3Buffer extends WasmBuffer {
  /**
   * @throws QuatError `INVALID_ARGUMENT` if count is not a non-negative integer;
   *   `OUT_OF_RANGE` if it does not fit in wasm memory.
   */
  constructor(count: number) {
    super(count, 3);
  }

  /**
   * A buffer holding a copy of `source`: flat numbers x, y, z per vector, or an array of
   * `[x, y, z]`, `{ x, y, z }` (`THREE.Vector3`s) or other {@link Vector3Like}s.
   * @throws QuatError `INVALID_ARGUMENT` for a length that is not a multiple of 3 or an element
   *   that is no number / vector; `OUT_OF_RANGE` if it does not fit in wasm memory.
   */
  static from(source: ArrayLike<number> | readonly Vector3Like[]): Vector3Buffer {
    return filled(source, 3, (n) => new Vector3Buffer(n), (item, i) => vector3(`source[${i}]`, item));
  }
}

/**
 * `count` 4×4 matrices in wasm memory, f32, 16 floats each, column-major: the layout of a
 * three.js `InstancedMesh.instanceMatrix` (see {@link composeMatrixBuffer}).
 */
export class Matrix4Buffer extends WasmBuffer {
  /**
   * @throws QuatError `INVALID_ARGUMENT` if count is not a non-negative integer;
   *   `OUT_OF_RANGE` if it does not fit in wasm memory.
   */
  constructor(count: number) {
    super(count, 16);
  }
}

/** A new buffer of `source`: flat numbers (stride per element) or an array of elements. */
function filled<B extends WasmBuffer>(source: unknown, stride: number, make: (count: number) => B, element: (item: unknown, i: number) => ArrayLike<number>): B {
  let length: unknown;
  try {
    length = typeof source === 'object' && source !== null ? (source as ArrayLike<unknown>).length : undefined;
  } catch {
    length = undefined;
  }
  if (typeof length !== 'number' || !Number.isSafeInteger(length) || length < 0) {
    throw new QuatError('INVALID_ARGUMENT', `source must be an array or typed array, got ${describe(source)}`);
  }
  const items = source as ArrayLike<unknown>;
  const flat = ArrayBuffer.isView(source) || length === 0 || typeof items[0] === 'number';
  let values: ArrayLike<number>;
  if (flat) {
    if (length % stride !== 0) throw new QuatError('INVALID_ARGUMENT', `source holds ${length} numbers, not a multiple of ${stride}`);
    if (!ArrayBuffer.isView(source)) {
      for (let i = 0; i < length; i++) num(`source[${i}]`, items[i]);
    }
    values = items as ArrayLike<number>;
  } else {
    const out = new Float64Array(length * stride);
    for (let i = 0; i < length; i++) out.set(element(items[i], i), i * stride);
    values = out;
  }
  const buffer = make(flat ? length / stride : length);
  buffer.array().set(values);
  return buffer;
}

/**
 * out_i = T(p_i) R(q_i) S(s_i): a column-major 4×4 f32 matrix per element, as three.js
 * `Matrix4.compose` writes, for unit q_i (normalize them first with {@link normalizeBuffer}
 * if in doubt). The matrices can back an `InstancedMesh` without a copy:
 * `mesh.instanceMatrix = new THREE.InstancedBufferAttribute(out.array(), 16)`, then after each
 * call `mesh.instanceMatrix.needsUpdate = true`. Growth of wasm memory (making another buffer)
 * detaches every view: then set `mesh.instanceMatrix.array = out.array()` again.
 * @throws QuatError `INVALID_ARGUMENT` for buffers of other kinds or counts, or freed;
 *   `CORE_RESET` for buffers lost in a restart of the core.
 */
export function composeMatrixBuffer(positions: Vector3Buffer, quaternions: QuaternionBuffer, scales: Vector3Buffer, out: Matrix4Buffer): void {
  const handles = [
    handleOf('positions', positions, Vector3Buffer),
    handleOf('quaternions', quaternions, QuaternionBuffer),
    handleOf('scales', scales, Vector3Buffer),
    handleOf('out', out, Matrix4Buffer),
  ];
  check(core().compose_matrix_buffer(handles[0], handles[1], handles[2], handles[3]));
}

/**
 * out_i = q_i / ‖q_i‖ for every i (in place by default); a zero quaternion becomes the
 * identity (0, 0, 0, 1), as three.js `normalize` makes it.
 * @throws QuatError `INVALID_ARGUMENT` for buffers of other kinds or counts, or freed;
 *   `CORE_RESET` for buffers lost in a restart of the core.
 */
export function normalizeBuffer(q: QuaternionBuffer, out: QuaternionBuffer = q): void {
  const handles = [handleOf('q', q, QuaternionBuffer), handleOf('out', out, QuaternionBuffer)];
  check(core().normalize_buffer(handles[0], handles[1]));
}

/** The handle of argument `name`, which must be a live buffer of class `kind`. */
function handleOf(name: string, buffer: unknown, kind: typeof QuaternionBuffer | typeof Vector3Buffer | typeof Matrix4Buffer): number {
  if (!(buffer instanceof kind) || !WasmBuffer.made(buffer)) {
    const got = buffer instanceof WasmBuffer ? `a ${buffer.constructor.name}${WasmBuffer.made(buffer) ? '' : ' not made by its constructor'}` : describe(buffer);
    throw new QuatError('INVALID_ARGUMENT', `${name} must be a ${kind.name}, got ${got}`);
  }
  return buffer.handle();
}

/**
 * out_i = a_i · b_i (Hamilton product) for every i. `out` may be `a` or `b` (in place).
 * @throws QuatError `INVALID_ARGUMENT` for buffers of other kinds or counts, or freed;
 *   `CORE_RESET` for buffers lost in a restart of the core.
 */
export function multiplyBuffers(a: QuaternionBuffer, b: QuaternionBuffer, out: QuaternionBuffer): void {
  const handles = [handleOf('a', a, QuaternionBuffer), handleOf('b', b, QuaternionBuffer), handleOf('out', out, QuaternionBuffer)];
  check(core().multiply_buffers(handles[0], handles[1], handles[2]));
}

/**
 * out_i = q_i v_i q_i⁻¹: q_i applied to v_i, for unit quaternions q_i (as in GPU buffers;
 * normalize them first otherwise). `out` may be `v`.
 * @throws QuatError `INVALID_ARGUMENT` for buffers of other kinds or counts, or freed;
 *   `CORE_RESET` for buffers lost in a restart of the core.
 */
export function rotateBuffer(q: QuaternionBuffer, v: Vector3Buffer, out: Vector3Buffer): void {
  const handles = [handleOf('q', q, QuaternionBuffer), handleOf('v', v, Vector3Buffer), handleOf('out', out, Vector3Buffer)];
  check(core().rotate_buffer(handles[0], handles[1], handles[2]));
}

/**
 * out_i = slerp(a_i, b_i, u) on the short way, for unit quaternions, with a trig-free
 * polynomial (Eberly 2011) accurate to 1e-6. `out` may be `a` or `b`.
 * @param u - in the closed interval [0, 1], the same for every pair.
 * @throws QuatError `OUT_OF_RANGE` / `NOT_FINITE` for u; `INVALID_ARGUMENT` for buffers
 *   (or a u that is not a number); `CORE_RESET` for buffers lost in a restart of the core.
 */
export function slerpBuffers(a: QuaternionBuffer, b: QuaternionBuffer, u: number, out: QuaternionBuffer): void {
  const handles = [handleOf('a', a, QuaternionBuffer), handleOf('b', b, QuaternionBuffer), handleOf('out', out, QuaternionBuffer)];
  if (typeof u !== 'number') throw new QuatError('INVALID_ARGUMENT', `u must be a number, got ${typeof u}`);
  check(core().slerp_buffers(handles[0], handles[1], u, handles[2]));
}
