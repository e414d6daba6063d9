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

  constructor(code: QuatErrorCode, message: string, position?: number) {
    super(message);
    this.name = 'QuatError';
    this.code = code;
    if (position !== undefined) this.position = position;
  }
}
