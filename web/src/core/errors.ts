// The parse reasons, generated from the Rust table at build time (web/scripts/run.mjs).
import type * as Generated from '../generated/exercise-codes.js';
import { PARSE_REASON_NAMES } from '../generated/exercise-codes.js';

/**
 * The stable error codes of quatlab. The Rust core defines them (crate/src/error.rs);
 * `NOT_INITIALIZED` and `CORE_RESET` (the wasm crashed and was restarted) are raised by this
 * layer only.
 */
export type QuatErrorCode =
  | 'ZERO_QUATERNION'
  | 'ZERO_AXIS'
  | 'NOT_FINITE'
  | 'OUT_OF_RANGE'
  | 'NOT_A_ROTATION'
  | 'PARSE'
  | 'NOT_INITIALIZED'
  | 'INVALID_ARGUMENT'
  | 'CORE_RESET';

/** Every error code, in the core's numeric order (code n is `ERROR_CODES[n - 1]`). */
export const ERROR_CODES: readonly QuatErrorCode[] = [
  'ZERO_QUATERNION',
  'ZERO_AXIS',
  'NOT_FINITE',
  'OUT_OF_RANGE',
  'NOT_A_ROTATION',
  'PARSE',
  'NOT_INITIALIZED',
  'INVALID_ARGUMENT',
  'CORE_RESET',
];

/**
 * Why a text could not be read (`QuatError.reason` of a `PARSE` error), so that a page can
 * say it in its own words; the message stays the precise one. Defined by the core
 * (crate/src/error.rs `Reason`; the union is generated from its table at build time, so the
 * two cannot drift):
 * - `'empty'`: nothing but whitespace;
 * - `'unexpected-end'`: the text ends where more is needed (`'1 +'`);
 * - `'unexpected-character'`: a character that cannot stand there;
 * - `'unknown-word'`: a word that is no number, constant, function or unit (`'90 degrees'`);
 * - `'unclosed'`: a `(` or `[` that is not closed;
 * - `'wrong-count'`: too many or too few numbers or rows (`expected` and `got` say how many);
 * - `'quaternion-for-vector'`: four numbers, or i, j, k, where a vector is asked;
 * - `'vector-for-quaternion'`: three numbers where a quaternion is asked;
 * - `'spaces-in-list'`: numbers separated by spaces that look like one expression (`'1 / 2 0'`);
 * - `'decimal-comma'`: a comma between digits where commas separate the numbers (`'(0,5, 1)'`);
 * - `'quaternion-product'`: a product of two factors that both have i, j or k
 *   (`'(1 + i)(1 + j)'`, `'i·j'`): for the student to multiply out;
 * - `'division-by-zero'`, `'too-large'` (beyond ±1.8e308), `'negative-root'` (√ of a negative number);
 * - `'out-of-domain'`: asin or acos of a number outside [−1, 1], tan of 90°;
 * - `'needs-parentheses'`: a function whose argument needs them (`'sqrt 2'`, `'cos π/4'`);
 * - `'misplaced-angle'`: an inverse function where no angle is asked, or degrees after one;
 * - `'too-deep'`: more than 64 levels of parentheses, roots and functions;
 * - `'encoding'`: UTF-8 text read in another encoding (`'45Â°'` for `'45°'`: a page without
 *   `<meta charset="utf-8">`);
 * - `'missing-number'`: nothing between two commas, or before the first or after the last
 *   (`'(0, 1,, 0)'`, `'(1, 2, 3,)'`);
 * - `'real-only'`: i, j or k where only a real number may stand: a divisor (`'1/(1 + i)'`),
 *   or what √, sqrt, sin, cos, tan take.
 */
export type ParseReason = Generated.ParseReason;

/** Every {@link ParseReason}, in the core's order (generated from `Reason::ALL`). */
export const PARSE_REASONS: readonly ParseReason[] = PARSE_REASON_NAMES;

/** The machine-readable detail of a `PARSE` error: its reason and, for a wrong count, the counts. */
export interface ParseDetail {
  readonly reason: ParseReason;
  /** For a wrong count: how many numbers (or rows) were expected. */
  readonly expected?: number;
  /** For a wrong count: how many were found. */
  readonly got?: number;
}

/**
 * The one error type of quatlab: `code` is stable (switch on it), `message` names the bad
 * value.
 *
 * @example
 * try { Quaternion.fromWXYZ(0, 0, 0, 0).inverse() }
 * catch (e) { if (e instanceof QuatError && e.code === 'ZERO_QUATERNION') console.log('q = 0 has no inverse'); }
 */
export class QuatError extends Error {
  /** The stable code, e.g. `'ZERO_AXIS'`. */
  readonly code: QuatErrorCode;

  /**
   * For `PARSE` errors: where in the text read, as a 0-based offset counted in Unicode code
   * points (the index into `[...text]`, which differs from a UTF-16 index after an emoji or
   * other astral character); the text's length at an unexpected end. The message names the
   * same place as a 1-based column. Absent for other errors.
   */
  declare readonly position?: number;

  /** For `PARSE` errors: why the text could not be read (see {@link ParseReason}). Absent for other errors. */
  declare readonly reason?: ParseReason;

  /** For a `'wrong-count'` (or `'quaternion-for-vector'` …) `PARSE` error: how many numbers were expected. */
  declare readonly expected?: number;

  /** For a `'wrong-count'` (or `'quaternion-for-vector'` …) `PARSE` error: how many were found. */
  declare readonly got?: number;

  constructor(code: QuatErrorCode, message: string, position?: number, detail?: ParseDetail) {
    super(message);
    this.name = 'QuatError';
    this.code = code;
    if (position !== undefined) this.position = position;
    if (detail) Object.assign(this, detail);
  }
}
