// The Quaternion class's words: the messages of its argument checks and its written form
// (apart from quaternion.ts, which holds the class and its operations).
import { describe } from './args.js';
import { QuatError } from './errors.js';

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

/**
 * `w + xi + yj + zk` of the components (w, x, y, z), as `Quaternion.prototype.toString` documents.
 * @throws QuatError `OUT_OF_RANGE` for `digits` other than a whole number 1–100.
 */
export function show(c: readonly number[], digits: number | undefined): string {
  if (digits !== undefined && !(Number.isInteger(digits) && digits >= 1 && digits <= 100)) {
    throw new QuatError('OUT_OF_RANGE', `digits must be a whole number from 1 to 100, got ${describe(digits)}`);
  }
  const largest = Math.max(Math.abs(c[0]), Math.abs(c[1]), Math.abs(c[2]), Math.abs(c[3]));
  const tiny = digits === undefined ? 0 : largest * 10 ** -digits;
  const f = (n: number) => (digits === undefined ? String(n) : Math.abs(n) < tiny ? '0' : String(Number(n.toPrecision(digits))));
  const term = (n: number, unit: string) => `${(n < 0 && !(Math.abs(n) < tiny)) || Object.is(n, -0) ? '-' : '+'} ${f(Math.abs(n))}${unit}`;
  return `${f(c[0])} ${term(c[1], 'i')} ${term(c[2], 'j')} ${term(c[3], 'k')}`;
}
