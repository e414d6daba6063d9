// The Quaternion class's words: the messages and readers of its argument checks and its
// written form (apart from quaternion.ts, which holds the class and its operations).
import { describe, num } from './args.js';
import { QuatError } from './errors.js';
import { isStackOverflow } from './wasm.js';

/** Rejects a component that is not a number (wasm would quietly turn '1' into 1). */
export function components(w: unknown, x: unknown, y: unknown, z: unknown): void {
  if (typeof w !== 'number' || typeof x !== 'number' || typeof y !== 'number' || typeof z !== 'number') {
    throw new QuatError('INVALID_ARGUMENT', `quaternion components must be numbers, got ${describe([w, x, y, z])}`);
  }
}

/** The constructor's refusal of a component that is not a finite number (apart, so that the constructor stays small to inline). */
export function notFinite(w: unknown, x: unknown, y: unknown, z: unknown): never {
  components(w, x, y, z);
  throw new QuatError('NOT_FINITE', `quaternion components must be finite, got (${[w, x, y, z].join(', ')})`);
}

/** INVALID_ARGUMENT for a method or getter called on something not made by the Quaternion constructor. */
export function foreign(what: string, receiver: unknown): QuatError {
  return new QuatError('INVALID_ARGUMENT', `Quaternion ${what} must be called on a Quaternion (made by its named constructors), got ${describe(receiver, true)}`);
}

/** Whether `value` is an object whose `length` is `n`; never throws (a getter may, or a revoked Proxy). */
export function hasLength(value: unknown, n: number): boolean {
  try {
    return typeof value === 'object' && value !== null && (value as ArrayLike<unknown>).length === n;
  } catch {
    return false;
  }
}

/**
 * The 16 numbers of a 4×4 matrix argument of length 16, each read once; INVALID_ARGUMENT for
 * one that is no number or whose reading threw (a getter, a Proxy), a full stack as it is.
 */
export function matrixElements(m16: ArrayLike<unknown>): number[] {
  const values: unknown[] = [];
  try {
    for (let i = 0; i < 16; i++) values.push(m16[i]);
  } catch (error) {
    if (isStackOverflow(error)) throw error;
    throw new QuatError('INVALID_ARGUMENT', `a 4×4 matrix could not be read (element ${values.length} threw)`);
  }
  return values.map((v, i) => num(`matrix element ${i}`, v));
}

/** The four numbers of `Quaternion.fromArray`'s array; else INVALID_ARGUMENT. */
export function fourNumbers(a: unknown): [number, number, number, number] {
  let c: unknown[] | undefined;
  try {
    const l = a as ArrayLike<unknown>;
    if (typeof a === 'object' && a !== null && l.length === 4) c = [l[0], l[1], l[2], l[3]];
  } catch {
    c = undefined;
  }
  if (c === undefined || !c.every((n) => typeof n === 'number')) {
    throw new QuatError('INVALID_ARGUMENT', `a quaternion array is 4 numbers, got ${describe(a)}`);
  }
  return c as [number, number, number, number];
}

/** The seed of `Quaternion.random`'s options (undefined when none is given); else INVALID_ARGUMENT. */
export function seedOption(options: unknown): number | undefined {
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    throw new QuatError('INVALID_ARGUMENT', `options must be { seed } or left out, got ${describe(options)}`);
  }
  const seed = options && Object.hasOwn(options, 'seed') ? (options as { seed?: unknown }).seed : undefined;
  if (seed !== undefined && !(Number.isInteger(seed) && (seed as number) >= 0 && (seed as number) <= 0xffff_ffff)) {
    throw new QuatError('INVALID_ARGUMENT', `seed must be a whole number from 0 to 4294967295, got ${describe(seed)}`);
  }
  return seed as number | undefined;
}

/**
 * `w + xi + yj + zk` of the components (w, x, y, z), as `Quaternion.prototype.toString` documents.
 * @throws QuatError `OUT_OF_RANGE` for `digits` other than a whole number 1–100.
 */
export function show(c: readonly number[], digits: number | undefined): string {
  if (digits !== undefined && !(Number.isInteger(digits) && digits >= 1 && digits <= 100)) {
    throw new QuatError(typeof digits === 'number' ? 'OUT_OF_RANGE' : 'INVALID_ARGUMENT', `digits must be a whole number from 1 to 100, got ${describe(digits)}`);
  }
  const largest = Math.max(Math.abs(c[0]), Math.abs(c[1]), Math.abs(c[2]), Math.abs(c[3]));
  const tiny = digits === undefined ? 0 : largest * 10 ** -digits;
  const f = (n: number) => (digits === undefined ? String(n) : Math.abs(n) < tiny ? '0' : String(Number(n.toPrecision(digits))));
  // A component shown as 0 (−0 too) reads "+ 0i".
  const term = (n: number, unit: string) => `${n < 0 && !(Math.abs(n) < tiny) ? '-' : '+'} ${f(Math.abs(n))}${unit}`;
  return `${f(c[0])} ${term(c[1], 'i')} ${term(c[2], 'j')} ${term(c[3], 'k')}`;
}
