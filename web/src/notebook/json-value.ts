/**
 * What the notebook widget sends to Python: element values made JSON (a Quaternion as
 * `[w, x, y, z]`, typed arrays as lists, NaN and ±∞ as null), or written as attributes are.
 *
 * @packageDocumentation
 */

/** Deep enough for an exercise's data or a derivation's steps; deeper is cut (a cycle too). */
const MAX_DEPTH = 8;

interface QuaternionLike {
  w: number;
  x: number;
  y: number;
  z: number;
  toArray(order: 'wxyz'): number[];
}

const isQuaternion = (v: object): v is QuaternionLike =>
  typeof (v as QuaternionLike).toArray === 'function' && ['w', 'x', 'y', 'z'].every((k) => typeof (v as unknown as Record<string, unknown>)[k] === 'number');

/** `value` as JSON data; undefined for what has none (a function, undefined itself). */
export function jsonValue(value: unknown, depth = 0): unknown {
  if (value === null || typeof value === 'string' || typeof value === 'boolean') return value;
  if (typeof value === 'number') return Number.isFinite(value) ? value : null;
  if (typeof value !== 'object' || depth > MAX_DEPTH) return undefined;
  if (isQuaternion(value)) return value.toArray('wxyz').map((n) => jsonValue(n));
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) return Array.from(value as unknown as ArrayLike<number>, (n) => jsonValue(n));
  if (Array.isArray(value)) return value.map((v) => jsonValue(v, depth + 1) ?? null);
  const out: Record<string, unknown> = {};
  for (const [key, v] of Object.entries(value)) {
    const json = jsonValue(v, depth + 1);
    if (json !== undefined) out[key] = json;
  }
  return out;
}

/**
 * A property's value written as its attribute is: a Quaternion or a list of numbers as
 * numbers separated by spaces, a number or a string as it is; undefined for anything else
 * (not reported), null for null.
 */
export function attributeText(value: unknown): string | null | undefined {
  if (value === null) return null;
  if (typeof value === 'string') return value;
  if (typeof value === 'number') return Number.isFinite(value) ? String(value) : undefined;
  if (typeof value === 'object') {
    const numbers = isQuaternion(value) ? value.toArray('wxyz') : Array.isArray(value) ? value : undefined;
    if (numbers?.every((n) => typeof n === 'number' && Number.isFinite(n))) return numbers.join(' ');
  }
  return undefined;
}
