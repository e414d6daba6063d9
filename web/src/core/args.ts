// Argument checks of the public API: whatever a script passes (null, a BigInt, a Symbol, a
// string for a number, an object whose toString throws) becomes a QuatError naming the
// argument, before anything reaches wasm (which would coerce it, or throw a TypeError).
import { QuatError } from './errors.js';

/**
 * A short description of any value for a message; never throws. `opaque`: an object is named
 * by its kind only, not shown as JSON (a forged exercise's fields are not echoed).
 */
export function describe(value: unknown, opaque = false): string {
  switch (typeof value) {
    case 'string':
      return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
    case 'bigint':
      return `${value}n (a BigInt)`;
    case 'symbol':
      return 'a Symbol';
    case 'function':
      return 'a function';
    case 'object':
      if (value === null) return 'null';
      if (!opaque) {
        try {
          const json = JSON.stringify(value);
          if (json !== undefined) return json.length > 80 ? `${json.slice(0, 80)}…` : json;
        } catch {
          // cyclic, or holding a BigInt: fall through to its kind
        }
      }
      try {
        return Array.isArray(value) ? `an array of ${value.length}` : 'an object';
      } catch {
        return 'an object'; // Array.isArray throws for a revoked Proxy
      }
    default:
      return String(value);
  }
}

/** `value` if it is a number (NaN and ±∞ included: the core names those); else INVALID_ARGUMENT. */
export function num(name: string, value: unknown): number {
  if (typeof value !== 'number') throw new QuatError('INVALID_ARGUMENT', `${name} must be a number, got ${describe(value)}`);
  return value;
}

/** A finite number ≥ 0 (tolerances). */
export function tolerance(name: string, value: unknown): number {
  if (typeof value !== 'number' || !(value >= 0) || value === Infinity) {
    throw new QuatError('INVALID_ARGUMENT', `${name} must be a finite number ≥ 0, got ${describe(value)}`);
  }
  return value;
}

/**
 * An options object as a null-prototype copy of its own enumerable properties: undefined
 * gives an empty one; anything but a plain object is INVALID_ARGUMENT. Options are never
 * read through the prototype chain, so that a polluted `Object.prototype` (another
 * library's bug) cannot set them.
 */
export function options<T extends object>(name: string, value: T | undefined): Partial<T> {
  const copy = Object.create(null) as Partial<T>;
  if (value === undefined) return copy;
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new QuatError('INVALID_ARGUMENT', `${name} must be an object or left out, got ${describe(value)}`);
  }
  try {
    return Object.assign(copy, value);
  } catch {
    // a getter that throws, a revoked Proxy
    throw new QuatError('INVALID_ARGUMENT', `${name} could not be read (a property threw)`);
  }
}

/**
 * A null-prototype copy of the own enumerable properties of `value` (an empty one for
 * anything but an object, or when a property throws): for objects read field by field.
 */
export function ownFields(value: unknown): Record<string, unknown> {
  const copy = Object.create(null) as Record<string, unknown>;
  if (typeof value !== 'object' || value === null) return copy;
  try {
    return Object.assign(copy, value);
  } catch {
    return Object.create(null) as Record<string, unknown>;
  }
}

/** The own property `key` of `value` (undefined when only its prototype chain has one); never throws. */
export function own(value: object, key: string): unknown {
  try {
    return Object.hasOwn(value, key) ? (value as Record<string, unknown>)[key] : undefined;
  } catch {
    return undefined;
  }
}

/** An optional boolean option: `fallback` when undefined. */
export function flag(name: string, value: unknown, fallback: boolean): boolean {
  if (value === undefined) return fallback;
  if (typeof value !== 'boolean') throw new QuatError('INVALID_ARGUMENT', `${name} must be true or false, got ${describe(value)}`);
  return value;
}

/** The components of something quaternion-shaped (a Quaternion, or { w, x, y, z } numbers). */
export interface Wxyz {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

let privateComponents: ((value: unknown) => Wxyz | undefined) | undefined;

/** @internal Set by quaternion.ts: how a Quaternion's private fields are read (undefined for anything else). */
export function setPrivateComponents(read: (value: unknown) => Wxyz | undefined): void {
  privateComponents = read;
}

/**
 * The number components w, x, y, z of `value`, read once into a new object (a getter is not
 * asked twice); else INVALID_ARGUMENT naming the argument. Quaternions are read through
 * their private fields by `Quaternion.components` before this.
 */
export function quat(name: string, value: unknown): Wxyz {
  // A Quaternion: its private fields, whatever was redefined on it.
  let q: Wxyz | undefined = privateComponents?.(value);
  if (q) return q;
  try {
    // A getter may throw (a Quaternion's, called on an object that only has its prototype).
    if (typeof value === 'object' && value !== null) {
      const { w, x, y, z } = value as Record<string, unknown>;
      if (typeof w === 'number' && typeof x === 'number' && typeof y === 'number' && typeof z === 'number') q = { w, x, y, z };
    }
  } catch {
    q = undefined;
  }
  if (!q) throw new QuatError('INVALID_ARGUMENT', `${name} must be a Quaternion, got ${describe(value)}`);
  return q;
}

/**
 * `result` if every number in it is finite; else NOT_FINITE naming where (a trace of huge
 * inputs can overflow in a step, e.g. ‖v‖ of v = (1e200, 1e200, 1e200)).
 */
export function finite<T>(what: string, result: T): T {
  const where = nonFinite(result, '');
  if (where !== undefined) {
    throw new QuatError('NOT_FINITE', `${what} overflows${where ? ` at ${where}` : ''}: the inputs are too large or too small to compute with`);
  }
  return result;
}

/** Where in `value` a number is NaN or ±∞ ('' for the value itself), or undefined if nowhere. */
function nonFinite(value: unknown, path: string): string | undefined {
  if (typeof value === 'number') return Number.isFinite(value) ? undefined : path;
  if (typeof value !== 'object' || value === null) return undefined;
  for (const [key, item] of Object.entries(value)) {
    // A trace's steps are named by their id: 'the step "norm-squared".normSquared'.
    const id = (item as { id?: unknown } | null)?.id;
    const found = nonFinite(item, typeof id === 'string' ? `the step "${id}"` : path ? `${path}.${key}` : key);
    if (found !== undefined) return found;
  }
  return undefined;
}

/**
 * A 3D vector as the API takes it: any `ArrayLike` of 3 numbers (an array, a `Float32Array`)
 * or any `{ x, y, z }` (a `THREE.Vector3`); a quaternion only if pure (w = 0).
 */
export type Vector3Like = ArrayLike<number> | { readonly x: number; readonly y: number; readonly z: number };

/**
 * A quaternion as the API takes it where it takes one: a `Quaternion`, or any `{ x, y, z, w }`
 * (a `THREE.Quaternion`, with its own component order: w is the real part).
 */
export type QuaternionLike = { readonly w: number; readonly x: number; readonly y: number; readonly z: number };

/** A quaternion with w ≠ 0 where a vector is asked for (a pure one, w = 0, stands for its vector). */
const notPure = (name: string, w: number) =>
  new QuatError('INVALID_ARGUMENT', `${name} must be a vector (three numbers), got a quaternion with w = ${describe(w)}: only a pure quaternion (w = 0) stands for a vector; pass [x, y, z]`);

/**
 * The three numbers of a {@link Vector3Like} argument (an array of 3 numbers is returned as
 * it is: no copy on the hot path); else INVALID_ARGUMENT naming the argument.
 */
export function vector3(name: string, v: unknown): readonly [number, number, number] {
  try {
    if (Array.isArray(v) && v.length === 3 && typeof v[0] === 'number' && typeof v[1] === 'number' && typeof v[2] === 'number') {
      return v as unknown as readonly [number, number, number];
    }
  } catch {
    // Array.isArray of a revoked Proxy throws: refused below
  }
  // A pure Quaternion (w = 0) given as a vector: its private x, y, z, whatever was redefined on it.
  const q = privateComponents?.(v);
  if (q && q.w !== 0) throw notPure(name, q.w);
  if (q) return [q.x, q.y, q.z];
  let xyz: [unknown, unknown, unknown] | undefined;
  let w: unknown;
  try {
    // Getters may throw, and a Proxy may lie: read each value once.
    if (typeof v === 'object' && v !== null) {
      const o = v as { length?: unknown; x?: unknown; y?: unknown; z?: unknown; w?: unknown } & Record<number, unknown>;
      // A THREE.Vector3 has a length() method: only a numeric length makes an ArrayLike.
      const length = o.length;
      if (length === 3) xyz = [o[0], o[1], o[2]];
      else if (typeof length !== 'number') [xyz, w] = [[o.x, o.y, o.z], o.w];
    }
  } catch {
    xyz = undefined;
  }
  // A THREE.Quaternion or Vector4: its w would be dropped without a word.
  if (typeof w === 'number' && w !== 0) throw notPure(name, w);
  if (xyz === undefined || typeof xyz[0] !== 'number' || typeof xyz[1] !== 'number' || typeof xyz[2] !== 'number') {
    throw new QuatError('INVALID_ARGUMENT', `${name} must be three numbers: [x, y, z], a Float32Array of 3, or { x, y, z }; got ${describe(v)}`);
  }
  return xyz as [number, number, number];
}
