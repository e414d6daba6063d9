// Reading numbers, angles, lists, vectors, quaternions and matrices from text (element
// attributes, students' answers). The reading is done by the core (crate/src/parse/);
// this layer checks argument types and shapes the results.
import * as glue from '../generated/quatlab_text.js';
import { describe } from './args.js';
import { QuatError } from './errors.js';
import { type AngleUnit, type ComponentOrder, Quaternion } from './quaternion.js';
import { textModule } from './wasm.js';

const parse_angle = textModule.guard(glue.parse_angle);
const parse_list = textModule.guard(glue.parse_list);
const parse_matrix = textModule.guard(glue.parse_matrix);
const parse_number = textModule.guard(glue.parse_number);
const parse_quaternion = textModule.guard(glue.parse_quaternion);
const parse_vector = textModule.guard(glue.parse_vector);

/** The most numbers {@link parseNumbers} reads at once. */
const MAX_NUMBERS = 16;

/** An angle as read by {@link parseAngle}. */
export interface ParsedAngle {
  /** The angle in radians. */
  readonly radians: number;
  /** The number as written, in `unit` (90 for `'90deg'`). */
  readonly value: number;
  /** The unit written, or the default unit when none was. */
  readonly unit: AngleUnit;
  /** Whether a unit was written (`'90deg'`, `'1.5 rad'`, `'90°'`), not taken from the default. */
  readonly unitWritten: boolean;
}

/** Checks that the core is loaded and that `text` is a string. */
function asText(value: unknown): string {
  textModule.get();
  if (typeof value !== 'string') {
    throw new QuatError('INVALID_ARGUMENT', `the text to read must be a string, got ${describe(value)}`);
  }
  return value;
}

/** The first `n` values the core wrote. */
function values(status: number, n: number): number[] {
  textModule.check(status);
  return Array.from(textModule.results().subarray(0, n));
}

/**
 * Reads a number written as students and course pages write it: decimals (`0.5`, `.5`,
 * `1e-3`), `+ - * / × · ÷` (and the minus sign `−`), parentheses, `π` or `pi`, and square
 * roots `√2`, `√(…)`, `sqrt(…)`; implicit multiplication as in `2π` or `3√3`.
 *
 * `√` takes the one number or parenthesis after it (`√2/2` is (√2)/2), and implicit
 * multiplication binds tighter than `/` (`2π/3` is (2π)/3, `1/2π` is 1/(2π)).
 *
 * `sin`, `cos` and `tan` take an angle, in radians unless the argument has a unit:
 * `cos(45°)`, `sin(π/6)`, `cos(90 deg)`. Without parentheses the argument is one number
 * with its unit (`sin 30°`, `2 cos 60°`), and only `+` or `-` may follow it (`cos π/4` is an
 * error: cos(π/4) or (cos π)/4?). Results within 1e-15 of 0, ±½, ±√½, ±√3/2 or ±1 are those
 * exactly (`sin 30°` is 0.5). A decimal comma is a point here: `0,5` is 0.5. The inverse
 * functions (`asin`, `acos`, `atan`) give angles: see {@link parseAngle}.
 *
 * @example parseNumber('√2/2') // 0.7071067811865476
 * @throws QuatError `PARSE` (with `position`, the 0-based code point offset of the offending
 *   character, the message naming its column, and `reason`, a stable `ParseReason`)
 *   for text that is not a number, a division by zero or a result beyond ±1.8e308;
 *   `INVALID_ARGUMENT` if `text` is not a string.
 */
export function parseNumber(text: string): number {
  return values(parse_number(asText(text)), 1)[0];
}

/**
 * Reads an angle: a number (as {@link parseNumber}) with an optional unit `deg`, `°` or
 * `rad`, in any case, with or without a space: `'90deg'`, `'90 °'`, `'π/2'`, `'1.57 rad'`.
 * A number without a unit is in `defaultUnit`. `asin`, `acos`, `atan` (or `arcsin` …) give
 * radians, so an angle with one of them is in radians whatever `defaultUnit` is:
 * `'2acos(0.7071)'`; degrees written after one are an error.
 *
 * @example parseAngle('90°') // { radians: 1.5707963267948966, value: 90, unit: 'deg', unitWritten: true }
 * @throws QuatError `PARSE` (with `position`) for an unreadable number or an unknown unit;
 *   `INVALID_ARGUMENT` for a non-string `text` or a `defaultUnit` other than 'rad' or 'deg'.
 */
export function parseAngle(text: string, defaultUnit: AngleUnit = 'rad'): ParsedAngle {
  const t = asText(text);
  if (defaultUnit !== 'rad' && defaultUnit !== 'deg') {
    throw new QuatError('INVALID_ARGUMENT', `angle unit must be 'rad' or 'deg', got ${describe(defaultUnit)}`);
  }
  const [radians, value, unit] = values(parse_angle(t, defaultUnit === 'deg'), 3);
  // The core reads the text's unit, else the default: a unit that follows the default was
  // not written, so read again with the other default to tell (the text parses: same cost).
  const written = unit !== (defaultUnit === 'deg' ? 1 : 0) || values(parse_angle(t, defaultUnit !== 'deg'), 3)[2] === unit;
  return { radians, value, unit: unit === 1 ? 'deg' : 'rad', unitWritten: written };
}

/**
 * Reads a list of numbers (each as {@link parseNumber}) separated by commas or, when there
 * is no comma, by whitespace, in at most one pair of `[ ]` or `( )`: `'0 0 1'`,
 * `'[0, 0, 1]'`, `'(1/√2, 0, 1/√2)'`. Numbers separated by whitespace cannot contain
 * spaces (`'1 / 2'` is three elements there); use commas for those. A bracketed list with
 * commas may have a number before it and/or a divisor after it: `'(1, -1, 1)/√3'`. Commas
 * separate the numbers, so a decimal comma among them (`'(0,5, 1)'`) is an error with
 * reason `'decimal-comma'`; `'0,0,1'` is three numbers. Numbers with decimal commas are
 * separated by `;` (`'(0,5774; -0,5774; 0,5774)'`), or by spaces (`'0,5 0 0'`: commas that
 * can only be decimal ones).
 *
 * @param count - how many numbers the text must hold (1–16); by default any count from 1 to 16.
 * @throws QuatError `PARSE` (with `position`) for an unreadable number or a wrong count
 *   (the message says how many were expected and found); `OUT_OF_RANGE` for a `count`
 *   outside 1–16; `INVALID_ARGUMENT` for a non-string `text`.
 */
export function parseNumbers(text: string, count?: number): number[] {
  const t = asText(text);
  if (count !== undefined && !(Number.isInteger(count) && count >= 1 && count <= MAX_NUMBERS)) {
    throw new QuatError('OUT_OF_RANGE', `count must be an integer from 1 to ${MAX_NUMBERS}, got ${describe(count)}`);
  }
  const status = parse_list(t, count ?? 0);
  return values(status, status === 0 ? textModule.get().parsed_list_len() : 0);
}

/**
 * Reads a vector `[x, y, z]`: a list of three numbers as {@link parseNumbers} reads them
 * (`'0 0 1'`, `'(1/√2, 0, 1/√2)'`).
 *
 * @throws QuatError `PARSE` (with `position`) for an unreadable number or not exactly three;
 *   `INVALID_ARGUMENT` for a non-string `text`.
 */
export function parseVector(text: string): [number, number, number] {
  const [x, y, z] = values(parse_vector(asText(text)), 3);
  return [x, y, z];
}

/**
 * Reads a quaternion in any of the notations a student writes:
 * - an expression over the real numbers (as {@link parseNumber} reads them) and i, j, k,
 *   evaluated with quaternion arithmetic: sums and differences in any order
 *   (`'0.5 + 0.5i - 0.5j + 0.5k'`, `'i + 2(j − k) + 3'`, `'i + i'` is 2i), real multiples
 *   written or implicit, before or after (`'√2/2 k'`, `'0.5*j'`, `'1 + 2(i + j)'`,
 *   `'(i + j)2'`), quotients by a real number (`'(1 + i)/2 + (j + k)/2'`, `'k/2'`),
 *   parentheses, sin, cos, tan of angles and decimal commas: `'cos(30°) + sin(30°)(-i - k)/√2'`,
 *   `'cos 45° + sin 45° k'`, `'0,7071 - 0,7071j'`. A non-real factor after a divisor
 *   multiplies the quotient (`'1/2(1 + i)'` is (1 + i)/2, `'√2/2k'` is (√2/2)k);
 * - `(s, [x, y, z])` or `(s, (x, y, z))`: the scalar and the vector part;
 * - a plain list of four numbers, read in `listOrder` (`'wxyz'`: w first, display order;
 *   `'xyzw'`: w last, three.js and buffer order): `'1 0 0 0'`, `'[0.5, 0.5, -0.5, 0.5]'`,
 *   with `;` between them when they have decimal commas: `'0,5; 0,5; 0,5; 0,5'`.
 *
 * @throws QuatError `PARSE` (with `position`) for an unreadable text; with reason
 *   `'quaternion-product'` for a product of two factors with i, j or k (`'(1 + i)(1 + j)'`,
 *   which is for the student to multiply out), `'real-only'` for i, j or k in a divisor or
 *   in what √, sin, cos, tan take; `INVALID_ARGUMENT` for a non-string `text` or an unknown
 *   `listOrder`.
 */
export function parseQuaternion(text: string, listOrder: ComponentOrder = 'wxyz'): Quaternion {
  const t = asText(text);
  if (listOrder !== 'wxyz' && listOrder !== 'xyzw') {
    throw new QuatError('INVALID_ARGUMENT', `component order must be 'wxyz' or 'xyzw', got ${describe(listOrder)}`);
  }
  const [w, x, y, z] = values(parse_quaternion(t, listOrder === 'xyzw'), 4);
  return Quaternion.fromWXYZ(w, x, y, z);
}

/**
 * Reads a `size` × `size` matrix and returns its numbers **row-major, as written** (row 1
 * first). Rows are separated by `;` or line breaks (`'1 0 0; 0 1 0; 0 0 1'`), or written as
 * bracketed lists (`'[[1, 0, 0], [0, 1, 0], [0, 0, 1]]'`, `'[1 0 0] [0 1 0] [0 0 1]'`); all
 * size² numbers in one list are read row by row too. Each row is a list as
 * {@link parseNumbers} reads it.
 *
 * Note that {@link Quaternion.toMatrix4} and three.js store matrices column-major: transpose
 * before comparing.
 *
 * @throws QuatError `PARSE` (with `position`) for an unreadable number, a row of the wrong
 *   length (the message names the row) or a wrong number of rows; `OUT_OF_RANGE` for a
 *   size other than 3 or 4; `INVALID_ARGUMENT` for a non-string `text`.
 */
export function parseMatrix(text: string, size: 3 | 4): number[] {
  const t = asText(text);
  if (size !== 3 && size !== 4) {
    throw new QuatError('OUT_OF_RANGE', `matrix size must be 3 or 4, got ${describe(size)}`);
  }
  return values(parse_matrix(t, size), size * size);
}
